// `msdsynth devices`: the audio output devices of each audio API and the MIDI input ports of
// each MIDI API, with the numbers and names that `play --device` and `--midi-in` take.
#include <cstdio>
#include <string>

#include "app/commands.h"
#include "host/audio_stream.h"
#include "host/midi_input.h"

namespace msd::app {

namespace {

int Devices() {
  for (const std::string& api : host::CompiledAudioApis()) {
    std::printf("audio %s:\n", api.c_str());
    try {
      const auto devices = host::ListAudioDevices(api);
      if (devices.empty())
        std::printf("  (none%s)\n", api == "jack" ? ": is the JACK server running?" : "");
      for (const auto& d : devices) {
        std::printf("  %d: %s  (out %d, in %d%s)\n", d.index, d.name.c_str(), d.outputChannels,
                    d.inputChannels, d.isDefaultOutput ? ", default output" : "");
      }
    } catch (const std::exception& e) {
      std::printf("  (unavailable: %s)\n", e.what());
    }
  }
  for (const std::string& api : host::CompiledMidiApis()) {
    std::printf("midi-in %s:\n", api.c_str());
    try {
      const auto ports = host::ListMidiInputs(api);
      if (ports.empty()) std::printf("  (none)\n");
      for (std::size_t i = 0; i < ports.size(); ++i)
        std::printf("  %zu: %s\n", i, ports[i].c_str());
    } catch (const std::exception& e) {
      std::printf("  (unavailable: %s)\n", e.what());
    }
  }
  return 0;
}

}  // namespace

Runner AddDevicesCommand(CLI::App& app) {
  app.add_subcommand("devices", "List audio devices and MIDI input ports");
  return [] { return Devices(); };
}

}  // namespace msd::app
