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

}  // namespace msd
