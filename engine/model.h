// The mass-spring-damper model of the report's chapter 4, in N dimensions.
//
// Hot state (positions, previous positions, forces, link parameters) sits in contiguous
// arrays, one row of `Dims()` values per mass; names and creation numbers sit apart
// (cold data apart from hot). A tick is a fixed pipeline: links, masses, grab, guard.
// Te = 1 at the tick (eq. 4.5).
//
// Split the way Box2D splits a body (issue 25): the Model holds the hot rows, and its
// surface is what changes them (structure, messages, the tick). Readers read through views:
// Masses() and Links() (engine/model_views.h), by index; the cold data (names, tables,
// creation numbers, id -> index in O(1)) is Directory() (engine/model_directory.h); the
// debug switches are engine/model_debug.h.
//
// Threads: structural calls (AddMass, AddLink, Delete*, Reserve) may allocate and belong
// off the audio thread, or within reserved capacity. All other calls are index based,
// never allocate, and are safe on the audio thread that owns the model.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/defs.h"
#include "engine/flock.h"
#include "engine/force_table.h"
#include "engine/kernel_isa.h"
#include "engine/model_directory.h"
#include "engine/tick_rows.h"
#include "engine/tick_threads.h"

namespace msd {

// Which layout a tick's links take (ModelDebug::SetGatherLayout, issue 29): the scattering kernels
// of step_kernels.h, or the gathered layout of gather_kernels.h (a link pass into per-link
// rows, then a mass pass in link order: the same bits). kAuto picks the gathered layout where
// most links have ground damping (which sends them through the scattering path's general
// kernel), or where threads tick the model.
enum class GatherLayout { kAuto, kOff, kOn };

// A model's compiled plan (see Model::CompilePlan): the same for float and double.
struct TickPlan {
  std::vector<std::uint32_t> links;
  std::vector<int> mobileRuns, fixedMasses;
  std::uint64_t structureVersion = 0;
};

template <typename S>
class MassView;
template <typename S>
class LinkView;
struct ModelDebug;

// Where Model::TryAddLink puts a link and what it calls it: its masses by index, its name by
// its id in the model's name table, an oriented link's vector (Dims() values), a table
// link's table by its id in the model's list (InternTable, AdoptTable), and restoreId >= 0
// for a link made again with that creation number (undelete). What the link is, is its
// LinkParams (engine/defs.h).
struct LinkPlace {
  std::uint32_t nameId = 0;
  int mass1 = -1, mass2 = -1;
  const double* direction = nullptr;
  std::uint32_t tableId = TableList::kNone;
  int restoreId = -1;
};

// Where Model::TryAddMass puts a mass and what it calls it: its name by its id in the model's
// name table, its position (Dims() values; required), and restoreId >= 0 for a mass made
// again with that creation number (undelete). What the mass is, is its MassParams
// (engine/defs.h).
struct MassPlace {
  std::uint32_t nameId = 0;
  const double* position = nullptr;
  int restoreId = -1;
};

template <typename S>
class Model {
 public:
  using Scalar = S;

  explicit Model(int dims, IntegratorKind integrator = IntegratorKind::kMsd, int substeps = 1);

  int Dims() const { return dims_; }
  IntegratorKind Integrator() const { return integrator_; }
  int Substeps() const { return substeps_; }
  // Switches the integrator; speeds carry over. Allocates, unless ReserveIntegratorScratch
  // made room for the masses there are (IntegratorScratchReserved()): then it is safe on
  // the audio thread.
  void SetIntegrator(IntegratorKind kind, int substeps = 1);
  // Reserves every integrator's scratch rows for the masses' reserved capacity (may
  // allocate: structural).
  void ReserveIntegratorScratch();
  bool IntegratorScratchReserved() const;
  std::uint64_t Tick() const { return tick_; }

