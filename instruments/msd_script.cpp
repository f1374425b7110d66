#include "instruments/msd_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace msd {

namespace {

[[noreturn]] void Fail(const std::string& file, int line, const std::string& field,
                       const std::string& what) {
  throw ScriptError(file + ":" + std::to_string(line) + ": " + field + ": " + what);
}

// Number of arguments each message takes, beyond the verb; -1 where it depends on dims.
struct Shape {
  const char* verb;
  int minArgs;
  int maxArgs;
};

bool ParseDouble(const std::string& s, double& out) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last;
}

bool ParseInt(const std::string& s, long long& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

class Reader {
 public:
  Reader(const MsdMessage& m, const std::string& file) : m_(m), file_(file) {}
  const std::string& Verb() const { return m_.words[0]; }
  size_t Args() const { return m_.words.size() - 1; }
  const std::string& Word(size_t i) const { return m_.words[i + 1]; }
  [[noreturn]] void Error(const std::string& field, const std::string& what) const {
    Fail(file_, m_.line, field, what);
  }
  double Number(size_t i, const std::string& field) const {
    double v;
    if (!ParseDouble(Word(i), v)) Error(field, "'" + Word(i) + "' is not a number");
    if (!std::isfinite(v)) Error(field, "'" + Word(i) + "' is not finite");
    return v;
  }
  // Walls and Lmax may be infinite.
  double Limit(size_t i, const std::string& field) const {
    double v;
    if (!ParseDouble(Word(i), v) || std::isnan(v))
      Error(field, "'" + Word(i) + "' is not a number");
    return v;
  }
  int Dim(size_t i, int dims) const {
    long long d;
    if (!ParseInt(Word(i), d) || d < 1 || d > dims)
      Error("DIM", "'" + Word(i) + "' is not a dimension from 1 to " + std::to_string(dims));
    return static_cast<int>(d) - 1;
  }
  void Count(size_t lo, size_t hi, const std::string& form) const {
    if (Args() < lo || Args() > hi)
      Error(Verb(), "takes " + form + ", got " + std::to_string(Args()) + " argument" +
                        (Args() == 1 ? "" : "s"));
  }

 private:
  const MsdMessage& m_;
  const std::string& file_;
};

// The masses (links) a word names, into `out` (cleared): within its capacity, no allocation.
template <typename S>
const std::vector<int>& Masses(const Model<S>& model, const Reader& r, size_t i, const char* field,
                               std::vector<int>& out) {
  out.clear();
  long long id;
  if (ParseInt(r.Word(i), id)) {
    const int idx = id >= 0 && id <= INT32_MAX ? model.MassIndexOfId(static_cast<int>(id)) : -1;
    if (idx < 0) r.Error(field, "no mass has creation number " + r.Word(i));
    out.push_back(idx);
  } else {
    model.MassesNamed(r.Word(i), out);
    if (out.empty()) r.Error(field, "no mass is named '" + r.Word(i) + "'");
  }
  return out;
}

template <typename S>
const std::vector<int>& Links(const Model<S>& model, const Reader& r, size_t i,
                              std::vector<int>& out) {
  out.clear();
  long long id;
  if (ParseInt(r.Word(i), id)) {
    const int idx = id >= 0 && id <= INT32_MAX ? model.LinkIndexOfId(static_cast<int>(id)) : -1;
    if (idx < 0) r.Error("l", "no link has creation number " + r.Word(i));
    out.push_back(idx);
  } else {
    model.LinksNamed(r.Word(i), out);
    if (out.empty()) r.Error("l", "no link is named '" + r.Word(i) + "'");
  }
  return out;
}

// "X", "Y", "Z" to an axis; checks it exists in this space.
int Axis(const Reader& r, char letter, int dims) {
  const int axis = letter - 'X';
  if (axis >= dims)
    r.Error(r.Verb(),
            "axis " + std::string(1, letter) + " does not exist in " + std::to_string(dims) + "-D");
  return axis;
}

template <typename S>
void AddLinks(Model<S>& model, const Reader& r, LinkKind kind) {
  const int dims = model.Dims();
  const bool oriented = kind != LinkKind::kPlain;
  const size_t base = 5 + (oriented ? dims : 0);  // NAME m1 m2 K D [v1..vN]
  const std::string form =
      std::string("NAME m1 m2 K D") + (oriented ? " v1..vN" : "") + " [Pow Lmin Lmax]";
  if (r.Args() != base && r.Args() != base + 3) r.Count(base, base, form + " (3 optional)");
  LinkDef def;
  def.name = r.Word(0);
  def.kind = kind;
  def.stiffness = r.Number(3, "K");
  def.damping = r.Number(4, "D");
  if (oriented) {
    double norm = 0;
    for (int a = 0; a < dims; ++a) {
      def.direction.push_back(r.Number(5 + a, "v" + std::to_string(a + 1)));
      norm += def.direction.back() * def.direction.back();
    }
    if (!(norm > 0)) r.Error("v1", "the link's vector is zero");
  }
  if (r.Args() == base + 3) {
    def.power = r.Number(base, "Pow");
    def.minLength = r.Number(base + 1, "Lmin");
    def.maxLength = r.Limit(base + 2, "Lmax");
  }
  std::vector<int> first, second;
  Masses(model, r, 1, "m1", first);
  Masses(model, r, 2, "m2", second);
  // A name stands for every mass that carries it: link every pair, as msd does.
  for (int a : first)
    for (int b : second) {
      if (a == b) continue;
      def.mass1 = model.MassId(a);
      def.mass2 = model.MassId(b);
      model.AddLink(def);
    }
}

}  // namespace

