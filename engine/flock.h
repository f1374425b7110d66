// The flock (perspective 6.2, "vol d'oiseaux"): oriented masses. At each tick each bird
// links to its `neighbours` nearest masses within its field of view, the heading being its
// velocity, and the links of the tick before are removed. A pair chosen from both sides is
// one link. docs/design.md ("The flock") states the algorithm; this file holds the choice of
// neighbours, Model (engine/flock.cpp) the links it makes.
//
// Real time: FlockSearch is sized once (Size, which allocates) and Find never allocates. A
// uniform grid over the first min(dims, 3) axes finds the neighbours: its cell count is fixed
// at Size (about one cell per two birds), its box follows the birds' bounding box at every
// tick. A bird searches rings of cells around its own, nearest first, and stops when no
// unexamined cell can hold a bird nearer than its k-th best.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace msd {

inline constexpr int kMaxFlockNeighbours = 16;

struct FlockDef {
  enum class Rule : std::uint8_t {
    kNearest,  // the report's: links to the nearest visible birds, nothing else
    kBoids,    // the same links, plus cohesion, alignment and separation forces
  };
  Rule rule = Rule::kNearest;
  int neighbours = 3;                 // 1..kMaxFlockNeighbours
  double fieldOfViewDegrees = 180.0;  // the whole angle around the heading, 0..360
  double range = 0.0;                 // sight distance; 0: unlimited
  double stiffness = 0.0, damping = 0.0, restLength = 0.0;  // of every flock link
  // kBoids: the weights of the three steering forces (model units, see docs/design.md).
  double cohesion = 0.0, alignment = 0.0, separation = 0.0;
  // kBoids: the separation's softening length eps (model units, > 0): the force away from a
  // bird at offset d is s·d/(|d|² + eps²), at most s/(2 eps), reached at |d| = eps.
  double separationSoftening = 1e-3;
};

// Whether a bird with heading `h` (dims values, |h| = hNorm) sees a bird at offset `r` from
// it (|r|^2 = d2). A bird with a zero heading sees all around; a bird at the same place is
// seen (it has no direction). On the edge of the field (angle = fov / 2) it is seen.
template <typename S>
inline bool FlockSees(const S* h, S hNorm, const S* r, S d2, int dims, S cosHalf,
                      bool seesAll) noexcept {
  if (seesAll || !(hNorm > S(0)) || !(d2 > S(0))) return true;
  S dot = 0;
  for (int a = 0; a < dims; ++a) dot += h[a] * r[a];
  return dot >= cosHalf * hNorm * std::sqrt(d2);
}

// The neighbour choice: for each of `birds` rows of positions and headings, the k nearest
// birds it sees, ordered by (distance, index): of two at the same distance, the lower index
// is chosen first (the documented tie rule).
template <typename S>
class FlockSearch {
 public:
  // Allocates: at load, off the audio thread.
  void Size(int birds, int dims, int neighbours, double fieldOfViewDegrees, double range);
  // Audio thread: `pos` and `heading` hold n x dims values, n at most the birds sized for
  // (fewer once birds were deleted). Never allocates.
  void Find(int n, const S* pos, const S* heading) noexcept;

  int Birds() const { return n_; }  // at the last Find
  int Neighbours() const { return k_; }
  int ChosenCount(int bird) const { return count_[static_cast<size_t>(bird)]; }
  const int* Chosen(int bird) const { return &chosen_[static_cast<size_t>(bird) * k_]; }
  bool Chose(int bird, int other) const;
  S CosHalf() const { return cosHalf_; }
  bool SeesAll() const { return seesAll_; }
  S Range() const { return range_; }
  // Cells per axis and the axes the grid spans (for tests and the design notes).
  int CellsPerAxis() const { return cellsPerAxis_; }
  int GridAxes() const { return gridAxes_; }
  // Cells visited at the last Find, summed over birds (a measure of the search's work).
  std::uint64_t CellsVisited() const { return visited_; }

 private:
  void BuildGrid(const S* pos) noexcept;
  void Nearest(int bird, const S* pos, const S* heading) noexcept;

  int birds_ = 0, n_ = 0, dims_ = 2, k_ = 3, gridAxes_ = 2, cellsPerAxis_ = 1;
  S cosHalf_ = 0, range_ = 0;
  bool seesAll_ = false;
  int cells_[3] = {1, 1, 1};  // this tick's cells per axis (1 on an axis of zero extent)
  S lo_[3] = {}, size_[3] = {}, inv_[3] = {}, margin_ = 0;
  std::vector<int> cellStart_;  // cellsPerAxis^gridAxes + 1 offsets into order_
  std::vector<int> cellOf_;     // each bird's cell
  std::vector<int> order_;      // birds sorted by cell
  std::vector<int> chosen_;     // birds x k
  std::vector<int> count_;      // birds
  std::vector<S> hNorm_;        // birds: |heading|
  std::uint64_t visited_ = 0;
};

extern template class FlockSearch<float>;
extern template class FlockSearch<double>;

// What a Model keeps of its flock (engine/flock.cpp); empty (inactive) without one.
template <typename S>
struct FlockState {
  bool active = false;
  FlockDef def;
  std::uint32_t linkNameId = 0;
  std::vector<int> birds;       // mass indices, in increasing order
  std::vector<S> pos, heading;  // gathered rows, birds x dims
  FlockSearch<S> search;
};

}  // namespace msd
