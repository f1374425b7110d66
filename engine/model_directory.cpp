#include "engine/model_directory.h"

#include <algorithm>

#include "engine/capacity_bytes.h"
#include "engine/erase_at.h"
#include "engine/huge_pages.h"

namespace msd {

int ModelDirectory::LinkIndexOfId(int id) const {
  if (id < kFlockLinkIdBase) return linkIndex_.Find(id);
  // A flock's link: the flock's links are the last ones, numbered from kFlockLinkIdBase in
  // the tick's order, so the number gives the place (a bird deleted since the last tick
  // leaves a gap: then a search).
  if (linkId_.empty() || linkId_.back() < kFlockLinkIdBase) return -1;
  const long long flock = static_cast<long long>(linkId_.back()) - kFlockLinkIdBase + 1;
  const long long at = static_cast<long long>(linkId_.size()) - flock + (id - kFlockLinkIdBase);
  if (at >= 0 && at < static_cast<long long>(linkId_.size()) &&
      linkId_[static_cast<std::size_t>(at)] == id)
    return static_cast<int>(at);
  auto it = std::lower_bound(linkId_.begin(), linkId_.end(), id);
  return (it != linkId_.end() && *it == id) ? static_cast<int>(it - linkId_.begin()) : -1;
}

void ModelDirectory::MassesNamed(std::string_view name, std::vector<int>& out) const {
  const std::uint32_t id = names_.Find(name);
  if (id == NameTable::kNone) return;
  for (std::size_t i = 0; i < massName_.size(); ++i)
    if (massName_[i] == id) out.push_back(static_cast<int>(i));
}

std::size_t ModelDirectory::MassPlace(int id) const {
  if (massId_.empty() || massId_.back() < id) return massId_.size();  // a new mass: last
  return static_cast<std::size_t>(std::lower_bound(massId_.begin(), massId_.end(), id) -
                                  massId_.begin());
}

std::size_t ModelDirectory::LinkPlace(int id) const {
  if (linkId_.empty() || linkId_.back() < id) return linkId_.size();
  return static_cast<std::size_t>(std::lower_bound(linkId_.begin(), linkId_.end(), id) -
                                  linkId_.begin());
}

void ModelDirectory::InsertMass(std::size_t at, int id, std::uint32_t nameId) {
  const auto place = static_cast<std::ptrdiff_t>(at);
  massId_.insert(massId_.begin() + place, id);
  massName_.insert(massName_.begin() + place, nameId);
  if (massIndex_.Room() < massId_.capacity()) {  // the rows grew (allocated): so does the index
    massIndex_.Reserve(massId_.capacity(), massId_, kFlockLinkIdBase);
    return;
  }
  if (at + 1 < massId_.size()) massIndex_.Shift(static_cast<int>(at), +1);
  massIndex_.Insert(id, static_cast<int>(at));
}

void ModelDirectory::InsertLink(std::size_t at, int id, std::uint32_t nameId) {
  const auto place = static_cast<std::ptrdiff_t>(at);
  linkId_.insert(linkId_.begin() + place, id);
  linkName_.insert(linkName_.begin() + place, nameId);
  if (linkIndex_.Room() < linkId_.capacity()) {
    linkIndex_.Reserve(linkId_.capacity(), linkId_, kFlockLinkIdBase);
    return;
  }
  if (at + 1 < linkId_.size()) linkIndex_.Shift(static_cast<int>(at), +1);
  if (id < kFlockLinkIdBase) linkIndex_.Insert(id, static_cast<int>(at));
}

void ModelDirectory::EraseMass(std::size_t at) {
  const int id = massId_[at];
  EraseAt(massId_, at);
  EraseAt(massName_, at);
  massIndex_.Erase(id);
  if (at < massId_.size()) massIndex_.Shift(static_cast<int>(at) + 1, -1);
}

void ModelDirectory::EraseLink(std::size_t at) {
  const int id = linkId_[at];
  EraseAt(linkId_, at);
  EraseAt(linkName_, at);
  if (id >= kFlockLinkIdBase) return;  // not in the index; only a flock's links follow it
  linkIndex_.Erase(id);
  if (at < linkId_.size()) linkIndex_.Shift(static_cast<int>(at) + 1, -1);
}

void ModelDirectory::Reserve(std::size_t masses, std::size_t links) {
  massId_.reserve(masses);
  massName_.reserve(masses);
  linkId_.reserve(links);
  linkName_.reserve(links);
  for (auto* v : {&massId_, &linkId_}) AdviseHugePages(*v);  // engine/huge_pages.h
  for (auto* v : {&massName_, &linkName_}) AdviseHugePages(*v);
  FollowCapacity();
}

void ModelDirectory::FollowCapacity() {
  massIndex_.Reserve(massId_.capacity(), massId_, kFlockLinkIdBase);
  linkIndex_.Reserve(linkId_.capacity(), linkId_, kFlockLinkIdBase);
}

std::size_t ModelDirectory::MemoryBytes() const {
  return CapacityBytes(massId_) + CapacityBytes(massName_) + CapacityBytes(linkId_) +
         CapacityBytes(linkName_) + massIndex_.MemoryBytes() + linkIndex_.MemoryBytes() +
         names_.MemoryBytes();
}

}  // namespace msd
