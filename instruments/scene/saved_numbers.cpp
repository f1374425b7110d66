#include "instruments/scene/saved_numbers.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <vector>

#include "engine/msd_message_text.h"

namespace msd {

namespace {

// Whether a message's target names links: the link verbs, and `get` of the links' lengths.
bool TargetsLink(const MsdMessage& m) {
  return TargetsLinks(m.verb) ||
         (m.verb == MsdVerb::kGet &&
          (m.selector == MsdSelector::kLinksLengths || m.selector == MsdSelector::kLinksPos));
}

bool NamesNothing(MsdVerb v) {
  return v == MsdVerb::kMass || v == MsdVerb::kWallMin || v == MsdVerb::kWallMax ||
         v == MsdVerb::kGrabMass || v == MsdVerb::kBang || v == MsdVerb::kRestore ||
         v == MsdVerb::kClear || v == MsdVerb::kList || v == MsdVerb::kInfos;
}

}  // namespace

SavedNumbers::SavedNumbers(const Model<double>& model, const SavedLayout& layout, int massesAtLoad,
                           int linksAtLoad)
    : model_(model), layout_(layout), massesAtLoad_(massesAtLoad), linksAtLoad_(linksAtLoad) {}

int SavedNumbers::Mass(int id, const std::string& where) const {
  if (id >= massesAtLoad_) return id - massesAtLoad_ + layout_.massCount;  // the schedule's
  const int index = model_.MassIndexOfId(id);
  if (index < 0)
    throw ScriptError(where + ": mass " + std::to_string(id) +
                      " was deleted by the edits; change or remove this reference, or undo");
  return layout_.massNumber[static_cast<size_t>(index)];
}

int SavedNumbers::Link(int id, const std::string& where) const {
  if (id >= linksAtLoad_) return id - linksAtLoad_ + layout_.linkCount;
  const int index = model_.LinkIndexOfId(id);
  if (index < 0)
    throw ScriptError(where + ": link " + std::to_string(id) +
                      " was deleted by the edits; change or remove this reference, or undo");
  return layout_.linkNumber[static_cast<size_t>(index)];
}

std::string SavedNumbers::ScheduledLines(const MsdScript& script,
                                         const std::string& directory) const {
  std::string out;
  for (const MsdLine& line : script.scheduled) {
    MsdMessage m = line.message;
    const std::string where = script.file + ":" + std::to_string(line.line);
    if (!NamesNothing(m.verb)) {
      const bool links = TargetsLink(m);
      const auto renumber = [&](int id) { return links ? Link(id, where) : Mass(id, where); };
      if (m.target.id >= 0) m.target.id = renumber(m.target.id);
      if (m.rangeLast >= 0) {
        // A range keeps its ends where they are, and must not have lost any element inside.
        for (int id = line.message.target.id; id <= line.message.rangeLast; ++id) renumber(id);
        m.rangeLast = renumber(m.rangeLast);
      }
      if (m.second.id >= 0) m.second.id = Mass(m.second.id, where);
      for (MsdRef& e : m.elements)  // get SEL e1 e2 ...
        if (e.id >= 0) e.id = renumber(e.id);
    }
    if (m.link.kind == LinkKind::kTable && !m.table.empty()) m.table = PathFrom(directory, m.table);
    out += "at " + std::to_string(line.atTick) + " " + FormatMsdMessage(m, script.dims) + "\n";
  }
  return out;
}

std::string SavedNumbers::TomlReferences(const std::string& text, const std::string& file) const {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw ScriptError(file + ": cannot read the scene again: " + std::string(e.description()));
  }
  struct Edit {
    int line, column;
    int value;
  };
  std::vector<Edit> edits;
  const auto collect = [&](const toml::table& t, const std::string& table) {
    for (const char* key : {"mass", "link"}) {
      const toml::node* n = t.get(key);
      if (!n) continue;
      const bool links = key[1] == 'i';
      const auto one = [&](const toml::node& e) {
        if (!e.is_integer()) return;  // a name names the same elements after the edits
        const toml::source_position at = e.source().begin;
        const std::string where = file + ":" + std::to_string(at.line) + ": " + table + "." + key;
        const int id = static_cast<int>(e.value<long long>().value());
        edits.push_back({static_cast<int>(at.line), static_cast<int>(at.column),
                         links ? Link(id, where) : Mass(id, where)});
      };
      if (const toml::array* a = n->as_array())
        for (const toml::node& e : *a) one(e);
      else
        one(*n);
    }
  };
  for (const char* table : {"map", "note", "listen", "gesture", "osc"}) {
    const toml::node* n = root.get(table);
    if (!n) continue;
    if (const toml::table* t = n->as_table()) collect(*t, table);
    if (const toml::array* a = n->as_array())
      for (const toml::node& e : *a)
        if (const toml::table* t = e.as_table()) collect(*t, table);
  }
  // Rewrite from the end, so that earlier positions stay where they were.
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.line != b.line ? a.line > b.line : a.column > b.column;
  });
  for (const Edit& e : edits) {
    std::string& l = lines[static_cast<size_t>(e.line - 1)];
    size_t begin = static_cast<size_t>(e.column - 1), end = begin;
    if (end < l.size() && (l[end] == '+' || l[end] == '-')) ++end;
    while (end < l.size() && (std::isdigit(static_cast<unsigned char>(l[end])) || l[end] == '_'))
      ++end;
    l.replace(begin, end - begin, std::to_string(e.value));
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::string PathFrom(const std::string& directory, const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::path(path).is_absolute() != fs::path(directory).is_absolute() && !directory.empty())
    return fs::absolute(path).lexically_normal().string();
  const fs::path from = directory.empty() ? fs::path(".") : fs::path(directory);
  const fs::path rel =
      fs::path(path).lexically_normal().lexically_relative(from.lexically_normal());
  return rel.empty() ? fs::absolute(path).string() : rel.string();
}

}  // namespace msd
