// Interned element names: each mass and link keeps a 4-byte id into one table of the
// distinct names (cold data, kept apart from the hot position rows). Scenes give whole
// groups the same name, so the table stays small; a scene of all-distinct names costs one
// string and ~8 bytes of index per name. Open addressing over ids, so copies of the table
// need no fix-up.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace msd {

class NameTable {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  NameTable() { names_.emplace_back(); }  // id 0 is the empty name
  NameTable(const NameTable&) = default;
  NameTable(NameTable&&) = default;
  NameTable& operator=(NameTable&&) = default;
  // A table that already starts with all of `other`'s names (ids agree) keeps its own, with
  // the names it has beyond them: a model reset to its state at load keeps the names met
  // since, so nothing is freed on the audio thread and ids stay the same in every copy.
  NameTable& operator=(const NameTable& other) {
    if (this == &other) return *this;
    if (other.names_.size() <= names_.size() &&
        std::equal(other.names_.begin(), other.names_.end(), names_.begin()))
      return *this;
    names_ = other.names_;
    slots_ = other.slots_;
    last_ = other.last_;
    return *this;
  }

  // The id of `name`, added if new (may allocate).
  std::uint32_t Intern(std::string_view name) {
    if (name.empty()) return 0;
    if (names_[last_] == name) return last_;  // a group's elements come one after another
    std::uint32_t id = Find(name);
    if (id == kNone) {
      if ((names_.size() + 1) * 2 > slots_.size()) Grow();
      id = static_cast<std::uint32_t>(names_.size());
      names_.emplace_back(name);
      Insert(id);
    }
    last_ = id;
    return id;
  }
  // The id of `name`, or kNone.
  std::uint32_t Find(std::string_view name) const {
    if (name.empty()) return 0;
    if (slots_.empty()) return kNone;
    const size_t mask = slots_.size() - 1;
    for (size_t s = Hash(name) & mask;; s = (s + 1) & mask) {
      const std::uint32_t id = slots_[s];
      if (id == kNone) return kNone;
      if (names_[id] == name) return id;
    }
  }
  const std::string& Name(std::uint32_t id) const { return names_[id]; }
  std::uint32_t Count() const { return static_cast<std::uint32_t>(names_.size()); }
  std::size_t Capacity() const { return names_.capacity(); }

  // Room for `count` names in all, so that Adopt within it does not allocate.
  void Reserve(std::size_t count) {
    names_.reserve(count);
    if ((count + 1) * 2 > slots_.size()) {
      std::size_t size = slots_.empty() ? 16 : slots_.size();
      while ((count + 1) * 2 > size) size *= 2;
      slots_.assign(size, kNone);
      for (std::uint32_t id = 1; id < names_.size(); ++id) Insert(id);
    }
  }
  // Takes `name` as id `id` by moving it in: no allocation within the reserved room. True
  // when the table holds `name` at `id` afterwards; false (nothing changed) otherwise.
  bool Adopt(std::string& name, std::uint32_t id) noexcept {
    if (id < names_.size()) return names_[id] == name;
    if (id != names_.size() || names_.size() >= names_.capacity() ||
        (names_.size() + 1) * 2 > slots_.size() || Find(name) != kNone)
      return false;
    names_.push_back(std::move(name));
    Insert(id);
    return true;
  }

  size_t MemoryBytes() const {
    size_t bytes = names_.capacity() * sizeof(std::string) + slots_.capacity() * 4;
    const size_t inlineCapacity = std::string().capacity();  // short-string buffer
    for (const auto& s : names_)
      if (s.capacity() > inlineCapacity) bytes += s.capacity() + 1;
    return bytes;
  }

 private:
  static size_t Hash(std::string_view s) { return std::hash<std::string_view>{}(s); }
  void Insert(std::uint32_t id) {
    const size_t mask = slots_.size() - 1;
    size_t s = Hash(names_[id]) & mask;
    while (slots_[s] != kNone) s = (s + 1) & mask;
    slots_[s] = id;
  }
  void Grow() {
    slots_.assign(slots_.empty() ? 16 : slots_.size() * 2, kNone);
    for (std::uint32_t id = 1; id < names_.size(); ++id) Insert(id);
  }

  std::vector<std::string> names_;
  std::vector<std::uint32_t> slots_;  // ids by hash, kNone where empty; size a power of 2
  std::uint32_t last_ = 0;
};

}  // namespace msd
