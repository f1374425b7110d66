#pragma once
// Spectrogram as a PNG picture: the magma colour map over a dB range, time across, frequency up
// (linear or log), with labelled axes ("time (s)", "Hz") and a dB colour bar.

#include <string>

#include "fileformats/rgb_image.h"
#include "fileformats/spectrogram.h"

namespace msd::render {

enum class FrequencyAxis { kLinear, kLog };

enum class ColourScale {
  kMagma,      // dB levels: topDb - rangeDb .. topDb, dark to bright
  kDiverging,  // signed dB differences: -rangeDb .. +rangeDb around 0, blue-white-red
};

struct SpectrogramPngOptions {
  int width = 0;          // plot width in pixels; 0: one column per frame, within [320, 2400]
  int height = 480;       // plot height in pixels
  float topDb = 0.0f;     // the brightest colour, relative to the spectrogram's maximum
  float rangeDb = 90.0f;  // topDb - rangeDb and below are black
  FrequencyAxis axis = FrequencyAxis::kLinear;
  double minHz = 20.0;  // lower edge of a log axis (a linear axis starts at 0 Hz)
  double maxHz = 0.0;   // upper edge; 0: the Nyquist frequency
  ColourScale scale = ColourScale::kMagma;  // kDiverging: a pixel shows its largest |value|
};

// Where the plot (without axes) sits in the picture: columns [x, x + width), rows [y, y + height).
struct PlotRect {
  int x, y, width, height;
};
PlotRect SpectrogramPlotRect(const Spectrogram& spectrogram, const SpectrogramPngOptions& options);

// Each pixel shows the highest dB among the frames and bins it covers (so narrow partials stay
// visible when many bins share a pixel row), or the value interpolated between the two nearest
// bins when it covers none. Throws std::invalid_argument on an empty spectrogram or bad options.
RgbImage RenderSpectrogramImage(const Spectrogram& spectrogram,
                                const SpectrogramPngOptions& options = {});

// RenderSpectrogramImage, then WritePng: path is written atomically. Throws RenderError.
void WriteSpectrogramPng(const std::string& path, const Spectrogram& spectrogram,
                         const SpectrogramPngOptions& options = {});

}  // namespace msd::render
