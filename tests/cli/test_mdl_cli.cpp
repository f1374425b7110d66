// The .mdl contract through the built program (docs/mdl.md): render, simulate and export of a
// .mdl, and a refused module as one line FILE:LINE: MODULE: why with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_util.h"

namespace msd::cli::test {
namespace {

using namespace msd::cli::test;  // cli_util.h: ScratchDir, Result, RunMsdsynth

const char* const kModel =
    "@K param 0.1\n@g ground 0.\n@a mass 1 0. 0.\n@b mass 1 0. 0.\n@c mass 1 0. 0.\n"
    "@s1 springDamper @g @a K 0.001\n@s2 springDamper @a @b K 0.001\n"
    "@s3 springDamper @b @c K 0.001\n@s4 springDamper @c @g K 0.001\n"
    "@in1 frcInput @a\n@out1 posOutput @b\n@out2 posOutput @c\n@out3 frcOutput @a\n";

TEST(MdlCli, RenderWritesOneChannelAnOutput) {
  ScratchDir dir;
  const std::string model = dir.Write("m.mdl", kModel);
  const Result r =
      RunMsdsynth(dir, "render " + model + " --seconds 0.2 --float -o " + dir.Path("m.wav"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string wav = ReadFile(dir.Path("m.wav"));
  ASSERT_GT(wav.size(), 44u + 0.2 * 48000 * 3 * 4 - 1);
  EXPECT_EQ(static_cast<unsigned char>(wav[22]), 3);  // channels: one an output
  EXPECT_EQ(wav[23], 0);
}

TEST(MdlCli, SimulateNamesTheMassesByTheirLabels) {
  ScratchDir dir;
  const std::string model = dir.Write("m.mdl", kModel);
  const Result r = RunMsdsynth(dir, "simulate " + model + " --ticks 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("0,1,a,0\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2,3,c,"), std::string::npos) << r.out;
}

TEST(MdlCli, ARefusedModuleIsOneLineAndWritesNothing) {
  ScratchDir dir;
  const std::string model =
      dir.Write("bad.mdl", std::string(kModel) + "@m stiffString 10 1 0.1\n");  // too few
  const std::string out = dir.Path("bad.wav");
  const Result r = RunMsdsynth(dir, "render " + model + " -o " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(model + ":14: stiffString: "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(MdlCli, ExportWritesAModelThatLoadsAgain) {
  ScratchDir dir;
  const std::string model = dir.Write("m.mdl", kModel);
  const Result r = RunMsdsynth(dir, "export " + model + " -o " + dir.Path("x.mdl"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Result a = RunMsdsynth(dir, "simulate " + model + " --ticks 500 --every 50");
  const Result b = RunMsdsynth(dir, "simulate " + dir.Path("x.mdl") + " --ticks 500 --every 50");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const Result bad = RunMsdsynth(dir, "export additive -o " + dir.Path("y.mdl"));
  EXPECT_NE(bad.status, 0);
  EXPECT_EQ(Lines(bad.err), 1) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("y.mdl")));
}

}  // namespace
}  // namespace msd::cli::test
