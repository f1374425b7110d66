#include "synth/granular.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "synth/clamp.h"
#include "synth/sample_rate.h"

namespace msd::synth {

namespace {
constexpr int64_t kNever = std::numeric_limits<int64_t>::max();
constexpr int kMaxHeads = 64;
// Keeps the last interpolated read strictly inside the source (two frames are read).
constexpr double kEndMargin = 1e-6;
}  // namespace

Granular::Granular(const GranularDef& def)
    : grains_(std::max<std::size_t>(def.maxGrains, 1)),
      activeMask_((grains_.size() + 63) / 64, 0),
      heads_(static_cast<std::size_t>(std::clamp(def.numHeads, 1, kMaxHeads))),
      rng_(def.seed),
      seed_(def.seed) {}

void Granular::Init(float sampleRate) {
  sampleRate_ = ClampSampleRate(sampleRate);
  StopAllGrains();
  rng_.Seed(seed_);
  now_ = 0;
  dropped_ = 0;
  for (Head& head : heads_) head.nextSpawn = kNever;
  densityDirty_ = true;
}

void Granular::SetSource(const float* frames, std::size_t frameCount, int channels) {
  StopAllGrains();
  const bool ok = frames != nullptr && frameCount >= 2 && (channels == 1 || channels == 2);
  source_ = ok ? frames : nullptr;
  sourceFrames_ = ok ? frameCount : 0;
  sourceChannels_ = ok ? channels : 1;
}

void Granular::SetGrainLength(float seconds) {
  grainSeconds_ = ClampParam(seconds, 0.001f, 2.0f, 0.1f);
}

void Granular::SetDensity(float grainsPerSecond) {
  density_ = ClampParam(grainsPerSecond, 0.0f, 1000.0f, 20.0f);
  densityDirty_ = true;
}

void Granular::SetPitch(float ratio) {
  pitch_ = ClampParam(ratio, 1.0f / 16.0f, 16.0f, 1.0f);
}

void Granular::SetWindow(GrainWindow window) {
  window_ = window;
}

void Granular::SetPositionJitter(float fraction) {
  positionJitter_ = ClampParam(fraction, 0.0f, 1.0f, 0.0f);
}

void Granular::SetTimingJitter(float fraction) {
  timingJitter_ = ClampParam(fraction, 0.0f, 1.0f, 0.0f);
}

void Granular::SetHeadPosition(int head, float position) {
  if (head < 0 || head >= NumHeads()) return;
  heads_[static_cast<std::size_t>(head)].position = ClampParam(position, 0.0f, 1.0f, 0.0f);
}

void Granular::SetHeadGain(int head, float gain) {
  if (head < 0 || head >= NumHeads()) return;
  heads_[static_cast<std::size_t>(head)].gain = ClampParam(gain, 0.0f, 4.0f, 1.0f);
}

std::size_t Granular::ActiveGrains() const {
  std::size_t count = 0;
  for (uint64_t word : activeMask_) count += static_cast<std::size_t>(std::popcount(word));
  return count;
}

void Granular::StopAllGrains() {
  std::fill(activeMask_.begin(), activeMask_.end(), 0);
}

double Granular::Interval() const {
  return density_ > 0.0f ? static_cast<double>(sampleRate_) / density_ : 0.0;
}

void Granular::Reschedule() {
  // A new density applies from now on; a head that would wait longer than one new interval
  // (or was idle) restarts at a random point of it, so the heads do not spawn in lockstep.
  const double interval = Interval();
  for (Head& head : heads_) {
    if (density_ <= 0.0f) {
      head.nextSpawn = kNever;
    } else if (head.nextSpawn == kNever || static_cast<double>(head.nextSpawn - now_) > interval) {
      head.nextSpawn = now_ + std::llround(rng_.NextUnit() * interval);
    }
  }
  densityDirty_ = false;
}

void Granular::SpawnDue() {
  const double interval = Interval();
  for (Head& head : heads_) {
    if (head.nextSpawn != now_) continue;
    Spawn(head);
    const double jittered = interval * (1.0 + timingJitter_ * rng_.NextBipolar());
    head.nextSpawn = now_ + std::max<int64_t>(1, std::llround(jittered));
  }
}

void Granular::Spawn(const Head& head) {
  const float jitter = positionJitter_ * 0.5f * rng_.NextBipolar();  // always drawn: determinism
  if (source_ == nullptr || head.gain <= 0.0f) return;
  // Lowest free slot: depends only on which grains are playing, not on the block split.
  std::size_t slot = grains_.size();
  for (std::size_t w = 0; w < activeMask_.size(); ++w) {
    if (~activeMask_[w] != 0) {
      slot = w * 64 + static_cast<std::size_t>(std::countr_one(activeMask_[w]));
      break;
    }
  }
  if (slot >= grains_.size()) {
    ++dropped_;
    return;
  }
  const double last = static_cast<double>(sourceFrames_ - 1) - kEndMargin;
  const double step = pitch_;
  int64_t length =
      std::max<int64_t>(2, std::llround(static_cast<double>(grainSeconds_) * sampleRate_));
  const double position = std::clamp(static_cast<double>(head.position) + jitter, 0.0, 1.0);
  double start = position * static_cast<double>(sourceFrames_ - 1);
  // Move the grain earlier so that it fits; if the source is too short, cut the grain.
  start = std::min(start, last - static_cast<double>(length - 1) * step);
  if (start < 0.0) {
    start = 0.0;
    length = std::min<int64_t>(length, static_cast<int64_t>(std::floor(last / step)) + 1);
  }
  if (length < 2) return;
  Grain& grain = grains_[slot];
  grain.start = start;
  grain.step = step;
  grain.age = 0;
  grain.length = static_cast<int32_t>(length);
  grain.gain = head.gain;
  grain.windowScale = static_cast<float>(GrainWindowTables::kSize) / static_cast<float>(length);
  grain.window = windows_.Table(window_);
  activeMask_[slot / 64] |= uint64_t{1} << (slot % 64);
}

template <int kSourceChannels, bool kStereoOut>
void Granular::RenderGrain(Grain& grain, float* out0, float* out1, std::size_t n) const {
  const std::size_t m =
      std::min<std::size_t>(n, static_cast<std::size_t>(grain.length - grain.age));
  const float* src = source_;
  const float* window = grain.window;
  const double start = grain.start;
  const double step = grain.step;
  const float gain = grain.gain;
  const float scale = grain.windowScale;
  const int32_t age0 = grain.age;
  for (std::size_t k = 0; k < m; ++k) {
    const int32_t age = age0 + static_cast<int32_t>(k);
    // Position from the age, not accumulated, so a long grain does not drift.
    const double pos = start + static_cast<double>(age) * step;
    const auto idx = static_cast<std::size_t>(pos);
    const float frac = static_cast<float>(pos - static_cast<double>(idx));
    const float wp = static_cast<float>(age) * scale;
    const auto wi = static_cast<int32_t>(wp);
    const float wf = wp - static_cast<float>(wi);
    const float w = window[wi] + wf * (window[wi + 1] - window[wi]);
    const float gw = gain * w;
    if constexpr (kSourceChannels == 1) {
      const float s = src[idx] + frac * (src[idx + 1] - src[idx]);
      out0[k] += gw * s;
      if constexpr (kStereoOut) out1[k] += gw * s;
    } else {
      const float* f = src + 2 * idx;
      const float l = f[0] + frac * (f[2] - f[0]);
      const float r = f[1] + frac * (f[3] - f[1]);
      if constexpr (kStereoOut) {
        out0[k] += gw * l;
        out1[k] += gw * r;
      } else {
        out0[k] += gw * (0.5f * (l + r));
      }
    }
  }
  grain.age = age0 + static_cast<int32_t>(m);
}

void Granular::RenderGrains(float* out0, float* out1, std::size_t n, bool stereoOut) {
  for (std::size_t w = 0; w < activeMask_.size(); ++w) {
    uint64_t bits = activeMask_[w];
    while (bits != 0) {
      const int b = std::countr_zero(bits);
      bits &= bits - 1;
      Grain& grain = grains_[w * 64 + static_cast<std::size_t>(b)];
      if (sourceChannels_ == 1) {
        if (stereoOut)
          RenderGrain<1, true>(grain, out0, out1, n);
        else
          RenderGrain<1, false>(grain, out0, out1, n);
      } else {
        if (stereoOut)
          RenderGrain<2, true>(grain, out0, out1, n);
        else
          RenderGrain<2, false>(grain, out0, out1, n);
      }
      if (grain.age >= grain.length) activeMask_[w] &= ~(uint64_t{1} << b);
    }
  }
}

void Granular::Render(float* out0, float* out1, std::size_t n, bool stereoOut) {
  std::fill(out0, out0 + n, 0.0f);
  if (stereoOut) std::fill(out1, out1 + n, 0.0f);
  if (densityDirty_) Reschedule();
  std::size_t done = 0;
  for (;;) {
    SpawnDue();
    if (done == n) break;
    // Split the block at the next spawn : grains start on their exact sample.
    int64_t segEnd = now_ + static_cast<int64_t>(n - done);
    for (const Head& head : heads_) segEnd = std::min(segEnd, head.nextSpawn);
    const auto len = static_cast<std::size_t>(segEnd - now_);
    RenderGrains(out0 + done, stereoOut ? out1 + done : nullptr, len, stereoOut);
    done += len;
    now_ = segEnd;
  }
}

void Granular::ProcessBlock(std::span<float> out) {
  Render(out.data(), nullptr, out.size(), false);
}

void Granular::ProcessBlock(std::span<float> left, std::span<float> right) {
  Render(left.data(), right.data(), std::min(left.size(), right.size()), true);
}

float Granular::Process() {
  float out = 0.0f;
  ProcessBlock(std::span<float>(&out, 1));
  return out;
}

}  // namespace msd::synth
