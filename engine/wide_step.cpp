// The wide tick (engine/wide_kernels.h) for the build's baseline, and the table of the
// instruction sets it is compiled for.
#include "engine/wide_kernels.h"

namespace msd {

namespace {
struct WideBaseline {};
}  // namespace

template <typename S>
WideTick<S> WideTickAvx2(int dims);  // wide_step_avx2.cpp (nullptr where not built)
template <typename S>
WideTick<S> WideTickAvx512(int dims);

template <typename S>
WideTick<S> WideTickFor(WideIsa isa, int dims) {
  switch (isa) {
    case WideIsa::kAvx2:
      return WideTickAvx2<S>(dims);
    case WideIsa::kAvx512:
      return WideTickAvx512<S>(dims);
    default:
      return WideKernels<WideBaseline>::For<S>(dims);
  }
}
template WideTick<float> WideTickFor<float>(WideIsa, int);
template WideTick<double> WideTickFor<double>(WideIsa, int);

}  // namespace msd
