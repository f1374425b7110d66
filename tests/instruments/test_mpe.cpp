// MPE (docs/mpe.md; instruments/play/mpe.h, polyphony.h): the zones and RPNs of the MIDI
// Association's specification, and MPE MIDI files of ours (fileformats/midi_writer.h) played
// into polyphonic copies: a note bent a fifth up and back sounds at the bent pitch at every
// instant within 2 cents by the accuracy study's fit (engine/analysis/fit.h), with no step
// larger than before the bend; a pressure sweep sets the level as the [[expression]] says; a
// chord with one member bent leaves the others in tune; a held force bows while the key is
// down. Bad [mpe] and [[expression]] tables give one line naming the file, line and field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "engine/analysis/fit.h"
#include "fileformats/midi_file.h"
#include "fileformats/midi_writer.h"
#include "instruments/play/mpe.h"
#include "instruments/play/polyphony.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

using render::TimedMidiEvent;

// ---- zones ---------------------------------------------------------------------------------

void Rpn(MpeZones& z, int ch, int lsb, int value) {
  z.ControlChange(ch, 101, 0);
  z.ControlChange(ch, 100, lsb);
  z.ControlChange(ch, 6, value);
}

TEST(MpeZones, RpnSixConfiguresTheLowerAndUpperZones) {
  MpeZones z{MpeDef{}};
  EXPECT_FALSE(z.AnyZone());
  EXPECT_EQ(z.RoleOf(0), MpeZones::Role::kNone);
  Rpn(z, 0, 6, 5);  // lower zone: master 1, members 2..6
  EXPECT_EQ(z.RoleOf(0), MpeZones::Role::kMaster);
  for (int ch = 1; ch <= 5; ++ch) EXPECT_EQ(z.RoleOf(ch), MpeZones::Role::kMember) << ch;
  EXPECT_EQ(z.RoleOf(6), MpeZones::Role::kNone);
  EXPECT_EQ(z.BendRange(3), 48.0);  // members: ±48 semitones
  EXPECT_EQ(z.BendRange(0), 2.0);   // the master: ±2
  Rpn(z, 15, 6, 3);                 // upper zone: master 16, members 15..13
  EXPECT_EQ(z.RoleOf(15), MpeZones::Role::kMaster);
  for (int ch = 12; ch <= 14; ++ch) EXPECT_EQ(z.RoleOf(ch), MpeZones::Role::kMember) << ch;
  EXPECT_EQ(z.RoleOf(11), MpeZones::Role::kNone);
  EXPECT_EQ(z.MasterOf(13), 15);
  EXPECT_EQ(z.MasterOf(2), 0);
  // RPN 6 on any other channel is no configuration.
  Rpn(z, 4, 6, 10);
  EXPECT_EQ(z.LowerMembers(), 5);
  // 0 members turns a zone off.
  Rpn(z, 15, 6, 0);
  EXPECT_EQ(z.RoleOf(15), MpeZones::Role::kNone);
  EXPECT_EQ(z.RoleOf(14), MpeZones::Role::kNone);
}

TEST(MpeZones, TheZoneConfiguredLastShrinksTheOther) {
  MpeZones z{MpeDef{}};
  Rpn(z, 15, 6, 7);  // upper: 15..9 (indices 14..8)
  Rpn(z, 0, 6, 10);  // lower: 2..11 (indices 1..10): upper keeps 14 - 10 = 4
  EXPECT_EQ(z.LowerMembers(), 10);
  EXPECT_EQ(z.UpperMembers(), 4);
  EXPECT_EQ(z.RoleOf(10), MpeZones::Role::kMember);
  EXPECT_EQ(z.MasterOf(10), 0);
  EXPECT_EQ(z.MasterOf(11), 15);
  Rpn(z, 0, 6, 15);  // the whole range: no upper zone left
  EXPECT_EQ(z.UpperMembers(), 0);
  EXPECT_EQ(z.RoleOf(15), MpeZones::Role::kMember);
}

