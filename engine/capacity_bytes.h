// The heap bytes a std::vector holds (Model::MemoryBytes, ModelDirectory::MemoryBytes).
#pragma once

#include <cstddef>

namespace msd {

template <typename V>
std::size_t CapacityBytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}

}  // namespace msd
