// A fixed-capacity single-producer single-consumer queue of plain structs (docs/design.md,
// "Threads and real time"). A power-of-two ring with acquire/release indices: the producer
// publishes a slot with a release store of tail_, the consumer sees it with an acquire load,
// and the same the other way for head_. The storage is allocated once, in the constructor;
// nothing after that allocates, locks or waits.
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>

namespace msd::host {

template <typename T>
class SpscQueue {
  static_assert(std::is_trivially_copyable_v<T>, "only plain structs cross threads");

 public:
  // Any thread, before the queue is shared. Capacity is rounded up to a power of two.
  explicit SpscQueue(std::size_t capacity)
      : capacity_(std::bit_ceil(std::max<std::size_t>(capacity, 2))),
        mask_(capacity_ - 1),
        slots_(std::make_unique<T[]>(capacity_)) {}
  SpscQueue(const SpscQueue&) = delete;
  SpscQueue& operator=(const SpscQueue&) = delete;

  // Producer thread only. Wait-free, never allocates. A full queue counts a drop.
  bool TryPush(const T& item) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - headCache_ >= capacity_) {
      headCache_ = head_.load(std::memory_order_acquire);
      if (tail - headCache_ >= capacity_) {
        drops_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[tail & mask_] = item;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Producer thread only. Wait-free, never allocates. All of `items` or nothing; when there
  // is no room for all of them it counts one drop and pushes none (the recorder keeps whole
  // blocks so that the channels stay interleaved).
  bool TryPushAll(std::span<const T> items) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (items.size() > capacity_ - (tail - headCache_)) {
      headCache_ = head_.load(std::memory_order_acquire);
      if (items.size() > capacity_ - (tail - headCache_)) {
        drops_.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
    }
    const std::size_t first = std::min(items.size(), capacity_ - (tail & mask_));
    std::copy_n(items.data(), first, &slots_[tail & mask_]);
    std::copy_n(items.data() + first, items.size() - first, &slots_[0]);
    tail_.store(tail + items.size(), std::memory_order_release);
    return true;
  }

  // Consumer thread only. Wait-free, never allocates.
  bool TryPop(T& item) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tailCache_) {
      tailCache_ = tail_.load(std::memory_order_acquire);
      if (head == tailCache_) return false;
    }
    item = slots_[head & mask_];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer thread only. Wait-free, never allocates. Pops up to out.size() items and returns
  // how many.
  std::size_t PopSome(std::span<T> out) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    tailCache_ = tail_.load(std::memory_order_acquire);
    const std::size_t n = std::min(out.size(), tailCache_ - head);
    const std::size_t first = std::min(n, capacity_ - (head & mask_));
    std::copy_n(&slots_[head & mask_], first, out.data());
    std::copy_n(&slots_[0], n - first, out.data() + first);
    head_.store(head + n, std::memory_order_release);
    return n;
  }

  // Any thread: a snapshot that may be stale by the time it returns.
  std::size_t SizeApprox() const {
    return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
  }
  // Any thread.
  std::uint64_t Drops() const { return drops_.load(std::memory_order_relaxed); }
  // Any thread.
  std::size_t Capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  const std::size_t mask_;
  std::unique_ptr<T[]> slots_;
  // Each index sits on its own cache line with the other side's cached copy of it.
  alignas(64) std::atomic<std::size_t> tail_{0};  // written by the producer
  std::size_t headCache_ = 0;                     // producer's copy of head_
  alignas(64) std::atomic<std::size_t> head_{0};  // written by the consumer
  std::size_t tailCache_ = 0;                     // consumer's copy of tail_
  alignas(64) std::atomic<std::uint64_t> drops_{0};
};

}  // namespace msd::host
