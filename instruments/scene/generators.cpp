#include "instruments/scene/generators.h"

#include "instruments/scene/split_mix64.h"

namespace msd {

namespace {
void AddLink(const GeneratorDef& def, int a, int b, std::vector<LinkDef>& links) {
  LinkDef& l = links.emplace_back(def.link);
  l.mass1 = a;
  l.mass2 = b;
}
}  // namespace

long long GeneratedLinks(const GeneratorDef& def) {
  if (!def.hasLinks) return 0;
  if (def.type == GeneratorDef::Type::kChain) return def.count > 0 ? def.count - 1 : 0;
  const long long rows = def.rows, cols = def.cols;
  return rows * (cols - 1) + (rows - 1) * cols;
}

void Generate(const GeneratorDef& def, int dims, int firstId, std::vector<MassDef>& masses,
              std::vector<LinkDef>& links) {
  auto coord = [](const std::vector<double>& v, int a, double fallback) {
    return a < static_cast<int>(v.size()) ? v[a] : fallback;
  };
  // Each mass is made in place; its name is a copy of the generator's (no allocation for a
  // short name).
  if (def.type == GeneratorDef::Type::kChain) {
    SplitMix64 rng{def.seed};
    for (int i = 0; i < def.count; ++i) {
      MassDef& m = masses.emplace_back();
      m.name = def.name;
      m.mass = def.mass;
      m.mobile = !(def.fixedEnds && (i == 0 || i == def.count - 1));
      m.position.resize(dims);
      for (int a = 0; a < dims; ++a) {
        if (def.random) {
          const double lo = coord(def.boxMin, a, -1.0), hi = coord(def.boxMax, a, 1.0);
          m.position[a] = lo + (hi - lo) * rng.Uniform();
        } else {
          m.position[a] = coord(def.start, a, 0.0) + i * coord(def.step, a, a == 0 ? 1.0 : 0.0);
        }
      }
      if (def.hasLinks && i > 0) AddLink(def, firstId + i - 1, firstId + i, links);
    }
  } else {
    for (int r = 0; r < def.rows; ++r)
      for (int c = 0; c < def.cols; ++c) {
        MassDef& m = masses.emplace_back();
        m.name = def.name;
        m.mass = def.mass;
        const bool border = r == 0 || c == 0 || r == def.rows - 1 || c == def.cols - 1;
        const bool corner = (r == 0 || r == def.rows - 1) && (c == 0 || c == def.cols - 1);
        m.mobile = !(def.fixedBorder && border) && !(def.fixedCorners && corner);
        m.position.assign(dims, 0.0);
        m.position[0] = coord(def.origin, 0, 0.0) + c * coord(def.spacing, 0, 1.0);
        m.position[1] = coord(def.origin, 1, 0.0) + r * coord(def.spacing, 1, 1.0);
        const int id = firstId + r * def.cols + c;
        if (def.hasLinks && c > 0) AddLink(def, id - 1, id, links);
        if (def.hasLinks && r > 0) AddLink(def, id - def.cols, id, links);
      }
  }
}

}  // namespace msd
