// Model::BuildPlan: compiles the scene to its cheapest kernels (issue 6): a tick computes
// only what the scene uses.
//
// Links are cut, in link order, into segments of one kernel each: runs of plain linear links
// whose ends both advance by one mass per link (a chain's links m_i - m_{i+1}, a grid's rows
// and columns) run stride 1 with no index gathers; other plain linear links run the gather
// kernel; everything else runs the general kernel. Keeping link order means the forces sum
// in the same order as the general path, so the two agree up to the FMA contraction the
// compiler chooses. Masses are cut into runs of mobile masses and a list of fixed ones.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "engine/model.h"

namespace msd {

namespace {
// Shorter runs are not worth a segment of their own: they join the gather kernel.
constexpr int kMinRun = 4;
}  // namespace

template <typename S>
void Model<S>::BuildPlan() {
  // Capacities follow the structure's, so a rebuild after a message (SetMobile, SetPower...)
  // on the audio thread does not allocate.
  BuildPlanInto(linkPlan_, mobileRuns_, fixedMasses_, m1_.capacity(), dir_.massId_.capacity());
  BuildGather();
  planDirty_ = false;
}

template <typename S>
void Model<S>::CompilePlan(TickPlan& out, std::size_t linkCapacity,
                           std::size_t massCapacity) const {
  BuildPlanInto(out.links, out.mobileRuns, out.fixedMasses, std::max(linkCapacity, m1_.capacity()),
                std::max(massCapacity, dir_.massId_.capacity()));
  out.structureVersion = structureVersion_;
}

template <typename S>
bool Model<S>::InstallPlan(TickPlan& plan) {
  if (plan.structureVersion != structureVersion_) return false;  // compiled for another structure
  linkPlan_.swap(plan.links);
  mobileRuns_.swap(plan.mobileRuns);
  fixedMasses_.swap(plan.fixedMasses);
  BuildGather();
  planDirty_ = false;
  return true;
}

template <typename S>
bool Model<S>::WantsGather() const {
  // A .mdl's points between masses (proxies, Model::AddProxy) are placed and their forces
  // shared around the scattering kernels only (Model::EvalForces): they keep that path.
  if (!specialised_ || flock_.active || LinkCount() == 0 || IsChain() || !proxies_.empty())
    return false;
  if (gatherMode_ != GatherLayout::kAuto) return gatherMode_ == GatherLayout::kOn;
  return GatherPays() || SlotFormPays();
}

// Where the gathered layout pays without its slot form: threads, or ground damping on most links.
template <typename S>
bool Model<S>::GatherPays() const {
  const bool threaded = threads_.pool && threads_.pool->Count() > 1 &&
                        integrator_ == IntegratorKind::kMsd &&
                        MassCount() + LinkCount() >= minThreadedElements_;
  // On one thread the gathered layout pays where ground damping sends most links through the
  // general kernel (the membrane preset: 9.4 against 5.2 ns an element-update); for the rest
  // the scattering kernels were as fast or faster (a plate's gathers: 3.8 against 4.5 ns,
  // docs/performance.md), so they keep them unless threads tick the model.
  int grounded = 0;
  for (int l = 0; l < LinkCount(); ++l)
    grounded += !isLinear_[l] && kind_[l] == LinkKind::kPlain && p_[l] == S(1) &&
                lMin_[l] <= S(0) && lMax_[l] == std::numeric_limits<S>::infinity() &&
                d2_[l] != S(0);
  return threaded || (dims_ > 1 && 2 * grounded > LinkCount());
}

// Where the slot form pays on one thread: 3-D double rows in the AVX-512 build, whose row kernel
// (gather_rows3.h) makes a plate's tick 1.5 times as fast as the scattering kernels'
// (docs/performance.md); elsewhere it is not measured to pay.
template <typename S>
bool Model<S>::SlotFormPays() const {
  if (!std::is_same_v<S, double> || dims_ != 3 || integrator_ != IntegratorKind::kMsd ||
      isa_ != KernelIsa::kAvx512)
    return false;
  // Not where most links are in stride-1 runs (a chain, a grid made row by row): the
  // scattering kernels' runs were not measured against it.
  int inRuns = 0;
  for (size_t s = 0; s < linkPlan_.size(); ++s) {
    const LinkSegment seg = Segment(s);
    if (seg.kind == SegmentKind::kRun) inRuns += seg.count;
  }
  return 2 * inRuns <= LinkCount();
}

// The incidence lists of gather_kernels.h: for each mass its links' ends in increasing link
// order (a counting sort by mass, links taken in order), each with the rule of the kernel the
// scattering path gives the link (its class), so both add the same terms in the same order.
template <typename S>
void Model<S>::BuildGather() {
  gather_ = WantsGather();
  threads_.split = 1;
  threads_.stale = false;
  // The room is made the first time (with threads, at load, even while another integrator
  // keeps the layout off), so a rebuild on the audio thread does not allocate.
  const int links = LinkCount(), masses = MassCount();
  if (gather_ || threads_.pool) {
    const size_t linkRoom = std::max(m1_.capacity(), static_cast<size_t>(links));
    const size_t massRoom = std::max(dir_.massId_.capacity(), static_cast<size_t>(masses));
    linkForce_.reserve(linkRoom * static_cast<size_t>(dims_));
    linkOn_.reserve(linkRoom);
    incident_.reserve(2 * linkRoom);
    generalLinks_.reserve(linkRoom);
    incidentStart_.reserve(massRoom + 1);
    incidentCursor_.reserve(massRoom);
    linkClass_.reserve(linkRoom);
  }
  slots_ = false;
  if (!gather_) return;
  linkForce_.resize(static_cast<size_t>(links) * dims_);
  linkOn_.resize(static_cast<size_t>(links));
  incident_.resize(2 * static_cast<size_t>(links));
  generalLinks_.clear();
  linkClass_.resize(static_cast<size_t>(links));
  incidentStart_.assign(static_cast<size_t>(masses) + 1, 0);
  for (int l = 0; l < links; ++l) ++incidentStart_[m1_[l] + 1], ++incidentStart_[m2_[l] + 1];
  for (int i = 0; i < masses; ++i) incidentStart_[i + 1] += incidentStart_[i];
  incidentCursor_.assign(incidentStart_.begin(), incidentStart_.end() - 1);
  for (size_t s = 0; s < linkPlan_.size(); ++s) {
    const LinkSegment seg = Segment(s);
    for (int l = seg.first; l < seg.first + seg.count; ++l) {
      std::uint32_t cls = 0;  // GatherKernels::kClassRun
      if (seg.kind == SegmentKind::kGather) {
        cls = 1;
      } else if (seg.kind == SegmentKind::kGeneral) {
        // Plain, P = 1, no limits: only ground damping made it general; 1-D takes sqrt(d·d)
        // there, not |d| as the tile does, so it stays with the general kernel.
        const bool plain = kind_[l] == LinkKind::kPlain && p_[l] == S(1) && lMin_[l] <= S(0) &&
                           lMax_[l] == std::numeric_limits<S>::infinity() && dims_ > 1;
        cls = plain ? 2 : 3;
        if (!plain) generalLinks_.push_back(l);
      }
      linkClass_[static_cast<size_t>(l)] = static_cast<std::uint8_t>(cls);
      const std::uint32_t ground = !IsSignedKind(kind_[l]) && d2_[l] != S(0) ? 2u : 0u;
      const std::uint32_t code =
          static_cast<std::uint32_t>(l) << TickRows<S>::kIncidentShift | cls << 2 | ground;
      incident_[static_cast<size_t>(incidentCursor_[m1_[l]]++)] = code;
      incident_[static_cast<size_t>(incidentCursor_[m2_[l]]++)] = code | 1u;
    }
  }
  slots_ = BuildSlots();
  if (!slots_ && gatherMode_ == GatherLayout::kAuto && !GatherPays()) {
    gather_ = false;  // taken for the slot form, which this structure cannot have
    return;
  }
  // The threads' shares: links in equal parts; masses by their work (two per mass, one per
  // link end), so each share gathers about as much.
  const bool threaded = threads_.pool && threads_.pool->Count() > 1 &&
                        integrator_ == IntegratorKind::kMsd &&
                        masses + links >= minThreadedElements_;
  threads_.split = threaded ? threads_.pool->Count() : 1;
  const long long work = 2LL * masses + 2LL * links;
  int i = 0;
  for (int t = 0; t <= threads_.split; ++t) {
    linkSplit_[t] = static_cast<int>(static_cast<long long>(links) * t / threads_.split);
    const long long target = work * t / threads_.split;
    while (i < masses && 2LL * i + incidentStart_[i] < target) ++i;
    massSplit_[t] = t == threads_.split ? masses : i;
  }
}

// The slot form of the gathered layout (TickRows::slotRows), for the report's scheme: each
// mass's k-th incident link (in link order) writes its slot k, so the mass pass adds the same
// terms in the same order as GatherRows, over rows with stride 1. The room is made at the first
// build (at load) for the structure's capacity; a later build that needs more returns false and
// the tick keeps the incidence lists, without allocating.
template <typename S>
bool Model<S>::BuildSlots() {
  // Up to 3 axes (SceneBytesEstimate counts its room there), and at most 4 slot rows a link
  // end (so a mass's padding stays within that room).
  if (integrator_ != IntegratorKind::kMsd || dims_ > 3) return false;
  const int masses = MassCount(), links = LinkCount();
  if (static_cast<long long>(masses) + links > kMaxSlotFormElements) return false;
  int most = 0;
  for (int i = 0; i < masses; ++i) most = std::max(most, incidentStart_[i + 1] - incidentStart_[i]);
  if (most == 0 || most > kMaxSlots) return false;
  const int slots = most <= 4 ? 4 : kMaxSlots;  // GatherKernels::SlotPass's two forms
  if (static_cast<long long>(slots) * masses > 8LL * links) return false;
  const size_t plane = static_cast<size_t>(masses) * dims_;
  const size_t rows = plane * static_cast<size_t>(slots);
  if (rows >= (size_t{1} << 32)) return false;  // slotOf_ holds 32-bit offsets
  bool ground = false;
  for (int i = 0; i < masses && !ground; ++i)
    for (int e = incidentStart_[i]; e < incidentStart_[i + 1]; ++e)
      ground |= (incident_[static_cast<size_t>(e)] & 2) != 0;
  if (slotRows_.capacity() == 0) {  // the first build: room for the structure's capacity
    const size_t massRoom = std::max(dir_.massId_.capacity(), static_cast<size_t>(masses));
    const size_t linkRoom = std::max(m1_.capacity(), static_cast<size_t>(links));
    const size_t room = std::min(massRoom * slots, 8 * linkRoom) * dims_;
    slotRows_.reserve(room);
    if (ground) slotGround_.reserve(room);  // (none: ground damping set later keeps the lists)
    for (auto* row : {&rowInvMass_, &rowWallMin_, &rowWallMax_}) row->reserve(massRoom * dims_);
    if (ground) rowGround_.reserve(massRoom * dims_);
    slotOf_.reserve(2 * linkRoom);
  }
  if (rows > slotRows_.capacity() || plane > rowInvMass_.capacity() ||
      2 * static_cast<size_t>(links) > slotOf_.capacity() ||
      (ground && rows > slotGround_.capacity()))
    return false;
  slotCount_ = slots;
  slotRows_.assign(rows, S(-0.0));
  slotOf_.resize(2 * static_cast<size_t>(links));
  for (int i = 0; i < masses; ++i)
    for (int e = incidentStart_[i]; e < incidentStart_[i + 1]; ++e) {
      const std::uint32_t code = incident_[static_cast<size_t>(e)];
      const size_t l = code >> TickRows<S>::kIncidentShift;
      slotOf_[2 * l + (code & 1)] = static_cast<std::uint32_t>(
          static_cast<size_t>(e - incidentStart_[i]) * plane + static_cast<size_t>(i) * dims_);
    }
  // Ground damping: the compact rows where they apply (BuildRowGround), else D2 in every slot.
  slotGround_.clear();
  rowGround_.clear();
  if (ground && !BuildRowGround()) {
    slotGround_.assign(rows, S(0));
    for (int i = 0; i < masses; ++i)
      for (int e = incidentStart_[i]; e < incidentStart_[i + 1]; ++e) {
        const std::uint32_t code = incident_[static_cast<size_t>(e)];
        if (!(code & 2)) continue;
        const size_t l = code >> TickRows<S>::kIncidentShift;
        std::fill_n(slotGround_.begin() + slotOf_[2 * l + (code & 1)], dims_, d2_[l]);
      }
  }
  rowInvMass_.resize(plane);
  for (int i = 0; i < masses; ++i) SetRowInvMass(i);
  SetRowWalls();
  return true;
}

// The compact form of ground damping in the slot form (TickRows::rowGround): where every link
// end with ground damping has the same D2 and is among the first slots of its mass (the
// membrane: every link has it), each mass's rows hold how many of its slots have it, and the
// mass pass multiplies D2 by the speed once a row instead of loading D2 for each slot. Returns
// false (and leaves rowGround_ empty) where it does not apply or has no room.
template <typename S>
bool Model<S>::BuildRowGround() {
  const int masses = MassCount();
  const size_t plane = static_cast<size_t>(masses) * dims_;
  if (plane > rowGround_.capacity()) return false;
  using Bits = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  bool seen = false;
  S g = 0;
  for (int i = 0; i < masses; ++i) {
    bool prefix = true;  // the slots so far all have ground damping
    for (int e = incidentStart_[i]; e < incidentStart_[i + 1]; ++e) {
      const std::uint32_t code = incident_[static_cast<size_t>(e)];
      if (!(code & 2)) {
        prefix = false;
        continue;
      }
      const S d2 = d2_[code >> TickRows<S>::kIncidentShift];
      if (!prefix || (seen && std::bit_cast<Bits>(d2) != std::bit_cast<Bits>(g))) return false;
      seen = true;
      g = d2;
    }
  }
  rowGround_.resize(plane);
  for (int i = 0; i < masses; ++i) {
    int n = 0;
    for (int e = incidentStart_[i]; e < incidentStart_[i + 1]; ++e)
      n += (incident_[static_cast<size_t>(e)] & 2) != 0;
    std::fill_n(rowGround_.begin() + Row(i), dims_, static_cast<S>(n));
  }
  slotD2_ = g;
  return true;
}

// A mass's values on its rows of the slot form (Model::SetMass, SetMobile's rebuild): 1/M, or
// -1 for a fixed mass (the mass pass tests the sign: a mobile mass's 1/M is never negative).
template <typename S>
void Model<S>::SetRowInvMass(int mass) {
  const size_t r = Row(mass);
  if (r + dims_ > rowInvMass_.size()) return;
  std::fill_n(rowInvMass_.begin() + r, dims_, mobile_[mass] ? invMass_[mass] : S(-1));
}

// The walls on every row of the slot form (Model::SetWallMin / SetWallMax).
template <typename S>
void Model<S>::SetRowWalls() {
  const size_t plane = rowInvMass_.size();
  rowWallMin_.resize(plane);
  rowWallMax_.resize(plane);
  for (size_t r = 0; r < plane; ++r) {
    rowWallMin_[r] = wallMin_[r % dims_];
    rowWallMax_[r] = wallMax_[r % dims_];
  }
}

template <typename S>
void Model<S>::BuildPlanInto(std::vector<std::uint32_t>& linkPlan, std::vector<int>& mobileRuns,
                             std::vector<int>& fixedMasses, std::size_t linkCapacity,
                             std::size_t massCapacity) const {
  linkPlan.clear();
  linkPlan.reserve(linkCapacity);  // at most one segment per link, 4 bytes each
  SegmentKind last = SegmentKind::kRun;
  auto append = [&linkPlan, &last](SegmentKind kind, int first) {
    if (kind != SegmentKind::kRun && !linkPlan.empty() && last == kind)
      return;  // extends the previous gather or general segment
    linkPlan.push_back(static_cast<std::uint32_t>(first) | static_cast<std::uint32_t>(kind)
                                                               << kSegmentShift);
    last = kind;
  };
  const int links = LinkCount();
  for (int l = 0; l < links;) {
    if (!isLinear_[l]) {
      append(SegmentKind::kGeneral, l);
      ++l;
      continue;
    }
    const int offset = m2_[l] - m1_[l];
    int end = l + 1;
    if (offset != 0)
      while (end < links && isLinear_[end] && m1_[end] == m1_[end - 1] + 1 &&
             m2_[end] == m2_[end - 1] + 1)
        ++end;
    if (end - l >= kMinRun) {
      append(SegmentKind::kRun, l);
    } else {
      end = l + 1;
      append(SegmentKind::kGather, l);
    }
    l = end;
  }

  mobileRuns.clear();
  fixedMasses.clear();
  mobileRuns.reserve(massCapacity + 1);  // [begin, end) pairs: at most (n + 1) / 2 runs
  fixedMasses.reserve(massCapacity);
  const int masses = MassCount();
  for (int i = 0; i < masses;) {
    if (!mobile_[i]) {
      fixedMasses.push_back(i++);
      continue;
    }
    const int begin = i;
    while (i < masses && mobile_[i]) ++i;
    mobileRuns.push_back(begin);
    mobileRuns.push_back(i);
  }
}

template void Model<float>::BuildPlan();
template void Model<double>::BuildPlan();
template void Model<float>::CompilePlan(TickPlan&, std::size_t, std::size_t) const;
template void Model<double>::CompilePlan(TickPlan&, std::size_t, std::size_t) const;
template bool Model<float>::InstallPlan(TickPlan&);
template bool Model<double>::InstallPlan(TickPlan&);
template void Model<float>::BuildGather();
template void Model<double>::BuildGather();
template bool Model<float>::BuildSlots();
template bool Model<double>::BuildSlots();
template bool Model<float>::BuildRowGround();
template bool Model<double>::BuildRowGround();
template void Model<float>::SetRowInvMass(int);
template void Model<double>::SetRowInvMass(int);
template void Model<float>::SetRowWalls();
template void Model<double>::SetRowWalls();
template bool Model<float>::GatherPays() const;
template bool Model<double>::GatherPays() const;
template bool Model<float>::SlotFormPays() const;
template bool Model<double>::SlotFormPays() const;
template bool Model<float>::WantsGather() const;
template bool Model<double>::WantsGather() const;
template void Model<float>::BuildPlanInto(std::vector<std::uint32_t>&, std::vector<int>&,
                                          std::vector<int>&, std::size_t, std::size_t) const;
template void Model<double>::BuildPlanInto(std::vector<std::uint32_t>&, std::vector<int>&,
                                           std::vector<int>&, std::size_t, std::size_t) const;

}  // namespace msd
