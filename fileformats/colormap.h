#pragma once
// A perceptual dark-to-bright colour map for dB values.

#include "fileformats/rgb_image.h"

namespace msd::render {

// t in [0, 1] (clamped) to a colour: piecewise linear through nine anchors sampled from
// matplotlib's 'magma' (black, purple, red, orange, pale yellow), rounded to the nearest integer.
Rgb MagmaColour(float t);

// t in [-1, 1] (clamped) to a diverging colour for signed dB differences: dark blue at -1,
// white at 0, dark red at +1 (anchors of ColorBrewer's RdBu, reversed).
Rgb DivergingColour(float t);

}  // namespace msd::render
