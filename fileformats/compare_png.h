#pragma once
// The picture of a comparison (`msdsynth compare --png`, `msdsynth check --diff-dir`): the
// reference, the candidate and their difference in dB, stacked on one time axis, each titled.
// The two spectrograms share one magma dB scale; the difference (reference - candidate, over
// the metric's active cells, 0 elsewhere) uses a diverging map, red where the reference is
// louder. A multichannel comparison shows the channel with the largest deviation.

#include <string>

#include "fileformats/rgb_image.h"
#include "fileformats/sound_compare.h"

namespace msd::render {

// Throws std::invalid_argument on an empty comparison.
RgbImage RenderComparisonImage(const SoundComparison& comparison);

// RenderComparisonImage, then WritePng: path is written atomically. Throws RenderError.
void WriteComparisonPng(const std::string& path, const SoundComparison& comparison);

}  // namespace msd::render
