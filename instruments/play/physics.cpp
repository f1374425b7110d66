#include "instruments/play/physics.h"

#include <atomic>
#include <string>

#include "engine/descriptors.h"
#include "engine/stability.h"
#include "instruments/play/listen.h"
#include "instruments/play/load_state.h"
#include "instruments/play/rt_probe.h"
#include "instruments/play/snapshot_fill.h"
#include "instruments/play/wide_physics.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene_model.h"

namespace msd {

namespace {

template <typename S>
class PhysicsOf final : public Physics {
 public:
  // `keepAlive` owns `def` (the player's scene): given, the state at load is made at its
  // first use from `def` (instruments/play/load_state.h) unless the script schedules a reset,
  // which the audio thread may meet before any edit.
  PhysicsOf(const SceneDef& def, std::shared_ptr<const void> keepAlive)
      : model_(LoadModel(def, &schedule_)),
        // ticks every N samples: the rate is the host's, not known here
        tickRate_(def.clock.everySamples > 0 ? 0.0 : def.clock.hz) {
    bool resets = false;
    for (const MsdOp& op : schedule_->Program().ops) resets |= op.verb == MsdVerb::kRestore;
    if (keepAlive && !resets) {
      load_ = std::make_shared<LoadState<S>>(
          std::function<Model<S>()>([&def, keep = std::move(keepAlive)] {
            std::shared_ptr<MsdSchedule> unused;
            return LoadModel(def, &unused);
          }));
    } else {
      // Only the room it uses (Reset assigns it within the live model's), each array written
      // once into storage reserved through Model::Reserve (huge pages where the system allows).
      typename Model<S>::Capacity used;
      used.masses = static_cast<std::size_t>(model_.MassCount());
      used.links = static_cast<std::size_t>(model_.LinkCount());
      load_ = std::make_shared<LoadState<S>>(Model<S>::CopyWithRoom(model_, used));
    }
    point_.resize(def.dims);
    threadsAsked_ = ThreadsFor(def);
    if (threadsAsked_ > 1) {  // the workers, made now (at load)
      threads_ = std::make_shared<TickThreads>(threadsAsked_);
      if (const MsdRtProbe* probe = FindRtProbe()) threads_->SetProbe(probe->enter, probe->leave);
      model_.SetThreads(threads_.get());
      model_.PreparePlan();
    }
  }
  // CloneAtLoadLater's copy: the state at load with the room of the model it was made for.
  PhysicsOf(const std::shared_ptr<LoadState<S>>& load, std::shared_ptr<MsdSchedule> schedule,
            const typename Model<S>::Capacity& room, bool scratchReserved)
      : schedule_(std::move(schedule)),
        model_(Model<S>::CopyWithRoom(load->Get(), room)),
        load_(load),
        point_(static_cast<std::size_t>(model_.Dims())) {
    if (scratchReserved) model_.ReserveIntegratorScratch();
  }
  PhysicsOf(const PhysicsOf& live)
      : schedule_(live.schedule_),
        model_(Model<S>::CopyWithRoom(live.model_, live.model_.Capacities())),
        load_(live.load_),
        cursor_(live.cursor_),
        point_(live.point_) {}

  int Dims() const override { return model_.Dims(); }
  void BeforeTick(std::int64_t tick) override {
    schedule_->RunBefore(model_, tick, counters_, nullptr, [this] { Reset(); });
  }
  void Step() override { model_.Step(); }
  void StepListening(std::int64_t firstTick, int ticks, Microphones& mics, float* out,
                     int channels) noexcept override {
    const auto read = [this](int& index, int mass, int axis, int what) {
      return PhysicsOf::MassValueAt(index, mass, axis, what);  // not virtual: this class's
    };
    for (int t = 0; t < ticks; ++t) {
      PhysicsOf::BeforeTick(firstTick + t);
      model_.StepFlushed();  // ScenePlayer::Process holds FTZ | DAZ for the block
      mics.AddFrameWith(read, out + static_cast<std::size_t>(t) * channels, channels);
    }
  }
  void SetIntegrator(IntegratorKind kind, int substeps) override {
    model_.SetIntegrator(kind, substeps);
  }
  void ReserveIntegratorScratch() override { model_.ReserveIntegratorScratch(); }
  bool IntegratorScratchReserved() const override { return model_.IntegratorScratchReserved(); }
  IntegratorKind Integrator() const override { return model_.Integrator(); }
  int Substeps() const override { return model_.Substeps(); }

