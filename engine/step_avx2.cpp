// The tick's kernels compiled a second time, for AVX2 (engine/kernel_isa.h). GCC on x86-64
// only, and only when the baseline lacks AVX2 (a -march=native build has it already).
#include "engine/kernel_isa.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define MSD_HAVE_AVX2_KERNELS 1
// Every header the kernels use comes first, so the inline functions they define keep the
// baseline's code; only what step_kernels.h defines itself is compiled for AVX2.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "engine/model.h"
#include "engine/sum_squares.h"

#pragma GCC push_options
#pragma GCC target("avx2")  // not "fma": the same operations, so the same bits
#include "engine/step_kernels.h"
#pragma GCC pop_options
#endif

namespace msd {

#ifdef MSD_HAVE_AVX2_KERNELS
namespace {
struct IsaAvx2 {};
}  // namespace

template <typename S>
const KernelTable<S>* Avx2Kernels() {
  return &ModelKernels<IsaAvx2>::kTable<S>;
}
#else
template <typename S>
const KernelTable<S>* Avx2Kernels() {
  return nullptr;
}
#endif
template const KernelTable<float>* Avx2Kernels<float>();
template const KernelTable<double>* Avx2Kernels<double>();

}  // namespace msd
