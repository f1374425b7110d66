// The plugin's state round trip through lilv: an instance whose scene was changed (patch:Set
// #scene), with two macros moved and two edits applied (patch:Set #edit), is saved to a
// folder (the scene's path through map_path) and read back; a new instance restored from it
// through the worker renders the same as the first after activate() (its load state), and
// both differ from the scene without the macros and edits (the state carries them).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fileformats/midi_file.h"
#include "tests/lv2/lilv_test_host.h"

namespace msd::lv2test {
namespace {

constexpr double kStateRate = 48000;

float WorstDifference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

float Peak(const std::vector<float>& a) {
  float p = 0;
  for (float x : a) p = std::max(p, std::fabs(x));
  return p;
}

TEST(Lv2State, SavedSessionReopensSoundingTheSame) {
  const std::string bundle = MSD_LV2_BUNDLE_DIR;
  const std::string scene = bundle + "/scenes/scale13/scale13.toml";
  const auto midi = render::ReadMidiFile(bundle + "/scenes/scale13/scale13-demo.mid");
  PluginWorld world(bundle);
  std::vector<float> l, r;

  TestInstance a(world, kStateRate, 256);
  a.Activate();
  a.Run(64, nullptr, nullptr);  // plays additive, the default
  a.QueuePatchSet(std::string(kNs) + "scene", scene, true);
  a.Run(64, nullptr, nullptr);
  a.Settle();
  a.SetControl("macro1", 0.8f);  // scale13: CC 1 moves the tonic
  a.SetControl("macro3", 0.25f);
  a.Run(64, nullptr, nullptr);
  a.QueuePatchSet(std::string(kNs) + "edit", "setK degrees 0.05", false);
  a.QueuePatchSet(std::string(kNs) + "edit", "setD centre 0.2", false);
  a.Run(64, nullptr, nullptr);
  a.Settle();
  a.Run(64, nullptr, nullptr);
  EXPECT_NE(a.NotifyText().find(scene), std::string::npos) << a.NotifyText();

  const auto dir = std::filesystem::temp_directory_path() / "msd_lv2_state";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  LilvState* saved = a.SaveState(dir.string());
  {  // what the file holds: the path, the two edits in order, the macros
    std::ifstream in(dir / "state.ttl");
    std::stringstream ttl;
    ttl << in.rdbuf();
    const std::string text = ttl.str();
    EXPECT_NE(text.find("scale13.toml"), std::string::npos) << text;
    const auto k = text.find("setK degrees 0.05"), d = text.find("setD centre 0.2");
    EXPECT_NE(k, std::string::npos) << text;
    EXPECT_NE(d, std::string::npos) << text;
    EXPECT_LT(k, d) << "the edits in the order applied";
    EXPECT_NE(text.find("macro1"), std::string::npos) << text;
  }

  TestInstance b(world, kStateRate, 256);
  b.Activate();
  b.Restore(saved);
  b.Settle();  // the restore's load runs on the worker and swaps in
  lilv_state_free(saved);

  a.Activate();  // back to its load state: scene, edits and macros, at t = 0
  std::vector<float> outA, outB, outPlain;
  a.Render(3.0, 64, midi, outA, r);
  b.Render(3.0, 64, midi, outB, r);
  EXPECT_GT(Peak(outA), 1e-3f);
  EXPECT_EQ(WorstDifference(outA, outB), 0.0f) << "restored instance sounds different";

  // The same scene without the macros and edits sounds different: the state matters.
  TestInstance c(world, kStateRate, 256);
  c.Activate();
  c.QueuePatchSet(std::string(kNs) + "scene", scene, true);
  c.Run(64, nullptr, nullptr);
  c.Settle();
  c.Activate();
  c.Render(3.0, 64, midi, outPlain, r);
  EXPECT_GT(WorstDifference(outA, outPlain), 1e-3f);
}

// A bad scene file is refused with its error line in the host's log; the old scene plays on.
TEST(Lv2State, BadSceneIsRefusedAndTheOldOnePlaysOn) {
  const std::string bundle = MSD_LV2_BUNDLE_DIR;
  const auto dir = std::filesystem::temp_directory_path() / "msd_lv2_bad";
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "bad.toml").string();
  std::ofstream(bad) << "[scene]\nname = \"bad\"\n[model]\ndims = 99999999999\n";
  PluginWorld world(bundle);
  TestInstance a(world, kStateRate, 256), ref(world, kStateRate, 256);
  a.Activate();
  ref.Activate();
  std::vector<float> outA, outRef, r;
  a.Render(1.0, 64, {}, outA, r);
  ref.Render(1.0, 64, {}, outRef, r);
  a.QueuePatchSet(std::string(kNs) + "scene", bad, true);
  // The plugin is silent until played (issue 30): a key pushes mass 25, so that "plays on"
  // is heard, not only the same silence.
  const std::vector<render::TimedMidiEvent> key{{0.1, 0x90, 72, 100}, {0.6, 0x80, 72, 0}};
  a.Render(1.5, 64, key, outA, r);  // the worker refuses it after the first block
  ref.Render(1.5, 64, key, outRef, r);
  EXPECT_EQ(WorstDifference(outA, outRef), 0.0f) << "additive did not play on";
  ASSERT_FALSE(a.Log().empty());
  EXPECT_NE(a.Log().back().find(bad + ":"), std::string::npos) << a.Log().back();
  EXPECT_GT(Peak(outA), 1e-3f);
}

}  // namespace
}  // namespace msd::lv2test
