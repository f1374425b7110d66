// libFuzzer harness: the MIDI file reader (the structure check, then libsmf), its events played
// into the sine preset for a few hundred samples.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fileformats/midi_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  const std::string path =
      fuzz::WriteScratch("in.mid", std::string(reinterpret_cast<const char*>(data), size));
  std::vector<render::TimedMidiEvent> events;
  try {
    events = render::ReadMidiFile(path);
  } catch (const std::exception&) {
    return 0;
  }
  double last = 0;
  for (const auto& e : events) {
    if (!(e.seconds >= last) || !std::isfinite(e.seconds)) fuzz::Bug("MIDI events out of order");
    last = e.seconds;
  }
  static const SceneDef sine = LoadSceneFile(fuzz::SinePreset());
  std::vector<MidiMessage> midi;
  for (std::size_t i = 0; i < events.size() && i < 256; ++i)
    midi.push_back({0, events[i].status, events[i].data1, events[i].data2});
  fuzz::RunScene(sine, 256, midi);
  return 0;
}