  // ---- Structure (may allocate) -------------------------------------------------------
  void Reserve(int masses, int links);
  // Returns the creation number. Throws std::invalid_argument for M <= 0 or a non-finite value.
  int AddMass(const MassDef& def);
  // Throws what AddMass would throw for `def` (M, the position's values, the guard limit);
  // changes nothing. A scene's loader checks each mass as it reads it.
  void CheckMass(const MassDef& def) const;
  // Returns the creation number. Throws std::invalid_argument for unknown masses, a zero
  // direction vector on an oriented link, a table link without table, or non-finite values.
  int AddLink(const LinkDef& def);
  // Deleting a mass deletes its links, as msd does. Indices after it shift down by one;
  // creation numbers never change and are never reused.
  void DeleteMass(int index);
  void DeleteLink(int index);
  // msd's `reset`: deletes every link and mass (last first, so nothing shifts) and numbers the
  // next ones from 0 again, as msd's clear() does; the walls, names and tables stay. Within
  // the arrays' capacity: no allocation, safe on the audio thread.
  void Clear() noexcept;
  // A proxy (the .mdl's point of a macro between its masses: MIMS, migen-proxies.genexpr): the
  // fixed mass `proxy` is put, before each evaluation of the links, at x = sum w_i x_i of its
  // `count` (1 to 4) masses (its speed likewise), and the force the links give it is shared
  // among them as w_i F (docs/mdl.md, "Points of a macro"). Deleting one of its masses deletes
  // the proxy. Throws std::invalid_argument for a bad index, count or weight; needs dims 1.
  void AddProxy(int proxy, const int* masses, const double* weights, int count);
  int ProxyCount() const { return static_cast<int>(proxies_.size()); }

  // Changes a link's kind (§4.4; an extension, msd has no message for it): plain,
  // tangential or normal (not table or series), the oriented kinds along the unit vector of
  // `direction` (dims values). L0 is kept; L[n-1] restarts at the new kind's length. May allocate
  // (the side table). Throws std::invalid_argument for a table or series kind, or a zero or
  // missing vector.
  void SetLinkKind(int link, LinkKind kind, std::span<const double> direction);

  // ---- Structure within reserved room (audio thread: never allocates or throws) --------
  // The same as AddMass, AddLink and SetLinkKind, for the typed messages of
  // engine/msd_program.h: masses and links are given by index and names by their id in the
  // model's name table. Each returns -1 (false), and changes nothing, when a value is
  // refused or the room reserved (ReserveCapacity) is used up.
  // A table link takes the id of its table in the model's list (InternTable, AdoptTable).
  // `restoreId` >= 0 makes a deleted element again with that creation number, at the place in
  // the model's order it had (the msd message `undelete`, the editor's undo): refused (-1) when
  // the number was never given or is in use. It returns that number.
  int TryAddMass(const MassParams& params, const MassPlace& place) noexcept;
  int TryAddLink(const LinkParams& params, const LinkPlace& place) noexcept;
  bool TrySetLinkKind(int link, LinkKind kind, const double* direction) noexcept;
  // The room the structure has: elements, rows of oriented links, distinct names.
  struct Capacity {
    std::size_t masses = 0, links = 0, sideRows = 0, names = 0, tables = 0;
  };
  Capacity Capacities() const;
  // Grows every array to at least `room` (allocates; off the audio thread). A copy of a
  // model has only the room it uses: this gives it the original's.
  void ReserveCapacity(const Capacity& room);
  // A copy of `other` with room `room`: the same as a copy followed by ReserveCapacity(room),
  // but each array is allocated once, at its final size, and written once (a model of
  // millions of masses is not copied twice).
  static Model CopyWithRoom(const Model& other, const Capacity& room);

  // ---- The flock (perspective 6.2, "vol d'oiseaux"; engine/flock.h, engine/flock.cpp) ------
  // Makes the masses `birds` (indices) a flock: from the next Step on, each tick first
  // removes the flock's links and links each bird to its nearest visible birds. Structural
  // (allocates): reserves room for birds x neighbours links and sizes the grid. One flock a
  // model; throws std::invalid_argument for a second one or a bad definition.
  void SetFlock(const FlockDef& def, std::span<const int> birds, std::string_view linkName);
  bool HasFlock() const { return flock_.active; }
  const FlockState<S>& Flock() const { return flock_; }
  // The flock's links are the last FlockLinkCount() links; a link made before them or after
  // (AddLink, TryAddLink) goes before them. Their creation numbers are kFlockLinkIdBase plus
  // their place in the tick's list: a slot, not a pair (they are remade at every tick).
  static constexpr int kFlockLinkIdBase = msd::kFlockLinkIdBase;
  int FlockLinkCount() const { return flockLinks_; }
  bool IsFlockLink(int link) const { return link >= LinkCount() - flockLinks_; }

  // ---- Cold data: names, tables, creation numbers (engine/model_directory.h) ----------
  const ModelDirectory& Directory() const { return dir_; }
  ModelDirectory& Directory() { return dir_; }
  // ---- Read-only views of the hot rows, by index (engine/model_views.h) -----------------
  MassView<S> Masses() const;
  LinkView<S> Links() const;
  int MassCount() const { return static_cast<int>(dir_.massId_.size()); }
  int LinkCount() const { return static_cast<int>(dir_.linkId_.size()); }

