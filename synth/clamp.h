#pragma once

namespace msd::synth {

// Clamp that maps NaN to `fallback` (std::clamp would pass NaN through). Every parameter
// setter uses it, so that no out-of-range or non-finite input can reach the audio path.
constexpr float ClampParam(float x, float lo, float hi, float fallback) {
  if (x != x) return fallback;  // NaN
  if (x < lo) return lo;
  if (x > hi) return hi;
  return x;
}

}  // namespace msd::synth