  double Read(SourceKind source, int massId, int linkId, int axis) const override {
    switch (source) {
      case SourceKind::kPosition:
        return Mass(massId, axis, 0);
      case SourceKind::kSpeed:
        return Mass(massId, axis, 1);
      case SourceKind::kForce:
        return Mass(massId, axis, 2);
      case SourceKind::kLength: {
        const int l = model_.LinkIndexOfId(linkId);
        return l < 0 ? 0.0 : static_cast<double>(model_.Length(l));
      }
      case SourceKind::kMeanPosition:
        return MassStatistic(model_, MassQuantity::kPosition, axis).mean;
      case SourceKind::kStdPosition:
        return MassStatistic(model_, MassQuantity::kPosition, axis).stddev;
      case SourceKind::kMeanSpeed:
        return MassStatistic(model_, MassQuantity::kSpeed, axis).mean;
      case SourceKind::kStdSpeed:
        return MassStatistic(model_, MassQuantity::kSpeed, axis).stddev;
      case SourceKind::kMeanForce:
        return MassStatistic(model_, MassQuantity::kForce, axis).mean;
      case SourceKind::kStdForce:
        return MassStatistic(model_, MassQuantity::kForce, axis).stddev;
      case SourceKind::kMeanLength:
        return LengthStatistic(model_).mean;
      case SourceKind::kStdLength:
        return LengthStatistic(model_).stddev;
    }
    return 0.0;
  }

  double MassValue(int massId, int axis, int what) const override {
    return Mass(massId, axis, what);
  }
  double MassValueAt(int& index, int massId, int axis, int what) const override {
    if (index < 0 || index >= model_.MassCount() || model_.MassId(index) != massId)
      index = model_.MassIndexOfId(massId);
    if (index < 0 || axis < 0 || axis >= model_.Dims()) return 0.0;
    return what == 0   ? model_.Position(index, axis)
           : what == 1 ? model_.Speed(index, axis)
                       : model_.Force(index, axis);
  }

  void AddForce(int massId, int axis, double f) override {
    const int m = model_.MassIndexOfId(massId);
    if (m >= 0 && axis < model_.Dims()) model_.AddForce(m, axis, static_cast<S>(f));
  }

  void SetPosition(int massId, int axis, double x) override {
    const int m = model_.MassIndexOfId(massId);
    if (m >= 0 && axis >= 0 && axis < model_.Dims()) model_.SetPosition(m, axis, static_cast<S>(x));
  }
  void SetSpeed(int massId, int axis, double v) override {
    const int m = model_.MassIndexOfId(massId);
    if (m >= 0 && axis >= 0 && axis < model_.Dims()) model_.SetSpeed(m, axis, static_cast<S>(v));
  }

  void SetLinkParam(CcParam param, int linkId, double value) override {
    const int l = model_.LinkIndexOfId(linkId);
    if (l < 0) return;
    const S v = static_cast<S>(value);
    switch (param) {
      case CcParam::kStiffness:
        model_.SetStiffness(l, v);
        break;
      case CcParam::kDamping:
        model_.SetDamping(l, v);
        break;
      case CcParam::kRestLength:
        model_.SetRestLength(l, v);
        break;
      case CcParam::kTonic:
        break;
    }
  }

