// A hook for the real-time safety tests: when a test interposes malloc, operator new and
// pthread_mutex_lock, it defines `msd_rt_probe` and counts only between Enter() and Leave(),
// which the callback calls around its own work. In a normal run there is no probe and the cost
// is one predictable branch per block.
#pragma once

extern "C" {
struct MsdRtProbe {
  void (*enter)();  // audio thread, first thing in the callback
  void (*leave)();  // audio thread, last thing in the callback
};
}

namespace msd::host {

// Control thread, at start-up: the probe a preloaded test library or the test executable
// exports as `msd_rt_probe` (found with dlsym), or nullptr.
const MsdRtProbe* FindRtProbe();

}  // namespace msd::host
