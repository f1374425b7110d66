// A model's cold data (issue 25, finding 6: split the way Box2D splits a body): the names of
// its masses and links, its force tables, and the creation numbers of its elements with the
// way back from a number to an index in O(1) (engine/id_index.h). Model::Directory() gives
// it; the tick never reads it. Creation numbers are kept in increasing index order: a
// deletion keeps that order, and an element made again (undelete) goes back to its place.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/force_table.h"
#include "engine/id_index.h"
#include "engine/name_table.h"
#include "engine/table_list.h"

namespace msd {

template <typename S>
class Model;

// The creation numbers of a flock's links start here (Model::kFlockLinkIdBase): they are
// remade at every tick, so they stay out of the id index and are found by their place.
inline constexpr int kFlockLinkIdBase = 1 << 30;

class ModelDirectory {
 public:
  // ---- Names: interned, so a name's id stays the same for the model's life, and a copy of
  // the model shares the ids it had when copied.
  std::uint32_t FindName(std::string_view name) const { return names_.Find(name); }
  std::uint32_t InternName(std::string_view name) { return names_.Intern(name); }  // allocates
  std::uint32_t NameCount() const { return names_.Count(); }
  const std::string& NameOfId(std::uint32_t id) const { return names_.Name(id); }
  // Takes `name` (moved, so no allocation) as name id `id`, which must be the next one;
  // true when the table then holds it there (also when it did already).
  bool AdoptName(std::string& name, std::uint32_t id) noexcept { return names_.Adopt(name, id); }

  // ---- Force tables (engine/table_list.h), kept like the names.
  std::uint32_t FindTable(std::string_view source) const { return tables_.Find(source); }
  std::uint32_t InternTable(std::shared_ptr<const ForceTable> t) {  // allocates
    return tables_.Intern(std::move(t));
  }
  bool AdoptTable(const std::shared_ptr<const ForceTable>& t, std::uint32_t id) noexcept {
    return tables_.Adopt(t, id);
  }
  std::uint32_t TableCount() const { return tables_.Count(); }
  const std::shared_ptr<const ForceTable>& TableOfId(std::uint32_t id) const {
    return tables_.Get(id);
  }

  // ---- Creation numbers. The one the next mass (link) will get: every number below it was
  // given once. An index from a number, or -1: O(1).
  int NextMassId() const { return nextMassId_; }
  int NextLinkId() const { return nextLinkId_; }
  int MassIndexOfId(int id) const { return massIndex_.Find(id); }
  int LinkIndexOfId(int id) const;

  // ---- The names elements carry, by index. The reference stays valid until the next
  // AddMass or AddLink.
  std::uint32_t MassNameId(int index) const { return massName_[index]; }
  std::uint32_t LinkNameId(int index) const { return linkName_[index]; }
  const std::string& MassName(int index) const { return names_.Name(massName_[index]); }
  const std::string& LinkName(int index) const { return names_.Name(linkName_[index]); }
  // msd's setMassId and setLinkId: the element carries name id `id` (< NameCount()) from now on.
  void SetMassNameId(int index, std::uint32_t id) noexcept { massName_[index] = id; }
  void SetLinkNameId(int index, std::uint32_t id) noexcept { linkName_[index] = id; }
  // Appends to `out` the indices of every mass that carries `name`.
  void MassesNamed(std::string_view name, std::vector<int>& out) const;

 private:
  template <typename>
  friend class Model;
  template <typename>
  friend class MassView;
  template <typename>
  friend class LinkView;

  // The model's share (engine/model.cpp, flock.cpp): where an element of number `id` goes,
  // and the insertions and deletions of its number and name at `at`, which the index
  // follows. Within the room Reserve made they never allocate.
  std::size_t MassPlace(int id) const;
  std::size_t LinkPlace(int id) const;
  void InsertMass(std::size_t at, int id, std::uint32_t nameId);
  void InsertLink(std::size_t at, int id, std::uint32_t nameId);
  void EraseMass(std::size_t at);
  void EraseLink(std::size_t at);
  void Reserve(std::size_t masses, std::size_t links);
  // The index keeps up with the rows' capacity (after a growth that allocated them).
  void FollowCapacity();
  std::size_t MemoryBytes() const;

  std::vector<int> massId_;
  std::vector<std::uint32_t> massName_;  // ids into names_
  int nextMassId_ = 0;
  std::vector<int> linkId_;
  std::vector<std::uint32_t> linkName_;  // ids into names_
  int nextLinkId_ = 0;
  IdIndex massIndex_, linkIndex_;  // a flock's links are not in linkIndex_
  NameTable names_;                // the distinct names of masses and links
  TableList tables_;               // every force table a table link of this model has had
};

}  // namespace msd
