// Series spring-damper links, the Maxwell element of perspective 6.2 (engine/series_link.h):
// F = K (x - e), D de/dt = F, e stepped implicitly. Each test drives the stretch x[n] by
// moving a fixed mass, so x is known exactly, and compares the link's force each tick with
// the closed form of the discrete recurrence e[n] = (e[n-1] + r x[n]) / (1 + r), r = K / D.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/msd_message.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

// Two fixed masses `l0` apart along the unit diagonal of `dims` dimensions, a series link
// between them with rest length l0: moving mass 1 along the diagonal sets the stretch.
struct Rig {
  Model<double> model;
  std::vector<double> dir;
  double l0;
  Rig(int dims, double k, double d, double l0In, double power = 1.0)
      : model(dims), dir(static_cast<size_t>(dims), 1.0 / std::sqrt(double(dims))), l0(l0In) {
    model.AddMass(Mass(1, false, std::vector<double>(static_cast<size_t>(dims), 0.0)));
    model.AddMass(Mass(1, false, At(l0)));
    LinkDef def = WithRest(Link(0, 1, k, d, LinkKind::kSeries), l0);
    def.power = power;
    model.AddLink(def);
  }
  std::vector<double> At(double r) const {
    std::vector<double> x(dir.size());
    for (size_t c = 0; c < dir.size(); ++c) x[c] = r * dir[c];
    return x;
  }
  void Stretch(double x) {  // mass 1 at distance l0 + x from mass 0
    const std::vector<double> p = At(l0 + x);
    for (size_t c = 0; c < p.size(); ++c) model.SetPosition(1, static_cast<int>(c), p[c]);
  }
  // The link's force along the diagonal, as mass 0 receives it (a pull towards mass 1 is
  // positive); checks that it lies along the link.
  double Force() const {
    double f = 0;
    for (size_t c = 0; c < dir.size(); ++c) f += model.Force(0, static_cast<int>(c)) * dir[c];
    for (size_t c = 0; c < dir.size(); ++c)
      EXPECT_NEAR(model.Force(0, static_cast<int>(c)), f * dir[c], 1e-12 * (1 + std::abs(f)));
    return f;
  }
};

TEST(SeriesLink, HeldStretchRelaxesGeometricallyToZeroInEveryWidth) {
  // x held from tick 1: e[n] = x (1 - q^n) with q = 1 / (1 + K/D), so F[n] = K x q^n.
  const double k = 0.5, d = 2.0, x = 0.25, q = 1.0 / (1.0 + k / d);
  for (int dims : {1, 2, 3, 5, 13}) {
    Rig rig(dims, k, d, 3.0);
    rig.Stretch(x);
    double last = 0;
    for (int n = 1; n <= 300; ++n) {
      rig.model.Step();
      const double f = rig.Force();
      EXPECT_NEAR(f, k * x * std::pow(q, n), 1e-12) << "dims " << dims << " tick " << n;
      // The ratio while F is well above the rounding of x - e (about 1e-16 x).
      if (n > 1 && n <= 60) {
        EXPECT_NEAR(f / last, q, 1e-9) << "dims " << dims << " tick " << n;
      }
      last = f;
    }
    EXPECT_LT(std::abs(last), 1e-15 * k * x);  // to 0, up to the rounding of x - e
    EXPECT_NEAR(rig.model.SeriesElongation(0), x, 1e-12);
  }
}

TEST(SeriesLink, AStepOfStretchGivesKxAtOnce) {
  // At rest for a while (F = 0, e = 0), then a step of x: F = K x / (1 + K/D) on the tick
  // of the step, K x up to K/D; with tau = D/K = 1000 ticks that is within 0.1 %.
  const double k = 0.02, d = 20.0, x = 0.5;
  Rig rig(2, k, d, 1.0);
  for (int n = 0; n < 10; ++n) {
    rig.model.Step();
    EXPECT_NEAR(rig.Force(), 0.0, 1e-16);  // (L0 along the diagonal, up to rounding)
  }
  rig.Stretch(x);
  rig.model.Step();
  EXPECT_NEAR(rig.Force(), k * x / (1.0 + k / d), 1e-15);
  EXPECT_NEAR(rig.Force(), k * x, k * x * (k / d));
  EXPECT_NEAR(rig.model.SeriesElongation(0), (k / d) * x / (1.0 + k / d), 1e-15);
}

