// What a tick's kernels see of a model (engine/step_kernels.h), as a solver context: the hot
// rows as plain pointers and counts, and the compiled plan. No ids, names or editing: the
// kernels cannot reach them. Model::FillRows() fills one before each kernel call, so the pointers
// are those of the arrays as they are at that moment.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "engine/defs.h"
#include "engine/force_table.h"

namespace msd {

// The tick plan's segments (plan.cpp): links cut, in link order, into runs of one kernel.
enum class SegmentKind : std::uint8_t {
  kRun,     // linear links l, l+1, ... joining masses b+j and b+j+offset: stride 1
  kGather,  // linear links with arbitrary ends
  kGeneral  // kinds, P, limits, ground damping, tables
};
struct LinkSegment {
  int first, count;  // link indices [first, first + count)
  int base, offset;  // kRun: mass 1 of link first + j is base + j, mass 2 is that + offset
  SegmentKind kind;
};
// Stored packed, 4 bytes per segment: first | kind << 30; a segment ends where the next begins,
// and a run's base and offset are read from its first link.
inline constexpr int kSegmentShift = 30;
inline LinkSegment DecodeSegment(const std::uint32_t* plan, std::size_t segments, std::size_t s,
                                 int links, const int* m1, const int* m2) {
  constexpr std::uint32_t kFirstMask = (1u << kSegmentShift) - 1;
  const int first = static_cast<int>(plan[s] & kFirstMask);
  const int end = s + 1 < segments ? static_cast<int>(plan[s + 1] & kFirstMask) : links;
  const auto kind = static_cast<SegmentKind>(plan[s] >> kSegmentShift);
  return LinkSegment{first, end - first, m1[first], m2[first] - m1[first], kind};
}

template <typename S>
struct TickRows {
  int dims = 0, masses = 0, links = 0;
  // Masses: rows of `dims` values. The scratch rows (vel .. kv) are those of the scheme.
  S *pos, *prev, *vel, *acc, *force, *x0, *v0, *kx, *kv;
  const S* invMass;  // 0 for a fixed mass
  const std::uint8_t* mobile;
  const S *wallMin, *wallMax;  // per axis
  S guardLimit;
  // Links.
  const int *m1, *m2;
  const LinkKind* kind;
  const S *k, *d, *d2, *p, *l0, *lMin, *lMax;
  S* prevL;  // L[n-1]
  // The side rows of the links that are not plain, in link order.
  const int* sideLink;
  std::size_t sideCount;
  const S* sideDir;
  const std::shared_ptr<const ForceTable>* sideTable;
  S* sideState;  // series links: the damper's elongation e (engine/series_link.h); else 0
  // The compiled plan.
  const std::uint32_t* linkPlan;
  std::size_t segments;
  const int* mobileRuns;  // [begin, end) pairs
  std::size_t mobileRunValues;
  const int* fixedMasses;
  std::size_t fixedCount;
  int freshRuns;     // the leading runs that write their force rows fresh (Model::EvalForces)
  bool specialised;  // false: the general kernels only (a debug switch)
  // The gathered layout (engine/gather_kernels.h, issue 29), set when the plan uses it.
  // linkForce: per link, F·d on its mass 2 (dims values); linkOn: 0 at L = 0, 1 for
  // 0 < L < infinity, 2 for an infinite L (or 1/0, a general link's force applies or not).
  S *linkForce, *linkOn;
  // Per mass i, incident[incidentStart[i] .. incidentStart[i + 1]) in increasing link order:
  // link << kIncidentShift | class << 2 | ground damping << 1 | (the mass is mass 2).
  static constexpr int kIncidentShift = 4;
  const int* incidentStart;
  const std::uint32_t* incident;
  const int* generalLinks;  // the links of class 3 (GeneralTerm), sorted
  std::size_t generalCount;
  const S* ext;  // the messages' forces for this tick, or null (none pending)
  // The slot form of the gathered layout (the report's scheme only; Model::BuildSlots): each
  // mass has slotCount slots, one per incident link in increasing link order, the rest -0
  // (the identity of IEEE addition, so a mass with fewer links sums to the same bits). Slot s
  // of mass i is the row slotRows + s * slotPlane + i * dims; the link pass writes -F·d (mass 1)
  // and +F·d (mass 2) there, or -0 where the force does not apply, at slotOf[2l] and
  // slotOf[2l + 1]. slotGround: the same rows, each link end's ground damping D2 (0 if none),
  // or null when no link has any or when rowGround holds it: where every link end with ground
  // damping has the same D2 (slotD2) and those ends are the first slots of their mass,
  // rowGround holds on each mass's rows how many slots have it (else null). The mass pass then
  // reads rows with stride 1, any width: rowInvMass (1/M, or -1 for a fixed mass: a mobile
  // mass's 1/M is never negative) and rowWallMin / rowWallMax are each mass's values on its
  // rows. Null slotRows: the incidence lists above.
  S* slotRows;
  const S* slotGround;
  const S* rowGround;
  S slotD2;
  const std::uint32_t* slotOf;
  const std::uint8_t* linkClass;  // GatherKernels::kClass* of each link
  std::size_t slotPlane;
  int slotCount;
  const S *rowInvMass, *rowWallMin, *rowWallMax;

  LinkSegment Segment(std::size_t s) const {
    return DecodeSegment(linkPlan, segments, s, links, m1, m2);
  }
};

}  // namespace msd
