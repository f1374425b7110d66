// Flush-to-zero and denormals-are-zero for the calling thread: a decaying physics model would
// otherwise spend its tail in denormal arithmetic, dozens of times slower.
#pragma once

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace msd::host {

// Audio thread (any thread; affects only the caller). No system call: one MXCSR write.
inline void EnableFlushToZero() {
#if defined(__SSE__) || defined(__x86_64__)
  _mm_setcsr(_mm_getcsr() | 0x8040);  // FTZ (bit 15) | DAZ (bit 6)
#elif defined(__aarch64__)
  unsigned long fpcr;
  __asm__ volatile("mrs %0, fpcr" : "=r"(fpcr));
  __asm__ volatile("msr fpcr, %0" ::"r"(fpcr | (1ul << 24)));  // FZ
#endif
}

}  // namespace msd::host
