#include "fileformats/spectrogram_png.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fileformats/axis_ticks.h"
#include "fileformats/bitmap_font.h"
#include "fileformats/colormap.h"
#include "fileformats/png_io.h"
#include "fileformats/render_error.h"

namespace msd::render {

namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{0, 0, 0};
constexpr int kTickLength = 4;
constexpr int kPad = 4;
constexpr int kBarWidth = 12;

// Margins around the plot: frequency labels on the left, time labels and title below, the
// colour bar and its labels on the right, the "Hz" and "dB" titles above.
constexpr int kLeft = kPad + 5 * kGlyphAdvance + kTickLength + kPad;
constexpr int kTop = kPad + kGlyphHeight + kPad + kGlyphHeight / 2;
constexpr int kBottom = kTickLength + kPad + kGlyphHeight + 2 * kPad + kGlyphHeight + kPad;
constexpr int kRight = 2 * kPad + kBarWidth + kTickLength + kPad + 4 * kGlyphAdvance + kPad;

// The span of bins [first, last] a pixel row covers; first > last when it covers none, and then
// `at` is the fractional bin of the row's centre.
struct RowBins {
  int first, last;
  double at;
};

std::vector<RowBins> MapRows(const Spectrogram& s, const SpectrogramPngOptions& o, double maxHz,
                             int height) {
  std::vector<RowBins> rows(height);
  auto hzAt = [&](double fromBottom) {  // fromBottom in [0, 1]
    if (o.axis == FrequencyAxis::kLog) return o.minHz * std::pow(maxHz / o.minHz, fromBottom);
    return maxHz * fromBottom;
  };
  for (int y = 0; y < height; ++y) {
    const double lo = hzAt(static_cast<double>(height - 1 - y) / height) / s.binHz();
    const double hi = hzAt(static_cast<double>(height - y) / height) / s.binHz();
    RowBins& r = rows[y];
    r.first = static_cast<int>(std::ceil(lo));
    r.last = std::min(static_cast<int>(std::ceil(hi)) - 1, s.bins() - 1);
    r.at = std::min(hzAt((height - 0.5 - y) / height) / s.binHz(), s.bins() - 1.0);
  }
  return rows;
}

// The highest value, or with `magnitude` the value farthest from 0.
float PixelDb(const Spectrogram& s, int frameBegin, int frameEnd, const RowBins& r,
              bool magnitude) {
  float best = magnitude ? 0.0f : -1e30f;
  auto take = [&](float v) {
    if (magnitude ? std::fabs(v) > std::fabs(best) : v > best) best = v;
  };
  for (int f = frameBegin; f < frameEnd; ++f) {
    if (r.first <= r.last) {
      for (int b = r.first; b <= r.last; ++b) take(s.db(f, b));
    } else {
      const int b0 = std::min(static_cast<int>(r.at), s.bins() - 2);
      const float u = static_cast<float>(r.at - b0);
      take(s.db(f, b0) + (s.db(f, b0 + 1) - s.db(f, b0)) * u);
    }
  }
  return best;
}

// The colour of a value: magma over [top - range, top], or diverging over [-range, range].
Rgb ColourOf(float db, float top, float range, ColourScale scale) {
  if (scale == ColourScale::kDiverging) return DivergingColour(db / range);
  return MagmaColour((db - (top - range)) / range);
}

void DrawColourBar(RgbImage& image, int x0, int y0, int height, float top, float range,
                   ColourScale scale) {
  const float span = scale == ColourScale::kDiverging ? 2.0f * range : range;
  for (int y = 0; y < height; ++y) {
    const float u = (y + 0.5f) / height;
    image.FillRect(x0, y0 + y, kBarWidth, 1,
                   scale == ColourScale::kDiverging ? DivergingColour(1.0f - 2.0f * u)
                                                    : MagmaColour(1.0f - u));
  }
  range = span;
  DrawText(image, x0 + kBarWidth / 2 - TextWidth("dB") / 2, kPad, "dB", kInk);
  for (const Tick& t : LinearTicks(top - range, top, std::max(2, height / 40))) {
    const int y = y0 + static_cast<int>(std::lround((top - t.value) / range * (height - 1)));
    image.FillRect(x0 + kBarWidth, y, kTickLength, 1, kInk);
    DrawText(image, x0 + kBarWidth + kTickLength + 2, y - kGlyphHeight / 2, t.label, kInk);
  }
}

}  // namespace

PlotRect SpectrogramPlotRect(const Spectrogram& s, const SpectrogramPngOptions& o) {
  return {kLeft, kTop, o.width > 0 ? o.width : std::clamp(s.frames(), 320, 2400), o.height};
}

