#include "fileformats/mdl_macros.h"

#include <algorithm>
#include <cmath>

namespace msd::mdl {
namespace {

// Whether mass i (of `length` x `width`) is held fixed, as migen-integrated.genexpr holds it:
// a string's two ends (compute_string, compute_stiff_string: their force is zeroed and they are
// never moved), a closed mesh's border and a corner mesh's four corners (compute_mesh, edges 2
// and 1: put back at mass 0's position each tick).
bool Fixed(const MdlMacro& mc, int i, int j) {
  const bool endI = i == 0 || i == mc.length - 1, endJ = j == 0 || j == mc.width - 1;
  switch (mc.type) {
    case MacroType::kString:
    case MacroType::kStiffString:
      return endI;
    case MacroType::kClosedMesh:
      return endI || endJ;
    case MacroType::kCornerMesh:
      return endI && endJ;
    default:
      return false;
  }
}

void AddLink(MdlModel& model, const MdlMacro& mc, const std::string& name, int a, int b, double k,
             double z, bool withParams) {
  MdlLink l;
  l.label = mc.label + "_" + name;
  l.type = z != 0 || mc.zParam >= 0 ? LinkType::kSpringDamper : LinkType::kSpring;
  l.mass1 = mc.firstMass + a;
  l.mass2 = mc.firstMass + b;
  l.k = k;
  l.z = z;
  if (withParams) {
    l.kParam = mc.kParam;
    l.zParam = mc.zParam;
  }
  l.line = mc.line;
  model.links.push_back(std::move(l));
}

// Springs K, Z between neighbours: along j (i * W + j, i * W + j + 1), then along i, in the
// order of compute_string, compute_chain and compute_mesh.
void Neighbours(MdlModel& model, const MdlMacro& mc) {
  int n = 0;
  const int w = mc.width;
  for (int i = 0; i < mc.length; ++i)
    for (int j = 0; j + 1 < w; ++j)
      AddLink(model, mc, "r" + std::to_string(n++), i * w + j, i * w + j + 1, mc.k, mc.z, true);
  for (int i = 0; i + 1 < mc.length; ++i)
    for (int j = 0; j < w; ++j)
      AddLink(model, mc, "r" + std::to_string(n++), i * w + j, (i + 1) * w + j, mc.k, mc.z, true);
}

// The stiff string's bending term, compute_stiff_string's extended stencil: for i = -1 .. N-1,
// a spring of stiffness K2 (no damping) from mass clip(i) to mass clip(i + 2), clip to
// [0, N-1]: F = K2 (x[i] - x[i+2]), the masses two apart, with the two ends' own (0, 1) and
// (N-2, N-1) (the last, (N-1, N-1), is no force and is left out).
void Bending(MdlModel& model, const MdlMacro& mc) {
  const int last = mc.length - 1;
  int n = 0;
  for (int i = -1; i < last; ++i) {
    const int a = std::clamp(i, 0, last), b = std::clamp(i + 2, 0, last);
    if (a != b) AddLink(model, mc, "rs" + std::to_string(n++), a, b, mc.k2, 0.0, false);
  }
}

}  // namespace

bool IsMeshMacro(MacroType t) {
  return t == MacroType::kMesh || t == MacroType::kClosedMesh || t == MacroType::kCornerMesh;
}

bool MacroTypeOf(const std::string& type, MacroType* out) {
  static const std::pair<const char*, MacroType> kTypes[] = {
      {"string", MacroType::kString},         {"stiffString", MacroType::kStiffString},
      {"chain", MacroType::kChain},           {"mesh", MacroType::kMesh},
      {"closedMesh", MacroType::kClosedMesh}, {"cornerMesh", MacroType::kCornerMesh}};
  for (const auto& [name, t] : kTypes)
    if (type == name) {
      *out = t;
      return true;
    }
  return false;
}

void ExpandMacro(MdlMacro& mc, MdlModel& model) {
  mc.firstMass = static_cast<int>(model.masses.size());
  for (int i = 0; i < mc.length; ++i)
    for (int j = 0; j < mc.width; ++j) {
      MdlMass m;
      m.label = mc.label + "_" + std::to_string(i * mc.width + j);
      m.m = mc.m;
      m.x0 = m.x1 = mc.x0;
      m.fixed = Fixed(mc, i, j);
      m.type = m.fixed ? MassType::kGround : MassType::kMass;
      if (!m.fixed) m.speed = mc.speed;
      m.line = mc.line;
      model.masses.push_back(std::move(m));
    }
  Neighbours(model, mc);
  if (mc.type == MacroType::kStiffString) Bending(model, mc);
  if (mc.zo == 0) return;
  // Zo (migen-integrated: A = 2 - Zo/M, B = Zo/M - 1): a damper to a fixed point at X0.
  MdlMass origin;
  origin.type = MassType::kGround;
  origin.fixed = true;
  origin.x0 = origin.x1 = mc.x0;
  origin.line = mc.line;
  const int ground = static_cast<int>(model.masses.size()) - mc.firstMass;
  model.masses.push_back(origin);
  int n = 0;
  for (int i = 0; i < mc.length * mc.width; ++i) {
    if (model.masses[static_cast<std::size_t>(mc.firstMass + i)].fixed) continue;
    AddLink(model, mc, "zo" + std::to_string(n++), i, ground, 0.0, mc.zo, false);
    model.links.back().type = LinkType::kDamper;
  }
}

std::vector<MdlPoint> MacroPoint(const MdlMacro& mc, double a, double b) {
  std::vector<MdlPoint> points;
  auto add = [&](int index, double weight) {
    if (weight == 0) return;
    for (MdlPoint& p : points)
      if (p.mass == mc.firstMass + index) {
        p.weight += weight;
        return;
      }
    points.push_back({mc.firstMass + index, weight});
  };
  if (!IsMeshMacro(mc.type)) {  // get_string_linear_ponderation
    const int last = mc.length - 1;
    const double point = std::clamp(a, 0.0, 1.0) * last;
    const int m1 = std::clamp(static_cast<int>(std::floor(point)), 0, last);
    const int m2 = std::clamp(m1 + 1, 0, last);
    const double alpha = point - m1;
    add(m1, 1 - alpha);
    add(m2, alpha);
    return points;
  }
  // get_mesh_linear_ponderation: bilinear between the four masses around (a, b).
  const double px = std::clamp(a, 0.0, 1.0) * (mc.length - 1);
  const double py = std::clamp(b, 0.0, 1.0) * (mc.width - 1);
  const int i1 = static_cast<int>(std::floor(px)), j1 = static_cast<int>(std::floor(py));
  const double ai = px - i1, aj = py - j1;
  const int c1 = std::clamp(i1, 0, mc.length - 1), c2 = std::clamp(i1 + 1, 0, mc.length - 1);
  const int d1 = std::clamp(j1, 0, mc.width - 1), d2 = std::clamp(j1 + 1, 0, mc.width - 1);
  const int w = mc.width;
  add(c1 * w + d1, (1 - ai) * (1 - aj));
  add(c2 * w + d1, ai * (1 - aj));
  add(c1 * w + d2, (1 - ai) * aj);
  add(c2 * w + d2, ai * aj);
  return points;
}

}  // namespace msd::mdl
