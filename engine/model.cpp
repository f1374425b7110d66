// Structure and messages of the Model. The tick itself is in step.cpp.
#include "engine/model.h"

#include "engine/erase_at.h"
#include "engine/huge_pages.h"
#include "engine/mass_def.h"
#include "engine/sum_squares.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace msd {

namespace {
template <typename V>  // std::vector<double> or Coordinates
bool AllFinite(const V& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
// The unit vector of v (n values) into u; false for a zero (or underflowing) or non-finite
// vector. When the plain sum of squares overflows (1e200 1e200), v is scaled by its largest
// value first.
template <typename S>
bool UnitVector(const double* v, int n, S* u) noexcept {
  double norm = 0;
  for (int a = 0; a < n; ++a) norm += v[a] * v[a];
  norm = std::sqrt(norm);
  if (std::isfinite(norm) && norm > 0) {
    for (int a = 0; a < n; ++a) u[a] = static_cast<S>(v[a] / norm);
    return true;
  }
  if (!(norm > 0)) return false;  // zero, NaN, or so small that its square underflows
  double big = 0;
  for (int a = 0; a < n; ++a) big = std::max(big, std::fabs(v[a]));
  if (!std::isfinite(big) || !(big > 0)) return false;
  double scaled = 0;
  for (int a = 0; a < n; ++a) scaled += (v[a] / big) * (v[a] / big);
  scaled = std::sqrt(scaled);
  for (int a = 0; a < n; ++a) u[a] = static_cast<S>((v[a] / big) / scaled);
  return true;
}
}  // namespace

template <typename S>
Model<S>::Model(int dims, IntegratorKind integrator, int substeps)
    : dims_(dims), integrator_(integrator), substeps_(substeps) {
  if (dims < 1 || dims > kMaxDims)
    throw std::invalid_argument("dims must be 1 to " + std::to_string(kMaxDims));
  if (substeps < 1) throw std::invalid_argument("substeps must be at least 1");
  wallMin_.assign(dims, static_cast<S>(-1e10));
  wallMax_.assign(dims, static_cast<S>(1e10));
  grabTarget_.assign(dims, S(0));
  grabFrom_.assign(dims, S(0));
  zeroDir_.assign(dims, S(0));
  // Below the default walls (±1e10): a mass thrown out must be caught before the walls
  // clamp it to a finite, harmless-looking 1e10.
  guardLimit_ = static_cast<S>(1e9);
  SetKernelIsa(BestKernelIsa());
  // MSD_GATHER_LAYOUT=off (or =on) forces the links' layout, to compare the two in one binary
  // (scripts/render_hashes.sh: the same bytes either way).
  if (const char* layout = std::getenv("MSD_GATHER_LAYOUT")) {
    const std::string_view v = layout;
    if (v == "off") gatherMode_ = GatherLayout::kOff;
    if (v == "on") gatherMode_ = GatherLayout::kOn;
  }
}

template <typename S>
bool Model<S>::SetKernelIsa(KernelIsa isa) {
  if (!KernelIsaAvailable(isa)) return false;
  isa_ = isa;
  kernels_ = isa == KernelIsa::kAvx512 ? Avx512Kernels<S>()
             : isa == KernelIsa::kAvx2 ? Avx2Kernels<S>()
                                       : BaselineKernels<S>();
  planDirty_ = true;  // the slot form's default follows the instruction set (SlotFormPays)
  return true;
}

template <typename S>
void Model<S>::SetIntegrator(IntegratorKind kind, int substeps) {
  if (substeps < 1) throw std::invalid_argument("substeps must be at least 1");
  // Carry the speed over: the velocity schemes keep v, the report's scheme keeps x[n-1].
  // Element by element, so no temporary row is needed.
  const bool wasVel = !vel_.empty();
  const S oldSubsteps = static_cast<S>(substeps_);
  integrator_ = kind;
  substeps_ = substeps;
  const S h = S(1) / static_cast<S>(substeps_);
  const size_t n = pos_.size();
  if (!wasVel) vel_.resize(n);  // the speeds, for a moment (within ReserveIntegratorScratch)
  for (size_t i = 0; i < n; ++i) {
    const S speed = wasVel ? vel_[i] : (pos_[i] - prev_[i]) * oldSubsteps;
    vel_[i] = speed;
    prev_[i] = pos_[i] - speed * h;
  }
  ResizeScratch();    // keeps vel_ (the speeds) for the velocity schemes, clears it otherwise
  planDirty_ = true;  // threads and the slot form tick the report's scheme only
}

template <typename S>
void Model<S>::ReserveIntegratorScratch() {
  scratchReserved_ = true;
  const size_t n = pos_.capacity();
  for (auto* v : {&vel_, &acc_, &x0_, &v0_, &kx_, &kv_}) v->reserve(n);
}

template <typename S>
bool Model<S>::IntegratorScratchReserved() const {
  const size_t n = pos_.size();
  for (auto* v : {&vel_, &acc_, &x0_, &v0_, &kx_, &kv_})
    if (v->capacity() < n) return false;
  return true;
}

template <typename S>
void Model<S>::ResizeScratch() {
  const size_t n = pos_.size();
  const bool velocityScheme = integrator_ == IntegratorKind::kSymplecticEuler ||
                              integrator_ == IntegratorKind::kVelocityVerlet ||
                              integrator_ == IntegratorKind::kRk4;
  if (velocityScheme) {
    vel_.resize(n, S(0));
    acc_.resize(n, S(0));
  } else {
    vel_.clear();
    acc_.clear();
  }
  const bool multiStage =
      integrator_ == IntegratorKind::kRk4 || integrator_ == IntegratorKind::kCentredDamping;
  x0_.resize(multiStage ? n : 0);
  v0_.resize(multiStage ? n : 0);
  kx_.resize(integrator_ == IntegratorKind::kRk4 ? n : 0);
  kv_.resize(integrator_ == IntegratorKind::kRk4 ? n : 0);
}

template <typename S>
void Model<S>::Reserve(int masses, int links) {
  const size_t rows = static_cast<size_t>(masses) * dims_;
  for (auto* v : {&pos_, &prev_, &ext_, &force_, &rest_}) v->reserve(rows);
  invMass_.reserve(masses);
  massValue_.reserve(masses);
  mobile_.reserve(masses);
  for (auto* v : {&m1_, &m2_}) v->reserve(links);
  linkPlan_.reserve(links);
  mobileRuns_.reserve(static_cast<size_t>(masses) + 1);
  fixedMasses_.reserve(masses);
  for (auto* v : {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_}) v->reserve(links);
  kind_.reserve(links);
  isLinear_.reserve(links);
  dir_.Reserve(static_cast<size_t>(masses), static_cast<size_t>(links));
  // Large rows are faulted in huge pages where the system allows it (engine/huge_pages.h).
  for (auto* v : {&pos_, &prev_, &ext_, &force_, &rest_, &invMass_, &massValue_})
    AdviseHugePages(*v);
  for (auto* v : {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_}) AdviseHugePages(*v);
  for (auto* v : {&m1_, &m2_, &fixedMasses_, &mobileRuns_}) AdviseHugePages(*v);
  AdviseHugePages(linkPlan_);
  AdviseHugePages(mobile_);
  AdviseHugePages(kind_);
  AdviseHugePages(isLinear_);
}

template <typename S>
void Model<S>::CheckMass(const MassDef& def) const {
  // Checked in the model's own precision: M and 1/M must both be finite and > 0 as S (1e-50
  // is 0 in float), and a position must lie within the guard's limit, which is where the
  // guard would put the mass back.
  const S mass = static_cast<S>(def.mass);
  if (!(mass > S(0)) || !std::isfinite(mass) || !std::isfinite(S(1) / mass))
    throw std::invalid_argument("mass M must be a finite number > 0 whose inverse is finite");
  if (!AllFinite(def.position)) throw std::invalid_argument("mass position must be finite");
  for (double x : def.position)
    if (!(std::abs(x) <= static_cast<double>(guardLimit_)))
      throw std::invalid_argument("mass position beyond the guard limit");
  if (static_cast<int>(def.position.size()) > dims_)
    throw std::invalid_argument("mass position has more values than dims");
}

template <typename S>
int Model<S>::AddMass(const MassDef& def) {
  CheckMass(def);
  return InsertMass(dir_.names_.Intern(def.name), def.mobile, static_cast<S>(def.mass),
                    def.position.data(), static_cast<int>(def.position.size()));
}

template <typename S>
int Model<S>::TryAddMass(const MassParams& params, const MassPlace& place) noexcept {
  const S mass = static_cast<S>(params.mass);
  const double* x = place.position;
  const int restoreId = place.restoreId;
  if (!(mass > S(0)) || !std::isfinite(mass) || !std::isfinite(S(1) / mass) || !x) return -1;
  for (int a = 0; a < dims_; ++a)
    if (!(std::abs(x[a]) <= static_cast<double>(guardLimit_))) return -1;
  if (restoreId >= 0 && (restoreId >= dir_.nextMassId_ || dir_.MassIndexOfId(restoreId) >= 0))
    return -1;
  if (place.nameId >= dir_.names_.Count() || !RoomForMass()) return -1;
  return InsertMass(place.nameId, params.mobile, mass, x, dims_, restoreId);
}

template <typename S>
bool Model<S>::RoomForMass() const {
  const size_t rows = pos_.size() + dims_;
  for (auto* v : {&pos_, &prev_, &rest_, &ext_, &force_})
    if (v->capacity() < rows) return false;
  if (dir_.massId_.capacity() < dir_.massId_.size() + 1 ||
      invMass_.capacity() < dir_.massId_.size() + 1 ||
      massValue_.capacity() < dir_.massId_.size() + 1 ||
      mobile_.capacity() < dir_.massId_.size() + 1 ||
      dir_.massName_.capacity() < dir_.massId_.size() + 1 ||
      dir_.massIndex_.Room() < dir_.massId_.size() + 1)
    return false;
  // The integrator's scratch rows that ResizeScratch will size for one more mass.
  for (auto* v : {&vel_, &acc_, &x0_, &v0_, &kx_, &kv_})
    if (!v->empty() && v->capacity() < rows) return false;
  const bool velocityScheme = integrator_ == IntegratorKind::kSymplecticEuler ||
                              integrator_ == IntegratorKind::kVelocityVerlet ||
                              integrator_ == IntegratorKind::kRk4;
  if (velocityScheme && (vel_.capacity() < rows || acc_.capacity() < rows)) return false;
  if ((integrator_ == IntegratorKind::kRk4 || integrator_ == IntegratorKind::kCentredDamping) &&
      (x0_.capacity() < rows || v0_.capacity() < rows))
    return false;
  if (integrator_ == IntegratorKind::kRk4 && (kx_.capacity() < rows || kv_.capacity() < rows))
    return false;
  return true;
}

template <typename S>
int Model<S>::InsertMass(std::uint32_t nameId, bool mobile, S mass, const double* x, int values,
                         int restoreId) {
  const int id = restoreId >= 0 ? restoreId : dir_.nextMassId_;
  // Creation numbers stay in increasing order: a mass made again goes back to its place.
  const auto at = static_cast<std::ptrdiff_t>(dir_.MassPlace(id));
  const std::ptrdiff_t row = at * dims_;
  S v[kMaxDims];
  for (int a = 0; a < dims_; ++a) v[a] = a < values ? static_cast<S>(x[a]) : S(0);
  for (auto* r : {&pos_, &prev_, &rest_}) r->insert(r->begin() + row, v, v + dims_);
  for (auto* r : {&ext_, &force_}) r->insert(r->begin() + row, static_cast<size_t>(dims_), S(0));
  if (!vel_.empty()) vel_.insert(vel_.begin() + row, static_cast<size_t>(dims_), S(0));
  massValue_.insert(massValue_.begin() + at, mass);
  invMass_.insert(invMass_.begin() + at, mobile ? S(1) / mass : S(0));
  mobile_.insert(mobile_.begin() + at, std::uint8_t(mobile ? 1 : 0));
  dir_.InsertMass(static_cast<size_t>(at), id, nameId);
  const int index = static_cast<int>(at);
  if (index + 1 < MassCount()) {  // the masses after it move up one index
    for (int& m : m1_) m += (m >= index);
    for (int& m : m2_) m += (m >= index);
    if (grabbed_ >= index) ++grabbed_;
    if (lastGuardMass_ >= index) ++lastGuardMass_;
  }
  ResizeScratch();
  MarkStructureChanged(StructureChange::kAddMass, static_cast<std::uint64_t>(id));
  return restoreId >= 0 ? id : dir_.nextMassId_++;
}

template <typename S>
int Model<S>::AddLink(const LinkDef& def) {
  const int i1 = dir_.MassIndexOfId(def.mass1), i2 = dir_.MassIndexOfId(def.mass2);
  if (i1 < 0 || i2 < 0) throw std::invalid_argument("link refers to an unknown mass");
  const double values[] = {def.stiffness, def.damping,   def.groundDamping,
                           def.power,     def.minLength, def.restLength};
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("link parameters must be finite");
  if (std::isnan(def.maxLength)) throw std::invalid_argument("Lmax must be a number");
  if (!AllFinite(def.direction)) throw std::invalid_argument("link direction must be finite");
  const bool oriented = def.kind == LinkKind::kTangential || def.kind == LinkKind::kNormal;
  S u[kMaxDims];
  std::fill_n(u, dims_, S(0));  // the dims_ values InsertLink reads, not all kMaxDims
  if (oriented) {
    if (static_cast<int>(def.direction.size()) != dims_)
      throw std::invalid_argument("an oriented link needs a vector of dims values");
    if (!UnitVector(def.direction.data(), dims_, u))
      throw std::invalid_argument("an oriented link needs a non-zero vector");
  }
  if (def.kind == LinkKind::kTable && !def.table)
    throw std::invalid_argument("a table link needs a force table");
  if (IsSignedKind(def.kind) &&
      (dims_ != 1 || (def.groundDamping != 0 && def.kind != LinkKind::kSignedClipped) ||
       (def.kind == LinkKind::kSigned && def.power != 1)))
    throw std::invalid_argument("a signed link is 1-D, with P = 1 and no ground damping");
  if (m1_.size() >= (size_t{1} << kSegmentShift) || dir_.nextLinkId_ >= kFlockLinkIdBase)
    throw std::invalid_argument("too many links");
  if (m1_.size() + 1 + static_cast<size_t>(flockRoom_ - flockLinks_) > m1_.capacity())
    Reserve(static_cast<int>(dir_.massId_.capacity()),
            static_cast<int>(std::max(m1_.capacity() * 3 / 2, m1_.size() + 1 + flockRoom_)));
  std::shared_ptr<const ForceTable> table;
  if (def.kind == LinkKind::kTable) table = dir_.tables_.Get(dir_.tables_.Intern(def.table));
  return InsertLink(dir_.names_.Intern(def.name), i1, i2, def, u, std::move(table));
}

template <typename S>
int Model<S>::TryAddLink(const LinkParams& params, const LinkPlace& place) noexcept {
  const int i1 = place.mass1, i2 = place.mass2;
  const LinkKind kind = params.kind;
  if (i1 < 0 || i2 < 0 || i1 >= MassCount() || i2 >= MassCount() ||
      place.nameId >= dir_.names_.Count())
    return -1;
  const double values[] = {params.stiffness, params.damping,   params.groundDamping,
                           params.power,     params.minLength, params.restLength};
  for (double v : values)
    if (!std::isfinite(v)) return -1;
  if (std::isnan(params.maxLength)) return -1;
  if (kind == LinkKind::kTable && place.tableId >= dir_.tables_.Count()) return -1;
  if (IsSignedKind(kind) &&
      (dims_ != 1 || (params.groundDamping != 0 && kind != LinkKind::kSignedClipped) ||
       (kind == LinkKind::kSigned && params.power != 1)))
    return -1;
  const int restoreId = place.restoreId;
  if (restoreId >= 0 && (restoreId >= dir_.nextLinkId_ || dir_.LinkIndexOfId(restoreId) >= 0))
    return -1;
  const bool oriented = kind == LinkKind::kTangential || kind == LinkKind::kNormal;
  S u[kMaxDims] = {};
  if (oriented) {
    if (place.direction == nullptr || !UnitVector(place.direction, dims_, u)) return -1;
  }
  if (!RoomForLink(kind != LinkKind::kPlain) || m1_.size() >= (size_t{1} << kSegmentShift) ||
      dir_.nextLinkId_ >= kFlockLinkIdBase)
    return -1;
  // A copy of a pointer the list holds: a reference count, no allocation.
  return InsertLink(place.nameId, i1, i2, params, u,
                    kind == LinkKind::kTable ? dir_.tables_.Get(place.tableId) : nullptr,
                    restoreId);
}

template <typename S>
bool Model<S>::RoomForLink(bool sideRow) const {
  // The flock's room is kept for its links: a new link may not take it.
  const size_t n = m1_.size() + 1 + static_cast<size_t>(flockRoom_ - flockLinks_);
  for (auto* v : {&m1_, &m2_, &dir_.linkId_})
    if (v->capacity() < n) return false;
  if (dir_.linkIndex_.Room() < n) return false;
  for (auto* v : {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_})
    if (v->capacity() < n) return false;
  if (kind_.capacity() < n || isLinear_.capacity() < n || dir_.linkName_.capacity() < n ||
      linkPlan_.capacity() < n)
    return false;
  if (sideRow && (sideLink_.capacity() < sideLink_.size() + 1 ||
                  sideDir_.capacity() < sideDir_.size() + dims_ ||
                  sideTable_.capacity() < sideTable_.size() + 1 ||
                  sideState_.capacity() < sideState_.size() + 1))
    return false;
  return true;
}

template <typename S>
int Model<S>::InsertLink(std::uint32_t nameId, int i1, int i2, const LinkParams& def, const S* u,
                         std::shared_ptr<const ForceTable> table, int restoreId) {
  const LinkKind kind = def.kind;
  const int id = restoreId >= 0 ? restoreId : dir_.nextLinkId_;
  // Creation numbers stay in increasing order: a link made again goes back to its place.
  const auto at = static_cast<std::ptrdiff_t>(dir_.LinkPlace(id));
  const int link = static_cast<int>(at);
  m1_.insert(m1_.begin() + at, i1);
  m2_.insert(m2_.begin() + at, i2);
  kind_.insert(kind_.begin() + at, kind);
  const S values[] = {static_cast<S>(def.stiffness),
                      static_cast<S>(def.damping),
                      static_cast<S>(def.groundDamping),
                      static_cast<S>(def.power),
                      static_cast<S>(def.minLength),
                      static_cast<S>(def.maxLength),
                      S(0),
                      S(0)};
  std::vector<S>* rows[] = {&k_, &d_, &d2_, &p_, &lMin_, &lMax_, &l0_, &prevL_};
  for (int r = 0; r < 8; ++r) rows[r]->insert(rows[r]->begin() + at, values[r]);
  for (int& l : sideLink_) l += (l >= link);  // the links after it move up one index
  if (kind != LinkKind::kPlain) {             // its row goes at its place in link order
    const auto side = static_cast<std::ptrdiff_t>(
        std::lower_bound(sideLink_.begin(), sideLink_.end(), link) - sideLink_.begin());
    sideLink_.insert(sideLink_.begin() + side, link);
    sideDir_.insert(sideDir_.begin() + side * dims_, u, u + dims_);
    sideTable_.insert(sideTable_.begin() + side,
                      kind == LinkKind::kTable ? std::move(table) : nullptr);
    sideState_.insert(sideState_.begin() + side, S(0));  // a series damper starts relaxed: e = 0
  }
  dir_.InsertLink(static_cast<size_t>(at), id, nameId);
  isLinear_.insert(isLinear_.begin() + at, std::uint8_t(2));  // neither group yet: Classify
  // L0 defaults to the length at creation, as in msd; L[n-1] starts there too, so a link
  // created at rest exerts no damping force on its first tick.
  const S length = Length(link);
  l0_[at] = def.hasRestLength ? static_cast<S>(def.restLength) : length;
  // A signed link's x[n-1] is the difference of the masses' previous positions, so that a
  // mass given a speed at load is damped from the first tick (mi.lib's initState of x1r).
  prevL_[at] = IsSignedKind(kind) ? prev_[Row(i1)] - prev_[Row(i2)] : length;
  Classify(link);
  // In creation-number order: a new link (numbers below kFlockLinkIdBase) lands before the
  // flock's links, which stay last.
  if (link + 1 < LinkCount())
    MarkStructureChanged(StructureChange::kInsertLink, static_cast<std::uint64_t>(id));
  return restoreId >= 0 ? id : dir_.nextLinkId_++;
}

template <typename S>
const ForceTable* Model<S>::Table(int link) const {
  if (kind_[link] != LinkKind::kTable) return nullptr;
  return sideTable_[static_cast<size_t>(SideIndex(link))].get();
}

template <typename S>
typename Model<S>::Capacity Model<S>::Capacities() const {
  // The flock's room is not the structure's: ReserveCapacity adds it back.
  const size_t flock = static_cast<size_t>(flockRoom_);
  return {dir_.massId_.capacity(), m1_.capacity() > flock ? m1_.capacity() - flock : 0,
          sideLink_.capacity(), dir_.names_.Capacity(), dir_.tables_.Capacity()};
}

template <typename S>
void Model<S>::ReserveCapacity(const Capacity& room) {
  Reserve(static_cast<int>(room.masses), static_cast<int>(room.links) + flockRoom_);
  sideLink_.reserve(room.sideRows);
  sideDir_.reserve(room.sideRows * dims_);
  sideTable_.reserve(room.sideRows);
  sideState_.reserve(room.sideRows);
  dir_.names_.Reserve(room.names);
  dir_.tables_.Reserve(room.tables);
  if (scratchReserved_) {
    ReserveIntegratorScratch();
    return;
  }
  // The scratch rows the current integrator sizes for each mass (ResizeScratch).
  const size_t n = pos_.capacity();
  const bool velocityScheme = integrator_ == IntegratorKind::kSymplecticEuler ||
                              integrator_ == IntegratorKind::kVelocityVerlet ||
                              integrator_ == IntegratorKind::kRk4;
  if (velocityScheme)
    for (auto* v : {&vel_, &acc_}) v->reserve(n);
  if (integrator_ == IntegratorKind::kRk4 || integrator_ == IntegratorKind::kCentredDamping)
    for (auto* v : {&x0_, &v0_}) v->reserve(n);
  if (integrator_ == IntegratorKind::kRk4)
    for (auto* v : {&kx_, &kv_}) v->reserve(n);
}

template <typename S>
Model<S> Model<S>::CopyWithRoom(const Model& other, const Capacity& room) {
  Model copy(other.dims_, other.integrator_, other.substeps_);
  copy.flockRoom_ = other.flockRoom_;  // ReserveCapacity adds the flock's room back
  copy.ReserveCapacity(room);          // allocated, not yet written
  // std::vector's copy assignment writes into the storage it has when it is large enough.
  copy = other;
  copy.ReserveCapacity(room);  // what other's integrator scratch needs beyond it
  return copy;
}

template <typename S>
void Model<S>::DeleteLink(int index) {
  const size_t i = static_cast<size_t>(index);
  const int side = SideIndex(index);  // before kind_ loses the link's kind
  if (IsFlockLink(index)) --flockLinks_;
  for (auto* v : {&m1_, &m2_}) EraseAt(*v, i);
  for (auto* v : {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_}) EraseAt(*v, i);
  EraseAt(kind_, i);
  EraseAt(isLinear_, i);
  dir_.EraseLink(i);
  if (side >= 0) {
    EraseAt(sideLink_, static_cast<size_t>(side));
    EraseAt(sideDir_, static_cast<size_t>(side) * dims_, dims_);
    EraseAt(sideTable_, static_cast<size_t>(side));
    EraseAt(sideState_, static_cast<size_t>(side));
  }
  for (int& l : sideLink_) l -= (l > index);
  MarkStructureChanged(StructureChange::kDeleteLink, static_cast<std::uint64_t>(index));
}

template <typename S>
void Model<S>::AddProxy(int proxy, const int* masses, const double* weights, int count) {
  if (dims_ != 1 || count < 1 || count > 4 || proxy < 0 || proxy >= MassCount() || mobile_[proxy])
    throw std::invalid_argument("a proxy is a fixed mass of a 1-D model over 1 to 4 masses");
  Proxy p{proxy, count, {}, {}};
  for (int i = 0; i < count; ++i) {
    if (masses[i] < 0 || masses[i] >= MassCount() || masses[i] == proxy ||
        !std::isfinite(weights[i]))
      throw std::invalid_argument("a proxy's mass is not in the model");
    p.mass[i] = masses[i];
    p.weight[i] = static_cast<S>(weights[i]);
  }
  proxies_.push_back(p);
  PlaceProxies(pos_.data(), nullptr);  // at its point from the start, and one tick before
  PlaceProxies(prev_.data(), nullptr);
  for (int l = 0; l < LinkCount(); ++l)
    if (IsSignedKind(kind_[l]) && (m1_[l] == proxy || m2_[l] == proxy))
      prevL_[l] = prev_[Row(m1_[l])] - prev_[Row(m2_[l])];
}

template <typename S>
void Model<S>::DeleteMass(int index) {
  for (int l = LinkCount() - 1; l >= 0; --l)
    if (m1_[l] == index || m2_[l] == index) DeleteLink(l);
  std::erase_if(proxies_, [&](const Proxy& p) {
    return p.proxy == index || std::find(p.mass, p.mass + p.count, index) != p.mass + p.count;
  });
  for (Proxy& p : proxies_) {
    p.proxy -= (p.proxy > index);
    for (int i = 0; i < p.count; ++i) p.mass[i] -= (p.mass[i] > index);
  }
  for (int& m : m1_) m -= (m > index);
  for (int& m : m2_) m -= (m > index);
  ForgetFlockBird(index);
  const size_t row = Row(index);
  for (auto* v : {&pos_, &prev_, &ext_, &force_, &rest_}) EraseAt(*v, row, dims_);
  if (!vel_.empty()) EraseAt(vel_, row, dims_);  // else the later masses take shifted speeds
  EraseAt(invMass_, index);
  EraseAt(massValue_, index);
  EraseAt(mobile_, index);
  dir_.EraseMass(static_cast<size_t>(index));
  if (grabbed_ == index)
    grabbed_ = -1;
  else if (grabbed_ > index)
    --grabbed_;
  ResizeScratch();
  MarkStructureChanged(StructureChange::kDeleteMass, static_cast<std::uint64_t>(index));
}

template <typename S>
void Model<S>::Clear() noexcept {
  for (int l = LinkCount() - 1; l >= 0; --l) DeleteLink(l);
  for (int i = MassCount() - 1; i >= 0; --i) DeleteMass(i);
  grabbed_ = -1;
  dir_.nextMassId_ = 0;
  dir_.nextLinkId_ = 0;
}

template <typename S>
int Model<S>::SideIndex(int link) const {
  if (kind_[link] == LinkKind::kPlain) return -1;
  auto it = std::lower_bound(sideLink_.begin(), sideLink_.end(), link);
  return static_cast<int>(it - sideLink_.begin());
}

template <typename S>
S Model<S>::SeriesElongation(int link) const {
  const int side = SideIndex(link);
  return side < 0 ? S(0) : sideState_[static_cast<size_t>(side)];
}

template <typename S>
const S* Model<S>::Direction(int link) const {
  const int side = SideIndex(link);
  return side < 0 ? zeroDir_.data() : &sideDir_[static_cast<size_t>(side) * dims_];
}

template <typename S>
bool Model<S>::Finite(S v) {
  if (std::isfinite(v)) return true;
  ++rejected_;
  return false;
}

template <typename S>
void Model<S>::AddForce(int mass, int axis, S f) {
  if (!Finite(f)) return;
  ext_[Row(mass) + axis] += f;
  extPending_ = true;
}

template <typename S>
void Model<S>::SetPosition(int mass, int axis, S x) {
  if (!Finite(x)) return;
  const size_t r = Row(mass) + axis;
  pos_[r] = prev_[r] = x;
  if (!vel_.empty()) vel_[r] = S(0);
  ResetLinkLengths(mass);
}

template <typename S>
void Model<S>::SetSpeed(int mass, int axis, S v) {
  if (!Finite(v) || !mobile_[mass]) return;  // a fixed mass has no speed to take
  const size_t r = Row(mass) + axis;
  prev_[r] = pos_[r] - v / static_cast<S>(substeps_);
  if (!vel_.empty()) vel_[r] = v;
}

template <typename S>
void Model<S>::SetMass(int mass, S m) {
  if (!Finite(m) || !(m > S(0))) return;
  massValue_[mass] = m;
  if (mobile_[mass]) invMass_[mass] = S(1) / m;
  if (slots_) SetRowInvMass(mass);
}

template <typename S>
void Model<S>::SetMobile(int mass, bool mobile) {
  if (mobile_[mass] != (mobile ? 1 : 0))
    MarkStructureChanged(StructureChange::kMobility,
                         static_cast<std::uint64_t>(mass) << 1 | (mobile ? 1u : 0u));
  mobile_[mass] = mobile ? 1 : 0;
  invMass_[mass] = mobile ? S(1) / massValue_[mass] : S(0);
  if (!mobile) {
    // A fixed mass never moves: it stops where it is.
    const size_t r = Row(mass);
    for (int a = 0; a < dims_; ++a) {
      prev_[r + a] = pos_[r + a];
      if (!vel_.empty()) vel_[r + a] = S(0);
    }
  }
}

template <typename S>
void Model<S>::SetStiffness(int link, S k) {
  if (Finite(k)) k_[link] = k;
}
template <typename S>
void Model<S>::SetDamping(int link, S d) {
  if (Finite(d)) d_[link] = d;
}
template <typename S>
void Model<S>::SetGroundDamping(int link, S d2) {
  if (!Finite(d2)) return;
  d2_[link] = d2;
  Classify(link);
  if (slots_) planDirty_ = true;  // the slot form's copy of D2 (BuildSlots)
}
template <typename S>
void Model<S>::SetRestLength(int link, S l0) {
  if (Finite(l0)) l0_[link] = l0;
}
template <typename S>
void Model<S>::SetMinLength(int link, S lmin) {
  if (!Finite(lmin)) return;
  lMin_[link] = lmin;
  Classify(link);
}
template <typename S>
void Model<S>::SetMaxLength(int link, S lmax) {
  if (std::isnan(lmax)) {
    ++rejected_;
    return;
  }
  lMax_[link] = lmax;
  Classify(link);
}
template <typename S>
void Model<S>::SetPower(int link, S p) {
  if (!Finite(p)) return;
  p_[link] = p;
  Classify(link);
}

template <typename S>
void Model<S>::SetWallMin(int axis, S lo) {
  if (!std::isnan(lo)) wallMin_[axis] = lo;
  if (slots_) SetRowWalls();
}
template <typename S>
void Model<S>::SetWallMax(int axis, S hi) {
  if (!std::isnan(hi)) wallMax_[axis] = hi;
  if (slots_) SetRowWalls();
}

template <typename S>
int Model<S>::Grab(std::span<const S> point) {
  int best = -1;
  S bestDist = std::numeric_limits<S>::infinity();
  for (int m = 0; m < MassCount(); ++m) {
    if (!mobile_[m]) continue;
    S dist = 0;
    for (int a = 0; a < dims_; ++a) {
      const S c = a < static_cast<int>(point.size()) ? point[a] : S(0);
      dist += (pos_[Row(m) + a] - c) * (pos_[Row(m) + a] - c);
    }
    if (dist < bestDist) bestDist = dist, best = m;
  }
  if (best >= 0) GrabMass(best), MoveGrab(point);
  return best;
}

template <typename S>
int Model<S>::GrabMass(int mass) {
  if (mass < 0 || mass >= MassCount() || !mobile_[mass]) return -1;
  grabbed_ = mass;
  for (int a = 0; a < dims_; ++a) grabTarget_[a] = grabFrom_[a] = pos_[Row(mass) + a];
  return mass;
}

template <typename S>
void Model<S>::MoveGrab(std::span<const S> point) {
  for (int a = 0; a < dims_ && a < static_cast<int>(point.size()); ++a)
    if (Finite(point[a])) grabTarget_[a] = point[a];
}

template <typename S>
void Model<S>::Release() {
  grabbed_ = -1;
}

template <typename S>
S Model<S>::Speed(int mass, int axis) const {
  const size_t r = Row(mass) + axis;
  if (!vel_.empty()) return vel_[r];
  return (pos_[r] - prev_[r]) * static_cast<S>(substeps_);
}

template <typename S>
S Model<S>::Length(int link) const {
  const S* x1 = &pos_[Row(m1_[link])];
  const S* x2 = &pos_[Row(m2_[link])];
  const S* u = Direction(link);
  S d[kMaxDims];
  S s = 0;
  for (int a = 0; a < dims_; ++a) {
    d[a] = x1[a] - x2[a];
    s += d[a] * u[a];
  }
  const S sq = SumSquares(d, dims_);
  switch (kind_[link]) {
    case LinkKind::kTangential:
      return std::abs(s);  // eq. 4.21-4.23: the component along the vector
    case LinkKind::kSigned:
    case LinkKind::kSignedQuadratic:
    case LinkKind::kSignedCubic:
    case LinkKind::kSignedPluck:
    case LinkKind::kSignedBow:
    case LinkKind::kSignedConstant:
    case LinkKind::kSignedClipped:
    case LinkKind::kSignedBowSmooth:
      return d[0];  // 1-D: the signed difference x1 - x2 (engine/signed_link.h)
    case LinkKind::kNormal:
      return std::sqrt(std::max(S(0), sq - s * s));  // eq. 4.24-4.26: in the hyperplane
    default:
      return std::sqrt(sq);  // eq. 4.13-4.14
  }
}

template <typename S>
void Model<S>::Classify(int link) {
  const std::uint8_t linear =
      kind_[link] == LinkKind::kPlain && p_[link] == S(1) && lMin_[link] <= S(0) &&
      lMax_[link] == std::numeric_limits<S>::infinity() && d2_[link] == S(0);
  if (isLinear_[link] == linear) return;
  isLinear_[link] = linear;
  MarkStructureChanged(StructureChange::kLinkGroup, static_cast<std::uint64_t>(link) << 1 | linear);
}

template <typename S>
void Model<S>::SetLinkKind(int link, LinkKind kind, std::span<const double> direction) {
  if (kind == LinkKind::kTable || kind == LinkKind::kSeries || IsSignedKind(kind))
    throw std::invalid_argument(
        "a link cannot become a table, series or signed link while running");
  const bool oriented = kind != LinkKind::kPlain;
  if (oriented && static_cast<int>(direction.size()) != dims_)
    throw std::invalid_argument("an oriented link needs a vector of dims values");
  if (oriented && SideIndex(link) < 0) {  // room for one more row
    sideLink_.reserve(sideLink_.size() + 1);
    sideDir_.reserve(sideDir_.size() + dims_);
    sideTable_.reserve(sideTable_.size() + 1);
    sideState_.reserve(sideState_.size() + 1);
  }
  if (!TrySetLinkKind(link, kind, direction.data()))
    throw std::invalid_argument("an oriented link needs a finite, non-zero vector");
}

template <typename S>
bool Model<S>::TrySetLinkKind(int link, LinkKind kind, const double* direction) noexcept {
  if (link < 0 || link >= LinkCount() || kind == LinkKind::kTable || kind == LinkKind::kSeries ||
      IsSignedKind(kind) || IsSignedKind(kind_[link]) || IsFlockLink(link))
    return false;  // a flock link stays plain: it is remade at the next tick
  const bool oriented = kind != LinkKind::kPlain;
  S u[kMaxDims] = {};
  if (oriented) {
    if (!UnitVector(direction, dims_, u)) return false;
    if (SideIndex(link) < 0 &&
        (sideLink_.capacity() == sideLink_.size() ||
         sideDir_.capacity() < sideDir_.size() + dims_ ||
         sideTable_.capacity() == sideTable_.size() || sideState_.capacity() == sideState_.size()))
      return false;  // no room for its row
  }
  SetSideRow(link, oriented, u);
  kind_[link] = kind;
  // L[n-1] restarts at the new kind's length (eq. 4.21-4.26), so the change brings no
  // damping jolt; L0 is kept.
  prevL_[link] = Length(link);
  Classify(link);
  return true;
}

template <typename S>
void Model<S>::SetSideRow(int link, bool oriented, const S* u) {
  // Rows are kept in link order; within capacity, insert and erase move rows in place.
  const int side = SideIndex(link);
  const auto pos = static_cast<size_t>(std::lower_bound(sideLink_.begin(), sideLink_.end(), link) -
                                       sideLink_.begin());
  const auto at = static_cast<std::ptrdiff_t>(pos);
  const auto row = static_cast<std::ptrdiff_t>(pos * dims_);
  if (side >= 0 && !oriented) {  // oriented (or table) -> plain: its row goes
    EraseAt(sideLink_, pos);
    EraseAt(sideDir_, pos * dims_, dims_);
    EraseAt(sideTable_, pos);
    EraseAt(sideState_, pos);
  } else if (side >= 0) {  // a new vector in its row; a table or a damper state is dropped
    std::copy(u, u + dims_, sideDir_.begin() + row);
    sideTable_[pos] = nullptr;
    sideState_[pos] = S(0);
  } else if (oriented) {  // plain -> oriented: a row is inserted in link order
    sideLink_.insert(sideLink_.begin() + at, link);
    sideDir_.insert(sideDir_.begin() + row, u, u + dims_);
    sideTable_.insert(sideTable_.begin() + at, nullptr);
    sideState_.insert(sideState_.begin() + at, S(0));
  }
}

template <typename S>
void Model<S>::ResetLinkLengths(int mass) {
  for (int l = 0; l < LinkCount(); ++l)
    if (m1_[l] == mass || m2_[l] == mass) prevL_[l] = Length(l);
}

template class Model<float>;
template class Model<double>;

}  // namespace msd
