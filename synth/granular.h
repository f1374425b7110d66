#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "synth/grain_window.h"
#include "synth/xorshift.h"

namespace msd::synth {

// Sizes fixed at construction, so nothing allocates on the audio thread. Maps onto a
// scene's granular voice.
struct GranularDef {
  std::size_t maxGrains = 256;  // grain pool capacity; a spawn with the pool full is dropped
  int numHeads = 8;             // read heads (the instrument of §5.1.3 uses 8); 1..64
  uint32_t seed = 1;            // jitter RNG seed; same seed, same output
};

// Granular voice (report §5.1.3): read heads, each with a position in the source and a
// gain, spawn windowed grains at their current position and gain.
//
// The source is a non-owning pointer to interleaved float frames at the engine rate (load
// and resample it off the audio thread with synth/io/sound_file.h). It must outlive its use.
//
// Nothing allocates, locks or does I/O after construction. Setters store values; new values
// reach the sound only through new grains, each faded in and out by its window, so a jump in
// a control never clicks. Grain spawns fall on exact sample times and grains are mixed in pool
// order, so the output is bit-identical for any split into blocks.
//
// Threads: every method is for the audio thread (or before playing); the constructor allocates.
//
// Clamps (NaN goes to the default):
//   grain length      [0.001, 2] s          (default 0.1)
//   density           [0, 1000] grains/s per head, 0 = silent head (default 20)
//   pitch ratio       [1/16, 16] source frames per output sample (default 1)
//   position jitter   [0, 1] of the source length, spread +-half of it (default 0)
//   timing jitter     [0, 1] of the spawn interval, spread +-it (default 0)
//   head position     [0, 1] of the source (default 0); head gain [0, 4] (default 1)
//   head index outside [0, NumHeads()): ignored.
// A grain starts at position * (frames - 1), moved earlier if needed so that the whole grain
// fits in the source; a grain longer than the whole source stops at its end.
class Granular {
 public:
  explicit Granular(const GranularDef& def = {});

  // Clamps the rate to [22050, 192000] Hz, stops all grains and restarts the RNG and clock.
  void Init(float sampleRate);

  // channels must be 1 or 2, otherwise (or with a null pointer or no frames) there is no
  // source and the voice is silent. Stops all grains that read the previous source.
  void SetSource(const float* frames, std::size_t frameCount, int channels);

  void SetGrainLength(float seconds);
  void SetDensity(float grainsPerSecond);
  void SetPitch(float ratio);
  void SetWindow(GrainWindow window);
  void SetPositionJitter(float fraction);
  void SetTimingJitter(float fraction);
  void SetHeadPosition(int head, float position);
  void SetHeadGain(int head, float gain);

  // Mono: a stereo source is mixed as (left + right) / 2.
  float Process();
  void ProcessBlock(std::span<float> out);
  // Stereo: a mono source goes to both channels. min(left.size(), right.size()) samples.
  void ProcessBlock(std::span<float> left, std::span<float> right);

  int NumHeads() const { return static_cast<int>(heads_.size()); }
  std::size_t MaxGrains() const { return grains_.size(); }
  std::size_t ActiveGrains() const;
  uint64_t DroppedGrains() const { return dropped_; }
  float SampleRate() const { return sampleRate_; }

 private:
  struct Grain {
    double start;    // source frame (fractional) read at age 0
    double step;     // source frames per output sample
    int32_t age;     // samples since spawn
    int32_t length;  // samples; the grain ends when age == length
    float gain;
    float windowScale;  // table index per sample of age
    const float* window;
  };
  struct Head {
    float position = 0.0f;
    float gain = 1.0f;
    int64_t nextSpawn = 0;  // absolute sample time
  };

  void Render(float* out0, float* out1, std::size_t n, bool stereoOut);
  void RenderGrains(float* out0, float* out1, std::size_t n, bool stereoOut);
  template <int kSourceChannels, bool kStereoOut>
  void RenderGrain(Grain& grain, float* out0, float* out1, std::size_t n) const;
  void SpawnDue();
  void Spawn(const Head& head);
  void Reschedule();
  double Interval() const;
  void StopAllGrains();

  GrainWindowTables windows_;
  std::vector<Grain> grains_;
  std::vector<uint64_t> activeMask_;  // bit i set: grains_[i] is playing
  std::vector<Head> heads_;
  Xorshift32 rng_;
  uint32_t seed_;

  const float* source_ = nullptr;
  std::size_t sourceFrames_ = 0;
  int sourceChannels_ = 1;

  float sampleRate_ = 48000.0f;
  float grainSeconds_ = 0.1f;
  float density_ = 20.0f;
  float pitch_ = 1.0f;
  float positionJitter_ = 0.0f;
  float timingJitter_ = 0.0f;
  GrainWindow window_ = GrainWindow::kHann;
  bool densityDirty_ = true;

  int64_t now_ = 0;  // samples since Init
  uint64_t dropped_ = 0;
};

}  // namespace msd::synth
