// Inputs are regular files, opened without blocking, with a size limit per kind
// (docs/reliability.md, "Inputs"): the file formats' copy of engine/input_file.h (the base
// layers include nothing of each other, tests/lint/layers.py), for meshes, MIDI files, WAV
// files and goldens.
#pragma once

#include <cstdint>
#include <string>

namespace msd::render {

inline constexpr std::uint64_t kMaxWavFileBytes = std::uint64_t{1} << 30;  // goldens, compare
// A WAV, FLAC or golden read whole: at most 2^27 samples (512 MB of floats; 23 minutes of
// stereo at 48 kHz). A 50-minute golden took 1.3 GB.
inline constexpr long long kMaxWavSamples = 1LL << 27;
inline constexpr std::uint64_t kMaxPngFileBytes = std::uint64_t{256} << 20;  // compare's PNGs

// As msd::OpenInputFile: the open descriptor, or -1 with `why` ("is a FIFO, not a regular
// file", "is N bytes; at most M (K MB)", "cannot open (...)").
int OpenInputFile(const std::string& path, std::uint64_t maxBytes, std::string& why);
bool ReadInputFile(const std::string& path, std::uint64_t maxBytes, std::string& text,
                   std::string& why);

}  // namespace msd::render
