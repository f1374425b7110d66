// The threads that tick one model together (issue 29, `--threads N`): N - 1 workers made at
// load, and the caller (the audio thread, or render's) as thread 0. A tick is a job of phases
// (the gathered layout's link pass, then its mass pass: engine/gather_kernels.h); every
// thread runs its share of a phase, then waits on a barrier that spins, then sleeps on a futex.
// Run neither allocates nor locks (no mutex, no condition variable: atomics and the futex
// system call), so it may run on the audio thread.
//
// The workers take the scheduling policy and priority of the thread that calls Run, the first
// time a new thread calls it (the audio thread of `play` runs at real-time priority: its
// workers then run at the same), by the system calls sched_getscheduler / sched_setscheduler
// on their own thread, once.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace msd {

class TickThreads {
 public:
  static constexpr int kMaxThreads = 16;
  // Makes threads - 1 workers (1 <= threads <= kMaxThreads; clamped). Allocates: at load.
  explicit TickThreads(int threads);
  ~TickThreads();
  TickThreads(const TickThreads&) = delete;
  TickThreads& operator=(const TickThreads&) = delete;

  int Count() const { return count_; }

  // job(ctx, thread, phase) on every thread, for phase = 0 .. phases - 1, with a barrier after
  // each phase; returns when every thread has finished the last. One caller at a time.
  using Job = void (*)(void* ctx, int thread, int phase);
  void Run(Job job, void* ctx, int phases) noexcept;

  // The real-time probe (instruments/play/rt_probe.h) each worker calls around its share of a
  // job, so that the RtSafety tests count the workers' allocations, locks and waits too.
  // Before the first Run.
  void SetProbe(void (*enter)(), void (*leave)()) noexcept {
    enter_ = enter;
    leave_ = leave;
  }

  // How many times a thread went to sleep on the barrier's futex (after its spins).
  std::uint64_t Sleeps() const { return sleeps_.load(std::memory_order_relaxed); }
  // The scheduling policy and priority worker `w` (0 .. Count() - 2) runs at, as it last
  // took them (its own sched_getscheduler after it followed the caller's); -1 before.
  int WorkerPolicy(int w) const { return workerPolicy_[w].load(std::memory_order_acquire); }
  int WorkerPriority(int w) const { return workerPriority_[w].load(std::memory_order_acquire); }

 private:
  void Work(int thread) noexcept;
  void Barrier() noexcept;
  void WaitWhile(std::atomic<std::uint32_t>& word, std::uint32_t value) noexcept;
  void Wake(std::atomic<std::uint32_t>& word) noexcept;
  void FollowCallerPriority(int worker) noexcept;

  int count_;
  std::vector<std::thread> workers_;
  Job job_ = nullptr;
  void* ctx_ = nullptr;
  int phases_ = 0;
  bool stop_ = false;
  void (*enter_)() = nullptr;
  void (*leave_)() = nullptr;
  // The caller's scheduling, read when a new thread calls Run (epoch counts the changes).
  std::thread::id caller_{};
  std::atomic<std::uint32_t> priorityEpoch_{0};
  int callerPolicy_ = 0, callerPriority_ = 0;
  std::unique_ptr<std::atomic<int>[]> workerPolicy_, workerPriority_;

  alignas(64) std::atomic<std::uint32_t> start_{0};  // bumped by Run: a job waits
  alignas(64) std::atomic<std::uint32_t> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> generation_{0};  // bumped when all have arrived
  alignas(64) std::atomic<int> sleepers_{0};
  std::atomic<std::uint64_t> sleeps_{0};
};

}  // namespace msd
