// The Model's flock (engine/flock.h): its setup, and the tick's first stage, which removes
// the links of the tick before and links each bird to its nearest visible birds.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/model.h"

namespace msd {

template <typename S>
void Model<S>::SetFlock(const FlockDef& def, std::span<const int> birds,
                        std::string_view linkName) {
  if (flock_.active) throw std::invalid_argument("a model has at most one flock");
  if (dims_ < 2) throw std::invalid_argument("a flock needs dims >= 2");
  if (def.neighbours < 1 || def.neighbours > kMaxFlockNeighbours)
    throw std::invalid_argument("flock neighbours must be 1 to " +
                                std::to_string(kMaxFlockNeighbours));
  const double values[] = {def.fieldOfViewDegrees, def.range,    def.stiffness, def.damping,
                           def.restLength,         def.cohesion, def.alignment, def.separation};
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("flock parameters must be finite");
  if (!(def.separationSoftening > 0) ||
      !std::isfinite(def.separationSoftening * def.separationSoftening))
    throw std::invalid_argument("flock separation softening must be > 0 (and its square finite)");
  if (def.fieldOfViewDegrees < 0 || def.fieldOfViewDegrees > 360)
    throw std::invalid_argument("flock field of view must be 0 to 360 degrees");
  for (size_t i = 0; i < birds.size(); ++i)
    if (birds[i] < 0 || birds[i] >= MassCount() || (i > 0 && birds[i] <= birds[i - 1]))
      throw std::invalid_argument("flock birds must be existing masses, in increasing order");
  const long long room = static_cast<long long>(birds.size()) * def.neighbours;
  if (static_cast<long long>(LinkCount()) + room >= (1LL << kSegmentShift) ||
      room >= kFlockLinkIdBase)
    throw std::invalid_argument("too many links");
  flock_.def = def;
  flock_.linkNameId = dir_.names_.Intern(linkName);
  flock_.birds.assign(birds.begin(), birds.end());
  const size_t rows = birds.size() * static_cast<size_t>(dims_);
  flock_.pos.assign(rows, S(0));
  flock_.heading.assign(rows, S(0));
  flock_.search.Size(static_cast<int>(birds.size()), dims_, def.neighbours, def.fieldOfViewDegrees,
                     def.range);
  const Capacity structure = Capacities();  // before the flock's room is counted
  flockRoom_ = static_cast<int>(room);
  flock_.active = true;
  ReserveCapacity(structure);  // the structure's room plus the flock's
}

template <typename S>
void Model<S>::ForgetFlockBird(int mass) noexcept {
  if (!flock_.active) return;
  auto& b = flock_.birds;
  b.erase(std::remove(b.begin(), b.end(), mass), b.end());  // in place: no allocation
  for (int& m : b) m -= (m > mass);
}

template <typename S>
void Model<S>::AppendFlockLink(int bird1, int bird2, S h) noexcept {
  const int i1 = flock_.birds[static_cast<size_t>(bird1)];
  const int i2 = flock_.birds[static_cast<size_t>(bird2)];
  const size_t r1 = static_cast<size_t>(bird1) * dims_, r2 = static_cast<size_t>(bird2) * dims_;
  // L[n] from the positions, L[n-1] from one step back along the speeds: the link's damping
  // (eq. 4.10) sees the pair's motion at its first tick as if it had been there before.
  S sq = 0, sqPrev = 0;
  for (int a = 0; a < dims_; ++a) {
    const S d = flock_.pos[r1 + a] - flock_.pos[r2 + a];
    const S dv = flock_.heading[r1 + a] - flock_.heading[r2 + a];
    sq += d * d;
    sqPrev += (d - dv * h) * (d - dv * h);
  }
  const auto& def = flock_.def;
  m1_.push_back(i1);
  m2_.push_back(i2);
  kind_.push_back(LinkKind::kPlain);
  k_.push_back(static_cast<S>(def.stiffness));
  d_.push_back(static_cast<S>(def.damping));
  d2_.push_back(S(0));
  p_.push_back(S(1));
  lMin_.push_back(S(0));
  lMax_.push_back(std::numeric_limits<S>::infinity());
  l0_.push_back(static_cast<S>(def.restLength));
  prevL_.push_back(std::sqrt(sqPrev));
  isLinear_.push_back(1);  // plain, P = 1, no limits, no ground damping
  dir_.linkId_.push_back(kFlockLinkIdBase + flockLinks_);
  dir_.linkName_.push_back(flock_.linkNameId);
  ++flockLinks_;
}

template <typename S>
void Model<S>::SteerFlock() noexcept {
  // Boids (docs/design.md): towards the centre of the birds seen, towards their mean
  // velocity, and away from each of them by d/(|d|² + eps²): 1/distance far off, softened
  // near, so at most s/(2 eps) however close two birds come. Added to the tick's message forces.
  const auto& search = flock_.search;
  const auto& def = flock_.def;
  const S coh = static_cast<S>(def.cohesion), ali = static_cast<S>(def.alignment),
          sep = static_cast<S>(def.separation);
  const S eps2 = static_cast<S>(def.separationSoftening * def.separationSoftening);
  for (int i = 0; i < search.Birds(); ++i) {
    const int n = search.ChosenCount(i);
    if (n == 0) continue;
    const size_t ri = static_cast<size_t>(i) * dims_;
    const size_t row = Row(flock_.birds[static_cast<size_t>(i)]);
    S f[kMaxDims] = {};
    for (int c = 0; c < n; ++c) {
      const size_t rj = static_cast<size_t>(search.Chosen(i)[c]) * dims_;
      S d2 = 0;
      for (int a = 0; a < dims_; ++a) {
        const S d = flock_.pos[ri + a] - flock_.pos[rj + a];
        d2 += d * d;
      }
      for (int a = 0; a < dims_; ++a) {
        const S d = flock_.pos[ri + a] - flock_.pos[rj + a];
        f[a] += coh * -d + ali * (flock_.heading[rj + a] - flock_.heading[ri + a]);
        f[a] += sep * d / (d2 + eps2);
      }
    }
    for (int a = 0; a < dims_; ++a) ext_[row + a] += f[a] / static_cast<S>(n);
  }
  extPending_ = true;
}

template <typename S>
void Model<S>::RelinkFlock() noexcept {
  // The links of the tick before go: they are the last links.
  const size_t keep = static_cast<size_t>(LinkCount() - flockLinks_);
  for (auto* v : {&m1_, &m2_, &dir_.linkId_}) v->resize(keep);
  for (auto* v : {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_}) v->resize(keep);
  kind_.resize(keep);
  isLinear_.resize(keep);
  dir_.linkName_.resize(keep);
  flockLinks_ = 0;
  const int n = static_cast<int>(flock_.birds.size());
  for (int i = 0; i < n; ++i) {
    const int m = flock_.birds[static_cast<size_t>(i)];
    for (int a = 0; a < dims_; ++a) {
      flock_.pos[static_cast<size_t>(i) * dims_ + a] = pos_[Row(m) + a];
      flock_.heading[static_cast<size_t>(i) * dims_ + a] = Speed(m, a);
    }
  }
  flock_.search.Find(n, flock_.pos.data(), flock_.heading.data());
  const S h = S(1) / static_cast<S>(substeps_);
  const size_t room = keep + static_cast<size_t>(flockRoom_);
  for (int i = 0; i < n; ++i) {
    const int* chosen = flock_.search.Chosen(i);
    for (int c = 0; c < flock_.search.ChosenCount(i); ++c) {
      const int j = chosen[c];
      // A pair chosen from both sides is one link: the lower bird's.
      if (j < i && flock_.search.Chose(j, i)) continue;
      if (m1_.size() >= room || m1_.size() >= m1_.capacity()) continue;  // never past the room
      AppendFlockLink(i, j, h);
    }
  }
  if (flock_.def.rule == FlockDef::Rule::kBoids) SteerFlock();
  MarkStructureChanged(StructureChange::kFlockRelink, tick_);
}

template void Model<float>::SetFlock(const FlockDef&, std::span<const int>, std::string_view);
template void Model<double>::SetFlock(const FlockDef&, std::span<const int>, std::string_view);
template void Model<float>::ForgetFlockBird(int) noexcept;
template void Model<double>::ForgetFlockBird(int) noexcept;
template void Model<float>::AppendFlockLink(int, int, float) noexcept;
template void Model<double>::AppendFlockLink(int, int, double) noexcept;
template void Model<float>::SteerFlock() noexcept;
template void Model<double>::SteerFlock() noexcept;
template void Model<float>::RelinkFlock() noexcept;
template void Model<double>::RelinkFlock() noexcept;

}  // namespace msd
