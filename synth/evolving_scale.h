#pragma once

#include <span>

#include "synth/oscillator_bank.h"

namespace msd::synth {

// Evolving-scale voice (report §5.3.2): 13 partials on the equal-tempered scale from a
// tonic, f_k = f_tonic * 2^(k/12) for k = 0..12 (tonic to octave), one per dimension of the
// 13-D mass. Each partial's amplitude is set per tick from outside (a dimension's
// displacement or speed). The tonic can change while playing: the 13 frequencies glide
// together over the tonic glide, phase-continuous.
//
// Built on OscillatorBank, so the same guarantees hold: no allocation after construction,
// per-sample glides, bit-identical for any block split. Audio thread only, after
// construction. Clamps: tonic note [0, 127] (fractional allowed), tonic Hz [8.1758, 12543.85]
// (the MIDI range), NaN -> A4; amplitude, pan and glides as OscillatorBank. Partials at or
// above Nyquist are faded out by the bank.
class EvolvingScale {
 public:
  static constexpr int kNumPartials = 13;
  static constexpr float kDefaultTonicHz = 440.0f;

  explicit EvolvingScale(int numChannels = 1);

  // Clamps the rate like every unit; silences all partials, keeps tonic and glides.
  void Init(float sampleRate);

  void SetTonicMidi(float note);
  void SetTonicHz(float hz);
  void SetAmplitude(int partial, float amplitude);  // partial outside [0, 13): ignored
  void SetPan(int partial, float pan);
  void SetAmplitudeGlide(float seconds);
  void SetTonicGlide(float seconds);

  float TonicHz() const { return tonicHz_; }
  // Tempered frequency of partial k from the current tonic (the glide's target).
  float PartialFrequency(int partial) const;

  float Process() { return bank_.Process(); }
  void ProcessBlock(std::span<float> out) { bank_.ProcessBlock(out); }
  void ProcessBlock(std::span<float> left, std::span<float> right) {
    bank_.ProcessBlock(left, right);
  }

 private:
  void RetuneBank();

  OscillatorBank bank_;
  float tonicHz_ = kDefaultTonicHz;
};

}  // namespace msd::synth
