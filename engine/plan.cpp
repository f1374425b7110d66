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
  BuildPlanInto(linkPlan_, mobileRuns_, fixedMasses_, m1_.capacity(), massId_.capacity());
  planDirty_ = false;
}

template <typename S>
void Model<S>::CompilePlan(TickPlan& out, std::size_t linkCapacity,
                           std::size_t massCapacity) const {
  BuildPlanInto(out.links, out.mobileRuns, out.fixedMasses, std::max(linkCapacity, m1_.capacity()),
                std::max(massCapacity, massId_.capacity()));
  out.structureVersion = structureVersion_;
}

template <typename S>
bool Model<S>::InstallPlan(TickPlan& plan) {
  if (plan.structureVersion != structureVersion_) return false;  // compiled for another structure
  linkPlan_.swap(plan.links);
  mobileRuns_.swap(plan.mobileRuns);
  fixedMasses_.swap(plan.fixedMasses);
  planDirty_ = false;
  return true;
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
template void Model<float>::BuildPlanInto(std::vector<std::uint32_t>&, std::vector<int>&,
                                          std::vector<int>&, std::size_t, std::size_t) const;
template void Model<double>::BuildPlanInto(std::vector<std::uint32_t>&, std::vector<int>&,
                                           std::vector<int>&, std::size_t, std::size_t) const;

}  // namespace msd
