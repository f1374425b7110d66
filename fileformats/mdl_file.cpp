#include "fileformats/mdl_file.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace msd::mdl {
namespace {

// Recursive descent over one token: expr = term (('+'|'-') term)*, term = power (('*'|'/')
// power)*, power = unary (('^'|'**') power)?, unary = '-' unary | atom, atom = number | name |
// '(' expr ')'.
class Expression {
 public:
  Expression(std::string_view text, const std::vector<std::pair<std::string, double>>& params,
             std::vector<std::string>* used = nullptr)
      : s_(text), params_(params), used_(used) {}

  double Value() {
    const double v = Sum();
    if (at_ != s_.size()) Fail("unexpected '" + std::string(1, s_[at_]) + "'");
    if (!std::isfinite(v)) Fail("the value is not finite");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& why) const {
    throw MdlError("'" + std::string(s_) + "': " + why);
  }
  bool Eat(std::string_view op) {
    if (s_.substr(at_, op.size()) != op) return false;
    at_ += op.size();
    return true;
  }
  double Sum() {
    double v = Product();
    for (;;) {
      if (Eat("+"))
        v += Product();
      else if (Eat("-"))
        v -= Product();
      else
        return v;
    }
  }
  double Product() {
    double v = Power();
    for (;;) {
      if (s_.substr(at_, 2) == "**") return v;
      if (Eat("*"))
        v *= Power();
      else if (Eat("/"))
        v /= Power();
      else
        return v;
    }
  }
  double Power() {
    const double base = Unary();
    if (Eat("^") || Eat("**")) return std::pow(base, Power());
    return base;
  }
  double Unary() {
    if (Eat("-")) return -Unary();
    if (Eat("+")) return Unary();
    return Atom();
  }
  double Atom() {
    if (Eat("(")) {
      const double v = Sum();
      if (!Eat(")")) Fail("a '(' is not closed");
      return v;
    }
    if (at_ >= s_.size()) Fail("a value is missing");
    const char c = s_[at_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return Number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return Name();
    Fail("unexpected '" + std::string(1, c) + "'");
  }
  double Number() {
    const std::string rest(s_.substr(at_));
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(rest, &used);
    } catch (const std::exception&) {
      Fail("not a number");
    }
    at_ += used;
    return v;
  }
  double Name() {
    std::size_t end = at_;
    while (end < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[end])) || s_[end] == '_'))
      ++end;
    const std::string name(s_.substr(at_, end - at_));
    at_ = end;
    if (used_) used_->push_back(name);
    for (const auto& [n, v] : params_)
      if (n == name) return v;
    Fail("no param named '" + name + "' before this line");
  }

  std::string_view s_;
  const std::vector<std::pair<std::string, double>>& params_;
  std::vector<std::string>* used_;
  std::size_t at_ = 0;
};

