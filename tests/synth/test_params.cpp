// Out-of-range parameters are clamped (documented in each header) and never give NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "synth/evolving_scale.h"
#include "synth/granular.h"
#include "synth/oscillator_bank.h"
#include "synth/sample_rate.h"
#include "synth/sine_player.h"

namespace msd::synth {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
const float kBad[] = {kNan, kInf, -kInf, -1e30f, 1e30f, -1.0f, 0.0f};

void ExpectFinite(const std::vector<float>& x, float bound) {
  for (float s : x) {
    ASSERT_TRUE(std::isfinite(s));
    ASSERT_LE(std::fabs(s), bound);
  }
}

TEST(Params, SampleRateIsClampedToTheSupportedRange) {
  EXPECT_EQ(ClampSampleRate(1000.0f), kMinSampleRate);
  EXPECT_EQ(ClampSampleRate(1e6f), kMaxSampleRate);
  EXPECT_EQ(ClampSampleRate(kNan), kMinSampleRate);
  EXPECT_EQ(ClampSampleRate(44100.0f), 44100.0f);
  OscillatorBank bank(8);
  bank.Init(8000.0f);
  EXPECT_EQ(bank.SampleRate(), 22050.0f);
  Granular granular;
  granular.Init(1e9f);
  EXPECT_EQ(granular.SampleRate(), 192000.0f);
}

TEST(Params, OscillatorBankNeverGivesNaN) {
  for (float bad : kBad) {
    OscillatorBank bank(16, 2);
    bank.Init(bad);
    bank.SetAmplitudeGlide(bad);
    bank.SetFrequencyGlide(bad);
    for (std::size_t i = 0; i < 20; ++i) {  // indices past the end are ignored
      bank.SetFrequency(i, bad);
      bank.SetAmplitude(i, bad);
      bank.SetPan(i, bad);
    }
    std::vector<float> l(1000), r(1000);
    bank.ProcessBlock(l, r);
    ExpectFinite(l, 16.0f);
    ExpectFinite(r, 16.0f);
  }
}

TEST(Params, GranularNeverGivesNaN) {
  const std::vector<float> source(1000, 0.5f);
  for (float bad : kBad) {
    Granular granular({.maxGrains = 32, .numHeads = 8, .seed = 0});
    granular.Init(bad);
    granular.SetSource(source.data(), source.size(), 1);
    granular.SetGrainLength(bad);
    granular.SetDensity(bad);
    granular.SetPitch(bad);
    granular.SetPositionJitter(bad);
    granular.SetTimingJitter(bad);
    for (int h = -1; h < 10; ++h) {
      granular.SetHeadPosition(h, bad);
      granular.SetHeadGain(h, bad);
    }
    std::vector<float> out(4000);
    granular.ProcessBlock(out);
    ExpectFinite(out, 32.0f * 4.0f);
  }
}

TEST(Params, VoicesNeverGiveNaN) {
  for (float bad : kBad) {
    EvolvingScale scale;
    scale.Init(bad);
    scale.SetTonicHz(bad);
    scale.SetTonicMidi(bad);
    for (int k = -1; k < 14; ++k) scale.SetAmplitude(k, bad);
    std::vector<float> out(1000);
    scale.ProcessBlock(out);
    ExpectFinite(out, 13.0f);

    SinePlayer player(4);
    player.Init(bad);
    player.SetGain(bad);
    player.SetEnvelope({.attack = bad, .decay = bad, .sustain = bad, .release = bad});
    player.NoteOn(-5, 1000);
    player.NoteOn(500, 64);
    player.NoteOff(12345);
    player.ProcessBlock(out);
    ExpectFinite(out, 16.0f);
  }
}

}  // namespace
}  // namespace msd::synth
