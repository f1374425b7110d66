// Structural edits while playing (issue 6): prepared on the player's copy of the model off the
// audio thread, installed through a SceneCommand, they give exactly the motion of the same
// messages applied in place by a script's `at TICK` schedule.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "instruments/play/scene_edit.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

const char* kChain =
    "dims 2\n"
    "mass end fixed 1 0 0\n"
    "mass m mobile 1 1 0.2\n"
    "mass m mobile 1 2 -0.1\n"
    "mass m mobile 1 3 0.3\n"
    "mass m mobile 1 4 0\n"
    "mass m mobile 1 5 -0.2\n"
    "mass end fixed 1 6 0\n"
    "link chain 0 1 0.05 0.01\n"
    "link chain 1 2 0.05 0.01\n"
    "link chain 2 3 0.05 0.01\n"
    "link chain 3 4 0.05 0.01\n"
    "link chain 4 5 0.05 0.01\n"
    "link chain 5 6 0.05 0.01\n"
    "setL chain 0.8\n";

std::string Write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "msd_test_edit";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

constexpr int kTickFrames = 240;  // a tick every 240 samples: 200 Hz at 48 kHz

std::vector<double> Positions(const ScenePlayer& p) {
  std::vector<double> x;
  for (int id = 0; id < 7; ++id)
    for (int a = 0; a < 2; ++a) x.push_back(p.MassValue(id, a, 0));
  return x;
}

TEST(SceneEdit, InstalledEditsMoveTheModelExactlyAsScheduledMessages) {
  const std::vector<std::string> edits = {"setLMax chain 1.1", "setPow 2 2", "deleteMass 4",
                                          "setFixed 1"};
  std::string scheduled = kChain;
  for (const auto& e : edits) scheduled += "at 50 " + e + "\n";
  ScenePlayer inPlace(LoadScene(Write("scheduled.msd", scheduled)), 48000, kTickFrames);
  ScenePlayer live(LoadScene(Write("plain.msd", kChain)), 48000, kTickFrames);
  std::vector<float> out(kTickFrames);
  for (int block = 0; block < 200; ++block) {
    if (block == 50)  // before tick 50, as `at 50` is
      for (const auto& e : edits) {
        live.Apply(SceneCommand::Edit{live.PrepareEdit(e)});  // off the audio thread in a host
      }
    inPlace.Process({}, out, kTickFrames);
    live.Process({}, out, kTickFrames);
    live.CollectEdits();
  }
  const auto a = Positions(inPlace), b = Positions(live);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(live.EditsInstalled(), edits.size());  // every plan fitted: nothing rebuilt in place
  EXPECT_EQ(live.EditsRebuiltInPlace(), 0u);
  // The edits did something: mass 4 is gone (reads 0) and mass 1 stopped where it was.
  EXPECT_EQ(b[4 * 2], 0.0);
  ScenePlayer unedited(LoadScene(Write("plain2.msd", kChain)), 48000, kTickFrames);
  for (int block = 0; block < 200; ++block) unedited.Process({}, out, kTickFrames);
  EXPECT_NE(Positions(unedited), b);
}

TEST(SceneEdit, LinkKindEditTicksAsTheLinkCreatedWithThatKind) {
  // setLinkKind (no msd message does it): link 2 (masses 2-3) turned tangential along x before
  // the first tick runs bit for bit as the scene that creates it so (both with L0 = 0.8).
  std::string created = kChain;
  created.replace(created.find("link chain 2 3 0.05 0.01\n"),
                  std::string("link chain 2 3 0.05 0.01\n").size(),
                  "tLink chain 2 3 0.05 0.01 1 0\n");
  ScenePlayer reference(LoadScene(Write("tangential.msd", created)), 48000, kTickFrames);
  ScenePlayer live(LoadScene(Write("plain4.msd", kChain)), 48000, kTickFrames);
  live.Apply(SceneCommand::Edit{live.PrepareEdit("setLinkKind 2 tangential 1 0")});
  std::vector<float> out(kTickFrames);
  for (int block = 0; block < 200; ++block) {
    if (block == 120) {  // and back to plain while it moves: installed, not rebuilt
      live.Apply(SceneCommand::Edit{live.PrepareEdit("setLinkKind chain plain")});
    }
    reference.Process({}, out, kTickFrames);
    live.Process({}, out, kTickFrames);
    live.CollectEdits();
    if (block == 119) {
      const auto a = Positions(reference), b = Positions(live);
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    }
  }
  EXPECT_EQ(live.EditsInstalled(), 2u);
  EXPECT_EQ(live.EditsRebuiltInPlace(), 0u);
  EXPECT_NE(Positions(reference), Positions(live));  // plain again: the motions part
}

TEST(SceneEdit, BadEditsAreRefusedWithOneLineAndChangeNothing) {
  ScenePlayer p(LoadScene(Write("plain3.msd", kChain)), 48000, kTickFrames);
  for (const char* bad :
       {"setK nolink 1", "setLMax nolink 1", "setPow chain nan", "deleteMass", "deleteMass 99",
        "setLinkKind 2 table", "setLinkKind 2 tangential 1", "setLinkKind 2 normal 0 0",
        "setLinkKind 2 plain 1 0", "setLinkKind 2 tangential 1 x"}) {
    try {
      delete p.PrepareEdit(bad);
      FAIL() << "accepted: " << bad;
    } catch (const ScriptError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("edit: ", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
  // The copy did not change: a good edit still fits the live structure.
  p.Apply(SceneCommand::Edit{p.PrepareEdit("deleteLink 2")});
  EXPECT_EQ(p.EditsInstalled(), 1u);
  EXPECT_EQ(p.CollectEdits(), 1);
}

}  // namespace
}  // namespace msd
