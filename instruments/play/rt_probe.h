// A hook for the real-time safety tests, shared by every host's audio thread (the live
// callback, the LV2 plugin's run() and work_response()): when a test interposes malloc, operator
// new, pthread_mutex_lock and the waits (tests/host/rt_interpose.cpp, linked in or preloaded),
// it defines `msd_rt_probe` and counts only between enter() and leave(), which the audio-thread
// entry points call around their own work. In a normal run there is no probe and the cost is one
// predictable branch per block.
#pragma once

#include <dlfcn.h>

extern "C" {
struct MsdRtProbe {
  void (*enter)();  // audio thread, first thing in the callback
  void (*leave)();  // audio thread, last thing in the callback
};
}

namespace msd {

// Control thread, at start-up: the probe a preloaded test library or the test executable
// exports as `msd_rt_probe` (found with dlsym), or nullptr.
inline const MsdRtProbe* FindRtProbe() {
  return static_cast<const MsdRtProbe*>(dlsym(RTLD_DEFAULT, "msd_rt_probe"));
}

// Calls enter() on construction and leave() on destruction when there is a probe.
class ScopedRtProbe {
 public:
  explicit ScopedRtProbe(const MsdRtProbe* probe) noexcept : probe_(probe) {
    if (probe_) probe_->enter();
  }
  ~ScopedRtProbe() {
    if (probe_) probe_->leave();
  }
  ScopedRtProbe(const ScopedRtProbe&) = delete;
  ScopedRtProbe& operator=(const ScopedRtProbe&) = delete;

 private:
  const MsdRtProbe* probe_;
};

}  // namespace msd
