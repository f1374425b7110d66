// When the model ticks (docs/design.md, "Events fall on their sample"): tick k falls on sample
// floor(k * rate / tickRate), counted from the last change of rate, so the rate holds exactly
// over any length and ticks span block edges; or every N samples (ticks_every); or, with the
// external clock (tick_rate = "external"), once per `bang`. Audio thread only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace msd {

class TickClock {
 public:
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

  TickClock(double sampleRate, double tickRate, int ticksEvery, bool external)
      : sampleRate_(sampleRate), tickRate_(tickRate), ticksEvery_(ticksEvery), external_(external) {
    next_ = external_ ? kNever : 0;
  }

  // The sample on which tick k falls.
  std::int64_t TickSample(std::int64_t k) const {
    const std::int64_t since = k - tickAnchor_;
    if (ticksEvery_ > 0) return sampleAnchor_ + since * ticksEvery_;
    return sampleAnchor_ + static_cast<std::int64_t>(
                               std::floor(static_cast<double>(since) * sampleRate_ / tickRate_));
  }
  bool Due(std::int64_t sampleClock) const { return sampleClock >= next_; }
  // Samples until the next tick (kNever - sampleClock when none is due: no overflow).
  std::int64_t Until(std::int64_t sampleClock) const { return next_ - sampleClock; }
  double RateHz() const { return ticksEvery_ > 0 ? sampleRate_ / ticksEvery_ : tickRate_; }
  bool External() const { return external_; }

  // After tick number `ticks` - 1 ran (so `ticks` are done): when the next one falls.
  void AfterTick(std::int64_t ticks, std::int64_t sampleClock) {
    if (external_)  // one tick a `bang`, each on the next sample
      next_ = bangs_ > 0 ? (--bangs_, sampleClock) : kNever;
    else
      next_ = TickSample(ticks);
  }

  // From the next tick on, `hz` (clamped to 1 Hz .. the sample rate); the ticks keep their
  // count, their times restart from the next tick's sample. The external clock keeps its
  // bangs and only takes the rate (the voices' glide follows it). Returns the rate taken.
  double SetRate(double hz, std::int64_t ticks, std::int64_t sampleClock) {
    hz = std::clamp(hz, 1.0, sampleRate_);
    tickRate_ = hz;
    if (external_) return hz;
    const std::int64_t next = std::max(next_, sampleClock);
    ticksEvery_ = 0;
    tickAnchor_ = ticks;
    sampleAnchor_ = next;
    next_ = TickSample(ticks);
    return hz;
  }

  // `bang`: true when the caller must tick now (with the model's own clock, a bang takes the
  // next tick's place); otherwise the tick is queued for the next sample.
  bool Bang(std::int64_t sampleClock) {
    if (next_ == kNever) {
      next_ = sampleClock;
      return false;
    }
    if (external_) {
      ++bangs_;
      return false;
    }
    return true;
  }

 private:
  double sampleRate_;
  double tickRate_;  // Hz, when ticksEvery_ is 0
  int ticksEvery_;
  bool external_;
  std::int64_t tickAnchor_ = 0, sampleAnchor_ = 0;  // the last change of rate
  std::int64_t next_ = 0;
  int bangs_ = 0;  // bangs waiting for their tick
};

}  // namespace msd
