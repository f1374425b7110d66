// Flush-to-zero and denormals-are-zero while the engine ticks. A decaying model spends its
// tail in the subnormal range, where x86 arithmetic is many times slower (measured 8x in
// float, tests/extremes); flushed, the motion reaches exact rest instead. Scoped: the
// caller's floating-point mode is restored, so the engine neither needs nor leaks the
// host's setting, and simulate, render and play compute alike.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace msd {

class ScopedFlushDenormals {
 public:
#if defined(__SSE__) || defined(__x86_64__)
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    _mm_setcsr(saved_ | 0x8040);
  }  // FTZ | DAZ
  ~ScopedFlushDenormals() {
    _mm_setcsr(saved_);
  }

 private:
  unsigned saved_;
#else
  ScopedFlushDenormals() = default;  // elsewhere the platform's default mode is kept
#endif
 public:
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;
};

}  // namespace msd