TEST(SeriesLink, ASlowRampApproachesTheDampersForce) {
  // x[n] = v n: e[n] = v n - c[n] with c[n] = (v / r)(1 - q^n), so F[n] = D v (1 - q^n):
  // the damper's force D v once the ramp is slow next to tau.
  const double k = 1.0, d = 10.0, v = 1e-3, r = k / d, q = 1.0 / (1.0 + r);
  Rig rig(3, k, d, 2.0);
  double f = 0;
  for (int n = 1; n <= 400; ++n) {
    rig.Stretch(v * n);
    rig.model.Step();
    f = rig.Force();
    ASSERT_NEAR(f, d * v * (1.0 - std::pow(q, n)), 1e-12) << "tick " << n;
  }
  EXPECT_NEAR(f, d * v, 1e-12);
}

TEST(SeriesLink, PowShapesTheStretchAndLimitsFreezeTheDamper) {
  // P = 3: x = sgn(L - L0) |L - L0|^3 (eq. 4.19), then the same recurrence.
  const double k = 0.5, d = 1.0, q = 1.0 / (1.0 + k / d), s = -0.4, x = s * s * s;
  Rig rig(2, k, d, 1.0, 3.0);
  rig.Stretch(s);
  for (int n = 1; n <= 20; ++n) {
    rig.model.Step();
    EXPECT_NEAR(rig.Force(), k * x * std::pow(q, n), 1e-14) << "tick " << n;
  }
  // Outside [Lmin, Lmax] (eq. 4.18) no force, and with F = 0 the damper does not move.
  const double e = rig.model.SeriesElongation(0);
  rig.model.SetMaxLength(0, 1.2);
  rig.Stretch(0.5);
  rig.model.Run(5);
  EXPECT_EQ(rig.Force(), 0.0);
  EXPECT_EQ(rig.model.SeriesElongation(0), e);
}

TEST(SeriesLink, StableForAnyKOverD) {
  // K/D = 1e6 (tau far below a tick): the implicit step stays bounded; the force is that of
  // the damper alone, F = K x / (1 + K/D) -> D x on the step. And D = 0: no force.
  Rig stiff(1, 1e3, 1e-3, 1.0);
  stiff.Stretch(2.0);
  stiff.model.Step();
  // (x - e is x / (1 + 1e6): six digits lost to the difference, so a relative 1e-9)
  EXPECT_NEAR(stiff.Force(), 1e3 * 2.0 / (1.0 + 1e6), 1e-9 * 2e-3);
  stiff.model.Run(100);
  EXPECT_TRUE(std::isfinite(stiff.Force()));
  Rig loose(2, 1.0, 0.0, 1.0);
  loose.Stretch(0.3);
  loose.model.Step();
  EXPECT_EQ(loose.Force(), 0.0);
}

TEST(SeriesLink, MovesMassesAsTheMaxwellElementDoes) {
  // A mobile mass on a series link to a fixed one, pushed off: with tau = D/K short next to
  // the spring's period it creeps back like a damper; the energy is dissipated and nothing
  // oscillates forever. Checked: it never diverges and settles (speed ~ 0).
  Model<double> m(1);
  m.AddMass(Mass(1, false, {0.0}));
  m.AddMass(Mass(10, true, {1.0}));
  m.AddLink(Link(0, 1, 0.5, 0.05, LinkKind::kSeries));
  m.SetPosition(1, 0, 1.5);
  m.Run(20000);
  EXPECT_TRUE(std::isfinite(m.Position(1, 0)));
  EXPECT_LT(std::abs(m.Speed(1, 0)), 1e-9);
  EXPECT_LT(std::abs(m.Force(1, 0)), 1e-9);
}

TEST(SeriesLink, ScriptFormAndResetClearsTheDamper) {
  // sLink NAME m1 m2 K D [Pow Lmin Lmax]: the plain form, no vector, in any dims.
  const MsdScript script = ParseMsdScript(
      "dims 2\nmass a fixed 1 0 0\nmass b fixed 1 3 4\nsLink s a b 0.5 2 1 0 inf\n"
      "sLink t a b 0.5 2\nat 10 restore\n",
      "s.msd");
  Model<double> m = BuildModel<double>(script);
  ASSERT_EQ(m.LinkCount(), 2);
  EXPECT_EQ(m.Kind(0), LinkKind::kSeries);
  EXPECT_EQ(m.Kind(1), LinkKind::kSeries);
  EXPECT_EQ(m.Stiffness(0), 0.5);
  EXPECT_EQ(m.Damping(0), 2.0);
  EXPECT_EQ(m.RestLength(0), 5.0);  // L0 is the length at creation, as msd
  const Model<double> atLoad = m;
  MsdSchedule schedule(script, m);
  MsdCounters counters;
  m.SetPosition(1, 0, 6.0);  // stretched: the damper takes up some of it
  for (int t = 0; t < 10; ++t) {
    schedule.RunBefore(m, t, counters, nullptr, [&] { m = atLoad; });
    m.Step();
  }
  EXPECT_GT(m.SeriesElongation(0), 0.1);
  schedule.RunBefore(m, 10, counters, nullptr, [&] { m = atLoad; });  // what Physics::Reset does
  EXPECT_EQ(m.SeriesElongation(0), 0.0);
  EXPECT_EQ(m.SeriesElongation(1), 0.0);
  // A series link is refused a vector, and a kind change to series is refused.
  EXPECT_THROW(ParseMsdScript("dims 2\nmass a fixed 1 0 0\nmass b fixed 1 1 0\n"
                              "sLink s a b 1 1 0 1 1 0 inf 9\n",
                              "bad.msd"),
               ScriptError);
  EXPECT_THROW(m.SetLinkKind(0, LinkKind::kSeries, {}), std::invalid_argument);
}

