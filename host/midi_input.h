// MIDI input through RtMidi (ALSA sequencer or JACK): a virtual input port that other programs
// connect to, plus connections to all existing ports or to the ones whose name contains a
// given text. Each RtMidi input runs its own thread and is the single producer of one of the
// engine's MIDI queues; its callback copies channel messages as plain structs.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "host/host_midi.h"
#include "host/spsc_queue.h"

class RtMidiIn;

namespace msd::host {

class AudioEngine;

struct MidiInputOptions {
  std::string api = "alsa";             // alsa | jack
  std::string select = "all";           // "all", "none" (virtual port only) or part of a name
  std::string clientName = "msdsynth";  // ALSA client / JACK client name
  std::string virtualPortName = "midi_in";
};

// Control thread: the input ports the API offers now. Throws HostError.
std::vector<std::string> ListMidiInputs(const std::string& api);
// The MIDI APIs this RtMidi was built with ("alsa", "jack").
std::vector<std::string> CompiledMidiApis();

class MidiInputs {
 public:
  // Control thread, before the audio stream starts (it adds sources to the engine). Throws
  // HostError, e.g. "no MIDI input port matches 'Oxygen' on alsa (ports: ...)".
  MidiInputs(const MidiInputOptions& options, AudioEngine& engine);
  ~MidiInputs();  // control thread: closes every port (no callback runs after it returns)
  MidiInputs(const MidiInputs&) = delete;
  MidiInputs& operator=(const MidiInputs&) = delete;

  // Control thread: one line per port, e.g. "virtual port msdsynth:midi_in".
  const std::vector<std::string>& Describe() const { return described_; }
  // Any thread: system messages (clock, sysex...) skipped, and RtMidi errors reported.
  std::uint64_t Ignored() const;
  std::uint64_t Errors() const;

 private:
  struct Port {
    std::unique_ptr<RtMidiIn> in;
    SpscQueue<HostMidiEvent>* queue = nullptr;
    std::atomic<std::uint64_t> ignored{0};
    std::atomic<std::uint64_t> errors{0};
  };
  static void OnMessage(double deltaSeconds, std::vector<unsigned char>* message, void* user);
  static void OnError(int type, const std::string& text, void* user);
  Port& Open(const MidiInputOptions& options, AudioEngine& engine);

  std::vector<std::unique_ptr<Port>> ports_;
  std::vector<std::string> described_;
};

}  // namespace msd::host
