#include "instruments/scene_writer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/msd_message.h"
#include "engine/msd_message_text.h"
#include "instruments/saved_numbers.h"
#include "instruments/scene_model.h"

namespace msd {

namespace {

// Shortest text that reads back to the same double.
std::string Num(double v) {
  return MsdNumber(v);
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
// Tangential and normal links carry a vector; plain, series and table links do not.
bool Oriented(LinkKind k) {
  return k == LinkKind::kTangential || k == LinkKind::kNormal;
}
// The length a link gets at creation from the saved positions (plain and series links: the
// Euclidean length). Oriented links are always given L0: their saved vector is normalised again
// at load, which may move the length at creation by an ulp.
bool RestIsCreationLength(const Model<double>& m, int l) {
  return !Oriented(m.Kind(l)) && m.RestLength(l) == m.Length(l);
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

// A table link's file, named from where the scene is saved.
std::string TableFile(const Model<double>& m, int l, const std::string& directory) {
  const ForceTable* t = m.Table(l);
  if (!t || t->Source().empty())
    throw ScriptError("save: link " + std::to_string(l) + ": its force table has no file");
  return PathFrom(directory, t->Source());
}

std::string MsdScriptText(const Model<double>& m, const std::string& scheduled,
                          const std::string& directory) {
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
    o << LinkVerb(k) << " " << Word(m.LinkName(l), "link") << " " << m.LinkMass1(l) << " "
      << m.LinkMass2(l) << " " << Num(m.Stiffness(l)) << " " << Num(m.Damping(l));
    if (Oriented(k))
      for (int a = 0; a < dims; ++a) o << " " << Num(m.Direction(l)[a]);
    if (k == LinkKind::kTable) o << " " << TableFile(m, l, directory);
    o << " " << Num(m.Power(l)) << " " << Num(m.MinLength(l)) << " " << Num(m.MaxLength(l)) << "\n";
    if (!RestIsCreationLength(m, l)) o << "setL " << l << " " << Num(m.RestLength(l)) << "\n";
    if (m.GroundDamping(l) != 0) o << "setD2 " << l << " " << Num(m.GroundDamping(l)) << "\n";
  }
  o << scheduled;
  return o.str();
}

std::string TomlSceneText(const std::string& source, const Model<double>& m,
                          const std::string& directory, const std::string& script) {
  // With a script, the model is the script's (ModelScriptFor): no model tables here.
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
    if (t.rfind("[model]", 0) == 0 && !script.empty()) o << "script = \"" << script << "\"\n";
  }
  const int dims = m.Dims();
  if (!hasModel) {
    o << "\n[model]\ndims = " << dims << "\n";
    if (!script.empty()) o << "script = \"" << script << "\"\n";
  }
  if (!script.empty()) {
    o << "\n# The model, saved by the editor in " << script << ": " << m.MassCount() << " masses, "
      << m.LinkCount() << " links.\n";
    return o.str();
  }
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
    o << "\n[[link]]\n";
    if (!m.LinkName(l).empty()) o << "name = \"" << m.LinkName(l) << "\"\n";
    o << "mass1 = " << m.LinkMass1(l) << "\nmass2 = " << m.LinkMass2(l) << "\n";
    if (k != LinkKind::kPlain) o << "kind = \"" << KindName(k) << "\"\n";
    if (Oriented(k)) {
      o << "direction = [";
      for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.Direction(l)[a]);
      o << "]\n";
    }
    if (k == LinkKind::kTable) o << "table = \"" << TableFile(m, l, directory) << "\"\n";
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

namespace {

// Whole or not at all: a temporary beside path, renamed onto it once written.
void WriteWhole(const std::string& path, const std::string& text) {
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

}  // namespace

std::string ModelScriptFor(const std::string& tomlPath) {
  const std::string stem = tomlPath.substr(0, tomlPath.size() - 5);  // less ".toml"
  return stem + ".model.msd";
}

void SaveEditedScene(const SceneDef& def, const Model<double>& model, const std::string& path) {
  const auto ends = [](const std::string& s, const char* e) {
    const std::string x(e);
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
  };
  const bool fromToml = ends(def.file, ".toml");
  const std::string directory = std::filesystem::path(path).parent_path().string();
  // The numbers the scene's model had given at load: its references are in them.
  const Model<double> atLoad = BuildSceneModel<double>(def, def.integrator, def.substeps);
  const SavedNumbers numbers(model, atLoad.NextMassId(), atLoad.NextLinkId());
  const bool scheduled = def.script && !def.script->scheduled.empty();
  std::string text, schedule, schedulePath;
  if (ends(path, ".msd")) {
    if (fromToml)
      throw std::runtime_error(path + ": a TOML scene saves as .toml (its voices would be lost)");
    text = MsdScriptText(model, scheduled ? numbers.ScheduledLines(*def.script, directory) : "",
                         directory);
  } else if (ends(path, ".toml")) {
    std::string source;
    if (fromToml) source = numbers.TomlReferences(ReadFile(def.file), def.file);
    // An included script's scheduled lines stay in a script, which the saved scene includes:
    // the whole model goes there with them (a script is checked alone, so the masses its lines
    // name must be its own), and the scene keeps no model tables.
    if (scheduled) {
      schedulePath = ModelScriptFor(path);
      schedule = MsdScriptText(model, numbers.ScheduledLines(*def.script, directory), directory);
    }
    text = TomlSceneText(
        source, model, directory,
        schedulePath.empty() ? "" : std::filesystem::path(schedulePath).filename().string());
  } else {
    throw std::runtime_error(path + ": save as .msd or .toml");
  }
  if (!schedulePath.empty()) WriteWhole(schedulePath, schedule);
  WriteWhole(path, text);
}

}  // namespace msd
