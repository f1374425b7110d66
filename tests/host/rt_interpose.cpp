// Real-time safety probe: interposes the allocator, operator new/delete,
// pthread_mutex_lock and the waits (sleeps, semaphores, condition variables), and counts the calls
// made on a thread while it is inside the audio callback (between msd_rt_probe.enter and .leave,
// see instruments/play/rt_probe.h). Linked into the offline test executable, and built as a preload
// library for the end-to-end run.
#include <dlfcn.h>
#include <pthread.h>
#include <semaphore.h>
#include <time.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "instruments/play/rt_probe.h"
#include "tests/host/rt_interpose.h"

extern "C" {
void* __libc_malloc(std::size_t);
void __libc_free(void*);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {

// initial-exec: no lazy TLS allocation, even in a preloaded library.
thread_local bool tInCallback __attribute__((tls_model("initial-exec"))) = false;
std::atomic<std::uint64_t> gCallbacks{0}, gAllocations{0}, gFrees{0}, gLocks{0}, gWaits{0};

using LockFn = int (*)(pthread_mutex_t*);
std::atomic<LockFn> gRealLock{nullptr}, gRealTryLock{nullptr};

inline void Count(std::atomic<std::uint64_t>& c) {
  if (tInCallback) c.fetch_add(1, std::memory_order_relaxed);
}

void Enter() {
  tInCallback = true;
  gCallbacks.fetch_add(1, std::memory_order_relaxed);
}
void Leave() {
  tInCallback = false;
}

// The real function behind an interposed one (a versioned symbol when `version` is given:
// glibc's plain dlsym of pthread_cond_wait finds the old ABI's).
template <typename Fn>
Fn Real(std::atomic<Fn>& slot, const char* name, const char* version = nullptr) {
  Fn f = slot.load(std::memory_order_acquire);
  if (!f) {
    f = reinterpret_cast<Fn>(version ? dlvsym(RTLD_NEXT, name, version) : dlsym(RTLD_NEXT, name));
    slot.store(f, std::memory_order_release);
  }
  return f;
}
using NanosleepFn = int (*)(const timespec*, timespec*);
using ClockNanosleepFn = int (*)(clockid_t, int, const timespec*, timespec*);
using SemWaitFn = int (*)(sem_t*);
using SemTimedWaitFn = int (*)(sem_t*, const timespec*);
using CondWaitFn = int (*)(pthread_cond_t*, pthread_mutex_t*);
using CondTimedWaitFn = int (*)(pthread_cond_t*, pthread_mutex_t*, const timespec*);
std::atomic<NanosleepFn> gRealNanosleep{nullptr};
std::atomic<ClockNanosleepFn> gRealClockNanosleep{nullptr};
std::atomic<SemWaitFn> gRealSemWait{nullptr};
std::atomic<SemTimedWaitFn> gRealSemTimedWait{nullptr};
std::atomic<CondWaitFn> gRealCondWait{nullptr};
std::atomic<CondTimedWaitFn> gRealCondTimedWait{nullptr};

LockFn Resolve(std::atomic<LockFn>& slot, const char* name) {
  LockFn f = slot.load(std::memory_order_acquire);
  if (!f) {
    f = reinterpret_cast<LockFn>(dlsym(RTLD_NEXT, name));
    slot.store(f, std::memory_order_release);
  }
  return f;
}

__attribute__((constructor)) void ResolveEarly() {
  Resolve(gRealLock, "pthread_mutex_lock");
  Resolve(gRealTryLock, "pthread_mutex_trylock");
}

__attribute__((destructor)) void Report() {
  if (const char* path = std::getenv("MSD_RT_PROBE_REPORT")) {
    if (std::FILE* f = std::fopen(path, "w")) {
      const RtProbeCounts c = msd_rt_probe_counts();
      std::fprintf(f, "callbacks %llu allocations %llu frees %llu mutex_locks %llu waits %llu\n",
                   (unsigned long long)c.callbacks, (unsigned long long)c.allocations,
                   (unsigned long long)c.frees, (unsigned long long)c.mutexLocks,
                   (unsigned long long)gWaits.load());
      std::fclose(f);
    }
  }
}

void* Aligned(std::size_t align, std::size_t n) {
  Count(gAllocations);
  return __libc_memalign(align, n);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) MsdRtProbe msd_rt_probe = {&Enter, &Leave};

RtProbeCounts msd_rt_probe_counts() {
  return {gCallbacks.load(), gAllocations.load(), gFrees.load(), gLocks.load()};
}

void* malloc(std::size_t n) {
  Count(gAllocations);
  return __libc_malloc(n);
}
void free(void* p) {
  if (p) Count(gFrees);
  __libc_free(p);
}
void* calloc(std::size_t a, std::size_t b) {
  Count(gAllocations);
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  Count(gAllocations);
  return __libc_realloc(p, n);
}
void* memalign(std::size_t align, std::size_t n) {
  return Aligned(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) {
  return Aligned(align, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) {
  *out = Aligned(align, n);
  return *out ? 0 : 12;  // ENOMEM
}

int pthread_mutex_lock(pthread_mutex_t* m) {
  Count(gLocks);
  return Resolve(gRealLock, "pthread_mutex_lock")(m);
}
int pthread_mutex_trylock(pthread_mutex_t* m) {
  Count(gLocks);
  return Resolve(gRealTryLock, "pthread_mutex_trylock")(m);
}

std::uint64_t msd_rt_probe_waits() {
  return gWaits.load();
}
int nanosleep(const timespec* t, timespec* rem) {
  Count(gWaits);
  return Real(gRealNanosleep, "nanosleep")(t, rem);
}
int clock_nanosleep(clockid_t c, int flags, const timespec* t, timespec* rem) {
  Count(gWaits);
  return Real(gRealClockNanosleep, "clock_nanosleep")(c, flags, t, rem);
}
int sem_wait(sem_t* s) {
  Count(gWaits);
  return Real(gRealSemWait, "sem_wait")(s);
}
int sem_timedwait(sem_t* s, const timespec* t) {
  Count(gWaits);
  return Real(gRealSemTimedWait, "sem_timedwait")(s, t);
}
int pthread_cond_wait(pthread_cond_t* c, pthread_mutex_t* m) {
  Count(gWaits);
  return Real(gRealCondWait, "pthread_cond_wait", "GLIBC_2.3.2")(c, m);
}
int pthread_cond_timedwait(pthread_cond_t* c, pthread_mutex_t* m, const timespec* t) {
  Count(gWaits);
  return Real(gRealCondTimedWait, "pthread_cond_timedwait", "GLIBC_2.3.2")(c, m, t);
}

}  // extern "C"

void* operator new(std::size_t n) {
  if (void* p = malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = Aligned(static_cast<std::size_t>(a), n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return operator new(n, a);
}
void operator delete(void* p) noexcept {
  free(p);
}
void operator delete[](void* p) noexcept {
  free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  free(p);
}
