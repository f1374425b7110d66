#include "instruments/play/voices.h"

#include <algorithm>

namespace msd {

Voices::Voices(const SceneDef& def, double sampleRate, int maxBlockFrames,
               std::vector<std::shared_ptr<const synth::SoundBuffer>> sounds)
    : sounds_(std::move(sounds)), channels_(def.channels) {
  const float rate = static_cast<float>(sampleRate);
  for (size_t i = 0; i < def.voices.size(); ++i) {
    const VoiceDef& v = def.voices[i];
    switch (v.kind) {
      case VoiceKind::kAdditive: {
        auto bank = std::make_unique<synth::OscillatorBank>(v.frequencies.size(), channels_);
        bank->Init(rate);
        for (size_t p = 0; p < v.frequencies.size(); ++p) {
          bank->SetFrequency(p, v.frequencies[p]);
          bank->SetAmplitude(p, 0.0f);
          if (!v.pans.empty()) bank->SetPan(p, v.pans[p]);
        }
        bank->JumpToTargets();  // start on pitch and silent
        slots_.push_back({v.kind, static_cast<int>(additive_.size()), v.gain, v.glideSeconds});
        additive_.push_back(std::move(bank));
        break;
      }
      case VoiceKind::kGranular: {
        synth::GranularDef gd;
        gd.numHeads = v.heads;
        auto g = std::make_unique<synth::Granular>(gd);
        g->Init(rate);
        const auto& sound = sounds_[i];
        g->SetSource(sound->samples.data(), sound->frames, sound->channels);
        g->SetGrainLength(v.grainSeconds);
        g->SetDensity(v.density);
        g->SetPitch(v.pitch);
        g->SetPositionJitter(v.positionJitter);
        for (int h = 0; h < v.heads; ++h) g->SetHeadGain(h, 0.0f);
        slots_.push_back({v.kind, static_cast<int>(granular_.size()), v.gain, 0.0f});
        granular_.push_back(std::move(g));
        break;
      }
      case VoiceKind::kScale: {
        auto s = std::make_unique<synth::EvolvingScale>(channels_);
        s->Init(rate);
        s->SetTonicMidi(v.tonic);
        slots_.push_back({v.kind, static_cast<int>(scale_.size()), v.gain, v.glideSeconds});
        scale_.push_back(std::move(s));
        break;
      }
      case VoiceKind::kSine: {
        auto s = std::make_unique<synth::SinePlayer>(v.polyphony);
        s->Init(rate);
        s->SetEnvelope({v.attack, v.decay, v.sustain, v.release});
        slots_.push_back(
            {v.kind, static_cast<int>(sine_.size()), v.playsNotes ? v.gain : 0.0f, 0.0f});
        sine_.push_back(std::move(s));
        break;
      }
    }
  }
  left_.assign(static_cast<size_t>(maxBlockFrames), 0.0f);
  right_.assign(static_cast<size_t>(maxBlockFrames), 0.0f);
}

void Voices::SetGlide(float tickSeconds) {
  for (const Slot& s : slots_) {
    const float glide = std::max(tickSeconds, s.glideSeconds);
    if (s.kind == VoiceKind::kAdditive) additive_[s.index]->SetAmplitudeGlide(glide);
    if (s.kind == VoiceKind::kScale) scale_[s.index]->SetAmplitudeGlide(glide);
  }
}

void Voices::SetTarget(TargetKind target, int voice, int index, float value) {
  const Slot& s = slots_[voice];
  switch (target) {
    case TargetKind::kPartialAmplitude:
      additive_[s.index]->SetAmplitude(index, value);
      break;
    case TargetKind::kPartialFrequency:
      additive_[s.index]->SetFrequency(index, value);
      break;
    case TargetKind::kHeadPosition:
      granular_[s.index]->SetHeadPosition(index, value);
      break;
    case TargetKind::kHeadGain:
      granular_[s.index]->SetHeadGain(index, value);
      break;
    case TargetKind::kScaleAmplitude:
      scale_[s.index]->SetAmplitude(index, value);
      break;
  }
}

void Voices::SetTonic(int voice, float midiNote) {
  if (slots_[voice].kind == VoiceKind::kScale) scale_[slots_[voice].index]->SetTonicMidi(midiNote);
}

void Voices::NoteOn(int note, int velocity) {
  for (auto& s : sine_) s->NoteOn(note, velocity);
}

void Voices::NoteOff(int note) {
  for (auto& s : sine_) s->NoteOff(note);
}

void Voices::Render(float* out, int frames, int channels) {
  const size_t n = static_cast<size_t>(frames);
  std::span<float> l(left_.data(), n), r(right_.data(), n);
  for (const Slot& s : slots_) {
    const bool stereo = channels >= 2;
    switch (s.kind) {
      case VoiceKind::kAdditive:
        stereo ? additive_[s.index]->ProcessBlock(l, r) : additive_[s.index]->ProcessBlock(l);
        break;
      case VoiceKind::kGranular:
        stereo ? granular_[s.index]->ProcessBlock(l, r) : granular_[s.index]->ProcessBlock(l);
        break;
      case VoiceKind::kScale:
        stereo ? scale_[s.index]->ProcessBlock(l, r) : scale_[s.index]->ProcessBlock(l);
        break;
      case VoiceKind::kSine:
        stereo ? sine_[s.index]->ProcessBlock(l, r) : sine_[s.index]->ProcessBlock(l);
        break;
    }
    if (stereo) {  // the first two channels of `channels`; the rest are the mics' own
      const size_t stride = static_cast<size_t>(channels);
      for (size_t i = 0; i < n; ++i) {
        out[stride * i] += s.gain * l[i];
        out[stride * i + 1] += s.gain * r[i];
      }
    } else {
      for (size_t i = 0; i < n; ++i) out[i] += s.gain * l[i];
    }
  }
}

}  // namespace msd
