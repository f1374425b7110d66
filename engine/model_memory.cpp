// Model::MemoryBytes: what the model's arrays hold, for the memory-per-element benchmark.
#include <string>

#include "engine/capacity_bytes.h"
#include "engine/model.h"

namespace msd {

template <typename S>
size_t Model<S>::MemoryBytes() const {
  size_t bytes = sizeof(*this);
  for (const auto* v : {&pos_, &prev_, &vel_, &ext_, &force_, &invMass_, &rest_, &massValue_})
    bytes += CapacityBytes(*v);
  bytes += CapacityBytes(mobile_) + dir_.MemoryBytes();
  bytes += CapacityBytes(m1_) + CapacityBytes(m2_) + CapacityBytes(kind_);
  for (const auto* v :
       {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_, &sideDir_, &sideState_, &zeroDir_})
    bytes += CapacityBytes(*v);
  bytes += CapacityBytes(sideLink_) + CapacityBytes(sideTable_) + CapacityBytes(isLinear_);
  bytes += CapacityBytes(linkPlan_) + CapacityBytes(mobileRuns_) + CapacityBytes(fixedMasses_) +
           CapacityBytes(proxies_);
  bytes += CapacityBytes(linkForce_) + CapacityBytes(linkOn_) + CapacityBytes(incidentStart_) +
           CapacityBytes(incidentCursor_);
  bytes += CapacityBytes(generalLinks_) + CapacityBytes(incident_) + CapacityBytes(slotOf_) +
           CapacityBytes(linkClass_);
  for (const auto* v :
       {&slotRows_, &slotGround_, &rowGround_, &rowInvMass_, &rowWallMin_, &rowWallMax_})
    bytes += CapacityBytes(*v);
  for (const auto* v :
       {&wallMin_, &wallMax_, &x0_, &v0_, &acc_, &kx_, &kv_, &grabTarget_, &grabFrom_})
    bytes += CapacityBytes(*v);
  return bytes;
}

template size_t Model<float>::MemoryBytes() const;
template size_t Model<double>::MemoryBytes() const;

}  // namespace msd
