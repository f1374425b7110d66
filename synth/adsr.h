#pragma once

#include <cstdint>

namespace msd::synth {

// Envelope times of a sine voice; maps onto a scene's plain-sine voice.
struct AdsrDef {
  float attack = 0.005f;  // s, clamped to [0.0005, 10]
  float decay = 0.1f;     // s, clamped to [0.001, 10]
  float sustain = 0.7f;   // fraction of the peak, clamped to [0, 1]
  float release = 0.2f;   // s, clamped to [0.001, 10]
};

// Linear attack-decay-sustain-release envelope. Every segment starts from the current
// level, so a retrigger or an early release never steps; the minimum times keep the
// fastest edges click-free. Audio thread only; no allocation.
class Adsr {
 public:
  void Init(float sampleRate);
  void SetDef(const AdsrDef& def);  // takes effect at the next segment

  void NoteOn(float peak);  // peak clamped to [0, 1]
  void NoteOff();
  float Process();

  bool Active() const { return stage_ != Stage::kIdle; }
  bool Released() const { return stage_ == Stage::kRelease || stage_ == Stage::kIdle; }
  float Level() const { return level_; }

 private:
  enum class Stage { kIdle, kAttack, kDecay, kSustain, kRelease };
  void Enter(Stage stage, float target, float seconds);

  float sampleRate_ = 48000.0f;
  AdsrDef def_;
  Stage stage_ = Stage::kIdle;
  float level_ = 0.0f;
  float peak_ = 0.0f;
  float target_ = 0.0f;
  float step_ = 0.0f;
  int64_t left_ = 0;  // samples left in the segment
};

}  // namespace msd::synth
