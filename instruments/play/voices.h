// The scene's voices, built from their VoiceDefs, and rendered into one mix.
// Built off the audio thread; Render and the setters never allocate.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "instruments/scene/scene.h"
#include "synth/evolving_scale.h"
#include "synth/granular.h"
#include "synth/oscillator_bank.h"
#include "synth/sine_player.h"

namespace msd {

class Voices {
 public:
  Voices(const SceneDef& def, double sampleRate, int maxBlockFrames,
         std::vector<std::shared_ptr<const synth::SoundBuffer>> sounds);

  // Control-rate targets glide over one tick period, or the voice's longer glide_ms.
  void SetGlide(float tickSeconds);
  void SetTarget(TargetKind target, int voice, int index, float value);
  void SetTonic(int voice, float midiNote);
  void NoteOn(int note, int velocity);
  void NoteOff(int note);
  // Mixes `frames` (<= maxBlockFrames) into `out`, interleaved with `channels`: mono into
  // channel 1 of a mono scene, stereo into channels 1 and 2 of a wider one.
  void Render(float* out, int frames, int channels);

 private:
  struct Slot {
    VoiceKind kind;
    int index;  // into the vector of its kind
    float gain;
    float glideSeconds;
  };
  std::vector<Slot> slots_;
  std::vector<std::unique_ptr<synth::OscillatorBank>> additive_;
  std::vector<std::unique_ptr<synth::Granular>> granular_;
  std::vector<std::unique_ptr<synth::EvolvingScale>> scale_;
  std::vector<std::unique_ptr<synth::SinePlayer>> sine_;
  std::vector<std::shared_ptr<const synth::SoundBuffer>> sounds_;  // kept alive for granular
  std::vector<float> left_, right_;
  int channels_;
};

}  // namespace msd
