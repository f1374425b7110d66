// Flush-to-zero and denormals-are-zero: for the length of an engine tick (scoped), and for
// the audio thread as a whole (EnableFlushToZero, which the host calls in the callback).
//
// While the engine ticks: a decaying model spends its
// tail in the subnormal range, where x86 arithmetic is many times slower (measured 8x in
// float, tests/extremes); flushed, the motion reaches exact rest instead. Scoped: the
// caller's floating-point mode is restored, so the engine neither needs nor leaks the
// host's setting, and simulate, render and play compute alike.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace msd {

// The calling thread from now on (the audio thread: the voices decay into denormals too).
// No system call: one MXCSR (or FPCR) write.
inline void EnableFlushToZero() {
#if defined(__SSE__) || defined(__x86_64__)
  _mm_setcsr(_mm_getcsr() | 0x8040);  // FTZ (bit 15) | DAZ (bit 6)
#elif defined(__aarch64__)
  unsigned long fpcr;
  __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
  __asm__ volatile("msr fpcr, %0" ::"r"(fpcr | (1ul << 24)));  // FZ
#endif
}

class ScopedFlushDenormals {
 public:
#if defined(__SSE__) || defined(__x86_64__)
  // FTZ | DAZ. An MXCSR write costs more than the read: skipped when the thread already
  // flushes (the audio thread, EnableFlushToZero), which matters at one tick a sample.
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    if ((saved_ & 0x8040) != 0x8040) _mm_setcsr(saved_ | 0x8040);
  }
  ~ScopedFlushDenormals() {
    if ((saved_ & 0x8040) != 0x8040) _mm_setcsr(saved_);
  }

 private:
  unsigned saved_;
#else
  ScopedFlushDenormals() = default;                            // elsewhere the platform's default mode is kept
#endif
 public:
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;
};

}  // namespace msd
