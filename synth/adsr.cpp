#include "synth/adsr.h"

#include <algorithm>
#include <cmath>

#include "synth/clamp.h"
#include "synth/sample_rate.h"

namespace msd::synth {

void Adsr::Init(float sampleRate) {
  sampleRate_ = ClampSampleRate(sampleRate);
  stage_ = Stage::kIdle;
  level_ = peak_ = target_ = step_ = 0.0f;
  left_ = 0;
}

void Adsr::SetDef(const AdsrDef& def) {
  def_.attack = ClampParam(def.attack, 0.0005f, 10.0f, AdsrDef{}.attack);
  def_.decay = ClampParam(def.decay, 0.001f, 10.0f, AdsrDef{}.decay);
  def_.sustain = ClampParam(def.sustain, 0.0f, 1.0f, AdsrDef{}.sustain);
  def_.release = ClampParam(def.release, 0.001f, 10.0f, AdsrDef{}.release);
}

void Adsr::Enter(Stage stage, float target, float seconds) {
  stage_ = stage;
  target_ = target;
  left_ = std::max<int64_t>(1, std::llround(static_cast<double>(seconds) * sampleRate_));
  step_ = (target - level_) / static_cast<float>(left_);
}

void Adsr::NoteOn(float peak) {
  peak_ = ClampParam(peak, 0.0f, 1.0f, 0.0f);
  Enter(Stage::kAttack, peak_, def_.attack);
}

void Adsr::NoteOff() {
  if (stage_ != Stage::kIdle) Enter(Stage::kRelease, 0.0f, def_.release);
}

float Adsr::Process() {
  const float out = level_;
  if (left_ > 0) {
    level_ += step_;
    if (--left_ == 0) {
      level_ = target_;  // land exactly, then move to the next segment
      switch (stage_) {
        case Stage::kAttack:
          Enter(Stage::kDecay, peak_ * def_.sustain, def_.decay);
          break;
        case Stage::kDecay:
          stage_ = Stage::kSustain;
          break;
        case Stage::kRelease:
          stage_ = Stage::kIdle;
          break;
        default:
          break;
      }
    }
  }
  return out;
}

}  // namespace msd::synth
