#include "fileformats/midi_file.h"

#include <smf.h>

#include <algorithm>
#include <cstdint>
#include <memory>

#include "fileformats/input_file.h"
#include "fileformats/render_error.h"
#include "fileformats/smf_check.h"
#include "fileformats/smf_handle.h"

namespace msd::render {

namespace {

std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::string text, why;
  if (!ReadInputFile(path, kMaxMidiBytes, text, why)) {
    if (why.starts_with("cannot open")) throw RenderError(path, "cannot open MIDI file");
    throw RenderError(path, "MIDI file " + why);
  }
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

}  // namespace

std::vector<TimedMidiEvent> ReadMidiFile(const std::string& path) {
  const std::vector<std::uint8_t> bytes = ReadBytes(path);
  // Our own check first: libsmf accepts some truncated files and only warns on stderr.
  const std::string problem = CheckStandardMidiFile(bytes);
  if (!problem.empty()) throw RenderError(path, problem);

  std::unique_ptr<smf_t, SmfDeleter> smf(
      smf_load_from_memory(bytes.data(), static_cast<int>(bytes.size())));
  if (!smf) throw RenderError(path, "libsmf could not parse the MIDI file");

  std::vector<TimedMidiEvent> events;
  smf_rewind(smf.get());
  // smf_get_next_event merges the tracks in time order; time_seconds follows the tempo map.
  while (smf_event_t* event = smf_get_next_event(smf.get())) {
    if (event->midi_buffer_length < 1) continue;
    const std::uint8_t status = event->midi_buffer[0];
    if (status < 0x80 || status > 0xEF) continue;
    TimedMidiEvent out;
    out.seconds = event->time_seconds;
    out.status = status;
    if (event->midi_buffer_length > 1) out.data1 = event->midi_buffer[1] & 0x7F;
    if (event->midi_buffer_length > 2) out.data2 = event->midi_buffer[2] & 0x7F;
    events.push_back(out);
  }
  std::stable_sort(
      events.begin(), events.end(),
      [](const TimedMidiEvent& a, const TimedMidiEvent& b) { return a.seconds < b.seconds; });
  return events;
}

}  // namespace msd::render
