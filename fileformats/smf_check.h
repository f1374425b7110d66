#pragma once
// Structural check of a Standard MIDI File before libsmf sees it, so that a truncated or corrupt
// file is refused with one clear line instead of libsmf's warnings or a crash.

#include <cstdint>
#include <span>
#include <string>

namespace msd::render {

// Checks the MThd header (format 0 or 1, metrical time division), that every chunk fits in the
// file, that there are as many MTrk chunks as announced, and that each track's events parse
// (delta times, running status, meta and sysex lengths) and stay inside their chunk.
// Returns "" when the file is sound, else what is wrong (without the file name).
std::string CheckStandardMidiFile(std::span<const std::uint8_t> bytes);

}  // namespace msd::render
