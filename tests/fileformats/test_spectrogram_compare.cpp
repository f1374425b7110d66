// The regression metric: it must pass a tiny change and fail an audible one.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/spectrogram.h"
#include "fileformats/spectrogram_compare.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

constexpr double kRate = 48000.0;
constexpr int kSamples = 48000;

Spectrogram Of(const std::vector<float>& x) {
  return ComputeSpectrogram(x, kRate);
}

std::vector<float> Tone(double hz, double amplitude = 0.5) {
  return test::Sine(hz, amplitude, kRate, kSamples);
}

TEST(SpectrogramCompare, IdenticalIsZero) {
  const Spectrogram a = Of(Tone(440.0));
  const CompareResult r = CompareSpectrograms(a, a);
  EXPECT_TRUE(r.sameShape);
  EXPECT_TRUE(r.passed) << r.Summary({});
  EXPECT_EQ(r.meanAbsDb, 0.0);
  EXPECT_EQ(r.worstFrameLsd, 0.0);
  EXPECT_GT(r.activeCells, a.frames());  // the sine's main lobe in every frame
}

TEST(SpectrogramCompare, SineMovedBySemitoneFails) {
  const Spectrogram a = Of(Tone(440.0));
  const Spectrogram b = Of(Tone(440.0 * std::pow(2.0, 1.0 / 12.0)));
  const CompareTolerance tolerance;
  const CompareResult r = CompareSpectrograms(a, b, tolerance);
  EXPECT_FALSE(r.passed);
  EXPECT_GT(r.meanAbsDb, 5.0 * tolerance.meanAbsDb);  // about 12 dB
  EXPECT_GT(r.worstFrameLsd, tolerance.worstFrameLsd);
  EXPECT_EQ(r.Summary(tolerance).rfind("FAIL", 0), 0u);
}

TEST(SpectrogramCompare, QuieterByThreeDecibelsFails) {
  const CompareResult r =
      CompareSpectrograms(Of(Tone(440.0)), Of(Tone(440.0, 0.5 / std::sqrt(2.0))));
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.meanAbsDb, 3.01, 0.3);
}

TEST(SpectrogramCompare, NoiseAtMinus80DbPasses) {
  std::vector<float> noisy = Tone(440.0);
  const std::vector<float> noise = test::Noise(1e-4, kSamples, 3);  // -80 dB RMS
  for (int i = 0; i < kSamples; ++i) noisy[i] += noise[i];
  const CompareResult r = CompareSpectrograms(Of(Tone(440.0)), Of(noisy));
  EXPECT_TRUE(r.passed) << r.Summary({});
  EXPECT_GT(r.meanAbsDb, 0.0);  // the metric does see the change
  EXPECT_LT(r.meanAbsDb, 0.1);
}

TEST(SpectrogramCompare, ShapeMismatchFails) {
  const Spectrogram a = Of(Tone(440.0));
  const Spectrogram b = ComputeSpectrogram(test::Sine(440.0, 0.5, kRate, kSamples / 2), kRate);
  const CompareResult r = CompareSpectrograms(a, b);
  EXPECT_FALSE(r.sameShape);
  EXPECT_FALSE(r.passed);
}

TEST(SpectrogramCompare, WorstFrameFindsALocalChange) {
  // Same tone, but one 50 ms stretch is silent in the candidate.
  std::vector<float> gap = Tone(440.0);
  for (int i = 24000; i < 26400; ++i) gap[i] = 0.0f;
  const Spectrogram a = Of(Tone(440.0));
  const CompareResult r = CompareSpectrograms(a, Of(gap));
  EXPECT_FALSE(r.passed);
  const double worstSeconds = a.FrameSeconds(r.worstFrame);
  EXPECT_GT(worstSeconds, 0.49);
  EXPECT_LT(worstSeconds, 0.56);
}

}  // namespace
}  // namespace msd::render
