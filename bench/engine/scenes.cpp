#include "bench/engine/scenes.h"

#include "engine/mass_def.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace msd::bench {

std::string_view TopologyName(Topology t) {
  switch (t) {
    case Topology::kChain:
      return "chain";
    case Topology::kGrid:
      return "grid";
    default:
      return "random";
  }
}

namespace {
MassDef Mass(bool mobile, std::vector<double> position) {
  MassDef m;
  m.mobile = mobile;
  m.position.assign(position.begin(), position.end());
  return m;
}
LinkDef Link(int a, int b, double k, double d) {
  LinkDef l;
  l.mass1 = a;
  l.mass2 = b;
  l.stiffness = k;
  l.damping = d;
  return l;
}
// A small deterministic initial speed so that every axis moves (SetSpeed, not SetPosition,
// which recomputes the lengths of the mass's links and would make building O(N^2)).
double Wiggle(int i, int axis) {
  return 0.01 * std::sin(0.7 * i + 1.3 * axis);
}
}  // namespace

template <typename S>
Model<S> MakeChain(int dims, int elements, IntegratorKind integrator) {
  const int n = std::max(3, (elements + 1) / 2);
  Model<S> m(dims, integrator);
  m.Reserve(n, n - 1);
  for (int i = 0; i < n; ++i) {
    std::vector<double> x(dims);
    for (int a = 0; a < dims; ++a) x[a] = (a == 0 ? i : 0.0);
    m.AddMass(Mass(i != 0 && i != n - 1, x));
  }
  for (int i = 0; i + 1 < n; ++i) m.AddLink(Link(i, i + 1, 0.3, 0.002));
  for (int i = 1; i + 1 < n; ++i)
    for (int a = 0; a < dims; ++a) m.SetSpeed(i, a, S(Wiggle(i, a)));
  return m;
}

template <typename S>
Model<S> MakeGrid(int dims, int elements, IntegratorKind integrator) {
  const int w = std::max(3, static_cast<int>(std::lround(std::sqrt(elements / 3.0))));
  Model<S> m(dims, integrator);
  m.Reserve(w * w, 2 * w * (w - 1));
  for (int r = 0; r < w; ++r)
    for (int c = 0; c < w; ++c) {
      std::vector<double> x(dims, 0.0);
      x[0] = c;
      if (dims > 1) x[1] = r;
      const bool border = r == 0 || c == 0 || r == w - 1 || c == w - 1;
      m.AddMass(Mass(!border, x));
    }
  for (int r = 0; r < w; ++r)
    for (int c = 0; c + 1 < w; ++c) m.AddLink(Link(r * w + c, r * w + c + 1, 0.3, 0.002));
  for (int r = 0; r + 1 < w; ++r)
    for (int c = 0; c < w; ++c) m.AddLink(Link(r * w + c, (r + 1) * w + c, 0.3, 0.002));
  for (int i = 0; i < m.MassCount(); ++i)
    if (m.Masses().IsMobile(i))
      for (int a = 0; a < dims; ++a) m.SetSpeed(i, a, S(Wiggle(i, a)));
  return m;
}

template <typename S>
Model<S> MakeRandomGraph(int dims, int elements, IntegratorKind integrator) {
  const int n = std::max(4, elements / 3);
  std::mt19937 rng(12345);
  auto uniform = [&rng] { return static_cast<double>(rng()) / 4294967296.0; };
  Model<S> m(dims, integrator);
  m.Reserve(n, 2 * n);
  const double side = std::pow(static_cast<double>(n), 1.0 / dims);
  for (int i = 0; i < n; ++i) {
    std::vector<double> x(dims);
    for (double& v : x) v = side * uniform();
    m.AddMass(Mass(i % 100 != 0, x));
  }
  for (int l = 0; l < 2 * n; ++l) {
    const int a = static_cast<int>(rng() % n);
    int b = static_cast<int>(rng() % n);
    if (b == a) b = (a + 1) % n;
    m.AddLink(Link(a, b, 0.05, 0.005));
  }
  for (int i = 0; i < n; i += 7)
    if (m.Masses().IsMobile(i)) m.AddForce(i, 0, S(0.01));
  return m;
}

#define MSD_BENCH_SCENES(S)                                 \
  template Model<S> MakeChain<S>(int, int, IntegratorKind); \
  template Model<S> MakeGrid<S>(int, int, IntegratorKind);  \
  template Model<S> MakeRandomGraph<S>(int, int, IntegratorKind);
MSD_BENCH_SCENES(float)
MSD_BENCH_SCENES(double)
#undef MSD_BENCH_SCENES

}  // namespace msd::bench
