// `msdsynth check`: a folder of cases rendered and compared with their goldens. A missing
// golden is an error, --update writes the goldens that differ or lack one, a changed scene
// differs (with its picture in --diff-dir and a JUnit failure), a broken case names its file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_util.h"
#include "tests/cli/regression_util.h"

namespace msd::cli::test {
namespace {

namespace fs = std::filesystem;

class Check : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_.Path("cases"));
    dir_.Write("cases/voice.toml", AdditiveScene());
    dir_.Write("cases/voice.check.toml", "scene = \"voice.toml\"\nseconds = 2\nmax_hz = 2000\n");
    dir_.Write("cases/plain.check.toml", "scene = \"sine\"\nseconds = 2\ntolerance_db = 0.5\n");
  }
  Result Run(const std::string& extra = "") {
    return RunMsdsynth(dir_, "check '" + dir_.Path("cases") + "' " + extra);
  }
  ScratchDir dir_;
};

TEST_F(Check, AMissingGoldenIsAnErrorUntilUpdate) {
  Result r = Run();
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("plain: error: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plain.golden.flac: no golden"), std::string::npos) << r.out;

  r = Run("--update");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("plain: updated plain.golden.flac (it had none)"), std::string::npos);
  EXPECT_NE(r.out.find("voice: updated voice.golden.flac (it had none)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_.Path("cases/voice.golden.flac")));
  EXPECT_FALSE(fs::exists(dir_.Path("cases/voice.golden.flac.tmp")));

  r = Run("--jobs 2");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("plain: same: mean ", 0), 0u) << r.out;  // sorted, whatever the jobs
  EXPECT_NE(r.out.find("\nvoice: same: mean "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("check: 2 cases: 2 same, 0 differ, 0 errors"), std::string::npos);
}

TEST_F(Check, AChangedSceneDiffersAndUpdateRewritesOnlyIt) {
  ASSERT_EQ(Run("--update").status, 0);
  const std::string plainGolden = ReadFile(dir_.Path("cases/plain.golden.flac"));
  dir_.Write("cases/voice.toml", AdditiveScene("gain = 0.6", "gain = 0.7"));
  const std::string junit = dir_.Path("report.xml"), diffs = dir_.Path("diffs");
  Result r = Run("--junit '" + junit + "' --diff-dir '" + diffs + "'");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("voice: differs: mean 1.3"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(diffs + "/voice.diff.png"));
  EXPECT_FALSE(fs::exists(diffs + "/plain.diff.png"));
  const std::string xml = ReadFile(junit);
  EXPECT_NE(xml.find("<testsuite name="), std::string::npos) << xml;
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname="), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"differs: mean 1.3"), std::string::npos) << xml;

  r = Run("--update");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("voice: updated voice.golden.flac (it differs: mean 1.3"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("plain: same"), std::string::npos) << r.out;
  EXPECT_EQ(Run().status, 0);

  r = Run("--update-all");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("plain: updated plain.golden.flac (rewritten)"), std::string::npos);
  // The renderer is deterministic, and so are the goldens' bytes.
  EXPECT_EQ(ReadFile(dir_.Path("cases/plain.golden.flac")), plainGolden);
}

TEST_F(Check, ATruncatedGoldenOrABrokenCaseIsAnError) {
  ASSERT_EQ(Run("--update").status, 0);
  const std::string golden = ReadFile(dir_.Path("cases/voice.golden.flac"));
  dir_.Write("cases/voice.golden.flac", golden.substr(0, golden.size() / 3));
  Result r = Run();
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("voice: error: " + dir_.Path("cases/voice.golden.flac") + ": truncated"),
            std::string::npos)
      << r.out;

  dir_.Write("cases/typo.check.toml", "scene = \"sine\"\ntolerance = 1\n");
  dir_.Write("cases/nowhere.check.toml", "scene = \"nowhere.toml\"\n");
  r = Run();
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("typo: error: " + dir_.Path("cases/typo.check.toml") + ":2: tolerance"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("nowhere: error: " + dir_.Path("cases/nowhere.check.toml") + ":1: scene"),
            std::string::npos)
      << r.out;

  r = RunMsdsynth(dir_, "check '" + dir_.Path("empty") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a directory of cases"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace msd::cli::test
