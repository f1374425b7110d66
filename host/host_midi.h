// A MIDI channel message as it crosses from a MIDI input thread to the audio thread: a small
// plain struct stamped with the steady clock when it arrived.
#pragma once

#include <chrono>
#include <cstdint>

namespace msd::host {

struct HostMidiEvent {
  std::int64_t arrivalNs = 0;  // steady_clock time when the input thread received it
  std::uint8_t status = 0, data1 = 0, data2 = 0;
};

// Any thread: the clock that stamps MIDI and the callback (steady_clock, no syscall on Linux).
inline std::int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Length of a channel message with this status byte (1..3), or 0 for system messages, which
// the instrument does not use.
inline int ChannelMessageLength(std::uint8_t status) {
  switch (status & 0xF0) {
    case 0x80:
    case 0x90:
    case 0xA0:
    case 0xB0:
    case 0xE0:
      return 3;
    case 0xC0:
    case 0xD0:
      return 2;
    default:
      return 0;
  }
}

}  // namespace msd::host
