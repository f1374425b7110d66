#pragma once
// Spectrogram as CSV text.
//
// Long layout (default): header "time_s,freq_hz,db", then one row per frame per bin, frame-major
// (all bins of frame 0, then frame 1, ...).
// Wide layout: header "time_s,<freq of bin 0>,<freq of bin 1>,...", then one row per frame.
// Times have 6 decimals, frequencies 3, dB values 2; the C locale is never consulted, so the
// bytes are the same everywhere for the same spectrogram.

#include <string>

#include "fileformats/spectrogram.h"

namespace msd::render {

enum class CsvLayout { kLong, kWide };

// Writes path atomically (fileformats/atomic_file.h). Throws RenderError naming path.
void WriteSpectrogramCsv(const std::string& path, const Spectrogram& spectrogram,
                         CsvLayout layout = CsvLayout::kLong);

}  // namespace msd::render
