#include "instruments/scene/flock_generator.h"

#include <cmath>
#include <numbers>

#include "engine/limits.h"
#include "engine/msd_message.h"
#include "instruments/scene/split_mix64.h"
#include "instruments/scene/toml_fields.h"

namespace msd {

namespace {
// Above 3-D the search's grid (3 axes, engine/flock_search.cpp) does not bound the candidates:
// birds^2 x dims a tick, at most this (about 0.2 s a tick here; 2,900 birds in 32-D, 8,200 in
// 4-D).
// The fuzz build (engine/limits.h) bounds every flock, 2-D and 3-D too, at kMaxFuzzFlockPairWork.
constexpr long long kMaxFlockPairWork = kFuzzBuild ? kMaxFuzzFlockPairWork : 1LL << 28;
constexpr int kFlockPairWorkAboveDims = kFuzzBuild ? 1 : 3;

// SplitMix64 (instruments/scene/split_mix64.h), as the other generators: fully specified, so a seed
// gives the same flock on every machine.
struct Random : SplitMix64 {
  // A standard normal value (Box-Muller), so that a vector of them has a uniform direction.
  double Normal() {
    const double u = 1.0 - Uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * Uniform());
  }
};

std::vector<double> Box(const TomlFields& f, const char* key, int dims, double fallback) {
  if (!f.Has(key)) return std::vector<double>(dims, fallback);
  std::vector<double> v = f.Numbers(key);
  if (static_cast<int>(v.size()) != dims)
    f.Fail(key, "needs " + std::to_string(dims) + " values, one per axis");
  return v;
}
}  // namespace

void PlaceFlock(int count, int dims, const std::vector<double>& boxMin,
                const std::vector<double>& boxMax, double speed, std::uint64_t seed,
                std::vector<double>& positions, std::vector<double>& speeds) {
  Random rng{{seed}};
  positions.assign(static_cast<size_t>(count) * dims, 0.0);
  speeds.assign(static_cast<size_t>(count) * dims, 0.0);
  for (int i = 0; i < count; ++i) {
    double* x = &positions[static_cast<size_t>(i) * dims];
    double* v = &speeds[static_cast<size_t>(i) * dims];
    for (int a = 0; a < dims; ++a) x[a] = boxMin[a] + (boxMax[a] - boxMin[a]) * rng.Uniform();
    double norm = 0;
    while (!(norm > 1e-9)) {  // a zero vector has no direction: draw again
      norm = 0;
      for (int a = 0; a < dims; ++a) {
        v[a] = rng.Normal();
        norm += v[a] * v[a];
      }
      norm = std::sqrt(norm);
    }
    for (int a = 0; a < dims; ++a) v[a] *= speed / norm;
  }
}

