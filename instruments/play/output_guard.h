// The last guard before a host hands samples on (the live callback, the LV2 plugin): NaN and
// Inf never leave; each becomes 0. Real-time safe.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>

namespace msd {

// Returns how many samples were replaced.
inline std::uint64_t SanitiseOutput(std::span<float> samples) noexcept {
  std::uint64_t replaced = 0;
  for (float& s : samples) {
    if (!std::isfinite(s)) {
      s = 0.0f;
      ++replaced;
    }
  }
  return replaced;
}

}  // namespace msd
