// The STFT: framing, scaling to dB, peak position.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/spectrogram.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

int PeakBin(const Spectrogram& s, int frame) {
  const std::span<const float> row = s.db.Row(frame);
  return static_cast<int>(std::max_element(row.begin(), row.end()) - row.begin());
}

TEST(DbMatrix, CellsRowsAndLeftColumns) {
  DbMatrix m(2, 3, -120.0f);
  m(0, 1) = -3.0f;
  m(1, 2) = 6.0f;
  EXPECT_EQ(m.rows(), 2);
  EXPECT_EQ(m.cols(), 3);
  EXPECT_EQ(m.Max(), 6.0f);
  EXPECT_EQ(m.Min(), -120.0f);
  EXPECT_EQ(std::vector<float>(m.Row(1).begin(), m.Row(1).end()),
            (std::vector<float>{-120.0f, -120.0f, 6.0f}));
  const DbMatrix left = m.LeftColumns(2);
  EXPECT_EQ(left.cols(), 2);
  EXPECT_EQ(left(0, 1), -3.0f);
  EXPECT_EQ(left.Max(), -3.0f);  // column 2's 6 dB is cut
  EXPECT_EQ(DbMatrix().Max(), -std::numeric_limits<float>::infinity());
}

TEST(Spectrogram, ShapeAndAxes) {
  const Spectrogram s = ComputeSpectrogram(std::vector<float>(48000, 0.0f), 48000.0);
  EXPECT_EQ(s.frames(), 48000 / 512 + 1);
  EXPECT_EQ(s.bins(), 1025);
  EXPECT_DOUBLE_EQ(s.binHz(), 48000.0 / 2048);
  EXPECT_DOUBLE_EQ(s.FrameSeconds(10), 10 * 512 / 48000.0);
  EXPECT_DOUBLE_EQ(s.BinFrequency(1024), 24000.0);
  // Silence sits at the floor everywhere.
  EXPECT_EQ(s.db.Max(), -120.0f);
  EXPECT_EQ(s.db.Min(), -120.0f);
}

TEST(Spectrogram, OnBinSinePeaksInItsBinAtItsLevel) {
  // 1 kHz at 32 kHz with N = 2048 lies exactly on bin 64 (15.625 Hz per bin).
  const auto sine = test::Sine(1000.0, 0.5, 32000.0, 32000);
  const Spectrogram s = ComputeSpectrogram(sine, 32000.0);
  for (int f = 8; f < s.frames() - 8; f += 7) {
    SCOPED_TRACE(f);
    EXPECT_EQ(PeakBin(s, f), 64);
    EXPECT_NEAR(s.db(f, 64), 20.0 * std::log10(0.5), 0.01);
    // Hann: the neighbours of an on-bin sine are 6 dB down, two bins away it is nulled.
    EXPECT_NEAR(s.db(f, 63), 20.0 * std::log10(0.25), 0.05);
    EXPECT_LT(s.db(f, 66), -80.0f);
  }
}

TEST(Spectrogram, DefaultSettingsPeakAtOneKilohertz) {
  const auto sine = test::Sine(1000.0, 1.0, 48000.0, 48000);
  const Spectrogram s = ComputeSpectrogram(sine, 48000.0);
  const int mid = s.frames() / 2;
  EXPECT_EQ(PeakBin(s, mid), 43);  // 1000 / 23.4375 = 42.67
  // Off-bin by a third of a bin: Hann scalloping loss is under 1.5 dB.
  EXPECT_LE(s.db(mid, 43), 0.0f);
  EXPECT_GT(s.db(mid, 43), -1.5f);
}

TEST(Spectrogram, FramesAreCentredOnTheirTime) {
  // A click at 0.5 s: the loudest frame is the one whose centre is nearest 0.5 s.
  std::vector<float> click(48000, 0.0f);
  click[24000] = 1.0f;
  const Spectrogram s = ComputeSpectrogram(click, 48000.0, {1024, 256});
  int loudest = 0;  // the first frame where bin 100 is loudest
  for (int f = 1; f < s.frames(); ++f)
    if (s.db(f, 100) > s.db(loudest, 100)) loudest = f;
  EXPECT_NEAR(s.FrameSeconds(loudest), 0.5, 0.5 * 256 / 48000.0 + 1e-12);
}

TEST(Spectrogram, ConstantReadsItsLevelAtDc) {
  const Spectrogram s = ComputeSpectrogram(std::vector<float>(8192, 0.25f), 48000.0);
  EXPECT_NEAR(s.db(s.frames() / 2, 0), 20.0 * std::log10(0.25), 0.01);
}

TEST(Spectrogram, BadOptionsAreRefused) {
  const std::vector<float> x(100, 0.0f);
  EXPECT_THROW(ComputeSpectrogram(x, 0.0), std::invalid_argument);
  EXPECT_THROW(ComputeSpectrogram(x, 48000.0, {2047, 512}), std::invalid_argument);
  EXPECT_THROW(ComputeSpectrogram(x, 48000.0, {2048, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace msd::render
