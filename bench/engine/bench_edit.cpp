// What a run-time edit costs the tick that follows it (issue 6, "editing stays cheap"). An
// edit that changes a link's kernel group (here P set on a link, toggled 1 <-> 2) marks the
// compiled plan dirty; the next Step rebuilds it in place, allocation-free within the
// reserved capacity. Compared with a plain tick of the same scene, in the same run.
#include <benchmark/benchmark.h>

#include "bench/engine/scenes.h"

namespace {

using msd::IntegratorKind;
using msd::Model;

void BM_Tick(benchmark::State& state) {
  Model<float> m =
      msd::bench::MakeChain<float>(2, static_cast<int>(state.range(0)), IntegratorKind::kMsd);
  for (auto _ : state) m.Step();
  benchmark::DoNotOptimize(m.Masses().Position(1, 0));
}

void BM_TickAfterEdit(benchmark::State& state) {
  Model<float> m =
      msd::bench::MakeChain<float>(2, static_cast<int>(state.range(0)), IntegratorKind::kMsd);
  float power = 1.0f;
  for (auto _ : state) {
    power = power == 1.0f ? 2.0f : 1.0f;  // moves link 0 between the linear and general groups
    m.SetPower(0, power);
    m.Step();
  }
  benchmark::DoNotOptimize(m.Masses().Position(1, 0));
}

BENCHMARK(BM_Tick)->RangeMultiplier(10)->Range(100, 100000);
BENCHMARK(BM_TickAfterEdit)->RangeMultiplier(10)->Range(100, 100000);

}  // namespace

BENCHMARK_MAIN();
