// EvolvingScale (report §5.3.2): partials on f_k = f_tonic * 2^(k/12), tonic changes glide.
#include "synth/evolving_scale.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "spectrum.h"

namespace msd::synth {
namespace {

constexpr float kRate = 48000.0f;

std::vector<float> Render(EvolvingScale& scale, std::size_t n) {
  std::vector<float> out(n);
  scale.ProcessBlock(out);
  return out;
}

TEST(EvolvingScale, PartialsLandOnTemperedFrequencies) {
  constexpr std::size_t kN = 65536;  // 0.73 Hz bins
  for (float tonicNote : {45.0f, 57.0f, 62.5f}) {
    const double tonicHz = 440.0 * std::pow(2.0, (tonicNote - 69.0) / 12.0);
    for (int k = 0; k < EvolvingScale::kNumPartials; ++k) {
      EvolvingScale scale;
      scale.SetTonicMidi(tonicNote);
      scale.Init(kRate);
      scale.SetAmplitude(k, 0.8f);
      const double expected = tonicHz * std::pow(2.0, k / 12.0);
      EXPECT_NEAR(scale.PartialFrequency(k), expected, 1e-3 * expected);
      Render(scale, 2048);  // past the amplitude glide
      const double measured = test::PeakFrequency(Render(scale, kN), kRate);
      // A semitone is ~6 %, so 0.1 % tells neighbours (and a 2^(k/13) bug) apart.
      EXPECT_NEAR(measured, expected, 1e-3 * expected) << "note " << tonicNote << " k " << k;
    }
  }
}

TEST(EvolvingScale, AllThirteenTogether) {
  constexpr std::size_t kN = 32768;
  EvolvingScale scale;
  scale.SetTonicHz(261.6256f);
  scale.Init(kRate);
  for (int k = 0; k < 13; ++k) scale.SetAmplitude(k, 0.05f);
  Render(scale, 2048);
  const std::vector<double> mag = test::MagnitudeSpectrum(Render(scale, kN));
  for (int k = 0; k < 13; ++k) {
    const double hz = 261.6256 * std::pow(2.0, k / 12.0);
    const std::size_t bin = test::ExpectedBin(hz, kRate, kN);
    const double quarterTone = hz * (std::pow(2.0, 1.0 / 24.0) - 1.0);
    const std::size_t off = test::ExpectedBin(hz + quarterTone, kRate, kN);
    EXPECT_GT(mag[bin], 100.0 * mag[off]) << k;  // a line at the note, nothing between notes
  }
}

TEST(EvolvingScale, TonicChangeGlidesWithoutSteps) {
  EvolvingScale scale;
  scale.SetTonicHz(220.0f);
  scale.SetTonicGlide(0.05f);
  scale.Init(kRate);
  for (int k = 0; k < 13; ++k) scale.SetAmplitude(k, k == 7 ? 1.0f : 0.0f);
  std::vector<float> out = Render(scale, 3000);
  scale.SetTonicHz(330.0f);  // while playing
  const std::vector<float> glide = Render(scale, 2400);
  out.insert(out.end(), glide.begin(), glide.end());
  float worst = 0.0f;
  for (std::size_t i = 1; i < out.size(); ++i)
    worst = std::max(worst, std::fabs(out[i] - out[i - 1]));
  const double top = 330.0 * std::pow(2.0, 7.0 / 12.0);
  EXPECT_LE(worst, 2.0 * std::sin(M_PI * top / kRate) + 1e-4);
  // After the glide the fifth sits on the new tonic.
  EXPECT_NEAR(test::PeakFrequency(Render(scale, 32768), kRate), top, 1e-3 * top);
}

TEST(EvolvingScale, OutOfRangeTonicIsClamped) {
  EvolvingScale scale;
  scale.Init(kRate);
  scale.SetTonicHz(std::nanf(""));
  EXPECT_EQ(scale.TonicHz(), EvolvingScale::kDefaultTonicHz);
  scale.SetTonicHz(1e9f);
  EXPECT_LE(scale.TonicHz(), 12544.0f);
  scale.SetTonicMidi(-50.0f);
  EXPECT_NEAR(scale.TonicHz(), 8.1758f, 1e-3f);
  for (int k = 0; k < 13; ++k) scale.SetAmplitude(k, 1.0f);
  for (float s : Render(scale, 4096)) ASSERT_TRUE(std::isfinite(s));
}

}  // namespace
}  // namespace msd::synth
