#pragma once

#include <cstdint>

#include "synth/adsr.h"

namespace msd::synth {

// One sine per MIDI note with an ADSR envelope: the plain-sine comparison of fig. 5.7
// (bottom). Phase-accumulator sine (fast_sine.h); no allocation. Audio thread only.
// Clamps: note [0, 127] (12-TET, A4 = 440 Hz, notes above Nyquist are silent), velocity
// [0, 127] -> peak velocity/127; a NoteOn with velocity 0 is a NoteOff (MIDI convention).
class SineVoice {
 public:
  void Init(float sampleRate);
  void SetEnvelope(const AdsrDef& def) { envelope_.SetDef(def); }

  void NoteOn(int note, int velocity);
  void NoteOff();
  float Process();
  // Adds this voice into out[0..n).
  void AddBlock(float* out, int n);

  int Note() const { return note_; }
  bool Active() const { return envelope_.Active(); }
  bool Released() const { return envelope_.Released(); }
  float Level() const { return envelope_.Level(); }

 private:
  float sampleRate_ = 48000.0f;
  Adsr envelope_;
  uint32_t phase_ = 0;
  uint32_t increment_ = 0;
  int note_ = -1;
};

}  // namespace msd::synth
