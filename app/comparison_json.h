// The JSON of `msdsynth compare --json`: every figure of the result line, with the maxima per
// second and per octave band (docs/regression.md lists the fields).
#pragma once

#include <string>

#include "fileformats/sound_compare.h"

namespace msd::app {

std::string ComparisonJson(const render::SoundComparison& comparison,
                           const render::SoundCompareOptions& options);

// Writes ComparisonJson to path, whole or not at all. Throws std::runtime_error naming path.
void WriteComparisonJson(const std::string& path, const render::SoundComparison& comparison,
                         const render::SoundCompareOptions& options);

}  // namespace msd::app
