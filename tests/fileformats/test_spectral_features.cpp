// Per-frame measures used by the instruments' behaviour tests.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/spectral_features.h"
#include "fileformats/spectrogram.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

constexpr double kFeatureRate = 48000.0;

TEST(SpectralFeatures, DominantPeakIsInterpolatedBetweenBins) {
  // 1000 Hz is bin 42.67 at 48 kHz / 2048: the bare bin would say 1007.8 Hz.
  const Spectrogram s =
      ComputeSpectrogram(test::Sine(1000.0, 0.5, kFeatureRate, 24000), kFeatureRate);
  const std::vector<double> peak = DominantPeakHz(s);
  ASSERT_EQ(static_cast<int>(peak.size()), s.frames());
  for (int f = 5; f < s.frames() - 5; ++f) EXPECT_NEAR(peak[f], 1000.0, 2.0) << f;
}

TEST(SpectralFeatures, DominantPeakHonoursTheBand) {
  std::vector<float> x = test::Sine(300.0, 0.5, kFeatureRate, 24000);
  const std::vector<float> quiet = test::Sine(2500.0, 0.05, kFeatureRate, 24000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += quiet[i];
  const Spectrogram s = ComputeSpectrogram(x, kFeatureRate);
  const int mid = s.frames() / 2;
  EXPECT_NEAR(DominantPeakHz(s)[mid], 300.0, 2.0);
  EXPECT_NEAR(DominantPeakHz(s, 1000.0, 5000.0)[mid], 2500.0, 2.0);
  // Silence has no peak.
  const Spectrogram silent = ComputeSpectrogram(std::vector<float>(4096, 0.0f), kFeatureRate);
  EXPECT_EQ(DominantPeakHz(silent)[1], 0.0);
}

TEST(SpectralFeatures, CentroidOfTwoEqualSinesIsBetweenThem) {
  std::vector<float> x = test::Sine(750.0, 0.3, kFeatureRate, 24000);
  const std::vector<float> y = test::Sine(3000.0, 0.3, kFeatureRate, 24000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
  const Spectrogram s = ComputeSpectrogram(x, kFeatureRate);
  const int mid = s.frames() / 2;
  EXPECT_NEAR(SpectralCentroid(s)[mid], 1875.0, 20.0);
  // Louder upper sine pulls it up: amplitude-weighted, 1:3 gives 750 + 0.75 * 2250.
  std::vector<float> z = test::Sine(750.0, 0.1, kFeatureRate, 24000);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] += y[i];
  EXPECT_NEAR(SpectralCentroid(ComputeSpectrogram(z, kFeatureRate))[mid], 2437.5, 25.0);
}

TEST(SpectralFeatures, BandEnergyOfASine) {
  // Parseval with the Hann window: the main lobe's energy is A^2 * N * sum(w^2) / sum(w)^2
  // = 1.5 A^2, i.e. 20 log10(A) + 1.76 dB.
  const Spectrogram s =
      ComputeSpectrogram(test::Sine(1000.0, 0.5, kFeatureRate, 24000), kFeatureRate);
  const int mid = s.frames() / 2;
  EXPECT_NEAR(BandEnergyDb(s, 900.0, 1100.0)[mid], 20.0 * std::log10(0.5) + 1.761, 0.05);
  EXPECT_LT(BandEnergyDb(s, 3000.0, 4000.0)[mid], -90.0);
  // The band energy rises when the sine starts.
  std::vector<float> late(24000, 0.0f);
  const auto tone = test::Sine(1000.0, 0.5, kFeatureRate, 12000);
  std::copy(tone.begin(), tone.end(), late.begin() + 12000);
  const std::vector<double> e = BandEnergyDb(ComputeSpectrogram(late, kFeatureRate), 900.0, 1100.0);
  EXPECT_LT(e[10], -100.0);
  EXPECT_GT(e[40], -5.0);
}

}  // namespace
}  // namespace msd::render
