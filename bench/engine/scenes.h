// Benchmark scenes for the engine: a chain, a 2-D grid and a random graph, built to a
// given number of elements (masses + links). Deterministic: same arguments, same model.
#pragma once

#include <string_view>

#include "engine/model.h"

namespace msd::bench {

enum class Topology { kChain, kGrid, kRandom };

std::string_view TopologyName(Topology t);

// A chain of mobile masses between two fixed ends, links between consecutive masses
// (created in order, so they form one stride-1 run), K = 0.3, D = 0.002 as the Faust string.
template <typename S>
Model<S> MakeChain(int dims, int elements, IntegratorKind integrator);

// A W x W net in the first two axes (dims >= 2), fixed border, all horizontal links
// created first, then all vertical ones. K = 0.3, D = 0.002.
template <typename S>
Model<S> MakeGrid(int dims, int elements, IntegratorKind integrator);

// N masses at random points of a cube, 2N links between random pairs, 1% fixed.
// K = 0.05, D = 0.005 keeps the mean degree of 4 well inside K/M + 2D/M < 4.
template <typename S>
Model<S> MakeRandomGraph(int dims, int elements, IntegratorKind integrator);

template <typename S>
Model<S> MakeScene(Topology t, int dims, int elements, IntegratorKind integrator) {
  switch (t) {
    case Topology::kChain:
      return MakeChain<S>(dims, elements, integrator);
    case Topology::kGrid:
      return MakeGrid<S>(dims, elements, integrator);
    default:
      return MakeRandomGraph<S>(dims, elements, integrator);
  }
}

}  // namespace msd::bench
