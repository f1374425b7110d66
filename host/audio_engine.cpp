#include "host/audio_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/denormals.h"
#include "instruments/play/output_guard.h"
#include "instruments/scene/scene.h"

namespace msd::host {

namespace {
constexpr int kMaxPlayersInFlight = 8;  // < retired_ capacity, so Retire() always has room
}

AudioEngine::AudioEngine(const EngineConfig& config, std::unique_ptr<ScenePlayer> player)
    : config_(config), probe_(FindRtProbe()) {
  if (!player) throw std::invalid_argument("AudioEngine: no scene player");
  if (config_.maxBlockFrames <= 0 || config_.outputChannels <= 0)
    throw std::invalid_argument("AudioEngine: bad block size or channel count");
  current_ = player.release();
  playersInFlight_ = 1;
  pending_.resize(config_.maxMidiPerBlock);
  midi_.resize(config_.maxMidiPerBlock);
  const std::size_t block = static_cast<std::size_t>(config_.maxBlockFrames);
  // Any scene it may switch to fits: up to kMaxChannels of its own, whatever the device has.
  scratch_.resize(block * static_cast<std::size_t>(std::max(kMaxChannels, config_.outputChannels)));
  scratchFade_.resize(block * config_.outputChannels);
}

AudioEngine::~AudioEngine() {
  CollectRetired();
  delete fadingOut_;
  delete current_;
}

SpscQueue<HostMidiEvent>& AudioEngine::AddMidiSource() {
  if (midiSourceCount_ == kMaxMidiSources) throw std::runtime_error("too many MIDI inputs");
  auto& q = midiSources_[midiSourceCount_];
  q = std::make_unique<SpscQueue<HostMidiEvent>>(config_.midiQueueCapacity);
  ++midiSourceCount_;
  return *q;
}

std::uint64_t AudioEngine::MidiDropped() const {
  std::uint64_t drops = 0;
  for (int i = 0; i < midiSourceCount_; ++i) drops += midiSources_[i]->Drops();
  return drops;
}

bool AudioEngine::PostCommand(const SceneCommand& command) {
  HostCommand c;
  c.kind = HostCommand::Kind::kScene;
  c.scene = command;
  return commands_.TryPush(c);
}

bool AudioEngine::PostCommandAt(const SceneCommand& command, std::int64_t atSample) {
  HostCommand c;
  c.kind = HostCommand::Kind::kScene;
  c.scene = command;
  c.atSample = std::max<std::int64_t>(0, atSample);
  return commands_.TryPush(c);
}

bool AudioEngine::PostPlayer(std::unique_ptr<ScenePlayer>& player) {
  if (!player || playersInFlight_ >= kMaxPlayersInFlight) return false;
  HostCommand c;
  c.kind = HostCommand::Kind::kSwapPlayer;
  c.player = player.get();
  if (!commands_.TryPush(c)) return false;
  player.release();
  ++playersInFlight_;
  return true;
}

int AudioEngine::CollectRetired() {
  int n = 0;
  ScenePlayer* p = nullptr;
  while (retired_.TryPop(p)) {
    delete p;
    --playersInFlight_;
    ++n;
  }
  return n;
}

void AudioEngine::Retire(ScenePlayer* player) {
  const SceneCounters c = player->Counters();
  retiredGuardEvents_ += c.guardEvents;
  retiredSanitised_ += c.samplesSanitised;
  // Never full: at most kMaxPlayersInFlight players exist, and the queue holds more.
  retired_.TryPush(player);
}

void AudioEngine::TakeCommands() {
  HostCommand c;
  while (commands_.TryPop(c)) {
    if (c.kind == HostCommand::Kind::kScene) {
      if (c.atSample >= 0)
        current_->ApplyAt(c.scene, c.atSample);
      else
        current_->Apply(c.scene);
      continue;
    }
    // A switch during a crossfade cuts the older fade short: the oldest player goes.
    if (fadingOut_ != nullptr) Retire(fadingOut_);
    fadingOut_ = current_;
    current_ = c.player;
    fadePos_ = 0;
    ++running_.presetSwitches;
  }
}

int AudioEngine::FrameOffset(std::int64_t arrivalNs, std::int64_t callbackNs, int frames,
                             double sampleRate) {
  const double offset = frames - (callbackNs - arrivalNs) * sampleRate * 1e-9;
  return static_cast<int>(std::clamp(std::floor(offset), 0.0, frames - 1.0));
}

int AudioEngine::GatherMidi(int frames, std::int64_t nowNs) {
  int n = 0;
  for (int s = 0; s < midiSourceCount_ && n < config_.maxMidiPerBlock; ++s) {
    n += static_cast<int>(midiSources_[s]->PopSome(
        std::span<HostMidiEvent>(pending_.data() + n, config_.maxMidiPerBlock - n)));
  }
  // Each source is in arrival order; merging sources is an insertion sort that is linear on
  // already ordered input and never allocates (std::stable_sort may).
  for (int i = 1; i < n; ++i) {
    const HostMidiEvent e = pending_[i];
    int j = i;
    for (; j > 0 && pending_[j - 1].arrivalNs > e.arrivalNs; --j) pending_[j] = pending_[j - 1];
    pending_[j] = e;
  }
  for (int i = 0; i < n; ++i) {
    const HostMidiEvent& e = pending_[i];
    MidiMessage& m = midi_[i];
    m.frame =
        static_cast<std::uint32_t>(FrameOffset(e.arrivalNs, nowNs, frames, config_.sampleRate));
    m.status = e.status;
    m.data1 = e.data1;
    m.data2 = e.data2;
  }
  return n;
}

void AudioEngine::RenderInto(ScenePlayer& player, std::span<const MidiMessage> midi, float* out,
                             int frames) {
  const int ch = player.Channels();
  const int outCh = config_.outputChannels;
  player.Process(midi, std::span<float>(scratch_.data(), static_cast<std::size_t>(frames) * ch),
                 frames);
  const float* in = scratch_.data();
  // Mono or stereo on more outputs: the last channel again on the rest (as it always was); a
  // wider scene: channel c on output c, silence past its last, and those past the device's
  // left out.
  for (int f = 0; f < frames; ++f)
    for (int c = 0; c < outCh; ++c)
      out[f * outCh + c] = ch <= 2  ? in[f * ch + std::min(c, ch - 1)]
                           : c < ch ? in[f * ch + c]
                                    : 0.0f;
}

void AudioEngine::RenderScenes(float* out, int frames) {
  const int outCh = config_.outputChannels;
  const int nMidi = GatherMidi(frames, lastCallbackNs_);
  RenderInto(*current_, std::span<const MidiMessage>(midi_.data(), nMidi), out, frames);
  running_.midiReceived += nMidi;
  if (fadingOut_ == nullptr) return;
  RenderInto(*fadingOut_, {}, scratchFade_.data(), frames);
  const int len = std::max(1, config_.crossfadeFrames);
  for (int f = 0; f < frames; ++f) {
    const float g = fadePos_ < len ? static_cast<float>(fadePos_) / len : 1.0f;
    if (fadePos_ < len) ++fadePos_;
    for (int c = 0; c < outCh; ++c) {
      float& o = out[f * outCh + c];
      o = g * o + (1.0f - g) * scratchFade_[f * outCh + c];
    }
  }
  if (fadePos_ >= len) {
    Retire(fadingOut_);
    fadingOut_ = nullptr;
  }
}

void AudioEngine::Process(float* out, int frames, std::int64_t nowNs, bool xrun) noexcept {
  if (probe_) probe_->enter();
  EnableFlushToZero();
  lastCallbackNs_ = nowNs;
  const int outCh = config_.outputChannels;
  const std::size_t samples = static_cast<std::size_t>(frames) * outCh;
  if (xrun) ++running_.xruns;
  if (frames > config_.maxBlockFrames || frames <= 0) {
    std::fill_n(out, samples, 0.0f);  // never for a stream opened with this engine's size
  } else if (finished_.load(std::memory_order_relaxed)) {
    std::fill_n(out, samples, 0.0f);
  } else {
    TakeCommands();
    if (hook_ != nullptr) hook_->BeforeBlock(*current_, nowNs, frames);
    RenderScenes(out, frames);
    hostSanitised_ += SanitiseOutput(std::span<float>(out, samples));  // none reach the device
    std::uint64_t keep = static_cast<std::uint64_t>(frames);
    if (frameLimit_ > 0) keep = std::min<std::uint64_t>(keep, frameLimit_ - running_.frames);
    if (recorder_ != nullptr && keep > 0 &&
        recorder_->Push(std::span<const float>(out, keep * outCh)))
      running_.framesRecorded += keep;
    running_.frames += keep;
    if (frameLimit_ > 0 && running_.frames >= frameLimit_) {
      std::fill_n(out + keep * outCh, samples - keep * outCh, 0.0f);
      finished_.store(true, std::memory_order_release);
      running_.finished = true;
    }
  }

  if (hook_ != nullptr) hook_->AfterBlock(*current_);
  const SceneCounters sc = current_->Counters();
  std::uint64_t guard = retiredGuardEvents_ + sc.guardEvents;
  std::uint64_t sanitised = retiredSanitised_ + sc.samplesSanitised + hostSanitised_;
  if (fadingOut_ != nullptr) {
    const SceneCounters fc = fadingOut_->Counters();
    guard += fc.guardEvents;
    sanitised += fc.samplesSanitised;
  }
  running_.guardEvents = guard;
  running_.samplesSanitised = sanitised;
  running_.messagesSkipped = sc.messagesMissing + sc.messagesNoRoom;  // the current scene's
  running_.notesClamped = sc.notesClamped;
  running_.firstClampedNote = sc.firstClampedNote;
  running_.clampedToNote = sc.clampedToNote;
  running_.recorderOverruns = recorder_ != nullptr ? recorder_->Overruns() : 0;
  ++running_.callbacks;
  // CPU load: the time spent here over the time the block lasts (steady_clock is a vDSO read).
  const double load =
      frames > 0 ? (SteadyNowNs() - nowNs) / (1e9 * frames / config_.sampleRate) : 0.0;
  running_.cpuLoad = load;
  running_.cpuLoadMax = std::max(running_.cpuLoadMax, load);
  const double alpha = std::min(1.0, frames / config_.sampleRate);  // ~1 s time constant
  running_.cpuLoadAvg += alpha * (load - running_.cpuLoadAvg);
  status_.Write(running_);
  if (probe_) probe_->leave();
}

}  // namespace msd::host
