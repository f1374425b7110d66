#include "instruments/scene/toml_fields.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/input_file.h"
#include "engine/limits.h"
#include "engine/msd_name.h"

namespace msd {

namespace {
std::string toml_format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

void TomlFields::Fail(const std::string& key, const std::string& what) const {
  throw ScriptError(file_ + ":" + std::to_string(Line(key)) + ": " + FieldName(key) + ": " + what);
}

int TomlFields::Line(const std::string& key) const {
  const toml::node* n = key.empty() ? nullptr : table_.get(key);
  const auto& src = n ? n->source() : table_.source();
  return static_cast<int>(src.begin.line);
}

double TomlFields::Number(const std::string& key) const {
  if (!Has(key)) Fail(key, "is required");
  return Number(key, 0.0);
}

double TomlFields::Number(const std::string& key, double fallback) const {
  const toml::node* n = Node(key);
  if (!n) return fallback;
  std::optional<double> v = n->value<double>();  // integers convert too
  if (!v || !n->is_number()) Fail(key, "must be a number");
  if (!std::isfinite(*v)) Fail(key, "must be finite");
  return *v;
}

double TomlFields::Number(const std::string& key, double fallback, double lo, double hi) const {
  const double v = Number(key, fallback);
  if (v < lo || v > hi)
    Fail(key,
         "must be from " + toml_format(lo) + " to " + toml_format(hi) + ", got " + toml_format(v));
  return v;
}

long long TomlFields::Integer(const std::string& key, long long fallback, long long lo,
                              long long hi) const {
  const toml::node* n = Node(key);
  if (!n) return fallback;
  if (!n->is_integer()) Fail(key, "must be a whole number");
  const long long v = n->value<long long>().value();
  if (v < lo || v > hi)
    Fail(key, "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                  std::to_string(v));
  return v;
}

bool TomlFields::Bool(const std::string& key, bool fallback) const {
  const toml::node* n = Node(key);
  if (!n) return fallback;
  if (!n->is_boolean()) Fail(key, "must be true or false");
  return n->value<bool>().value();
}

std::string TomlFields::String(const std::string& key) const {
  if (!Has(key)) Fail(key, "is required");
  return String(key, "");
}

std::string TomlFields::String(const std::string& key, const std::string& fallback) const {
  const toml::node* n = Node(key);
  if (!n) return fallback;
  if (!n->is_string()) Fail(key, "must be a string");
  return n->value<std::string>().value();
}

std::string TomlFields::Name(const std::string& key, const std::string& fallback) const {
  std::string name = String(key, fallback);
  CheckName(key, name);
  // A name written is a name (engine/msd_name.h): "" or "0" could never be named again.
  if (Has(key))
    if (const std::string problem = NameProblem(name); !problem.empty())
      Fail(key, "'" + EchoToken(name) + "' " + problem);
  return name;
}

void TomlFields::CheckName(const std::string& key, std::string_view name) const {
  if (name.size() > kMaxNameBytes)
    Fail(key, "a name of " + std::to_string(name.size()) + " bytes ('" + EchoToken(name) +
                  "'); at most " + std::to_string(kMaxNameBytes));
}

std::vector<double> TomlFields::Numbers(const std::string& key) const {
  const toml::node* n = Node(key);
  std::vector<double> out;
  if (!n) return out;
  if (n->is_number()) return {Number(key, 0.0)};
  const toml::array* a = n->as_array();
  if (!a) Fail(key, "must be a number or an array of numbers");
  for (const toml::node& e : *a) {
    std::optional<double> v = e.value<double>();
    if (!v || !e.is_number()) Fail(key, "must hold numbers only");
    if (!std::isfinite(*v)) Fail(key, "must hold finite numbers");
    out.push_back(*v);
  }
  return out;
}

void TomlFields::Only(std::initializer_list<const char*> known) const {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (std::none_of(known.begin(), known.end(), [&](const char* s) { return key == s; }))
      Fail(key, "unknown field");
  }
}

namespace {
[[noreturn]] void SyntaxError(const std::string& path, const toml::parse_error& e) {
  throw ScriptError(path + ":" + std::to_string(e.source().begin.line) +
                    ": syntax: " + std::string(e.description()));
}
}  // namespace

toml::table ParseTomlFile(const std::string& path) {
  // A regular file of at most 16 MB, opened without blocking (engine/input_file.h).
  std::string text, why;
  if (!ReadInputFile(path, kMaxSceneFileBytes, text, why))
    throw ScriptError(path + ":0: file: " + (why.starts_with("cannot open") ? "cannot open" : why));
  return ParseTomlText(text, path);
}

toml::table ParseTomlText(std::string_view text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    SyntaxError(path, e);
  }
}

}  // namespace msd
