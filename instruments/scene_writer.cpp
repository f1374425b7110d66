#include "instruments/scene_writer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/msd_message.h"

namespace msd {

namespace {

// Shortest text that reads back to the same double.
std::string Num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
// TOML floats need a point or an exponent.
std::string TomlNum(double v) {
  std::string s = Num(v);
  if (s.find_first_of(".eni") == std::string::npos) s += ".0";
  return s;
}
std::string Word(const std::string& name, const char* fallback) {
  if (name.empty()) return fallback;
  return name;
}
const char* KindName(LinkKind k) {
  switch (k) {
    case LinkKind::kPlain:
      return "plain";
    case LinkKind::kTangential:
      return "tangential";
    case LinkKind::kNormal:
      return "normal";
    case LinkKind::kSeries:
      return "series";
    case LinkKind::kTable:
      break;
  }
  return "table";
}
// The length a link gets at creation from the saved positions.
// Oriented links are always given L0: their saved vector is normalised again at load, which may
// move the length at creation by an ulp.
bool RestIsCreationLength(const Model<double>& m, int l) {
  return m.Kind(l) == LinkKind::kPlain && m.RestLength(l) == m.Length(l);
}
std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the scene's source");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

std::string MsdScriptText(const Model<double>& m, const std::string& scheduled) {
  std::ostringstream o;
  const int dims = m.Dims();
  o << "# msdsynth: saved by the editor (" << dims << "-D, " << m.MassCount() << " masses, "
    << m.LinkCount() << " links)\ndims " << dims << "\n";
  const Model<double> fresh(dims);
  static const char* kAxis = "XYZ";
  for (int a = 0; a < dims; ++a) {
    const std::string prefix = a < 3 ? std::string(1, kAxis[a]) : "N";
    const std::string dim = a < 3 ? "" : std::to_string(a + 1) + " ";
    if (m.WallMin(a) != fresh.WallMin(a)) o << prefix << "min " << dim << Num(m.WallMin(a)) << "\n";
    if (m.WallMax(a) != fresh.WallMax(a)) o << prefix << "max " << dim << Num(m.WallMax(a)) << "\n";
  }
  for (int i = 0; i < m.MassCount(); ++i) {
    o << "mass " << Word(m.MassName(i), "mass") << (m.IsMobile(i) ? " mobile " : " fixed ")
      << Num(m.Mass(i));
    for (int a = 0; a < dims; ++a) o << " " << Num(m.Position(i, a));
    o << "\n";
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    const LinkKind k = m.Kind(l);
    if (k == LinkKind::kTable)
      throw ScriptError("save: link " + std::to_string(l) +
                        ": a table link has no msd message; save the scene as .toml");
    o << (k == LinkKind::kPlain        ? "link "
          : k == LinkKind::kTangential ? "tLink "
                                       : "nLink ")
      << Word(m.LinkName(l), "link") << " " << m.LinkMass1(l) << " " << m.LinkMass2(l) << " "
      << Num(m.Stiffness(l)) << " " << Num(m.Damping(l));
    if (k != LinkKind::kPlain)
      for (int a = 0; a < dims; ++a) o << " " << Num(m.Direction(l)[a]);
    o << " " << Num(m.Power(l)) << " " << Num(m.MinLength(l)) << " " << Num(m.MaxLength(l)) << "\n";
    if (!RestIsCreationLength(m, l)) o << "setL " << l << " " << Num(m.RestLength(l)) << "\n";
    if (m.GroundDamping(l) != 0) o << "setD2 " << l << " " << Num(m.GroundDamping(l)) << "\n";
  }
  o << scheduled;
  return o.str();
}

std::string TomlSceneText(const std::string& source, const Model<double>& m) {
  // The source's lines but those of the model's tables.
  std::istringstream in(source);
  std::ostringstream o;
  std::string line, table;
  bool hasModel = false;
  while (std::getline(in, line)) {
    const std::string t = Trim(line);
    if (!t.empty() && t[0] == '[') {
      table = t.substr(0, t.find(']') + 1);
      if (t.rfind("[[", 0) == 0) table = t.substr(0, t.find("]]") + 2);
      hasModel |= table == "[model]";
    }
    if (table == "[[mass]]" || table == "[[link]]" || table == "[[generate]]" || table == "[walls]")
      continue;
    if (table == "[model]" && t.rfind("script", 0) == 0 && Trim(t.substr(6)).rfind('=', 0) == 0)
      continue;
    o << line << "\n";
  }
  const int dims = m.Dims();
  if (!hasModel) o << "\n[model]\ndims = " << dims << "\n";
  o << "\n# The model, saved by the editor: " << m.MassCount() << " masses, " << m.LinkCount()
    << " links.\n";
  const Model<double> fresh(dims);
  bool walls = false;
  for (int a = 0; a < dims; ++a)
    walls |= m.WallMin(a) != fresh.WallMin(a) || m.WallMax(a) != fresh.WallMax(a);
  if (walls) {
    o << "[walls]\nmin = [";
    for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.WallMin(a));
    o << "]\nmax = [";
    for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.WallMax(a));
    o << "]\n";
  }
  for (int i = 0; i < m.MassCount(); ++i) {
    o << "\n[[mass]]\n";
    if (!m.MassName(i).empty()) o << "name = \"" << m.MassName(i) << "\"\n";
    o << "mass = " << TomlNum(m.Mass(i)) << "\n";
    if (!m.IsMobile(i)) o << "mobile = false\n";
    o << "position = [";
    for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.Position(i, a));
    o << "]\n";
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    const LinkKind k = m.Kind(l);
    if (k == LinkKind::kTable)
      throw ScriptError("save: link " + std::to_string(l) +
                        ": a table link's table file is not known to the editor");
    o << "\n[[link]]\n";
    if (!m.LinkName(l).empty()) o << "name = \"" << m.LinkName(l) << "\"\n";
    o << "mass1 = " << m.LinkMass1(l) << "\nmass2 = " << m.LinkMass2(l) << "\n";
    if (k != LinkKind::kPlain) {
      o << "kind = \"" << KindName(k) << "\"\ndirection = [";
      for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.Direction(l)[a]);
      o << "]\n";
    }
    o << "stiffness = " << TomlNum(m.Stiffness(l)) << "\ndamping = " << TomlNum(m.Damping(l))
      << "\n";
    if (m.Power(l) != 1) o << "power = " << TomlNum(m.Power(l)) << "\n";
    if (m.MinLength(l) != 0) o << "min_length = " << TomlNum(m.MinLength(l)) << "\n";
    if (!std::isinf(m.MaxLength(l))) o << "max_length = " << TomlNum(m.MaxLength(l)) << "\n";
    if (!RestIsCreationLength(m, l)) o << "rest_length = " << TomlNum(m.RestLength(l)) << "\n";
    if (m.GroundDamping(l) != 0) o << "ground_damping = " << TomlNum(m.GroundDamping(l)) << "\n";
  }
  return o.str();
}

