// A model's debug switches and probes (issue 25, finding 6: apart from the Model's surface),
// for benchmarks and tests. None changes the physics: the bits are the same either way, up
// to the rounding order where a switch says so. Audio thread (the model's owner) unless said.
#pragma once

#include "engine/kernel_isa.h"
#include "engine/model.h"

namespace msd {

struct ModelDebug {
  // With false, every link runs through the general kernel and every mass through the plain
  // per-mass loop, so a benchmark can show what specialisation gains. Same physics either
  // way, up to rounding order.
  template <typename S>
  static void SetSpecialisedKernels(Model<S>& m, bool on) {
    m.specialised_ = on;
  }
  // Whether a step of the report's scheme runs the fused kernel of a 1-D chain (the plan is
  // one run of offset 1 through every mass, specialised kernels on).
  template <typename S>
  static bool UsesChainKernel(Model<S>& m) {
    m.PreparePlan();
    return m.IsChain();
  }
  template <typename S>
  static bool UsesChainKernel(Model<S>&& m) {
    return UsesChainKernel(m);
  }
  // The instruction set the kernels run in (engine/kernel_isa.h): BestKernelIsa() from the
  // start. SetKernelIsa returns false, and changes nothing, when `isa` is not available.
  // Same bits either way.
  template <typename S>
  static bool SetKernelIsa(Model<S>& m, KernelIsa isa) {
    return m.SetKernelIsa(isa);
  }
  template <typename S>
  static KernelIsa GetKernelIsa(const Model<S>& m) {
    return m.isa_;
  }
  // The links' layout (GatherLayout, engine/model.h); same bits either way. Rebuilds the
  // plan at the next Step (allocates the first time the gathered layout is taken): off the
  // audio thread.
  template <typename S>
  static void SetGatherLayout(Model<S>& m, GatherLayout layout) {
    m.gatherMode_ = layout;
    m.planDirty_ = true;
  }
  // Whether the plan (as PreparePlan makes it now) uses the gathered layout.
  template <typename S>
  static bool UsesGatherLayout(Model<S>& m) {
    m.PreparePlan();
    return m.gather_;
  }
  template <typename S>
  static bool UsesGatherLayout(Model<S>&& m) {
    return UsesGatherLayout(m);
  }
  // Whether the gathered layout takes its slot form (TickRows::slotRows), and with how many
  // slots a mass (4 or Model::kMaxSlots; 0 when not).
  template <typename S>
  static int SlotsPerMass(Model<S>& m) {
    m.PreparePlan();
    return m.slots_ ? m.slotCount_ : 0;
  }
  // How the slot form finds ground damping (GatherKernels::kGround*): 0 none, 1 each slot's D2
  // (TickRows::slotGround), 2 one D2 for each mass's first slots (TickRows::rowGround).
  template <typename S>
  static int SlotGroundForm(Model<S>& m) {
    m.PreparePlan();
    if (!m.slots_) return 0;
    return !m.rowGround_.empty() ? 2 : !m.slotGround_.empty() ? 1 : 0;
  }
  // Another floor than Model::kMinThreadedElements (benchmarks: where do threads start to
  // pay?). Off the audio thread.
  template <typename S>
  static void SetMinThreadedElements(Model<S>& m, int elements) {
    m.minThreadedElements_ = elements;
    m.planDirty_ = true;
  }
};

}  // namespace msd
