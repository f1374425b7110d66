#include "engine/wide_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "engine/denormals.h"
#include "engine/sum_squares.h"

namespace msd {

bool WideIsaAvailable(WideIsa isa) {
  if (WideTickFor<double>(isa, 3) == nullptr) return false;
  switch (isa) {
    case WideIsa::kBaseline:
      return true;
#if defined(__x86_64__) && defined(__GNUC__)
    case WideIsa::kAvx2:
      return __builtin_cpu_supports("avx2");
    case WideIsa::kAvx512:
      return __builtin_cpu_supports("avx512f");
#else
    default:
      return false;
#endif
  }
  return false;
}

WideIsa BestWideIsa() {
  const char* forced = std::getenv("MSD_KERNEL_ISA");
  if (forced && std::string_view(forced) == "baseline") return WideIsa::kBaseline;
  for (WideIsa isa : {WideIsa::kAvx512, WideIsa::kAvx2})
    if (WideIsaAvailable(isa)) return isa;
  return WideIsa::kBaseline;
}

const char* WideIsaName(WideIsa isa) {
  return isa == WideIsa::kAvx512 ? "avx512" : isa == WideIsa::kAvx2 ? "avx2" : "baseline";
}

template <typename S>
bool WideModel<S>::Supports(const Model<S>& model, std::string* why) {
  auto no = [why](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  if (model.Integrator() != IntegratorKind::kMsd || model.Substeps() != 1)
    return no("not the report's scheme with one substep");
  if (model.Dims() < 1 || model.Dims() > 3) return no("more than 3 axes");
  if (model.Grabbed() >= 0) return no("a mass is grabbed");
  for (int l = 0; l < model.LinkCount(); ++l) {
    if (model.Links().Kind(l) != LinkKind::kPlain) return no("a link that is not plain");
    if (model.Links().Power(l) != S(1)) return no("a link with P != 1");
    if (model.Links().GroundDamping(l) != S(0)) return no("a link with ground damping");
    if (model.Links().Mass1(l) == model.Links().Mass2(l)) return no("a link from a mass to itself");
  }
  return true;
}

template <typename S>
WideModel<S>::WideModel(const Model<S>& atLoad, int lanes)
    : atLoad_(atLoad),
      lanes_(std::max(lanes, 1)),
      groups_((lanes_ + kGroup - 1) / kGroup),
      dims_(atLoad.Dims()),
      masses_(atLoad.MassCount()),
      links_(atLoad.LinkCount()),
      guardLimit_(atLoad.GuardLimit()) {
  std::string why;
  if (!Supports(atLoad, &why)) throw std::invalid_argument("wide model: " + why);
  if (groups_ > 64) throw std::invalid_argument("wide model: more than 64 groups of lanes");
  linksOfMass_.resize(masses_);
  for (int l = 0; l < links_; ++l) {
    m1_.push_back(atLoad.Links().Mass1(l));
    m2_.push_back(atLoad.Links().Mass2(l));
    l0_.push_back(atLoad.Links().RestLength(l));
    lMin_.push_back(atLoad.Links().MinLength(l));
    lMax_.push_back(atLoad.Links().MaxLength(l));
    loadK_.push_back(atLoad.Links().Stiffness(l));
    loadD_.push_back(atLoad.Links().Damping(l));
    loadPrevL_.push_back(atLoad.Links().PreviousLength(l));
    linksOfMass_[m1_.back()].push_back(l);
    linksOfMass_[m2_.back()].push_back(l);
  }
  linkFresh_.assign(links_, 0);
  for (int i = 0; i < masses_; ++i) {
    if (linksOfMass_[i].empty()) {
      linkFresh_.clear();
      break;
    }
  }
  for (int i = 0; i < masses_ && !linkFresh_.empty(); ++i) {
    const int first = linksOfMass_[i].front();  // the lists are in link order
    linkFresh_[first] |= m1_[first] == i ? 1 : 2;
  }
  for (int i = 0; i < masses_; ++i) {
    mobile_.push_back(atLoad.Masses().IsMobile(i) ? 1 : 0);
    invMass_.push_back(atLoad.Masses().IsMobile(i) ? S(1) / atLoad.Masses().Mass(i) : S(0));
    for (int c = 0; c < dims_; ++c) {
      rest_.push_back(atLoad.Masses().RestPosition(i, c));
      loadPos_.push_back(atLoad.Masses().Position(i, c));
      loadPrev_.push_back(atLoad.Masses().PreviousPosition(i)[c]);
      loadForce_.push_back(atLoad.Masses().Force(i, c));
      loadExt_.push_back(atLoad.Masses().PendingForces()[static_cast<std::size_t>(i) * dims_ + c]);
    }
  }
  loadExtPending_ = atLoad.Masses().ForcePending();
  for (int c = 0; c < dims_; ++c) {
    wallMin_.push_back(atLoad.WallMin(c));
    wallMax_.push_back(atLoad.WallMax(c));
    for (int j = 0; j < kGroup; ++j) {
      laneWallMin_.push_back(wallMin_.back());
      laneWallMax_.push_back(wallMax_.back());
    }
  }
  const std::size_t stateRows = static_cast<std::size_t>(groups_) * masses_ * dims_ * kGroup;
  const std::size_t linkRows = static_cast<std::size_t>(groups_) * links_ * kGroup;
  for (auto* v : {&posA_, &posB_, &force_, &ext_}) v->assign(stateRows, S(0));
  for (auto* v : {&k_, &d_, &prevL_}) v->assign(linkRows, S(0));
  extPending_.assign(groups_, 0);
  guardEvents_.assign(lanes_, 0);
  const std::size_t block = static_cast<std::size_t>(masses_) * dims_ * kGroup;
  for (int g = 0; g < groups_; ++g) {
    pos_.push_back(posA_.data() + g * block);
    prev_.push_back(posB_.data() + g * block);
  }
  for (int lane = 0; lane < groups_ * kGroup; ++lane) ResetLane(lane);
  SetIsa(BestWideIsa());
}

template <typename S>
bool WideModel<S>::SetIsa(WideIsa isa) {
  if (!WideIsaAvailable(isa)) return false;
  isa_ = isa;
  tick_ = WideTickFor<S>(isa, dims_);
  return true;
}

template <typename S>
void WideModel<S>::ResetLane(int lane) noexcept {
  const int g = Group(lane);
  const std::size_t base = GroupBase(lane);
  for (int i = 0; i < masses_; ++i)
    for (int c = 0; c < dims_; ++c) {
      const std::size_t row = static_cast<std::size_t>(i) * dims_ + c, at = At(lane, i, c);
      pos_[g][at] = loadPos_[row];
      prev_[g][at] = loadPrev_[row];
      force_[base + at] = loadForce_[row];
      ext_[base + at] = loadExt_[row];
    }
  extPending_[g] |= loadExtPending_ ? 1 : 0;
  for (int l = 0; l < links_; ++l) {
    const std::size_t at = LinkAt(lane, l);
    k_[at] = loadK_[l];
    d_[at] = loadD_[l];
    prevL_[at] = loadPrevL_[l];
  }
}

template <typename S>
void WideModel<S>::Step(std::uint64_t groups) noexcept {
  const ScopedFlushDenormals flush;  // as Model::Step: the same bits need the same mode
  WideRows<S> rows;
  rows.dims = dims_;
  rows.masses = masses_;
  rows.links = links_;
  rows.m1 = m1_.data();
  rows.m2 = m2_.data();
  rows.l0 = l0_.data();
  rows.lMin = lMin_.data();
  rows.lMax = lMax_.data();
  rows.invMass = invMass_.data();
  rows.mobile = mobile_.data();
  rows.wallMin = wallMin_.data();
  rows.wallMax = wallMax_.data();
  rows.laneWallMin = laneWallMin_.data();
  rows.laneWallMax = laneWallMax_.data();
  rows.guardLimit = guardLimit_;
  const std::size_t block = static_cast<std::size_t>(masses_) * dims_ * kGroup;
  const std::size_t linkBlock = static_cast<std::size_t>(links_) * kGroup;
  for (int g = 0; g < groups_; ++g) {
    if (!(groups >> g & 1)) continue;
    rows.pos = pos_[g];
    rows.prev = prev_[g];
    rows.force = force_.data() + g * block;
    rows.ext = ext_.data() + g * block;
    rows.fresh = !extPending_[g] && !linkFresh_.empty() ? linkFresh_.data() : nullptr;
    rows.k = k_.data() + g * linkBlock;
    rows.d = d_.data() + g * linkBlock;
    rows.prevL = prevL_.data() + g * linkBlock;
    const bool suspect = tick_(rows);
    std::swap(pos_[g], prev_[g]);
    if (extPending_[g]) {
      std::fill(ext_.begin() + g * block, ext_.begin() + (g + 1) * block, S(0));
      extPending_[g] = 0;
    }
    if (suspect) Guard(g);
  }
}

template <typename S>
void WideModel<S>::Guard(int group) {
  for (int j = 0; j < kGroup; ++j) {
    const int lane = group * kGroup + j;
    const std::size_t base = GroupBase(lane);
    for (int i = 0; i < masses_; ++i) {
      bool bad = false;
      for (int c = 0; c < dims_; ++c) bad |= !(std::abs(Position(lane, i, c)) <= guardLimit_);
      if (!bad) continue;
      // Contain: back to rest, no speed, no pending force (Model::Guard).
      for (int c = 0; c < dims_; ++c) {
        const std::size_t at = At(lane, i, c);
        pos_[group][at] = prev_[group][at] = rest_[static_cast<std::size_t>(i) * dims_ + c];
        ext_[base + at] = force_[base + at] = S(0);
      }
      ResetLinkLengths(lane, i);
      if (lane < lanes_) ++guardEvents_[lane];
    }
  }
}

template <typename S>
S WideModel<S>::LaneLength(int lane, int link) const {
  S d[3];
  for (int c = 0; c < dims_; ++c)
    d[c] = Position(lane, m1_[link], c) - Position(lane, m2_[link], c);
  return std::sqrt(SumSquares(d, dims_));  // Model::Length for a plain link
}

template <typename S>
void WideModel<S>::ResetLinkLengths(int lane, int mass) {
  for (int l : linksOfMass_[mass]) prevL_[LinkAt(lane, l)] = LaneLength(lane, l);
}

template <typename S>
S WideModel<S>::Speed(int lane, int mass, int axis) const {
  const std::size_t at = At(lane, mass, axis);
  return pos_[Group(lane)][at] - prev_[Group(lane)][at];  // (x[n] - x[n-1]) · substeps, 1
}

template <typename S>
void WideModel<S>::AddForce(int lane, int mass, int axis, S f) noexcept {
  if (!std::isfinite(f)) return;
  ext_[GroupBase(lane) + At(lane, mass, axis)] += f;
  extPending_[Group(lane)] = 1;
}

template <typename S>
void WideModel<S>::SetPosition(int lane, int mass, int axis, S x) noexcept {
  if (!std::isfinite(x)) return;
  const std::size_t at = At(lane, mass, axis);
  pos_[Group(lane)][at] = prev_[Group(lane)][at] = x;
  ResetLinkLengths(lane, mass);
}

template <typename S>
void WideModel<S>::SetSpeed(int lane, int mass, int axis, S v) noexcept {
  if (!std::isfinite(v) || !mobile_[mass]) return;
  const std::size_t at = At(lane, mass, axis);
  prev_[Group(lane)][at] = pos_[Group(lane)][at] - v / S(1);
}

template <typename S>
void WideModel<S>::SetStiffness(int lane, int link, S k) noexcept {
  if (std::isfinite(k)) k_[LinkAt(lane, link)] = k;
}

template <typename S>
void WideModel<S>::SetDamping(int lane, int link, S d) noexcept {
  if (std::isfinite(d)) d_[LinkAt(lane, link)] = d;
}

template class WideModel<float>;
template class WideModel<double>;

}  // namespace msd
