#pragma once
// Helpers shared by the engine tests: small scenes, a fit of the discrete oscillation, a hash.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/mass_def.h"
#include "engine/model.h"

namespace msd::test {

// Whether the compiler may fuse a*b+c into one rounding (an FMA build): exact comparisons
// against a scalar reference then hold only within a few ulps.
#ifdef __FMA__
inline constexpr bool kMayContract = true;
#else
inline constexpr bool kMayContract = false;
#endif

inline MassDef Mass(double m, bool mobile, std::vector<double> x, std::string name = {}) {
  MassDef def;
  def.name = std::move(name);
  def.mass = m;
  def.mobile = mobile;
  def.position.assign(x.begin(), x.end());
  return def;
}

inline LinkDef Link(int a, int b, double k, double d, LinkKind kind = LinkKind::kPlain,
                    std::vector<double> dir = {}, std::string name = {}) {
  LinkDef def;
  def.name = std::move(name);
  def.mass1 = a;
  def.mass2 = b;
  def.kind = kind;
  def.stiffness = k;
  def.damping = d;
  def.direction = std::move(dir);
  return def;
}

inline LinkDef WithRest(LinkDef def, double l0) {
  def.hasRestLength = true;
  def.restLength = l0;
  return def;
}

// The oscillator of eq. 3.15 in the report's units: a fixed mass at -10 and a mobile mass M at
// 0, linked by K and D with L0 = 10, so the elongation is the mobile mass's position and the
// link never goes through zero length. The mobile mass (index 1) starts at `x0`, at rest.
template <typename S>
Model<S> Oscillator(double k, double d, double m, IntegratorKind kind = IntegratorKind::kMsd,
                    int substeps = 1, double x0 = 1.0) {
  Model<S> model(1, kind, substeps);
  model.AddMass(Mass(1.0, false, {-10.0}));
  model.AddMass(Mass(m, true, {0.0}));
  model.AddLink(Link(0, 1, k, d));
  model.SetPosition(1, 0, static_cast<S>(x0));
  return model;
}

// Any linear scheme with a 2-D state (x[n], x[n-1]) or (x, v) makes the position obey the
// two-term recurrence x[n+1] = p x[n] + q x[n-1] (Cayley-Hamilton: p = trace, q = -det of the
// tick's transition matrix). A least-squares fit of p and q on the simulated positions gives
// the scheme's roots z = r e^{±jθ}; θ is the pulsation per tick and -ln r the decay rate.
struct DiscreteFit {
  double p = 0, q = 0;
  double Pulsation() const {
    const double im = std::sqrt(std::max(0.0, -q - p * p / 4));
    return std::atan2(im, p / 2);
  }
  double DecayRate() const { return -0.5 * std::log(-q); }  // |z|^2 = -q
};

inline DiscreteFit FitRecurrence(const std::vector<double>& x) {
  double a = 0, b = 0, c = 0, r1 = 0, r2 = 0;
  for (size_t n = 1; n + 1 < x.size(); ++n) {
    a += x[n] * x[n];
    b += x[n] * x[n - 1];
    c += x[n - 1] * x[n - 1];
    r1 += x[n + 1] * x[n];
    r2 += x[n + 1] * x[n - 1];
  }
  const double det = a * c - b * b;
  return {(r1 * c - r2 * b) / det, (a * r2 - b * r1) / det};
}

template <typename S>
std::vector<double> Trace(Model<S>& model, int mass, int axis, int ticks) {
  std::vector<double> out;
  out.reserve(ticks + 1);
  out.push_back(model.Masses().Position(mass, axis));
  for (int t = 0; t < ticks; ++t) {
    model.Step();
    out.push_back(model.Masses().Position(mass, axis));
  }
  return out;
}

// FNV-1a over the bytes of every position: same scene, same bits (determinism as a test).
template <typename S>
std::uint64_t HashPositions(const Model<S>& model) {
  std::uint64_t h = 1469598103934665603ull;
  for (S x : model.Masses().Positions()) {
    unsigned char bytes[sizeof(S)];
    std::memcpy(bytes, &x, sizeof(S));
    for (unsigned char byte : bytes) h = (h ^ byte) * 1099511628211ull;
  }
  return h;
}

}  // namespace msd::test
