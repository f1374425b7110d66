// The flock generator of scene files ([[generate]] type = "flock", docs/scenes.md): `count`
// birds at seeded random places in a box, each with a seeded random heading at `speed`, and
// the flock's rule (engine/flock.h) that relinks them at every tick.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/defs.h"
#include "engine/flock.h"
#include "engine/mass_def.h"

namespace msd {

class TomlFields;

// What the scene keeps of its flock; BuildSceneModel (instruments/scene/scene_model.h) applies it.
struct FlockSceneDef {
  FlockDef rule;
  std::vector<int> birds;      // creation numbers
  std::vector<double> speeds;  // birds x dims, model units per tick
  std::string linkName;        // every flock link carries it
  int line = 0;
};

struct GeneratedFlock {
  std::vector<MassDef> masses;
  FlockSceneDef flock;
};

// Reads a [[generate]] type = "flock" table: ScriptError "FILE:LINE: FIELD: problem" for a
// bad key or value. `firstId` is the creation number the first bird will get.
GeneratedFlock ReadFlockGenerator(const TomlFields& f, int dims, double tickRate, int firstId);

// Draws `count` birds: positions uniform in [boxMin, boxMax], headings uniform in direction,
// of length `speed` (model units per tick). The same seed gives the same birds everywhere.
void PlaceFlock(int count, int dims, const std::vector<double>& boxMin,
                const std::vector<double>& boxMax, double speed, std::uint64_t seed,
                std::vector<double>& positions, std::vector<double>& speeds);

}  // namespace msd
