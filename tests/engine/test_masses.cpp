// Masses: fixed ones never move, M <= 0 is refused, force messages add within a tick, the
// walls clamp, and grabbing throws (docs/design.md "One tick" and model.h).
#include <cmath>

#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

const IntegratorKind kAll[] = {IntegratorKind::kMsd, IntegratorKind::kCentredDamping,
                               IntegratorKind::kSymplecticEuler, IntegratorKind::kVelocityVerlet,
                               IntegratorKind::kRk4};

TEST(FixedMass, NeverMovesUnderForcesLinksOrSpeedInAnyScheme) {
  for (IntegratorKind kind : kAll) {
    for (int substeps : {1, 3}) {
      Model<double> m(2, kind, substeps);
      m.AddMass(Mass(1, false, {1, 2}));
      m.AddMass(Mass(1, true, {3, 2}));
      m.AddLink(WithRest(Link(0, 1, 0.2, 0.1), 1));  // stretched: pulls both ends
      m.AddForce(0, 0, 5);
      m.SetSpeed(0, 1, 0.5);  // a fixed mass has no speed to take
      for (int t = 0; t < 200; ++t) {
        m.AddForce(0, 1, -1);
        m.Step();
      }
      EXPECT_EQ(m.Masses().Position(0, 0), 1.0) << static_cast<int>(kind) << " x" << substeps;
      EXPECT_EQ(m.Masses().Position(0, 1), 2.0) << static_cast<int>(kind) << " x" << substeps;
      EXPECT_EQ(m.Masses().Speed(0, 0), 0.0);
      EXPECT_EQ(m.Masses().Speed(0, 1), 0.0);
      EXPECT_NE(m.Masses().Position(1, 0), 3.0);  // the mobile end did move
    }
  }
}

TEST(FixedMass, SetFixedStopsAMassWhereItIs) {
  for (IntegratorKind kind : kAll) {
    Model<double> m(1, kind);
    m.AddMass(Mass(1, true, {0}));
    m.SetSpeed(0, 0, 0.25);
    m.Run(4);
    const double x = m.Masses().Position(0, 0);
    EXPECT_NEAR(x, 1.0, 1e-12);
    m.SetMobile(0, false);
    m.Run(10);
    EXPECT_EQ(m.Masses().Position(0, 0), x);
    m.SetMobile(0, true);  // mobile again, at rest
    m.Run(10);
    EXPECT_EQ(m.Masses().Position(0, 0), x);
  }
}

// posX on a fixed mass moves it (as in msd, where a fixed mass is moved to drive a model):
// the dynamics never move it, a message may. It then stays where it was put, with no speed.
TEST(FixedMass, PositionMessageMovesItAndItStaysThere) {
  for (IntegratorKind kind : kAll) {
    Model<double> m(1, kind);
    m.AddMass(Mass(1, false, {0}));
    m.AddMass(Mass(1, true, {1}));
    m.AddLink(Link(0, 1, 0.1, 0));  // L0 = 1
    m.SetPosition(0, 0, 0.5);
    EXPECT_EQ(m.Masses().Position(0, 0), 0.5);
    m.Run(50);
    EXPECT_EQ(m.Masses().Position(0, 0), 0.5);
    EXPECT_EQ(m.Masses().Speed(0, 0), 0.0);
    EXPECT_GT(m.Masses().Position(1, 0),
              1.0);  // the link, now compressed, pushed the mobile end away
  }
}

TEST(MassValue, ZeroOrNegativeIsRefused) {
  Model<double> m(1);
  EXPECT_THROW(m.AddMass(Mass(0, true, {0})), std::invalid_argument);
  EXPECT_THROW(m.AddMass(Mass(-1, true, {0})), std::invalid_argument);
  EXPECT_THROW(m.AddMass(Mass(NAN, true, {0})), std::invalid_argument);
  EXPECT_THROW(m.AddMass(Mass(1, true, {INFINITY})), std::invalid_argument);
  EXPECT_THROW(m.AddMass(Mass(1, true, {0, 0})), std::invalid_argument);  // too many values
  EXPECT_EQ(m.MassCount(), 0);
  m.AddMass(Mass(2, true, {0}));
  m.SetMass(0, 0);
  m.SetMass(0, -3);
  EXPECT_EQ(m.Masses().Mass(0), 2.0);
  m.SetMass(0, 4);
  EXPECT_EQ(m.Masses().Mass(0), 4.0);
  m.AddForce(0, 0, 8);
  m.Step();
  EXPECT_DOUBLE_EQ(m.Masses().Position(0, 0), 2.0);  // F/M with the new M
}

