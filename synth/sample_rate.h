#pragma once

// Sample-rate range shared by every synth unit (issue 3: 22,050 to 192,000 Hz).

namespace msd::synth {

inline constexpr float kMinSampleRate = 22050.0f;
inline constexpr float kMaxSampleRate = 192000.0f;

// Init() of every unit passes its argument through this: a rate outside the range is clamped
// to the nearest bound, and a NaN becomes kMinSampleRate. Units never see another rate.
constexpr float ClampSampleRate(float sampleRate) {
  if (!(sampleRate >= kMinSampleRate)) return kMinSampleRate;  // also catches NaN
  if (sampleRate > kMaxSampleRate) return kMaxSampleRate;
  return sampleRate;
}

}  // namespace msd::synth
