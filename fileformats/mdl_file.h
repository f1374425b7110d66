// The .mdl model files of the mass-interaction tools (mi-creative's MIMS, mi-gen~, mi_faust):
// one module a line, `@label type arguments...`, `#` to the end of a line a comment. Parsed
// here into plain data (docs/mdl.md): parameters (`param`, `audioParam`) evaluated, module
// references (`@m1`) resolved to the module they name, every argument count and number
// checked. A module this program cannot play is refused, never skipped: every error is one
// line, "FILE:LINE: MODULE: why" (MdlError).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace msd::mdl {

class MdlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MassType { kMass, kMassG, kOsc, kGround, kPosInput };
enum class LinkType {
  kSpring,
  kDamper,
  kSpringDamper,
  kContact,
  kNlSpring2,         // nlSpring, nlSpring2: K Q Z
  kNlSpring3,         // nlSpring3: K Q Z
  kNlPluck,           // nlPluck: K scale
  kNlBow,             // nlBow: Z scale (smooth = 0)
  kNlBowSmooth,       // nlBow: Z scale smooth (smooth > 0: mi.lib's type 1)
  kNlSpringClipped,   // nlSpringDamper: K Q Kup Z (mi.lib nlSpringDamperClipped)
  kNlContactClipped,  // nlContact: K Q Kup Z [threshold] (mi.lib nlCollisionClipped)
};
enum class OutputType { kPosition, kForce };

struct MdlMass {
  std::string label;  // without the @
  MassType type = MassType::kMass;
  double m = 1.0;             // mass and osc: M
  double k = 0.0, z = 0.0;    // osc: its spring and damper to the origin
  double x0 = 0.0, x1 = 0.0;  // position and delayed position (x[0], x[-1])
  double gravity = 0.0;       // massG: the constant force it receives, as -gravity
  double speed = 0.0;         // mi-gen~'s forms: a speed in units a second, added at load
  bool fixed = false;         // a macro's fixed end, edge or corner: a fixed mass at X0
  int line = 0;
};

struct MdlLink {
  std::string label;
  LinkType type = LinkType::kSpring;
  int mass1 = 0, mass2 = 0;  // indices into MdlModel::masses
  double k = 0.0, z = 0.0;
  double threshold = 0.0;  // contact: the distance at which it starts
  double q = 0.0;          // nlSpring2/3: the non-linear stiffness; nlPluck, nlBow: the scale
  double kUp = 0.0;        // nlSpringDamper, nlContact: the upper (clipping) stiffness
  // audioParams the values come from (indices into MdlModel::audioParams; -1: a constant).
  int kParam = -1, zParam = -1;
  int line = 0;
};

struct MdlAudioParam {
  std::string label;
  double value = 0.0;
  double min = 0.0, max = 0.0;  // the range a controller sweeps
  int line = 0;
};

// A point a port acts on: a mass, or a point of a macro between its masses (MIMS's proxy),
// as masses and weights summing to 1.
struct MdlPoint {
  int mass = 0;
  double weight = 1.0;
};

struct MdlPort {  // frcInput, posOutput, frcOutput
  std::string label;
  OutputType type = OutputType::kPosition;  // outputs only
  int mass = 0;                             // points[0].mass
  int line = 0;
  std::vector<MdlPoint> points;  // one of weight 1 unless it names a point of a macro
};

// A point of a macro between its masses that a link names (MIMS's proxy): the fixed mass
// `mass`, placed each tick at the weighted sum of the points' masses.
struct MdlProxy {
  int mass = 0;
  std::vector<MdlPoint> points;
};

struct MdlModel {
  std::vector<MdlMass> masses;  // in file order
  std::vector<MdlProxy> proxies;
  std::vector<MdlLink> links;
  std::vector<MdlAudioParam> audioParams;
  std::vector<MdlPort> forceInputs;
  std::vector<MdlPort> outputs;  // posOutput and frcOutput, in file order
};

// Limits, checked while reading (docs/mdl.md). A macro counts its masses and links as modules.
inline constexpr int kMaxMdlOutputs = 64;
inline constexpr std::size_t kMaxMdlModules = std::size_t{1} << 22;
inline constexpr std::size_t kMaxMdlLineBytes = 4096;

// `path` names the file in errors.
MdlModel ParseMdl(std::string_view text, const std::string& path);
MdlModel LoadMdlFile(const std::string& path);

// The value of a parameter expression: numbers, parameter names, + - * / ^ and parentheses,
// unary minus. Throws MdlError("why") with no place.
double EvaluateMdlExpression(std::string_view text,
                             const std::vector<std::pair<std::string, double>>& params);

}  // namespace msd::mdl
