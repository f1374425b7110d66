// The two scenes of §4.4.3 built from oriented links.
#include <cmath>

#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

// Fig. 4.4: in 3-D, normal links to the z axis from every mass to a fixed centre make a
// cylinder of radius L0. The masses spin round it and slide along z, and stay at L0.
TEST(Cylinder, NormalLinksHoldMassesAtRadiusL0AndLeaveZFree) {
  Model<double> m(3);
  const int centre = m.AddMass(Mass(1, false, {0, 0, 0}, "centre"));
  const double radius = 2, k = 0.05, speed = 0.02;
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const int id = m.AddMass(Mass(1, true, {radius * std::cos(a), radius * std::sin(a), 0.1 * i}));
    m.AddLink(Link(centre, id, k, 0.01, LinkKind::kNormal, {0, 0, 1}));  // L0 = radius
  }
  for (int i = 1; i <= n; ++i) {
    const double a = 2 * M_PI * (i - 1) / n;
    m.SetSpeed(i, 0, -speed * std::sin(a));  // tangential kick in the xy plane
    m.SetSpeed(i, 1, speed * std::cos(a));
    m.SetSpeed(i, 2, 0.001 * i - 0.004);  // and a slide along z
  }
  const int ticks = 20000;
  double worst = 0;
  for (int t = 1; t <= ticks; ++t) {
    m.Step();
    for (int i = 1; i <= n; ++i)
      worst = std::max(
          worst,
          std::abs(std::hypot(m.Masses().Position(i, 0), m.Masses().Position(i, 1)) - radius));
  }
  // The centripetal force v²/R = K (r - R) puts the orbit 0.004 out, plus the ring-down of
  // the kick: within 1% of L0 all along. Without the links it would be at hypot(2, 400).
  EXPECT_LT(worst, 0.02);
  for (int i = 1; i <= n; ++i) {
    // No force along z at all: z moves at its speed, to rounding.
    EXPECT_NEAR(m.Masses().Position(i, 2), 0.1 * (i - 1) + ticks * (0.001 * i - 0.004), 1e-9);
    EXPECT_NEAR(m.Masses().Speed(i, 2), 0.001 * i - 0.004, 1e-12);
  }
  // And they still go round (20000 ticks at 0.02 on a radius 2 is about 32 turns).
  for (int i = 1; i <= n; ++i)
    EXPECT_GT(std::hypot(m.Masses().Speed(i, 0), m.Masses().Speed(i, 1)), 0.5 * speed);
}

// §4.4.3: in 2-D a plain link with damping cannot slow a circular orbit (L[n] is constant, so
// D (L[n] - L[n-1]) is zero); two zero-stiffness tangential links along x and y to the centre
// damp the motion itself, like the viscosity of a medium.
double KineticEnergy(const Model<double>& m, int mass) {
  return 0.5 * m.Masses().Mass(mass) *
         (m.Masses().Speed(mass, 0) * m.Masses().Speed(mass, 0) +
          m.Masses().Speed(mass, 1) * m.Masses().Speed(mass, 1));
}

Model<double> Orbit(bool viscous) {
  // Radius 2, speed 0.1, M = 1: v²/R = 0.005 = K (R - L0) with K = 0.1, L0 = 1.95.
  Model<double> m(2);
  const int centre = m.AddMass(Mass(1, false, {-5, -5}));
  const int body = m.AddMass(Mass(1, true, {-3, -5}));
  m.AddLink(WithRest(Link(centre, body, 0.1, 0.05), 1.95));
  if (viscous) {
    // The orbit goes round the centre, so s along each axis changes sign twice a turn; the
    // damping acts on the change of |s|, as in msd, and still drains the energy.
    m.AddLink(Link(centre, body, 0, 0.02, LinkKind::kTangential, {1, 0}));
    m.AddLink(Link(centre, body, 0, 0.02, LinkKind::kTangential, {0, 1}));
  }
  m.SetSpeed(body, 1, 0.1);
  return m;
}

TEST(ViscousDamping, TangentialLinksDampARotationAPlainLinkCannot) {
  Model<double> plain = Orbit(false), viscous = Orbit(true);
  plain.Step(), viscous.Step();
  const double e0 = KineticEnergy(plain, 1);
  ASSERT_NEAR(e0, 0.005, 1e-4);
  double lowest = e0, highest = e0;
  for (int t = 0; t < 20000; ++t) {
    plain.Step(), viscous.Step();
    lowest = std::min(lowest, KineticEnergy(plain, 1));
    highest = std::max(highest, KineticEnergy(plain, 1));
  }
  // Plain link: still orbiting with its energy after ~160 turns, damped link or not.
  EXPECT_GT(lowest, 0.95 * e0);
  EXPECT_LT(highest, 1.05 * e0);
  // Viscous: drained (D/M = 0.02 per axis would take e^-2·0.02·t; by 20000 ticks nothing is left).
  EXPECT_LT(KineticEnergy(viscous, 1), 1e-6 * e0);
  const double r =
      std::hypot(viscous.Masses().Position(1, 0) + 5, viscous.Masses().Position(1, 1) + 5);
  EXPECT_NEAR(r, 1.95, 1e-3);  // at rest at L0
}

}  // namespace
}  // namespace msd::test
