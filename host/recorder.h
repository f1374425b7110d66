// Recording while playing: the audio thread pushes each output block into a lock-free ring
// sized for seconds of audio; a writer thread drains it into a WAV file through render's
// streaming writer. A block that finds no room is counted as an overrun (never waited for).
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "fileformats/wav_writer.h"
#include "host/spsc_queue.h"

namespace msd::host {

class Recorder {
 public:
  // Control thread. Creates "path.tmp" (throws render::RenderError) and starts the writer.
  Recorder(const std::string& path, int sampleRate, int channels, double bufferSeconds = 4.0);
  ~Recorder();  // Stop(), swallowing errors
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Audio thread only (the single producer). Wait-free, never allocates: the whole block or,
  // when the ring is full, nothing and one overrun counted.
  bool Push(std::span<const float> interleaved) { return ring_.TryPushAll(interleaved); }

  // Control thread. Drains the ring, finalises the WAV (renames it onto path) and joins the
  // writer; idempotent. Call it after the audio thread stopped pushing. Throws
  // std::runtime_error naming the file when a write failed.
  void Stop();

  // Any thread.
  std::uint64_t Overruns() const { return ring_.Drops(); }
  // Any thread: frames the writer has appended so far.
  std::uint64_t FramesWritten() const { return framesWritten_.load(std::memory_order_relaxed); }
  int Channels() const { return channels_; }
  const std::string& Path() const { return path_; }

 private:
  void WriterLoop();
  bool Drain();  // writer thread: moves what is in the ring to the file; false if it was empty

  std::string path_;
  int channels_;
  SpscQueue<float> ring_;
  std::vector<float> chunk_;
  render::WavStreamWriter writer_;
  std::atomic<bool> running_{true};
  std::atomic<std::uint64_t> framesWritten_{0};
  std::string error_;  // writer thread, read after join
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace msd::host
