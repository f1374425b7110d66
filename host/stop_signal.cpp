#include "host/stop_signal.h"

#include <atomic>
#include <csignal>

namespace msd::host {

namespace {
std::atomic<int> gStopSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "used from a signal handler");

extern "C" void OnStopSignal(int signal) {
  gStopSignal.store(signal, std::memory_order_relaxed);
}
}  // namespace

void InstallStopSignals() {
  struct sigaction sa {};
  sa.sa_handler = &OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking read in the control loop returns EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool StopRequested() {
  return gStopSignal.load(std::memory_order_relaxed) != 0;
}
int StopSignal() {
  return gStopSignal.load(std::memory_order_relaxed);
}

}  // namespace msd::host
