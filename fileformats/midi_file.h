#pragma once
// Standard MIDI File input (types 0 and 1) through libsmf.

#include <string>
#include <vector>

#include "fileformats/midi_event.h"

namespace msd::render {

// Reads path and returns its channel voice messages (note off/on, poly pressure, CC, program
// change, channel pressure, pitch bend) from all tracks, with times in seconds through the file's
// tempo map, sorted by time (ties keep track order, then file order). Meta and sysex events are
// dropped. A note on with velocity 0 is kept as it is (status 0x9n, data2 0).
// Throws RenderError naming path when the file is missing, truncated or corrupt.
std::vector<TimedMidiEvent> ReadMidiFile(const std::string& path);

}  // namespace msd::render