TEST(MpeZones, RpnZeroSetsTheBendRangeOfAZonesMembersOrOfOneChannel) {
  MpeDef def;
  def.zone = true;
  def.members = 15;
  def.bendRange = 24;
  MpeZones z{def};
  EXPECT_EQ(z.BendRange(7), 24.0);
  Rpn(z, 7, 0, 12);  // on a member: every member of the zone
  for (int ch = 1; ch <= 15; ++ch) EXPECT_EQ(z.BendRange(ch), 12.0) << ch;
  EXPECT_EQ(z.BendRange(0), 2.0);
  z.ControlChange(7, 38, 50);  // and its cents
  EXPECT_DOUBLE_EQ(z.BendRange(3), 12.5);
  Rpn(z, 0, 0, 7);  // on the master: the master's
  EXPECT_EQ(z.BendRange(0), 7.0);
  EXPECT_DOUBLE_EQ(z.BendRange(3), 12.5);
  // A new configuration resets the ranges (members to [mpe] bend_range, the master to 2).
  Rpn(z, 0, 6, 15);
  EXPECT_EQ(z.BendRange(3), 24.0);
  EXPECT_EQ(z.BendRange(0), 2.0);
  // The null RPN (127, 127) selects nothing: data entry is an ordinary CC again.
  z.ControlChange(3, 101, 127);
  z.ControlChange(3, 100, 127);
  EXPECT_FALSE(z.ControlChange(3, 6, 40));
  EXPECT_EQ(z.BendRange(3), 24.0);
}

// ---- MPE files of ours ---------------------------------------------------------------------

// A message at a time, as a file holds it.
struct Message {
  double seconds;
  std::uint8_t status, d1, d2;
};

// Written as a Standard MIDI File with MidiFileWriter and read back, as `render --midi` would.
std::vector<TimedMidiEvent> FileOf(const std::string& name, const std::vector<Message>& ms) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "msd_test_mpe";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".mid")).string();
  render::MidiFileWriter w(960);
  const int track = w.AddTrack();
  for (const Message& m : ms) w.AddEventSeconds(track, m.seconds, m.status, m.d1, m.d2);
  w.Save(path);
  return render::ReadMidiFile(path);
}

std::uint8_t Ch(int kind, int ch) {
  return static_cast<std::uint8_t>(kind | ch);
}

// A 14-bit bend of `semitones` at a range of 48 as two data bytes.
Message Bend(double t, int ch, double semitones) {
  const int v = std::clamp(8192 + static_cast<int>(std::lround(semitones / 48.0 * 8192)), 0, 16383);
  return {t, Ch(0xE0, ch), static_cast<std::uint8_t>(v & 0x7F), static_cast<std::uint8_t>(v >> 7)};
}

// The semitones a Bend message carries, as written (its 14-bit rounding).
double BendSemitones(const TimedMidiEvent& e) {
  return ((e.data2 << 7 | e.data1) - 8192) / 8192.0 * 48.0;
}

// keys in the lower zone (docs/mpe.md): each note's bend retunes its copy.
SceneDef KeysMpe(int polyphony) {
  SceneDef d = LoadPresetDef("keys");
  d.polyphony = polyphony;
  d.gestures.clear();
  d.mpe.zone = true;
  d.mpe.members = 15;
  return d;
}

// Plays `midi` into p sample by sample, and records every frame's output and, for each copy
// asked, its lowest mode's coordinate q = Σ φ M (x − rest) (as test_polyphony's FitLowest).
struct Played {
  std::vector<double> out;
  std::vector<std::vector<double>> q;  // per copy asked
};

Played Play(Polyphony& p, const std::vector<TimedMidiEvent>& midi, double seconds,
            const std::vector<int>& copies) {
  const Retuning& r = p.Tuning();
  Played played;
  played.q.resize(copies.size());
  std::size_t next = 0;
  const int frames = static_cast<int>(seconds * kRate);
  for (int n = 0; n < frames; ++n) {
    while (next < midi.size() && midi[next].seconds * kRate <= n) {
      p.Midi(midi[next].status, midi[next].data1, midi[next].data2);
      ++next;
    }
    float f[1] = {0.0f};
    p.Frame(f, 1);
    played.out.push_back(f[0]);
    for (std::size_t k = 0; k < copies.size(); ++k) {
      double v = 0;
      for (std::size_t i = 0; i < r.modeMass.size(); ++i)
        v += r.modeWeight[i] *
             (p.CopyModel(copies[k]).MassValue(r.modeMass[i], r.modeAxis[i], 0) - r.modeRest[i]);
      played.q[k].push_back(v);
    }
  }
  return played;
}

