// Erasing rows from the model's column vectors (engine/model.cpp, engine/model_directory.cpp).
#pragma once

#include <cstddef>

namespace msd {

// Removes count elements of v from index at (a mass's dims coordinates, or one link's value).
template <typename V>
void EraseAt(V& v, std::size_t at, std::size_t count = 1) {
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(at),
          v.begin() + static_cast<std::ptrdiff_t>(at + count));
}

}  // namespace msd
