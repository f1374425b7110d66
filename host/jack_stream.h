#pragma once
// A JACK client of its own for scenes of more than two channels (`play --audio-api jack`): one
// output port a channel, `out_1` ... `out_N`, each connected to the server's physical playback
// port of its number when there is one. Stereo and mono play through RtAudio as before
// (`outport 0/1`, host/audio_stream.h); RtAudio names its ports itself and opens no more than
// the device has, hence this.

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "host/audio_stream.h"

typedef struct _jack_client jack_client_t;
typedef struct _jack_port jack_port_t;

namespace msd::host {

class AudioEngine;

class JackStream {
 public:
  // Control thread. Opens the client and its ports (not active). `failed(text)` is called on
  // the server's shutdown, from JACK's thread. Throws HostError with one line.
  JackStream(const AudioStreamOptions& options, void (*failed)(const char* text));
  ~JackStream();  // deactivates and closes
  JackStream(const JackStream&) = delete;
  JackStream& operator=(const JackStream&) = delete;

  int BufferFrames() const { return bufferFrames_; }
  int SampleRate() const { return sampleRate_; }
  // Control thread: activates the client, then connects out_k to system:playback_k.
  void Start(AudioEngine& engine);
  void Stop() noexcept;
  bool Running() const;

 private:
  static int Process(std::uint32_t frames, void* self) noexcept;
  static int Xrun(void* self) noexcept;
  static void Shutdown(void* self) noexcept;
  void ConnectPhysical();

  jack_client_t* client_ = nullptr;
  std::vector<jack_port_t*> ports_;
  std::vector<float> interleaved_;  // capacity frames x channels, sized here, before any callback
  int capacity_ = 0;
  void (*failed_)(const char*);
  std::atomic<AudioEngine*> engine_{nullptr};
  std::atomic<bool> xrun_{false}, shutdown_{false};
  bool active_ = false;
  int bufferFrames_ = 0, sampleRate_ = 0;
};

}  // namespace msd::host
