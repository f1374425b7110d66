// Spectrogram regression tests: each bundled instrument, rendered from its demo gesture or
// MIDI file, against a golden spectrogram in tests/golden/ (format: tests/golden/README.md).
// MSD_GOLDEN=1 writes fresh goldens from the renderer instead of comparing, for review.
//
// Metric: CompareSpectrograms (docs/spectrogram.md) over the cells within 60 dB of the
// loudest. Tolerance: mean |dB diff| <= 0.5 dB and worst-frame LSD <= 3 dB. The same build
// scores 0.00x dB (the goldens' 0.005 dB quantisation); a semitone or a remapped partial
// scores several dB (the Mutated tests below, margins in docs/figures.md).
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "render/spectrogram_compare.h"
#include "tests/instruments/golden_spectrogram.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr int kGoldenFft = 4096;  // 11.7 Hz bins at 48 kHz
constexpr int kGoldenHop = 2400;  // 50 ms frames
constexpr double kSeconds = 8.0;  // every preset's length

const render::CompareTolerance kTolerance{60.0, 0.5, 3.0};

struct GoldenCase {
  const char* preset;
  double maxHz;  // the band the golden keeps
};

const GoldenCase kCases[] = {
    {"additive", 2000.0},  // 16 partials, 110..1760 Hz
    {"granular", 4000.0},  // the source's 110 Hz harmonics, audible to ~3.3 kHz
    {"scale13", 1000.0},   // degrees 261.6..523.3 Hz
    {"sine", 1000.0},      // the same MIDI as plain sines
};

render::Spectrogram GoldenView(const SceneDef& def, std::vector<render::TimedMidiEvent> midi,
                               double maxHz) {
  RenderSpec spec;
  spec.seconds = kSeconds;
  spec.midi = std::move(midi);
  return KeepBelow(Analyse(RenderMono(def, spec), kGoldenFft, kGoldenHop), maxHz);
}

class GoldenSpectrogram : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenSpectrogram, MatchesTheStoredRender) {
  const GoldenCase& c = GetParam();
  const SceneDef def = LoadPresetDef(c.preset);
  const render::Spectrogram now = GoldenView(def, DemoMidi(def), c.maxHz);
  const std::string path = GoldenPath(std::string(c.preset) + ".spec");
  if (RegenerateGoldens()) {
    WriteGolden(path, now);
    GTEST_SKIP() << "MSD_GOLDEN=1: wrote " << path << " for review";
  }
  const render::Spectrogram golden = ReadGolden(path);
  // A golden of silence would pass a silent render: the instrument must sound.
  EXPECT_GT(golden.db.maxCoeff(), -40.0f);
  const render::CompareResult r = CompareSpectrograms(golden, now, kTolerance);
  EXPECT_TRUE(r.passed) << c.preset << ": " << r.Summary(kTolerance);
  EXPECT_GT(r.activeCells, golden.frames() * 4) << "too few active cells to judge";
  std::cout << "[golden] " << c.preset << ": " << r.Summary(kTolerance) << "\n";
}

INSTANTIATE_TEST_SUITE_P(Instruments, GoldenSpectrogram, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.preset); });

// The check must fail when the sound changes. Each mutation is small and musical: a
// semitone, or one mapping pointed at another mass.
struct Mutation {
  const char* name;
  const char* preset;
  double maxHz;
  void (*apply)(SceneDef&, std::vector<render::TimedMidiEvent>&);
};

const double kSemitone = std::pow(2.0, 1.0 / 12.0);

const Mutation kMutations[] = {
    {"AdditivePartialsUpASemitone", "additive", 2000.0,
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (float& f : d.voices.at(0).frequencies) f = static_cast<float>(f * kSemitone);
     }},
    {"AdditiveMass25FeedsMass22sPartials", "additive", 2000.0,
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       // The first two chosen masses swap partials: mass 25 now sounds at 330/440 Hz.
       for (MappingDef& m : d.mappings)
         if (m.mass == 25)
           m.mass = 22;
         else if (m.mass == 22)
           m.mass = 25;
     }},
    {"GranularPitchUpASemitone", "granular", 4000.0,
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       d.voices.at(0).pitch = static_cast<float>(d.voices.at(0).pitch * kSemitone);
     }},
    {"Scale13TonicUpASemitone", "scale13", 1000.0,
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) { d.voices.at(0).tonic += 1.0f; }},
    {"SineNotesUpASemitone", "sine", 1000.0,
     [](SceneDef&, std::vector<render::TimedMidiEvent>& midi) {
       for (auto& e : midi)
         if (e.kind() == 0x80 || e.kind() == 0x90) ++e.data1;
     }},
};

class MutatedSound : public ::testing::TestWithParam<Mutation> {};

TEST_P(MutatedSound, FailsTheGoldenCheck) {
  const Mutation& m = GetParam();
  if (RegenerateGoldens()) GTEST_SKIP() << "MSD_GOLDEN=1: goldens are being rewritten";
  SceneDef def = LoadPresetDef(m.preset);
  std::vector<render::TimedMidiEvent> midi = DemoMidi(def);
  m.apply(def, midi);
  const render::Spectrogram golden = ReadGolden(GoldenPath(std::string(m.preset) + ".spec"));
  const render::CompareResult r =
      CompareSpectrograms(golden, GoldenView(def, midi, m.maxHz), kTolerance);
  ASSERT_TRUE(r.sameShape);
  EXPECT_FALSE(r.passed) << m.name << " slipped through: " << r.Summary(kTolerance);
  // Not a near miss: the mean alone is well past its tolerance.
  EXPECT_GT(r.meanAbsDb, 2.0 * kTolerance.meanAbsDb) << r.Summary(kTolerance);
  std::cout << "[mutated] " << m.name << ": " << r.Summary(kTolerance) << "\n";
}

INSTANTIATE_TEST_SUITE_P(Instruments, MutatedSound, ::testing::ValuesIn(kMutations),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace msd::test
