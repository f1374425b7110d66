// ns per element-update of a chain of series links (the Maxwell element, perspective 6.2,
// engine/series_link.h): the chain of bench_engine.cpp's MakeChain with every link of kind
// series, K = 0.3, D = 30 (tau = D / K = 100 ticks). Names: series/chain/PRECISION/dDIMS/
// msd/ELEMENTS; read them beside general/chain/... of the same run, the plain links through
// the same general kernel.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "engine/mass_def.h"
#include "engine/model.h"

namespace msd::bench {

template <typename S>
void StepSeriesChain(benchmark::State& state, int dims, int elements) {
  const int n = std::max(3, (elements + 1) / 2);
  Model<S> m(dims);
  m.Reserve(n, n - 1);
  for (int i = 0; i < n; ++i) {
    MassDef def;
    def.mobile = i != 0 && i != n - 1;
    def.position.assign(static_cast<size_t>(dims), 0.0);
    def.position[0] = i;
    m.AddMass(def);
  }
  for (int i = 0; i + 1 < n; ++i) {
    LinkDef def;
    def.mass1 = i;
    def.mass2 = i + 1;
    def.kind = LinkKind::kSeries;
    def.stiffness = 0.3;
    def.damping = 30.0;
    m.AddLink(def);
  }
  for (int i = 1; i + 1 < n; ++i)
    for (int a = 0; a < dims; ++a) m.SetSpeed(i, a, S(0.01 * ((i * 7 + a * 3) % 11 - 5)));
  m.Run(8);
  const double updates = m.MassCount() + m.LinkCount();
  for (auto _ : state) {
    m.Step();
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(m.Masses().Position(m.MassCount() / 2, 0));
  state.counters["elements"] = updates;
  state.counters["ns_per_elem"] = benchmark::Counter(
      updates * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (m.GuardEvents() != 0) state.SkipWithError("the guard fired: the scene is unstable");
}

void RegisterSeries() {
  for (bool isDouble : {false, true})
    for (int dims : {1, 2, 3, 13})
      for (int n : {100, 10000, 1000000}) {
        const std::string name = std::string("series/chain/") + (isDouble ? "f64" : "f32") + "/d" +
                                 std::to_string(dims) + "/msd/" + std::to_string(n);
        benchmark::internal::Benchmark* b =
            isDouble ? benchmark::RegisterBenchmark(name.c_str(), StepSeriesChain<double>, dims, n)
                     : benchmark::RegisterBenchmark(name.c_str(), StepSeriesChain<float>, dims, n);
        b->Unit(benchmark::kMicrosecond);
        b->MinTime(n >= 1000000 ? 0.05 : 0.1);
      }
}

}  // namespace msd::bench