TEST(ForceMessage, ForcesAddWithinATickAndLastOneTick) {
  for (IntegratorKind kind : kAll) {
    Model<double> m(2, kind);
    m.AddMass(Mass(2, true, {0, 0}));
    m.AddForce(0, 0, 1);
    m.AddForce(0, 0, 3);  // adds: 4 in x
    m.AddForce(0, 1, -2);
    m.Step();
    EXPECT_EQ(m.Masses().Force(0, 0), 4.0);
    EXPECT_EQ(m.Masses().Force(0, 1), -2.0);
    const double vx = m.Masses().Speed(0, 0);
    EXPECT_GT(vx, 0.0);
    m.Step();
    EXPECT_EQ(m.Masses().Force(0, 0), 0.0);  // cleared after its tick
    EXPECT_NEAR(m.Masses().Speed(0, 0), kind == IntegratorKind::kMsd ? 2.0 : vx, 2.0);
    if (kind == IntegratorKind::kMsd) {
      // The report's scheme: x[1] = F/M = 2, then it coasts at 2 per tick.
      EXPECT_EQ(m.Masses().Position(0, 0), 4.0);
      EXPECT_EQ(m.Masses().Position(0, 1), -2.0);
      EXPECT_EQ(m.Masses().Speed(0, 0), 2.0);
    }
    const double before = m.Masses().Speed(0, 0);
    m.Run(5);
    EXPECT_NEAR(m.Masses().Speed(0, 0), before, 1e-12);  // no force: constant speed
  }
}

TEST(Walls, ClampEveryMobileMassPerAxis) {
  for (IntegratorKind kind : kAll) {
    Model<double> m(2, kind, 2);
    m.AddMass(Mass(1, true, {0, 0}));
    m.AddMass(Mass(1, false, {5, 5}));  // a fixed mass outside the walls stays put
    m.SetWallMax(0, 1.5);
    m.SetWallMin(1, -0.75);
    m.SetSpeed(0, 0, 0.5);
    m.SetSpeed(0, 1, -0.5);
    m.Run(10);
    EXPECT_EQ(m.Masses().Position(0, 0), 1.5);
    EXPECT_EQ(m.Masses().Position(0, 1), -0.75);
    EXPECT_EQ(m.Masses().Position(1, 0), 5.0);
    EXPECT_EQ(m.WallMax(0), 1.5);
    EXPECT_EQ(m.WallMin(0), -1e10);  // the default
  }
}

// msd's grabMass: a held mass follows the moves tick by tick and, released, is thrown with
// the speed of its last move.
TEST(Grab, ReleasedMassKeepsTheSpeedOfItsLastMove) {
  for (IntegratorKind kind : kAll) {
    Model<double> m(2, kind);
    m.AddMass(Mass(1, true, {10, 10}));
    m.AddMass(Mass(1, true, {0, 0}));
    const double point[2] = {0.1, -0.1};
    EXPECT_EQ(m.Grab(point), 1);  // the nearest mobile mass
    EXPECT_EQ(m.Grabbed(), 1);
    for (int t = 1; t <= 5; ++t) {
      const double to[2] = {0.1 + 0.5 * t, -0.1 - 0.25 * t};
      m.MoveGrab(to);
      m.Step();
      EXPECT_NEAR(m.Masses().Position(1, 0), to[0], 1e-12) << "tick " << t;
      EXPECT_NEAR(m.Masses().Position(1, 1), to[1], 1e-12);
    }
    m.Release();
    EXPECT_EQ(m.Grabbed(), -1);
    m.Run(4);
    EXPECT_NEAR(m.Masses().Speed(1, 0), 0.5, 1e-12) << static_cast<int>(kind);
    EXPECT_NEAR(m.Masses().Speed(1, 1), -0.25, 1e-12);
    EXPECT_NEAR(m.Masses().Position(1, 0), 2.6 + 4 * 0.5, 1e-12);
  }
}

TEST(Grab, FixedMassesCannotBeGrabbed) {
  Model<double> m(1);
  m.AddMass(Mass(1, false, {0}));
  const double point[1] = {0};
  EXPECT_EQ(m.Grab(point), -1);
  EXPECT_EQ(m.GrabMass(0), -1);
}

}  // namespace
}  // namespace msd::test
