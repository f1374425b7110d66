// Sizes and values from files treated as hostile (issue 11): each is refused with a clear line,
// or drawn, before anything unbounded is allocated or looped over.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fileformats/axis_ticks.h"
#include "fileformats/smf_check.h"
#include "fileformats/spectrogram.h"

namespace msd::render {
namespace {

// One track of `deltas` note-offs, each after a delta of 0x0FFFFFFF pulses (the largest VLQ).
std::vector<std::uint8_t> LongMidi(int deltas) {
  std::vector<std::uint8_t> track;
  for (int i = 0; i < deltas; ++i) track.insert(track.end(), {0xFF, 0xFF, 0xFF, 0x7F, 0x80, 60, 0});
  track.insert(track.end(), {0x00, 0xFF, 0x2F, 0x00});
  std::vector<std::uint8_t> file = {'M', 'T', 'h', 'd',  0,    0,   0,   6,   0,
                                    0,   0,   1,   0x01, 0xE0, 'M', 'T', 'r', 'k'};
  const auto n = static_cast<std::uint32_t>(track.size());
  file.insert(file.end(), {std::uint8_t(n >> 24), std::uint8_t(n >> 16), std::uint8_t(n >> 8),
                           std::uint8_t(n)});
  file.insert(file.end(), track.begin(), track.end());
  return file;
}

TEST(HostileMidi, TotalTimeIsBoundedBeforeLibsmf) {
  // Nine deltas of 0x0FFFFFFF made libsmf abort ("Assertion 'pulses >= 0'").
  const std::string problem = CheckStandardMidiFile(LongMidi(9));
  EXPECT_NE(problem.find("track 1: delta times add up to more than"), std::string::npos) << problem;
  // One such delta at 480 ppq and 120 bpm is 78 h: over the 24 h of music time.
  const std::string one = CheckStandardMidiFile(LongMidi(1));
  EXPECT_NE(one.find("at most 24 h"), std::string::npos) << one;
  EXPECT_EQ(CheckStandardMidiFile(LongMidi(0)), "");
}

// A type 1 file of `tracks` tracks, each of `notes` note-on/off pairs (running status) and its
// end-of-track event.
std::vector<std::uint8_t> ManyTracks(int tracks, int notes) {
  std::vector<std::uint8_t> file = {'M', 'T', 'h', 'd', 0, 0, 0, 6, 0, 1};
  file.insert(file.end(), {std::uint8_t(tracks >> 8), std::uint8_t(tracks), 0x01, 0xE0});
  std::vector<std::uint8_t> track;
  for (int i = 0; i < notes; ++i) track.insert(track.end(), {0x00, 0x90, 60, 100, 0x10, 60, 0});
  track.insert(track.end(), {0x00, 0xFF, 0x2F, 0x00});
  const auto n = static_cast<std::uint32_t>(track.size());
  for (int t = 0; t < tracks; ++t) {
    file.insert(file.end(), {'M', 'T', 'r', 'k', std::uint8_t(n >> 24), std::uint8_t(n >> 16),
                             std::uint8_t(n >> 8), std::uint8_t(n)});
    file.insert(file.end(), track.begin(), track.end());
  }
  return file;
}

TEST(HostileMidi, AHeaderLibsmfWouldRefuseIsRefusedBeforeIt) {
  // Found by fuzz_midi_file (ninth session): libsmf returns NULL for an MThd length other than
  // 6 without freeing its smf_t (a LeakSanitizer stop); the length is refused before it.
  std::vector<std::uint8_t> file = ManyTracks(1, 1);
  EXPECT_EQ(CheckStandardMidiFile(file), "");
  file[7] = 15;  // MThd length 15: 9 more header bytes, taken from the track chunk
  EXPECT_EQ(CheckStandardMidiFile(file), "MThd header of 15 bytes: only 6-byte headers are read");
}

TEST(HostileMidi, TracksTimesEventsIsBoundedBeforeLibsmf) {
  // 65,535 one-event tracks took 171 s in libsmf's merge (it scans every track per event).
  const std::string all = CheckStandardMidiFile(ManyTracks(65535, 0));
  EXPECT_NE(all.find("MThd tracks: 65535 tracks of 65535 events in all need 4294836225 merge "
                     "steps; at most 16777216"),
            std::string::npos)
      << all;
  // Under 64 KB: 5,000 one-event tracks (60 KB) are refused too.
  const std::vector<std::uint8_t> small = ManyTracks(5000, 0);
  ASSERT_LT(small.size(), 64u * 1024);
  EXPECT_NE(CheckStandardMidiFile(small).find("merge steps"), std::string::npos);
  // At the bound: 4,096 tracks of one event each (4096 x 4096 = 2^24) still pass, as does a
  // long 16-track file of 32,000 events a track.
  EXPECT_EQ(CheckStandardMidiFile(ManyTracks(4096, 0)), "");
  EXPECT_EQ(CheckStandardMidiFile(ManyTracks(16, 16000)), "");
}

// One type 0 track: `events`, a note, and the end of the track.
std::vector<std::uint8_t> OneTrack(const std::vector<std::uint8_t>& events) {
  const std::uint8_t tail[] = {0x00, 0x90, 60,   100,  0x83, 0x60, 0x80,
                               60,   0,    0x00, 0xFF, 0x2F, 0x00};
  const auto n = static_cast<std::uint32_t>(events.size() + sizeof tail);
  const std::uint8_t head[] = {'M',
                               'T',
                               'h',
                               'd',
                               0,
                               0,
                               0,
                               6,
                               0,
                               0,
                               0,
                               1,
                               0x01,
                               0xE0,
                               'M',
                               'T',
                               'r',
                               'k',
                               std::uint8_t(n >> 24),
                               std::uint8_t(n >> 16),
                               std::uint8_t(n >> 8),
                               std::uint8_t(n)};
  std::vector<std::uint8_t> file(std::begin(head), std::end(head));
  file.reserve(sizeof head + n);
  file.insert(file.end(), events.begin(), events.end());
  file.insert(file.end(), std::begin(tail), std::end(tail));
  return file;
}

TEST(HostileMidi, EventsLibsmfCannotReadAreRefusedBeforeIt) {
  // Found by fuzz_midi_file: any sysex escape (0xF7) event made libsmf abort the program
  // (`expected_sysex_length: Assertion 'status == 0xF0' failed`).
  EXPECT_EQ(CheckStandardMidiFile(OneTrack({0x00, 0xF7, 0x02, 0x90, 0x3C})),
            "track 1: sysex escape event (0xF7) at byte 1: not read (libsmf cannot read it)");
  // A meta event over 127 bytes: libsmf reads its length as one byte, misparses the track and
  // drops the rest of it, notes included, with no error to the caller.
  std::vector<std::uint8_t> name = {0x00, 0xFF, 0x03, 0x81, 0x48};  // a 200-byte track name
  name.insert(name.end(), 200, 'a');
  EXPECT_EQ(CheckStandardMidiFile(OneTrack(name)),
            "track 1: meta event 0x03 of 200 bytes at byte 3: more than 127 bytes is not read "
            "(libsmf)");
  // What libsmf reads stays accepted: a sysex (0xF0) and a 127-byte name.
  EXPECT_EQ(CheckStandardMidiFile(OneTrack({0x00, 0xF0, 0x03, 0x7E, 0x7F, 0xF7})), "");
  std::vector<std::uint8_t> shortName = {0x00, 0xFF, 0x03, 0x7F};
  shortName.insert(shortName.end(), 127, 'a');
  EXPECT_EQ(CheckStandardMidiFile(OneTrack(shortName)), "");
}

TEST(HostileTicks, InfiniteRangeEndsAndHasNoTicks) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(LinearTicks(-inf, inf, 6).empty());
  EXPECT_TRUE(LinearTicks(0, inf, 6).empty());
  EXPECT_TRUE(LinearTicks(-1e308, 1e308, 6).empty());  // the span overflows
  EXPECT_TRUE(LinearTicks(std::nan(""), 1, 6).empty());
  EXPECT_TRUE(LogFrequencyTicks(20, inf).empty());
  EXPECT_EQ(LinearTicks(0, 10, 5).size(), 6u);  // 0 2 4 6 8 10, as before
}

TEST(HostileSpectrogram, FramesAreBoundedBeforeAllocating) {
  // 2^20 + 1 frames at hop 1: refused without allocating 2^20 x 1025 floats.
  const std::vector<float> mono((1u << 20) + 1, 0.0f);
  SpectrogramOptions o;
  o.fftSize = 2048;
  o.hop = 1;
  try {
    ComputeSpectrogram(mono, 48000, o);
    FAIL() << "should be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 1048576"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace msd::render
