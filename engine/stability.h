// Stability of the report's scheme at load time (docs/design.md, "Stability").
//
// A mass on a spring K and damper D to ground, x[n+1] = 2x[n] - x[n-1] - (K x[n] +
// D (x[n] - x[n-1])) / M, has the characteristic polynomial z^2 - (2 - K/M - D/M) z +
// (1 - D/M). Jury's conditions give 0 <= D/M < 2 and K/M + 2 D/M < 4. Over all of a
// mass's links, ΣK and ΣD (ground damping D2 included) stand for K and D.
#pragma once

#include <string>
#include <vector>

#include "engine/model.h"

namespace msd {

struct StabilityWarning {
  int mass;          // index
  double margin;     // ΣK/M + 2ΣD/M; unstable at 4 and above
  std::string text;  // one line naming the mass and its links
};

template <typename S>
std::vector<StabilityWarning> CheckStability(const Model<S>& model);

// The same check summed up as one line a link group (the links of one name; unnamed links are
// one group) that touches an unstable mass: how many masses, the first, and the largest stable
// stiffness of the group at this rate. Scaling the group's K by s moves a mass's margin to
// s ΣK_g/M + (the rest), so the largest stable s is min over its masses of
// (4 - rest) / (ΣK_g/M); with `tickRate` > 0 (ticks per second) that K is also given as
// frequency_hz for the group's first mass (engine/tuning.h, FrequencyForStiffness).
template <typename S>
std::vector<std::string> SummariseStability(const Model<S>& model, double tickRate);

}  // namespace msd
