#include "engine/tick_threads.h"

#include <sched.h>

#include <algorithm>

#include "engine/denormals.h"

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif
#if defined(__x86_64__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace msd {

namespace {

// About 20-60 µs of pause instructions before a waiting thread sleeps: longer than the gap
// between two ticks of a block (the mics, the exciters), shorter than the gap between blocks.
constexpr int kSpins = 4000;

inline void Pause() {
#if defined(__x86_64__) || defined(__SSE2__)
  _mm_pause();
#endif
}

void FutexWait(std::atomic<std::uint32_t>& word, std::uint32_t value) {
#if defined(__linux__)
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT_PRIVATE, value, nullptr,
          nullptr, 0);
#else
  word.wait(value);
#endif
}

void FutexWakeAll(std::atomic<std::uint32_t>& word) {
#if defined(__linux__)
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE_PRIVATE, 1 << 30, nullptr,
          nullptr, 0);
#else
  word.notify_all();
#endif
}

}  // namespace

TickThreads::TickThreads(int threads)
    : count_(std::clamp(threads, 1, kMaxThreads)),
      workerPolicy_(new std::atomic<int>[kMaxThreads]),
      workerPriority_(new std::atomic<int>[kMaxThreads]) {
  for (int w = 0; w < kMaxThreads; ++w) workerPolicy_[w] = -1, workerPriority_[w] = -1;
  workers_.reserve(static_cast<size_t>(count_ - 1));
  for (int t = 1; t < count_; ++t) workers_.emplace_back([this, t] { Work(t); });
}

TickThreads::~TickThreads() {
  stop_ = true;
  start_.fetch_add(1, std::memory_order_seq_cst);
  Wake(start_);
  for (std::thread& w : workers_) w.join();
}

void TickThreads::Wake(std::atomic<std::uint32_t>& word) noexcept {
  if (sleepers_.load(std::memory_order_seq_cst) > 0) FutexWakeAll(word);
}

void TickThreads::WaitWhile(std::atomic<std::uint32_t>& word, std::uint32_t value) noexcept {
  for (int i = 0; i < kSpins; ++i) {
    if (word.load(std::memory_order_acquire) != value) return;
    Pause();
  }
  sleepers_.fetch_add(1, std::memory_order_seq_cst);
  while (word.load(std::memory_order_seq_cst) == value) {
    sleeps_.fetch_add(1, std::memory_order_relaxed);
    FutexWait(word, value);
  }
  sleepers_.fetch_sub(1, std::memory_order_seq_cst);
}

void TickThreads::Barrier() noexcept {
  const std::uint32_t gen = generation_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == static_cast<std::uint32_t>(count_)) {
    arrived_.store(0, std::memory_order_relaxed);
    generation_.store(gen + 1, std::memory_order_seq_cst);
    Wake(generation_);
    return;
  }
  WaitWhile(generation_, gen);
}

void TickThreads::Run(Job job, void* ctx, int phases) noexcept {
  if (count_ == 1) {
    for (int p = 0; p < phases; ++p) job(ctx, 0, p);
    return;
  }
  const std::thread::id self = std::this_thread::get_id();
  if (self != caller_) {  // a new caller (the audio thread): the workers follow its priority
    caller_ = self;
    sched_param param{};
    callerPolicy_ = sched_getscheduler(0);
    callerPriority_ = sched_getparam(0, &param) == 0 ? param.sched_priority : 0;
    priorityEpoch_.fetch_add(1, std::memory_order_release);
  }
  job_ = job;
  ctx_ = ctx;
  phases_ = phases;
  start_.fetch_add(1, std::memory_order_seq_cst);
  Wake(start_);
  for (int p = 0; p < phases; ++p) {
    job(ctx, 0, p);
    Barrier();
  }
}

void TickThreads::FollowCallerPriority(int worker) noexcept {
  sched_param param{};
  param.sched_priority = callerPriority_;
  sched_setscheduler(0, callerPolicy_, &param);  // may be refused (no right to it): kept as is
  sched_param now{};
  sched_getparam(0, &now);
  workerPriority_[worker].store(now.sched_priority, std::memory_order_relaxed);
  workerPolicy_[worker].store(sched_getscheduler(0), std::memory_order_release);
}

void TickThreads::Work(int thread) noexcept {
  EnableFlushToZero();  // as the ticking thread's ScopedFlushDenormals: the same bits
  std::uint32_t seen = 0, epoch = 0;
  {
    sched_param now{};
    sched_getparam(0, &now);
    workerPriority_[thread - 1].store(now.sched_priority, std::memory_order_relaxed);
    workerPolicy_[thread - 1].store(sched_getscheduler(0), std::memory_order_release);
  }
  for (;;) {
    WaitWhile(start_, seen);
    seen = start_.load(std::memory_order_acquire);
    if (stop_) return;
    const std::uint32_t e = priorityEpoch_.load(std::memory_order_acquire);
    if (e != epoch) {
      epoch = e;
      FollowCallerPriority(thread - 1);
    }
    // The job's fields are read once: after the last barrier the caller may set the next.
    const Job job = job_;
    void* const ctx = ctx_;
    const int phases = phases_;
    if (enter_) enter_();
    for (int p = 0; p < phases; ++p) {
      job(ctx, thread, p);
      Barrier();
    }
    if (leave_) leave_();
  }
}

}  // namespace msd