// The pitch (a note number) the order-2 fit hears over q[from, from + length).
double FittedPitch(const std::vector<double>& q, std::size_t from, std::size_t length) {
  const std::vector<double> w(q.begin() + static_cast<std::ptrdiff_t>(from),
                              q.begin() + static_cast<std::ptrdiff_t>(from + length));
  const analysis::OscillationFit fit = analysis::FitOscillation(w);
  EXPECT_TRUE(fit.oscillates);
  const double hz = fit.omega * kRate / (2 * std::numbers::pi);
  return 69.0 + 12.0 * std::log2(hz / 440.0);
}

// The pitch the file asks of `note` on channel `ch` at time t: the note plus its channel's
// last bend before t (a MIDI value holds until the next message: here 1 ms apart).
double AskedPitch(const std::vector<TimedMidiEvent>& midi, int ch, int note, double t) {
  double b = 0;
  for (const TimedMidiEvent& e : midi) {
    if (e.seconds > t) break;
    if (e.kind() == 0xE0 && e.channel() == ch) b = BendSemitones(e);
  }
  return note + b;
}

// What a fit over samples [from, from + length) hears of the asked pitch: the note of its mean
// frequency (a window straddling a corner of the bend hears the mean, not the corner).
double WindowPitch(const std::vector<TimedMidiEvent>& midi, int ch, int note, std::size_t from,
                   std::size_t length) {
  double hz = 0;
  for (std::size_t n = from; n < from + length; ++n)
    hz += std::pow(2.0, (AskedPitch(midi, ch, note, n / kRate) - 69.0) / 12.0);
  return 69.0 + 12.0 * std::log2(hz / static_cast<double>(length));
}

// A fifth up over 0.5 s and back over 0.5 s, a bend message every ms, on member channel 2.
std::vector<Message> FifthUpAndBack(int ch, int note, double t0) {
  std::vector<Message> ms = {Bend(0.0, ch, 0.0),
                             {0.01, Ch(0x90, ch), static_cast<std::uint8_t>(note), 110}};
  for (int i = 0; i <= 500; ++i) ms.push_back(Bend(t0 + i * 0.001, ch, 7.0 * i / 500.0));
  for (int i = 0; i <= 500; ++i)
    ms.push_back(Bend(t0 + 0.7 + i * 0.001, ch, 7.0 * (1 - i / 500.0)));
  return ms;
}

TEST(MpeBend, AFifthUpAndBackSoundsAtTheBentPitchWithinTwoCents) {
  const SceneDef d = KeysMpe(4);
  Polyphony p(d, kRate);
  const int ch = 1, note = 55;  // G3 on member channel 2
  const double t0 = 0.3;
  const std::vector<TimedMidiEvent> midi = FileOf("fifth", FifthUpAndBack(ch, note, t0));
  // Where the note lands: the first free copy.
  const Played played = Play(p, midi, 1.8, {0});
  ASSERT_EQ(p.CopyOfNote(note), 0);
  const std::vector<double>& q = played.q[0];
  // Windows of 10 ms (about 2 periods of G3, 3 of D4) every 5 ms, from the pluck to the end.
  const std::size_t w = 480, hop = 240;
  double worst = 0, worstAt = 0;
  int windows = 0;
  for (std::size_t from = static_cast<std::size_t>(0.05 * kRate); from + w < q.size();
       from += hop, ++windows) {
    const double mid = (from + w / 2.0) / kRate;
    const double cents = 100.0 * (FittedPitch(q, from, w) - WindowPitch(midi, ch, note, from, w));
    if (std::abs(cents) > worst) worst = std::abs(cents), worstAt = mid;
  }
  std::cout << "[mpe] bend a fifth up and back: " << windows << " windows of 10 ms, worst " << worst
            << " cent at " << worstAt << " s\n";
  EXPECT_LT(worst, 2.0) << "at " << worstAt << " s";
  // At the top of the bend the copy is a fifth up: D4.
  EXPECT_NEAR(FittedPitch(q, static_cast<std::size_t>((t0 + 0.55) * kRate), 4800), note + 7.0,
              0.02);
  // The glide has no click: no output step during the bend (and back) larger than the largest
  // in the 0.1 s before it.
  const auto at = [](double s) { return static_cast<std::size_t>(s * kRate); };
  const double before = LargestStep(played.out, at(t0 - 0.1), at(t0));
  const double during = LargestStep(played.out, at(t0), at(t0 + 1.25));
  std::cout << "[mpe] largest step: " << before << " before the bend, " << during << " during\n";
  EXPECT_LE(during, before);
}

