// Future OSC bundles, held on the control thread until their time comes (docs/osc.md, "Time
// tags"). liblo's own queue is not used: the receiver decodes each datagram itself (no
// lo_server), and a message of a bundle whose time tag lies ahead is copied here, in one of
// a fixed number of slots allocated at construction. A message that finds every slot taken, or
// is too large for a slot, is refused and counted (overflow).
//
// Release happens ahead of time: a message that the audio thread can place on its tick
// (`exact`: an msd message or a scene command) leaves the pool `lead` nanoseconds before its
// time, and is posted stamped with the sample its time tag names, so the tick it lands on does
// not depend on when this thread wakes (ScenePlayer::ApplyAt). The others (notes, presets,
// queries) leave at their time.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "host/osc_receiver.h"

namespace msd::host {

class OscTimedPool {
 public:
  static constexpr std::size_t kMaxPath = 128, kMaxText = 1024, kMaxArgs = 64;
  static constexpr std::int64_t kEmpty = std::numeric_limits<std::int64_t>::max();
  // No state grows with time (docs/reliability.md): a message is held at most this far ahead
  // of its arrival, so every held message leaves (expires into its time) within a minute.
  static constexpr std::int64_t kMaxAheadNs = 60'000'000'000;

  // `perSender`: the slots one sender (host and port) may take; 0 means a quarter of them.
  explicit OscTimedPool(int capacity, int perSender = 0);

  enum class HoldResult : std::uint8_t { kHeld, kFull, kSenderFull, kTooLarge, kTooFarAhead };
  // Holds a copy of `in` due at steady time `dueNs`, to leave at `releaseNs`; `nowNs` is the
  // time it arrived. Anything but kHeld is counted as overflow.
  HoldResult Hold(const OscIncoming& in, std::int64_t dueNs, std::int64_t releaseNs,
                  std::int64_t nowNs);
  // The words of a refusal: "timed pool full (1024 messages held)" and the others.
  std::string Refusal(HoldResult r) const;
  // Drops every held message (an untimed /msd/reset); returns how many.
  std::size_t Clear();
  // Hands every message whose release time is at or before `nowNs` to `handle`, in the order
  // of their due times (ties in arrival order). Returns how many.
  int Release(std::int64_t nowNs,
              const std::function<void(const OscIncoming& in, std::int64_t dueNs)>& handle);
  std::int64_t NextReleaseNs() const;  // kEmpty when nothing is held

  std::size_t Capacity() const { return slots_.size(); }
  std::size_t PerSender() const { return perSender_; }
  std::size_t Size() const { return used_; }
  std::uint64_t HeldTotal() const { return held_; }
  std::uint64_t Overflow() const { return overflow_; }

 private:
  struct Slot {
    bool used = false;
    std::uint64_t seq = 0;
    std::int64_t dueNs = 0, releaseNs = 0;
    OscReply from;
    std::size_t pathLen = 0, argc = 0;
    char path[kMaxPath];
    char text[kMaxText];  // the string arguments, one after another
    OscArg args[kMaxArgs];
  };
  std::vector<Slot> slots_;
  std::size_t perSender_ = 1;
  std::size_t used_ = 0;
  std::uint64_t seq_ = 0, held_ = 0, overflow_ = 0;
};

}  // namespace msd::host
