#include "fileformats/midi_writer.h"

#include <smf.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "fileformats/atomic_file.h"
#include "fileformats/render_error.h"
#include "fileformats/smf_handle.h"

namespace msd::render {

namespace {

int MessageLength(std::uint8_t status) {
  const int kind = status & 0xF0;
  return (kind == 0xC0 || kind == 0xD0) ? 2 : 3;
}

}  // namespace

MidiFileWriter::MidiFileWriter(int pulsesPerQuarter) : pulsesPerQuarter_(pulsesPerQuarter) {}

int MidiFileWriter::AddTrack() {
  return tracks_++;
}

void MidiFileWriter::AddTempo(int pulses, double beatsPerMinute) {
  tempos_.push_back({pulses, beatsPerMinute});
}

void MidiFileWriter::AddEventPulses(int track, int pulses, std::uint8_t status, std::uint8_t data1,
                                    std::uint8_t data2) {
  events_.push_back({track, false, pulses, 0.0, {status, data1, data2}});
}

void MidiFileWriter::AddEventSeconds(int track, double seconds, std::uint8_t status,
                                     std::uint8_t data1, std::uint8_t data2) {
  events_.push_back({track, true, 0, seconds, {status, data1, data2}});
}

void MidiFileWriter::Save(const std::string& path) const {
  if (pulsesPerQuarter_ <= 0 || pulsesPerQuarter_ > 0x7FFF) {
    throw RenderError(path, "pulses per quarter note out of range");
  }
  std::unique_ptr<smf_t, SmfDeleter> smf(smf_new());
  if (!smf || smf_set_ppqn(smf.get(), pulsesPerQuarter_) != 0) {
    throw RenderError(path, "libsmf could not create a MIDI file");
  }
  std::vector<smf_track_t*> tracks;
  for (int t = 0; t < tracks_; ++t) {
    smf_track_t* track = smf_track_new();
    if (track == nullptr) throw RenderError(path, "libsmf could not create a track");
    smf_add_track(smf.get(), track);  // owned by smf from here on
    tracks.push_back(track);
  }

  // Tempo map first, in time order, so that the events given in seconds convert through it.
  std::vector<Tempo> tempos = tempos_;
  std::stable_sort(tempos.begin(), tempos.end(),
                   [](const Tempo& a, const Tempo& b) { return a.pulses < b.pulses; });
  for (const Tempo& tempo : tempos) {
    if (!(tempo.beatsPerMinute > 0.0) || tempo.pulses < 0) {
      throw RenderError(path, "invalid tempo change");
    }
    const long micros = std::lround(60e6 / tempo.beatsPerMinute);
    if (micros <= 0 || micros > 0xFFFFFF) throw RenderError(path, "tempo out of range");
    std::uint8_t meta[6] = {0xFF,
                            0x51,
                            0x03,
                            static_cast<std::uint8_t>(micros >> 16),
                            static_cast<std::uint8_t>(micros >> 8),
                            static_cast<std::uint8_t>(micros)};
    smf_event_t* event = smf_event_new_from_pointer(meta, 6);
    if (event == nullptr) throw RenderError(path, "libsmf refused a tempo event");
    smf_track_add_event_pulses(tracks[0], event, tempo.pulses);
  }

  // libsmf appends to a track, so each track's events go in by time.
  std::vector<Pending> events = events_;
  std::vector<std::pair<double, int>> order;  // (pulses, index) per event
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Pending& e = events[i];
    if (e.track < 0 || e.track >= tracks_) throw RenderError(path, "event on an unknown track");
    if (e.inSeconds ? !(e.seconds >= 0.0) : e.pulses < 0) {
      throw RenderError(path, "event at a negative time");
    }
    if (e.bytes[0] < 0x80 || e.bytes[0] > 0xEF || e.bytes[1] > 0x7F || e.bytes[2] > 0x7F) {
      throw RenderError(path, "not a channel message");
    }
  }
  // Seconds to pulses through the tempo map: walk the tempo segments (default 120 bpm).
  auto toPulses = [&](double seconds) {
    double t = 0.0;
    int p = 0;
    double bpm = 120.0;
    for (const Tempo& tempo : tempos) {
      const double segment = (tempo.pulses - p) * 60.0 / (bpm * pulsesPerQuarter_);
      if (t + segment > seconds) break;
      t += segment;
      p = tempo.pulses;
      bpm = tempo.beatsPerMinute;
    }
    return p + (seconds - t) * bpm * pulsesPerQuarter_ / 60.0;
  };
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Pending& e = events[i];
    order.emplace_back(e.inSeconds ? std::round(toPulses(e.seconds)) : e.pulses,
                       static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [pulses, index] : order) {
    const Pending& e = events[index];
    smf_event_t* event =
        smf_event_new_from_pointer(const_cast<std::uint8_t*>(e.bytes), MessageLength(e.bytes[0]));
    if (event == nullptr) throw RenderError(path, "libsmf refused an event");
    smf_track_add_event_pulses(tracks[e.track], event, static_cast<int>(pulses));
  }
  for (smf_track_t* track : tracks) {
    if (smf_track_add_eot_delta_pulses(track, 0) != 0) {
      throw RenderError(path, "libsmf could not end a track");
    }
  }
  OutputTarget target(path);
  if (smf_save(smf.get(), target.writePath().c_str()) != 0)
    throw RenderError(path, "cannot write MIDI file");
  target.Commit();
}

}  // namespace msd::render
