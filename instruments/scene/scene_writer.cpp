#include "instruments/scene/scene_writer.h"

#include <sys/stat.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "engine/msd_message.h"
#include "engine/msd_message_text.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/saved_layout.h"
#include "instruments/scene/saved_numbers.h"
#include "instruments/scene/scene_model.h"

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
    case LinkKind::kSigned:
      return "signed";
    case LinkKind::kSignedQuadratic:
      return "quadratic";
    case LinkKind::kSignedCubic:
      return "cubic";
    case LinkKind::kSignedPluck:
      return "pluck";
    case LinkKind::kSignedBow:
      return "bow";
    case LinkKind::kSignedConstant:
      return "constant";
    case LinkKind::kSignedClipped:
      return "clipped";
    case LinkKind::kSignedBowSmooth:
      return "smooth_bow";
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

namespace {

std::string ScriptText(const Model<double>& m, const SavedLayout& saved,
                       const std::string& scheduled, const std::string& directory) {
  if (m.ProxyCount() > 0)
    throw ScriptError(
        "save: the model has points between a macro's masses (.mdl proxies), "
        "which an msd script cannot hold");
  std::ostringstream o;
  const int dims = m.Dims();
  o << "# msdsynth: saved by the editor (" << dims << "-D, " << saved.masses.size() << " masses, "
    << saved.links.size() << " links)\ndims " << dims << "\n";
  const Model<double> fresh(dims);
  static const char* kAxis = "XYZ";
  for (int a = 0; a < dims; ++a) {
    const std::string prefix = a < 3 ? std::string(1, kAxis[a]) : "N";
    const std::string dim = a < 3 ? "" : std::to_string(a + 1) + " ";
    if (m.WallMin(a) != fresh.WallMin(a)) o << prefix << "min " << dim << Num(m.WallMin(a)) << "\n";
    if (m.WallMax(a) != fresh.WallMax(a)) o << prefix << "max " << dim << Num(m.WallMax(a)) << "\n";
  }
  for (int i : saved.masses) {
    o << "mass " << Word(m.MassName(i), "mass") << (m.IsMobile(i) ? " mobile " : " fixed ")
      << Num(m.Mass(i));
    for (int a = 0; a < dims; ++a) o << " " << Num(m.Position(i, a));
    o << "\n";
  }
  for (int l : saved.links) {
    const LinkKind k = m.Kind(l);
    if (IsSignedKind(k))  // no msd verb makes one (docs/mdl.md): .toml keeps it
      throw ScriptError("save: link " + std::to_string(l) +
                        ": a signed (.mdl) link cannot be saved in an msd script; save as .toml");
    o << LinkVerb(k) << " " << Word(m.LinkName(l), "link") << " "
      << saved.massNumber[static_cast<size_t>(m.LinkMass1(l))] << " "
      << saved.massNumber[static_cast<size_t>(m.LinkMass2(l))] << " " << Num(m.Stiffness(l)) << " "
      << Num(m.Damping(l));
    if (Oriented(k))
      for (int a = 0; a < dims; ++a) o << " " << Num(m.Direction(l)[a]);
    if (k == LinkKind::kTable) o << " " << TableFile(m, l, directory);
    o << " " << Num(m.Power(l)) << " " << Num(m.MinLength(l)) << " " << Num(m.MaxLength(l)) << "\n";
    const int number = saved.linkNumber[static_cast<size_t>(l)];
    if (!RestIsCreationLength(m, l)) o << "setL " << number << " " << Num(m.RestLength(l)) << "\n";
    if (m.GroundDamping(l) != 0) o << "setD2 " << number << " " << Num(m.GroundDamping(l)) << "\n";
  }
  o << scheduled;
  return o.str();
}

// The lines of `source` that open a table ([name] or [[name]]), as toml++ reads them: a line
// of a multi-line array that starts with '[' is not one. Empty when it does not parse.
std::set<int> HeaderLines(const std::string& source) {
  std::set<int> lines;
  toml::table root;
  try {
    root = toml::parse(source);
  } catch (const toml::parse_error&) {
    return lines;
  }
  const auto visit = [&](const auto& self, const toml::table& t) -> void {
    for (const auto& [k, v] : t) {
      if (const toml::table* sub = v.as_table(); sub && !sub->is_inline()) {
        lines.insert(static_cast<int>(sub->source().begin.line));
        self(self, *sub);
      }
      if (const toml::array* a = v.as_array(); a && a->is_array_of_tables())
        for (const toml::node& e : *a)
          if (const toml::table* et = e.as_table(); et && !et->is_inline()) {
            lines.insert(static_cast<int>(et->source().begin.line));
            self(self, *et);
          }
    }
  };
  visit(visit, root);
  return lines;
}

constexpr const char* kSavedNote = "# The model, saved by the editor";

// The source's lines but those of the model's tables; a flock's [[generate]] table stays, to
// make its birds again as a flock (instruments/scene/saved_layout.h). With a script, the model
// is the script's (ModelScriptFor): [model] names it. Blank lines at the end stay one, so that
// saving again gives the same text. `hasModel`: whether the source had a [model] table.
std::string KeptSourceText(const std::string& source, const SavedLayout& saved,
                           const std::string& script, bool& hasModel) {
  const std::set<int> headers = HeaderLines(source);
  std::istringstream in(source);
  std::ostringstream o;
  std::string line, table, base;
  bool keep = false;
  hasModel = false;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = Trim(line);
    if (headers.count(number) && !t.empty() && t[0] == '[') {
      const bool array = t.rfind("[[", 0) == 0;
      const std::string name =
          Trim(t.substr(array ? 2 : 1, t.find(']') - (array ? 2 : 1)));  // less the brackets
      // [generate.link] after [[generate]]: a part of it.
      if (base.empty() || name.rfind(base + ".", 0) != 0) {
        table = array ? "[[" + name + "]]" : "[" + name + "]";
        base = name;
        keep = table == "[[generate]]" && number == saved.flockLine;
      }
      hasModel |= table == "[model]";
    }
    const bool modelTable =
        table == "[[mass]]" || table == "[[link]]" || table == "[[generate]]" || table == "[walls]";
    if (modelTable && !keep) continue;
    if (table == "[model]" && t.rfind("script", 0) == 0 && Trim(t.substr(6)).rfind('=', 0) == 0)
      continue;
    if (t.rfind(kSavedNote, 0) == 0) continue;  // an earlier save's, written again below
    o << line << "\n";
    if (t.rfind("[model]", 0) == 0 && !script.empty()) o << "script = \"" << script << "\"\n";
  }
  std::string kept = o.str();
  while (kept.size() >= 2 && kept.compare(kept.size() - 2, 2, "\n\n") == 0) kept.pop_back();
  return kept;
}

