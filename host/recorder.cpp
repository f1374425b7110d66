#include "host/recorder.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace msd::host {

Recorder::Recorder(const std::string& path, int sampleRate, int channels, double bufferSeconds)
    : path_(path),
      channels_(channels),
      ring_(static_cast<std::size_t>(std::ceil(bufferSeconds * sampleRate)) * channels),
      chunk_(static_cast<std::size_t>(channels) * 8192) {
  render::WavFormat format;
  format.sampleRate = sampleRate;
  format.channels = channels;
  // Float: the file holds exactly what went to the device, overs included.
  format.sample = render::WavSampleFormat::kFloat32;
  writer_.Open(path, format);
  thread_ = std::thread([this] { WriterLoop(); });
}

Recorder::~Recorder() {
  try {
    Stop();
  } catch (const std::exception&) {
  }
}

bool Recorder::Drain() {
  bool any = false;
  for (;;) {
    // The producer pushes whole blocks of `channels_` samples, so a pop of a multiple of the
    // channel count never splits a frame once the ring holds it.
    const std::size_t avail = ring_.SizeApprox() / channels_ * channels_;
    if (avail == 0) return any;
    const std::size_t n =
        ring_.PopSome(std::span<float>(chunk_.data(), std::min(avail, chunk_.size())));
    writer_.Append(std::span<const float>(chunk_.data(), n));
    framesWritten_.fetch_add(n / channels_, std::memory_order_relaxed);
    any = true;
  }
}

void Recorder::WriterLoop() {
  try {
    while (running_.load(std::memory_order_acquire)) {
      // Polling keeps the audio thread free of any wake-up call; 5 ms is far inside the ring.
      if (!Drain()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    Drain();
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void Recorder::Stop() {
  if (stopped_) return;
  stopped_ = true;
  running_.store(false, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  if (!error_.empty()) {
    writer_.Abandon();
    throw std::runtime_error(error_);
  }
  writer_.Finalize();
}

}  // namespace msd::host