// The modules of the format this program cannot play yet, and why (docs/mdl.md).
const char* Unsupported(const std::string& type) {
  static const std::unordered_map<std::string, const char*> kWhy = {
      {"nlContact", "the clipped non-linear contact has no engine link kind yet"},
      {"string", "macros are not expanded yet"},
      {"stiffString", "macros are not expanded yet"},
      {"chain", "macros are not expanded yet"},
      {"mesh", "macros are not expanded yet"},
      {"closedMesh", "macros are not expanded yet"},
      {"cornerMesh", "macros are not expanded yet"},
  };
  const auto it = kWhy.find(type);
  return it == kWhy.end() ? nullptr : it->second;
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
    return std::move(model_);
  }

 private:
  [[noreturn]] void Fail(int line, const std::string& module, const std::string& why) const {
    throw MdlError(path_ + ":" + std::to_string(line) + ": " + module + ": " + why);
  }

  void Line(std::string_view raw, int line) {
    if (raw.size() > kMaxMdlLineBytes)
      Fail(line, "line", "longer than " + std::to_string(kMaxMdlLineBytes) + " bytes");
    const std::size_t hash = raw.find('#');
    std::istringstream in(std::string(raw.substr(0, hash)));
    std::vector<std::string> w;
    for (std::string t; in >> t;) w.push_back(t);
    if (w.empty()) return;
    if (w[0].size() < 2 || w[0][0] != '@') Fail(line, w[0], "a module line starts with its @label");
    if (w.size() < 2) Fail(line, w[0], "a label needs a module type after it");
    const std::string label = w[0].substr(1);
    const std::string& type = w[1];
    if (labels_.count(label)) Fail(line, type, "the label @" + label + " is used twice");
    if (++modules_ > kMaxMdlModules)
      Fail(line, type, "more than " + std::to_string(kMaxMdlModules) + " modules");
    Module(label, type, std::vector<std::string>(w.begin() + 2, w.end()), line);
    labels_.emplace(label, line);
  }

  void Count(const std::vector<std::string>& a, std::size_t lo, std::size_t hi, int line,
             const std::string& type, const char* shape) const {
    if (a.size() < lo || a.size() > hi)
      Fail(line, type,
           "takes " + std::string(shape) + ", got " + std::to_string(a.size()) + " argument" +
               (a.size() == 1 ? "" : "s"));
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

  // A number or an expression of params defined above. `param`: set to the audioParam it
  // names when the argument is exactly one audioParam's name (else -1); an audioParam
  // anywhere else is refused.
  double Value(const std::string& text, int line, const std::string& type, int* param = nullptr) {
    if (param) *param = -1;
    for (std::size_t i = 0; i < model_.audioParams.size(); ++i) {
      if (model_.audioParams[i].label != text) continue;
      if (!param)
        Fail(line, type, "the audioParam '" + text + "' may only be a link's stiffness or damping");
      *param = static_cast<int>(i);
      return model_.audioParams[i].value;
    }
    std::vector<std::string> used;
    double v = 0;
    try {
      v = Expression(text, params_, &used).Value();
    } catch (const MdlError& e) {
      Fail(line, type, e.what());
    }
    for (const std::string& name : used)
      if (audioNames_.count(name))
        Fail(line, type, "the audioParam '" + name + "' may not be in an expression");
    return v;
  }

  int MassRef(const std::string& text, int line, const std::string& type) const {
    if (text.size() < 2 || text[0] != '@')
      Fail(line, type, "'" + text + "' is not a module reference (@label)");
    const auto it = massIndex_.find(text.substr(1));
    if (it == massIndex_.end()) {
      if (labels_.count(text.substr(1))) Fail(line, type, text + " is not a mass-type module");
      Fail(line, type, "no mass-type module " + text + " above this line");
    }
    return it->second;
  }

  void AddMass(MdlMass m) {
    massIndex_.emplace(m.label, static_cast<int>(model_.masses.size()));
    model_.masses.push_back(std::move(m));
  }

  void Module(const std::string& label, const std::string& type, const std::vector<std::string>& a,
              int line) {
    if (type == "param") {  // the rest of the line is its expression, blanks and all
      Count(a, 1, kMaxMdlLineBytes, line, type, "a value");
      std::string expression;
      for (const std::string& w : a) expression += w;
      params_.emplace_back(label, Value(expression, line, type));
    } else if (type == "audioParam") {
      Count(a, 1, 3, line, type, "a value, and optionally its min and max");
      if (a.size() == 2) Fail(line, type, "a min needs a max");
      MdlAudioParam p;
      p.label = label;
      p.value = Value(a[0], line, type);
      p.min = a.size() == 3 ? Value(a[1], line, type) : std::min(0.0, 2 * p.value);
      p.max = a.size() == 3 ? Value(a[2], line, type) : std::max(0.0, 2 * p.value);
      if (p.min == p.max) p.max = p.min + 1;
      p.line = line;
      model_.audioParams.push_back(p);
      params_.emplace_back(label, p.value);  // named in expressions only to be refused
      audioNames_.emplace(label, line);
    } else if (type == "mass" || type == "massG") {
      // MIMS may add 3 motion-data words (a display buffer and its place): read, not used.
      const bool g = type == "massG";
      CountWithMotion(a, g ? 4 : 3, line, type, g ? "M X0 X1 G" : "M X0 X1");
      MdlMass m;
      m.label = label;
      m.type = g ? MassType::kMassG : MassType::kMass;
      m.m = Value(a[0], line, type);
      m.x0 = Value(a[1], line, type);
      m.x1 = Value(a[2], line, type);
      if (g) m.gravity = Value(a[3], line, type);
      m.line = line;
      if (!(m.m > 0)) Fail(line, type, "M must be > 0, got " + a[0]);
      AddMass(std::move(m));
    } else if (type == "osc") {
      CountWithMotion(a, 5, line, type, "M K Z X0 X1");
      MdlMass m;
      m.label = label;
      m.type = MassType::kOsc;
      m.m = Value(a[0], line, type);
      m.k = Value(a[1], line, type);
      m.z = Value(a[2], line, type);
      m.x0 = Value(a[3], line, type);
      m.x1 = Value(a[4], line, type);
      m.line = line;
      if (!(m.m > 0)) Fail(line, type, "M must be > 0, got " + a[0]);
      AddMass(std::move(m));
    } else if (type == "ground" || type == "posInput") {
      if (type == "ground")
        Count(a, 1, 1, line, type, "X0 (1 argument)");
      else
        CountWithMotion(a, 1, line, type, "X0");
      MdlMass m;
      m.label = label;
      m.type = type == "ground" ? MassType::kGround : MassType::kPosInput;
      m.x0 = m.x1 = Value(a[0], line, type);
      m.line = line;
      AddMass(std::move(m));
    } else if (type == "spring" || type == "damper" || type == "springDamper" ||
               type == "contact" || type == "nlSpring" || type == "nlSpring2" ||
               type == "nlSpring3" || type == "nlPluck" || type == "nlBow") {
      LinkModule(label, type, a, line);
    } else if (type == "frcInput" || type == "posOutput" || type == "frcOutput") {
      Count(a, 1, 1, line, type, "@mass (1 argument)");
      MdlPort p{label, type == "frcOutput" ? OutputType::kForce : OutputType::kPosition,
                MassRef(a[0], line, type), line};
      if (type == "frcInput") {
        model_.forceInputs.push_back(p);
      } else {
        if (model_.outputs.size() >= static_cast<std::size_t>(kMaxMdlOutputs))
          Fail(line, type, "more than " + std::to_string(kMaxMdlOutputs) + " outputs");
        model_.outputs.push_back(p);
      }
    } else if (const char* why = Unsupported(type)) {
      Fail(line, type, why);
    } else {
      Fail(line, type, "not a module type of the .mdl format");
    }
  }

  void LinkModule(const std::string& label, const std::string& type,
                  const std::vector<std::string>& a, int line) {
    MdlLink l;
    l.label = label;
    l.line = line;
    if (type == "spring") {
      Count(a, 3, 4, line, type, "@m1 @m2 K [Z]");
      l.type = a.size() == 4 ? LinkType::kSpringDamper : LinkType::kSpring;
    } else if (type == "damper") {
      Count(a, 3, 3, line, type, "@m1 @m2 Z");
      l.type = LinkType::kDamper;
    } else if (type == "springDamper") {
      Count(a, 4, 4, line, type, "@m1 @m2 K Z");
      l.type = LinkType::kSpringDamper;
    } else if (type == "contact") {
      Count(a, 4, 5, line, type, "@m1 @m2 K Z [threshold]");
      l.type = LinkType::kContact;
    } else if (type == "nlPluck" || type == "nlBow") {
      Count(a, 4, 4, line, type, type == "nlPluck" ? "@m1 @m2 K scale" : "@m1 @m2 Z scale");
      l.type = type == "nlPluck" ? LinkType::kNlPluck : LinkType::kNlBow;
    } else {
      Count(a, 5, 5, line, type, "@m1 @m2 K Q Z");
      l.type = type == "nlSpring3" ? LinkType::kNlSpring3 : LinkType::kNlSpring2;
    }
    l.mass1 = MassRef(a[0], line, type);
    l.mass2 = MassRef(a[1], line, type);
    if (l.type == LinkType::kDamper) {
      l.z = Value(a[2], line, type, &l.zParam);
    } else if (l.type == LinkType::kNlBow) {
      l.z = Value(a[2], line, type, &l.zParam);
      l.q = Value(a[3], line, type);
      if (!(l.q > 0)) Fail(line, type, "the scale must be > 0, got " + a[3]);
    } else if (l.type == LinkType::kNlPluck) {
      l.k = Value(a[2], line, type, &l.kParam);
      l.q = Value(a[3], line, type);
      if (!(l.q > 0)) Fail(line, type, "the scale must be > 0, got " + a[3]);
    } else if (l.type == LinkType::kNlSpring2 || l.type == LinkType::kNlSpring3) {
      l.k = Value(a[2], line, type, &l.kParam);
      l.q = Value(a[3], line, type);
      l.z = Value(a[4], line, type, &l.zParam);
    } else {
      l.k = Value(a[2], line, type, &l.kParam);
      if (a.size() > 3) l.z = Value(a[3], line, type, &l.zParam);
      if (l.type == LinkType::kContact && a.size() > 4) l.threshold = Value(a[4], line, type);
    }
    model_.links.push_back(std::move(l));
  }

  std::string path_;
  MdlModel model_;
  std::vector<std::pair<std::string, double>> params_;
  std::unordered_map<std::string, int> massIndex_;
  std::unordered_map<std::string, int> labels_;
  std::unordered_map<std::string, int> audioNames_;
  std::size_t modules_ = 0;
};

}  // namespace

double EvaluateMdlExpression(std::string_view text,
                             const std::vector<std::pair<std::string, double>>& params) {
  return Expression(text, params).Value();
}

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