// [walls], when they are not the default ones.
void WriteWalls(std::ostream& o, const Model<double>& m) {
  const int dims = m.Dims();
  const Model<double> fresh(dims);
  bool walls = false;
  for (int a = 0; a < dims; ++a)
    walls |= m.WallMin(a) != fresh.WallMin(a) || m.WallMax(a) != fresh.WallMax(a);
  if (!walls) return;
  o << "[walls]\nmin = [";
  for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.WallMin(a));
  o << "]\nmax = [";
  for (int a = 0; a < dims; ++a) o << (a ? ", " : "") << TomlNum(m.WallMax(a));
  o << "]\n";
}

void WriteMass(std::ostream& o, const Model<double>& m, int i) {
  o << "\n[[mass]]\n";
  if (!m.MassName(i).empty()) o << "name = \"" << m.MassName(i) << "\"\n";
  o << "mass = " << TomlNum(m.Mass(i)) << "\n";
  if (!m.IsMobile(i)) o << "mobile = false\n";
  o << "position = [";
  for (int a = 0; a < m.Dims(); ++a) o << (a ? ", " : "") << TomlNum(m.Position(i, a));
  o << "]\n";
}

void WriteLink(std::ostream& o, const Model<double>& m, int l, const SavedLayout& saved,
               const std::string& directory) {
  const LinkKind k = m.Kind(l);
  o << "\n[[link]]\n";
  if (!m.LinkName(l).empty()) o << "name = \"" << m.LinkName(l) << "\"\n";
  o << "mass1 = " << saved.massNumber[static_cast<size_t>(m.LinkMass1(l))]
    << "\nmass2 = " << saved.massNumber[static_cast<size_t>(m.LinkMass2(l))] << "\n";
  if (k != LinkKind::kPlain) o << "kind = \"" << KindName(k) << "\"\n";
  if (Oriented(k)) {
    o << "direction = [";
    for (int a = 0; a < m.Dims(); ++a) o << (a ? ", " : "") << TomlNum(m.Direction(l)[a]);
    o << "]\n";
  }
  if (k == LinkKind::kTable) o << "table = \"" << TableFile(m, l, directory) << "\"\n";
  o << "stiffness = " << TomlNum(m.Stiffness(l)) << "\ndamping = " << TomlNum(m.Damping(l)) << "\n";
  if (m.Power(l) != 1) o << "power = " << TomlNum(m.Power(l)) << "\n";
  if (m.MinLength(l) != 0) o << "min_length = " << TomlNum(m.MinLength(l)) << "\n";
  if (!std::isinf(m.MaxLength(l))) o << "max_length = " << TomlNum(m.MaxLength(l)) << "\n";
  if (!RestIsCreationLength(m, l)) o << "rest_length = " << TomlNum(m.RestLength(l)) << "\n";
  if (m.GroundDamping(l) != 0) o << "ground_damping = " << TomlNum(m.GroundDamping(l)) << "\n";
}

