// Links at their numerical extremes (docs/accuracy.md "Stability at the extremes").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "extremes_util.h"

namespace msd::test {
namespace {

// Two masses under the 1/R² attraction of fig. 4.3 (P = -2, L0 = 0) fall into each other.
// As L -> 0 the force grows without bound; the mass that is thrown out is caught by the
// guard: counted, named, and the same on every run.
template <typename S>
void InverseSquareCollapse(int dims) {
  auto run = [&](std::uint64_t* events, int* last, double* hash) {
    Model<S> m(dims);
    std::vector<double> a(dims, 0.0), b(dims, 0.0);
    a[0] = -1, b[0] = 1;
    m.AddMass(MassAt(a, 1, true, "left"));
    m.AddMass(MassAt(b, 1, true, "right"));
    LinkDef l = LinkOf(0, 1, 1e-3, 0, 0.0, "gravity");
    l.power = -2;
    m.AddLink(l);
    StepFinite(m, 20000, double(1e9));
    *events = m.GuardEvents();
    *last = m.LastGuardMass();
    *hash = 0;
    for (S x : m.Masses().Positions()) *hash = *hash * 31 + double(x);
  };
  std::uint64_t e1, e2;
  int l1, l2;
  double h1, h2;
  run(&e1, &l1, &h1);
  run(&e2, &l2, &h2);
  // Whether the kick at the smallest L throws a mass past the guard depends on where the
  // ticks fall; what must hold is that nothing is non-finite (StepFinite) and that the outcome
  // is the same on every run.
  std::printf("1/R^2 collapse, %d-D %s: %llu guard events\n", dims,
              sizeof(S) == 4 ? "float" : "double", static_cast<unsigned long long>(e1));
  EXPECT_EQ(e1, e2);
  EXPECT_EQ(l1, l2);
  EXPECT_EQ(h1, h2);
}

TEST(LinksExtremes, InverseSquareFieldAtZeroLengthIsContained) {
  InverseSquareCollapse<double>(1);
  InverseSquareCollapse<float>(1);
  InverseSquareCollapse<double>(2);
  InverseSquareCollapse<float>(2);
}

// P in {0.5, 2, 3} at a stretch of 1e6: the first force is eq. 4.19 exactly; what follows is
// finite, and a force too large for the space is contained by the guard.
TEST(LinksExtremes, PowerLawsAtLargeStretch) {
  for (double p : {0.5, 2.0, 3.0}) {
    Model<double> m(1);
    m.AddMass(MassAt({0.0}, 1, false, "anchor"));
    m.AddMass(MassAt({1e6 + 1}, 1, true, "bob"));
    LinkDef l = LinkOf(0, 1, 1.0, 0.0, 1.0, "spring");
    l.power = p;
    m.AddLink(l);
    m.Step();
    if (p < 2) {  // eq. 4.19; a larger force throws the mass past the guard, which clears it
      EXPECT_NEAR(m.Masses().Force(1, 0), -std::pow(1e6, p), 1e-12 * std::pow(1e6, p)) << "P=" << p;
    } else {
      EXPECT_EQ(m.GuardEvents(), 1u) << "P=" << p;
    }
    StepFinite(m, 2000);
    if (p >= 2) {
      EXPECT_GT(m.GuardEvents(), 0u) << "P=" << p << ": a 1e12 step is beyond the guard";
      EXPECT_EQ(m.Directory().MassName(m.LastGuardMass()), "bob");
    } else {
      EXPECT_EQ(m.GuardEvents(), 0u);
    }
  }
  for (double p : {0.5, 2.0, 3.0}) {  // float: 1e8^3 = 1e24 is finite, then beyond the guard
    Model<float> m(1);
    m.AddMass(MassAt({0.0}, 1, false));
    m.AddMass(MassAt({1e8}, 1, true, "bob"));
    LinkDef l = LinkOf(0, 1, 1.0, 0.0, 1.0);
    l.power = p;
    m.AddLink(l);
    StepFinite(m, 200);
    EXPECT_EQ(m.GuardEvents() > 0, p >= 2) << "float P=" << p;
  }
}

// Coincident masses: L = 0, so no force (docs/design.md: L[n] > 0), and no 0/0.
TEST(LinksExtremes, CoincidentMassesFeelNoForce) {
  for (IntegratorKind kind : {IntegratorKind::kMsd, IntegratorKind::kCentredDamping,
                              IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4}) {
    for (int dims : {1, 2, 3}) {
      Model<double> m(dims, kind);
      m.AddMass(MassAt(std::vector<double>(dims, 0.25)));
      m.AddMass(MassAt(std::vector<double>(dims, 0.25)));
      m.AddLink(LinkOf(0, 1, 0.5, 0.1, 1.0));  // wants L = 1, has L = 0
      LinkDef t = LinkOf(0, 1, 0.5, 0.1, 1.0);
      t.kind = LinkKind::kTangential;
      t.direction = std::vector<double>(dims, 1.0);
      m.AddLink(t);
      StepFinite(m, 100);
      for (int a = 0; a < dims; ++a) {
        EXPECT_EQ(m.Masses().Position(0, a), 0.25);
        EXPECT_EQ(m.Masses().Force(0, a), 0.0);
      }
    }
  }
}

TEST(LinksExtremes, ZeroLengthTangentialVectorIsRefused) {
  Model<double> m(2);
  m.AddMass(MassAt({0.0, 0.0}));
  m.AddMass(MassAt({1.0, 0.0}));
  for (auto dir : std::vector<std::vector<double>>{
           {0.0, 0.0}, {1e-320, 0.0}, {}, {1.0}, {std::nan(""), 1.0}, {HUGE_VAL, 0.0}}) {
    for (LinkKind kind : {LinkKind::kTangential, LinkKind::kNormal}) {
      LinkDef t = LinkOf(0, 1, 1.0);
      t.kind = kind;
      t.direction = dir;
      EXPECT_THROW(m.AddLink(t), std::invalid_argument);
    }
  }
  EXPECT_EQ(m.LinkCount(), 0);
  // A valid vector orthogonal to the difference: the tangential length is 0, no force.
  LinkDef t = LinkOf(0, 1, 1.0, 0.5, 0.3);
  t.kind = LinkKind::kTangential;
  t.direction = {0.0, 1.0};
  m.AddLink(t);
  StepFinite(m, 50);
  EXPECT_EQ(m.Masses().Force(1, 0), 0.0);
  EXPECT_EQ(m.Masses().Force(1, 1), 0.0);
}

// Lmin = Lmax: the window Lmin < L < Lmax of eq. 4.18 is empty, so no force ever, not even
// as the mass sweeps through L = Lmin = Lmax.
TEST(LinksExtremes, EqualLengthLimitsNeverForce) {
  for (double lim : {0.0, 1.0, 2.5}) {
    Model<double> m(1);
    m.AddMass(MassAt({0.0}, 1, false));
    m.AddMass(MassAt({0.5}));
    LinkDef l = LinkOf(0, 1, 1.0, 0.5, 1.0);
    l.minLength = lim;
    l.maxLength = lim;
    m.AddLink(l);
    m.SetSpeed(1, 0, 0.01);  // sweeps L from 0.5 through 1 and 2.5 to 3.5 in 300 ticks
    for (int t = 0; t < 300; ++t) {
      m.Step();
      ASSERT_EQ(m.Masses().Force(1, 0), 0.0) << "Lmin = Lmax = " << lim << ", tick " << t;
    }
    EXPECT_NEAR(m.Masses().Position(1, 0), 0.5 + 300 * 0.01, 1e-12);
  }
}

}  // namespace
}  // namespace msd::test
