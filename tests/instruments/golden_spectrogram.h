// Golden spectrograms: compact binary files in tests/golden/ (format in tests/golden/README.md),
// written from the real renderer with MSD_GOLDEN=1 and compared with CompareSpectrograms.
#pragma once

#include <string>

#include "render/spectrogram.h"

namespace msd::test {

// True when MSD_GOLDEN=1: the tests write fresh goldens for review instead of comparing.
bool RegenerateGoldens();
// MSD_SOURCE_DIR/tests/golden/NAME.
std::string GoldenPath(const std::string& name);

// The bins at or below maxHz only (goldens keep the band the instrument plays in).
render::Spectrogram KeepBelow(const render::Spectrogram& s, double maxHz);

// dB values are stored as int16 hundredths of a dB: within 0.005 dB of the spectrogram.
void WriteGolden(const std::string& path, const render::Spectrogram& s);
// Throws std::runtime_error naming path when it is missing, truncated or not a golden.
render::Spectrogram ReadGolden(const std::string& path);

}  // namespace msd::test
