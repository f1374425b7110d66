// Creation number -> index in O(1) (issue 25, finding 6; a binary search before): an
// open-addressed table with linear probing, of a power-of-two size at least twice the room
// its owner reserved, so an insertion within that room never allocates. A deletion shifts
// the entries after it back (no tombstones), and the indices after an inserted or deleted
// element move with Shift, which the model calls where its rows shift too (the cost of a
// deletion in the middle stays O(elements), as erasing its rows is).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace msd {

class IdIndex {
 public:
  IdIndex() = default;
  IdIndex(const IdIndex&) = default;
  IdIndex(IdIndex&&) noexcept = default;
  IdIndex& operator=(IdIndex&&) noexcept = default;
  // Keeps its own table when that is at least as large (a model assigned back to its state at
  // load keeps its room, and the assignment does not allocate).
  IdIndex& operator=(const IdIndex& other);
  // The index of creation number `id`, or -1.
  int Find(int id) const noexcept {
    if (slots_.empty() || id < 0) return -1;
    for (std::size_t s = Slot(id);; s = (s + 1) & mask_) {
      const Entry& e = slots_[s];
      if (e.id == id) return e.index;
      if (e.id < 0) return -1;
    }
  }
  // Room for `elements` entries: when the table is too small it grows and is filled again
  // from `ids` (creation numbers in index order; those >= `limit` are left out). Allocates
  // then; off the audio thread.
  void Reserve(std::size_t elements, std::span<const int> ids, int limit);
  // Within the room Reserve made (never allocates): adds `id` at `index`.
  void Insert(int id, int index) noexcept;
  // Removes `id` (nothing when it is not there).
  void Erase(int id) noexcept;
  // Every index >= `from` moves by `delta` (+1 after an insertion, -1 after a deletion).
  void Shift(int from, int delta) noexcept;
  void Clear() noexcept;
  std::size_t Room() const { return slots_.size() / 2; }
  std::size_t MemoryBytes() const { return slots_.capacity() * sizeof(Entry); }

 private:
  struct Entry {
    int id = -1, index = -1;
  };
  std::size_t Slot(int id) const {  // Fibonacci hashing: consecutive ids spread evenly
    return static_cast<std::size_t>((static_cast<std::uint64_t>(id) * 0x9E3779B97F4A7C15ull) >>
                                    shift_);
  }
  std::vector<Entry> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

}  // namespace msd
