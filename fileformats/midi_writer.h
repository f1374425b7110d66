#pragma once
// A small Standard MIDI File writer (libsmf) for tests and demo scripts.

#include <cstdint>
#include <string>
#include <vector>

namespace msd::render {

// Collects events and writes them with Save. Track 0 always exists and carries the tempo map; a
// file with one track is type 0, with more it is type 1.
class MidiFileWriter {
 public:
  explicit MidiFileWriter(int pulsesPerQuarter = 480);

  // Adds a track and returns its index (1, 2, ...).
  int AddTrack();
  // A tempo change at pulses (on track 0). Without one, the tempo is 120 bpm.
  void AddTempo(int pulses, double beatsPerMinute);
  // A channel message at a time in pulses.
  void AddEventPulses(int track, int pulses, std::uint8_t status, std::uint8_t data1,
                      std::uint8_t data2 = 0);
  // A channel message at a time in seconds, converted through the tempo map at Save.
  void AddEventSeconds(int track, double seconds, std::uint8_t status, std::uint8_t data1,
                       std::uint8_t data2 = 0);

  // Writes path atomically (fileformats/atomic_file.h). Throws RenderError naming path.
  void Save(const std::string& path) const;

 private:
  struct Pending {
    int track;
    bool inSeconds;
    int pulses;
    double seconds;
    std::uint8_t bytes[3];
  };
  struct Tempo {
    int pulses;
    double beatsPerMinute;
  };
  int pulsesPerQuarter_;
  int tracks_ = 1;
  std::vector<Tempo> tempos_;
  std::vector<Pending> events_;
};

}  // namespace msd::render
