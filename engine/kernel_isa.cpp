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
    case KernelIsa::kAvx512:
#if defined(__x86_64__) && defined(__GNUC__)
      // The subsets step_avx512.cpp is compiled for; libgcc's check includes the OS's support
      // for the ZMM and mask registers (XCR0).
      return Avx512Kernels<double>() != nullptr && __builtin_cpu_supports("avx2") &&
             __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
#else
      return false;
#endif
  }
  return false;
}

KernelIsa BestKernelIsa() {
  const char* forced = std::getenv("MSD_KERNEL_ISA");
  const std::string_view cap = forced ? forced : "";
  if (cap == "baseline") return KernelIsa::kBaseline;
  if (cap != "avx2" && KernelIsaAvailable(KernelIsa::kAvx512)) return KernelIsa::kAvx512;
  return KernelIsaAvailable(KernelIsa::kAvx2) ? KernelIsa::kAvx2 : KernelIsa::kBaseline;
}

std::string_view KernelIsaName(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kAvx2:
      return "avx2";
    case KernelIsa::kAvx512:
      return "avx512";
    case KernelIsa::kBaseline:
      break;
  }
  return "baseline";
}

}  // namespace msd
