#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace msd::synth {

// Additive oscillator bank (report §5.1.2: sinusoids whose amplitudes follow the model).
//
// N partials are fixed at construction; all memory is allocated there. After Init() nothing
// allocates, locks or does I/O. Setters only store targets; the next Process call starts a
// linear glide from the current value to the target over the glide time, per sample, so
// control-rate updates never step (no zipper noise, no clicks). Phase is an integer
// accumulator, so it is continuous through frequency changes and the output is
// bit-identical for any split of the same sample stream into blocks.
//
// Threads: every method is for the one thread that calls Process (the audio thread), except
// the constructor, which allocates.
//
// Out-of-range parameters are clamped, never NaN:
//   frequency  [0, sampleRate/2] Hz, NaN -> 0. A partial at or above Nyquist fades to silence
//              instead of aliasing.
//   amplitude  [-1, 1] linear gain, NaN -> 0 (negative flips phase, so a signed speed can
//              drive it directly). The sum over partials is not normalised.
//   pan        [0, 1], 0 = left, 0.5 = centre, 1 = right, NaN -> 0.5 (equal power).
//   glide      [0, 10] s, NaN -> default; 0 means a one-sample ramp.
//   partial index >= NumPartials(): the call is ignored.
class OscillatorBank {
 public:
  static constexpr int kLanes = 8;  // partials per SIMD chunk; silent chunks are skipped
  static constexpr float kDefaultGlideSeconds = 0.005f;

  // numPartials >= 1 (0 becomes 1); numChannels is 1 (mono) or 2 (stereo, equal-power pan).
  explicit OscillatorBank(std::size_t numPartials, int numChannels = 1);

  // Clamps the rate to [22050, 192000] Hz (sample_rate.h), zeroes phases, amplitudes and
  // frequencies, and keeps the glide times in seconds.
  void Init(float sampleRate);

  void SetFrequency(std::size_t partial, float hz);
  void SetAmplitude(std::size_t partial, float amplitude);
  void SetPan(std::size_t partial, float pan);
  void SetAmplitudeGlide(float seconds);
  void SetFrequencyGlide(float seconds);

  // Sets every current value to its target at once, skipping the glides. For use before
  // playing (after Init, to start on pitch); on a sounding bank it would click.
  void JumpToTargets();

  // Mono output. On a stereo bank this writes (left + right) * sqrt(1/2).
  float Process();
  void ProcessBlock(std::span<float> out);
  // Stereo output; on a mono bank both channels get the mono signal. Processes
  // min(left.size(), right.size()) samples.
  void ProcessBlock(std::span<float> left, std::span<float> right);

  std::size_t NumPartials() const { return numPartials_; }
  int NumChannels() const { return numChannels_; }
  float SampleRate() const { return sampleRate_; }

 private:
  void StartAmplitudeRamp();
  void StartFrequencyRamp();
  void BuildActiveChunks();
  void RenderSegment(float* out0, float* out1, std::size_t n);
  template <bool kAmpRamp, bool kFreqRamp, int kChannels>
  void RenderKernel(float* out0, float* out1, std::size_t n);
  void AdvanceSilentPhases(std::size_t n);
  void EndAmplitudeRamp();
  void EndFrequencyRamp();
  void RenderStereo(float* left, float* right, std::size_t n);
  int64_t GlideSamples(float seconds) const;

  std::size_t numPartials_;
  std::size_t numPadded_;  // numPartials_ rounded up to kLanes
  int numChannels_;
  float sampleRate_ = 48000.0f;
  float ampGlideSeconds_ = kDefaultGlideSeconds;
  float freqGlideSeconds_ = kDefaultGlideSeconds;

  // Hot, structure of arrays, numPadded_ each, apart from the cold settings.
  std::vector<uint32_t> phase_;
  std::vector<uint32_t> increment_;
  std::vector<uint32_t> incrementStep_;  // two's complement signed step while gliding
  std::vector<float> gain_[2];
  std::vector<float> gainStep_[2];

  // Targets written by setters; read when a ramp starts.
  std::vector<float> amplitudeTarget_;
  std::vector<float> frequencyTarget_;
  std::vector<float> panGain_[2];
  std::vector<float> gainTarget_[2];
  std::vector<uint32_t> incrementTarget_;

  std::vector<uint32_t> activeChunks_;
  std::vector<uint8_t> chunkActive_;
  std::size_t numActiveChunks_ = 0;
  bool activeDirty_ = true;

  bool amplitudeDirty_ = false;
  bool frequencyDirty_ = false;
  int64_t ampRampLeft_ = 0;
  int64_t freqRampLeft_ = 0;
};

}  // namespace msd::synth
