#include "synth/evolving_scale.h"

#include <cmath>

#include "synth/clamp.h"

namespace msd::synth {

namespace {
constexpr float kMinTonicHz = 8.1757989f;   // MIDI note 0
constexpr float kMaxTonicHz = 12543.8540f;  // MIDI note 127
}  // namespace

EvolvingScale::EvolvingScale(int numChannels) : bank_(kNumPartials, numChannels) {}

void EvolvingScale::Init(float sampleRate) {
  bank_.Init(sampleRate);
  RetuneBank();
  bank_.JumpToTargets();  // start on pitch rather than gliding up from 0 Hz
}

void EvolvingScale::SetTonicMidi(float note) {
  const float n = ClampParam(note, 0.0f, 127.0f, 69.0f);
  SetTonicHz(440.0f * std::exp2((n - 69.0f) / 12.0f));
}

void EvolvingScale::SetTonicHz(float hz) {
  tonicHz_ = ClampParam(hz, kMinTonicHz, kMaxTonicHz, kDefaultTonicHz);
  RetuneBank();
}

float EvolvingScale::PartialFrequency(int partial) const {
  // Equal temperament: each step multiplies by 2^(1/12).
  return tonicHz_ * std::exp2(static_cast<float>(partial) / 12.0f);
}

void EvolvingScale::RetuneBank() {
  for (int k = 0; k < kNumPartials; ++k) {
    bank_.SetFrequency(static_cast<std::size_t>(k), PartialFrequency(k));
  }
}

void EvolvingScale::SetAmplitude(int partial, float amplitude) {
  if (partial < 0 || partial >= kNumPartials) return;
  bank_.SetAmplitude(static_cast<std::size_t>(partial), amplitude);
}

void EvolvingScale::SetPan(int partial, float pan) {
  if (partial < 0 || partial >= kNumPartials) return;
  bank_.SetPan(static_cast<std::size_t>(partial), pan);
}

void EvolvingScale::SetAmplitudeGlide(float seconds) {
  bank_.SetAmplitudeGlide(seconds);
}

void EvolvingScale::SetTonicGlide(float seconds) {
  bank_.SetFrequencyGlide(seconds);
}

}  // namespace msd::synth