  // ---- Messages (index based, no allocation) -------------------------------------------
  // Non-finite values are refused and counted as guard events (RejectedValues()).
  void AddForce(int mass, int axis, S f);     // adds to the forces of the coming tick
  void SetPosition(int mass, int axis, S x);  // moves the mass and zeroes its speed, as msd
  void SetSpeed(int mass, int axis, S v);     // speed in model units per tick
  void SetMass(int mass, S m);                // M <= 0 is refused
  void SetMobile(int mass, bool mobile);
  void SetStiffness(int link, S k);
  void SetDamping(int link, S d);
  void SetGroundDamping(int link, S d2);
  void SetRestLength(int link, S l0);
  void SetMinLength(int link, S lmin);
  void SetMaxLength(int link, S lmax);
  void SetPower(int link, S p);
  // The walls of the space: every mobile mass is clamped to [lo, hi] on `axis`.
  void SetWallMin(int axis, S lo);
  void SetWallMax(int axis, S hi);
  // msd's grabMass: takes the mobile mass nearest `point` (Dims() values); while held it
  // follows MoveGrab, one tick at a time, and on Release it keeps the speed of its last
  // move, so it is thrown. Returns the index grabbed, or -1.
  int Grab(std::span<const S> point);
  int GrabMass(int mass);
  void MoveGrab(std::span<const S> point);
  void Release();
  int Grabbed() const { return grabbed_; }

  // ---- Computation -----------------------------------------------------------------------
  void Step();  // one tick: Substeps() steps of 1/Substeps(), in FTZ | DAZ (engine/denormals.h)
  // Step() for a caller that holds a ScopedFlushDenormals around many ticks (an audio-rate
  // block): the same tick without reading the mode each time, which at one tick a sample is
  // a measurable share of a short chain's tick. Not in that mode, the bits may differ.
  void StepFlushed();
  // Compiles the tick plan now if the structure changed since (allocates the first time, to
  // the elements' capacity): a model built off the audio thread calls it there, so its first
  // Step on the audio thread does not allocate.
  void PreparePlan() {
    if (planDirty_ || threads_.stale) BuildPlan();
  }
  void Run(std::uint64_t ticks) {
    for (std::uint64_t i = 0; i < ticks; ++i) Step();
  }

  // ---- The walls (§4.5.4) -------------------------------------------------------------
  S WallMin(int axis) const { return wallMin_[axis]; }
  S WallMax(int axis) const { return wallMax_[axis]; }

  // ---- Stability guard ---------------------------------------------------------------
  // A position beyond this magnitude counts as diverged (default 1e9, inside the walls).
  void SetGuardLimit(S limit) { guardLimit_ = limit; }
  S GuardLimit() const { return guardLimit_; }
  std::uint64_t GuardEvents() const { return guardEvents_; }  // masses reset to rest
  int LastGuardMass() const { return lastGuardMass_; }        // index, or -1
  std::uint64_t RejectedValues() const { return rejected_; }

  // ---- Performance -------------------------------------------------------------------
  // Bytes held by the model's arrays (capacities, names' heap storage). Any thread that
  // does not mutate the model at the same time.
  size_t MemoryBytes() const;
  // ---- Threads (issue 29) ---------------------------------------------------------------
  // `threads` (not owned; null for none) tick this model with the caller of Step: the
  // gathered layout's link and mass passes of the report's scheme, cut into Count() shares
  // (links evenly, masses by their links), so the sums and the bits are one thread's. A model
  // of fewer than kMinThreadedElements elements (masses + links), another integrator or a
  // flock is ticked on the caller alone (ThreadsUsed() says 1). A copy of the model has no
  // threads (it may tick elsewhere); an assignment keeps the model's own. Off the audio thread.
  static constexpr int kMinThreadedElements = 4000;
  void SetThreads(TickThreads* threads) {
    threads_.pool = threads;
    planDirty_ = true;
  }
  // The threads a tick runs on, as the plan stands after PreparePlan (1 without threads).
  int ThreadsUsed() {
    PreparePlan();
    return threads_.split;
  }

