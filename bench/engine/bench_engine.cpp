// ns per element-update (a mass or a link, per tick) of Model::Step for a chain, a 2-D grid
// and a random graph; sizes 10 to 10^6 elements; dims 1, 2, 3, 13; float and double; each
// integrator. Names: step/TOPOLOGY/PRECISION/dDIMS/INTEGRATOR/ELEMENTS, and
// general/... for the same scenes forced through the general kernels
// (ModelDebug::SetSpecialisedKernels). series/... (bench_series.cpp): a chain of series links. The
// counter ns_per_elem is the figure to read. docs/performance-engine.md has the filters.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/engine/scenes.h"
#include "engine/integrator_names.h"
#include "engine/model_debug.h"

namespace msd::bench {
namespace {

template <typename S>
void StepScene(benchmark::State& state, Topology topology, int dims, int elements,
               IntegratorKind integrator, bool specialised) {
  Model<S> m = MakeScene<S>(topology, dims, elements, integrator);
  msd::ModelDebug::SetSpecialisedKernels(m, specialised);
  m.Run(8);  // settle caches and the first tick's branches
  const double updates = m.MassCount() + m.LinkCount();
  for (auto _ : state) {
    m.Step();
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(m.Masses().Position(m.MassCount() / 2, 0));
  state.counters["elements"] = updates;
  // elapsed / (iterations * updates * 1e-9) = ns per element-update
  state.counters["ns_per_elem"] = benchmark::Counter(
      updates * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (m.GuardEvents() != 0) state.SkipWithError("the guard fired: the scene is unstable");
}

void Register(const char* prefix, bool specialised, Topology t, bool isDouble, int dims,
              IntegratorKind integrator, int elements) {
  const std::string name = std::string(prefix) + "/" + std::string(TopologyName(t)) + "/" +
                           (isDouble ? "f64" : "f32") + "/d" + std::to_string(dims) + "/" +
                           std::string(msd::IntegratorName(integrator)) + "/" +
                           std::to_string(elements);
  benchmark::internal::Benchmark* b =
      isDouble ? benchmark::RegisterBenchmark(name.c_str(), StepScene<double>, t, dims, elements,
                                              integrator, specialised)
               : benchmark::RegisterBenchmark(name.c_str(), StepScene<float>, t, dims, elements,
                                              integrator, specialised);
  b->Unit(benchmark::kMicrosecond);
  b->MinTime(elements >= 1000000 ? 0.05 : 0.1);
}

void RegisterAll() {
  const Topology topologies[] = {Topology::kChain, Topology::kGrid, Topology::kRandom};
  const int dimsList[] = {1, 2, 3, 13};
  const IntegratorKind integrators[] = {IntegratorKind::kMsd, IntegratorKind::kCentredDamping,
                                        IntegratorKind::kSymplecticEuler,
                                        IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4};
  const int sizes[] = {10, 100, 1000, 10000, 100000, 1000000};
  for (bool isDouble : {false, true})
    for (Topology t : topologies)
      for (int dims : dimsList) {
        if (t == Topology::kGrid && dims < 2) continue;
        for (IntegratorKind k : integrators)
          for (int n : sizes) {
            // 13-D at 10^6 elements only for the reference scheme: the other integrators'
            // scratch rows would need over half a gigabyte.
            if (dims == 13 && n == 1000000 && k != IntegratorKind::kMsd) continue;
            Register("step", true, t, isDouble, dims, k, n);
          }
        for (int n : {100, 10000, 1000000})
          Register("general", false, t, isDouble, dims, IntegratorKind::kMsd, n);
      }
}

}  // namespace
}  // namespace msd::bench

namespace msd::bench {
void RegisterSeries();  // bench_series.cpp
}  // namespace msd::bench

int main(int argc, char** argv) {
  msd::bench::RegisterAll();
  msd::bench::RegisterSeries();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