std::string TomlText(const std::string& source, const Model<double>& m, const SavedLayout& saved,
                     const std::string& directory, const std::string& script) {
  if (m.ProxyCount() > 0)
    throw ScriptError("save: the model has " + std::to_string(m.ProxyCount()) +
                      " points between a macro's masses (.mdl proxies), which a .toml cannot "
                      "hold; keep the .mdl");
  bool hasModel = false;
  std::ostringstream o;
  o << KeptSourceText(source, saved, script, hasModel);
  const int dims = m.Dims();
  if (!hasModel) {
    o << "\n[model]\ndims = " << dims << "\n";
    if (!script.empty()) o << "script = \"" << script << "\"\n";
  }
  const std::string made = saved.masses.size() == static_cast<size_t>(m.MassCount()) &&
                                   saved.links.size() == static_cast<size_t>(m.LinkCount())
                               ? ""
                               : " (the bindings' hammers and birds are made by their own tables)";
  if (!script.empty()) {
    o << "\n"
      << kSavedNote << " in " << script << ": " << saved.masses.size() << " masses, "
      << saved.links.size() << " links" << made << ".\n";
    return o.str();
  }
  o << "\n"
    << kSavedNote << ": " << saved.masses.size() << " masses, " << saved.links.size() << " links"
    << made << ".\n";
  WriteWalls(o, m);
  for (int i : saved.masses) WriteMass(o, m, i);
  for (int l : saved.links) WriteLink(o, m, l, saved, directory);
  return o.str();
}

}  // namespace

std::string MsdScriptText(const Model<double>& m, const std::string& scheduled,
                          const std::string& directory) {
  return ScriptText(m, SavedLayout::AllOf(m), scheduled, directory);
}

