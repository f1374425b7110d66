#pragma once

#include <cmath>
#include <cstdint>

// Phase-accumulator sine shared by the additive voices (report §5.1.2, §5.3.2).
// A phase is a uint32_t covering one cycle: 2^32 == 2*pi. Integer phase makes the
// accumulator exact (wrap-around is free and n additions equal one multiply), which is what
// makes the oscillator bank bit-identical for any block size.

namespace msd::synth {

// Phase increment for `hz` at `sampleRate`; hz must already be in [0, sampleRate/2].
inline uint32_t PhaseIncrement(double hz, double sampleRate) {
  double cycles = hz / sampleRate;  // in [0, 0.5]
  double inc = cycles * 4294967296.0 + 0.5;
  if (inc > 2147483647.0) inc = 2147483647.0;  // keep increments signed-representable
  return static_cast<uint32_t>(inc);
}

// sin(2*pi*phase/2^32). Max error 1.8e-7 (-134 dB), branch-free so loops over it vectorise.
// x = phase as signed / 2^31 is in [-1, 1); fold to y in [-1/2, 1/2] with sin(pi*x) ==
// sin(pi*(sgn(x) - x)), then an odd degree-9 least-squares polynomial in y.
inline float SineOfPhase(uint32_t phase) {
  float x = static_cast<float>(static_cast<int32_t>(phase)) * 4.656612873e-10f;  // 2^-31
  float ay = 0.5f - std::fabs(0.5f - std::fabs(x));                              // |y|
  float y = std::copysign(ay, x);
  float y2 = y * y;
  float p = 0.0777486268f;
  p = p * y2 - 0.598339897f;
  p = p * y2 + 2.55008594f;
  p = p * y2 - 5.16771059f;
  p = p * y2 + 3.14159265f;
  return p * y;
}

}  // namespace msd::synth