MsdScript ParseMsdScript(const std::string& text, const std::string& file) {
  static const Shape kShapes[] = {
      {"dims", 1, 1},      {"mass", -1, -1},     {"link", 5, 8},       {"tLink", -1, -1},
      {"nLink", -1, -1},   {"deleteMass", 1, 1}, {"deleteLink", 1, 1}, {"forceX", 2, 2},
      {"forceY", 2, 2},    {"forceZ", 2, 2},     {"forceN", 3, 3},     {"posX", 2, 2},
      {"posY", 2, 2},      {"posZ", 2, 2},       {"posN", 3, 3},       {"Xmin", 1, 1},
      {"Xmax", 1, 1},      {"Ymin", 1, 1},       {"Ymax", 1, 1},       {"Zmin", 1, 1},
      {"Zmax", 1, 1},      {"Nmin", 2, 2},       {"Nmax", 2, 2},       {"setK", 2, 2},
      {"setD", 2, 2},      {"setD2", 2, 2},      {"setL", 2, 2},       {"setLMin", 2, 2},
      {"setLMax", 2, 2},   {"setPow", 2, 2},     {"setM", 2, 2},       {"setFixed", 1, 1},
      {"setMobile", 1, 1}, {"speedX", 2, 2},     {"speedY", 2, 2},     {"speedZ", 2, 2},
      {"speedN", 3, 3},    {"grabMass", -1, -1},
  };
  MsdScript script;
  script.file = file;
  std::istringstream in(text);
  std::string lineText;
  for (int line = 1; std::getline(in, lineText); ++line) {
    lineText = lineText.substr(0, lineText.find('#'));
    std::istringstream messages(lineText);
    std::string one;
    while (std::getline(messages, one, ';')) {
      MsdMessage m;
      m.line = line;
      std::istringstream ws(one);
      for (std::string w; ws >> w;) m.words.push_back(w);
      if (m.words.empty()) continue;
      if (m.words[0] == "at") {
        long long tick;
        if (m.words.size() < 3) Fail(file, line, "at", "takes TICK MESSAGE");
        if (!ParseInt(m.words[1], tick) || tick < 0)
          Fail(file, line, "TICK", "'" + m.words[1] + "' is not a tick number >= 0");
        m.atTick = tick;
        m.words.erase(m.words.begin(), m.words.begin() + 2);
      }
      const std::string& verb = m.words[0];
      const Shape* shape = nullptr;
      for (const Shape& s : kShapes)
        if (verb == s.verb) shape = &s;
      if (!shape) Fail(file, line, verb, "unknown message");
      const int args = static_cast<int>(m.words.size()) - 1;
      if (shape->minArgs >= 0 && (args < shape->minArgs || args > shape->maxArgs))
        Fail(file, line, verb,
             "takes " + std::to_string(shape->minArgs) +
                 (shape->maxArgs != shape->minArgs ? " to " + std::to_string(shape->maxArgs)
                                                   : std::string()) +
                 " arguments, got " + std::to_string(args));
      const bool first = script.dims == 0;
      if (first != (verb == "dims"))
        Fail(file, line, verb,
             first ? "the first message must be 'dims N'" : "'dims' may only be the first message");
      if (verb == "dims") {
        long long d;
        if (m.atTick >= 0) Fail(file, line, "dims", "cannot be scheduled with 'at'");
        if (!ParseInt(m.words[1], d) || d < 1 || d > kMaxDims)
          Fail(file, line, "N",
               "'" + m.words[1] + "' is not a dimension count from 1 to " +
                   std::to_string(kMaxDims));
        script.dims = static_cast<int>(d);
        continue;
      }
      (m.atTick < 0 ? script.atLoad : script.scheduled).push_back(std::move(m));
    }
  }
  if (script.dims == 0) Fail(file, 1, "dims", "the script is empty: it must start 'dims N'");
  std::stable_sort(script.scheduled.begin(), script.scheduled.end(),
                   [](const MsdMessage& a, const MsdMessage& b) { return a.atTick < b.atTick; });
  // Dry run: every message, in the order it will run, on a scratch model.
  Model<double> scratch(script.dims);
  for (const auto& m : script.atLoad) ApplyMsdMessage(scratch, m, file);
  for (const auto& m : script.scheduled) ApplyMsdMessage(scratch, m, file);
  return script;
}

