#pragma once

#include <cstdint>
#include <cstring>

// Eight-lane vectors (GCC/Clang vector extensions) for the oscillator bank's inner loop.
// They lower to two SSE registers on baseline x86-64 and to one AVX register with
// -march=native, and give the same bits as the scalar SineOfPhase (same operations, same
// order, no contraction).

namespace msd::synth::simd8 {

using F = float __attribute__((vector_size(32)));
using I = int32_t __attribute__((vector_size(32)));
using U = uint32_t __attribute__((vector_size(32)));

[[gnu::always_inline]] inline F LoadF(const float* p) {
  F v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline U LoadU(const uint32_t* p) {
  U v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void Store(float* p, F v) {
  std::memcpy(p, &v, sizeof v);
}
[[gnu::always_inline]] inline void Store(uint32_t* p, U v) {
  std::memcpy(p, &v, sizeof v);
}

// Lane-wise fast_sine.h SineOfPhase.
[[gnu::always_inline]] inline F SineOfPhase(U phase) {
  const F x = __builtin_convertvector(reinterpret_cast<I>(phase), F) * 4.656612873e-10f;
  const U sign = reinterpret_cast<U>(x) & 0x80000000u;
  const F ax = reinterpret_cast<F>(reinterpret_cast<U>(x) & 0x7fffffffu);
  const F fold = reinterpret_cast<F>(reinterpret_cast<U>(0.5f - ax) & 0x7fffffffu);
  const F ay = 0.5f - fold;
  const F y = reinterpret_cast<F>(reinterpret_cast<U>(ay) | sign);
  const F y2 = y * y;
  F p = y2 * 0.0777486268f - 0.598339897f;
  p = p * y2 + 2.55008594f;
  p = p * y2 - 5.16771059f;
  p = p * y2 + 3.14159265f;
  return p * y;
}

// Sum of the eight lanes in a fixed pairwise order.
[[gnu::always_inline]] inline float Sum(F v) {
  return ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
}

}  // namespace msd::synth::simd8
