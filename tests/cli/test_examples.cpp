// The examples of presets/examples/ (README): each runs through `msdsynth simulate` and does
// what its comment says.
#include <cmath>
#include <map>

#include "tests/cli/cli_util.h"

namespace msd::cli::test {
namespace {

// Columns x1..xN of every row, by tick then mass name.
std::map<int, std::map<std::string, std::vector<double>>> Table(const Csv& csv) {
  std::map<int, std::map<std::string, std::vector<double>>> t;
  for (const auto& row : csv.rows) {
    std::vector<double> x;
    for (size_t i = 3; i < row.size(); ++i) x.push_back(std::stod(row[i]));
    t[std::stoi(row[0])][row[2]] = x;
  }
  return t;
}

Csv Simulate(const ScratchDir& dir, const std::string& example, const std::string& options) {
  const std::string out = dir.Path("out.csv");
  const Result r = RunMsdsynth(
      dir, "simulate " + std::string(MSD_EXAMPLES) + "/" + example + " " + options + " -o " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  // One line: what it wrote (issue 30), and no stability warning.
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << "no stability warning expected: " << r.err;
  EXPECT_EQ(r.err.rfind("msdsynth: simulate: wrote ", 0), 0u) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  const Csv csv = ParseCsv(ReadFile(out));
  for (const auto& row : csv.rows)
    for (size_t i = 3; i < row.size(); ++i) EXPECT_TRUE(std::isfinite(std::stod(row[i]))) << row[i];
  return csv;
}

TEST(Examples, StringRingsBetweenFixedEnds) {
  ScratchDir dir;
  const Csv csv = Simulate(dir, "string.msd", "--ticks 2000 --every 10");
  EXPECT_EQ(csv.header, "tick,mass,name,x1");
  EXPECT_EQ(csv.rows.size(), 201u * 22);
  auto t = Table(csv);
  double swing = 0;
  for (const auto& [tick, masses] : t) {
    EXPECT_EQ(masses.at("end0")[0], 0.0);
    EXPECT_EQ(masses.at("end1")[0], 21.0);
    swing = std::max(swing, std::abs(masses.at("m10")[0] - 10));
  }
  EXPECT_GT(swing, 0.01);  // the wave crossed the string
  EXPECT_EQ(t.at(0).at("m10")[0], 10.0);
}

TEST(Examples, NetMovesInBothAxesWithCornersHeld) {
  ScratchDir dir;
  const Csv csv = Simulate(dir, "net.msd", "--ticks 600 --every 20");
  EXPECT_EQ(csv.header, "tick,mass,name,x1,x2");
  EXPECT_EQ(csv.rows.size(), 31u * 25);
  auto t = Table(csv);
  double dx = 0, dy = 0;
  for (const auto& [tick, masses] : t) {
    EXPECT_EQ(masses.at("n00"), (std::vector<double>{0, 0}));
    EXPECT_EQ(masses.at("n44"), (std::vector<double>{4, 4}));
    dx = std::max(dx, std::abs(masses.at("n22")[0] - 2));
    dy = std::max(dy, std::abs(masses.at("n22")[1] - 2));
  }
  EXPECT_GT(dx, 0.01);
  EXPECT_GT(dy, 0.1);
}

TEST(Examples, ThirteenDimensionalMassIsDampedByTangentialLinks) {
  ScratchDir dir;
  const Csv csv = Simulate(dir, "mass13.msd", "--ticks 6000 --every 100 --what speed");
  std::string header = "tick,mass,name";
  for (int a = 1; a <= 13; ++a) header += ",x" + std::to_string(a);
  EXPECT_EQ(csv.header, header);
  auto t = Table(csv);
  auto norm = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
  };
  const double early = norm(t.at(100).at("m")), late = norm(t.at(6000).at("m"));
  EXPECT_GT(early, 0.01);
  EXPECT_GT(norm(t.at(1100).at("m")), 0.02);  // the kick along axis 4 at tick 1000
  // Each axis's link damps that axis's speed at D/M = 0.002: the drift across the spring dies
  // as e^(-0.002 t), the radial ringing as e^(-0.001 t) (α = D/2M): e^-5 after the last kick.
  EXPECT_LT(late, 0.02 * early);
  EXPECT_EQ(norm(t.at(3000).at("centre")), 0.0);
}

TEST(Examples, CylinderTurnsAndSlidesAtItsRadius) {
  // Fig. 4.4 in 3-D: normal links to the z axis hold the helix at radius 1 (to a few percent,
  // the links being springs) while it turns and slides between the z walls.
  ScratchDir dir;
  const Csv csv = Simulate(dir, "cylinder.msd", "--ticks 4000 --every 50");
  EXPECT_EQ(csv.header, "tick,mass,name,x1,x2,x3");
  auto t = Table(csv);
  double radiusError = 0, moved = 0, zLo = 0, zHi = 0;
  for (const auto& [tick, masses] : t)
    for (const auto& [name, x] : masses) {
      if (name == "axis") {
        EXPECT_EQ(x, (std::vector<double>{0, 0, 0}));
        continue;
      }
      radiusError = std::max(radiusError, std::abs(std::hypot(x[0], x[1]) - 1));
      const auto& x0 = t.at(0).at(name);
      moved = std::max(moved, std::hypot(x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]));
      zLo = std::min(zLo, x[2]);
      zHi = std::max(zHi, x[2]);
    }
  EXPECT_LT(radiusError, 0.05);
  EXPECT_GT(moved, 1.0);  // it did move: the radius check is not of a still helix
  EXPECT_GE(zLo, -3.0);
  EXPECT_LE(zHi, 3.0);
}

TEST(Examples, MaxwellSolidRingsDiesAwayAndRestsAtThePlainSpringsLength) {
  // The plain spring alone (no damping) would ring at +-0.5 forever; the series link's
  // damper is the only loss, and at rest the series link holds no force.
  ScratchDir dir;
  const Csv csv = Simulate(dir, "maxwell.msd", "--ticks 1200 --every 1");
  auto t = Table(csv);
  double lo = 2, hiLate = 0;
  for (const auto& [tick, masses] : t) {
    EXPECT_EQ(masses.at("g")[0], 0.0);
    const double x = masses.at("m")[0];
    if (tick < 40) lo = std::min(lo, x);
    if (tick >= 1000) hiLate = std::max(hiLate, std::abs(x - 1.0));
  }
  EXPECT_EQ(t.at(0).at("m")[0], 1.5);
  EXPECT_LT(lo, 0.8);       // it swings through its rest
  EXPECT_LT(hiLate, 1e-9);  // and rests at 1
}

}  // namespace
}  // namespace msd::cli::test
