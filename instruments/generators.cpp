#include "instruments/generators.h"

namespace msd {

namespace {
// SplitMix64: a small, fully specified generator, so positions are the same everywhere.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
};

LinkDef Link(const GeneratorDef& def, int a, int b) {
  LinkDef l = def.link;
  l.mass1 = a;
  l.mass2 = b;
  return l;
}
}  // namespace

GeneratedStructure Generate(const GeneratorDef& def, int dims, int firstId) {
  GeneratedStructure out;
  auto coord = [](const std::vector<double>& v, int a, double fallback) {
    return a < static_cast<int>(v.size()) ? v[a] : fallback;
  };
  if (def.type == GeneratorDef::Type::kChain) {
    SplitMix64 rng{def.seed};
    for (int i = 0; i < def.count; ++i) {
      MassDef m;
      m.name = def.name;
      m.mass = def.mass;
      m.mobile = !(def.fixedEnds && (i == 0 || i == def.count - 1));
      for (int a = 0; a < dims; ++a) {
        if (def.random) {
          const double lo = coord(def.boxMin, a, -1.0), hi = coord(def.boxMax, a, 1.0);
          m.position.push_back(lo + (hi - lo) * rng.Uniform());
        } else {
          m.position.push_back(coord(def.start, a, 0.0) +
                               i * coord(def.step, a, a == 0 ? 1.0 : 0.0));
        }
      }
      out.masses.push_back(std::move(m));
      if (def.hasLinks && i > 0) out.links.push_back(Link(def, firstId + i - 1, firstId + i));
    }
  } else {
    for (int r = 0; r < def.rows; ++r)
      for (int c = 0; c < def.cols; ++c) {
        MassDef m;
        m.name = def.name;
        m.mass = def.mass;
        const bool border = r == 0 || c == 0 || r == def.rows - 1 || c == def.cols - 1;
        const bool corner = (r == 0 || r == def.rows - 1) && (c == 0 || c == def.cols - 1);
        m.mobile = !(def.fixedBorder && border) && !(def.fixedCorners && corner);
        m.position.assign(dims, 0.0);
        m.position[0] = coord(def.origin, 0, 0.0) + c * coord(def.spacing, 0, 1.0);
        m.position[1] = coord(def.origin, 1, 0.0) + r * coord(def.spacing, 1, 1.0);
        out.masses.push_back(std::move(m));
        const int id = firstId + r * def.cols + c;
        if (def.hasLinks && c > 0) out.links.push_back(Link(def, id - 1, id));
        if (def.hasLinks && r > 0) out.links.push_back(Link(def, id - def.cols, id));
      }
  }
  return out;
}

}  // namespace msd
