// The wide tick (engine/wide_kernels.h) compiled for AVX2, picked at run time when the CPU
// has it (engine/wide_model.h). GCC on x86-64 only, and only when the baseline lacks it.
// Not FMA: the same IEEE operations in the same order, so the same bits as the baseline.
#include "engine/wide_model.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__AVX2__)
#define MSD_WIDE_BUILT 1
// Every header the kernel uses comes first, so only what wide_kernels.h defines itself is
// compiled for AVX2.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#pragma GCC push_options
#pragma GCC target("avx2")
#include "engine/wide_kernels.h"
#pragma GCC pop_options
#endif

namespace msd {

#ifdef MSD_WIDE_BUILT
namespace {
struct WideAvx2 {};
}  // namespace
template <typename S>
WideTick<S> WideTickAvx2(int dims) {
  return WideKernels<WideAvx2>::For<S>(dims);
}
#else
template <typename S>
WideTick<S> WideTickAvx2(int) {
  return nullptr;
}
#endif
template WideTick<float> WideTickAvx2<float>(int);
template WideTick<double> WideTickAvx2<double>(int);

}  // namespace msd
