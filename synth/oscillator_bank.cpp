#include "synth/oscillator_bank.h"

#include <algorithm>
#include <cmath>

#include "synth/clamp.h"
#include "synth/fast_sine.h"
#include "synth/sample_rate.h"
#include "synth/simd8.h"

namespace msd::synth {

namespace {
constexpr float kMaxGlideSeconds = 10.0f;
constexpr float kSqrtHalf = 0.70710678f;
}  // namespace

OscillatorBank::OscillatorBank(std::size_t numPartials, int numChannels)
    : numPartials_(std::max<std::size_t>(numPartials, 1)),
      numPadded_((numPartials_ + kLanes - 1) / kLanes * kLanes),
      numChannels_(numChannels >= 2 ? 2 : 1) {
  phase_.assign(numPadded_, 0);
  increment_.assign(numPadded_, 0);
  incrementStep_.assign(numPadded_, 0);
  incrementTarget_.assign(numPadded_, 0);
  for (int c = 0; c < 2; ++c) {
    gain_[c].assign(numPadded_, 0.0f);
    gainStep_[c].assign(numPadded_, 0.0f);
    gainTarget_[c].assign(numPadded_, 0.0f);
    panGain_[c].assign(numPartials_, kSqrtHalf);
  }
  amplitudeTarget_.assign(numPartials_, 0.0f);
  frequencyTarget_.assign(numPartials_, 0.0f);
  activeChunks_.assign(numPadded_ / kLanes, 0);
  chunkActive_.assign(numPadded_ / kLanes, 0);
}

void OscillatorBank::Init(float sampleRate) {
  sampleRate_ = ClampSampleRate(sampleRate);
  std::fill(phase_.begin(), phase_.end(), 0u);
  std::fill(increment_.begin(), increment_.end(), 0u);
  std::fill(incrementStep_.begin(), incrementStep_.end(), 0u);
  std::fill(incrementTarget_.begin(), incrementTarget_.end(), 0u);
  for (int c = 0; c < 2; ++c) {
    std::fill(gain_[c].begin(), gain_[c].end(), 0.0f);
    std::fill(gainStep_[c].begin(), gainStep_[c].end(), 0.0f);
    std::fill(gainTarget_[c].begin(), gainTarget_[c].end(), 0.0f);
  }
  std::fill(amplitudeTarget_.begin(), amplitudeTarget_.end(), 0.0f);
  std::fill(frequencyTarget_.begin(), frequencyTarget_.end(), 0.0f);
  amplitudeDirty_ = frequencyDirty_ = false;
  ampRampLeft_ = freqRampLeft_ = 0;
  activeDirty_ = true;
}

void OscillatorBank::SetFrequency(std::size_t partial, float hz) {
  if (partial >= numPartials_) return;
  frequencyTarget_[partial] = ClampParam(hz, 0.0f, 0.5f * sampleRate_, 0.0f);
  frequencyDirty_ = true;
  amplitudeDirty_ = true;  // crossing Nyquist changes the effective gain target
}

void OscillatorBank::SetAmplitude(std::size_t partial, float amplitude) {
  if (partial >= numPartials_) return;
  amplitudeTarget_[partial] = ClampParam(amplitude, -1.0f, 1.0f, 0.0f);
  amplitudeDirty_ = true;
}

void OscillatorBank::SetPan(std::size_t partial, float pan) {
  if (partial >= numPartials_) return;
  // Equal-power law: the gains are cos and sin of pan * pi/2, so L^2 + R^2 == 1.
  float p = ClampParam(pan, 0.0f, 1.0f, 0.5f) * 1.57079633f;
  panGain_[0][partial] = std::cos(p);
  panGain_[1][partial] = std::sin(p);
  amplitudeDirty_ = true;
}

void OscillatorBank::SetAmplitudeGlide(float seconds) {
  ampGlideSeconds_ = ClampParam(seconds, 0.0f, kMaxGlideSeconds, kDefaultGlideSeconds);
}

void OscillatorBank::SetFrequencyGlide(float seconds) {
  freqGlideSeconds_ = ClampParam(seconds, 0.0f, kMaxGlideSeconds, kDefaultGlideSeconds);
}

int64_t OscillatorBank::GlideSamples(float seconds) const {
  return std::max<int64_t>(1, std::llround(static_cast<double>(seconds) * sampleRate_));
}

void OscillatorBank::StartAmplitudeRamp() {
  const int64_t n = GlideSamples(ampGlideSeconds_);
  const float inv = 1.0f / static_cast<float>(n);
  const float nyquist = 0.5f * sampleRate_;
  for (std::size_t i = 0; i < numPartials_; ++i) {
    const float a = frequencyTarget_[i] < nyquist ? amplitudeTarget_[i] : 0.0f;
    for (int c = 0; c < numChannels_; ++c) {
      const float target = numChannels_ == 2 ? a * panGain_[c][i] : a;
      gainTarget_[c][i] = target;
      gainStep_[c][i] = (target - gain_[c][i]) * inv;
    }
  }
  ampRampLeft_ = n;
  activeDirty_ = true;
}

void OscillatorBank::StartFrequencyRamp() {
  const int64_t n = GlideSamples(freqGlideSeconds_);
  for (std::size_t i = 0; i < numPartials_; ++i) {
    const uint32_t target = PhaseIncrement(frequencyTarget_[i], sampleRate_);
    incrementTarget_[i] = target;
    const int64_t diff = static_cast<int64_t>(target) - static_cast<int64_t>(increment_[i]);
    incrementStep_[i] = static_cast<uint32_t>(static_cast<int32_t>(diff / n));
  }
  freqRampLeft_ = n;
}

void OscillatorBank::EndAmplitudeRamp() {
  for (int c = 0; c < numChannels_; ++c) {
    std::copy(gainTarget_[c].begin(), gainTarget_[c].end(), gain_[c].begin());
    std::fill(gainStep_[c].begin(), gainStep_[c].end(), 0.0f);
  }
  activeDirty_ = true;
}

void OscillatorBank::EndFrequencyRamp() {
  // The integer step truncates, so land exactly on the target; the phase is untouched.
  std::copy(incrementTarget_.begin(), incrementTarget_.end(), increment_.begin());
  std::fill(incrementStep_.begin(), incrementStep_.end(), 0u);
}

void OscillatorBank::JumpToTargets() {
  StartAmplitudeRamp();
  StartFrequencyRamp();
  EndAmplitudeRamp();
  EndFrequencyRamp();
  amplitudeDirty_ = frequencyDirty_ = false;
  ampRampLeft_ = freqRampLeft_ = 0;
}

void OscillatorBank::BuildActiveChunks() {
  numActiveChunks_ = 0;
  const std::size_t chunks = numPadded_ / kLanes;
  for (std::size_t k = 0; k < chunks; ++k) {
    bool active = false;
    for (int c = 0; c < numChannels_; ++c) {
      for (int j = 0; j < kLanes; ++j) {
        const std::size_t i = k * kLanes + j;
        active = active || gain_[c][i] != 0.0f || gainStep_[c][i] != 0.0f;
      }
    }
    chunkActive_[k] = active ? 1 : 0;
    if (active) activeChunks_[numActiveChunks_++] = static_cast<uint32_t>(k);
  }
  activeDirty_ = false;
}

template <bool kAmpRamp, bool kFreqRamp, int kChannels>
void OscillatorBank::RenderKernel(float* out0, float* out1, std::size_t n) {
  namespace v = simd8;
  static_assert(kLanes == 8, "the kernel is written for simd8");
  uint32_t* phase = phase_.data();
  uint32_t* inc = increment_.data();
  const uint32_t* incStep = incrementStep_.data();
  float* g0 = gain_[0].data();
  float* g1 = gain_[1].data();
  const float* d0 = gainStep_[0].data();
  const float* d1 = gainStep_[1].data();
  const uint32_t* chunks = activeChunks_.data();
  const std::size_t numChunks = numActiveChunks_;
  for (std::size_t s = 0; s < n; ++s) {
    v::F acc0 = {};
    v::F acc1 = {};
    for (std::size_t a = 0; a < numChunks; ++a) {
      const std::size_t i = static_cast<std::size_t>(chunks[a]) * kLanes;
      const v::U p = v::LoadU(phase + i) + v::LoadU(inc + i);
      v::Store(phase + i, p);
      const v::F sine = v::SineOfPhase(p);
      const v::F gain0 = v::LoadF(g0 + i);
      acc0 += gain0 * sine;
      if constexpr (kAmpRamp) v::Store(g0 + i, gain0 + v::LoadF(d0 + i));
      if constexpr (kChannels == 2) {
        const v::F gain1 = v::LoadF(g1 + i);
        acc1 += gain1 * sine;
        if constexpr (kAmpRamp) v::Store(g1 + i, gain1 + v::LoadF(d1 + i));
      }
      if constexpr (kFreqRamp) v::Store(inc + i, v::LoadU(inc + i) + v::LoadU(incStep + i));
    }
    out0[s] = v::Sum(acc0);  // fixed order: the sum does not depend on the block split
    if constexpr (kChannels == 2) out1[s] = v::Sum(acc1);
  }
}

void OscillatorBank::AdvanceSilentPhases(std::size_t n) {
  // Silent chunks skip the kernel; their phases jump ahead exactly in modular arithmetic:
  // after n samples of (p += inc; inc += step), p == p0 + n*inc0 + step*n*(n-1)/2.
  const uint32_t n32 = static_cast<uint32_t>(n);
  const uint32_t tri = static_cast<uint32_t>(static_cast<uint64_t>(n) * (n - 1) / 2);
  const std::size_t chunks = numPadded_ / kLanes;
  for (std::size_t k = 0; k < chunks; ++k) {
    if (chunkActive_[k]) continue;
    for (int j = 0; j < kLanes; ++j) {
      const std::size_t i = k * kLanes + j;
      phase_[i] += n32 * increment_[i] + tri * incrementStep_[i];
      increment_[i] += n32 * incrementStep_[i];
    }
  }
}

void OscillatorBank::RenderSegment(float* out0, float* out1, std::size_t n) {
  const bool ampRamp = ampRampLeft_ > 0;
  const bool freqRamp = freqRampLeft_ > 0;
  if (numChannels_ == 1) {
    if (ampRamp && freqRamp)
      RenderKernel<true, true, 1>(out0, out1, n);
    else if (ampRamp)
      RenderKernel<true, false, 1>(out0, out1, n);
    else if (freqRamp)
      RenderKernel<false, true, 1>(out0, out1, n);
    else
      RenderKernel<false, false, 1>(out0, out1, n);
  } else {
    if (ampRamp && freqRamp)
      RenderKernel<true, true, 2>(out0, out1, n);
    else if (ampRamp)
      RenderKernel<true, false, 2>(out0, out1, n);
    else if (freqRamp)
      RenderKernel<false, true, 2>(out0, out1, n);
    else
      RenderKernel<false, false, 2>(out0, out1, n);
  }
  AdvanceSilentPhases(n);
}

void OscillatorBank::RenderStereo(float* left, float* right, std::size_t n) {
  if (amplitudeDirty_) StartAmplitudeRamp();
  if (frequencyDirty_) StartFrequencyRamp();
  amplitudeDirty_ = frequencyDirty_ = false;
  std::size_t done = 0;
  while (done < n) {
    // Split the block where a glide ends, so every sample sees the same state whatever
    // the caller's block size.
    std::size_t seg = n - done;
    if (ampRampLeft_ > 0) seg = std::min<std::size_t>(seg, static_cast<std::size_t>(ampRampLeft_));
    if (freqRampLeft_ > 0) {
      seg = std::min<std::size_t>(seg, static_cast<std::size_t>(freqRampLeft_));
    }
    if (activeDirty_) BuildActiveChunks();
    RenderSegment(left + done, right ? right + done : nullptr, seg);  // mono: no right
    if (ampRampLeft_ > 0 && (ampRampLeft_ -= static_cast<int64_t>(seg)) == 0) EndAmplitudeRamp();
    if (freqRampLeft_ > 0 && (freqRampLeft_ -= static_cast<int64_t>(seg)) == 0) {
      EndFrequencyRamp();
    }
    done += seg;
  }
}

void OscillatorBank::ProcessBlock(std::span<float> out) {
  if (numChannels_ == 1) {
    RenderStereo(out.data(), nullptr, out.size());
    return;
  }
  constexpr std::size_t kScratch = 64;
  float left[kScratch];
  float right[kScratch];
  for (std::size_t done = 0; done < out.size(); done += kScratch) {
    const std::size_t n = std::min(kScratch, out.size() - done);
    RenderStereo(left, right, n);
    for (std::size_t s = 0; s < n; ++s) out[done + s] = (left[s] + right[s]) * kSqrtHalf;
  }
}

void OscillatorBank::ProcessBlock(std::span<float> left, std::span<float> right) {
  const std::size_t n = std::min(left.size(), right.size());
  RenderStereo(left.data(), right.data(), n);
  if (numChannels_ == 1) std::copy(left.begin(), left.begin() + n, right.begin());
}

float OscillatorBank::Process() {
  float out = 0.0f;
  ProcessBlock(std::span<float>(&out, 1));
  return out;
}

}  // namespace msd::synth
