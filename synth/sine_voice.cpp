#include "synth/sine_voice.h"

#include <algorithm>
#include <cmath>

#include "synth/fast_sine.h"
#include "synth/sample_rate.h"

namespace msd::synth {

void SineVoice::Init(float sampleRate) {
  sampleRate_ = ClampSampleRate(sampleRate);
  envelope_.Init(sampleRate_);
  phase_ = increment_ = 0;
  note_ = -1;
}

void SineVoice::NoteOn(int note, int velocity) {
  if (velocity <= 0) {
    NoteOff();
    return;
  }
  note_ = std::clamp(note, 0, 127);
  const double hz = 440.0 * std::exp2((note_ - 69) / 12.0);
  // Above Nyquist the voice keeps its envelope but is silent rather than aliasing.
  const bool audible = hz < 0.5 * sampleRate_;
  increment_ = audible ? PhaseIncrement(hz, sampleRate_) : 0;  // phase stays continuous
  envelope_.NoteOn(audible ? static_cast<float>(std::min(velocity, 127)) / 127.0f : 0.0f);
}

void SineVoice::NoteOff() {
  envelope_.NoteOff();
}

float SineVoice::Process() {
  phase_ += increment_;
  return SineOfPhase(phase_) * envelope_.Process();
}

void SineVoice::AddBlock(float* out, int n) {
  for (int i = 0; i < n; ++i) out[i] += Process();
}

}  // namespace msd::synth