  // ---- The compiled plan, off the audio thread (issue 6) ----------------------------------
  // The kernels a tick runs (stride-1 link runs, gathers, general links; runs of mobile
  // masses) follow the structure. A structural change (a link's P, Lmin, Lmax or D2, a mass
  // fixed or freed, a deletion) marks the plan stale and the next Step rebuilds it in place.
  // Or: a copy of the model, given the same change on another thread, compiles the plan
  // there, and InstallPlan swaps it in, so the audio thread does not rebuild it.
  using TickPlan = msd::TickPlan;
  // Identifies the structure by the changes made to it; a copy starts with the same.
  std::uint64_t StructureVersion() const { return structureVersion_; }
  std::size_t LinkCapacity() const { return m1_.capacity(); }
  std::size_t MassCapacity() const { return dir_.massId_.capacity(); }
  // Any thread that owns this model (or a copy): compiles the plan into `out`, with room
  // for `linkCapacity` links and `massCapacity` masses, so the model it is installed in can
  // later rebuild in place without allocating. Allocates.
  void CompilePlan(TickPlan& out, std::size_t linkCapacity, std::size_t massCapacity) const;
  // Audio thread: takes `plan` if it was compiled for this structure (the same version);
  // the old plan's storage is left in `plan`, to be freed elsewhere. Never allocates.
  bool InstallPlan(TickPlan& plan);

 private:
  friend class MassView<S>;
  friend class LinkView<S>;
  friend struct ModelDebug;

  // What the views read (engine/model_views.h).
  const S* Position(int mass) const { return &pos_[Row(mass)]; }
  S Position(int mass, int axis) const { return pos_[Row(mass) + axis]; }
  // Speed in model units per tick: x[n] - x[n-1] for the report's scheme (as msd).
  S Speed(int mass, int axis) const;
  // The force the mass received in the last tick (links and messages).
  S Force(int mass, int axis) const { return force_[Row(mass) + axis]; }
  S Mass(int mass) const { return massValue_[mass]; }
  bool IsMobile(int mass) const { return mobile_[mass] != 0; }

  int LinkMass1(int link) const { return m1_[link]; }
  int LinkMass2(int link) const { return m2_[link]; }
  LinkKind Kind(int link) const { return kind_[link]; }
  S Stiffness(int link) const { return k_[link]; }
  S Damping(int link) const { return d_[link]; }
  S GroundDamping(int link) const { return d2_[link]; }
  S RestLength(int link) const { return l0_[link]; }
  S MinLength(int link) const { return lMin_[link]; }
  S MaxLength(int link) const { return lMax_[link]; }
  S Power(int link) const { return p_[link]; }
  // A series link's damper elongation e (engine/series_link.h), after the last tick; 0 for
  // the other kinds. A reset (the model at load assigned back) clears it.
  S SeriesElongation(int link) const;
  // The unit vector of a tangential or normal link; zeros for the other kinds.
  const S* Direction(int link) const;
  // L[n] of the link for its kind, from the current positions.
  S Length(int link) const;

  // The rest of the state, for a copy laid out elsewhere (engine/wide_model.h): x[n-1], where
  // the guard puts a mass back, L[n-1], and the force messages waiting for the next tick.
  const S* PreviousPosition(int mass) const { return &prev_[Row(mass)]; }
  S RestPosition(int mass, int axis) const { return rest_[Row(mass) + axis]; }
  S PreviousLength(int link) const { return prevL_[link]; }
  std::span<const S> PendingForces() const { return ext_; }
  bool ForcePending() const { return extPending_; }

  // Raw rows for descriptors, tests and display: MassCount() x Dims() values.
  std::span<const S> Positions() const { return pos_; }
  std::span<const S> Forces() const { return force_; }

  const ForceTable* Table(int link) const;  // a table link's table (null for the other kinds)

  // The kernels' instruction set (engine/model_debug.h: ModelDebug::SetKernelIsa); false,
  // and nothing changes, when `isa` is not available.
  bool SetKernelIsa(KernelIsa isa);

