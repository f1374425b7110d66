// Typed access to a TOML scene file with errors that name file, line and field.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "instruments/scene/msd_script.h"

namespace msd {

class TomlFields {
 public:
  TomlFields(const toml::table& table, std::string file, std::string path)
      : table_(table), file_(std::move(file)), path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  int Line(const std::string& key = "") const;
  bool Has(const std::string& key) const { return table_.contains(key); }
  const toml::node* Node(const std::string& key) const { return table_.get(key); }
  std::string FieldName(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  const std::string& File() const { return file_; }

  double Number(const std::string& key, double fallback) const;
  double Number(const std::string& key) const;  // required
  // A number within [lo, hi].
  double Number(const std::string& key, double fallback, double lo, double hi) const;
  long long Integer(const std::string& key, long long fallback, long long lo, long long hi) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::string String(const std::string& key) const;  // required
  // An element's name: a string of at most kMaxNameBytes (engine/defs.h).
  std::string Name(const std::string& key, const std::string& fallback) const;
  void CheckName(const std::string& key, std::string_view name) const;
  std::vector<double> Numbers(const std::string& key) const;  // a number or an array of numbers
  // Rejects any key not in `known`, so a typo is an error, not a silent default.
  void Only(std::initializer_list<const char*> known) const;

 private:
  const toml::table& table_;
  std::string file_;
  std::string path_;
};

// Parses a TOML file (or its text), refusing it with one line "FILE:LINE: syntax: ..." or
// "FILE:0: file: cannot open". The one parse of every TOML input (scenes, check cases).
toml::table ParseTomlFile(const std::string& path);
toml::table ParseTomlText(std::string_view text, const std::string& path);

}  // namespace msd
