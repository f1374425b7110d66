// Spectrogram output: the PNG picture (log axis, labels, determinism) and the CSV layouts.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/axis_ticks.h"
#include "fileformats/bitmap_font.h"
#include "fileformats/colormap.h"
#include "fileformats/png_io.h"
#include "fileformats/render_error.h"
#include "fileformats/spectrogram.h"
#include "fileformats/spectrogram_csv.h"
#include "fileformats/spectrogram_png.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

using test::ScratchDir;

Spectrogram OneKilohertz() {
  return ComputeSpectrogram(test::Sine(1000.0, 0.5, 32000.0, 16000), 32000.0);
}

int Brightness(const RgbImage& image, int x, int y) {
  const unsigned char* p = image.data() + (static_cast<std::size_t>(y) * image.width() + x) * 3;
  return p[0] + p[1] + p[2];
}

TEST(SpectrogramPng, LogAxisPictureDecodesAndShowsTheSineAtItsRow) {
  ScratchDir dir;
  const Spectrogram s = OneKilohertz();
  SpectrogramPngOptions options;
  options.axis = FrequencyAxis::kLog;
  options.width = 400;
  options.height = 300;
  const std::string path = dir.Path("log.png");
  WriteSpectrogramPng(path, s, options);

  const RgbImage back = ReadPng(path);
  const RgbImage drawn = RenderSpectrogramImage(s, options);
  const PlotRect plot = SpectrogramPlotRect(s, options);
  EXPECT_EQ(back.width(), drawn.width());
  EXPECT_EQ(back.height(), drawn.height());
  EXPECT_GT(back.width(), plot.x + plot.width);    // room for the colour bar
  EXPECT_GT(back.height(), plot.y + plot.height);  // room for the time axis
  ASSERT_EQ(
      std::vector<unsigned char>(back.data(), back.data() + back.width() * back.height() * 3),
      std::vector<unsigned char>(drawn.data(), drawn.data() + drawn.width() * drawn.height() * 3));

  // On a log axis from 20 Hz to 16 kHz, 1 kHz sits log(1000/20)/log(16000/20) up the plot.
  const double up = std::log(1000.0 / 20.0) / std::log(16000.0 / 20.0);
  const int row = plot.y + plot.height - 1 - static_cast<int>(up * plot.height);
  const int x = plot.x + plot.width / 2;
  EXPECT_GT(Brightness(back, x, row), 600);  // the top of the colour map is pale yellow
  // Half an octave away the sine is far below the 90 dB range: black.
  const int away =
      plot.y + plot.height - 1 -
      static_cast<int>(std::log(1414.0 / 20.0) / std::log(16000.0 / 20.0) * plot.height);
  EXPECT_LT(Brightness(back, x, away), 20);
  // A linear axis puts 1 kHz at 1/16 of the height instead.
  options.axis = FrequencyAxis::kLinear;
  const RgbImage linear = RenderSpectrogramImage(s, options);
  EXPECT_LT(Brightness(linear, x, row), 20);
  EXPECT_GT(Brightness(linear, x, plot.y + plot.height - 1 - plot.height / 16), 600);
}

TEST(SpectrogramPng, AxesAreLabelled) {
  const Spectrogram s = OneKilohertz();
  SpectrogramPngOptions options;
  options.width = 400;
  options.height = 300;
  const RgbImage image = RenderSpectrogramImage(s, options);
  const PlotRect plot = SpectrogramPlotRect(s, options);
  // Ink (black pixels) in the left margin (frequency labels) and under the plot (time labels).
  auto inkIn = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) n += Brightness(image, x, y) == 0;
    }
    return n;
  };
  EXPECT_GT(inkIn(0, plot.y + 2, plot.x - 6, plot.y + plot.height), 50);
  EXPECT_GT(inkIn(plot.x, plot.y + plot.height + 6, plot.x + plot.width, image.height()), 50);
}

