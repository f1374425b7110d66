// The instruction sets the tick's kernels are compiled for, and the choice between them.
//
// The kernels (engine/step_kernels.h) are compiled for the build's baseline (x86-64: SSE2)
// and, on x86-64, once more for AVX2 and once for AVX-512 (step_avx2.cpp, step_avx512.cpp),
// picked at run time when the CPU (and the OS, for the wider registers) has them: the default
// build then runs four or eight doubles at a time without -march=native. Not FMA: the wider
// sets alone perform the same IEEE operations in the same order, so all give the same bits
// (tests/engine/test_kernels.cpp checks it).
#pragma once

#include <string_view>

namespace msd {

template <typename S>
struct TickRows;  // engine/tick_rows.h

enum class KernelIsa { kBaseline, kAvx2, kAvx512 };

// The mass stages of the velocity schemes (KernelTable::velocityMasses).
enum class VelocityStage {
  kSymplecticEuler,  // v += h F/M; x += h v
  kVerletPredict,    // a = F/M; x += h v + h^2 a / 2; v += h a (predicted)
  kVerletCorrect,    // v += h (a' - a) / 2
  kRk4,              // one of RK4's four stages (the stage number is passed with it)
};

// The entry points a tick calls through (Model::Step, step.cpp).
template <typename S>
struct KernelTable {
  // Adds every link's force to the masses' force rows (eq. 4.11-4.26).
  void (*evalLinks)(const TickRows<S>&, const S* pos, const S* prev, const S* vel, S invH,
                    bool updatePrevLength);
  // The report's mass stage (eq. 4.5-4.7) into `next`; true when the guard must look.
  bool (*msdMasses)(const TickRows<S>&, S h2, const S* prev, S* next);
  // A velocity scheme's mass stage, at the scene's width.
  void (*velocityMasses)(const TickRows<S>&, VelocityStage stage, int rk4Stage, S h);
  // A 1-D chain's whole step in the report's scheme (links, forces, masses), in place over
  // prev; fresh: the force rows start from 0 (else from the messages in them). As msdMasses.
  bool (*chainMsd)(const TickRows<S>&, S h2, S invH, bool fresh);
  // The gathered layout (engine/gather_kernels.h): the link pass for links [first, last),
  // each link's F·d into its own row; the mass pass for masses [first, last), summing each
  // mass's forces in link order; and that pass fused with the report's mass stage, in place
  // over prev (true when the guard must look).
  void (*linkPass)(const TickRows<S>&, int first, int last, const S* pos, const S* vel, S invH,
                   bool updatePrevLength);
  void (*forcePass)(const TickRows<S>&, int first, int last, const S* pos, const S* prev,
                    const S* vel, S invH);
  bool (*msdPass)(const TickRows<S>&, int first, int last, S h2, S invH);
};

// Whether this build has kernels for `isa` and this CPU can run them.
bool KernelIsaAvailable(KernelIsa isa);
// The fastest available: AVX-512, else AVX2, where the CPU has it (and the build's baseline
// lacks it). MSD_KERNEL_ISA=baseline or =avx2 caps the choice (to compare, or to rule the
// dispatch out).
KernelIsa BestKernelIsa();
std::string_view KernelIsaName(KernelIsa isa);  // "baseline", "avx2", "avx512"

// The tables (nullptr for one this build lacks).
template <typename S>
const KernelTable<S>* BaselineKernels();
template <typename S>
const KernelTable<S>* Avx2Kernels();
template <typename S>
const KernelTable<S>* Avx512Kernels();

}  // namespace msd
