#include "fileformats/smf_check.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace msd::render {

namespace {

std::uint32_t Be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::uint16_t Be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

// Reads a variable-length quantity (at most 4 bytes, as the SMF spec says) at pos.
std::optional<std::uint32_t> ReadVlq(std::span<const std::uint8_t> track, std::size_t& pos) {
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) {
    if (pos >= track.size()) return std::nullopt;
    const std::uint8_t b = track[pos++];
    value = (value << 7) | (b & 0x7F);
    if ((b & 0x80) == 0) return value;
  }
  return std::nullopt;
}

std::string Hex(std::uint8_t b) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  return std::string("0x") + kDigits[b >> 4] + kDigits[b & 0x0F];
}

int ChannelDataBytes(std::uint8_t status) {
  const int kind = status & 0xF0;
  return (kind == 0xC0 || kind == 0xD0) ? 1 : 2;
}

// The sum of a track's delta times (pulses) and the slowest tempo (microseconds a quarter note)
// of its tempo events, for the music-time bound checked before libsmf sees the file.
struct TrackTime {
  std::uint64_t pulses = 0;
  std::uint32_t slowestTempo = 0;
  std::uint64_t events = 0;
};

std::string CheckTrack(std::span<const std::uint8_t> track, TrackTime& time) {
  std::size_t pos = 0;
  std::uint8_t running = 0;
  bool ended = false;
  while (pos < track.size()) {
    if (ended) return "data after the end-of-track event";
    ++time.events;
    const auto delta = ReadVlq(track, pos);
    if (!delta) return "bad or cut delta time at byte " + std::to_string(pos);
    time.pulses += *delta;
    // libsmf counts pulses in an int (it aborts on an overflow): bound them here.
    if (time.pulses > static_cast<std::uint64_t>(INT32_MAX))
      return "delta times add up to more than " + std::to_string(INT32_MAX) + " pulses";
    if (pos >= track.size()) return "event cut after its delta time";
    std::uint8_t status = track[pos];
    if (status & 0x80) {
      ++pos;
    } else if (running == 0) {
      return "data byte without a status (running status) at byte " + std::to_string(pos);
    } else {
      status = running;
    }
    if (status == 0xFF) {
      if (pos >= track.size()) return "meta event cut before its type";
      const std::uint8_t type = track[pos++];
      const std::size_t at = pos;
      const auto len = ReadVlq(track, pos);
      if (!len || *len > track.size() - pos) return "meta event runs past the end of its track";
      // libsmf reads a meta event's length as one byte (its expected_message_length): a longer
      // one (a long track name, say) is misread and the rest of the track silently dropped.
      if (*len > 127)
        return "meta event " + Hex(type) + " of " + std::to_string(*len) + " bytes at byte " +
               std::to_string(at) + ": more than 127 bytes is not read (libsmf)";
      if (type == 0x51 && *len == 3) {
        const std::uint32_t tempo = (std::uint32_t{track[pos]} << 16) |
                                    (std::uint32_t{track[pos + 1]} << 8) | track[pos + 2];
        time.slowestTempo = std::max(time.slowestTempo, tempo);
      }
      pos += *len;
      if (type == 0x2F) ended = true;
      running = 0;
    } else if (status == 0xF7) {
      // libsmf aborts on an escaped event (smf_load.c asserts a 0xF0 status in
      // expected_sysex_length), so none reaches it.
      return "sysex escape event (0xF7) at byte " + std::to_string(pos - 1) +
             ": not read (libsmf cannot read it)";
    } else if (status == 0xF0) {
      const auto len = ReadVlq(track, pos);
      if (!len || *len > track.size() - pos) return "sysex event runs past the end of its track";
      pos += *len;
      running = 0;
    } else if (status >= 0xF1) {
      return "system message " + Hex(status) + " is not allowed in a MIDI file";
    } else {
      const int n = ChannelDataBytes(status);
      if (track.size() - pos < static_cast<std::size_t>(n)) return "channel message cut short";
      for (int i = 0; i < n; ++i) {
        if (track[pos + i] & 0x80) return "channel message with a status byte as data";
      }
      pos += n;
      running = status;
    }
  }
  return ended ? "" : "track has no end-of-track event";
}

}  // namespace

