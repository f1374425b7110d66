// A hint to the kernel that a large array may be backed by huge pages (Linux transparent
// huge pages, madvise mode): a model of a million masses is then faulted in 2 MiB at a time
// instead of 4 KiB, which is most of what building and copying it costs (docs/reliability.md,
// "Big scenes"). Only the 2 MiB-aligned part inside the array is advised; arrays under 4 MiB, and
// systems without madvise, are left alone. Nothing about the contents changes.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace msd {

inline void AdviseHugePages([[maybe_unused]] const void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (bytes < 2 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first)
    ::madvise(reinterpret_cast<void*>(first), last - first,
              MADV_HUGEPAGE);  // a hint: errors ignored
#endif
}

// The same for a std::vector's whole capacity (call it right after reserve, before the
// elements are written).
template <typename V>
void AdviseHugePages(const V& v) {
  AdviseHugePages(v.data(), v.capacity() * sizeof(typename V::value_type));
}

}  // namespace msd
