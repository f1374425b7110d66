// The flock's cost per tick (perspective 6.2, engine/flock.h): a whole Step of a flock of N
// birds (relink through the grid, then the links and masses), the report's rule and boids,
// in 2-D and 3-D, with a field of view of 200 degrees and 3 neighbours (the scene's
// defaults but the field). Names: flock/RULE/dDIMS/BIRDS. Beside them, search/brute/dDIMS/BIRDS
// is the brute-force choice of tests/engine/flock_reference.h on the same birds (O(N^2)), and
// search/grid/dDIMS/BIRDS the grid's choice alone. Counters: links made per tick, and the
// grid cells visited per bird.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "engine/model.h"
#include "instruments/scene/flock_generator.h"
#include "tests/engine/flock_reference.h"

namespace msd::bench {
namespace {

FlockDef Rule(bool boids) {
  FlockDef def;
  def.rule = boids ? FlockDef::Rule::kBoids : FlockDef::Rule::kNearest;
  def.neighbours = 3;
  def.fieldOfViewDegrees = 200;
  def.stiffness = 0.001;
  def.damping = 0.01;
  def.restLength = 0.05;
  if (boids) def.cohesion = 0.0005, def.alignment = 0.01, def.separation = 0.00002;
  return def;
}

void Birds(int dims, int n, std::vector<double>& pos, std::vector<double>& speed) {
  PlaceFlock(n, dims, std::vector<double>(dims, -1.0), std::vector<double>(dims, 1.0), 0.002, 1,
             pos, speed);
}

void StepFlock(benchmark::State& state, int dims, int n, bool boids) {
  std::vector<double> pos, speed;
  Birds(dims, n, pos, speed);
  Model<double> m(dims);
  m.Reserve(n, 0);
  std::vector<int> birds;
  for (int i = 0; i < n; ++i) {
    MassDef def;
    def.position.assign(pos.begin() + i * dims, pos.begin() + (i + 1) * dims);
    birds.push_back(m.AddMass(def));
    for (int a = 0; a < dims; ++a) m.SetSpeed(i, a, speed[static_cast<size_t>(i) * dims + a]);
  }
  m.SetFlock(Rule(boids), birds, "flock");
  m.Run(20);
  double links = 0, visited = 0, ticks = 0;
  for (auto _ : state) {
    m.Step();
    benchmark::ClobberMemory();
    links += m.FlockLinkCount();
    visited += static_cast<double>(m.Flock().search.CellsVisited());
    ++ticks;
  }
  benchmark::DoNotOptimize(m.Position(n / 2, 0));
  state.counters["links"] = links / ticks;
  state.counters["cells_per_bird"] = visited / ticks / n;
  if (m.GuardEvents() != 0) state.SkipWithError("the guard fired");
}

void Search(benchmark::State& state, int dims, int n, bool brute) {
  std::vector<double> pos, speed;
  Birds(dims, n, pos, speed);
  FlockSearch<double> search;
  search.Size(n, dims, 3, 200, 0);
  for (auto _ : state) {
    if (brute) {
      auto chosen = test::BruteForceNeighbours(pos, speed, dims, 3, 200);
      benchmark::DoNotOptimize(chosen.data());
    } else {
      search.Find(n, pos.data(), speed.data());
      benchmark::DoNotOptimize(search.Chosen(0));
    }
  }
}

}  // namespace
}  // namespace msd::bench

int main(int argc, char** argv) {
  using namespace msd::bench;
  for (int dims : {2, 3})
    for (int n : {100, 1000, 10000}) {
      const std::string tail = "/d" + std::to_string(dims) + "/" + std::to_string(n);
      for (bool boids : {false, true})
        benchmark::RegisterBenchmark(((boids ? "flock/boids" : "flock/nearest") + tail).c_str(),
                                     StepFlock, dims, n, boids)
            ->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("search/grid" + tail).c_str(), Search, dims, n, false)
          ->Unit(benchmark::kMicrosecond);
      if (n <= 1000)  // 10,000 birds by brute force take seconds a tick
        benchmark::RegisterBenchmark(("search/brute" + tail).c_str(), Search, dims, n, true)
            ->Unit(benchmark::kMicrosecond);
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