TEST(SpectrogramPng, SameSpectrogramGivesIdenticalBytes) {
  ScratchDir dir;
  const Spectrogram s = OneKilohertz();
  WriteSpectrogramPng(dir.Path("a.png"), s);
  WriteSpectrogramPng(dir.Path("b.png"), s);
  EXPECT_EQ(test::ReadBytes(dir.Path("a.png")), test::ReadBytes(dir.Path("b.png")));
}

TEST(SpectrogramPng, BadLogRangeIsAnErrorNamingTheFile) {
  ScratchDir dir;
  SpectrogramPngOptions options;
  options.axis = FrequencyAxis::kLog;
  options.minHz = 0.0;
  const std::string path = dir.Path("x.png");
  try {
    WriteSpectrogramPng(path, OneKilohertz(), options);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(SpectrogramCsv, LongLayout) {
  ScratchDir dir;
  const Spectrogram s = OneKilohertz();
  WriteSpectrogramCsv(dir.Path("s.csv"), s);
  std::ifstream in(dir.Path("s.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,freq_hz,db");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(s.frames()) * s.bins());
  // Frame-major: frame 10, bin 64 (1 kHz) is row 10 * bins + 64, at -6.02 dB.
  EXPECT_EQ(rows[10 * s.bins() + 64], "0.160000,1000.000,-6.02");
  // Hann nulls every other bin of an on-bin sine: down to the floor.
  EXPECT_EQ(rows[10 * s.bins() + 1], "0.160000,15.625,-120.00");
  EXPECT_EQ(rows[0].rfind("0.000000,0.000,", 0), 0u);
}

TEST(SpectrogramCsv, WideLayout) {
  ScratchDir dir;
  const Spectrogram s = OneKilohertz();
  WriteSpectrogramCsv(dir.Path("w.csv"), s, CsvLayout::kWide);
  std::ifstream in(dir.Path("w.csv"));
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time_s,0.000,15.625,31.250,", 0), 0u);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), s.bins());
  int rows = 0;
  while (std::getline(in, row)) {
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), s.bins());
    ++rows;
  }
  EXPECT_EQ(rows, s.frames());
}

TEST(AxisTicks, LogFrequencyTicksAreOneTwoFive) {
  std::vector<std::string> labels;
  for (const Tick& t : LogFrequencyTicks(20.0, 24000.0)) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"20", "50", "100", "200", "500", "1k", "2k", "5k",
                                              "10k", "20k"}));
}

TEST(AxisTicks, LinearTicksUseNiceSteps) {
  EXPECT_DOUBLE_EQ(NiceStep(10.0, 4), 5.0);
  EXPECT_DOUBLE_EQ(NiceStep(1.0, 8), 0.2);
  std::vector<std::string> labels;
  for (const Tick& t : LinearTicks(0.0, 1.1, 5)) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"0.0", "0.5", "1.0"}));
  EXPECT_EQ(FrequencyLabel(1500.0), "1.5k");
  EXPECT_EQ(FrequencyLabel(12000.0), "12k");
}

TEST(BitmapFont, HasEveryCharacterTheAxesUse) {
  for (char c : std::string("0123456789.-() time(s)Hzk dB")) {
    EXPECT_NE(FindGlyph(c), nullptr) << c;
  }
  EXPECT_EQ(FindGlyph('Q'), nullptr);
  // Digits differ from one another (a copy-paste slip in the table would not).
  for (char a = '0'; a <= '9'; ++a) {
    for (char b = a + 1; b <= '9'; ++b) EXPECT_NE(*FindGlyph(a), *FindGlyph(b)) << a << b;
  }
  EXPECT_EQ(TextWidth("Hz"), 11);
}

TEST(Colormap, DarkToBrightAndMonotone) {
  int last = -1;
  for (int i = 0; i <= 100; ++i) {
    const Rgb c = MagmaColour(i / 100.0f);
    const int luminance = 2 * c.r + 5 * c.g + c.b;  // rough perceived lightness
    EXPECT_GE(luminance, last) << i;
    last = luminance;
  }
  EXPECT_EQ(MagmaColour(-1.0f).r, 0);
  EXPECT_EQ(MagmaColour(2.0f).b, 191);
}

}  // namespace
}  // namespace msd::render
