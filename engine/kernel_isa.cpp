#include "engine/kernel_isa.h"

#include <cstdlib>
#include <string_view>

namespace msd {

bool KernelIsaAvailable(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kBaseline:
      return true;
    case KernelIsa::kAvx2:
#if defined(__x86_64__) && defined(__GNUC__)
      // libgcc's check includes the OS's support for the YMM registers (XCR0).
      return Avx2Kernels<double>() != nullptr && __builtin_cpu_supports("avx2");
#else
      return false;
#endif
  }
  return false;
}

KernelIsa BestKernelIsa() {
  // MSD_KERNEL_ISA=baseline forces the baseline, to compare or to rule the dispatch out.
  const char* forced = std::getenv("MSD_KERNEL_ISA");
  if (forced && std::string_view(forced) == "baseline") return KernelIsa::kBaseline;
  return KernelIsaAvailable(KernelIsa::kAvx2) ? KernelIsa::kAvx2 : KernelIsa::kBaseline;
}

std::string_view KernelIsaName(KernelIsa isa) {
  return isa == KernelIsa::kAvx2 ? "avx2" : "baseline";
}

}  // namespace msd
