// The flock of perspective 6.2 (engine/flock.h): the grid search against brute force, the
// field of view's edges, the tie rule, and the model's links at every tick against the
// links the brute-force choice and the pair rule give.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "engine/msd_message.h"
#include "engine/msd_program.h"
#include "instruments/scene/flock_generator.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "tests/engine/flock_reference.h"

namespace msd::test {
namespace {

std::vector<std::vector<int>> GridChoice(const std::vector<double>& pos,
                                         const std::vector<double>& heading, int dims, int k,
                                         double fov, double range = 0.0) {
  FlockSearch<double> search;
  const int n = static_cast<int>(pos.size()) / dims;
  search.Size(n, dims, k, fov, range);
  search.Find(n, pos.data(), heading.data());
  std::vector<std::vector<int>> out(n);
  for (int i = 0; i < n; ++i)
    out[i].assign(search.Chosen(i), search.Chosen(i) + search.ChosenCount(i));
  return out;
}

// Seeded clouds (the generator's own drawing), in 2-D, 3-D and 4-D (beyond the grid's three
// axes), many fields of view, with and without a sight range: the grid's choice is the brute
// force's, in the same order.
TEST(FlockSearch, MatchesBruteForce) {
  int compared = 0;
  for (int dims : {2, 3, 4})
    for (std::uint64_t seed : {1u, 7u, 42u})
      for (int n : {2, 5, 300})
        for (double fov : {0.0, 60.0, 180.0, 270.0, 360.0})
          for (double range : {0.0, 0.3}) {
            std::vector<double> pos, heading;
            const std::vector<double> lo(dims, -1.0), hi(dims, 1.0);
            PlaceFlock(n, dims, lo, hi, 0.01, seed, pos, heading);
            if (seed == 7) heading[0] = heading[1] = 0;  // a bird at rest: it sees all around
            for (int k : {1, 3, 8}) {
              const auto grid = GridChoice(pos, heading, dims, k, fov, range);
              const auto brute = BruteForceNeighbours(pos, heading, dims, k, fov, range);
              ASSERT_EQ(grid, brute) << dims << "-D seed " << seed << " n " << n << " fov " << fov
                                     << " range " << range << " k " << k;
              ++compared;
            }
          }
  EXPECT_EQ(compared, 3 * 3 * 3 * 5 * 2 * 3);
}

// Birds on an integer lattice: many neighbours at the same distance. The tie rule (the
// lower index first) makes the choice unique, and the grid keeps it.
TEST(FlockSearch, TiesOnALatticeMatchBruteForce) {
  for (int dims : {2, 3}) {
    std::vector<double> pos, heading;
    const int side = dims == 2 ? 12 : 6;
    const int n = dims == 2 ? side * side : side * side * side;
    for (int i = 0; i < n; ++i) {
      int rest = i;
      for (int a = 0; a < dims; ++a) {
        pos.push_back(rest % side);
        rest /= side;
        heading.push_back(a == 0 ? 1.0 : 0.0);
      }
    }
    for (double fov : {90.0, 180.0, 360.0})
      for (int k : {3, 5})
        ASSERT_EQ(GridChoice(pos, heading, dims, k, fov),
                  BruteForceNeighbours(pos, heading, dims, k, fov))
            << dims << "-D fov " << fov << " k " << k;
  }
}

// Hand-derived cases. Bird 0 at the origin heading +x; the others placed around it.
TEST(FlockSearch, FieldOfViewEdges) {
  auto choose = [](const std::vector<double>& others, std::vector<double> h0, double fov, int k) {
    std::vector<double> pos = {0, 0};
    pos.insert(pos.end(), others.begin(), others.end());
    std::vector<double> heading(pos.size(), 0.0);
    heading[0] = h0[0], heading[1] = h0[1];
    return GridChoice(pos, heading, 2, k, fov)[0];
  };
  // Four at distance 1 (right, up, left, down), heading zero: a bird at rest sees all
  // around; the three nearest at equal distance are the lowest indices, 1, 2, 3.
  EXPECT_EQ(choose({1, 0, 0, 1, -1, 0, 0, -1}, {0, 0}, 90, 3), (std::vector<int>{1, 2, 3}));
  // Heading +x with 180 degrees: the half-plane ahead. Just ahead of the edge is seen, just
  // behind it not, and the bird behind (left) never.
  EXPECT_EQ(choose({1e-9, 1, -1e-9, -1, -1, 0}, {1, 0}, 180, 3), (std::vector<int>{1}));
  // 0 degrees: only what lies exactly ahead.
  EXPECT_EQ(choose({2, 0, 1, 1e-6, 3, 0}, {1, 0}, 0, 3), (std::vector<int>{1, 3}));
  // 360 degrees: also behind; nearest first.
  EXPECT_EQ(choose({-0.5, 0, 2, 0, 0, -1}, {1, 0}, 360, 3), (std::vector<int>{1, 3, 2}));
  // 90 degrees (45 each side): (1, 0.9) is inside (42 degrees), (1, 1.1) outside (48).
  EXPECT_EQ(choose({1, 0.9, 1, 1.1}, {1, 0}, 90, 3), (std::vector<int>{1}));
  // A bird at the same place has no direction: it is seen, at distance 0.
  EXPECT_EQ(choose({0, 0, -1, 0}, {1, 0}, 90, 3), (std::vector<int>{1}));
  // Fewer visible birds than neighbours: the bird takes those it sees.
  EXPECT_EQ(choose({-1, 0, -2, 0}, {1, 0}, 180, 3), (std::vector<int>{}));
}

std::string FlockScene(int dims, std::uint64_t seed, int count, const std::string& extra) {
  return "[scene]\nname = \"f\"\n[model]\ntick_rate = 200\ndims = " + std::to_string(dims) +
         "\n[[mass]]\nname = \"post\"\nmobile = false\n[[mass]]\nname = \"other\"\nposition = "
         "[0.5]\n"
         "[[link]]\nmass1 = \"post\"\nmass2 = \"other\"\nstiffness = 0.01\n"
         "[[generate]]\ntype = \"flock\"\ncount = " +
         std::to_string(count) + "\nseed = " + std::to_string(seed) +
         "\nspeed = 20\nstiffness = 0.002\ndamping = 0.01\n" + extra;
}

Model<double> BuildFlock(const std::string& text) {
  const SceneDef def = LoadSceneText(text, "flock.toml");
  return BuildSceneModel<double>(def, def.integrator, def.substeps);
}

// The links of each tick, checked against brute force on the state the tick starts from:
// every flock link joins a bird to one of its visible nearest, each chosen pair is exactly
// one link, and nothing else changed. Several seeds, 2-D and 3-D, both rules.
TEST(Flock, EveryLinkJoinsABirdToOneOfItsVisibleNearest) {
  int ticksChecked = 0;
  for (int dims : {2, 3})
    for (std::uint64_t seed : {1u, 2u, 3u})
      for (const char* extra : {"field_of_view = 120\n", "field_of_view = 240\nneighbours = 4\n",
                                "rule = \"boids\"\nfield_of_view = 200\n"}) {
        Model<double> m = BuildFlock(FlockScene(dims, seed, 150, extra));
        const auto& flock = m.Flock();
        ASSERT_TRUE(m.HasFlock());
        const int k = flock.def.neighbours;
        const int birds = static_cast<int>(flock.birds.size());
        const int sceneLinks = m.LinkCount();
        for (int tick = 0; tick < 60; ++tick) {
          std::vector<double> pos, heading;
          for (int b : flock.birds)
            for (int a = 0; a < dims; ++a) {
              pos.push_back(m.Masses().Position(b, a));
              heading.push_back(m.Masses().Speed(b, a));
            }
          m.Step();
          if (tick % 6 != 5) continue;
          const auto brute =
              BruteForceNeighbours(pos, heading, dims, k, flock.def.fieldOfViewDegrees);
          const auto expected = PairsOf(brute);
          ASSERT_EQ(m.LinkCount(), sceneLinks + m.FlockLinkCount());
          ASSERT_EQ(m.FlockLinkCount(), static_cast<int>(expected.size()));
          std::set<std::pair<int, int>> made;
          for (int l = sceneLinks; l < m.LinkCount(); ++l) {
            ASSERT_TRUE(m.IsFlockLink(l));
            const int a = m.Links().Mass1(l) - flock.birds[0],
                      b = m.Links().Mass2(l) - flock.birds[0];
            ASSERT_TRUE(a >= 0 && a < birds && b >= 0 && b < birds);
            // One of the two chose the other.
            const bool chosen = std::find(brute[a].begin(), brute[a].end(), b) != brute[a].end() ||
                                std::find(brute[b].begin(), brute[b].end(), a) != brute[b].end();
            ASSERT_TRUE(chosen) << "link " << l << " at tick " << tick;
            ASSERT_TRUE(made.insert({std::min(a, b), std::max(a, b)}).second)
                << "pair made twice at tick " << tick;
            EXPECT_EQ(m.Links().Stiffness(l), flock.def.stiffness);
            EXPECT_EQ(m.Links().RestLength(l), flock.def.restLength);
            EXPECT_EQ(m.Links().Id(l), Model<double>::kFlockLinkIdBase + (l - sceneLinks));
          }
          ASSERT_EQ(made, expected);
          EXPECT_EQ(m.Links().Mass1(0), 0);  // the scene's own link is untouched
          EXPECT_EQ(m.Links().Mass2(0), 1);
          ++ticksChecked;
        }
      }
  EXPECT_EQ(ticksChecked, 2 * 3 * 3 * 10);
}

// The links do something: under the nearest rule the flock's spread settles toward the rest
// length; and a mutual pair is one link (a flock of two that see each other: one link).
TEST(Flock, TwoBirdsFacingEachOtherMakeOneLink) {
  Model<double> m(2);
  m.AddMass(MassDef{{1.0, true}, "a", {0, 0}});
  m.AddMass(MassDef{{1.0, true}, "b", {1, 0}});
  m.SetSpeed(0, 0, 0.001);
  m.SetSpeed(1, 0, -0.001);
  FlockDef def;
  def.neighbours = 3;
  def.fieldOfViewDegrees = 90;
  def.stiffness = 0.01;
  def.restLength = 0.5;
  const int birds[] = {0, 1};
  m.SetFlock(def, birds, "wing");
  m.Step();
  ASSERT_EQ(m.LinkCount(), 1);
  EXPECT_EQ(m.Links().Mass1(0), 0);
  EXPECT_EQ(m.Links().Mass2(0), 1);
  EXPECT_EQ(m.Directory().LinkName(0), "wing");
  // Stretched by 0.5 beyond its rest length: the spring pulls them together, K (L - L0).
  EXPECT_NEAR(m.Masses().Force(0, 0), 0.01 * 0.5, 1e-12);
  // Turned away from each other, neither sees the other: no link.
  m.SetSpeed(0, 0, -0.001);
  m.SetSpeed(1, 0, 0.001);
  m.Step();
  EXPECT_EQ(m.LinkCount(), 0);
}

// The boids' separation, s·d/(|d|² + ε²) (docs/design.md, "The flock"), on two birds in 3-D
// at distance δ apart on x, from rest (no heading: each sees the other): after one tick each
// bird's speed is its force over M = 1. Bounded by s/(2ε), reached at δ = ε, and finite down
// to δ = 0; far off (δ ≫ ε) it is the report-style s/δ. Unsoftened, s/δ was 1e145 at δ = 1e-150.
TEST(Flock, SeparationOfNearlyCoincidentBirdsIsBoundedAndFinite) {
  const double s = 1e-5, eps = 0.01, bound = s / (2 * eps);
  for (double delta : {0.0, 1e-300, 1e-150, 1e-9, 1e-3, 0.01, 0.1, 1.0, 10.0}) {
    SCOPED_TRACE(testing::Message() << "delta " << delta);
    Model<double> m(3);
    m.AddMass(MassDef{{1.0, true}, "a", {0, 0, 0}});
    m.AddMass(MassDef{{1.0, true}, "b", {delta, 0, 0}});
    FlockDef def;
    def.rule = FlockDef::Rule::kBoids;
    def.neighbours = 1;
    def.fieldOfViewDegrees = 360;
    def.separation = s;
    def.separationSoftening = eps;
    const int birds[] = {0, 1};
    m.SetFlock(def, birds, "wing");
    m.Step();
    const double want = s * delta / (delta * delta + eps * eps);
    // The speed is a difference of positions near δ: their rounding, 4 ulps of 1 + δ.
    const double tol = 1e-12 * bound + 4 * std::numeric_limits<double>::epsilon() * (1 + delta);
    for (int bird : {0, 1}) {
      const double f = m.Masses().Speed(bird, 0) * (bird == 0 ? -1 : 1);  // pushed apart
      EXPECT_TRUE(std::isfinite(f));
      EXPECT_LE(std::abs(f), bound * (1 + 1e-12));
      EXPECT_NEAR(f, want, tol);
      EXPECT_EQ(m.Masses().Speed(bird, 1), 0.0);
      EXPECT_EQ(m.Masses().Speed(bird, 2), 0.0);
    }
    if (delta >= 10.0) {
      EXPECT_NEAR(m.Masses().Speed(1, 0), s / delta, 1e-5 * s / delta);
    }
  }
  // At δ = ε the bound itself.
  Model<double> m(3);
  m.AddMass(MassDef{{1.0, true}, "a", {0, 0, 0}});
  m.AddMass(MassDef{{1.0, true}, "b", {eps, 0, 0}});
  FlockDef def;
  def.rule = FlockDef::Rule::kBoids;
  def.neighbours = 1;
  def.separation = s;
  def.separationSoftening = eps;
  const int birds[] = {0, 1};
  m.SetFlock(def, birds, "wing");
  m.Step();
  EXPECT_NEAR(m.Masses().Speed(1, 0), bound, 1e-12 * bound);
  // A softening that is not > 0 is refused.
  for (double bad : {0.0, -1.0, std::nan("")}) {
    Model<double> n(3);
    n.AddMass(MassDef{{1.0, true}, "a", {0, 0, 0}});
    n.AddMass(MassDef{{1.0, true}, "b", {1, 0, 0}});
    FlockDef d = def;
    d.separationSoftening = bad;
    EXPECT_THROW(n.SetFlock(d, birds, "wing"), std::invalid_argument);
  }
}

// Live edits: the flock's links are remade every tick, so ops other than `get` do not reach
// them (kMissing), a link made live goes before them and keeps its creation number, a
// deleted bird leaves the flock, and the counts agree with the tables throughout.
TEST(Flock, LiveEditsKeepTheTablesConsistent) {
  Model<double> m = BuildFlock(FlockScene(2, 5, 40, ""));
  m.ReserveCapacity({64, 64, 8, 64});
  m.Run(3);
  const int flockLinks = m.FlockLinkCount();
  ASSERT_GT(flockLinks, 0);
  const int sceneLinks = m.LinkCount() - flockLinks;
  MsdProgram p;
  ResolveMsdMessage(m, ParseMsdText("setK bird 5", 2), p);
  EXPECT_EQ(ApplyMsdOp(m, p.ops.back(), p, nullptr), MsdResult::kMissing);
  for (int l = sceneLinks; l < m.LinkCount(); ++l) EXPECT_EQ(m.Links().Stiffness(l), 0.002);
  // A link made live: before the flock's block, with the next creation number.
  LinkParams post;
  post.stiffness = 0.1;
  const int made =
      m.TryAddLink(post, {.nameId = m.Directory().FindName("post"), .mass1 = 0, .mass2 = 1});
  ASSERT_GE(made, 0);
  EXPECT_EQ(m.Directory().LinkIndexOfId(made), sceneLinks);
  EXPECT_EQ(m.LinkCount(), sceneLinks + 1 + flockLinks);
  EXPECT_FALSE(m.IsFlockLink(sceneLinks));
  EXPECT_TRUE(m.IsFlockLink(sceneLinks + 1));
  for (int l = 1; l < m.LinkCount(); ++l) EXPECT_LT(m.Links().Id(l - 1), m.Links().Id(l));
  EXPECT_FALSE(
      m.TrySetLinkKind(m.LinkCount() - 1, LinkKind::kTangential, std::vector<double>{1, 0}.data()));
  // A bird deleted: its links go, the flock goes on with the others.
  const int birdsBefore = static_cast<int>(m.Flock().birds.size());
  m.DeleteMass(m.Flock().birds[3]);
  EXPECT_EQ(static_cast<int>(m.Flock().birds.size()), birdsBefore - 1);
  for (int i = 0; i < 20; ++i) {
    m.Step();
    ASSERT_EQ(m.LinkCount(), sceneLinks + 1 + m.FlockLinkCount());
    for (int l = 0; l < m.LinkCount(); ++l) {
      ASSERT_LT(m.Links().Mass1(l), m.MassCount());
      ASSERT_LT(m.Links().Mass2(l), m.MassCount());
    }
  }
  // `get` answers the flock's links: one answer a link.
  struct Count : MsdAnswerSink {
    int n = 0;
    void Answer(const MsdOp&, int, const std::string&, const double*, int) override { ++n; }
  } count;
  MsdProgram g;
  ResolveMsdMessage(m, ParseMsdText("get linksLengths", 2), g);
  ApplyMsdOp(m, g.ops.back(), g, &count);
  EXPECT_EQ(count.n, m.LinkCount());
}

// Bad flock tables: one clear error naming the file, line and field.
TEST(Flock, BadTablesAreRefusedWithFileLineAndField) {
  auto error = [](const std::string& text) {
    try {
      LoadSceneText(text, "bad.toml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = "[model]\ndims = 2\n[[generate]]\ntype = \"flock\"\n";
  EXPECT_EQ(error(head + "field_of_view = 400\n").rfind("bad.toml:5: generate[0].field_of_view", 0),
            0u)
      << error(head + "field_of_view = 400\n");
  EXPECT_NE(error(head + "neighbours = 0\n").find("neighbours"), std::string::npos);
  EXPECT_NE(error(head + "rule = \"swarm\"\n").find("rule"), std::string::npos);
  EXPECT_NE(error(head + "cohesion = 1\n").find("needs rule = \"boids\""), std::string::npos);
  EXPECT_NE(error(head + "wingspan = 1\n").find("wingspan"), std::string::npos);
  EXPECT_NE(error(head + "[[generate]]\ntype = \"flock\"\n").find("at most one flock"),
            std::string::npos);
  EXPECT_NE(error("[model]\ndims = 1\n[[generate]]\ntype = \"flock\"\n").find("dims >= 2"),
            std::string::npos);
}

}  // namespace
}  // namespace msd::test