std::string CheckStandardMidiFile(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 14) return "too short for a MIDI file header";
  if (bytes.size() > kMaxMidiBytes)
    return std::to_string(bytes.size()) + " bytes; a MIDI file has at most 16 MB";
  if (Be32(bytes.data()) != 0x4D546864) return "not a Standard MIDI File (no 'MThd' header)";
  const std::uint32_t headerLen = Be32(bytes.data() + 4);
  if (headerLen < 6 || headerLen > bytes.size() - 8) return "bad MThd header length";
  // The SMF spec lets a header grow, but libsmf refuses one that is not 6 bytes (and leaks its
  // smf_t doing so: parse_mthd_header): refused here first.
  if (headerLen != 6)
    return "MThd header of " + std::to_string(headerLen) + " bytes: only 6-byte headers are read";
  const int format = Be16(bytes.data() + 8);
  const int tracks = Be16(bytes.data() + 10);
  const int division = Be16(bytes.data() + 12);
  if (format > 1) return "MIDI file type " + std::to_string(format) + " (only 0 and 1 are read)";
  if (tracks == 0) return "no tracks";
  if (format == 0 && tracks != 1) return "type 0 file with " + std::to_string(tracks) + " tracks";
  if (division & 0x8000) return "SMPTE time division is not supported";
  if (division == 0) return "zero pulses per quarter note";

  std::size_t pos = 8 + headerLen;
  int found = 0;
  std::vector<TrackTime> times;
  while (found < tracks) {
    if (bytes.size() - pos < 8) {
      return "truncated: " + std::to_string(found) + " of " + std::to_string(tracks) +
             " tracks present";
    }
    const std::uint32_t id = Be32(bytes.data() + pos);
    const std::uint32_t len = Be32(bytes.data() + pos + 4);
    pos += 8;
    if (len > bytes.size() - pos) {
      return "truncated chunk at byte " + std::to_string(pos - 8) + " (needs " +
             std::to_string(len) + " bytes, has " + std::to_string(bytes.size() - pos) + ")";
    }
    if (id == 0x4D54726B) {  // 'MTrk'; other chunk types are skipped, as the spec asks
      ++found;
      TrackTime time;
      const std::string problem = CheckTrack(bytes.subspan(pos, len), time);
      if (!problem.empty()) return "track " + std::to_string(found) + ": " + problem;
      times.push_back(time);
    }
    pos += len;
  }
  // libsmf merges the tracks by scanning every track for each event it returns: bound the
  // merge's steps (65,535 one-event tracks took 171 s).
  std::uint64_t events = 0;
  for (const TrackTime& t : times) events += t.events;
  const std::uint64_t steps = events * times.size();
  if (steps > kMaxMidiMergeSteps)
    return "MThd tracks: " + std::to_string(times.size()) + " tracks of " + std::to_string(events) +
           " events in all need " + std::to_string(steps) + " merge steps; at most " +
           std::to_string(kMaxMidiMergeSteps) + " (tracks x events): merge the tracks into fewer";
  // Music time, bounded above by the slowest tempo anywhere in the file (120 bpm without one).
  std::uint32_t slowest = 500000;
  for (const TrackTime& t : times) slowest = std::max(slowest, t.slowestTempo);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double seconds = static_cast<double>(times[i].pulses) / division * slowest * 1e-6;
    if (seconds > kMaxMidiSeconds)
      return "track " + std::to_string(i + 1) + ": " + std::to_string(times[i].pulses) +
             " pulses of delta time may last " + std::to_string(static_cast<long long>(seconds)) +
             " s; at most 24 h (" + std::to_string(static_cast<long long>(kMaxMidiSeconds)) + " s)";
  }
  return "";
}

}  // namespace msd::render
