// The macros of the .mdl format (MIMS physicsGenerator, mi-gen~'s migen-integrated.genexpr):
// a string, stiff string, chain or mesh declared in one line, expanded here into the masses
// and links it stands for, and the points of a macro that a port or link may name between its
// masses (MIMS's proxies, migen-proxies.genexpr). docs/mdl.md, "Macros".
#pragma once

#include <string>
#include <vector>

#include "fileformats/mdl_file.h"

namespace msd::mdl {

enum class MacroType { kString, kStiffString, kChain, kMesh, kClosedMesh, kCornerMesh };

struct MdlMacro {
  std::string label;
  MacroType type = MacroType::kString;
  int length = 0, width = 1;  // masses: length x width, index i * width + j
  double m = 1.0, k = 0.0, z = 0.0;
  double k2 = 0.0;  // stiffString: the bending stiffness (the spring over two masses)
  double zo = 0.0;  // mi-gen~'s Zo: each mobile mass's damping to a fixed point
  double x0 = 0.0, speed = 0.0;
  int kParam = -1, zParam = -1;  // audioParams of K and Z (-1: constants)
  int firstMass = 0;             // index of its mass 0 in MdlModel::masses
  int line = 0;
};

bool IsMeshMacro(MacroType t);
// The macro's type of a module name, or false.
bool MacroTypeOf(const std::string& type, MacroType* out);

// Appends the macro's masses (label_i, i its index) and links (label_r<n> between neighbours,
// label_rs<n> the stiff string's bending springs, label_zo<n> the Zo dampers) to `model`,
// setting macro.firstMass.
void ExpandMacro(MdlMacro& macro, MdlModel& model);

// The masses and weights of the macro's point at a (strings, chains) or (a, b) (meshes), each
// clamped to [0, 1], as migen-proxies.genexpr interpolates them; weights of 0 left out.
std::vector<MdlPoint> MacroPoint(const MdlMacro& macro, double a, double b);

}  // namespace msd::mdl