std::string TomlSceneText(const std::string& source, const Model<double>& m,
                          const std::string& directory, const std::string& script) {
  return TomlText(source, m, SavedLayout::AllOf(m), directory, script);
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

namespace {

// The file names a TOML scene gives relative to itself (a voice's `source`, [render] `midi`)
// named again from `directory`, where it is saved, so that the saved scene reads the same
// files wherever it is (`def` holds them as the program opens them). Each string value is
// replaced in place; the rest of the text is kept.
std::string FilesFrom(const std::string& text, const SceneDef& def, const std::string& directory) {
  toml::table root;
  try {
    root = toml::parse(text, def.file);
  } catch (const toml::parse_error& e) {
    throw ScriptError(def.file + ": cannot read the scene again: " + std::string(e.description()));
  }
  struct Edit {
    toml::source_position at;
    std::string value;
  };
  std::vector<Edit> edits;
  const auto want = [&](const toml::node* n, const std::string& path) {
    if (n && n->is_string() && !path.empty())
      edits.push_back({n->source().begin, PathFrom(directory, path)});
  };
  if (const toml::array* voices = root["voice"].as_array())
    for (size_t i = 0; i < voices->size() && i < def.voices.size(); ++i)
      if (const toml::table* v = voices->get(i)->as_table())
        want(v->get("source"), def.voices[i].source);
  if (const toml::table* render = root["render"].as_table())
    want(render->get("midi"), def.demoMidi);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.at.line != b.at.line ? a.at.line > b.at.line : a.at.column > b.at.column;
  });
  for (const Edit& e : edits) {
    std::string& l = lines[static_cast<size_t>(e.at.line - 1)];
    const size_t begin = static_cast<size_t>(e.at.column - 1);
    if (begin >= l.size() || (l[begin] != '"' && l[begin] != '\'') ||
        l.compare(begin, 3, std::string(3, l[begin])) == 0)
      continue;  // a multi-line string: left as written
    const char quote = l[begin];
    size_t end = begin + 1;
    while (end < l.size() && l[end] != quote) end += quote == '"' && l[end] == '\\' ? 2 : 1;
    if (end >= l.size()) continue;
    std::string quoted = "\"";
    for (char c : e.value) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    l.replace(begin, end + 1 - begin, quoted + "\"");
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace

std::string ModelScriptFor(const std::string& tomlPath) {
  const std::string stem = tomlPath.substr(0, tomlPath.size() - 5);  // less ".toml"
  return stem + ".model.msd";
}

std::vector<std::string> SceneInputFiles(const SceneDef& def) {
  std::vector<std::string> files{def.file};
  if (def.script) {
    files.push_back(def.script->file);
    for (const auto* lines : {&def.script->atLoad, &def.script->scheduled})
      for (const MsdLine& m : *lines) files.push_back(m.message.table);  // tabLink
  }
  for (const LinkDef& l : def.links)
    if (l.table) files.push_back(l.table->Source());
  files.insert(files.end(), def.meshFiles.begin(), def.meshFiles.end());
  for (const VoiceDef& v : def.voices) files.push_back(v.source);
  files.push_back(def.demoMidi);
  std::erase_if(files, [](const std::string& f) { return f.empty(); });
  return files;
}

bool SameFile(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::equivalent(a, b, ec) && !ec) return true;
  return fs::absolute(a, ec).lexically_normal() == fs::absolute(b, ec).lexically_normal();
}

namespace {

// Before anything is written (H11): an existing `path` is a regular file, and not one the
// scene reads; its own file or script only with saveOver.
void CheckSaveTarget(const SceneDef& def, const std::string& path, bool saveOver) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": is " +
                             (S_ISDIR(st.st_mode)    ? "a directory"
                              : S_ISFIFO(st.st_mode) ? "a FIFO"
                                                     : "a device") +
                             ", not a regular file: the editor saves to a regular file");
  const bool own = SameFile(path, def.file) || (def.script && SameFile(path, def.script->file));
  if (own && !saveOver)
    throw std::runtime_error(path +
                             ": is the scene's own file; save elsewhere, or give "
                             "--save-over to replace it");
  if (own) return;
  for (const std::string& input : SceneInputFiles(def))
    if (SameFile(path, input))
      throw std::runtime_error(path + ": is a file the scene reads (" + input +
                               "); save elsewhere");
}

}  // namespace

void SaveEditedScene(const SceneDef& def, const Model<double>& model, const std::string& path,
                     bool saveOver) {
  CheckSaveTarget(def, path, saveOver);  // before anything else: a device is never replaced
  const auto ends = [](const std::string& s, const char* e) {
    const std::string x(e);
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
  };
  const bool fromToml = ends(def.file, ".toml");
  const std::string directory = std::filesystem::path(path).parent_path().string();
  // The numbers the scene's model had given at load: its references are in them.
  const Model<double> atLoad = BuildSceneModel<double>(def, def.integrator, def.substeps);
  const SavedLayout saved = LayOutSavedScene(def, model, atLoad);
  const SavedNumbers numbers(model, saved, atLoad.NextMassId(), atLoad.NextLinkId());
  const bool scheduled = def.script && !def.script->scheduled.empty();
  std::string text, schedule, schedulePath;
  if (ends(path, ".msd")) {
    if (fromToml)
      throw std::runtime_error(path + ": a TOML scene saves as .toml (its voices would be lost)");
    text = ScriptText(model, saved, scheduled ? numbers.ScheduledLines(*def.script, directory) : "",
                      directory);
  } else if (ends(path, ".toml")) {
    std::string source;
    if (fromToml)
      source = FilesFrom(numbers.TomlReferences(ReadFile(def.file), def.file), def, directory);
    // An included script's scheduled lines stay in a script, which the saved scene includes:
    // the whole model goes there with them (a script is checked alone, so the masses its lines
    // name must be its own), and the scene keeps no model tables.
    if (scheduled) {
      schedulePath = ModelScriptFor(path);
      schedule =
          ScriptText(model, saved, numbers.ScheduledLines(*def.script, directory), directory);
    }
    text = TomlText(
        source, model, saved, directory,
        schedulePath.empty() ? "" : std::filesystem::path(schedulePath).filename().string());
  } else {
    throw std::runtime_error(path + ": save as .msd or .toml");
  }
  if (!schedulePath.empty()) CheckSaveTarget(def, schedulePath, saveOver);
  if (!schedulePath.empty()) WriteWhole(schedulePath, schedule);
  WriteWhole(path, text);
}

}  // namespace msd