RgbImage RenderSpectrogramImage(const Spectrogram& s, const SpectrogramPngOptions& o) {
  if (s.frames() == 0 || s.bins() < 2) throw std::invalid_argument("spectrogram is empty");
  const double nyquist = s.BinFrequency(s.bins() - 1);
  const double maxHz = o.maxHz > 0.0 ? std::min(o.maxHz, nyquist) : nyquist;
  if (o.axis == FrequencyAxis::kLog && !(o.minHz > 0.0 && o.minHz < maxHz)) {
    throw std::invalid_argument("log frequency axis needs 0 < minHz < maxHz");
  }
  if (!(o.rangeDb > 0.0f) || o.height < 16 || o.width < 0) {
    throw std::invalid_argument("spectrogram picture: bad size or dB range");
  }
  const PlotRect plot = SpectrogramPlotRect(s, o);
  const int plotW = plot.width;
  const int plotH = plot.height;
  RgbImage image(kLeft + plotW + kRight, kTop + plotH + kBottom, kBackground);

  const bool diverging = o.scale == ColourScale::kDiverging;
  const float top = diverging ? o.rangeDb : s.db.Max() + o.topDb;
  const std::vector<RowBins> rows = MapRows(s, o, maxHz, plotH);
  for (int x = 0; x < plotW; ++x) {
    const int f0 = static_cast<int>(static_cast<long long>(x) * s.frames() / plotW);
    const int f1 = std::max(f0 + 1, static_cast<int>((x + 1LL) * s.frames() / plotW));
    for (int y = 0; y < plotH; ++y) {
      const float db = PixelDb(s, f0, f1, rows[y], diverging);
      image.Set(kLeft + x, kTop + y, ColourOf(db, top, o.rangeDb, o.scale));
    }
  }

  // Frame around the plot.
  image.FillRect(kLeft - 1, kTop - 1, plotW + 2, 1, kInk);
  image.FillRect(kLeft - 1, kTop + plotH, plotW + 2, 1, kInk);
  image.FillRect(kLeft - 1, kTop - 1, 1, plotH + 2, kInk);
  image.FillRect(kLeft + plotW, kTop - 1, 1, plotH + 2, kInk);

  // Time axis: frame k is drawn in the columns of [k, k+1), so time t sits at t/duration*plotW.
  const double duration = s.frames() * static_cast<double>(s.hop) / s.sampleRate;
  const int labelY = kTop + plotH + kTickLength + kPad;
  for (const Tick& t : LinearTicks(0.0, duration, std::max(2, plotW / 70))) {
    const int x = kLeft + static_cast<int>(std::lround(t.value / duration * plotW));
    if (x > kLeft + plotW) continue;
    image.FillRect(x, kTop + plotH, 1, kTickLength, kInk);
    DrawText(image, x - TextWidth(t.label) / 2, labelY, t.label, kInk);
  }
  const std::string timeTitle = "time (s)";
  DrawText(image, kLeft + plotW / 2 - TextWidth(timeTitle) / 2, labelY + kGlyphHeight + 2 * kPad,
           timeTitle, kInk);

  // Frequency axis.
  const std::vector<Tick> freqTicks = o.axis == FrequencyAxis::kLog
                                          ? LogFrequencyTicks(o.minHz, maxHz)
                                          : LinearFrequencyTicks(0.0, maxHz, plotH / 40);
  for (const Tick& t : freqTicks) {
    const double fromBottom = o.axis == FrequencyAxis::kLog
                                  ? std::log(t.value / o.minHz) / std::log(maxHz / o.minHz)
                                  : t.value / maxHz;
    const int y = kTop + plotH - static_cast<int>(std::lround(fromBottom * plotH));
    image.FillRect(kLeft - 1 - kTickLength, y, kTickLength, 1, kInk);
    DrawText(image, kLeft - 1 - kTickLength - kPad - TextWidth(t.label), y - kGlyphHeight / 2,
             t.label, kInk);
  }
  DrawText(image, kLeft - 1 - kTickLength - kPad - TextWidth("Hz"), kPad, "Hz", kInk);

  DrawColourBar(image, kLeft + plotW + 2 * kPad, kTop, plotH, top, o.rangeDb, o.scale);
  return image;
}

void WriteSpectrogramPng(const std::string& path, const Spectrogram& spectrogram,
                         const SpectrogramPngOptions& options) {
  RgbImage image(1, 1, kBackground);
  try {
    image = RenderSpectrogramImage(spectrogram, options);
  } catch (const std::invalid_argument& e) {
    throw RenderError(path, e.what());
  }
  WritePng(path, image);
}

}  // namespace msd::render