TEST(MpeBend, AChordWithOneMemberBentLeavesTheOthersInTune) {
  const SceneDef d = KeysMpe(4);
  Polyphony p(d, kRate);
  // C4, E4, G4 on member channels 2, 3, 4; E4 bent up a whole tone over 0.2 s.
  std::vector<Message> ms;
  const int notes[] = {60, 64, 67};
  for (int i = 0; i < 3; ++i)
    ms.push_back({0.01, Ch(0x90, 1 + i), static_cast<std::uint8_t>(notes[i]), 100});
  for (int i = 0; i <= 200; ++i) ms.push_back(Bend(0.3 + i * 0.001, 2, 2.0 * i / 200.0));
  const std::vector<TimedMidiEvent> midi = FileOf("chord", ms);
  const Played played = Play(p, midi, 1.0, {0, 1, 2});
  for (int i = 0; i < 3; ++i) ASSERT_EQ(p.CopyOfNote(notes[i]), i);
  const std::size_t from = static_cast<std::size_t>(0.6 * kRate), length = 9600;
  const double c = 100.0 * (FittedPitch(played.q[0], from, length) - 60);
  const double e = 100.0 * (FittedPitch(played.q[1], from, length) - 66);
  const double g = 100.0 * (FittedPitch(played.q[2], from, length) - 67);
  std::cout << "[mpe] chord, E4 bent to F#4: C4 " << c << ", F#4 " << e << ", G4 " << g
            << " cent\n";
  EXPECT_LT(std::abs(c), 1.0);
  EXPECT_LT(std::abs(g), 1.0);
  EXPECT_LT(std::abs(e), 2.0);
  // And before the bend, the same three in tune.
  const std::size_t early = static_cast<std::size_t>(0.05 * kRate);
  EXPECT_LT(std::abs(100.0 * (FittedPitch(played.q[1], early, 9600) - 64)), 1.0);
}

TEST(MpeBend, WithoutAZoneABendRetunesOnlyThroughAPitchExpression) {
  // keys as it is (no [mpe]): a bend on channel 1 leaves the pitch alone, as before MPE.
  SceneDef d = LoadPresetDef("keys");
  d.polyphony = 2;
  d.gestures.clear();
  std::vector<Message> ms = {{0.01, 0x90, 60, 100}};
  for (int i = 0; i <= 100; ++i) ms.push_back(Bend(0.1 + i * 0.001, 0, 2.0 * i / 100.0));
  const std::vector<TimedMidiEvent> midi = FileOf("plain", ms);
  {
    Polyphony p(d, kRate);
    const Played played = Play(p, midi, 0.5, {0});
    EXPECT_NEAR(FittedPitch(played.q[0], static_cast<std::size_t>(0.3 * kRate), 4800), 60.0, 0.01);
  }
  // With an [[expression]] bend → pitch over ±2 semitones, the channel's notes bend as one.
  ExpressionDef e;
  e.source = ExpressionSource::kBend;
  e.param = ExpressionParam::kPitch;
  e.outMin = -2, e.outMax = 2;
  d.expressions.push_back(e);
  Polyphony p(d, kRate);
  const Played played = Play(p, midi, 0.5, {0});
  // 2 semitones at a range of 48 in the file is 341.33 of 8192; out = [-2, 2] maps the full
  // bend to ±2, so the pitch moves by 2 * (2/48) semitones.
  const double asked = 60.0 + 2.0 * (BendSemitones(midi.back()) / 48.0);
  EXPECT_NEAR(FittedPitch(played.q[0], static_cast<std::size_t>(0.3 * kRate), 4800), asked, 0.02);
}