TEST(SeriesLink, ScheduledSLinkIsMadeInTheRoomReservedAtLoad) {
  // `at 5 sLink ...` runs on the audio thread: the load reserves its side row (the damper's
  // state), so it is applied, not refused for want of room, and then pulls.
  const MsdScript script = ParseMsdScript(
      "dims 1\nmass a fixed 1 0\nmass b mobile 1 1\nat 5 sLink s a b 0.5 2\nat 6 posX b 2\n",
      "s.msd");
  Model<double> m = BuildModel<double>(script);
  ASSERT_EQ(m.LinkCount(), 0);
  MsdSchedule schedule(script, m);
  MsdCounters counters;
  for (int t = 0; t < 8; ++t) {
    schedule.RunBefore(m, t, counters, nullptr, [] {});
    m.Step();
  }
  EXPECT_EQ(counters.applied, 2u);
  EXPECT_EQ(counters.noRoom, 0u);
  ASSERT_EQ(m.LinkCount(), 1);
  EXPECT_EQ(m.Kind(0), LinkKind::kSeries);
  EXPECT_GT(m.SeriesElongation(0), 0.0);
}

TEST(SeriesLink, SceneKindSeriesWithRelaxationTime) {
  const SceneDef def = LoadSceneText(
      "[model]\ndims = 1\ntick_rate = 1000\n[[mass]]\nname = \"a\"\nmobile = false\n"
      "position = [0]\n[[mass]]\nname = \"b\"\nposition = [1]\n"
      "[[link]]\nmass1 = \"a\"\nmass2 = \"b\"\nkind = \"series\"\nstiffness = 0.1\n"
      "relaxation_s = 0.5\n",
      "series.toml");
  ASSERT_EQ(def.links.size(), 1u);
  EXPECT_EQ(def.links[0].kind, LinkKind::kSeries);
  EXPECT_DOUBLE_EQ(def.links[0].damping, 0.1 * 0.5 * 1000);  // D = K tau, tau in ticks
  try {
    LoadSceneText(
        "[model]\ndims = 1\n[[mass]]\nname = \"a\"\nposition = [0]\n[[mass]]\n"
        "name = \"b\"\nposition = [1]\n[[link]]\nmass1 = \"a\"\nmass2 = \"b\"\n"
        "relaxation_s = 0.5\n",
        "bad.toml");
    ADD_FAILURE() << "relaxation_s on a plain link was accepted";
  } catch (const ScriptError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.toml:"), std::string::npos) << what;
    EXPECT_NE(what.find("relaxation_s: needs kind = \"series\""), std::string::npos) << what;
  }
}

TEST(SeriesLink, PlainLinksBesideASeriesLinkAreUnchanged) {
  // A chain of plain links gives the same bits with a series link added between two other
  // masses: the series link is in the general kernel, the chain keeps its own.
  auto chain = [](bool withSeries) {
    Model<double> m(2);
    for (int i = 0; i < 40; ++i) m.AddMass(Mass(1, i > 0, {double(i), 0.0}));
    for (int i = 0; i + 1 < 40; ++i) m.AddLink(Link(i, i + 1, 0.1, 0.01));
    if (withSeries) {
      m.AddMass(Mass(1, false, {0.0, 5.0}));
      m.AddMass(Mass(1, true, {1.0, 5.0}));
      m.AddLink(Link(40, 41, 0.3, 1.0, LinkKind::kSeries));
    }
    m.SetPosition(20, 1, 0.5);
    m.Run(500);
    std::vector<double> x;
    for (int i = 0; i < 40; ++i) x.push_back(m.Position(i, 1));
    return x;
  };
  EXPECT_EQ(chain(false), chain(true));
}

}  // namespace
}  // namespace msd::test
