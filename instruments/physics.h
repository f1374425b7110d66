// The scene's model behind one interface, in float or double (the scene chooses).
// Called at control rate from the audio thread: nothing here allocates, except the
// scheduled messages of an included msd script (meant for offline renders).
#pragma once

#include <memory>
#include <span>

#include "instruments/scene.h"
#include "instruments/scene_edit.h"
#include "instruments/scene_snapshot.h"

namespace msd {

class Physics {
 public:
  virtual ~Physics() = default;
  virtual int Dims() const = 0;
  virtual void BeforeTick(std::int64_t tick) = 0;  // scheduled script messages
  virtual void Step() = 0;
  // Audio thread when IntegratorScratchReserved() (no allocation); otherwise off it.
  virtual void SetIntegrator(IntegratorKind kind, int substeps) = 0;
  virtual void ReserveIntegratorScratch() = 0;  // off the audio thread
  virtual bool IntegratorScratchReserved() const = 0;
  virtual IntegratorKind Integrator() const = 0;
  virtual int Substeps() const = 0;
  virtual double Read(SourceKind source, int massId, int linkId, int axis) const = 0;
  virtual double MassValue(int massId, int axis, int what) const = 0;
  virtual void AddForce(int massId, int axis, double f) = 0;
  virtual void SetLinkParam(CcParam param, int linkId, double value) = 0;
  virtual void Grab(int massId) = 0;
  virtual bool GrabAt(const double* point) = 0;
  virtual void MoveGrab(const double* point) = 0;
  virtual void Release() = 0;
  virtual std::uint64_t GuardEvents() const = 0;
  virtual std::vector<std::string> StabilityWarnings() const = 0;  // off the audio thread

  // Structural edits (scene_edit.h). Off the audio thread: a copy, and an msd message
  // (setLMin, setLMax, setD2, setPow, setFixed, setMobile, deleteMass, deleteLink,
  // setLinkKind) resolved to index-based operations against this model. Throws ScriptError.
  virtual std::unique_ptr<Physics> Clone() const = 0;
  virtual void ResolveEdit(const std::string& message, std::vector<EditOp>& ops) const = 0;
  virtual void CompilePlan(TickPlan& plan, std::size_t linkCapacity,
                           std::size_t massCapacity) const = 0;
  virtual std::size_t LinkCapacity() const = 0;
  virtual std::size_t MassCapacity() const = 0;
  // Either thread that owns this model. On the live one (the audio thread, no allocation)
  // `sideTable` is the SceneEdit's: kSetLinkKind swaps it in instead of building one. Without
  // it (the copy, off the audio thread) kSetLinkKind builds the new side table.
  virtual void ApplyEdit(const std::vector<EditOp>& ops, void* sideTable = nullptr) = 0;
  // Off the audio thread: a copy of the side table (a Model<S>::SideTable) for a SceneEdit.
  virtual std::shared_ptr<void> CopySideTable() const = 0;
  virtual bool InstallPlan(TickPlan& plan) = 0;
  // Copies the state into `out` within its capacity; `colourById` is indexed by creation
  // number. No allocation (the audio thread may call it).
  virtual void Snapshot(SceneSnapshot& out, std::span<const float> colourById) const = 0;
};

// Builds the model of the scene: masses, links, walls, then the included script.
std::unique_ptr<Physics> MakePhysics(const SceneDef& def);

}  // namespace msd
