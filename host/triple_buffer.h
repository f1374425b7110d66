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
 public:
  // Writer thread only. Wait-free: copies the value into the back slot and publishes it.
  void Write(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "only plain structs are copied across");
    Back() = value;
    Publish();
  }
  // Writer thread only, for values filled in place (preallocated, not copied): the back
  // slot, then Publish swaps it with the middle one.
  T& Back() { return slots_[back_]; }
  void Publish() {
    // release: the reader that takes this slot sees what was written to it.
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

  // Before either thread uses it: each of the three slots (to give them their capacity).
  template <typename F>
  void ForEachSlot(F&& f) {
    for (T& slot : slots_) f(slot);
  }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  T slots_[3]{};
  std::uint8_t back_ = 0;                // writer's slot
  std::atomic<std::uint8_t> middle_{1};  // the hand-over slot, with the kFresh bit
  std::uint8_t front_ = 2;               // reader's slot
};

}  // namespace msd::host
