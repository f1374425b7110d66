// Spectrogram regression tests: each bundled instrument, rendered from its demo gesture or
// MIDI file, against its golden render in tests/golden/, a `msdsynth check` folder
// (tests/golden/README.md). The ctest `golden_check` runs `msdsynth check tests/golden`; the
// tests here call the same code (render/check_case.h, fileformats/sound_compare.h), and show that
// the check fails when the sound changes.
//
// Metric: CompareSounds (docs/regression.md) over the cells within 60 dB of the loudest.
// Tolerance (the cases' tolerance_db and frame_tolerance_db): mean |dB diff| <= 0.5 dB and
// worst-frame LSD <= 3 dB. The same build scores about 2e-5 dB (the goldens' 24-bit
// quantisation); a semitone or a remapped partial scores several dB (margins in
// docs/figures.md).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "fileformats/sound_compare.h"
#include "fileformats/wav_reader.h"
#include "render/check_case.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

const char* const kPresets[] = {"additive", "granular", "scale13",   "sine",
                                "string",   "membrane", "keys",      "bell",
                                "delaunay", "flock",    "mdlstring", "bowed"};

render::CheckCase GoldenCase(const std::string& preset) {
  return render::LoadCheckCase(SourcePath("tests/golden/" + preset + ".check.toml"));
}

class GoldenRender : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenRender, MatchesTheStoredRender) {
  const render::CheckCase c = GoldenCase(GetParam());
  const render::WavData golden = render::ReadWav(c.golden);
  const render::SoundComparison r =
      render::CompareSounds(golden, render::RenderCheckCase(c), c.compare);
  // A golden of silence would pass a silent render: the instrument must sound.
  EXPECT_GT(r.reference.front().db.Max(), -40.0f);
  EXPECT_TRUE(r.same) << c.stem << ": " << r.Line();
  EXPECT_GT(r.metric.activeCells, r.reference.front().frames() * 4)
      << "too few active cells to judge";
  std::cout << "[golden] " << c.stem << ": " << r.Line() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Instruments, GoldenRender, ::testing::ValuesIn(kPresets),
                         [](const auto& info) { return std::string(info.param); });

// The check must fail when the sound changes. Each mutation is small and musical: a
// semitone, or one mapping pointed at another mass.
struct Mutation {
  const char* name;
  const char* preset;
  void (*apply)(SceneDef&, std::vector<render::TimedMidiEvent>&);
};

const double kSemitone = std::pow(2.0, 1.0 / 12.0);

const Mutation kMutations[] = {
    {"AdditivePartialsUpASemitone", "additive",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (float& f : d.voices.at(0).frequencies) f = static_cast<float>(f * kSemitone);
     }},
    {"AdditiveMass25FeedsMass22sPartials", "additive",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       // The first two chosen masses swap partials: mass 25 now sounds at 330/440 Hz.
       for (MappingDef& m : d.mappings)
         if (m.mass == 25)
           m.mass = 22;
         else if (m.mass == 22)
           m.mass = 25;
     }},
    {"GranularPitchUpASemitone", "granular",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       d.voices.at(0).pitch = static_cast<float>(d.voices.at(0).pitch * kSemitone);
     }},
    {"Scale13TonicUpASemitone", "scale13",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) { d.voices.at(0).tonic += 1.0f; }},
    {"SineNotesUpASemitone", "sine",
     [](SceneDef&, std::vector<render::TimedMidiEvent>& midi) {
       for (auto& e : midi)
         if (e.kind() == 0x80 || e.kind() == 0x90) ++e.data1;
     }},
    {"StringUpASemitone", "string",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (LinkDef& l : d.links) l.stiffness *= kSemitone * kSemitone;  // f ~ sqrt(K) here
     }},
    {"MembraneHeardAtAnotherMass", "membrane",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) { d.listens.at(0).mass = 66; }},
    // Polyphonic presets retune every copy to its note, so a stiffness change is undone:
    // the notes move instead.
    {"KeysNotesUpASemitone", "keys",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (GestureDef& g : d.gestures)
         if (g.kind == GestureDef::Kind::kNote) ++g.number;
     }},
    {"DelaunayUpASemitone", "delaunay",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (LinkDef& l : d.links) l.stiffness *= kSemitone * kSemitone;  // f ~ sqrt(K) here
     }},
    // The same preset on the mesh of another seed: the same counts of rim and inner points,
    // the same strike and mic numbers, another triangulation.
    {"DelaunayMeshOfAnotherSeed", "delaunay",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       std::ifstream in(d.file);
       std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
       text.replace(text.find("seed = 18"), 9, "seed = 19");
       d = LoadSceneText(text, d.file);
     }},
    // bowed (docs/mpe.md): its MPE demo's notes a semitone up, and its bow pressure (the
    // expression's out) halved.
    {"BowedNotesUpASemitone", "bowed",
     [](SceneDef&, std::vector<render::TimedMidiEvent>& midi) {
       for (auto& e : midi)
         if (e.kind() == 0x80 || e.kind() == 0x90) ++e.data1;
     }},
    {"BowedPressureHalved", "bowed",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (ExpressionDef& e : d.expressions)
         if (e.param == ExpressionParam::kDamping) e.outMax /= 2;
     }},
    {"BellNotesUpASemitone", "bell",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       for (GestureDef& g : d.gestures)
         if (g.kind == GestureDef::Kind::kNote) ++g.number;
     }},
    // The flock: the voice a semitone up, and the birds' field of view narrowed (the
    // physics, heard only through the descriptors).
    {"FlockPitchUpASemitone", "flock",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       d.voices.at(0).pitch = static_cast<float>(d.voices.at(0).pitch * kSemitone);
     }},
    {"FlockFieldOfViewNarrowed", "flock",
     [](SceneDef& d, std::vector<render::TimedMidiEvent>&) {
       d.flock->rule.fieldOfViewDegrees = 120;
     }},
};

class MutatedSound : public ::testing::TestWithParam<Mutation> {};

TEST_P(MutatedSound, FailsTheGoldenCheck) {
  const Mutation& m = GetParam();
  const render::CheckCase c = GoldenCase(m.preset);
  SceneDef def = LoadPresetDef(m.preset);
  RenderSpec spec;
  spec.seconds = c.seconds;
  spec.blockFrames = c.block;
  spec.midi = DemoMidi(def);
  m.apply(def, spec.midi);
  render::WavData now;
  now.sampleRate = static_cast<int>(kRate);
  now.channels = 1;  // the bundled presets are mono
  now.interleaved = RenderMono(def, spec);
  for (float& x : now.interleaved) x = std::clamp(x, -1.0f, 1.0f);
  const render::SoundComparison r =
      render::CompareSounds(render::ReadWav(c.golden), now, c.compare);
  EXPECT_FALSE(r.same) << m.name << " slipped through: " << r.Line();
  // Not a near miss: the mean alone is well past its tolerance.
  EXPECT_GT(r.metric.meanAbsDb, 2.0 * c.compare.tolerance.meanAbsDb) << r.Line();
  std::cout << "[mutated] " << m.name << ": " << r.Line() << "\n";
}

INSTANTIATE_TEST_SUITE_P(Instruments, MutatedSound, ::testing::ValuesIn(kMutations),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace msd::test
