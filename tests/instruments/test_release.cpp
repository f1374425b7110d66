// Every polyphonic preset's release does what its file says (issue 30): 3 × release_s after a
// note-off the level is at least 30 dB under the held level (release_s is the time to fall
// 20 dB, instruments/play/retune.h). The bell, a plate under tension struck across its plane, did
// not decay at all: its link dampers act along the links and it moves across them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "instruments/play/polyphony.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

double RmsDb(const std::vector<float>& x, double from, double to) {
  double sum = 0;
  const auto a = static_cast<std::size_t>(from * kRate), b = static_cast<std::size_t>(to * kRate);
  for (std::size_t i = a; i < b && i < x.size(); ++i) sum += static_cast<double>(x[i]) * x[i];
  return 10 * std::log10(sum / static_cast<double>(b - a) + 1e-30);
}

std::vector<std::string> PolyphonicPresets() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(SourcePath("presets"))) {
    const std::string name = e.path().filename().string();
    if (!std::filesystem::exists(e.path() / (name + ".toml"))) continue;
    if (LoadPresetDef(name).polyphony > 0) out.push_back(name);
  }
  return out;
}

TEST(Release, EveryPolyphonicPresetFalls30DbIn3ReleaseTimes) {
  const std::vector<std::string> presets = PolyphonicPresets();
  ASSERT_GE(presets.size(), 2u);  // bell and keys at least
  for (const std::string& name : presets) {
    SCOPED_TRACE(name);
    SceneDef def = LoadPresetDef(name);
    def.gestures.clear();  // only the note below
    ASSERT_FALSE(def.notes.empty());
    const NoteBinding& b = def.notes[0];
    const int note = std::clamp(60, b.low, b.high);
    const double release = b.releaseTicks / def.clock.hz;  // seconds (the scene ticks at kRate)
    const double off = 0.5;
    RenderSpec spec;
    spec.seconds = off + 3 * release + 0.05;
    spec.midi = {{0.0, 0x90, static_cast<std::uint8_t>(note), 100},
                 {off, 0x80, static_cast<std::uint8_t>(note), 0}};
    const std::vector<float> y = RenderMono(def, spec);
    const double held = RmsDb(y, off - 0.1, off);
    const double after = RmsDb(y, off + 3 * release - 0.025, off + 3 * release + 0.025);
    std::printf("[release] %s: held %.1f dB, %.2f s (3 x release_s) after the note-off %.1f dB\n",
                name.c_str(), held, 3 * release, after);
    EXPECT_GT(held, -60.0) << "the held note sounds";
    EXPECT_LE(after, held - 30.0) << "held " << held << " dB, 3 x release_s (" << release
                                  << " s) after the note-off " << after << " dB";
  }
}

TEST(Release, TheBellsLoadNoteSaysItsDampersDoNotReachTheLowestMode) {
  const SceneDef def = LoadPresetDef("bell");
  Polyphony p(def, kRate);
  EXPECT_LT(p.Tuning().reach, kMinReach);
  EXPECT_NE(p.LoadNote().find("moves across the links"), std::string::npos) << p.LoadNote();
  // Its decay_s = 0.4 does not damp the lowest mode: the note says so, with no number.
  EXPECT_NE(p.LoadNote().find("does not damp the lowest mode"), std::string::npos) << p.LoadNote();
  // The keys' string moves along its links: its dampers reach the mode, no such note.
  Polyphony keys(LoadPresetDef("keys"), kRate);
  EXPECT_NEAR(keys.Tuning().reach, 1.0, 1e-6);
  EXPECT_EQ(keys.LoadNote().find("moves across"), std::string::npos) << keys.LoadNote();
}

}  // namespace
}  // namespace msd::test
