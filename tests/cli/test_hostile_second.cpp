// The second hostile run (issue 28) at the command line: outputs checked against every file a
// run reads, the scene's includes too (H10), and `-o -` as standard output (H25).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_util.h"

namespace msd::cli::test {
namespace {

// H10: `check DIR --junit S` where S is the script a case's scene includes overwrote the
// script with JUnit XML (exit 0): only case files, their scene and MIDI and goldens counted.
TEST(HostileSecondCli, CheckRefusesAJunitThatIsAFileTheScenesRead) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  const std::string scene = dir.Write("scene.toml", "[model]\ndims = 1\nscript = \"s.msd\"\n");
  std::filesystem::create_directories(dir.Path("cases"));
  dir.Write("cases/one.check.toml", "scene = \"" + scene + "\"\nseconds = 0.05\n");
  for (const std::string& out : {script, dir.Path("./s.msd")}) {
    const Result r = RunMsdsynth(dir, "check " + dir.Path("cases") + " --update --junit " + out);
    EXPECT_NE(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
    EXPECT_EQ(ReadFile(script), kScript);
  }
}

// H25: `simulate S --ticks 1 -o -` wrote a file named `-`.
TEST(HostileSecondCli, DashIsStandardOutput) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  std::filesystem::remove("-");
  const Result r = RunMsdsynth(dir, "simulate " + script + " --ticks 1 -o -");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("tick,mass,name,x1\n", 0), 0u) << r.out;
  EXPECT_FALSE(std::filesystem::exists("-"));
}

// H17: an external-clock scene rendered silence with rc 0 and no word. (The load-time warning
// of `play` when the ticks alone pass the budget is not tested here: a play of such a scene
// with no sound device stalls its timer on a loaded machine.)
TEST(HostileSecondCli, SilentAcceptsOfTheClockAreSaid) {
  ScratchDir dir;
  const std::string external = dir.Write(
      "e.toml", "[model]\ndims = 1\ntick_rate = \"external\"\n[[mass]]\nposition = [0]\n");
  Result r = RunMsdsynth(dir, "render " + external + " --seconds 0.05 -o " + dir.Path("e.wav"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("tick_rate = \"external\": the model ticks only on a live bang"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("e.wav")));
}

}  // namespace
}  // namespace msd::cli::test