GeneratedFlock ReadFlockGenerator(const TomlFields& f, int dims, double tickRate, int firstId) {
  f.Only({"type",       "name",     "link_name", "count",      "mass",
          "box_min",    "box_max",  "seed",      "speed",      "field_of_view",
          "neighbours", "range",    "stiffness", "damping",    "rest_length",
          "rule",       "cohesion", "alignment", "separation", "separation_softening"});
  if (dims < 2) f.Fail("type", "a flock needs dims >= 2");
  GeneratedFlock out;
  FlockSceneDef& fl = out.flock;
  fl.line = f.Line();
  const std::string name = f.Name("name", "bird");
  fl.linkName = f.Name("link_name", name);
  const int count = static_cast<int>(f.Integer("count", 100, 2, 1'000'000));
  // The neighbour search's grid spans 3 axes: above 3-D it compares about every pair, count^2 x
  // dims a tick (a 32-D flock of 100,000 birds took minutes a tick). Bounded at load.
  if (dims > kFlockPairWorkAboveDims &&
      static_cast<long long>(count) * count * dims > kMaxFlockPairWork)
    f.Fail("count",
           std::to_string(count) + " birds in " + std::to_string(dims) +
               "-D: the neighbour search compares count x count x dims = " +
               std::to_string(static_cast<long long>(count) * count * dims) +
               (kFuzzBuild ? " values a tick; the fuzz build takes" : " values a tick above 3-D;") +
               " at most " + std::to_string(kMaxFlockPairWork) + " (about " +
               std::to_string(static_cast<long long>(
                   std::sqrt(static_cast<double>(kMaxFlockPairWork) / dims))) +
               " birds)");
  const double mass = f.Number("mass", 1.0);
  if (!(mass > 0)) f.Fail("mass", "must be > 0");
  const std::vector<double> lo = Box(f, "box_min", dims, -1.0);
  const std::vector<double> hi = Box(f, "box_max", dims, 1.0);
  double volume = 1.0;
  for (int a = 0; a < dims; ++a) {
    if (!(hi[a] >= lo[a])) f.Fail("box_max", "must be at least box_min on every axis");
    volume *= hi[a] - lo[a];
  }
  if (!std::isfinite(volume))  // +-1e308: the default rest_length would be infinite
    f.Fail("box_max", "the box is too large: its volume is not a finite number");
  const auto seed = static_cast<std::uint64_t>(f.Integer("seed", 1, 0, INT64_MAX));
  // Model units per second, given per tick to the model.
  const double speed = f.Number("speed", 0.2, 0.0, 1e6) / tickRate;
  FlockDef& r = fl.rule;
  r.fieldOfViewDegrees = f.Number("field_of_view", 180.0, 0.0, 360.0);
  r.neighbours = static_cast<int>(f.Integer("neighbours", 3, 1, kMaxFlockNeighbours));
  r.range = f.Number("range", 0.0, 0.0, 1e12);
  r.stiffness = f.Number("stiffness", 0.001, -1e12, 1e12);
  r.damping = f.Number("damping", 0.01, -1e12, 1e12);
  // By default the spacing of the first cloud: (box volume / count)^(1/dims).
  r.restLength = f.Number("rest_length", std::pow(volume / count, 1.0 / dims), 0.0, 1e12);
  const std::string rule = f.String("rule", "nearest");
  if (rule == "nearest")
    r.rule = FlockDef::Rule::kNearest;
  else if (rule == "boids")
    r.rule = FlockDef::Rule::kBoids;
  else
    f.Fail("rule", "'" + EchoToken(rule) + "' is not nearest or boids");
  for (const char* key : {"cohesion", "alignment", "separation", "separation_softening"})
    if (r.rule != FlockDef::Rule::kBoids && f.Has(key)) f.Fail(key, "needs rule = \"boids\"");
  r.cohesion = f.Number("cohesion", 0.0005, -1e6, 1e6);
  r.alignment = f.Number("alignment", 0.01, -1e6, 1e6);
  r.separation = f.Number("separation", 0.00002, -1e6, 1e6);
  // eps of the separation's s·d/(|d|² + eps²): by default a tenth of the rest length, beyond
  // which the force is within 1 % of s/|d| (docs/design.md, "The flock").
  r.separationSoftening =
      f.Number("separation_softening", r.restLength > 0 ? r.restLength / 10 : 1e-3, 1e-9, 1e6);
  if (r.rule == FlockDef::Rule::kNearest) r.cohesion = r.alignment = r.separation = 0.0;

  std::vector<double> positions;
  PlaceFlock(count, dims, lo, hi, speed, seed, positions, fl.speeds);
  out.masses.resize(count);
  fl.birds.resize(count);
  for (int i = 0; i < count; ++i) {
    MassDef& m = out.masses[i];
    m.name = name;
    m.mass = mass;
    m.position.assign(positions.begin() + static_cast<std::ptrdiff_t>(i) * dims,
                      positions.begin() + static_cast<std::ptrdiff_t>(i + 1) * dims);
    fl.birds[i] = firstId + i;
  }
  return out;
}

}  // namespace msd