  void Grab(int massId) override { model_.GrabMass(model_.MassIndexOfId(massId)); }
  bool GrabAt(const double* point) override {
    for (int a = 0; a < model_.Dims(); ++a) point_[a] = static_cast<S>(point[a]);
    return model_.Grab(point_) >= 0;
  }
  void MoveGrab(const double* point) override {
    for (int a = 0; a < model_.Dims(); ++a) point_[a] = static_cast<S>(point[a]);
    model_.MoveGrab(point_);
  }
  void Release() override { model_.Release(); }
  int GrabbedId() const override {
    const int g = model_.Grabbed();
    return g < 0 ? -1 : model_.MassId(g);
  }
  std::uint64_t GuardEvents() const override { return model_.GuardEvents(); }
  std::unique_ptr<Physics> Clone() const override { return std::make_unique<PhysicsOf>(*this); }
  std::unique_ptr<Physics> CloneAtLoad() const override {
    auto copy = std::make_unique<PhysicsOf>(*this);
    // A fresh model, not an assignment into this one: that would keep the names this copy
    // interned since load, among them those of edits refused here (for room, or cancelled),
    // which the live model never met; the next new name would then take another id here
    // than live, and be refused there (issue 28's H09).
    copy->model_ = Model<S>::CopyWithRoom(load_->Get(), model_.Capacities());
    if (model_.IntegratorScratchReserved()) copy->model_.ReserveIntegratorScratch();
    copy->cursor_ = 0;
    return copy;
  }

  std::function<std::unique_ptr<Physics>()> CloneAtLoadLater() const override {
    return [load = load_, schedule = schedule_, room = model_.Capacities(),
            scratch = model_.IntegratorScratchReserved()]() -> std::unique_ptr<Physics> {
      return std::make_unique<PhysicsOf>(load, schedule, room, scratch);
    };
  }

  void Apply(MsdProgram& program) noexcept override {
    for (const MsdOp& op : program.ops) {
      const MsdResult r = ApplyMsdOp(model_, op, program, nullptr);
      if (r == MsdResult::kRestore) Reset();
      counters_.Count(r);
    }
  }
  void Reset() noexcept override {
    // Assigned within capacity: every array of the model at load is at most as large as the
    // live one's (names, elements and plan only grow from load), so nothing allocates. The
    // state at load is there: made at load, or by the edit copy that prepared this reset.
    if (const Model<S>* atLoad = load_->Ready()) model_ = *atLoad;
  }
  bool StateAtLoadMade() const noexcept override { return load_->Ready() != nullptr; }
  const MsdCounters& MessageCounters() const override { return counters_; }
  void Answer(const MsdOp& op, MsdAnswerSink& sink) noexcept override {
    if (op.verb != MsdVerb::kGet && op.verb != MsdVerb::kList && op.verb != MsdVerb::kInfos) return;
    MsdProgram none;  // a get adopts nothing (empty vectors allocate nothing)
    ApplyMsdOp(model_, op, none, &sink);
  }

  void Resolve(const MsdMessage& message, MsdProgram& program) override {
    ResolveMsdMessage(model_, message, program);
  }
  void CatchUp(std::int64_t tick) override {
    schedule_->RunOnCopy(model_, cursor_, tick, [this] { Reset(); });
  }
  void ResolveIds(const MsdRef& ref, bool links, std::vector<int>& ids) const override {
    msd::ResolveIds(model_, ref, links, links ? "l" : "m", ids);
  }
  std::uint64_t StructureVersion() const override { return model_.StructureVersion(); }
  bool ScheduleChangesStructure(std::int64_t from, std::int64_t to) const override {
    return schedule_->StructuralBetween(from, to);
  }
  void CompilePlan(TickPlan& plan, std::size_t linkCapacity,
                   std::size_t massCapacity) const override {
    model_.CompilePlan(plan, linkCapacity, massCapacity);
  }
  std::size_t LinkCapacity() const override { return model_.LinkCapacity(); }
  std::size_t MassCapacity() const override { return model_.MassCapacity(); }
  std::size_t Elements() const override {
    return static_cast<std::size_t>(model_.MassCount()) +
           static_cast<std::size_t>(model_.LinkCount());
  }
  bool InstallPlan(TickPlan& plan) override { return model_.InstallPlan(plan); }

