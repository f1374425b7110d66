#include "host/audio_stream.h"

#include <RtAudio.h>
#ifdef MSD_HAVE_ALSA
#include <alsa/asoundlib.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstring>

#include "host/audio_engine.h"
#include "host/host_midi.h"
#include "host/jack_stream.h"

namespace msd::host {

namespace {

// RtAudio's error callback has no user data; it may run on any thread (JACK's shutdown
// callback, the callback thread). The first error's text is kept for the control loop.
std::atomic<bool> gFailed{false};
std::atomic<bool> gTextClaimed{false};
char gFailureText[512];

void OnStreamError(RtAudioError::Type type, const std::string& text) {
  if (type == RtAudioError::WARNING || type == RtAudioError::DEBUG_WARNING) return;
  if (!gTextClaimed.exchange(true)) {
    std::strncpy(gFailureText, text.c_str(), sizeof(gFailureText) - 1);
    gFailed.store(true, std::memory_order_release);
  }
}

#ifdef MSD_HAVE_JACK
// The same, from JackStream's shutdown callback (JACK's thread).
void OnJackFailure(const char* text) {
  OnStreamError(RtAudioError::SYSTEM_ERROR, text);
}
#endif

#ifdef MSD_HAVE_ALSA
// libasound reports a missing card with its own lines on stderr before RtAudio returns; our
// own one-line error says it. Silence libasound's (once, before the first RtAudio).
void QuietAlsa(const char*, int, const char*, int, const char*, ...) {}
#endif

RtAudio::Api ApiByName(const std::string& name) {
#ifdef MSD_HAVE_ALSA
  static const bool quiet = (snd_lib_error_set_handler(QuietAlsa), true);
  (void)quiet;
#endif
  const RtAudio::Api api = RtAudio::getCompiledApiByName(name);
  if (api == RtAudio::UNSPECIFIED) {
    std::string have;
    for (const auto& n : CompiledAudioApis()) have += (have.empty() ? "" : ", ") + n;
    throw HostError("audio API '" + name + "' is not available (this build has: " + have + ")");
  }
  return api;
}

}  // namespace

int AudioStream::Callback(void* output, void* /*input*/, unsigned int frames, double /*streamTime*/,
                          unsigned int status, void* user) {
  const std::int64_t now = SteadyNowNs();
  AudioEngine* engine = static_cast<AudioStream*>(user)->engine_;
  engine->Process(static_cast<float*>(output), static_cast<int>(frames), now,
                  (status & (RTAUDIO_OUTPUT_UNDERFLOW | RTAUDIO_INPUT_OVERFLOW)) != 0);
  return 0;
}

std::vector<std::string> CompiledAudioApis() {
  std::vector<RtAudio::Api> apis;
  RtAudio::getCompiledApi(apis);
  std::vector<std::string> names;
  for (auto a : apis)
    if (a != RtAudio::RTAUDIO_DUMMY) names.push_back(RtAudio::getApiName(a));
  return names;
}

std::vector<AudioDeviceInfo> ListAudioDevices(const std::string& api) {
  RtAudio audio(ApiByName(api));
  audio.showWarnings(false);
  std::vector<AudioDeviceInfo> out;
  const unsigned n = audio.getDeviceCount();
  for (unsigned i = 0; i < n; ++i) {
    RtAudio::DeviceInfo info;
    try {
      info = audio.getDeviceInfo(i);
    } catch (const RtAudioError&) {
      continue;
    }
    if (!info.probed) continue;
    AudioDeviceInfo d;
    d.index = static_cast<int>(i);
    d.name = info.name;
    d.outputChannels = static_cast<int>(info.outputChannels);
    d.inputChannels = static_cast<int>(info.inputChannels);
    d.isDefaultOutput = info.isDefaultOutput;
    d.sampleRates = info.sampleRates;
    d.preferredRate = info.preferredSampleRate;
    out.push_back(d);
  }
  return out;
}

AudioStream::AudioStream(const AudioStreamOptions& options) {
  const RtAudio::Api api = ApiByName(options.api);
  if (options.api == "jack" && options.channels > 2) {  // out_1 ... out_N of our own
#ifdef MSD_HAVE_JACK
    gFailed.store(false);
    gTextClaimed.store(false);
    jack_ = std::make_unique<JackStream>(options, &OnJackFailure);
    bufferFrames_ = jack_->BufferFrames();
    sampleRate_ = jack_->SampleRate();
    return;
#else
    throw HostError("this build has no JACK client of its own: " +
                    std::to_string(options.channels) + " channels need libjack at build time");
#endif
  }
  try {
    audio_ = std::make_unique<RtAudio>(api);
  } catch (const RtAudioError& e) {
    throw HostError("cannot start the " + options.api + " audio API: " + e.getMessage());
  }
  audio_->showWarnings(false);
  const unsigned count = audio_->getDeviceCount();
  if (count == 0)
    throw HostError("no audio output device on " + options.api +
                    (options.api == "jack" ? " (is the JACK server running?)" : ""));
  RtAudio::StreamParameters params;
  params.deviceId = options.device >= 0 ? static_cast<unsigned>(options.device)
                                        : audio_->getDefaultOutputDevice();
  if (params.deviceId >= count)
    throw HostError("audio device " + std::to_string(params.deviceId) + " does not exist on " +
                    options.api + " (" + std::to_string(count) +
                    " devices: see `msdsynth devices`)");
  params.nChannels = static_cast<unsigned>(options.channels);
  RtAudio::StreamOptions so;
  so.streamName = options.clientName;
  so.flags = RTAUDIO_MINIMIZE_LATENCY | RTAUDIO_SCHEDULE_REALTIME;
  so.priority = 70;
  unsigned rate = static_cast<unsigned>(options.sampleRate);
  if (rate == 0) {
    const RtAudio::DeviceInfo info = audio_->getDeviceInfo(params.deviceId);
    rate = info.preferredSampleRate != 0 ? info.preferredSampleRate : 48000;
  }
  unsigned frames = static_cast<unsigned>(options.bufferFrames);
  gFailed.store(false);
  gTextClaimed.store(false);
  try {
    // With an error callback RtAudio reports open errors through it instead of throwing.
    audio_->openStream(&params, nullptr, RTAUDIO_FLOAT32, rate, &frames, &AudioStream::Callback,
                       this, &so, &OnStreamError);
  } catch (const RtAudioError& e) {
    throw HostError("cannot open audio device " + std::to_string(params.deviceId) + " on " +
                    options.api + ": " + e.getMessage());
  }
  if (!audio_->isStreamOpen()) {
    const std::string why = gFailed.load() ? std::string(gFailureText) : "unknown error";
    throw HostError("cannot open audio device " + std::to_string(params.deviceId) + " on " +
                    options.api + ": " + why);
  }
  bufferFrames_ = static_cast<int>(frames);
  sampleRate_ = static_cast<int>(audio_->getStreamSampleRate());
}

AudioStream::~AudioStream() {
  Stop();
  jack_.reset();
  if (audio_ && audio_->isStreamOpen()) audio_->closeStream();
}

void AudioStream::Start(AudioEngine& engine) {
  if (bufferFrames_ > engine.Config().maxBlockFrames ||
      sampleRate_ != static_cast<int>(engine.Config().sampleRate))
    throw HostError("the audio API granted " + std::to_string(bufferFrames_) + " frames at " +
                    std::to_string(sampleRate_) + " Hz, which the engine was not built for");
  engine_ = &engine;
#ifdef MSD_HAVE_JACK
  if (jack_) return jack_->Start(engine);
#endif
  try {
    audio_->startStream();
  } catch (const RtAudioError& e) {
    throw HostError("cannot start the audio stream: " + e.getMessage());
  }
  if (gFailed.load(std::memory_order_acquire))
    throw HostError("cannot start the audio stream: " + FailureText());
}

void AudioStream::Stop() {
#ifdef MSD_HAVE_JACK
  if (jack_) return jack_->Stop();
#endif
  try {
    if (audio_ && audio_->isStreamOpen() && audio_->isStreamRunning()) audio_->stopStream();
  } catch (const RtAudioError&) {
  }
}

bool AudioStream::Running() const {
#ifdef MSD_HAVE_JACK
  if (jack_) return jack_->Running();
#endif
  return audio_ && audio_->isStreamRunning();
}

bool AudioStream::Failed() {
  return gFailed.load(std::memory_order_acquire);
}

std::string AudioStream::FailureText() {
  return gFailed.load(std::memory_order_acquire) ? std::string(gFailureText) : std::string();
}

}  // namespace msd::host
