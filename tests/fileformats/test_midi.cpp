// MIDI files: the writer, the tempo map on reading, and refusal of broken files.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/midi_file.h"
#include "fileformats/midi_writer.h"
#include "fileformats/render_error.h"
#include "tests/fileformats/test_util.h"

namespace msd::render {
namespace {

using test::ScratchDir;

// 480 pulses per quarter; 120 bpm (0.5 s per quarter) until pulse 960 = 1.0 s, then 60 bpm
// (1 s per quarter). So pulse p >= 960 is at 1.0 + (p - 960) / 480 seconds.
std::string WriteTempoChangeFile(const ScratchDir& dir) {
  MidiFileWriter writer(480);
  const int melody = writer.AddTrack();
  const int controls = writer.AddTrack();
  writer.AddTempo(0, 120.0);
  writer.AddTempo(960, 60.0);
  writer.AddEventPulses(melody, 480, 0x90, 60, 100);     // 0.5 s
  writer.AddEventPulses(melody, 1440, 0x80, 60, 0);      // 1.0 + 1.0 = 2.0 s
  writer.AddEventSeconds(melody, 2.5, 0x91, 64, 90);     // pulse 1680
  writer.AddEventPulses(controls, 0, 0xE2, 0x00, 0x50);  // pitch bend at 0 s
  writer.AddEventPulses(controls, 1920, 0xB0, 7, 33);    // 3.0 s
  writer.AddEventPulses(controls, 2400, 0xD0, 77);       // channel pressure at 4.0 s
  writer.AddEventPulses(controls, 2640, 0xA1, 64, 12);   // poly pressure at 4.5 s
  const std::string path = dir.Path("tempo.mid");
  writer.Save(path);
  return path;
}

TEST(Midi, TypeOneFileHonoursTheTempoMap) {
  ScratchDir dir;
  const std::string path = WriteTempoChangeFile(dir);
  const auto bytes = test::ReadBytes(path);
  ASSERT_GE(bytes.size(), 14u);
  EXPECT_EQ(bytes[9], 1);   // format 1
  EXPECT_EQ(bytes[11], 3);  // tempo track + 2

  const std::vector<TimedMidiEvent> events = ReadMidiFile(path);
  struct Want {
    double seconds;
    int status, data1, data2;
  };
  const std::vector<Want> want = {{0.0, 0xE2, 0x00, 0x50}, {0.5, 0x90, 60, 100}, {2.0, 0x80, 60, 0},
                                  {2.5, 0x91, 64, 90},     {3.0, 0xB0, 7, 33},   {4.0, 0xD0, 77, 0},
                                  {4.5, 0xA1, 64, 12}};
  ASSERT_EQ(events.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(events[i].seconds, want[i].seconds, 1e-9);
    EXPECT_EQ(events[i].status, want[i].status);
    EXPECT_EQ(events[i].data1, want[i].data1);
    EXPECT_EQ(events[i].data2, want[i].data2);
  }
  EXPECT_EQ(events[3].channel(), 1);
  EXPECT_EQ(events[3].kind(), 0x90);
}

TEST(Midi, SingleTrackFileIsTypeZero) {
  ScratchDir dir;
  MidiFileWriter writer(96);
  writer.AddTempo(0, 100.0);                 // 0.6 s per quarter
  writer.AddEventPulses(0, 96, 0x9F, 1, 2);  // 0.6 s
  writer.AddEventPulses(0, 240, 0xC3, 5);    // program change at 1.5 s
  writer.Save(dir.Path("zero.mid"));
  const auto bytes = test::ReadBytes(dir.Path("zero.mid"));
  EXPECT_EQ(bytes[9], 0);
  EXPECT_EQ(bytes[11], 1);
  const auto events = ReadMidiFile(dir.Path("zero.mid"));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NEAR(events[0].seconds, 0.6, 1e-9);
  EXPECT_EQ(events[0].status, 0x9F);
  EXPECT_NEAR(events[1].seconds, 1.5, 1e-9);
  EXPECT_EQ(events[1].status, 0xC3);
  EXPECT_EQ(events[1].data1, 5);
}

void ExpectRefused(const std::string& path) {
  try {
    ReadMidiFile(path);
    ADD_FAILURE() << path << " should be refused";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(Midi, EveryTruncationIsRefused) {
  ScratchDir dir;
  const auto bytes = test::ReadBytes(WriteTempoChangeFile(dir));
  const std::string path = dir.Path("cut.mid");
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    SCOPED_TRACE(n);
    test::WriteBytes(path, std::vector<unsigned char>(bytes.begin(), bytes.begin() + n));
    ExpectRefused(path);
  }
}

TEST(Midi, GarbageAndCorruptFilesAreRefused) {
  ScratchDir dir;
  const std::string path = dir.Path("bad.mid");
  std::vector<unsigned char> garbage(300);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<unsigned char>(i * 37);
  test::WriteBytes(path, garbage);
  ExpectRefused(path);

  // A sound file, but a track whose note-on carries a status byte as its velocity.
  auto bytes = test::ReadBytes(WriteTempoChangeFile(dir));
  const std::vector<unsigned char> noteOn = {0x90, 60, 100};
  auto at = std::search(bytes.begin(), bytes.end(), noteOn.begin(), noteOn.end());
  ASSERT_NE(at, bytes.end());
  at[2] = 0xF4;
  test::WriteBytes(path, bytes);
  ExpectRefused(path);

  // Type 2 is not read.
  bytes = test::ReadBytes(dir.Path("tempo.mid"));
  bytes[9] = 2;
  test::WriteBytes(path, bytes);
  ExpectRefused(path);

  ExpectRefused(dir.Path("missing.mid"));
}

}  // namespace
}  // namespace msd::render
