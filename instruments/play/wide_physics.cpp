#include "instruments/play/wide_physics.h"

#include <vector>

#include "engine/wide_model.h"

namespace msd {

namespace {

template <typename S>
class WideLane final : public ModelAccess {
 public:
  WideLane(WideModel<S>& wide, int lane) : wide_(&wide), lane_(lane) {}
  int Dims() const override { return wide_->Dims(); }
  double MassValue(int massId, int axis, int what) const override {
    int index = -1;
    return MassValueAt(index, massId, axis, what);
  }
  double MassValueAt(int& index, int massId, int axis, int what) const override {
    const Model<S>& ids = wide_->AtLoad();
    if (index < 0 || index >= ids.MassCount() || ids.MassId(index) != massId)
      index = ids.MassIndexOfId(massId);
    if (index < 0 || axis < 0 || axis >= wide_->Dims()) return 0.0;
    return what == 0   ? wide_->Position(lane_, index, axis)
           : what == 1 ? wide_->Speed(lane_, index, axis)
                       : wide_->Force(lane_, index, axis);
  }
  void AddForce(int massId, int axis, double f) override {
    if (const int m = Index(massId, axis); m >= 0) wide_->AddForce(lane_, m, axis, S(f));
  }
  void SetPosition(int massId, int axis, double x) override {
    if (const int m = Index(massId, axis); m >= 0) wide_->SetPosition(lane_, m, axis, S(x));
  }
  void SetSpeed(int massId, int axis, double v) override {
    if (const int m = Index(massId, axis); m >= 0) wide_->SetSpeed(lane_, m, axis, S(v));
  }
  void SetLinkParam(CcParam param, int linkId, double value) override {
    const int l = wide_->AtLoad().LinkIndexOfId(linkId);
    if (l < 0) return;
    if (param == CcParam::kStiffness)
      wide_->SetStiffness(lane_, l, static_cast<S>(value));
    else if (param == CcParam::kDamping)
      wide_->SetDamping(lane_, l, static_cast<S>(value));
    else if (param == CcParam::kRestLength)  // shared by the lanes (WideModel::SetRestLength)
      wide_->SetRestLength(l, static_cast<S>(value));
  }

 private:
  int Index(int massId, int axis) const {
    if (axis < 0 || axis >= wide_->Dims()) return -1;
    return wide_->AtLoad().MassIndexOfId(massId);
  }
  WideModel<S>* wide_;
  int lane_;
};

template <typename S>
class WidePhysicsOf final : public WidePhysics {
 public:
  WidePhysicsOf(const Model<S>& atLoad, int lanes) : wide_(atLoad, lanes) {
    for (int i = 0; i < lanes; ++i) lanes_.emplace_back(wide_, i);
  }
  int Lanes() const override { return wide_.Lanes(); }
  int GroupLanes() const override { return WideModel<S>::kGroup; }
  void ResetLane(int lane) noexcept override { wide_.ResetLane(lane); }
  void Step(std::uint64_t groups) noexcept override { wide_.Step(groups); }
  ModelAccess& Lane(int lane) noexcept override { return lanes_[lane]; }
  const char* IsaName() const override { return WideIsaName(wide_.Isa()); }
  std::uint64_t GuardEvents(int lane) const override { return wide_.GuardEvents(lane); }

 private:
  WideModel<S> wide_;
  std::vector<WideLane<S>> lanes_;
};

}  // namespace

template <typename S>
std::unique_ptr<WidePhysics> MakeWidePhysics(const Model<S>& atLoad, int lanes, std::string* why) {
  if (!WideModel<S>::Supports(atLoad, why)) return nullptr;
  return std::make_unique<WidePhysicsOf<S>>(atLoad, lanes);
}
template std::unique_ptr<WidePhysics> MakeWidePhysics<float>(const Model<float>&, int,
                                                             std::string*);
template std::unique_ptr<WidePhysics> MakeWidePhysics<double>(const Model<double>&, int,
                                                              std::string*);

}  // namespace msd