// Who hears what: a member channel's pressure and bend reach its own note; the master's bend
// adds to every note of the zone (±2 semitones); poly aftertouch reaches its key only; on a
// channel in no zone, channel pressure reaches every note of that channel.
TEST(MpeRouting, MembersMasterAndPolyAftertouch) {
  const SceneDef zone = KeysMpe(4);  // Polyphony keeps a reference to its scene
  Polyphony p(zone, kRate);
  p.Midi(0x91, 60, 100);  // channel 2
  p.Midi(0x92, 64, 100);  // channel 3
  ASSERT_EQ(p.CopyOfNote(60), 0);
  ASSERT_EQ(p.CopyOfNote(64), 1);
  p.Midi(0xD1, 100, 0);  // channel 2's pressure
  EXPECT_DOUBLE_EQ(p.CopySources(0).pressure, 100 / 127.0);
  EXPECT_DOUBLE_EQ(p.CopySources(1).pressure, 100 / 127.0);  // its velocity, no pressure sent
  p.Midi(0xD2, 10, 0);
  EXPECT_DOUBLE_EQ(p.CopySources(0).pressure, 100 / 127.0);
  EXPECT_DOUBLE_EQ(p.CopySources(1).pressure, 10 / 127.0);
  // A member's bend: its note only, over ±48.
  p.Midi(0xE1, 0, 80);  // 80 << 7 = 10240: +0.25 of the range, 12 semitones
  EXPECT_DOUBLE_EQ(p.CopyPitchTarget(0), 72.0);
  EXPECT_DOUBLE_EQ(p.CopyPitchTarget(1), 64.0);
  // The master's bend, over ±2: every note of the zone, on top of its own.
  p.Midi(0xE0, 0, 96);  // 12288: +0.5 of the range, 1 semitone
  EXPECT_DOUBLE_EQ(p.CopyPitchTarget(0), 73.0);
  EXPECT_DOUBLE_EQ(p.CopyPitchTarget(1), 65.0);
  // The same note on another member channel is another note.
  p.Midi(0x93, 60, 100);
  EXPECT_EQ(p.Sounding(), 3);
  p.Midi(0x81, 60, 90);  // channel 2's 60 off (release velocity 90): channel 4's 60 held
  EXPECT_DOUBLE_EQ(p.CopySources(0).releaseVelocity, 90 / 127.0);
  EXPECT_DOUBLE_EQ(p.CopySources(2).releaseVelocity, 0.0);

  // No zone: channel pressure on every note of the channel, poly aftertouch on its key.
  SceneDef plain = LoadPresetDef("keys");
  plain.polyphony = 4;
  plain.gestures.clear();
  Polyphony q(plain, kRate);
  q.Midi(0x90, 60, 100);
  q.Midi(0x90, 64, 100);
  q.Midi(0x91, 67, 100);  // channel 2: not a member, its own channel
  q.Midi(0xD0, 50, 0);
  EXPECT_DOUBLE_EQ(q.CopySources(0).pressure, 50 / 127.0);
  EXPECT_DOUBLE_EQ(q.CopySources(1).pressure, 50 / 127.0);
  EXPECT_DOUBLE_EQ(q.CopySources(2).pressure, 100 / 127.0);
  q.Midi(0xA0, 64, 120);
  EXPECT_DOUBLE_EQ(q.CopySources(0).pressure, 50 / 127.0);
  EXPECT_DOUBLE_EQ(q.CopySources(1).pressure, 120 / 127.0);
  q.Midi(0xB0, 74, 20);  // CC 74 on channel 1: its notes' slide
  EXPECT_DOUBLE_EQ(q.CopySources(1).slide, 20 / 127.0);
  EXPECT_DOUBLE_EQ(q.CopySources(2).slide, 64 / 127.0);
}