  size_t Row(int mass) const { return static_cast<size_t>(mass) * dims_; }
  bool Finite(S v);  // counts a refusal when v is not finite
  void Classify(int link);
  // Marks the plan for a rebuild (plan.cpp; within reserved capacity, allocation-free), and
  // folds the change into the structure's version: a hash of the sequence of changes, so a
  // copy given the same changes has the same version, and one given others (almost surely)
  // does not.
  enum class StructureChange : std::uint64_t {
    kAddMass = 1,
    kDeleteMass,
    kDeleteLink,
    kMobility,
    kLinkGroup,
    kFlockRelink,
    kInsertLink,  // a link made again at its place (undelete), before others
  };
  void MarkStructureChanged(StructureChange kind, std::uint64_t detail) {
    planDirty_ = true;
    std::uint64_t z = structureVersion_ ^ (static_cast<std::uint64_t>(kind) << 58) ^ detail;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;  // SplitMix64's finaliser
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    structureVersion_ = z ^ (z >> 31);
  }
  void RelinkFlock() noexcept;
  void ForgetFlockBird(int mass) noexcept;  // flock.cpp: DeleteMass's share  // flock.cpp: the
                                            // tick's first stage when there is a flock
  void AppendFlockLink(int bird1, int bird2, S h) noexcept;
  void SteerFlock() noexcept;
  void BuildPlan();  // plan.cpp
  // The gathered layout's incidence lists, link classes and the threads' shares (plan.cpp);
  // within the capacity of a first build, allocation-free.
  void BuildGather();
  bool WantsGather() const;
  bool GatherPays() const;
  bool SlotFormPays() const;
  void StepMsdGathered(S h);
  static void GatheredJob(void* model, int thread, int phase);
  void BuildPlanInto(std::vector<std::uint32_t>& links, std::vector<int>& mobileRuns,
                     std::vector<int>& fixedMasses, std::size_t linkCapacity,
                     std::size_t massCapacity) const;
  void ResizeScratch();
  // The plan is one 1-D chain through every mass (ModelKernels::ChainMsd's case).
  bool IsChain() const;
  void StepMsd(S h);
  void StepCentredDamping(S h);
  void StepSymplecticEuler(S h);
  void StepVelocityVerlet(S h);
  void StepRk4(S h);
  void EvalForces(const S* pos, const S* prev, const S* vel, S invH, bool updatePrevLength);
  void ApplyWalls(S* pos) const;
  void ApplyGrab();
  void Guard();
  void ResetLinkLengths(int mass);
  // The insertions shared by AddMass/AddLink (which may grow the arrays) and the Try forms
  // (which check the room first). Values are checked by the callers.
  // `restoreId` >= 0: at its place by creation number (an element made again), else last.
  int InsertMass(std::uint32_t nameId, bool mobile, S mass, const double* position, int values,
                 int restoreId = -1);
  int InsertLink(std::uint32_t nameId, int i1, int i2, const LinkParams& params, const S* unit,
                 std::shared_ptr<const ForceTable> table, int restoreId = -1);
  bool RoomForMass() const;
  bool RoomForLink(bool sideRow) const;
  // Inserts or removes the link's side-table row for `kind` along `unit` (dims values).
  void SetSideRow(int link, bool oriented, const S* unit);
  // Index in the side table of `link` (tangential, normal and table links), or -1.
  int SideIndex(int link) const;

  int dims_;
  IntegratorKind integrator_;
  int substeps_;
  std::uint64_t tick_ = 0;

  // Masses: hot rows.
  std::vector<S> pos_, prev_, vel_, ext_, force_;
  std::vector<S> invMass_;
  std::vector<std::uint8_t> mobile_;
  std::vector<S> rest_;  // where the guard puts a diverged mass back
  // Masses: cold (their numbers and names: dir_).
  std::vector<S> massValue_;

  // Proxies (AddProxy): placed before the links, their forces shared after (step.cpp).
  struct Proxy {
    int proxy, count;
    int mass[4];
    S weight[4];
  };
  std::vector<Proxy> proxies_;
  void PlaceProxies(S* pos, S* vel);
  void ShareProxyForces();

  // Links: hot.
  std::vector<int> m1_, m2_;
  std::vector<LinkKind> kind_;
  std::vector<S> k_, d_, d2_, p_, l0_, lMin_, lMax_, prevL_;
  // Side table of the links that are not plain (few in most scenes), in link order: the
  // link index, its unit vector (Dims() values, zero for table links) and its force table
  // (null for oriented links). Plain links pay nothing for them.
  std::vector<int> sideLink_;
  std::vector<S> sideDir_;
  std::vector<std::shared_ptr<const ForceTable>> sideTable_;
  std::vector<S> sideState_;  // series links: the damper's elongation e; 0 for the others
  std::vector<S> zeroDir_;    // Direction() of a link without a vector
  // 1 for a plain link with P = 1, no limits and no ground damping: it skips Pow, limits and
  // projection (the common case pays for nothing it does not use).
  std::vector<std::uint8_t> isLinear_;

  FlockState<S> flock_;
  int flockLinks_ = 0;  // the last links are the flock's
  int flockRoom_ = 0;   // link room kept for them (birds x neighbours)

