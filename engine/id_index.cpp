#include "engine/id_index.h"

namespace msd {

IdIndex& IdIndex::operator=(const IdIndex& other) {
  if (this == &other) return *this;
  if (!slots_.empty() && slots_.size() >= other.slots_.size()) {
    Clear();
    for (const Entry& e : other.slots_)
      if (e.id >= 0) Insert(e.id, e.index);
  } else {
    slots_ = other.slots_;
    mask_ = other.mask_;
    shift_ = other.shift_;
  }
  return *this;
}

void IdIndex::Reserve(std::size_t elements, std::span<const int> ids, int limit) {
  if (Room() >= elements && !slots_.empty()) return;
  std::size_t size = 16;
  int bits = 4;
  while (size < 2 * elements) {
    size *= 2;
    ++bits;
  }
  slots_.assign(size, Entry{});
  mask_ = size - 1;
  shift_ = 64 - bits;
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] < limit) Insert(ids[i], static_cast<int>(i));
}

void IdIndex::Insert(int id, int index) noexcept {
  std::size_t s = Slot(id);
  while (slots_[s].id >= 0 && slots_[s].id != id) s = (s + 1) & mask_;
  slots_[s] = {id, index};
}

void IdIndex::Erase(int id) noexcept {
  if (slots_.empty()) return;
  std::size_t hole = Slot(id);
  while (slots_[hole].id != id) {
    if (slots_[hole].id < 0) return;
    hole = (hole + 1) & mask_;
  }
  // Backward shift: an entry after the hole moves into it unless its home slot lies
  // (cyclically) after the hole and at or before the entry.
  for (std::size_t j = (hole + 1) & mask_; slots_[j].id >= 0; j = (j + 1) & mask_) {
    const std::size_t home = Slot(slots_[j].id);
    const bool stays = hole <= j ? (hole < home && home <= j) : (hole < home || home <= j);
    if (stays) continue;
    slots_[hole] = slots_[j];
    hole = j;
  }
  slots_[hole] = Entry{};
}

void IdIndex::Shift(int from, int delta) noexcept {
  for (Entry& e : slots_)
    if (e.id >= 0 && e.index >= from) e.index += delta;
}

void IdIndex::Clear() noexcept {
  for (Entry& e : slots_) e = Entry{};
}

}  // namespace msd
