#include "instruments/generators.h"

#include "instruments/split_mix64.h"

namespace msd {

namespace {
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
