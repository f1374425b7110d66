#include "fileformats/mdl_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "fileformats/mdl_macros.h"

namespace msd::mdl {
namespace {

// A line's words: runs of non-blanks, a `[...]` group (mi-gen~'s form: a proxy `[@s 0.3]`, an
// expression `[1 + 2*K]`, a position `[x y z]`) one word with its blanks.
bool SplitWords(std::string_view text, std::vector<std::string>& w) {
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    std::size_t end = i;
    if (text[i] == '[') {
      end = text.find(']', i);
      if (end == std::string_view::npos) return false;
      ++end;
    } else {
      while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end])) &&
             text[end] != '[')
        ++end;
    }
    w.emplace_back(text.substr(i, end - i));
    i = end;
  }
  return true;
}

// The blank-separated words inside a `[...]` word; the word itself otherwise.
std::vector<std::string> Inner(const std::string& word) {
  if (word.size() < 2 || word.front() != '[') return {word};
  std::vector<std::string> w;
  std::istringstream in(word.substr(1, word.size() - 2));
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += w;
  return s;
}

bool IsLinkType(const std::string& t) {
  static const char* kTypes[] = {"spring",   "damper",         "springDamper", "contact",
                                 "nlSpring", "nlSpring2",      "nlSpring3",    "nlPluck",
                                 "nlBow",    "nlSpringDamper", "nlContact"};
  for (const char* k : kTypes)
    if (t == k) return true;
  return false;
}

class Parser {
 public:
  explicit Parser(const std::string& path) : path_(path) {}

