// A triple buffer for state snapshots: one writer (the audio thread) publishes whole values,
// one reader (the display) takes the newest one. Neither side ever blocks or waits; a reader
// that is slower than the writer just skips snapshots.
#pragma once

#include <atomic>
#include <cstdint>
#include <type_traits>

namespace msd::host {

template <typename T>
class TripleBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "only plain structs cross threads");

 public:
  // Writer thread only. Wait-free: fills the back slot and swaps it with the middle one.
  void Write(const T& value) {
    slots_[back_] = value;
    // release: the reader that takes this slot sees the value written above.
    back_ = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) &
            kIndex;
  }

  // Reader thread only. Wait-free: takes the newest published value, if any, else returns the
  // one it returned last (a default T before the first Write).
  const T& Read() {
    if (middle_.load(std::memory_order_relaxed) & kFresh)
      front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    return slots_[front_];
  }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  T slots_[3]{};
  std::uint8_t back_ = 0;                // writer's slot
  std::atomic<std::uint8_t> middle_{1};  // the hand-over slot, with the kFresh bit
  std::uint8_t front_ = 2;               // reader's slot
};

}  // namespace msd::host