  ModelDirectory dir_;  // names, tables, creation numbers (cold)

  std::vector<S> wallMin_, wallMax_;

  // Scratch for the multi-stage integrators.
  std::vector<S> x0_, v0_, acc_, kx_, kv_;

  bool scratchReserved_ = false;  // ReserveIntegratorScratch was called: growth keeps it
  int grabbed_ = -1;
  std::vector<S> grabTarget_;
  std::vector<S> grabFrom_;  // where the held mass was put at the last tick

  // The tick compiled to its cheapest kernels (plan.cpp): link segments in link order
  // (engine/tick_rows.h), mobile runs and fixed masses. Rebuilt at the next Step after a
  // structural change or a change of a link's group; within reserved capacity it does not
  // allocate.
  std::vector<std::uint32_t> linkPlan_;
  LinkSegment Segment(size_t s) const {
    return DecodeSegment(linkPlan_.data(), linkPlan_.size(), s, LinkCount(), m1_.data(),
                         m2_.data());
  }
  // What the kernels see (engine/tick_rows.h): the hot rows as they are now. Step fills
  // rows_ (FillRows) once a tick, after any rebuild of the plan; nothing outside a Step reads it.
  void FillRows();
  TickRows<S> rows_{};
  std::vector<int> mobileRuns_;  // [begin, end) pairs of mass indices
  std::vector<int> fixedMasses_;
  bool planDirty_ = true;
  std::uint64_t structureVersion_ = 0;
  bool extPending_ = false;   // a force message waits in ext_
  bool guardSuspect_ = true;  // the tick's mass stage saw a position the guard must check
  int freshRuns_ = 0;         // EvalForces left the force rows of the plan's first runs to them
  bool chain_ = false;        // IsChain() at this tick's start
  bool specialised_ = true;
  // The gathered layout (gather_kernels.h): per-link force rows F·d and applied flags, each
  // mass's incident links in link order (link << 4 | class << 2 | ground << 1 | is mass 2),
  // the general links, and the threads' shares of links and masses.
  GatherLayout gatherMode_ = GatherLayout::kAuto;
  bool gather_ = false;
  std::vector<S> linkForce_, linkOn_;
  std::vector<int> incidentStart_, incidentCursor_, generalLinks_;
  std::vector<std::uint32_t> incident_;
  // The slot form (TickRows::slotRows, BuildSlots), for the report's scheme: slots_ says it
  // is in use. Its room is made at the first build (BuildSlots): a rebuild that needs more
  // (more links on a mass than kMaxSlots, or rows past the room) keeps the incidence lists.
  static constexpr int kMaxSlots = 8;
  bool slots_ = false;
  int slotCount_ = 0;
  S slotD2_ = 0;  // rowGround_'s one ground damping (TickRows::slotD2)
  std::vector<S> slotRows_, slotGround_, rowGround_, rowInvMass_, rowWallMin_, rowWallMax_;
  std::vector<std::uint32_t> slotOf_;
  std::vector<std::uint8_t> linkClass_;
  bool BuildSlots();
  bool BuildRowGround();
  void SetRowInvMass(int mass);
  void SetRowWalls();
  // Not copied with the model (a copy may tick on another thread); kept by an assignment.
  // split: the threads a tick runs on (1 in a copy); stale: assigned over, the shares must be
  // cut again for the new structure (the next Step rebuilds the plan, allocation-free).
  struct ThreadsRef {
    TickThreads* pool = nullptr;
    int split = 1;
    bool stale = false;
    ThreadsRef() = default;
    ThreadsRef(const ThreadsRef&) {}
    ThreadsRef& operator=(const ThreadsRef&) {
      split = 1;
      stale = pool != nullptr;
      return *this;
    }
  } threads_;
  int linkSplit_[TickThreads::kMaxThreads + 1] = {}, massSplit_[TickThreads::kMaxThreads + 1] = {};
  bool threadBad_[TickThreads::kMaxThreads] = {};
  int minThreadedElements_ = kMinThreadedElements;
  S jobH2_ = 0, jobInvH_ = 0;
  KernelIsa isa_ = KernelIsa::kBaseline;
  const KernelTable<S>* kernels_ = nullptr;

  S guardLimit_;
  std::uint64_t guardEvents_ = 0;
  int lastGuardMass_ = -1;
  std::uint64_t rejected_ = 0;
};

extern template class Model<float>;
extern template class Model<double>;

}  // namespace msd

#include "engine/model_views.h"  // Masses(), Links()
