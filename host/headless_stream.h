// `--audio-api none`: the same session with no audio device. A timer thread calls
// AudioEngine::Process every block's duration (sleep_until, no drift), so the model ticks at
// its own rate; the output is discarded (or recorded). The pure mapping-layer use.
#pragma once

#include <atomic>
#include <thread>
#include <vector>

namespace msd::host {

class AudioEngine;

class HeadlessStream {
 public:
  HeadlessStream(int sampleRate, int bufferFrames, int channels);
  ~HeadlessStream();  // stops
  HeadlessStream(const HeadlessStream&) = delete;
  HeadlessStream& operator=(const HeadlessStream&) = delete;

  int BufferFrames() const { return frames_; }
  int SampleRate() const { return rate_; }
  void Start(AudioEngine& engine);  // control thread
  void Stop();                      // control thread; never throws
  bool Running() const { return running_.load(std::memory_order_acquire); }

 private:
  void Run(AudioEngine& engine);

  int rate_, frames_, channels_;
  std::vector<float> out_;
  std::atomic<bool> running_{false}, stop_{false};
  std::thread thread_;
};

}  // namespace msd::host
