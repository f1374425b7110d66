// Model::MemoryBytes: what the model's arrays hold, for the memory-per-element benchmark.
#include <string>

#include "engine/model.h"

namespace msd {

namespace {
template <typename V>
size_t Bytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}
}  // namespace

template <typename S>
size_t Model<S>::MemoryBytes() const {
  size_t bytes = sizeof(*this);
  for (const auto* v : {&pos_, &prev_, &vel_, &ext_, &force_, &invMass_, &rest_, &massValue_})
    bytes += Bytes(*v);
  bytes += Bytes(mobile_) + dir_.MemoryBytes();
  bytes += Bytes(m1_) + Bytes(m2_) + Bytes(kind_);
  for (const auto* v :
       {&k_, &d_, &d2_, &p_, &l0_, &lMin_, &lMax_, &prevL_, &sideDir_, &sideState_, &zeroDir_})
    bytes += Bytes(*v);
  bytes += Bytes(sideLink_) + Bytes(sideTable_) + Bytes(isLinear_);
  bytes += Bytes(linkPlan_) + Bytes(mobileRuns_) + Bytes(fixedMasses_) + Bytes(proxies_);
  bytes += Bytes(linkForce_) + Bytes(linkOn_) + Bytes(incidentStart_) + Bytes(incidentCursor_);
  bytes += Bytes(generalLinks_) + Bytes(incident_) + Bytes(slotOf_) + Bytes(linkClass_);
  for (const auto* v :
       {&slotRows_, &slotGround_, &rowGround_, &rowInvMass_, &rowWallMin_, &rowWallMax_})
    bytes += Bytes(*v);
  for (const auto* v :
       {&wallMin_, &wallMax_, &x0_, &v0_, &acc_, &kx_, &kv_, &grabTarget_, &grabFrom_})
    bytes += Bytes(*v);
  return bytes;
}

template size_t Model<float>::MemoryBytes() const;
template size_t Model<double>::MemoryBytes() const;

}  // namespace msd
