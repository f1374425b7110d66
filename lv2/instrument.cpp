// The plugin's instantiation and audio sides: ports, activate, run (docs/plugin.md).
#include "lv2/instrument.h"

#include <lv2/atom/util.h>
#include <lv2/buf-size/buf-size.h>
#include <lv2/options/options.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "engine/denormals.h"
#include "instruments/play/output_guard.h"
#include "instruments/scene/scene.h"
#include "lv2/instrument_jobs.h"

namespace msd::lv2 {

namespace {

const void* FindFeature(const LV2_Feature* const* features, const char* uri) {
  for (int i = 0; features && features[i]; ++i)
    if (std::strcmp(features[i]->URI, uri) == 0) return features[i]->data;
  return nullptr;
}

// This thread's CPU time (for $MSD_LV2_STATS only): preemption by other programs on a shared
// machine does not count.
std::int64_t ThreadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

float DbToGain(float db) {
  return std::pow(10.0f, std::clamp(db, -60.0f, 12.0f) / 20.0f);
}

}  // namespace

Instrument::Instrument(double sampleRate, const std::string& bundlePath,
                       const LV2_Feature* const* features, int outputs)
    : sampleRate_(sampleRate),
      bundlePath_(bundlePath),
      outputs_(std::clamp(outputs, 2, kMaxOutputs)) {
  map_ = static_cast<LV2_URID_Map*>(const_cast<void*>(FindFeature(features, LV2_URID__map)));
  schedule_ = static_cast<LV2_Worker_Schedule*>(
      const_cast<void*>(FindFeature(features, LV2_WORKER__schedule)));
  if (!map_) throw std::runtime_error("msdsynth.lv2: the host has no urid:map");
  if (!schedule_) throw std::runtime_error("msdsynth.lv2: the host has no worker:schedule");
  uris_.Map(map_);
  lv2_atom_forge_init(&forge_, map_);
  if (auto* log =
          static_cast<LV2_Log_Log*>(const_cast<void*>(FindFeature(features, LV2_LOG__log)))) {
    lv2_log_logger_init(&logger_, map_, log);
    hasLog_ = true;
  }
  // The host's largest block, when it says; run() splits larger ones anyway.
  if (auto* opts =
          static_cast<const LV2_Options_Option*>(FindFeature(features, LV2_OPTIONS__options))) {
    const LV2_URID maxLen = map_->map(map_->handle, LV2_BUF_SIZE__maxBlockLength);
    const LV2_URID atomInt = map_->map(map_->handle, LV2_ATOM__Int);
    for (; opts->key != 0; ++opts)
      if (opts->key == maxLen && opts->type == atomInt)
        maxBlock_ = std::clamp(*static_cast<const std::int32_t*>(opts->value), 16, 8192);
  }
  stats_ = std::getenv("MSD_LV2_STATS") != nullptr;
  for (auto& m : macroValue_) m.store(std::numeric_limits<float>::quiet_NaN());
  midi_.resize(kMaxMidi + 16 * 128);
  // Any scene fits, up to kMaxChannels wide, whatever this plugin's outputs.
  scratch_.resize(static_cast<std::size_t>(maxBlock_) * kMaxChannels);
  // With no scene set, the plugin plays `additive`.
  SessionRecord first{bundlePath_ + "scenes/additive/additive.toml", {}};
  std::lock_guard<std::mutex> lock(mutex_);
  current_ = newest_ = Keep(Build(first));
}

Instrument::~Instrument() {
  if (stats_) {
    const double periodUs =
        runs_ > 0 ? 1e6 * static_cast<double>(frames_) / runs_ / sampleRate_ : 0;
    char line[256];
    std::snprintf(
        line, sizeof line,
        "msdsynth.lv2: stats: %llu runs, mean block %.1f us, longest run() %.1f us (thread "
        "CPU), scene swaps %llu, MIDI dropped %llu, jobs dropped %llu\n",
        static_cast<unsigned long long>(runs_), periodUs, runNsMax_ / 1e3,
        static_cast<unsigned long long>(swaps_), static_cast<unsigned long long>(midiDropped_),
        static_cast<unsigned long long>(jobsDropped_));
    if (hasLog_)
      lv2_log_note(&logger_, "%s", line);
    else
      std::fputs(line, stderr);
  }
}

void Instrument::Connect(std::uint32_t port, void* data) {
  const auto first = static_cast<std::uint32_t>(kOutL);
  const auto outs = static_cast<std::uint32_t>(outputs_);
  if (port >= first && port < first + outs) {
    out_[port - first] = static_cast<float*>(data);
    return;
  }
  if (port >= first + outs) port = port - outs + 2;  // the control ports, as the stereo one's
  switch (port) {
    case kMidiIn:
      midiIn_ = static_cast<const LV2_Atom_Sequence*>(data);
      break;
    case kNotify:
      notify_ = static_cast<LV2_Atom_Sequence*>(data);
      break;
    case kGain:
      gain_ = static_cast<const float*>(data);
      break;
    case kTickScale:
      tickScale_ = static_cast<const float*>(data);
      break;
    default:
      if (port >= kMacro1 && port < kPortCount)
        macro_[port - kMacro1] = static_cast<const float*>(data);
  }
}

void Instrument::Activate() {
  // Instantiation class: nothing else runs. The newest scene, rebuilt from its file with its
  // edits and the set macros: two bounces of one session start alike.
  std::lock_guard<std::mutex> lock(mutex_);
  LoadedScene* fresh = Keep(Build(newest_->record));
  if (current_ == newest_) {  // no load on its way to the audio thread
    std::erase_if(owned_, [&](const auto& l) { return l.get() == current_; });
  }
  current_ = newest_ = fresh;
  for (auto& channel : held_) channel.fill(0);
  replayHeld_ = false;
  gainNow_ = gain_ ? DbToGain(*gain_) : 1.0f;
}

void Instrument::ReadControls() noexcept {
  ScenePlayer& player = *current_->player;
  for (int k = 0; k < kMacros; ++k) {
    if (!macro_[k]) continue;
    const float v = std::clamp(*macro_[k], 0.0f, 1.0f);
    if (v == macroSeen_[k]) continue;  // a macro acts only once it moves
    macroSeen_[k] = v;
    macroValue_[k].store(v, std::memory_order_relaxed);
    player.Apply(SceneCommand::ControlChange{k + 1, v * 127.0f});  // as a keyboard's CC k+1
  }
  if (tickScale_) {
    const float s = std::clamp(*tickScale_, 0.25f, 4.0f);
    if (s != tickScaleSeen_) {
      tickScaleSeen_ = s;
      tickScaleValue_.store(s, std::memory_order_relaxed);
      player.Apply(SceneCommand::SetTickRate{current_->baseTickRate * s});
    }
  }
}

void Instrument::Schedule(std::uint32_t kind, const void* text, std::size_t size) noexcept {
  Job job;
  job.kind = kind;
  job.size = static_cast<std::uint32_t>(std::min(size, kMaxText));
  if (size > kMaxText) {
    ++jobsDropped_;
    return;
  }
  if (size > 0) std::memcpy(job.text, text, size);
  if (schedule_->schedule_work(schedule_->handle, JobBytes(job), &job) != LV2_WORKER_SUCCESS)
    ++jobsDropped_;
}

void Instrument::ReadEvents() noexcept {
  if (!midiIn_) return;
  // A host's sequence may be only 4-byte aligned (jalv): an LV2_Atom_Event (its 64-bit time)
  // is never read in place. Each event's header is copied out, and an object's body into an
  // 8-byte aligned buffer, before they are read (H23; UBSan: misaligned LV2_Atom_Event).
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(midiIn_);
  LV2_Atom sequence;
  std::memcpy(&sequence, bytes, sizeof sequence);
  const std::uint8_t* body = bytes + sizeof(LV2_Atom);
  for (std::size_t at = sizeof(LV2_Atom_Sequence_Body);
       at + sizeof(LV2_Atom_Event) <= sequence.size;) {
    LV2_Atom_Event ev;
    std::memcpy(&ev, body + at, sizeof ev);
    const std::uint8_t* payload = body + at + sizeof ev;
    if (ev.body.size > sequence.size - at - sizeof ev) return;  // a truncated event: the end
    at += sizeof ev + lv2_atom_pad_size(ev.body.size);
    if (ev.body.type == uris_.midiEvent && ev.body.size >= 2) {
      ReadMidi(ev.time.frames, payload, ev.body.size);
    } else if (ev.body.type == uris_.atomObject && ev.body.size <= kMaxText + 256) {
      std::memcpy(atomCopy_, &ev.body, sizeof ev.body);
      std::memcpy(atomCopy_ + sizeof ev.body, payload, ev.body.size);
      ReadObject(reinterpret_cast<const LV2_Atom_Object*>(atomCopy_));
    }
  }
}

void Instrument::ReadMidi(std::int64_t frames, const std::uint8_t* m, std::uint32_t size) noexcept {
  const std::uint8_t status = m[0];
  if (status < 0x80 || status >= 0xF0) return;  // channel messages only
  const std::uint8_t d1 = m[1] & 0x7F, d2 = size >= 3 ? (m[2] & 0x7F) : 0;
  const int ch = status & 0x0F, kind = status & 0xF0;
  if (kind == 0x90 && d2 > 0) held_[ch][d1] = d2;
  if (kind == 0x80 || (kind == 0x90 && d2 == 0)) held_[ch][d1] = 0;
  if (kind == 0xB0 && (d1 == 120 || d1 == 123)) held_[ch].fill(0);
  if (midiCount_ == static_cast<int>(midi_.size())) {
    ++midiDropped_;
    return;
  }
  midi_[midiCount_++] = {static_cast<std::uint32_t>(std::max<std::int64_t>(0, frames)), status, d1,
                         d2};
}

void Instrument::ReadObject(const LV2_Atom_Object* obj) noexcept {
  if (obj->body.otype == uris_.patchGet) {
    notifyScene_ = true;
    return;
  }
  if (obj->body.otype != uris_.patchSet) return;
  const LV2_Atom* property = nullptr;
  const LV2_Atom* value = nullptr;
  lv2_atom_object_get(obj, uris_.patchProperty, &property, uris_.patchValue, &value, 0);
  if (!property || property->type != uris_.atomUrid || !value) return;
  const LV2_URID key = reinterpret_cast<const LV2_Atom_URID*>(property)->body;
  const char* text = static_cast<const char*>(LV2_ATOM_BODY_CONST(value));
  const std::size_t len = strnlen(text, value->size);
  if (key == uris_.scene && (value->type == uris_.atomPath || value->type == uris_.atomString))
    Schedule(kJobLoad, text, len);
  else if (key == uris_.edit && value->type == uris_.atomString)
    Schedule(kJobEdit, text, len);
}

void Instrument::NotifyScene() noexcept {
  notifyScene_ = false;
  if (!notify_) return;
  const std::string& path = current_->record.path;
  lv2_atom_forge_frame_time(&forge_, 0);
  LV2_Atom_Forge_Frame frame;
  if (!lv2_atom_forge_object(&forge_, &frame, 0, uris_.patchSet)) return;
  lv2_atom_forge_key(&forge_, uris_.patchProperty);
  lv2_atom_forge_urid(&forge_, uris_.scene);
  lv2_atom_forge_key(&forge_, uris_.patchValue);
  lv2_atom_forge_path(&forge_, path.c_str(), static_cast<std::uint32_t>(path.size()));
  lv2_atom_forge_pop(&forge_, &frame);
}

void Instrument::Render(std::uint32_t frames) noexcept {
  ScenePlayer& player = *current_->player;
  const int ch = player.Channels();
  const float target = gain_ ? DbToGain(*gain_) : 1.0f;
  const float step = (target - gainNow_) / static_cast<float>(std::max<std::uint32_t>(1, frames));
  const bool unity = target == gainNow_ && gainNow_ == 1.0f;  // the scene's samples as they are
  int next = 0;
  for (std::uint32_t done = 0; done < frames;) {
    const int n = static_cast<int>(std::min<std::uint32_t>(maxBlock_, frames - done));
    int end = next;
    for (; end < midiCount_ && midi_[end].frame < done + n; ++end)
      midi_[end].frame = std::max(midi_[end].frame, done) - done;
    if (done + n == frames)  // a time past the block (a host's slip) plays at its end
      for (; end < midiCount_; ++end) midi_[end].frame = n - 1;
    const std::span<float> block(scratch_.data(), static_cast<std::size_t>(n) * ch);
    player.Process(std::span<const MidiMessage>(midi_.data() + next, end - next), block, n);
    next = end;
    SanitiseOutput(block);
    CopyOut(ch, done, n, step, unity);
    done += n;
  }
  gainNow_ = target;
}

// Scene channel -> output, as `play` maps them (host/audio_engine.cpp): a mono or stereo
// scene's last channel again on the outputs past it; a wider one's channel k on output k,
// silence past its last channel, and its channels past this plugin's outputs left out.
// The gain ramps from gainNow_ by `step` a frame over the run's block, `at` frames into it
// (`unity`: none to apply).
void Instrument::CopyOut(int ch, std::uint32_t at, int n, float step, bool unity) noexcept {
  for (int k = 0; k < outputs_; ++k) {
    float* out = out_[k] + at;
    const int source = ch <= 2 ? std::min(k, ch - 1) : k < ch ? k : -1;
    if (source < 0) {
      std::fill_n(out, n, 0.0f);
      continue;
    }
    const float* in = scratch_.data() + source;
    if (unity) {
      for (int f = 0; f < n; ++f) out[f] = in[f * ch];
    } else {
      for (int f = 0; f < n; ++f)
        out[f] = (gainNow_ + step * static_cast<float>(at + f)) * in[f * ch];
    }
  }
}

void Instrument::Run(std::uint32_t frames) noexcept {
  const ScopedRtProbe probe(probe_);
  ScopedFlushDenormals ftz;  // as the live callback, restored for the host afterwards
  const std::int64_t t0 = stats_ ? ThreadCpuNs() : 0;
  if (notify_) {
    lv2_atom_forge_set_buffer(&forge_, reinterpret_cast<std::uint8_t*>(notify_),
                              notify_->atom.size);
    lv2_atom_forge_sequence_head(&forge_, &notifyFrame_, 0);
  }
  midiCount_ = 0;
  if (replayHeld_) {  // a new scene: the notes still held sound in it from frame 0
    replayHeld_ = false;
    for (int c = 0; c < 16; ++c)
      for (int k = 0; k < 128; ++k)
        if (held_[c][k] > 0)
          midi_[midiCount_++] = {0, static_cast<std::uint8_t>(0x90 | c),
                                 static_cast<std::uint8_t>(k), held_[c][k]};
  }
  ReadControls();
  ReadEvents();
  bool connected = frames > 0;
  for (int k = 0; k < outputs_; ++k) connected = connected && out_[k] != nullptr;
  if (connected) Render(frames);
  if (notifyScene_) NotifyScene();
  if (notify_) lv2_atom_forge_pop(&forge_, &notifyFrame_);
  if (stats_) {
    runNsMax_ = std::max(runNsMax_, ThreadCpuNs() - t0);
    ++runs_;
    frames_ += frames;
  }
}

}  // namespace msd::lv2
