#include "host/jack_stream.h"

#include <jack/jack.h>

#include <algorithm>
#include <cstdint>

#include "host/audio_engine.h"
#include "host/host_midi.h"

namespace msd::host {

namespace {

// The engine is built for at least this many frames (host/live_session.cpp): a larger JACK
// period is refused at Start, as RtAudio's is.
constexpr int kMinCapacity = 4096;

// libjack's own lines (a missing server's five): our one-line error says it, as RtAudio's
// JACK path does with the same silence.
void Quiet(const char*) {}

}  // namespace

JackStream::JackStream(const AudioStreamOptions& o, void (*failed)(const char*)) : failed_(failed) {
  if (o.device > 0)
    throw HostError("audio device " + std::to_string(o.device) +
                    " does not exist on jack (1 device: see `msdsynth devices`)");
  jack_set_error_function(&Quiet);
  jack_set_info_function(&Quiet);
  jack_status_t status{};
  client_ = jack_client_open(o.clientName.c_str(), JackNoStartServer, &status);
  if (client_ == nullptr)
    throw HostError("no audio output device on jack (is the JACK server running?)");
  bufferFrames_ = static_cast<int>(jack_get_buffer_size(client_));
  sampleRate_ = static_cast<int>(jack_get_sample_rate(client_));
  if (o.sampleRate > 0 && o.sampleRate != sampleRate_) {
    jack_client_close(client_);
    throw HostError("the JACK server runs at " + std::to_string(sampleRate_) + " Hz, not " +
                    std::to_string(o.sampleRate));
  }
  for (int c = 1; c <= o.channels; ++c) {
    const std::string name = "out_" + std::to_string(c);
    jack_port_t* p = jack_port_register(client_, name.c_str(), JACK_DEFAULT_AUDIO_TYPE,
                                        JackPortIsOutput | JackPortIsTerminal, 0);
    if (p == nullptr) {
      jack_client_close(client_);
      throw HostError("cannot open audio device 0 on jack: cannot register port " + name);
    }
    ports_.push_back(p);
  }
  capacity_ = std::max(kMinCapacity, bufferFrames_);
  interleaved_.assign(static_cast<std::size_t>(capacity_) * ports_.size(), 0.0f);
  jack_set_process_callback(client_, &JackStream::Process, this);
  jack_set_xrun_callback(client_, &JackStream::Xrun, this);
  jack_on_shutdown(client_, &JackStream::Shutdown, this);
}

JackStream::~JackStream() {
  Stop();
  jack_client_close(client_);
}

// JACK's thread: the engine's interleaved block, then each channel to its port. No
// allocation, lock or wait (jack_port_get_buffer only points into the server's memory).
int JackStream::Process(std::uint32_t frames, void* self) noexcept {
  auto& s = *static_cast<JackStream*>(self);
  const std::int64_t now = SteadyNowNs();
  AudioEngine* engine = s.engine_.load(std::memory_order_acquire);
  const int n = static_cast<int>(frames);
  const std::size_t channels = s.ports_.size();
  const bool fits = engine != nullptr && n <= s.capacity_;
  if (fits) engine->Process(s.interleaved_.data(), n, now, s.xrun_.exchange(false));
  for (std::size_t c = 0; c < channels; ++c) {
    auto* out = static_cast<float*>(jack_port_get_buffer(s.ports_[c], frames));
    if (!fits) {
      std::fill_n(out, n, 0.0f);
      continue;
    }
    const float* in = s.interleaved_.data() + c;
    for (int f = 0; f < n; ++f) out[f] = in[static_cast<std::size_t>(f) * channels];
  }
  return 0;
}

int JackStream::Xrun(void* self) noexcept {
  static_cast<JackStream*>(self)->xrun_.store(true, std::memory_order_relaxed);
  return 0;
}

void JackStream::Shutdown(void* self) noexcept {
  auto& s = *static_cast<JackStream*>(self);
  s.shutdown_.store(true, std::memory_order_release);
  if (s.failed_) s.failed_("the JACK server shut the client down");
}

void JackStream::Start(AudioEngine& engine) {
  if (bufferFrames_ > engine.Config().maxBlockFrames ||
      sampleRate_ != static_cast<int>(engine.Config().sampleRate))
    throw HostError("the audio API granted " + std::to_string(bufferFrames_) + " frames at " +
                    std::to_string(sampleRate_) + " Hz, which the engine was not built for");
  engine_.store(&engine, std::memory_order_release);
  if (jack_activate(client_) != 0) throw HostError("cannot start the audio stream: jack_activate");
  active_ = true;
  ConnectPhysical();
}

// out_k to the k-th physical playback port, as far as there are some (RtAudio connects its
// ports alike); the rest wait for the user's connections.
void JackStream::ConnectPhysical() {
  const char** physical = jack_get_ports(client_, nullptr, JACK_DEFAULT_AUDIO_TYPE,
                                         JackPortIsPhysical | JackPortIsInput);
  if (physical == nullptr) return;
  for (std::size_t c = 0; c < ports_.size() && physical[c] != nullptr; ++c)
    jack_connect(client_, jack_port_name(ports_[c]), physical[c]);
  jack_free(physical);
}

void JackStream::Stop() noexcept {
  if (!active_) return;
  active_ = false;
  if (!shutdown_.load(std::memory_order_acquire)) jack_deactivate(client_);
}

bool JackStream::Running() const {
  return active_ && !shutdown_.load(std::memory_order_acquire);
}

}  // namespace msd::host
