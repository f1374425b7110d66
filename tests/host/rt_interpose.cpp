// Real-time safety probe: interposes the allocator, operator new/delete and
// pthread_mutex_lock, and counts the calls made on a thread while it is inside the audio
// callback (between msd_rt_probe.enter and .leave, see host/rt_probe.h). Linked into
// the offline test executable, and built as a preload library for the end-to-end run.
#include <dlfcn.h>
#include <pthread.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "host/rt_probe.h"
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
std::atomic<std::uint64_t> gCallbacks{0}, gAllocations{0}, gFrees{0}, gLocks{0};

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
      std::fprintf(f, "callbacks %llu allocations %llu frees %llu mutex_locks %llu\n",
                   (unsigned long long)c.callbacks, (unsigned long long)c.allocations,
                   (unsigned long long)c.frees, (unsigned long long)c.mutexLocks);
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
