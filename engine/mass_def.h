// A mass's definition (report ch. 4): what a loader reads for one row of a scene's mass table.
// Its own header, apart from engine/defs.h, so that Boost.Container reaches only the units
// that build or read masses (issue 25: defs.h was 72,000 preprocessed lines, 17,000 of them
// Boost, in 178 units).
#pragma once

#include <string>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "engine/defs.h"

namespace msd {

// A mass's coordinates: up to 3 kept inline (Boost.Container's small_vector), more on the
// heap. A generated chain or grid of millions of masses then makes no allocation a mass: its
// table is one block of memory (issue 11: faulting in millions of small heap chunks was most
// of a big generated scene's load).
using Coordinates = boost::container::small_vector<double, 3>;

struct MassDef : MassParams {
  std::string name;
  Coordinates position;  // one value per dimension; missing values are 0
  // Its speed at load, model units per tick (x[0] - x[-1]); empty: at rest. A .mdl mass's
  // delayed position (docs/mdl.md).
  std::vector<double> speed = {};
};

}  // namespace msd
