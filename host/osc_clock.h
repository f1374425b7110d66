// OSC time on the audio clock (docs/osc.md, "Time tags"). The audio thread anchors each block:
// the callback entered at steady time ns0 renders the player's samples s0 .. s0+frames-1, and
// as MIDI does (AudioEngine::FrameOffset) sample s stands for the time
// ns0 + (s - s0 - frames) / rate: one block late, so a time within the coming block falls on
// its own sample. OSC time tags (NTP: seconds since 1900, 32-bit fraction) are wall-clock
// time; one offset between the wall clock and the steady clock, taken at construction, maps
// both ways, so the time a bundle names and the time an outgoing bundle carries agree exactly.
// The mapping holds still while the callback keeps time: the audio thread re-anchors when
// the player changes (its samples restart), when a block comes more than one block's
// duration earlier than the anchor puts it, or when kLateBlocks blocks in a row come more
// than a block late (a device clock that drifts; a single stall does not move it), so the
// sample a time tag names and the time an outgoing bundle carries are computed on one
// mapping. The anchor is a seqlock of atomics: the audio thread never waits, readers retry.
#pragma once

#include <atomic>
#include <cstdint>

namespace msd::host {

class OscClock {
 public:
  static constexpr std::uint64_t kImmediately = 1;  // OSC's time tag "now"

  OscClock();

  // Audio thread, each block (`player` tells the players apart): wait-free.
  void Anchor(const void* player, std::int64_t sample0, std::int64_t ns0, int frames,
              double rate) noexcept;
  std::uint64_t Reanchors() const { return seq_.load(std::memory_order_relaxed) / 2; }
  bool Anchored() const { return seq_.load(std::memory_order_acquire) > 0; }

  // Any thread. The first sample at or after steady time `ns`, and the steady time of `sample`.
  std::int64_t SampleAt(std::int64_t ns) const;
  std::int64_t NsOf(std::int64_t sample) const;

  // Any thread: an OSC time tag as steady nanoseconds, and back.
  std::int64_t SteadyNsOf(std::uint64_t timetag) const;
  std::uint64_t TimetagOf(std::int64_t steadyNs) const;

 private:
  struct Anchor_ {
    std::int64_t sample, ns;  // time(s) = ns + (s - sample) / rate
    double rate;
  };
  Anchor_ Read() const;

  std::int64_t wallMinusSteadyNs_;  // CLOCK_REALTIME - steady, at construction
  std::atomic<std::uint64_t> seq_{0};
  std::atomic<std::int64_t> sample_{0}, ns_{0};
  std::atomic<double> rate_{48000};
  // Audio thread only: the anchor as last stored.
  static constexpr int kLateBlocks = 64;
  const void* player_ = nullptr;
  int late_ = 0;
  Anchor_ mine_{0, 0, 48000};
};

}  // namespace msd::host
