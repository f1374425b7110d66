// The flock's neighbour choice by brute force (engine/flock.h): every bird against every
// other, the same visibility predicate, sorted by (distance, index). The grid search must
// give exactly this.
#pragma once

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "engine/flock.h"

namespace msd::test {

inline std::vector<std::vector<int>> BruteForceNeighbours(const std::vector<double>& pos,
                                                          const std::vector<double>& heading,
                                                          int dims, int k, double fovDegrees,
                                                          double range = 0.0) {
  const int n = static_cast<int>(pos.size()) / dims;
  const bool seesAll = fovDegrees >= 360.0;
  const double cosHalf = std::cos(fovDegrees * 0.5 * 3.14159265358979323846 / 180.0);
  std::vector<std::vector<int>> out(n);
  for (int i = 0; i < n; ++i) {
    const double* h = &heading[static_cast<size_t>(i) * dims];
    double hn = 0;
    for (int a = 0; a < dims; ++a) hn += h[a] * h[a];
    hn = std::sqrt(hn);
    std::vector<std::pair<double, int>> seen;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      double r[64], d2 = 0;
      for (int a = 0; a < dims; ++a) {
        r[a] = pos[static_cast<size_t>(j) * dims + a] - pos[static_cast<size_t>(i) * dims + a];
        d2 += r[a] * r[a];
      }
      if (range > 0 && d2 > range * range) continue;
      if (FlockSees(h, hn, r, d2, dims, cosHalf, seesAll)) seen.push_back({d2, j});
    }
    std::sort(seen.begin(), seen.end());
    for (int c = 0; c < k && c < static_cast<int>(seen.size()); ++c)
      out[i].push_back(seen[c].second);
  }
  return out;
}

// The links the pair rule makes from those choices: one per unordered pair.
inline std::set<std::pair<int, int>> PairsOf(const std::vector<std::vector<int>>& chosen) {
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < static_cast<int>(chosen.size()); ++i)
    for (int j : chosen[i]) pairs.insert({std::min(i, j), std::max(i, j)});
  return pairs;
}

}  // namespace msd::test
