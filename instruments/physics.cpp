#include "instruments/physics.h"

#include "engine/descriptors.h"
#include "engine/stability.h"
#include "instruments/msd_edit.h"
#include "instruments/scene_model.h"
#include "instruments/snapshot_fill.h"

namespace msd {

namespace {

template <typename S>
class PhysicsOf final : public Physics {
 public:
  explicit PhysicsOf(const SceneDef& def)
      : model_(BuildSceneModel<S>(def, def.integrator, def.substeps)),
        script_(def.script ? &*def.script : nullptr) {
    // Room for every mass and link a scheduled message may name, so only creation messages
    // allocate when they run (on the audio thread, live).
    if (script_)
      schedule_.emplace(*script_, std::max(model_.MassCapacity(), model_.LinkCapacity()) + 64);
    model_.PreparePlan();  // not on the audio thread's first tick
    point_.resize(def.dims);
  }

  int Dims() const override { return model_.Dims(); }
  void BeforeTick(std::int64_t tick) override {
    if (schedule_) schedule_->Before(model_, tick);
  }
  void Step() override { model_.Step(); }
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

  void AddForce(int massId, int axis, double f) override {
    const int m = model_.MassIndexOfId(massId);
    if (m >= 0 && axis < model_.Dims()) model_.AddForce(m, axis, static_cast<S>(f));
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
  std::uint64_t GuardEvents() const override { return model_.GuardEvents(); }
  std::unique_ptr<Physics> Clone() const override { return std::make_unique<PhysicsOf>(*this); }

  void ResolveEdit(const std::string& message, std::vector<EditOp>& ops) const override {
    ResolveMsdEdit(model_, message, ops);
  }
  void CompilePlan(TickPlan& plan, std::size_t linkCapacity,
                   std::size_t massCapacity) const override {
    model_.CompilePlan(plan, linkCapacity, massCapacity);
  }
  std::size_t LinkCapacity() const override { return model_.LinkCapacity(); }
  std::size_t MassCapacity() const override { return model_.MassCapacity(); }

  void ApplyEdit(const std::vector<EditOp>& ops, void* sideTable) override {
    bool swapped = false;
    for (const EditOp& op : ops) {
      const S v = static_cast<S>(op.value);
      switch (op.kind) {
        case EditOp::Kind::kSetLinkKind: {
          const auto kind = static_cast<LinkKind>(static_cast<int>(op.value));
          if (!sideTable) {
            model_.SetLinkKind(op.index, kind,
                               std::span<const double>(op.direction.data(), model_.Dims()));
            break;
          }
          if (!swapped)  // the copy's table holds every op's row already
            model_.SwapSideTable(*static_cast<typename Model<S>::SideTable*>(sideTable));
          swapped = true;
          model_.SetLinkKindFromSideTable(op.index, kind);
          break;
        }
        case EditOp::Kind::kSetPower:
          model_.SetPower(op.index, v);
          break;
        case EditOp::Kind::kSetMinLength:
          model_.SetMinLength(op.index, v);
          break;
        case EditOp::Kind::kSetMaxLength:
          model_.SetMaxLength(op.index, v);
          break;
        case EditOp::Kind::kSetGroundDamping:
          model_.SetGroundDamping(op.index, v);
          break;
        case EditOp::Kind::kSetMobile:
          model_.SetMobile(op.index, op.value != 0.0);
          break;
        case EditOp::Kind::kDeleteMass:
          model_.DeleteMass(op.index);
          break;
        case EditOp::Kind::kDeleteLink:
          model_.DeleteLink(op.index);
          break;
      }
    }
  }
  bool InstallPlan(TickPlan& plan) override { return model_.InstallPlan(plan); }
  std::shared_ptr<void> CopySideTable() const override {
    auto table = std::make_shared<typename Model<S>::SideTable>();
    model_.CopySideTable(*table);
    return table;
  }

  std::vector<std::string> StabilityWarnings() const override {
    std::vector<std::string> out;
    for (const auto& w : CheckStability(model_)) out.push_back(w.text);
    return out;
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

  Model<S> model_;
  const MsdScript* script_;
  std::optional<MsdSchedule> schedule_;
  std::vector<S> point_;
};

}  // namespace

std::unique_ptr<Physics> MakePhysics(const SceneDef& def) {
  if (def.doublePrecision) return std::make_unique<PhysicsOf<double>>(def);
  return std::make_unique<PhysicsOf<float>>(def);
}

}  // namespace msd
