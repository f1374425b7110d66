// The counts of tests/host/rt_interpose.cpp: calls made inside the audio callback.
#pragma once

#include <cstdint>

#include "instruments/play/rt_probe.h"

extern "C" {
struct RtProbeCounts {
  std::uint64_t callbacks, allocations, frees, mutexLocks;
};
RtProbeCounts msd_rt_probe_counts();
// Waits inside the callback: sleeps, semaphore and condition-variable waits.
std::uint64_t msd_rt_probe_waits();
extern MsdRtProbe msd_rt_probe;
}
