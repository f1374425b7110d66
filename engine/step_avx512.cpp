// The tick's kernels compiled a third time, for AVX-512 (F, VL, DQ, BW; engine/kernel_isa.h),
// eight doubles to a vector. GCC on x86-64 only, and only when the baseline lacks AVX-512F.
// As for AVX2 (step_avx2.cpp): not FMA, so the same IEEE operations in the same order and the
// same bits as the baseline.
#include "engine/kernel_isa.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX512F__)
#define MSD_HAVE_AVX512_KERNELS 1
// Every header the kernels use comes first, so the inline functions they define keep the
// baseline's code; only what step_kernels.h defines itself is compiled for AVX-512.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "engine/model.h"
#include "engine/sum_squares.h"

#pragma GCC push_options
// 512-bit vectors (GCC's generic tuning would keep 256); not "fma", and the file is compiled
// with -ffp-contract=off (engine/CMakeLists.txt): AVX-512F has FMA instructions of its own.
#pragma GCC target("avx2,avx512f,avx512vl,avx512dq,avx512bw,prefer-vector-width=512")
#include "engine/step_kernels.h"
#pragma GCC pop_options
#endif

namespace msd {

#ifdef MSD_HAVE_AVX512_KERNELS
namespace {
struct IsaAvx512 {
  static constexpr bool kMaskedRows = true;  // gather_rows3.h
};
}  // namespace

template <typename S>
const KernelTable<S>* Avx512Kernels() {
  return &ModelKernels<IsaAvx512>::kTable<S>;
}
#else
template <typename S>
const KernelTable<S>* Avx512Kernels() {
  return nullptr;
}
#endif
template const KernelTable<float>* Avx512Kernels<float>();
template const KernelTable<double>* Avx512Kernels<double>();

}  // namespace msd