// release_velocity on D: a fast note-off damps harder, so the note falls faster.
TEST(MpeRelease, ReleaseVelocityOnDampingSetsHowFastANoteFalls) {
  const auto fall = [](int releaseVelocity) {
    SceneDef d = KeysMpe(1);
    ExpressionDef e;
    e.source = ExpressionSource::kReleaseVelocity;
    e.param = ExpressionParam::kDamping;
    for (std::size_t l = 0; l < d.links.size(); ++l) e.links.push_back(static_cast<int>(l));
    e.outMin = d.links.at(0).damping;
    e.outMax = 20 * d.links.at(0).damping;
    d.expressions.push_back(e);
    Polyphony p(d, kRate);
    const std::vector<TimedMidiEvent> midi = FileOf(
        "release" + std::to_string(releaseVelocity),
        {{0.01, 0x91, 57, 100}, {0.2, 0x81, 57, static_cast<std::uint8_t>(releaseVelocity)}});
    const std::vector<double> y = Play(p, midi, 0.3, {}).out;
    double before = 0, after = 0;
    for (std::size_t i = static_cast<std::size_t>(0.15 * kRate); i < 0.2 * kRate; ++i)
      before = std::max(before, std::abs(y[i]));
    for (std::size_t i = static_cast<std::size_t>(0.25 * kRate); i < 0.3 * kRate; ++i)
      after = std::max(after, std::abs(y[i]));
    return 20 * std::log10(after / before);
  };
  const double slow = fall(1), fast = fall(127);
  std::cout << "[mpe] 50 ms after a note-off at release velocity 1: " << slow
            << " dB, 127: " << fast << " dB\n";
  EXPECT_LT(fast, slow - 3.0);
}

// ---- pressure ------------------------------------------------------------------------------

// keys with an [[expression]] of pressure on the mic's gain.
SceneDef KeysWithPressureGain(bool exponential) {
  SceneDef d = KeysMpe(2);
  ExpressionDef e;
  e.source = ExpressionSource::kPressure;
  e.param = ExpressionParam::kGain;
  e.outMin = exponential ? 0.5 : 0.0;
  e.outMax = 8.0;
  e.exponential = exponential;
  d.expressions.push_back(e);
  return d;
}

TEST(MpePressure, ASweepSetsTheLevelAsTheTableSays) {
  for (bool exponential : {false, true}) {
    const SceneDef d = KeysWithPressureGain(exponential);
    // The same note, once at full pressure throughout, once swept 0..127 over 0.5 s.
    std::vector<Message> full = {{0.0, Ch(0xD0, 1), 127, 0}, {0.01, Ch(0x90, 1), 57, 100}};
    std::vector<Message> sweep = {{0.0, Ch(0xD0, 1), 0, 0}, {0.01, Ch(0x90, 1), 57, 100}};
    for (int i = 0; i <= 127; ++i)
      sweep.push_back({0.1 + i * 0.5 / 127, Ch(0xD0, 1), static_cast<std::uint8_t>(i), 0});
    const auto midiFull = FileOf("full", full), midiSweep = FileOf("sweep", sweep);
    Polyphony a(d, kRate), b(d, kRate);
    const Played pa = Play(a, midiFull, 0.7, {}), pb = Play(b, midiSweep, 0.7, {});
    // Each sample of the sweep is the full-pressure one times gain(p) / gain(127), with the
    // table's gain(p) = min + p/127 (max − min), or min (max/min)^(p/127).
    const auto gain = [&](int v) {
      const double t = v / 127.0;
      return exponential ? 0.5 * std::pow(16.0, t) : 8.0 * t;
    };
    std::size_t ev = 0;
    int pressure = 0;
    double worst = 0;
    int checked = 0;
    for (std::size_t n = 0; n < pb.out.size(); ++n) {
      while (ev < midiSweep.size() && midiSweep[ev].seconds * kRate <= n) {
        if (midiSweep[ev].kind() == 0xD0) pressure = midiSweep[ev].data1;
        ++ev;
      }
      if (std::abs(pa.out[n]) < 1e-3) continue;
      const double expected = pa.out[n] * gain(pressure) / gain(127);
      worst = std::max(worst, std::abs(pb.out[n] - expected) / std::abs(pa.out[n]));
      ++checked;
    }
    EXPECT_GT(checked, 10000);
    EXPECT_LT(worst, 1e-5) << (exponential ? "exp" : "linear");  // float output rounding
  }
}

