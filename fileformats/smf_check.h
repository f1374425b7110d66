#pragma once
// Structural check of a Standard MIDI File before libsmf sees it, so that a truncated or corrupt
// file is refused with one clear line instead of libsmf's warnings or a crash.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace msd::render {

// Limits of a MIDI file (docs/scenes.md): its size, and the music time of a track (the total
// of its delta times at the file's slowest tempo), checked before libsmf sees the file.
inline constexpr std::size_t kMaxMidiBytes = std::size_t{16} << 20;
inline constexpr double kMaxMidiSeconds = 24.0 * 3600.0;
// libsmf's merge of the tracks scans every track for each event: tracks x events is bounded.
inline constexpr std::uint64_t kMaxMidiMergeSteps = std::uint64_t{1} << 24;  // 16,777,216

// Checks the MThd header (format 0 or 1, metrical time division), that every chunk fits in the
// file, that there are as many MTrk chunks as announced, and that each track's events parse
// (delta times, running status, meta and sysex lengths) and stay inside their chunk.
// Refuses a file over kMaxMidiBytes, a track over kMaxMidiSeconds or 2^31 pulses, and one of
// more than kMaxMidiMergeSteps tracks x events.
// Returns "" when the file is sound, else what is wrong (without the file name).
std::string CheckStandardMidiFile(std::span<const std::uint8_t> bytes);

}  // namespace msd::render
