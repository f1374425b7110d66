#include "host/osc_clock.h"

#include <time.h>

#include <cmath>

#include "host/host_midi.h"

namespace msd::host {

namespace {

constexpr std::int64_t kNtpToUnixSeconds = 2208988800LL;  // 1900-01-01 to 1970-01-01
constexpr double kTwo32 = 4294967296.0;

std::int64_t WallNowNs() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return std::int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

}  // namespace

OscClock::OscClock() : wallMinusSteadyNs_(WallNowNs() - SteadyNowNs()) {}

void OscClock::Anchor(const void* player, std::int64_t sample0, std::int64_t ns0, int frames,
                      double rate) noexcept {
  const double blockNs = frames * 1e9 / rate;
  if (player == player_ && rate == mine_.rate && seq_.load(std::memory_order_relaxed) > 0) {
    const double predicted = static_cast<double>(mine_.ns) +
                             static_cast<double>(sample0 + frames - mine_.sample) * 1e9 / rate;
    // Late blocks are the callback's jitter (a stall, then catching up): the mapping stays.
    // Only a clock that keeps running more than a block late for kLateBlocks blocks in a
    // row, or a block that comes more than one block early, moves it.
    const double lateNs = static_cast<double>(ns0) - predicted;
    if (lateNs >= -blockNs) {
      late_ = lateNs > blockNs ? late_ + 1 : 0;
      if (late_ < kLateBlocks) return;  // keeps time
    }
  }
  late_ = 0;
  player_ = player;
  mine_ = Anchor_{sample0 + frames, ns0, rate};  // one block late, as MIDI
  const std::uint64_t s = seq_.load(std::memory_order_relaxed);
  seq_.store(s + 1, std::memory_order_relaxed);  // odd: writing
  std::atomic_thread_fence(std::memory_order_release);
  sample_.store(mine_.sample, std::memory_order_relaxed);
  ns_.store(mine_.ns, std::memory_order_relaxed);
  rate_.store(rate, std::memory_order_relaxed);
  seq_.store(s + 2, std::memory_order_release);
}

OscClock::Anchor_ OscClock::Read() const {
  for (;;) {
    const std::uint64_t s = seq_.load(std::memory_order_acquire);
    if (s % 2 == 1) continue;
    Anchor_ a{sample_.load(std::memory_order_relaxed), ns_.load(std::memory_order_relaxed),
              rate_.load(std::memory_order_relaxed)};
    std::atomic_thread_fence(std::memory_order_acquire);
    if (seq_.load(std::memory_order_relaxed) == s) return a;
  }
}

std::int64_t OscClock::SampleAt(std::int64_t ns) const {
  const Anchor_ a = Read();
  return a.sample + static_cast<std::int64_t>(
                        std::ceil(static_cast<double>(ns - a.ns) * a.rate * 1e-9 - 1e-6));
}

std::int64_t OscClock::NsOf(std::int64_t sample) const {
  const Anchor_ a = Read();
  return a.ns + static_cast<std::int64_t>(
                    std::ceil(static_cast<double>(sample - a.sample) * 1e9 / a.rate - 1e-6));
}

std::int64_t OscClock::SteadyNsOf(std::uint64_t timetag) const {
  const auto sec = static_cast<std::int64_t>(timetag >> 32) - kNtpToUnixSeconds;
  const auto frac = static_cast<double>(timetag & 0xffffffffu) / kTwo32;
  return sec * 1000000000 + std::llround(frac * 1e9) - wallMinusSteadyNs_;
}

std::uint64_t OscClock::TimetagOf(std::int64_t steadyNs) const {
  const std::int64_t wall = steadyNs + wallMinusSteadyNs_;
  const std::int64_t sec = wall / 1000000000, ns = wall % 1000000000;
  auto frac = static_cast<std::uint64_t>(std::ceil(static_cast<double>(ns) * kTwo32 * 1e-9));
  std::uint64_t s = static_cast<std::uint64_t>(sec + kNtpToUnixSeconds);
  if (frac >= (std::uint64_t{1} << 32)) {
    frac -= std::uint64_t{1} << 32;
    ++s;
  }
  return (s << 32) | frac;
}

}  // namespace msd::host
