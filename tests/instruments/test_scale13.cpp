// The 13-D evolving scale (§5.3.2, fig. 5.7): a note pushes its own axis; through the
// centre link's length (L0 = 0, P = 2) it pushes again every axis still displaced, so an
// earlier pitch sounds again, which plain sines never do; and an axis at rest stays at rest.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/midi_file.h"
#include "fileformats/midi_writer.h"
#include "fileformats/spectral_features.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr int kScaleFft = 4096;  // 11.7 Hz bins; degrees are 15.6 Hz apart or more
constexpr int kScaleHop = 480;   // 10 ms
constexpr double kTonicHz = 261.63;

double DegreeHz(int degree) {
  return kTonicHz * std::pow(2.0, degree / 12.0);
}

struct Note {
  double on, off;
  int key, velocity;
};

// Writes the notes as a Standard MIDI File with MidiFileWriter and reads it back, as
// `msdsynth render --midi` would.
std::vector<render::TimedMidiEvent> MidiOf(const std::string& name,
                                           const std::vector<Note>& notes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "msd_test_scale13";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".mid")).string();
  render::MidiFileWriter w;
  const int track = w.AddTrack();
  for (const Note& n : notes) {
    w.AddEventSeconds(track, n.on, 0x90, static_cast<std::uint8_t>(n.key),
                      static_cast<std::uint8_t>(n.velocity));
    w.AddEventSeconds(track, n.off, 0x80, static_cast<std::uint8_t>(n.key), 0);
  }
  w.Save(path);
  return render::ReadMidiFile(path);
}

render::Spectrogram Render(const std::string& preset,
                           const std::vector<render::TimedMidiEvent>& midi, double seconds = 3.0) {
  RenderSpec spec;
  spec.seconds = seconds;
  spec.midi = midi;
  return Analyse(RenderMono(LoadPresetDef(preset), spec), kScaleFft, kScaleHop);
}

std::vector<double> DegreeBand(const render::Spectrogram& s, int degree) {
  const double f = DegreeHz(degree);
  return render::BandEnergyDb(s, f - 6.0, f + 6.0);
}

double MeanPowerDb(const render::Spectrogram& s, const std::vector<double>& band, double t0,
                   double t1) {
  double p = 0.0;
  int n = 0;
  for (int f = FrameAt(s, t0); f <= FrameAt(s, t1); ++f, ++n) p += std::pow(10.0, band[f] / 10.0);
  return 10.0 * std::log10(p / n);
}

TEST(Scale13, SecondNoteReExcitesTheFirstPitchButNotInPlainSines) {
  // C4 (degree 0), then B4 (degree 11) 0.1 s later, while C4's axis is still displaced.
  const Note first{0.5, 2.5, 60, 110};
  const Note second{0.6, 2.5, 71, 127};
  const auto alone = MidiOf("first", {first});
  const auto both = MidiOf("both", {first, second});
  double gain[2] = {0.0, 0.0};
  const char* presets[2] = {"scale13", "sine"};
  for (int i = 0; i < 2; ++i) {
    const render::Spectrogram a = Render(presets[i], alone), b = Render(presets[i], both);
    const std::vector<double> bandA = DegreeBand(a, 0), bandB = DegreeBand(b, 0);
    // The renders agree until the second note ...
    EXPECT_EQ(MeanPowerDb(a, bandA, 0.5, 0.5), MeanPowerDb(b, bandB, 0.5, 0.5));
    // ... and C4's level over the 0.35 s after it tells whether B4 fed C4.
    gain[i] = MeanPowerDb(b, bandB, 0.65, 1.0) - MeanPowerDb(a, bandA, 0.65, 1.0);
    std::cout << "[scale13] " << presets[i] << ": C4 band after the B4 onset " << gain[i]
              << " dB against C4 alone\n";
  }
  // The centre link (P = 2) lengthens with B4 and pushes C4's axis again: C4 sounds louder.
  EXPECT_GT(gain[0], 4.0);  // measured 7.4 dB with the preset of this commit
  // Plain sines are independent voices: B4 leaves C4 as it was.
  EXPECT_LT(std::abs(gain[1]), 0.05);
}

TEST(Scale13, ANoteAtRestExcitesOnlyItsOwnAxis) {
  SceneDef def = LoadPresetDef("scale13");
  const int scale = def.mappings.at(0).mass;
  constexpr int kKey = 64, kAxis = 4;  // E4: degree 4
  RenderSpec spec;
  spec.seconds = 2.0;
  spec.midi = MidiOf("single", {{0.5, 1.0, kKey, 127}});
  double ownAxis = 0.0;
  long long otherAxisTicks = 0;
  spec.tickObserver = [&](const ScenePlayer& p) {
    for (int a = 0; a < p.Dims(); ++a) {
      const double x = p.MassValue(scale, a, 0);
      if (a == kAxis)
        ownAxis = std::max(ownAxis, std::abs(x));
      else if (x != 0.0 || p.MassValue(scale, a, 1) != 0.0)
        ++otherAxisTicks;
    }
  };
  const render::Spectrogram s = Analyse(RenderMono(def, spec), kScaleFft, kScaleHop);
  EXPECT_GT(ownAxis, 1e-3) << "the note should move its own axis";
  EXPECT_EQ(otherAxisTicks, 0) << "an axis at rest moved";
  // The sound: degree 4 only. With its own mapping taken out, the other 12 degrees must be
  // exactly silent; through the window's skirts a spectrogram band could not tell.
  def.mappings.erase(std::remove_if(def.mappings.begin(), def.mappings.end(),
                                    [](const MappingDef& m) { return m.index == kAxis; }),
                     def.mappings.end());
  ASSERT_EQ(def.mappings.size(), 12u);
  spec.tickObserver = nullptr;
  const std::vector<float> others = RenderMono(def, spec);
  float peak = 0.0f;
  for (float v : others) peak = std::max(peak, std::abs(v));
  EXPECT_EQ(peak, 0.0f) << "a degree at rest sounded";
  // While with its mapping the note does sound at its own pitch.
  const std::vector<double> own = DegreeBand(s, kAxis);
  EXPECT_GT(MaxOver(s, own, 0.5, 1.5), -40.0);
  EXPECT_NEAR(render::DominantPeakHz(s, 200.0, 600.0)[FrameAt(s, 0.7)], DegreeHz(kAxis), 2.0);
}

}  // namespace
}  // namespace msd::test
