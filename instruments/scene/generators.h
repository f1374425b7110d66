// Structure generators for scene files: a chain (on a line or at seeded random
// positions, each mass linked to the one before and after it, §5.1.2) and a 2-D grid
// (the net of §5.1.3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/defs.h"
#include "engine/mass_def.h"

namespace msd {

struct GeneratorDef {
  enum class Type : std::uint8_t { kChain, kGrid };
  Type type = Type::kChain;
  std::string name;        // every generated mass carries it
  int count = 10;          // chain
  int rows = 5, cols = 5;  // grid
  double mass = 1.0;
  bool random = false;  // chain: positions drawn uniformly in [boxMin, boxMax]
  std::vector<double> boxMin, boxMax;
  std::uint64_t seed = 1;
  std::vector<double> start, step;      // chain on a line; step defaults to 1 on x
  std::vector<double> spacing, origin;  // grid; spacing defaults to 1
  bool fixedEnds = false;               // chain: first and last fixed
  bool fixedBorder = false;             // grid: the border fixed
  bool fixedCorners = false;            // grid: the four corners fixed
  bool hasLinks = false;
  LinkDef link;  // template for every generated link
};

struct GeneratedStructure {
  std::vector<MassDef> masses;
  std::vector<LinkDef> links;  // mass1/mass2 are creation numbers
  std::string file;            // a mesh generator: the file it read
};

// Appends the generated masses and links to `masses` and `links`, in their order (a chain:
// mass i, then the link from i - 1 to i; a grid: row by row, each mass then its links left
// and up). `firstId` is the creation number the first generated mass will get.
void Generate(const GeneratorDef& def, int dims, int firstId, std::vector<MassDef>& masses,
              std::vector<LinkDef>& links);
// How many links Generate makes.
long long GeneratedLinks(const GeneratorDef& def);

}  // namespace msd
