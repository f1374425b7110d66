// `msdsynth simulate` against the contract of docs/design.md: the CSV layout, --every, --what,
// --precision, the Faust mi.lib reference, and refused scripts.
#include <cmath>

#include "tests/cli/cli_util.h"

namespace msd::cli::test {
namespace {

const char* kTwoMasses =
    "dims 2\n"
    "mass a mobile 1 0.1 0\n"
    "mass b fixed 1 3 4\n"
    "forceX a 2\n";

TEST(Simulate, HeaderAndOneRowPerMassPerTick) {
  ScratchDir dir;
  const std::string scene = dir.Write("two.msd", kTwoMasses);
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(r.out);
  EXPECT_EQ(csv.header, "tick,mass,name,x1,x2");
  ASSERT_EQ(csv.rows.size(), 8u);  // ticks 0..3, two masses each
  for (size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_EQ(csv.rows[i].size(), 5u);
    EXPECT_EQ(csv.rows[i][0], std::to_string(i / 2));
    EXPECT_EQ(csv.rows[i][1], std::to_string(i % 2));  // creation number
    EXPECT_EQ(csv.rows[i][2], i % 2 ? "b" : "a");
  }
  // Round-trip precision (%.17g): 0.1 comes back as the same double.
  EXPECT_EQ(csv.rows[0][3], "0.10000000000000001");
  EXPECT_EQ(std::stod(csv.rows[0][3]), 0.1);
  // Tick t is the state after t steps: x[1] = 0.1 + F/M, then it coasts at 2 per tick.
  EXPECT_NEAR(std::stod(csv.rows[2][3]), 2.1, 1e-12);
  EXPECT_NEAR(std::stod(csv.rows[6][3]), 6.1, 1e-12);
  EXPECT_EQ(csv.rows[7][3], "3");
  EXPECT_EQ(csv.rows[7][4], "4");
}

TEST(Simulate, EveryEmitsTicksZeroKTwoK) {
  ScratchDir dir;
  const std::string scene = dir.Write("two.msd", kTwoMasses);
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 10 --every 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(r.out);
  ASSERT_EQ(csv.rows.size(), 8u);  // 0, 3, 6, 9
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(csv.rows[i][0], std::to_string(3 * (i / 2)));
  EXPECT_NEAR(std::stod(csv.rows[2][3]), 6.1, 1e-12);  // tick 3: 0.1 + 3 ticks at 2
}

TEST(Simulate, WhatSpeedAndForce) {
  ScratchDir dir;
  const std::string scene = dir.Write("two.msd", kTwoMasses);
  const Result speed = RunMsdsynth(dir, "simulate " + scene + " --ticks 2 --what speed");
  ASSERT_EQ(speed.status, 0) << speed.err;
  Csv csv = ParseCsv(speed.out);
  EXPECT_EQ(csv.header, "tick,mass,name,x1,x2");
  EXPECT_EQ(csv.rows[0][3], "0");  // at rest before the first step
  EXPECT_NEAR(std::stod(csv.rows[2][3]), 2.0, 1e-12);
  EXPECT_NEAR(std::stod(csv.rows[4][3]), 2.0, 1e-12);
  EXPECT_EQ(csv.rows[3][3], "0");  // the fixed mass
  const Result force = RunMsdsynth(dir, "simulate " + scene + " --ticks 2 --what force");
  ASSERT_EQ(force.status, 0) << force.err;
  csv = ParseCsv(force.out);
  EXPECT_EQ(csv.rows[0][3], "0");
  EXPECT_EQ(csv.rows[2][3], "2");  // the force of step 0, read at tick 1
  EXPECT_EQ(csv.rows[4][3], "0");  // a force message lasts one tick
}

TEST(Simulate, PrecisionFloatWritesFloats) {
  ScratchDir dir;
  const std::string scene = dir.Write("two.msd", kTwoMasses);
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 1 --precision float");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(r.out);
  EXPECT_EQ(csv.rows[0][3], "0.100000001");  // 0.1f in %.9g
  EXPECT_EQ(std::stof(csv.rows[0][3]), 0.1f);
  EXPECT_NEAR(std::stof(csv.rows[2][3]), 2.1f, 1e-6);
}

TEST(Simulate, IntegratorsRunAndDiffer) {
  ScratchDir dir;
  const std::string scene = dir.Write(
      "osc.msd", "dims 1\nmass g fixed 1 0\nmass a mobile 1 1\nlink l g a 0.1 0.01\nposX a 1.5\n");
  std::vector<double> last;
  for (const char* name : {"msd", "centred", "symplectic-euler", "verlet", "rk4"}) {
    const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 50 --integrator " + name +
                                          " --substeps 2 --every 50 -o " + dir.Path("o.csv"));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    const Csv csv = ParseCsv(ReadFile(dir.Path("o.csv")));
    ASSERT_EQ(csv.rows.size(), 4u);
    last.push_back(std::stod(csv.rows[3][3]));
  }
  for (size_t i = 1; i < last.size(); ++i) {
    EXPECT_NE(last[i], last[0]);
    EXPECT_NEAR(last[i], last[0], 0.05);  // the same oscillator, to each scheme's accuracy
  }
}

TEST(Simulate, MatchesFaustMiLibString) {
  ScratchDir dir;
  const std::string data = MSD_CLI_DATA;
  const Result r = RunMsdsynth(dir, "simulate " + data +
                                        "/faust-string60.msd --ticks 3999 --precision "
                                        "double -o " +
                                        dir.Path("s.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(ReadFile(dir.Path("s.csv")));
  std::vector<double> m2;
  for (const auto& row : csv.rows)
    if (row[2] == "m2") m2.push_back(std::stod(row[3]) - 3);
  std::vector<double> ref;
  std::istringstream in(ReadFile(data + "/faust-string60-m2.txt"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') ref.push_back(std::stod(line));
  ASSERT_EQ(ref.size(), 4000u);
  ASSERT_EQ(m2.size(), ref.size());
  double peak = 0, worst = 0;
  for (size_t t = 0; t < ref.size(); ++t) {
    peak = std::max(peak, std::abs(ref[t]));
    worst = std::max(worst, std::abs(m2[t] - ref[t]));
  }
  ASSERT_GT(peak, 1e-4);  // the pluck reached m2
  EXPECT_LT(worst, 1e-9 * peak);
}

TEST(Simulate, BadScriptFailsWithOneLineAndNoOutput) {
  ScratchDir dir;
  const std::string scene =
      dir.Write("bad.msd", "dims 1\nmass a mobile 1 0\nforceX nobody 1\nforceX a 1\n");
  const std::string out = dir.Path("out.csv");
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 10 -o " + out);
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(scene + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nobody"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  EXPECT_TRUE(r.out.empty());
}

TEST(Simulate, MissingScriptAndBadOptionsFail) {
  ScratchDir dir;
  Result r = RunMsdsynth(dir, "simulate " + dir.Path("none.msd") + " --ticks 1");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("none.msd"), std::string::npos) << r.err;
  const std::string scene = dir.Write("two.msd", kTwoMasses);
  r = RunMsdsynth(dir, "simulate " + scene + " --ticks 1 --what colour");
  EXPECT_NE(r.status, 0);
  r = RunMsdsynth(dir, "simulate " + scene + " --ticks 1 --integrator euler");
  EXPECT_NE(r.status, 0);
  r = RunMsdsynth(dir, "simulate " + scene);  // --ticks is required
  EXPECT_NE(r.status, 0);
}

TEST(Simulate, UnstableSceneWarnsOnStderrAndStillRuns) {
  ScratchDir dir;
  const std::string scene = dir.Write(
      "hot.msd", "dims 1\nmass g fixed 1 0\nmass wobbly mobile 1 1\nlink l g wobbly 3 1\n");
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 5");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("wobbly"), std::string::npos) << r.err;
  EXPECT_EQ(ParseCsv(r.out).rows.size(), 12u);
}

}  // namespace
}  // namespace msd::cli::test

namespace msd::cli::test {
namespace {

// A scene file's model runs too: its masses, links (given in Hz and seconds, converted at
// load) and walls, in the scene's precision.
TEST(Simulate, SceneFileRunsItsModel) {
  ScratchDir dir;
  const std::string scene = dir.Write("pair.toml",
                                      "[model]\ndims = 1\ntick_rate = 100\nprecision = \"float\"\n"
                                      "[[mass]]\nname = \"wall\"\nmobile = false\nposition = [0]\n"
                                      "[[mass]]\nname = \"bob\"\nposition = [0.75]\n"
                                      "[[link]]\nmass1 = \"bob\"\nmass2 = \"wall\"\n"
                                      "frequency_hz = 1.0\nrest_length = 0.5\n");
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 50 --every 50");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(r.out);
  EXPECT_EQ(csv.header, "tick,mass,name,x1");
  ASSERT_EQ(csv.rows.size(), 4u);
  EXPECT_EQ(csv.rows[3][2], "bob");
  // K = 2M(1 - cos(2π/100)) rings the bob at exactly 1 Hz about L0 = 0.5 (released at rest,
  // y[n] = A cos(ω(n + 1/2))): after half a period (50 ticks) it stands at 0.5 - 0.25.
  EXPECT_NEAR(std::stod(csv.rows[3][3]), 0.25, 1e-5);
  EXPECT_LE(csv.rows[3][3].size(), 16u);  // float precision, not %.17g
  const Result bad =
      RunMsdsynth(dir, "simulate " + dir.Write("bad.toml", "[model]\ndims = 0\n") + " --ticks 1");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("bad.toml:2: model.dims:"), std::string::npos) << bad.err;
}

TEST(Simulate, AnswersFileHoldsEachGetAtItsTick) {
  // `at T get SELECTOR` answers with the state after T steps: the rows of tick T.
  ScratchDir dir;
  const std::string script =
      dir.Write("get.msd",
                "dims 2\nmass a fixed 1 0 0\nmass m mobile 1 1 0.5\nmass m mobile 1 2 0\n"
                "link l a 1 0.1 0.01\nlink l 1 2 0.1 0.01\nforceY 1 0.2\n"
                "at 7 get massesPos\nat 7 get massesSpeedsL m\nat 9 get linksLengths 1\n"
                "at 9 get massesForces 0 1\n");
  const Result r = RunMsdsynth(dir, "simulate '" + script + "' --ticks 10 --answers '" +
                                        dir.Path("a.csv") + "' -o '" + dir.Path("pos.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv answers = ParseCsv(ReadFile(dir.Path("a.csv")));
  EXPECT_EQ(answers.header, "tick,selector,id,name,v1,v2");
  ASSERT_EQ(answers.rows.size(), 3u + 2u + 1u + 2u);
  const Csv pos = ParseCsv(ReadFile(dir.Path("pos.csv")));
  for (int i = 0; i < 3; ++i) {  // massesPos at 7 = the position rows of tick 7
    const auto& row = answers.rows[i];
    EXPECT_EQ(row[0], "7");
    EXPECT_EQ(row[1], "massesPos");
    const auto& expected = pos.rows[7 * 3 + i];
    EXPECT_EQ(row[2], expected[1]);
    EXPECT_EQ(row[3], expected[2]);
    EXPECT_EQ(row[4], expected[3]);
    EXPECT_EQ(row[5], expected[4]);
  }
  EXPECT_EQ(answers.rows[3][1], "massesSpeedsId");  // by name: masses 1 and 2 (msd's names)
  EXPECT_EQ(answers.rows[3][2], "1");
  EXPECT_EQ(answers.rows[4][2], "2");
  EXPECT_EQ(answers.rows[5][1], "linksLenghtsNo");  // one value, one empty column
  EXPECT_EQ(answers.rows[5].size(), 5u);
  const double dx = std::stod(pos.rows[9 * 3 + 2][3]) - std::stod(pos.rows[9 * 3 + 1][3]);
  const double dy = std::stod(pos.rows[9 * 3 + 2][4]) - std::stod(pos.rows[9 * 3 + 1][4]);
  EXPECT_NEAR(std::stod(answers.rows[5][4]), std::hypot(dx, dy), 1e-12);
  EXPECT_EQ(answers.rows[6][1], "massesForcesNo");
}

}  // namespace
}  // namespace msd::cli::test
