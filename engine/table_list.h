// The force tables of a model's table links (engine/force_table.h), kept as the model's names
// are (engine/name_table.h): a table's id stays the same for the model's life, a copy of the
// model shares the ids it had when copied, and a model reset to its state at load keeps the
// tables met since. So deleting a table link, or a reset, never frees a table on the audio
// thread, and a table made by a message (`tabLink`) is loaded once, off the audio thread, then
// adopted by the live model within reserved room.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "engine/force_table.h"

namespace msd {

class TableList {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  using Ptr = std::shared_ptr<const ForceTable>;

  TableList() = default;
  TableList(const TableList&) = default;
  TableList(TableList&&) = default;
  TableList& operator=(TableList&&) = default;
  // A list that already starts with all of `other`'s tables keeps its own (see NameTable).
  TableList& operator=(const TableList& other) {
    if (this == &other) return *this;
    if (other.tables_.size() <= tables_.size() &&
        std::equal(other.tables_.begin(), other.tables_.end(), tables_.begin()))
      return *this;
    tables_ = other.tables_;
    return *this;
  }

  // The id of the table read from `source`, or kNone ("" matches nothing).
  std::uint32_t Find(std::string_view source) const {
    if (source.empty()) return kNone;
    for (std::size_t i = 0; i < tables_.size(); ++i)
      if (tables_[i]->Source() == source) return static_cast<std::uint32_t>(i);
    return kNone;
  }
  // The id of `table`: the one of its source when it has one, else added (may allocate).
  std::uint32_t Intern(Ptr table) {
    for (std::size_t i = 0; i < tables_.size(); ++i)
      if (tables_[i] == table) return static_cast<std::uint32_t>(i);
    if (const std::uint32_t id = Find(table->Source()); id != kNone) return id;
    tables_.push_back(std::move(table));
    return static_cast<std::uint32_t>(tables_.size() - 1);
  }
  // Takes `table` as id `id` within the reserved room (no allocation; a reference count goes
  // up). True when the list holds a table of the same source at `id` afterwards.
  bool Adopt(const Ptr& table, std::uint32_t id) noexcept {
    if (id < tables_.size())
      return tables_[id] == table || tables_[id]->Source() == table->Source();
    if (id != tables_.size() || tables_.size() >= tables_.capacity()) return false;
    tables_.push_back(table);
    return true;
  }
  const Ptr& Get(std::uint32_t id) const { return tables_[id]; }
  std::uint32_t Count() const { return static_cast<std::uint32_t>(tables_.size()); }
  std::size_t Capacity() const { return tables_.capacity(); }
  void Reserve(std::size_t n) { tables_.reserve(n); }

 private:
  std::vector<Ptr> tables_;
};

}  // namespace msd
