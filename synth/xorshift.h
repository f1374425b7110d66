#pragma once

#include <cstdint>

namespace msd::synth {

// Marsaglia's xorshift32: a tiny deterministic generator owned by each unit (no global RNG,
// no std::random_device), so a render is the same bytes for the same seed.
class Xorshift32 {
 public:
  explicit Xorshift32(uint32_t seed = 0x9E3779B9u) { Seed(seed); }
  void Seed(uint32_t seed) { state_ = seed != 0 ? seed : 0x9E3779B9u; }  // 0 is a fixed point
  uint32_t Next() {
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }
  // Uniform in [0, 1).
  float NextUnit() { return static_cast<float>(Next() >> 8) * (1.0f / 16777216.0f); }
  // Uniform in [-1, 1).
  float NextBipolar() { return 2.0f * NextUnit() - 1.0f; }

 private:
  uint32_t state_;
};

}  // namespace msd::synth
