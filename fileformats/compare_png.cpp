#include "fileformats/compare_png.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fileformats/bitmap_font.h"
#include "fileformats/png_io.h"
#include "fileformats/render_error.h"
#include "fileformats/spectrogram_png.h"

namespace msd::render {

namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{0, 0, 0};
constexpr int kPanelHeight = 240;
constexpr int kTitleHeight = kGlyphHeight + 8;

// reference - candidate over the active cells, 0 elsewhere.
Spectrogram Difference(const Spectrogram& a, const Spectrogram& b, float threshold) {
  Spectrogram d = a;
  for (int f = 0; f < a.frames(); ++f)
    for (int k = 0; k < a.bins(); ++k) {
      const float x = a.db(f, k), y = b.db(f, k);
      d.db(f, k) = x < threshold && y < threshold ? 0.0f : x - y;
    }
  return d;
}

void Paste(RgbImage& canvas, const RgbImage& panel, int y0) {
  for (int y = 0; y < panel.height(); ++y)
    for (int x = 0; x < panel.width(); ++x) {
      const std::uint8_t* p = panel.data() + (static_cast<std::size_t>(y) * panel.width() + x) * 3;
      canvas.Set(x, y0 + y, {p[0], p[1], p[2]});
    }
}

}  // namespace

RgbImage RenderComparisonImage(const SoundComparison& c) {
  if (c.reference.empty() || c.reference.size() != c.candidate.size())
    throw std::invalid_argument("nothing to draw: the comparison is empty");
  const int channel = std::max(0, c.metric.largestChannel);
  const Spectrogram& ref = c.reference[channel];
  const Spectrogram& cand = c.candidate[channel];
  float loudest = -1e30f;
  for (std::size_t i = 0; i < c.reference.size(); ++i)
    loudest = std::max({loudest, c.reference[i].db.Max(), c.candidate[i].db.Max()});

  SpectrogramPngOptions levels;
  levels.height = kPanelHeight;
  levels.rangeDb = static_cast<float>(c.tolerance.activeRangeDb) + 30.0f;
  SpectrogramPngOptions refOptions = levels, candOptions = levels;
  refOptions.topDb = loudest - ref.db.Max();  // both on the loudest cell's scale
  candOptions.topDb = loudest - cand.db.Max();
  SpectrogramPngOptions diffOptions = levels;
  diffOptions.scale = ColourScale::kDiverging;
  // The difference scale: at least 3 dB, to the largest deviation rounded up, at most 60 dB.
  diffOptions.rangeDb = static_cast<float>(std::clamp(std::ceil(c.metric.largestDb), 3.0, 60.0));

  const std::string suffix =
      c.channels > 1 ? " (channel " + std::to_string(channel + 1) + ")" : std::string();
  const RgbImage panels[] = {
      RenderSpectrogramImage(ref, refOptions),
      RenderSpectrogramImage(cand, candOptions),
      RenderSpectrogramImage(
          Difference(ref, cand, loudest - static_cast<float>(c.tolerance.activeRangeDb)),
          diffOptions),
  };
  const std::string titles[] = {
      "reference" + suffix,
      "candidate" + suffix,
      "difference: reference - candidate (dB) red: reference louder",
  };
  int width = 0, height = 0;
  for (const RgbImage& p : panels) {
    width = std::max(width, p.width());
    height += kTitleHeight + p.height();
  }
  RgbImage canvas(width, height, kBackground);
  int y = 0;
  for (int i = 0; i < 3; ++i) {
    DrawText(canvas, 4, y + 4, titles[i], kInk);
    y += kTitleHeight;
    Paste(canvas, panels[i], y);
    y += panels[i].height();
  }
  return canvas;
}

void WriteComparisonPng(const std::string& path, const SoundComparison& comparison) {
  RgbImage image(1, 1, kBackground);
  try {
    image = RenderComparisonImage(comparison);
  } catch (const std::invalid_argument& e) {
    throw RenderError(path, e.what());
  }
  WritePng(path, image);
}

}  // namespace msd::render
