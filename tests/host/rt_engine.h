// What the real-time tests of tests/host share (test_rt_safety.cpp, test_rt_mpe.cpp,
// test_rt_threads.cpp, test_rt_flock.cpp): the real AudioEngine with the probe of
// rt_interpose.cpp set, and the probe's counts over a window of the test's callbacks.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>

#include "host/audio_engine.h"
#include "tests/host/rt_interpose.h"

namespace msd::host {

// The engine's configuration in these tests: `rate`, blocks of up to 256 frames.
inline EngineConfig RtConfig(double rate) {
  EngineConfig config;
  config.sampleRate = rate;
  config.maxBlockFrames = 256;
  return config;
}

// The real AudioEngine on `player`, its callbacks probed: the interposer counts between the
// probe's enter() and leave(), which Process calls around its work.
class ProbedEngine : public AudioEngine {
 public:
  ProbedEngine(const EngineConfig& config, std::unique_ptr<ScenePlayer> player)
      : AudioEngine(config, std::move(player)) {
    SetRtProbe(&msd_rt_probe);
  }
};

// What the probe counted from a window's start to Counts(): the callbacks (and the tick
// workers' entries, engine/tick_threads.h), and inside them the allocations, frees, mutex
// locks and waits.
struct RtCounts {
  std::uint64_t callbacks, allocations, frees, mutexLocks, waits;
};

class RtWindow {
 public:
  RtWindow() : before_(msd_rt_probe_counts()), waitsBefore_(msd_rt_probe_waits()) {}
  RtCounts Counts() const {
    const RtProbeCounts after = msd_rt_probe_counts();
    return {after.callbacks - before_.callbacks, after.allocations - before_.allocations,
            after.frees - before_.frees, after.mutexLocks - before_.mutexLocks,
            msd_rt_probe_waits() - waitsBefore_};
  }

 private:
  RtProbeCounts before_;
  std::uint64_t waitsBefore_;
};

}  // namespace msd::host
