// One tick of the Model: links, then masses, then grab, then guard: a fixed pipeline,
// each stage a function that can be read and timed on its own.
// Te = 1 at the tick (eq. 4.5); a substep has h = 1 / substeps, so with one substep every
// factor of h below is exactly 1 and the report's scheme is computed as written. The links and
// the report's mass stage run through the kernel table of the model's instruction set
// (engine/kernel_isa.h); this file also compiles those kernels for the build's baseline.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/denormals.h"
#include "engine/model.h"
#include "engine/step_kernels.h"

namespace msd {

namespace {
struct IsaBaseline {};
}  // namespace

template <typename S>
const KernelTable<S>* BaselineKernels() {
  return &ModelKernels<IsaBaseline>::kTable<S>;
}
template const KernelTable<float>* BaselineKernels<float>();
template const KernelTable<double>* BaselineKernels<double>();

// Written field by field into rows_ (not built and copied: a copy of the whole struct was a
// `rep movs` a tick, measurable at one tick a sample).
template <typename S>
void Model<S>::FillRows() {
  TickRows<S>& r = rows_;
  r.dims = dims_;
  r.masses = MassCount();
  r.links = LinkCount();
  r.pos = pos_.data();
  r.prev = prev_.data();
  r.vel = vel_.data();
  r.acc = acc_.data();
  r.force = force_.data();
  r.x0 = x0_.data();
  r.v0 = v0_.data();
  r.kx = kx_.data();
  r.kv = kv_.data();
  r.invMass = invMass_.data();
  r.mobile = mobile_.data();
  r.wallMin = wallMin_.data();
  r.wallMax = wallMax_.data();
  r.guardLimit = guardLimit_;
  r.m1 = m1_.data();
  r.m2 = m2_.data();
  r.kind = kind_.data();
  r.k = k_.data();
  r.d = d_.data();
  r.d2 = d2_.data();
  r.p = p_.data();
  r.l0 = l0_.data();
  r.lMin = lMin_.data();
  r.lMax = lMax_.data();
  r.prevL = prevL_.data();
  r.sideLink = sideLink_.data();
  r.sideCount = sideLink_.size();
  r.sideDir = sideDir_.data();
  r.sideTable = sideTable_.data();
  r.sideState = sideState_.data();
  r.linkPlan = linkPlan_.data();
  r.segments = linkPlan_.size();
  r.mobileRuns = mobileRuns_.data();
  r.mobileRunValues = mobileRuns_.size();
  r.fixedMasses = fixedMasses_.data();
  r.fixedCount = fixedMasses_.size();
  r.freshRuns = freshRuns_;
  r.specialised = specialised_;
  r.linkForce = linkForce_.data();
  r.linkOn = linkOn_.data();
  r.incidentStart = incidentStart_.data();
  r.incident = incident_.data();
  r.generalLinks = generalLinks_.data();
  r.generalCount = generalLinks_.size();
  r.ext = nullptr;
  r.slotRows = slots_ ? slotRows_.data() : nullptr;
  r.slotGround = slots_ && !slotGround_.empty() ? slotGround_.data() : nullptr;
  r.rowGround = slots_ && !rowGround_.empty() ? rowGround_.data() : nullptr;
  r.slotD2 = slotD2_;
  r.slotOf = slotOf_.data();
  r.linkClass = linkClass_.data();
  r.slotPlane = static_cast<size_t>(MassCount()) * dims_;
  r.slotCount = slotCount_;
  r.rowInvMass = rowInvMass_.data();
  r.rowWallMin = rowWallMin_.data();
  r.rowWallMax = rowWallMax_.data();
}

template <typename S>
void Model<S>::EvalForces(const S* pos, const S* prev, const S* vel, S invH,
                          bool updatePrevLength) {
  // Messages add to the tick's forces; without any, the forces start from zero. The plan's
  // leading runs of offset 1 over disjoint, rising rows (a chain; a grid's rows) then write
  // their masses' rows themselves (0 + F·d, the same bits as adding to a zeroed row), which
  // saves a pass over the forces; only the rows outside them are zeroed here.
  freshRuns_ = 0;
  if (gather_ && specialised_) {  // each link's row, then each mass's sum (gather_kernels.h)
    rows_.ext = extPending_ ? ext_.data() : nullptr;
    kernels_->linkPass(rows_, 0, LinkCount(), pos, vel, invH, updatePrevLength);
    kernels_->forcePass(rows_, 0, MassCount(), pos, prev, vel, invH);
    return;
  }
  if (extPending_) {
    std::copy(ext_.begin(), ext_.end(), force_.begin());
  } else {
    int cursor = 0;  // rows below it are set
    if (specialised_) {
      for (size_t s = 0; s < linkPlan_.size(); ++s) {
        const LinkSegment seg = Segment(s);
        if (seg.kind != SegmentKind::kRun || seg.offset != 1 || seg.base < cursor) break;
        std::fill(force_.begin() + Row(cursor), force_.begin() + Row(seg.base), S(0));
        cursor = seg.base + seg.count + 1;
        ++freshRuns_;
      }
    }
    std::fill(force_.begin() + Row(cursor), force_.end(), S(0));
  }
  rows_.freshRuns = freshRuns_;
  if (!proxies_.empty())  // the rows passed are the model's own (this tick's stage)
    PlaceProxies(const_cast<S*>(pos), const_cast<S*>(vel));
  kernels_->evalLinks(rows_, pos, prev, vel, invH, updatePrevLength);
  if (!proxies_.empty()) ShareProxyForces();
}

// A proxy's position (and speed) the weighted sum of its masses' (Model::AddProxy; mi-gen~'s
// set_proxy_pos_string / set_proxy_pos_mesh).
template <typename S>
void Model<S>::PlaceProxies(S* pos, S* vel) {
  for (const Proxy& p : proxies_) {
    S x = 0, v = 0;
    for (int i = 0; i < p.count; ++i) {
      x += p.weight[i] * pos[p.mass[i]];
      if (vel) v += p.weight[i] * vel[p.mass[i]];
    }
    pos[p.proxy] = x;
    if (vel) vel[p.proxy] = v;
  }
}

// The force on a proxy shared among its masses by weight, the proxy's own zeroed
// (apply_proxy_frc_string / apply_proxy_frc_mesh).
template <typename S>
void Model<S>::ShareProxyForces() {
  for (const Proxy& p : proxies_) {
    const S f = force_[p.proxy];
    for (int i = 0; i < p.count; ++i) force_[p.mass[i]] += p.weight[i] * f;
    force_[p.proxy] = 0;
  }
}

template <typename S>
void Model<S>::ApplyWalls(S* pos) const {
  for (int i = 0; i < MassCount(); ++i) {
    if (!mobile_[i]) continue;
    for (int c = 0; c < dims_; ++c) {
      S& x = pos[Row(i) + c];
      x = std::min(std::max(x, wallMin_[c]), wallMax_[c]);
    }
  }
}

template <typename S>
bool Model<S>::IsChain() const {
  // One run of offset 1 from mass 0 through the last: link j joins masses j and j + 1.
  return dims_ == 1 && specialised_ && proxies_.empty() && linkPlan_.size() == 1 &&
         static_cast<SegmentKind>(linkPlan_[0] >> kSegmentShift) == SegmentKind::kRun &&
         m1_[0] == 0 && m2_[0] == 1 && LinkCount() == MassCount() - 1;
}

template <typename S>
void Model<S>::StepMsd(S h) {
  // x[n+1] is written over x[n-1], which it no longer needs; then the two rows swap roles.
  if (gather_ && specialised_) return StepMsdGathered(h);
  if (chain_) {  // a 1-D chain: the whole step in one kernel, the same bits
    if (extPending_) std::copy(ext_.begin(), ext_.end(), force_.begin());
    guardSuspect_ = kernels_->chainMsd(rows_, h * h, S(1) / h, !extPending_);
  } else {
    EvalForces(pos_.data(), prev_.data(), nullptr, S(1) / h, true);
    guardSuspect_ = kernels_->msdMasses(rows_, h * h, prev_.data(), prev_.data());
  }
  pos_.swap(prev_);
  std::swap(rows_.pos, rows_.prev);
}

// The report's scheme in the gathered layout: the link pass, then the mass pass fused with the
// mass stage, on threads_.split threads (each its share of links, then of masses; a barrier
// between).
template <typename S>
void Model<S>::StepMsdGathered(S h) {
  rows_.ext = extPending_ ? ext_.data() : nullptr;
  jobH2_ = h * h;
  jobInvH_ = S(1) / h;
  if (threads_.split > 1 && threads_.pool) {
    threads_.pool->Run(&Model<S>::GatheredJob, this, 2);
    bool bad = false;
    for (int t = 0; t < threads_.split; ++t) bad |= threadBad_[t];
    guardSuspect_ = bad;
  } else {
    kernels_->linkPass(rows_, 0, LinkCount(), pos_.data(), nullptr, jobInvH_, true);
    guardSuspect_ = kernels_->msdPass(rows_, 0, MassCount(), jobH2_, jobInvH_);
  }
  pos_.swap(prev_);
  std::swap(rows_.pos, rows_.prev);
}

template <typename S>
void Model<S>::GatheredJob(void* model, int thread, int phase) {
  Model<S>& m = *static_cast<Model<S>*>(model);
  if (phase == 0)
    m.kernels_->linkPass(m.rows_, m.linkSplit_[thread], m.linkSplit_[thread + 1], m.rows_.pos,
                         nullptr, m.jobInvH_, true);
  else
    m.threadBad_[thread] = m.kernels_->msdPass(m.rows_, m.massSplit_[thread],
                                               m.massSplit_[thread + 1], m.jobH2_, m.jobInvH_);
}

template <typename S>
void Model<S>::StepCentredDamping(S h) {
  // Predictor: the report's scheme gives x~[n+1]; the corrector then takes the damping on
  // the centred speed (x~[n+1] - x[n-1]) / 2h, which removes the first-order decay error of
  // the backward difference of eq. 4.10.
  const S invH = S(1) / h;
  EvalForces(pos_.data(), prev_.data(), nullptr, invH, false);
  kernels_->msdMasses(rows_, h * h, prev_.data(), x0_.data());
  for (size_t r = 0; r < pos_.size(); ++r) v0_[r] = (x0_[r] - prev_[r]) * (S(0.5) * invH);
  EvalForces(pos_.data(), prev_.data(), v0_.data(), invH, true);
  guardSuspect_ = kernels_->msdMasses(rows_, h * h, prev_.data(), prev_.data());
  pos_.swap(prev_);
  std::swap(rows_.pos, rows_.prev);
}

template <typename S>
void Model<S>::StepSymplecticEuler(S h) {
  EvalForces(pos_.data(), prev_.data(), vel_.data(), S(1) / h, true);
  kernels_->velocityMasses(rows_, VelocityStage::kSymplecticEuler, 0, h);
}

template <typename S>
void Model<S>::StepVelocityVerlet(S h) {
  const S invH = S(1) / h;
  EvalForces(pos_.data(), prev_.data(), vel_.data(), invH, false);
  kernels_->velocityMasses(rows_, VelocityStage::kVerletPredict, 0, h);
  EvalForces(pos_.data(), prev_.data(), vel_.data(), invH, true);
  kernels_->velocityMasses(rows_, VelocityStage::kVerletCorrect, 0, h);
}

template <typename S>
void Model<S>::StepRk4(S h) {
  const S invH = S(1) / h;
  const size_t n = pos_.size();
  std::copy(pos_.begin(), pos_.end(), x0_.begin());
  std::copy(vel_.begin(), vel_.end(), v0_.begin());
  std::fill(kx_.begin(), kx_.end(), S(0));
  std::fill(kv_.begin(), kv_.end(), S(0));
  for (int stage = 0; stage < 4; ++stage) {
    EvalForces(pos_.data(), x0_.data(), vel_.data(), invH, stage == 3);
    kernels_->velocityMasses(rows_, VelocityStage::kRk4, stage, h);
  }
  for (size_t r = 0; r < n; ++r) {
    prev_[r] = x0_[r];
    pos_[r] = x0_[r] + h / S(6) * kx_[r];
    vel_[r] = v0_[r] + h / S(6) * kv_[r];
  }
}

template <typename S>
void Model<S>::ApplyGrab() {
  if (grabbed_ < 0) return;
  const size_t r = Row(grabbed_);
  const S h = S(1) / static_cast<S>(substeps_);
  for (int c = 0; c < dims_; ++c) {
    const S target = std::min(std::max(grabTarget_[c], wallMin_[c]), wallMax_[c]);
    // Per tick, from where the hand was a tick ago (not from where the integration left the
    // mass): thrown with it on release.
    const S speed = target - grabFrom_[c];
    grabFrom_[c] = target;
    pos_[r + c] = target;
    prev_[r + c] = target - speed * h;
    if (!vel_.empty()) vel_[r + c] = speed;
  }
}

template <typename S>
void Model<S>::Guard() {
  // The report's scheme tests its positions in the mass stage (guardSuspect_); otherwise one
  // cheap pass. The per-mass search runs only when something diverged.
  if (!guardSuspect_) return;
  bool bad = false;
  for (S x : pos_) bad |= !(std::abs(x) <= guardLimit_);
  if (!bad) return;
  for (int i = 0; i < MassCount(); ++i) {
    const size_t r = Row(i);
    bool massBad = false;
    for (int c = 0; c < dims_; ++c) massBad |= !(std::abs(pos_[r + c]) <= guardLimit_);
    if (!massBad) continue;
    // Contain: back to rest, no speed, no pending force. Counted for the host to report.
    for (int c = 0; c < dims_; ++c) {
      pos_[r + c] = prev_[r + c] = rest_[r + c];
      ext_[r + c] = force_[r + c] = S(0);
      if (!vel_.empty()) vel_[r + c] = S(0);
    }
    ResetLinkLengths(i);
    ++guardEvents_;
    lastGuardMass_ = i;
  }
}

template <typename S>
void Model<S>::Step() {
  const ScopedFlushDenormals flush;
  StepFlushed();
}

template <typename S>
void Model<S>::StepFlushed() {
  const S h = S(1) / static_cast<S>(substeps_);
  if (flock_.active) RelinkFlock();  // the flock's links for this tick (engine/flock.cpp)
  if (planDirty_ || threads_.stale) BuildPlan();
  chain_ = IsChain();
  FillRows();  // the kernels' view for this tick (the mass stages swap pos and prev in it)
  guardSuspect_ = true;  // the mass stages of the report's scheme clear it
  for (int s = 0; s < substeps_; ++s) {
    switch (integrator_) {
      case IntegratorKind::kMsd:
        StepMsd(h);
        break;
      case IntegratorKind::kCentredDamping:
        StepCentredDamping(h);
        break;
      case IntegratorKind::kSymplecticEuler:
        StepSymplecticEuler(h);
        break;
      case IntegratorKind::kVelocityVerlet:
        StepVelocityVerlet(h);
        break;
      case IntegratorKind::kRk4:
        StepRk4(h);
        break;
    }
    if (integrator_ != IntegratorKind::kMsd && integrator_ != IntegratorKind::kCentredDamping)
      ApplyWalls(pos_.data());
  }
  if (extPending_) {
    std::fill(ext_.begin(), ext_.end(), S(0));
    extPending_ = false;
  }
  ApplyGrab();
  if (grabbed_ >= 0)  // the held mass moved after the mass stage's test
    for (int c = 0; c < dims_; ++c)
      guardSuspect_ |= !(std::abs(pos_[Row(grabbed_) + c]) <= guardLimit_);
  Guard();
  ++tick_;
}

#define MSD_INSTANTIATE_STEP(S)                                              \
  template void Model<S>::FillRows();                                        \
  template void Model<S>::PlaceProxies(S*, S*);                              \
  template void Model<S>::ShareProxyForces();                                \
  template void Model<S>::EvalForces(const S*, const S*, const S*, S, bool); \
  template void Model<S>::ApplyWalls(S*) const;                              \
  template bool Model<S>::IsChain() const;                                   \
  template void Model<S>::StepMsd(S);                                        \
  template void Model<S>::StepMsdGathered(S);                                \
  template void Model<S>::GatheredJob(void*, int, int);                      \
  template void Model<S>::StepCentredDamping(S);                             \
  template void Model<S>::StepSymplecticEuler(S);                            \
  template void Model<S>::StepVelocityVerlet(S);                             \
  template void Model<S>::StepRk4(S);                                        \
  template void Model<S>::ApplyGrab();                                       \
  template void Model<S>::Guard();                                           \
  template void Model<S>::Step();                                            \
  template void Model<S>::StepFlushed();
MSD_INSTANTIATE_STEP(float)
MSD_INSTANTIATE_STEP(double)
#undef MSD_INSTANTIATE_STEP

}  // namespace msd