// bowed: no pressure, no sound (the held force and the bow's D are the key's pressure); more
// pressure, more sound.
TEST(MpePressure, TheBowedPresetSoundsWithItsKeysPressure) {
  const SceneDef d = LoadPresetDef("bowed");
  ASSERT_TRUE(d.mpe.zone);
  const auto rms = [](const std::vector<double>& x, double t0, double t1) {
    double s = 0;
    const auto a = static_cast<std::size_t>(t0 * kRate), b = static_cast<std::size_t>(t1 * kRate);
    for (std::size_t i = a; i < b; ++i) s += x[i] * x[i];
    return std::sqrt(s / static_cast<double>(b - a));
  };
  double level[3];
  const int pressures[3] = {0, 70, 110};  // 70: above 0.45, where the bow slips (docs/mpe.md)
  for (int i = 0; i < 3; ++i) {
    Polyphony p(d, kRate);
    const std::vector<TimedMidiEvent> midi =
        FileOf("bowed" + std::to_string(i),
               {{0.0, Ch(0xD0, 1), static_cast<std::uint8_t>(pressures[i]), 0},
                {0.01, Ch(0x90, 1), 55, 90}});
    level[i] = rms(Play(p, midi, 1.0, {}).out, 0.5, 1.0);
  }
  std::cout << "[mpe] bowed rms at pressure 0, 70, 110: " << level[0] << ", " << level[1] << ", "
            << level[2] << "\n";
  EXPECT_EQ(level[0], 0.0);
  EXPECT_GT(level[1], 1e-3);
  EXPECT_GT(level[2], level[1]);
}

// ---- bad input -----------------------------------------------------------------------------

std::string MpeLoadError(const std::string& text) {
  try {
    LoadSceneText(text, "bad.toml");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

const char* kPoly = R"(
[scene]
polyphony = 2
[model]
dims = 1
tick_rate = "audio"
[[generate]]
type = "chain"
name = "string"
count = 6
start = [0]
step = [1]
fixed_ends = true
link = { name = "spring", frequency_hz = 1000 }
[[note]]
type = "pluck"
mass = 2
[[listen]]
mass = 3
)";

TEST(MpeScene, BadTablesGiveOneLineNamingFileLineAndField) {
  const std::string base = kPoly;
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"[[expression]]\nsource = \"breath\"\nparam = \"pitch\"\nout = [0, 1]\n",
       "bad.toml:21: expression[0].source: 'breath' is not bend, pressure, slide (CC 74) or "
       "release_velocity"},
      {"[[expression]]\nsource = \"slide\"\nparam = \"Q\"\nout = [0, 1]\n",
       "bad.toml:22: expression[0].param: 'Q' is not pitch, K, D, L0, force, amount, speed or "
       "gain"},
      {"[[expression]]\nsource = \"slide\"\nparam = \"K\"\nlinks = \"nope\"\nout = [0, 1]\n",
       "bad.toml:23: expression[0].links: no link is named 'nope'"},
      {"[[expression]]\nsource = \"pressure\"\nparam = \"speed\"\nout = [0, 1]\n",
       "bad.toml:22: expression[0].param: no [[note]] has type = \"strike\""},
      {"[[expression]]\nsource = \"pressure\"\nparam = \"gain\"\nout = [0, 1]\ncurve = \"exp\"\n",
       "bad.toml:23: expression[0].out: curve = \"exp\" needs min and max of one sign, neither 0"},
      {"[mpe]\nzone = \"lower\"\nmembers = 16\n", "bad.toml:22: mpe.members: "},
      {"[mpe]\nzone = \"lower\"\nbend_range = 100\n", "bad.toml:22: mpe.bend_range: "},
      {"[mpe]\nzone = \"middle\"\n", "bad.toml:21: mpe.zone: 'middle' is not lower or upper"},
  };
  for (const Case& c : cases) {
    const std::string error = MpeLoadError(base + c.text);
    EXPECT_EQ(error.rfind(c.expected, 0), 0u) << error << "\n  expected: " << c.expected;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  // Without polyphony there are no copies to drive.
  std::string mono = base;
  mono.replace(mono.find("polyphony = 2"), 13, "channels = 1");
  const std::string monoError = MpeLoadError(mono + "[mpe]\nzone = \"lower\"\n");
  EXPECT_EQ(monoError, "bad.toml:21: mpe.zone: [mpe] needs [scene] polyphony") << monoError;
  // A good table loads.
  EXPECT_EQ(MpeLoadError(base + "[mpe]\nzone = \"upper\"\nmembers = 4\nbend_range = 24\n"
                                "[[expression]]\nsource = \"bend\"\nparam = \"pitch\"\n"),
            "");
}

}  // namespace
}  // namespace msd::test
