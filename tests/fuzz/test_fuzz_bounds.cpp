// The fuzz build's bounds (engine/limits.h, issue 28): built and run in every build. In the
// fuzz build (-DMSD_FUZZ=ON, FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION) the loader refuses a
// scene just over them with its one-line error; every other build loads the same scene, its
// limits being engine/defs.h's kMaxMasses and kMaxLinks, which hold in both.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/defs.h"
#include "engine/limits.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

std::string LoadError(const std::string& text, const std::string& file = "bounds.toml") {
  try {
    LoadSceneText(text, file);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

// A 1-D chain of `count` masses with links (count - 1 of them), under `model` lines.
std::string Chain(long long count, const std::string& model = "") {
  return "[model]\ndims = 1\n" + model +
         "[[generate]]\ntype = \"chain\"\ncount = " + std::to_string(count) +
         "\nlink = { stiffness = 0.1, damping = 0.01 }\n";
}

// Refused with `words` in the fuzz build, loaded in the others.
void ExpectFuzzBuildRefuses(const std::string& error, const std::string& words) {
  if constexpr (kFuzzBuild) {
    EXPECT_NE(error.find(words), std::string::npos) << error;
  } else {
    EXPECT_EQ(error, "");
  }
}

TEST(FuzzBounds, AChainJustOverTheSceneBoundIsRefusedInTheFuzzBuildOnly) {
  const long long count = kMaxFuzzSceneElements / 2 + 1;  // count + count - 1 = bound + 1
  ExpectFuzzBuildRefuses(LoadError(Chain(count)),
                         "bounds.toml:5: generate[0].count: makes " + std::to_string(count) +
                             " masses and " + std::to_string(count - 1) +
                             " links x 1 dims = " + std::to_string(kMaxFuzzSceneElements + 1) +
                             "; the fuzz build takes at most " +
                             std::to_string(kMaxFuzzSceneElements));
  EXPECT_EQ(LoadError(Chain(count - 1)), "");  // at the bound: loaded in every build
}

TEST(FuzzBounds, SubstepsAndDimsCountInTheFuzzBuild) {
  // 100 masses and 99 links: 199 x 200 substeps = 39,800.
  ExpectFuzzBuildRefuses(LoadError(Chain(100, "substeps = 200\n")),
                         "generate[0].count: makes 100 masses and 99 links x 1 dims x 200 "
                         "substeps = 39800; the fuzz build takes at most");
  const std::string wide =
      "[model]\ndims = 32\n[[generate]]\ntype = \"chain\"\ncount = 1100\n";  // 35,200
  ExpectFuzzBuildRefuses(LoadError(wide), "makes 1100 masses and 0 links x 32 dims = 35200");
}

TEST(FuzzBounds, EveryFlocksSearchIsBoundedInTheFuzzBuild) {
  // 210^2 x 3 = 132,300 > 2^17; the other builds bound the search above 3-D only.
  const std::string flock = "[model]\ndims = 3\n[[generate]]\ntype = \"flock\"\ncount = 210\n";
  ExpectFuzzBuildRefuses(LoadError(flock),
                         "generate[0].count: 210 birds in 3-D: the neighbour search compares "
                         "count x count x dims = 132300 values a tick; the fuzz build takes at "
                         "most 131072");
}

TEST(FuzzBounds, AScriptsLinksCountInTheFuzzBuild) {
  // 200 masses named n, each linked to each other by one message: 200 x 199 = 39,800 links,
  // within the 65,536 links made through names (kMaxLinksByName), over the fuzz build's bound.
  const auto dir =
      std::filesystem::temp_directory_path() / ("msd_fuzz_bounds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream script(dir / "links.msd");
    script << "dims 1\n";
    for (int i = 0; i < 200; ++i) script << "mass n mobile 1 " << i << "\n";
    script << "link l n n 0.1 0\n";
  }
  const std::string scene = "[model]\ndims = 1\nscript = \"links.msd\"\n";
  const std::string error = LoadError(scene, (dir / "bounds.toml").string());
  std::filesystem::remove_all(dir);
  ExpectFuzzBuildRefuses(
      error, "bounds.toml:3: model.script: makes 200 masses and 39800 links x 1 dims = 40000");
}

TEST(FuzzBounds, TheNormalLimitsHoldInEveryBuild) {
  const std::string grid =
      "[model]\ndims = 2\n[[generate]]\ntype = \"grid\"\nrows = 100000\ncols = 100000\n";
  EXPECT_NE(
      LoadError(grid).find("rows: makes 10000000000 masses; at most " + std::to_string(kMaxMasses)),
      std::string::npos)
      << LoadError(grid);
}

}  // namespace
}  // namespace msd
