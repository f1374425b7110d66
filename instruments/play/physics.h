// The scene's model behind one interface, in float or double (the scene chooses).
// Called at control rate from the audio thread: nothing here allocates, parses or throws,
// except where a comment says "off the audio thread".
#pragma once

#include <functional>
#include <memory>
#include <span>

#include "engine/msd_program.h"
#include "instruments/play/model_access.h"
#include "instruments/play/scene_snapshot.h"
#include "instruments/scene/scene.h"

namespace msd {

class Microphones;  // instruments/play/listen.h
class WidePhysics;  // instruments/play/wide_physics.h

// A ModelAccess (instruments/play/model_access.h): its calls are declared again below.
class Physics : public ModelAccess {
 public:
  virtual ~Physics() = default;
  int Dims() const override = 0;
  // The script's `at` ops due before step `tick` (counted in MessageCounters()).
  virtual void BeforeTick(std::int64_t tick) = 0;
  virtual void Step() = 0;
  // `ticks` times: BeforeTick(firstTick + t), Step(), then the mics' frame added into frame t
  // of `out` (interleaved, `channels` wide, cleared by the caller). The same operations as
  // those calls one by one, without their virtual calls: tick_rate = "audio" makes one a
  // sample (ScenePlayer::Process's runs with nothing else between ticks). The caller holds
  // a ScopedFlushDenormals (engine/denormals.h) around the call.
  virtual void StepListening(std::int64_t firstTick, int ticks, Microphones& mics, float* out,
                             int channels) noexcept = 0;
  // Audio thread when IntegratorScratchReserved() (no allocation); otherwise off it.
  virtual void SetIntegrator(IntegratorKind kind, int substeps) = 0;
  virtual void ReserveIntegratorScratch() = 0;  // off the audio thread
  virtual bool IntegratorScratchReserved() const = 0;
  virtual IntegratorKind Integrator() const = 0;
  virtual int Substeps() const = 0;
  virtual double Read(SourceKind source, int massId, int linkId, int axis) const = 0;
  double MassValue(int massId, int axis, int what) const override = 0;
  // The same, `index` a hint of the mass's index kept by the caller (any value at first;
  // looked up again only when edits moved the mass). For per-sample readers (mics).
  double MassValueAt(int& index, int massId, int axis, int what) const override = 0;
  void AddForce(int massId, int axis, double f) override = 0;
  // Moves a mass (its speed zeroed, as msd's setPos) or sets its speed, model units per tick.
  void SetPosition(int massId, int axis, double x) override = 0;
  void SetSpeed(int massId, int axis, double v) override = 0;
  void SetLinkParam(CcParam param, int linkId, double value) override = 0;
  virtual void Grab(int massId) = 0;
  virtual bool GrabAt(const double* point) = 0;
  virtual void MoveGrab(const double* point) = 0;
  virtual void Release() = 0;
  virtual int GrabbedId() const = 0;  // the held mass's creation number, or -1
  virtual std::uint64_t GuardEvents() const = 0;
  virtual std::vector<std::string> StabilityWarnings() const = 0;  // off the audio thread

  // Typed msd messages (engine/msd_program.h). Apply runs a program on this model: the live
  // one on the audio thread (no allocation), or the control thread's copy. `reset` puts the
  // model back to its state at load (instruments/play/load_state.h, assigned within capacity).
  virtual void Apply(MsdProgram& program) noexcept = 0;
  virtual void Reset() noexcept = 0;
  virtual bool StateAtLoadMade() const noexcept = 0;  // any thread
  virtual const MsdCounters& MessageCounters() const = 0;
  // A `get` op's answers, element by element; reads only (audio thread: no allocation).
  virtual void Answer(const MsdOp& op, MsdAnswerSink& sink) noexcept = 0;

  // The control thread's copy (off the audio thread). Clone copies this model with its room,
  // so ops refused here for want of room are refused live too. Resolve parses and resolves
  // one message against this model (ScriptError "FIELD: problem"; it may intern a new name).
  // CatchUp runs the schedule's ops of the ticks before `tick` on the copy.
  virtual std::unique_ptr<Physics> Clone() const = 0;
  virtual std::unique_ptr<Physics> CloneAtLoad() const = 0;  // the state at load, same room
  // What CloneAtLoad gives, made later by the function returned (on the control thread, while
  // the audio thread plays this model): it holds only what does not change while this plays
  // (the state at load, the schedule, the room), so a copy nobody edits is never made.
  virtual std::function<std::unique_ptr<Physics>()> CloneAtLoadLater() const = 0;
  virtual void Resolve(const MsdMessage& message, MsdProgram& program) = 0;
  virtual void CatchUp(std::int64_t tick) = 0;
  // The creation numbers `ref` names now (engine/msd_program.h ResolveIds), appended to `ids`.
  virtual void ResolveIds(const MsdRef& ref, bool links, std::vector<int>& ids) const = 0;
  // Changes with every change of the structure (engine/model.h StructureVersion): an edit that
  // leaves it as it was needs no plan compiled.
  virtual std::uint64_t StructureVersion() const = 0;
  virtual bool ScheduleChangesStructure(std::int64_t from, std::int64_t to) const = 0;
  virtual void CompilePlan(TickPlan& plan, std::size_t linkCapacity,
                           std::size_t massCapacity) const = 0;
  virtual std::size_t LinkCapacity() const = 0;
  virtual std::size_t MassCapacity() const = 0;
  virtual std::size_t Elements() const = 0;      // masses + links now
  virtual bool InstallPlan(TickPlan& plan) = 0;  // audio thread: no allocation
  // Copies the state into `out` within its capacity; `colourById` is indexed by creation
  // number. No allocation (the audio thread may call it).
  virtual void Snapshot(SceneSnapshot& out, std::span<const float> colourById) const = 0;
  // ThreadsNote for this model, as built (off the audio thread).
  virtual std::string LoadThreadsNote() { return {}; }

  // [scene] polyphony: `lanes` copies of the model as loaded, laid out wide and ticked as one
  // (instruments/play/wide_physics.h); null, with the reason in `why`, when the layout does not
  // cover this model (engine/wide_model.h) or its script schedules messages. Off the audio
  // thread.
  virtual std::unique_ptr<WidePhysics> MakeWide(int lanes, std::string* why) const = 0;
};

// Builds the model of the scene: masses, links, walls, then the included script. With
// `keepAlive` (what owns `def`), the state at load is made at its first use, not now
// (instruments/play/load_state.h); without, now.
std::unique_ptr<Physics> MakePhysics(const SceneDef& def,
                                     std::shared_ptr<const void> keepAlive = nullptr);

// `--threads N` of render, play and simulate (issue 29): from now on every model built takes N
// threads instead of its scene's [model] threads; 0 gives the scenes theirs back. Before load.
void SetThreadsOverride(int threads);
// The threads a scene's model is built with: the override, else [model] threads.
int ThreadsFor(const SceneDef& def);
// The load-time note of a model asked to run on more than one thread: how many tick it, or
// why one does (too small to gain, another integrator); empty when one was asked.
std::string ThreadsNote(int asked, int used, int elements, bool reportScheme);

}  // namespace msd
