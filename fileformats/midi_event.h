#pragma once
// A MIDI channel message at a time in seconds: the plain struct that MIDI files turn into.

#include <cstdint>

namespace msd::render {

struct TimedMidiEvent {
  double seconds = 0.0;     // from the start of the file, through its tempo map
  std::uint8_t status = 0;  // 0x80..0xEF: the kind in the high nibble, the channel in the low
  std::uint8_t data1 = 0;
  std::uint8_t data2 = 0;  // 0 for the one-data-byte messages (program change, channel pressure)

  int channel() const { return status & 0x0F; }
  int kind() const { return status & 0xF0; }
};

}  // namespace msd::render