  std::string LoadThreadsNote() override {
    return ThreadsNote(threadsAsked_, model_.ThreadsUsed(), model_.MassCount() + model_.LinkCount(),
                       model_.Integrator() == IntegratorKind::kMsd);
  }
  std::vector<std::string> StabilityWarnings() const override {
    return SummariseStability(model_, tickRate_);  // one line a link group
  }
  void Snapshot(SceneSnapshot& out, std::span<const float> colourById) const override {
    FillSnapshot(model_, colourById, out);
  }

 private:
  double Mass(int massId, int axis, int what) const {
    const int m = model_.MassIndexOfId(massId);
    if (m < 0 || axis < 0 || axis >= model_.Dims()) return 0.0;
    return what == 0   ? model_.Position(m, axis)
           : what == 1 ? model_.Speed(m, axis)
                       : model_.Force(m, axis);
  }

  std::unique_ptr<WidePhysics> MakeWide(int lanes, std::string* why) const override {
    if (!schedule_->Program().ops.empty()) {
      if (why) *why = "the script schedules messages";
      return nullptr;
    }
    return MakeWidePhysics<S>(load_->Get(), lanes, why);
  }

  // The scene's model as loaded: masses, links, walls, the script's load-time messages, then
  // the names, tables and room its schedule needs (resolved by a dry run into `schedule`:
  // nothing it runs allocates) and the tick's plan (not on the audio thread's first tick).
  static Model<S> LoadModel(const SceneDef& def, std::shared_ptr<MsdSchedule>* schedule) {
    Model<S> model =
        BuildSceneModel<S>(def, def.integrator, def.substeps, def.reserveMasses, def.reserveLinks);
    static const MsdScript kNoScript;
    *schedule = std::make_shared<MsdSchedule>(def.script ? *def.script : kNoScript, model,
                                              def.reserveMasses, def.reserveLinks);
    model.PreparePlan();
    return model;
  }

  // The script's `at` ops, resolved at load. The live model runs them through the
  // schedule's own cursor; a copy (the control thread's) follows through cursor_. Before
  // model_: the first constructor makes both at once.
  std::shared_ptr<MsdSchedule> schedule_;
  Model<S> model_;
  double tickRate_;                     // ticks per second; 0: set by the host (ticks_every)
  std::shared_ptr<LoadState<S>> load_;  // the state at load, for reset
  std::size_t cursor_ = 0;
  MsdCounters counters_;
  std::vector<S> point_;
  // The live model's threads (a copy has none: Model's copy leaves them out).
  std::shared_ptr<TickThreads> threads_;
  int threadsAsked_ = 1;
};

std::atomic<int> gThreadsOverride{0};

}  // namespace

void SetThreadsOverride(int threads) {
  gThreadsOverride.store(threads);
}

int ThreadsFor(const SceneDef& def) {
  const int forced = gThreadsOverride.load();
  return forced > 0 ? forced : def.threads;
}

std::string ThreadsNote(int asked, int used, int elements, bool reportScheme) {
  if (asked <= 1) return {};
  const std::string size = std::to_string(elements) + " elements";
  if (used > 1)
    return "threads: " + std::to_string(used) + " threads tick the model (" + size + ")";
  if (!reportScheme)
    return "threads: " + std::to_string(asked) +
           " asked, the model is ticked on one thread: threads tick the report's scheme "
           "(integrator = \"msd\") only";
  return "threads: " + std::to_string(asked) +
         " asked, the model is ticked on one thread: " + size + " is under the " +
         std::to_string(Model<double>::kMinThreadedElements) +
         " where a second thread gains more than its barriers cost (docs/performance.md)";
}

std::unique_ptr<Physics> MakePhysics(const SceneDef& def, std::shared_ptr<const void> keepAlive) {
  if (def.doublePrecision) return std::make_unique<PhysicsOf<double>>(def, std::move(keepAlive));
  return std::make_unique<PhysicsOf<float>>(def, std::move(keepAlive));
}

}  // namespace msd
