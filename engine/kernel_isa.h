// The instruction sets the tick's kernels are compiled for, and the choice between them.
//
// The kernels (engine/step_kernels.h) are compiled for the build's baseline (x86-64: SSE2)
// and, on x86-64, once more for AVX2, picked at run time when the CPU has it: the default
// build then runs the 13-D rows four doubles at a time without -march=native. Not FMA: AVX2
// alone performs the same IEEE operations in the same order, so both give the same bits
// (tests/engine/test_kernels.cpp checks it).
#pragma once

#include <string_view>

namespace msd {

template <typename S>
struct TickRows;  // engine/tick_rows.h

enum class KernelIsa { kBaseline, kAvx2 };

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
};

// Whether this build has kernels for `isa` and this CPU can run them.
bool KernelIsaAvailable(KernelIsa isa);
// The fastest available: AVX2 where the CPU has it (and the build's baseline lacks it).
KernelIsa BestKernelIsa();
std::string_view KernelIsaName(KernelIsa isa);  // "baseline", "avx2"

// The tables (nullptr for one this build lacks).
template <typename S>
const KernelTable<S>* BaselineKernels();
template <typename S>
const KernelTable<S>* Avx2Kernels();

}  // namespace msd