  MdlModel Parse(std::string_view text) {
    std::size_t start = 0;
    int line = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++line;
      Line(text.substr(start, end - start), line);
      start = end + 1;
    }
    for (Deferred& d : deferred_) {
      labelOf_ = d.label;
      if (IsLinkType(d.type))
        LinkModule(d.label, d.type, std::move(d.args), d.line);
      else
        Port(d.label, d.type, std::move(d.args), d.line);
    }
    return std::move(model_);
  }

 private:
  [[noreturn]] void Fail(int line, const std::string& module, const std::string& why) const {
    throw MdlError(path_ + ":" + std::to_string(line) + ": " + module + ": " + why);
  }

  void Line(std::string_view raw, int line) {
    if (raw.size() > kMaxMdlLineBytes)
      Fail(line, "line", "longer than " + std::to_string(kMaxMdlLineBytes) + " bytes");
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    std::vector<std::string> w;
    if (!SplitWords(raw.substr(0, raw.find('#')), w)) Fail(line, "line", "a '[' is not closed");
    if (w.empty()) return;
    // mi-gen~'s `~begin NAME` / `~end NAME`: the display buffers its masses are drawn in.
    if (w[0] == "~begin" || w[0] == "~end") {
      if (w.size() != 2) Fail(line, w[0], "takes a buffer name (1 argument)");
      return;
    }
    if (w[0].size() < 2 || w[0][0] != '@') Fail(line, w[0], "a module line starts with its @label");
    if (w.size() < 2) Fail(line, w[0], "a label needs a module type after it");
    const std::string label = w[0].substr(1);
    const std::string& type = w[1];
    Claim(label, line, type);
    labelOf_ = label;
    Module(label, type, std::vector<std::string>(w.begin() + 2, w.end()), line);
  }

  // A label (a module's, or an element a macro makes) is used once.
  void Claim(const std::string& label, int line, const std::string& type) {
    const auto [it, fresh] = labels_.emplace(label, line);
    const bool link = IsLinkType(type);
    if (!fresh && link && linkLabels_.count(label)) return;  // MIMS: a link's label is unused
    if (link) linkLabels_.insert(label);
    if (!fresh) {
      if (it->second == line) Fail(line, type, "makes " + label + " twice");
      Fail(line, type,
           "the label @" + label + " is used twice (line " + std::to_string(it->second) + ")");
    }
    if (++modules_ > kMaxMdlModules)
      Fail(line, type, "more than " + std::to_string(kMaxMdlModules) + " modules");
  }

  void Count(const std::vector<std::string>& a, std::size_t lo, std::size_t hi, int line,
             const std::string& type, const char* shape) const {
    if (a.size() < lo || a.size() > hi)
      Fail(line, type,
           "takes " + std::string(shape) + ", got " + std::to_string(a.size()) + " argument" +
               (a.size() == 1 ? "" : "s"));
  }

  // A number or an expression of params defined above (`[...]`: blanks allowed). `param`: set
  // to the audioParam it names when the argument is exactly one audioParam's name (else -1).
  // An audioParam anywhere else is its value at load.
  double Value(const std::string& text, int line, const std::string& type, int* param = nullptr) {
    if (param) *param = -1;
    const std::string expr = Joined(Inner(text));
    if (param)
      for (std::size_t i = 0; i < model_.audioParams.size(); ++i)
        if (model_.audioParams[i].label == expr) {
          *param = static_cast<int>(i);
          return model_.audioParams[i].value;
        }
    try {
      return EvaluateMdlExpression(expr, params_);
    } catch (const MdlError& e) {
      Fail(line, type, e.what());
    }
  }

  // A position: a value, or mi-gen~'s `[x y z]`, whose z is the 1-D position.
  double Position(const std::string& text, int line, const std::string& type) {
    const std::vector<std::string> w = Inner(text);
    if (w.size() == 3 && text.front() == '[') return Value(w[2], line, type);
    return Value(text, line, type);
  }

  // A module reference: `@mass`, `[@macro a]` or `[@macro a b]` (a point of a macro, in
  // [0, 1]), or `@macro` with its point in `place` (MIMS's form, the point an argument at the
  // end of the line: `a` or `a:b`).
  std::vector<MdlPoint> Ref(const std::string& text, const std::string* place, int line,
                            const std::string& type) {
    std::vector<std::string> w = Inner(text);
    if (w.empty() || w[0].size() < 2 || w[0][0] != '@')
      Fail(line, type, "'" + text + "' is not a module reference (@label)");
    const std::string name = w[0].substr(1);
    if (const auto it = massIndex_.find(name); it != massIndex_.end()) {
      if (w.size() > 1) Fail(line, type, text + ": @" + name + " is not a macro");
      return {{it->second, 1.0}};
    }
    const auto mc = macros_.find(name);
    if (mc == macros_.end()) {
      if (labels_.count(name) && name != labelOf_)
        Fail(line, type, w[0] + " is not a mass-type module");
      Fail(line, type, "no mass-type module " + w[0] + " in the file");
    }
    if (w.size() == 1 && place) {  // MIMS: `@s ... 0.3` or `@mesh ... 0.3:0.5`
      const std::size_t colon = place->find(':');
      w.push_back(place->substr(0, colon));
      if (colon != std::string::npos) w.push_back(place->substr(colon + 1));
    }
    const bool mesh = IsMeshMacro(mc->second.type);
    if (w.size() != (mesh ? 3u : 2u))
      Fail(line, type,
           text + ": a point of the " + (mesh ? "mesh" : "string") + " @" + name + " takes " +
               (mesh ? "two places" : "one place") + " in [0, 1] (" +
               (mesh ? "[@" + name + " a b]" : "[@" + name + " a]") + ")");
    const double a = Value(w[1], line, type);
    const double b = mesh ? Value(w[2], line, type) : 0.0;
    return MacroPoint(mc->second, a, b);
  }

  bool IsMacro(const std::string& text) const {
    return text.size() > 1 && text[0] == '@' && macros_.count(text.substr(1));
  }

  void AddMass(MdlMass m) {
    massIndex_.emplace(m.label, static_cast<int>(model_.masses.size()));
    model_.masses.push_back(std::move(m));
  }

  void Module(const std::string& label, const std::string& type, std::vector<std::string> a,
              int line) {
    MacroType macro;
    if (type == "param") {
      Count(a, 1, kMaxMdlLineBytes, line, type, "a value");
      params_.emplace_back(label, Value(Joined(a), line, type));  // blanks and all
    } else if (type == "audioParam") {
      AudioParam(label, a, line);
    } else if (type == "mass" || type == "massG" || type == "osc") {
      MobileMass(label, type, a, line);
    } else if (type == "ground" || type == "posInput") {
      CountWithMotion(a, 1, line, type, "X0");
      MdlMass m;
      m.label = label;
      m.type = type == "ground" ? MassType::kGround : MassType::kPosInput;
      m.x0 = m.x1 = Position(a[0], line, type);
      m.line = line;
      AddMass(std::move(m));
    } else if (IsLinkType(type) || type == "frcInput" || type == "posOutput" ||
               type == "frcOutput") {
      deferred_.push_back({label, type, std::move(a), line});
    } else if (MacroTypeOf(type, &macro)) {
      Macro(label, type, macro, a, line);
    } else {
      Fail(line, type, "not a module type of the .mdl format");
    }
  }

  // `@a audioParam VALUE [MIN MAX]`, or MIMS's and mi-gen~'s `@a audioParam @inN` (the signal
  // of the patch's inlet N: 0 until a controller moves it, over 0 to 1).
  void AudioParam(const std::string& label, const std::vector<std::string>& a, int line) {
    const std::string type = "audioParam";
    Count(a, 1, 3, line, type, "a value, and optionally its min and max, or an @inN");
    if (a.size() == 2) Fail(line, type, "a min needs a max");
    MdlAudioParam p;
    p.label = label;
    p.line = line;
    if (a.size() == 1 && a[0].size() > 1 && a[0][0] == '@') {
      if (a[0].rfind("@in", 0) != 0) Fail(line, type, a[0] + " is not an input (@inN)");
      p.min = 0;
      p.max = 1;
    } else {
      p.value = Value(a[0], line, type);
      p.min = a.size() == 3 ? Value(a[1], line, type) : std::min(0.0, 2 * p.value);
      p.max = a.size() == 3 ? Value(a[2], line, type) : std::max(0.0, 2 * p.value);
      if (p.min == p.max) p.max = p.min + 1;
    }
    model_.audioParams.push_back(p);
    params_.emplace_back(label, p.value);  // its value at load, in an expression
  }

  // n arguments, or n and MIMS's 3 motion-data words (a buffer name and two numbers).
  void CountWithMotion(const std::vector<std::string>& a, std::size_t n, int line,
                       const std::string& type, const std::string& shape) const {
    if (a.size() != n && a.size() != n + 3)
      Fail(line, type,
           "takes " + shape + " (" + std::to_string(n) +
               " arguments, or 3 more of motion data), got " + std::to_string(a.size()) +
               " argument" + (a.size() == 1 ? "" : "s"));
  }

  // mass M X0 X1 | mass M G X0 V (mi-gen~); massG M X0 X1 G; osc M K Z X0 X1 | osc M K Z G X0 V
  // (mi-gen~). mi-gen~'s G is per second squared at 44.1 kHz (its gravity / 44100), V a speed
  // a second.
  void MobileMass(const std::string& label, const std::string& type,
                  const std::vector<std::string>& a, int line) {
    const bool osc = type == "osc", g = type == "massG";
    const std::size_t n = osc ? 5 : g ? 4 : 3;
    const bool migen = !g && a.size() == n + 1;
    if (!migen)
      CountWithMotion(a, n, line, type, osc ? "M K Z X0 X1" : g ? "M X0 X1 G" : "M X0 X1");
    MdlMass m;
    m.label = label;
    m.type = osc ? MassType::kOsc : g ? MassType::kMassG : MassType::kMass;
    m.m = Value(a[0], line, type);
    const std::size_t at = osc ? 3 : 1;  // the first position argument
    if (osc) {
      m.k = Value(a[1], line, type);
      m.z = Value(a[2], line, type);
    }
    if (migen) {
      m.gravity = Value(a[at], line, type) / 44100.0;
      m.x0 = m.x1 = Position(a[at + 1], line, type);
      m.speed = Value(a[at + 2], line, type);
      if (m.gravity != 0 && !osc) m.type = MassType::kMassG;
    } else {
      m.x0 = Position(a[at], line, type);
      m.x1 = Position(a[at + 1], line, type);
      if (g) m.gravity = Value(a[3], line, type);
    }
    m.line = line;
    if (!(m.m > 0)) Fail(line, type, "M must be > 0, got " + a[0]);
    AddMass(std::move(m));
  }

  // MIMS: string N M K Z X0, stiffString N M K K2 Z X0, mesh L W M K Z X0; mi-gen~: the same
  // with an optional Zo, then X0 V (a speed a second) in place of X0.
  void Macro(const std::string& label, const std::string& type, MacroType t,
             const std::vector<std::string>& a, int line) {
    const bool mesh = IsMeshMacro(t);
    const std::size_t n = t == MacroType::kString || t == MacroType::kChain ? 5 : 6;
    const char* shape = mesh                           ? "L W M K Z X0 (or L W M K Z [Zo] X0 V)"
                        : t == MacroType::kStiffString ? "N M K K2 Z X0 (or N M K K2 Z [Zo] X0 V)"
                                                       : "N M K Z X0 (or N M K Z [Zo] X0 V)";
    Count(a, n, n + 2, line, type, shape);
    MdlMacro mc;
    mc.label = label;
    mc.type = t;
    mc.line = line;
    std::size_t i = 0;
    mc.length = Size(a[i++], line, type);
    if (mesh) mc.width = Size(a[i++], line, type);
    if (static_cast<double>(mc.length) * mc.width > static_cast<double>(kMaxMdlModules))
      Fail(line, type, "more than " + std::to_string(kMaxMdlModules) + " masses");
    if (!mesh && mc.length < 2) Fail(line, type, "a string or chain needs 2 masses or more");
    mc.m = Value(a[i++], line, type);
    if (!(mc.m > 0)) Fail(line, type, "M must be > 0, got " + a[i - 1]);
    mc.k = Value(a[i++], line, type, &mc.kParam);
    if (t == MacroType::kStiffString) mc.k2 = Value(a[i++], line, type);
    mc.z = Value(a[i++], line, type, &mc.zParam);
    if (a.size() == n + 2) mc.zo = Value(a[i++], line, type);
    mc.x0 = Position(a[i++], line, type);
    if (a.size() > n) mc.speed = Value(a[i++], line, type);
    ExpandMacro(mc, model_);
    for (std::size_t m = static_cast<std::size_t>(mc.firstMass); m < model_.masses.size(); ++m)
      if (!model_.masses[m].label.empty()) {
        Claim(model_.masses[m].label, line, type);
        massIndex_.emplace(model_.masses[m].label, static_cast<int>(m));
      }
    for (std::size_t l = links_; l < model_.links.size(); ++l)
      Claim(model_.links[l].label, line, type);
    links_ = model_.links.size();
    macros_.emplace(label, mc);
  }

  int Size(const std::string& text, int line, const std::string& type) {
    const double v = Value(text, line, type);
    if (!(v >= 1) || v != std::floor(v) || v > static_cast<double>(kMaxMdlModules))
      Fail(line, type, "a count of masses must be a whole number >= 1, got " + text);
    return static_cast<int>(v);
  }

  void Port(const std::string& label, const std::string& type, std::vector<std::string> a,
            int line) {
    std::string place;
    if (a.size() == 2 && IsMacro(a[0])) {  // MIMS: `@in1 frcInput @s 0.3`
      place = a[1];
      a.pop_back();
    }
    Count(a, 1, 1, line, type, "@mass (1 argument)");
    MdlPort p;
    p.label = label;
    p.type = type == "frcOutput" ? OutputType::kForce : OutputType::kPosition;
    p.points = Ref(a[0], place.empty() ? nullptr : &place, line, type);
    p.mass = p.points[0].mass;
    p.line = line;
    if (type == "frcOutput" && p.points.size() > 1)
      Fail(line, type, a[0] + " falls between masses: a force output names one mass");
    if (type == "frcInput") {
      model_.forceInputs.push_back(std::move(p));
    } else {
      if (model_.outputs.size() >= static_cast<std::size_t>(kMaxMdlOutputs))
        Fail(line, type, "more than " + std::to_string(kMaxMdlOutputs) + " outputs");
      model_.outputs.push_back(std::move(p));
    }
  }

  void LinkModule(const std::string& label, const std::string& type, std::vector<std::string> a,
                  int line);
  void LinkArguments(MdlLink& l, const std::string& type, const std::vector<std::string>& a,
                     int line);
  void AddLinkBetween(MdlLink l, const std::vector<MdlPoint>& p1, const std::vector<MdlPoint>& p2,
                      const std::string& type);
  int PointMass(const std::vector<MdlPoint>& p, int line, const std::string& type);

  std::string path_;
  MdlModel model_;
  std::vector<std::pair<std::string, double>> params_;
  std::unordered_map<std::string, int> massIndex_;
  std::unordered_map<std::string, int> labels_;
  std::unordered_set<std::string> linkLabels_;  // labels of interactions: may repeat
  // Interactions and ports, read after every mass (MIMS reads the masses first: a link may
  // name a mass further down).
  struct Deferred {
    std::string label, type;
    std::vector<std::string> args;
    int line;
  };
  std::vector<Deferred> deferred_;
  std::unordered_map<std::string, MdlMacro> macros_;
  std::string labelOf_;  // the module being read (its own label is claimed already)
  std::size_t modules_ = 0, links_ = 0;
};

