#include "host/headless_stream.h"

#include <chrono>

#include "host/audio_engine.h"
#include "host/host_midi.h"

namespace msd::host {

HeadlessStream::HeadlessStream(int sampleRate, int bufferFrames, int channels)
    : rate_(sampleRate),
      frames_(bufferFrames),
      channels_(channels),
      out_(static_cast<std::size_t>(bufferFrames) * channels) {}

HeadlessStream::~HeadlessStream() {
  Stop();
}

void HeadlessStream::Start(AudioEngine& engine) {
  stop_.store(false);
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this, &engine] { Run(engine); });
}

void HeadlessStream::Stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  running_.store(false, std::memory_order_release);
}

void HeadlessStream::Run(AudioEngine& engine) {
  using Clock = std::chrono::steady_clock;
  const auto block = std::chrono::nanoseconds(
      static_cast<std::int64_t>(1e9 * frames_ / static_cast<double>(rate_)));
  auto next = Clock::now();
  while (!stop_.load(std::memory_order_acquire)) {
    const auto now = Clock::now();
    const bool late = now > next + block;  // a whole block behind: an xrun, as a device's
    if (late) next = now;
    engine.Process(out_.data(), frames_, SteadyNowNs(), late);
    next += block;
    std::this_thread::sleep_until(next);
  }
}

}  // namespace msd::host