MsdScript LoadMsdScript(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(path + ":0: file: cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScriptError(path + ":0: file: cannot read");
  return ParseMsdScript(text.str(), path);
}

template <typename S>
void ApplyMsdMessage(Model<S>& model, const MsdMessage& message, const std::string& file) {
  std::vector<int> scratch;
  ApplyMsdMessage(model, message, file, scratch);
}

template <typename S>
void ApplyMsdMessage(Model<S>& model, const MsdMessage& message, const std::string& file,
                     std::vector<int>& scratch) {
  const Reader r(message, file);
  const std::string& v = r.Verb();
  const int dims = model.Dims();
  if (v == "mass") {
    r.Count(3 + dims, 3 + dims, "NAME mobile|fixed M x1..x" + std::to_string(dims));
    MassDef def;
    def.name = r.Word(0);
    const std::string& kind = r.Word(1);
    if (kind == "mobile" || kind == "1")
      def.mobile = true;
    else if (kind == "fixed" || kind == "0")
      def.mobile = false;
    else
      r.Error("mobile", "'" + kind + "' is not mobile, fixed, 1 or 0");
    def.mass = r.Number(2, "M");
    if (!(def.mass > 0)) r.Error("M", "mass must be > 0, got " + r.Word(2));
    for (int a = 0; a < dims; ++a)
      def.position.push_back(r.Number(3 + a, "x" + std::to_string(a + 1)));
    model.AddMass(def);
  } else if (v == "link") {
    AddLinks(model, r, LinkKind::kPlain);
  } else if (v == "tLink") {
    AddLinks(model, r, LinkKind::kTangential);
  } else if (v == "nLink") {
    AddLinks(model, r, LinkKind::kNormal);
  } else if (v == "deleteMass") {
    const auto& masses = Masses(model, r, 0, "m", scratch);
    for (auto it = masses.rbegin(); it != masses.rend(); ++it) model.DeleteMass(*it);
  } else if (v == "deleteLink") {
    const auto& links = Links(model, r, 0, scratch);
    for (auto it = links.rbegin(); it != links.rend(); ++it) model.DeleteLink(*it);
  } else if (v.rfind("force", 0) == 0 || v.rfind("pos", 0) == 0 || v.rfind("speed", 0) == 0) {
    const bool n = v.back() == 'N';
    const int axis = n ? r.Dim(0, dims) : Axis(r, v.back(), dims);
    const size_t at = n ? 1 : 0;
    const S value = static_cast<S>(r.Number(at + 1, v[0] == 'f' ? "f" : v[0] == 'p' ? "x" : "v"));
    for (int m : Masses(model, r, at, "m", scratch)) {
      if (v[0] == 'f')
        model.AddForce(m, axis, value);
      else if (v[0] == 'p')
        model.SetPosition(m, axis, value);
      else
        model.SetSpeed(m, axis, value);
    }
  } else if (v.size() == 4 && (v.ends_with("min") || v.ends_with("max"))) {
    const bool n = v[0] == 'N';
    const int axis = n ? r.Dim(0, dims) : Axis(r, v[0], dims);
    const S value = static_cast<S>(r.Limit(n ? 1 : 0, "v"));
    if (v.ends_with("min"))
      model.SetWallMin(axis, value);
    else
      model.SetWallMax(axis, value);
  } else if (v == "setM") {
    const double m = r.Number(1, "v");
    if (!(m > 0)) r.Error("v", "mass must be > 0, got " + r.Word(1));
    for (int i : Masses(model, r, 0, "m", scratch)) model.SetMass(i, static_cast<S>(m));
  } else if (v == "setFixed" || v == "setMobile") {
    for (int i : Masses(model, r, 0, "m", scratch)) model.SetMobile(i, v == "setMobile");
  } else if (v.rfind("set", 0) == 0) {
    const double value = v == "setLMax" ? r.Limit(1, "v") : r.Number(1, "v");
    for (int l : Links(model, r, 0, scratch)) {
      const S x = static_cast<S>(value);
      if (v == "setK")
        model.SetStiffness(l, x);
      else if (v == "setD")
        model.SetDamping(l, x);
      else if (v == "setD2")
        model.SetGroundDamping(l, x);
      else if (v == "setL")
        model.SetRestLength(l, x);
      else if (v == "setLMin")
        model.SetMinLength(l, x);
      else if (v == "setPow")
        model.SetPower(l, x);
      else
        model.SetMaxLength(l, x);
    }
  } else if (v == "grabMass") {
    // grabMass x1..xN 1|0: take the nearest mobile mass to the point, move it, let go.
    if (r.Args() != static_cast<size_t>(dims) + 1)  // the form is built only to report it
      r.Count(dims + 1, dims + 1, "x1..x" + std::to_string(dims) + " grab(1|0)");
    S coords[kMaxDims];
    for (int a = 0; a < dims; ++a)
      coords[a] = static_cast<S>(r.Number(a, "x" + std::to_string(a + 1)));
    const std::span<const S> point(coords, static_cast<size_t>(dims));
    const std::string& grab = r.Word(dims);
    if (grab != "0" && grab != "1") r.Error("grab", "'" + grab + "' is not 1 or 0");
    if (grab == "1") {
      if (model.Grabbed() < 0)
        model.Grab(point);
      else
        model.MoveGrab(point);
    } else {
      model.Release();
    }
  } else {
    r.Error(v, "unknown message");
  }
}

template <typename S>
Model<S> BuildModel(const MsdScript& script, IntegratorKind integrator, int substeps) {
  Model<S> model(script.dims, integrator, substeps);
  for (const auto& m : script.atLoad) ApplyMsdMessage(model, m, script.file);
  return model;
}

template void ApplyMsdMessage(Model<float>&, const MsdMessage&, const std::string&);
template void ApplyMsdMessage(Model<double>&, const MsdMessage&, const std::string&);
template void ApplyMsdMessage(Model<float>&, const MsdMessage&, const std::string&,
                              std::vector<int>&);
template void ApplyMsdMessage(Model<double>&, const MsdMessage&, const std::string&,
                              std::vector<int>&);

bool MsdMessageAllocates(const MsdMessage& message) {
  const std::string& v = message.words[0];
  return v == "mass" || v == "link" || v == "tLink" || v == "nLink";
}
template Model<float> BuildModel(const MsdScript&, IntegratorKind, int);
template Model<double> BuildModel(const MsdScript&, IntegratorKind, int);

}  // namespace msd
