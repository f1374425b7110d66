// Hostile command lines (issue 11): numeric flags refuse NaN, infinities and out-of-range
// values with the flag's name; outputs never replace an input, a device or a user's OUT.tmp.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <filesystem>
#include <string>

#include "cli_util.h"

namespace msd::cli::test {
namespace {

void ExpectFlagRefused(const std::string& args, const std::string& flag) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  const std::string out = dir.Path("out");
  const Result r = RunMsdsynth(dir, args + " " + script + " -o " + out);
  EXPECT_NE(r.status, 0) << args;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(flag + ":"), std::string::npos) << args << ": " << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << args;
}

TEST(HostileCli, NumericFlagsRefuseNanInfinityAndHugeValues) {
  ExpectFlagRefused("simulate --ticks 99999999999999999999", "--ticks");
  ExpectFlagRefused("simulate --ticks nan", "--ticks");
  ExpectFlagRefused("simulate --ticks 0x10", "--ticks");
  ExpectFlagRefused("simulate --ticks 10 --every 0", "--every");
  ExpectFlagRefused("render --seconds nan", "--seconds");
  ExpectFlagRefused("render --rate nan", "--rate");
  ExpectFlagRefused("render --rate inf", "--rate");
  ExpectFlagRefused("render --fps nan --video v", "--fps");
}

TEST(HostileCli, TicksAreDecimalNotOctal) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  const Result r = RunMsdsynth(dir, "simulate " + script + " --ticks 010");
  ASSERT_EQ(r.status, 0) << r.err;
  // A header and one row per mass for ticks 0..10: 1 + 2 * 11 lines (octal 010 gave 2 * 9).
  EXPECT_EQ(Lines(r.out), 1 + 2 * 11) << r.out;
}

TEST(HostileCli, TraceOfAMissingMassIsRefused) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  const Result r =
      RunMsdsynth(dir, "render " + script + " --seconds 0.01 --trace " + dir.Path("t.csv") +
                           " --trace-mass 999 -o " + dir.Path("o.wav"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--trace-mass: no mass has creation number 999"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("o.wav")));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("t.csv")));
}

TEST(HostileCli, AnOutputThatIsTheInputIsRefusedAndTheInputKept) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  std::filesystem::create_symlink(script, dir.Path("alias.msd"));
  for (const std::string& cmd : {"simulate " + script + " --ticks 5 -o " + script,
                                 "simulate " + script + " --ticks 5 -o " + dir.Path("alias.msd"),
                                 "render " + script + " --seconds 0.01 -o " + script}) {
    const Result r = RunMsdsynth(dir, cmd);
    EXPECT_NE(r.status, 0) << cmd;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
    EXPECT_EQ(ReadFile(script), kScript) << cmd;
  }
}

// compare, check and accuracy register their inputs too: an output that is, or resolves to,
// one of them (or to another output of the same command) is refused before anything is
// written, and the input is kept.
TEST(HostileCli, CompareCheckAndAccuracyRefuseAnOutputThatIsAnInput) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  const std::string wav = dir.Path("a.wav");
  ASSERT_EQ(RunMsdsynth(dir, "render " + script + " --seconds 0.05 -o " + wav).status, 0);
  const std::string sound = ReadFile(wav);
  std::filesystem::create_symlink(wav, dir.Path("alias.wav"));
  for (const std::string& cmd :
       {"compare " + wav + " " + wav + " --json " + wav,
        "compare " + wav + " " + wav + " --png " + dir.Path("alias.wav")}) {
    const Result r = RunMsdsynth(dir, cmd);
    EXPECT_NE(r.status, 0) << cmd;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
    EXPECT_EQ(ReadFile(wav), sound) << cmd;
  }
  std::filesystem::create_directories(dir.Path("cases"));
  const std::string kase = dir.Write("cases/one.check.toml", "scene = \"" + script + "\"\n");
  Result r = RunMsdsynth(dir, "check " + dir.Path("cases") + " --update --junit " + kase);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(kase), "scene = \"" + script + "\"\n");
  r = RunMsdsynth(dir, "check " + dir.Path("cases") + " --update --junit " + script);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(script), kScript);
  EXPECT_FALSE(std::filesystem::exists(dir.Path("cases/one.golden.flac")));  // refused first
  // accuracy reads no file: its outputs must differ from each other (checked before the sweep).
  r = RunMsdsynth(dir,
                  "accuracy --quick -o " + dir.Path("t.csv") + " --prewarp " + dir.Path("./t.csv"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is written twice by this command"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("t.csv")));
}

TEST(HostileCli, DevNullStaysADeviceAndOutTmpIsKept) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  // A device node of our own, /dev/null's (1, 3): were the output renamed over it, the
  // machine's /dev/null would be spared.
  const std::string null = dir.Path("null");
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "mknod needs root (CAP_MKNOD) here";
  const Result r = RunMsdsynth(dir, "simulate " + script + " --ticks 5 -o " + null);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_character_file(null));
  const std::string mine = dir.Write("out.csv.tmp", "mine");
  EXPECT_EQ(RunMsdsynth(dir, "simulate " + script + " --ticks 5 -o " + dir.Path("out.csv")).status,
            0);
  EXPECT_EQ(ReadFile(mine), "mine");
}

TEST(HostileCli, FailedRenderLeavesNoVideoFrames) {
  ScratchDir dir;
  const std::string script = dir.Write("s.msd", kScript);
  // The WAV cannot be written (its folder is missing) after every frame was drawn.
  const Result r = RunMsdsynth(dir, "render " + script + " --seconds 0.2 --video " +
                                        dir.Path("frames") + " -o " + dir.Path("no/such/o.wav"));
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.Path("frames/frame-00000.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("frames")));
}

}  // namespace
}  // namespace msd::cli::test