void SaveEditedScene(const SceneDef& def, const Model<double>& model, const std::string& path) {
  const auto ends = [](const std::string& s, const char* e) {
    const std::string x(e);
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
  };
  const bool fromToml = ends(def.file, ".toml"), fromMsd = ends(def.file, ".msd");
  std::string text;
  if (ends(path, ".msd")) {
    if (fromToml)
      throw std::runtime_error(path + ": a TOML scene saves as .toml (its voices would be lost)");
    std::string scheduled;
    if (fromMsd) {
      std::istringstream in(ReadFile(def.file));
      std::string line;
      while (std::getline(in, line))
        if (Trim(line).rfind("at ", 0) == 0) scheduled += line + "\n";
    }
    text = MsdScriptText(model, scheduled);
  } else if (ends(path, ".toml")) {
    text = TomlSceneText(fromToml ? ReadFile(def.file) : std::string(), model);
  } else {
    throw std::runtime_error(path + ": save as .msd or .toml");
  }
  // Whole or not at all: a temporary beside path, renamed onto it once written.
  std::string temp = path + ".XXXXXX";
  const int fd = mkstemp(temp.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  fchmod(fd, 0644);
  const bool wrote = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool closed = close(fd) == 0;
  if (!wrote || !closed || std::rename(temp.c_str(), path.c_str()) != 0) {
    unlink(temp.c_str());
    throw std::runtime_error(path + ": cannot write");
  }
}

}  // namespace msd