// An interaction: its two references, then its arguments (MIMS: a macro's point at the end).
void Parser::LinkModule(const std::string& label, const std::string& type,
                        std::vector<std::string> a, int line) {
  if (a.size() < 2) Fail(line, type, "takes @m1 @m2 and its parameters");
  std::string place1, place2;
  const bool macro1 = IsMacro(a[0]), macro2 = IsMacro(a[1]);
  if (macro2 && a.size() > 2) {
    place2 = a.back();
    a.pop_back();
  }
  if (macro1 && a.size() > 2) {
    place1 = a.back();
    a.pop_back();
  }
  if (macro1 && macro2) std::swap(place1, place2);  // MIMS: m1's point, then m2's
  const std::vector<MdlPoint> p1 = Ref(a[0], place1.empty() ? nullptr : &place1, line, type);
  const std::vector<MdlPoint> p2 = Ref(a[1], place2.empty() ? nullptr : &place2, line, type);
  MdlLink l;
  l.label = label;
  l.line = line;
  LinkArguments(l, type, std::vector<std::string>(a.begin() + 2, a.end()), line);
  AddLinkBetween(std::move(l), p1, p2, type);
}

void Parser::LinkArguments(MdlLink& l, const std::string& type, const std::vector<std::string>& a,
                           int line) {
  if (type == "spring") {
    Count(a, 1, 2, line, type, "@m1 @m2 K [Z]");
    l.type = a.size() == 2 ? LinkType::kSpringDamper : LinkType::kSpring;
  } else if (type == "damper") {
    Count(a, 1, 1, line, type, "@m1 @m2 Z");
    l.type = LinkType::kDamper;
    l.z = Value(a[0], line, type, &l.zParam);
    return;
  } else if (type == "springDamper") {
    Count(a, 2, 2, line, type, "@m1 @m2 K Z");
    l.type = LinkType::kSpringDamper;
  } else if (type == "contact") {
    Count(a, 2, 3, line, type, "@m1 @m2 K Z [threshold]");
    l.type = LinkType::kContact;
    if (a.size() > 2) l.threshold = Value(a[2], line, type);
  } else if (type == "nlPluck" || type == "nlBow") {
    const bool pluck = type == "nlPluck";
    Count(a, 2, 3, line, type, pluck ? "@m1 @m2 K scale [Z]" : "@m1 @m2 Z scale [smooth]");
    l.type = pluck ? LinkType::kNlPluck : LinkType::kNlBow;
    if (pluck) {
      l.k = Value(a[0], line, type, &l.kParam);
      if (a.size() > 2) l.z = Value(a[2], line, type, &l.zParam);
    } else {
      l.z = Value(a[0], line, type, &l.zParam);
      if (a.size() > 2 && Value(a[2], line, type) > 0) l.type = LinkType::kNlBowSmooth;
    }
    l.q = Value(a[1], line, type);
    if (!(l.q > 0)) Fail(line, type, "the scale must be > 0, got " + a[1]);
    return;
  } else if (type == "nlSpringDamper" || type == "nlContact") {
    const bool contact = type == "nlContact";
    Count(a, 4, contact ? 5 : 4, line, type,
          contact ? "@m1 @m2 K Q Kup Z [threshold]" : "@m1 @m2 K Q Kup Z");
    l.type = contact ? LinkType::kNlContactClipped : LinkType::kNlSpringClipped;
    l.k = Value(a[0], line, type, &l.kParam);
    l.q = Value(a[1], line, type);
    l.kUp = Value(a[2], line, type);
    l.z = Value(a[3], line, type, &l.zParam);
    if (contact && a.size() > 4) l.threshold = Value(a[4], line, type);
    if (l.q != 0 && l.k < l.kUp && !(l.q > 0))
      Fail(line, type,
           "the cubic stiffness Q must be >= 0 (mi.lib's tipping point sqrt(Kup - K) / Q)");
    return;
  } else {
    Count(a, 3, 3, line, type, "@m1 @m2 K Q Z");
    l.type = type == "nlSpring3" ? LinkType::kNlSpring3 : LinkType::kNlSpring2;
    l.k = Value(a[0], line, type, &l.kParam);
    l.q = Value(a[1], line, type);
    l.z = Value(a[2], line, type, &l.zParam);
    return;
  }
  l.k = Value(a[0], line, type, &l.kParam);
  if (a.size() > 1) l.z = Value(a[1], line, type, &l.zParam);
}

