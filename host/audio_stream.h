// The RtAudio output stream that drives an AudioEngine: API (jack, alsa, pulse), device,
// rate and buffer size. Opening errors are one clear line (HostError); a stream that dies
// later (JACK server gone, device unplugged) raises Failed() for the control loop to see.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

class RtAudio;

namespace msd::host {

class AudioEngine;
class JackStream;

class HostError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AudioStreamOptions {
  std::string api = "jack";  // jack | alsa | pulse
  int device = -1;           // -1: the API's default output
  int sampleRate = 0;        // 0: the device's preferred rate (JACK: the server's)
  int bufferFrames = 256;
  int channels = 2;  // jack: more than 2 opens out_1 ... out_N (host/jack_stream.h)
  std::string clientName = "msdsynth";  // the JACK client name
};

// The audio APIs this RtAudio was built with, by their short names ("jack", "alsa", "pulse").
std::vector<std::string> CompiledAudioApis();

struct AudioDeviceInfo {
  int index = 0;
  std::string name;
  int outputChannels = 0, inputChannels = 0;
  bool isDefaultOutput = false;
  std::vector<unsigned> sampleRates;
  unsigned preferredRate = 0;
};
// Control thread. Throws HostError for an API that is not compiled in.
std::vector<AudioDeviceInfo> ListAudioDevices(const std::string& api);

class AudioStream {
 public:
  // Control thread. Opens the stream (not started). Throws HostError with one line, e.g.
  // "audio device 7 does not exist on jack (2 devices: see `msdsynth devices`)".
  explicit AudioStream(const AudioStreamOptions& options);
  ~AudioStream();  // stops and closes
  AudioStream(const AudioStream&) = delete;
  AudioStream& operator=(const AudioStream&) = delete;

  // The buffer size and rate the API granted (may differ from the request).
  int BufferFrames() const { return bufferFrames_; }
  int SampleRate() const { return sampleRate_; }

  // Control thread. Starts calling engine.Process(); the engine must have been built for
  // SampleRate() and at least BufferFrames(). Throws HostError.
  void Start(AudioEngine& engine);
  void Stop();  // control thread; drains the last block; never throws
  // Control thread: the stream is still running (false once JACK shut the client down).
  bool Running() const;
  // Any thread: the audio API reported an error (device lost, server gone).
  static bool Failed();
  static std::string FailureText();  // after Failed()

 private:
  static int Callback(void* output, void* input, unsigned int frames, double streamTime,
                      unsigned int status, void* user);

  std::unique_ptr<RtAudio> audio_;
  std::unique_ptr<JackStream> jack_;  // jack with more than 2 channels (host/jack_stream.h)
  AudioEngine* engine_ = nullptr;     // set before the stream starts, then fixed
  int bufferFrames_ = 0;
  int sampleRate_ = 0;
};

}  // namespace msd::host
