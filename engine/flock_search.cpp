// FlockSearch: the k nearest visible birds of every bird, through a uniform grid
// (engine/flock.h; docs/design.md, "The flock").
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/flock.h"

namespace msd {

template <typename S>
void FlockSearch<S>::Size(int birds, int dims, int neighbours, double fieldOfViewDegrees,
                          double range) {
  birds_ = std::max(0, birds);
  n_ = 0;
  dims_ = dims;
  k_ = std::clamp(neighbours, 1, kMaxFlockNeighbours);
  gridAxes_ = std::min(dims, 3);
  // About two birds a cell: a bird's k nearest (k <= 16) are then mostly within two rings.
  const double perAxis = std::pow(std::max(1.0, birds_ / 2.0), 1.0 / gridAxes_);
  cellsPerAxis_ = std::max(1, static_cast<int>(perAxis));
  int cells = 1;
  for (int a = 0; a < gridAxes_; ++a) cells *= cellsPerAxis_;
  const double fov = std::clamp(fieldOfViewDegrees, 0.0, 360.0);
  seesAll_ = fov >= 360.0;
  cosHalf_ = static_cast<S>(std::cos(fov * 0.5 * 3.14159265358979323846 / 180.0));
  range_ = static_cast<S>(range > 0 ? range : 0.0);
  cellStart_.assign(static_cast<size_t>(cells) + 1, 0);
  cellOf_.assign(birds_, 0);
  order_.assign(birds_, 0);
  chosen_.assign(static_cast<size_t>(birds_) * k_, -1);
  count_.assign(birds_, 0);
  hNorm_.assign(birds_, S(0));
}

template <typename S>
bool FlockSearch<S>::Chose(int bird, int other) const {
  const int* c = Chosen(bird);
  for (int i = 0; i < ChosenCount(bird); ++i)
    if (c[i] == other) return true;
  return false;
}

template <typename S>
void FlockSearch<S>::BuildGrid(const S* pos) noexcept {
  const int C = cellsPerAxis_;
  S hi[3];
  for (int a = 0; a < gridAxes_; ++a) {
    lo_[a] = std::numeric_limits<S>::infinity();
    hi[a] = -std::numeric_limits<S>::infinity();
  }
  for (int i = 0; i < n_; ++i)
    for (int a = 0; a < gridAxes_; ++a) {
      const S x = pos[static_cast<size_t>(i) * dims_ + a];
      if (x < lo_[a]) lo_[a] = x;
      if (x > hi[a]) hi[a] = x;
    }
  S widest = 0;
  for (int a = 0; a < gridAxes_; ++a) {
    const S extent = hi[a] - lo_[a];
    if (extent > S(0) && std::isfinite(extent)) {
      cells_[a] = C;
      size_[a] = extent / static_cast<S>(C);
      inv_[a] = S(1) / size_[a];
    } else {  // one plane (or no finite position): one cell on this axis
      cells_[a] = 1;
      size_[a] = S(1);
      inv_[a] = S(0);
      if (!std::isfinite(lo_[a])) lo_[a] = S(0);
    }
    widest = std::max({widest, std::abs(lo_[a]), std::abs(hi[a])});
  }
  for (int a = gridAxes_; a < 3; ++a) cells_[a] = 1, size_[a] = S(1), inv_[a] = S(0), lo_[a] = 0;
  // A bound is lowered by this much: the cells' edges are computed, so a bird assigned by
  // rounding to the next cell may lie a few ulps inside the edge the bound assumes.
  margin_ = std::numeric_limits<S>::epsilon() * S(64) * (widest + S(1));
  const int total = cells_[0] * cells_[1] * cells_[2];
  std::fill(cellStart_.begin(), cellStart_.begin() + total + 1, 0);
  for (int i = 0; i < n_; ++i) {
    int cell = 0, stride = 1;
    for (int a = 0; a < gridAxes_; ++a) {
      const S t = (pos[static_cast<size_t>(i) * dims_ + a] - lo_[a]) * inv_[a];
      const int c = t >= S(0)
                        ? (t < static_cast<S>(cells_[a]) ? static_cast<int>(t) : cells_[a] - 1)
                        : 0;  // NaN lands in 0
      cell += c * stride;
      stride *= cells_[a];
    }
    cellOf_[i] = cell;
    ++cellStart_[static_cast<size_t>(cell) + 1];
  }
  for (int c = 0; c < total; ++c) cellStart_[c + 1] += cellStart_[c];
  // Counting sort: cellStart_[c] runs up to the end of cell c while filling, then back.
  for (int i = 0; i < n_; ++i) order_[static_cast<size_t>(cellStart_[cellOf_[i]]++)] = i;
  for (int c = total; c > 0; --c) cellStart_[c] = cellStart_[c - 1];
  cellStart_[0] = 0;
}

template <typename S>
void FlockSearch<S>::Find(int n, const S* pos, const S* heading) noexcept {
  n_ = std::clamp(n, 0, birds_);
  visited_ = 0;
  for (int i = 0; i < n_; ++i) {
    S sq = 0;
    for (int a = 0; a < dims_; ++a) {
      const S h = heading[static_cast<size_t>(i) * dims_ + a];
      sq += h * h;
    }
    hNorm_[i] = std::sqrt(sq);
  }
  BuildGrid(pos);
  for (int i = 0; i < n_; ++i) Nearest(i, pos, heading);
}

template <typename S>
void FlockSearch<S>::Nearest(int i, const S* pos, const S* heading) noexcept {
  const S* p = pos + static_cast<size_t>(i) * dims_;
  const S* h = heading + static_cast<size_t>(i) * dims_;
  const S range2 = range_ * range_;
  S bestD[kMaxFlockNeighbours];
  int* best = &chosen_[static_cast<size_t>(i) * k_];
  int found = 0;
  auto offer = [&](int j) {
    S r[64];  // kMaxDims is 32
    S d2 = 0;
    const S* q = pos + static_cast<size_t>(j) * dims_;
    for (int a = 0; a < dims_; ++a) {
      r[a] = q[a] - p[a];
      d2 += r[a] * r[a];
    }
    if (range_ > S(0) && d2 > range2) return;
    if (found == k_ && (d2 > bestD[k_ - 1] || (d2 == bestD[k_ - 1] && j > best[k_ - 1]))) return;
    if (!FlockSees(h, hNorm_[i], r, d2, dims_, cosHalf_, seesAll_)) return;
    int at = found < k_ ? found++ : k_ - 1;  // the last place, then sifted up
    while (at > 0 && (d2 < bestD[at - 1] || (d2 == bestD[at - 1] && j < best[at - 1]))) {
      bestD[at] = bestD[at - 1];
      best[at] = best[at - 1];
      --at;
    }
    bestD[at] = d2;
    best[at] = j;
  };
  // The bird's cell, per axis.
  int c[3] = {0, 0, 0};
  {
    int cell = cellOf_[i];
    for (int a = 0; a < 3; ++a) {
      c[a] = cell % cells_[a];
      cell /= cells_[a];
    }
  }
  auto visit = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= cells_[0] || y >= cells_[1] || z >= cells_[2]) return;
    const int cell = x + cells_[0] * (y + cells_[1] * z);
    ++visited_;
    for (int s = cellStart_[cell]; s < cellStart_[cell + 1]; ++s)
      if (const int j = order_[s]; j != i) offer(j);
  };
  for (int r = 0;; ++r) {
    // The shell of cells at Chebyshev distance r from the bird's (within the grid): on the
    // axes the grid does not span (cells_ = 1), only offset 0 exists.
    const int rx = cells_[0] > 1 ? r : 0, ry = cells_[1] > 1 ? r : 0, rz = cells_[2] > 1 ? r : 0;
    if (r == 0) {
      visit(c[0], c[1], c[2]);
    } else if (rx == r || ry == r || rz == r) {
      for (int dx = -rx; dx <= rx; ++dx)
        for (int dy = -ry; dy <= ry; ++dy) {
          const bool face =
              (rx == r && (dx == -r || dx == r)) || (ry == r && (dy == -r || dy == r));
          if (face) {
            for (int dz = -rz; dz <= rz; ++dz) visit(c[0] + dx, c[1] + dy, c[2] + dz);
          } else if (rz == r) {  // inside the x-y square: the two z faces only
            visit(c[0] + dx, c[1] + dy, c[2] - r);
            visit(c[0] + dx, c[1] + dy, c[2] + r);
          }
        }
    }
    // The nearest any bird outside the rings examined can be: the distance to the block's
    // nearest inner edge, on the grid's axes (a lower bound of the full distance).
    S bound = std::numeric_limits<S>::infinity();
    bool more = false;
    for (int a = 0; a < gridAxes_; ++a) {
      if (c[a] - r > 0) {
        bound = std::min(bound, p[a] - (lo_[a] + static_cast<S>(c[a] - r) * size_[a]));
        more = true;
      }
      if (c[a] + r < cells_[a] - 1) {
        bound = std::min(bound, lo_[a] + static_cast<S>(c[a] + r + 1) * size_[a] - p[a]);
        more = true;
      }
    }
    if (!more) break;  // every cell examined
    bound -= margin_;
    if (bound > S(0)) {
      const S bound2 = bound * bound;
      if (range_ > S(0) && bound2 > range2) break;  // nothing unexamined is in sight
      if (found == k_ && bestD[k_ - 1] < bound2) break;
    }
  }
  count_[i] = found;
}

template class FlockSearch<float>;
template class FlockSearch<double>;

}  // namespace msd