// A link between two points: a mass, or a point of a macro between its masses (MIMS's proxy,
// mi-gen~'s proxy_N: a fixed mass placed each tick at the weighted sum of its masses, whose
// force they share by the same weights; engine Model::AddProxy).
void Parser::AddLinkBetween(MdlLink l, const std::vector<MdlPoint>& p1,
                            const std::vector<MdlPoint>& p2, const std::string& type) {
  l.mass1 = PointMass(p1, l.line, type);
  l.mass2 = PointMass(p2, l.line, type);
  model_.links.push_back(std::move(l));
  links_ = model_.links.size();
}

int Parser::PointMass(const std::vector<MdlPoint>& p, int line, const std::string& type) {
  if (p.size() == 1 && p[0].weight == 1.0) return p[0].mass;
  MdlMass m;
  m.label = "proxy_" + std::to_string(model_.proxies.size());
  m.type = MassType::kGround;
  m.fixed = true;
  for (const MdlPoint& q : p) m.x0 += q.weight * model_.masses[static_cast<std::size_t>(q.mass)].x0;
  m.x1 = m.x0;
  m.line = line;
  Claim(m.label, line, type);
  model_.proxies.push_back({static_cast<int>(model_.masses.size()), p});
  AddMass(std::move(m));
  return model_.proxies.back().mass;
}

}  // namespace

MdlModel ParseMdl(std::string_view text, const std::string& path) {
  return Parser(path).Parse(text);
}

MdlModel LoadMdlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MdlError(path + ":0: file: cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return ParseMdl(s.str(), path);
}

}  // namespace msd::mdl
