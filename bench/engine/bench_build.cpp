// BM_BuildBigScene: a tiny scene file whose [[generate]] table asks for hundreds of thousands
// to millions of masses, from its text to a ScenePlayer and 512 samples of Process(): what
// the fuzz harness tests/fuzz/fuzz_scene_toml.cpp runs, whose hang bound is 1 s of CPU
// (issue 11; docs/reliability.md, "Big scenes"). Each repetition is one build from a fresh text.
// Usage: bench_build --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

void Build(benchmark::State& state, const std::string& text) {
  for (auto _ : state) {
    SceneDef def = LoadSceneText(text, "big.toml");
    ScenePlayer player(std::make_shared<const Scene>(std::move(def)), 48000, 64);
    std::vector<float> out(64 * static_cast<std::size_t>(player.Channels()));
    for (int done = 0; done < 512; done += 64) player.Process({}, out, 64);
    benchmark::DoNotOptimize(out.data());
  }
}

// The fuzz input timeout-d88824e7…: a 6-D grid of 86,931 x 5 masses, no links.
void BM_BuildBigScene_Grid6D(benchmark::State& state) {
  Build(state, "[model]\ndims = 6\n[[generate]]\ntype = \"grid\"\nrows =86931\n");
}
void BM_BuildBigScene_Chain(benchmark::State& state) {
  const std::string links = state.range(1) ? "link = { stiffness = 0.1 }\n" : "";
  Build(state, "[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\ncount = " +
                   std::to_string(state.range(0)) + "\n" + links);
  state.counters["masses"] = static_cast<double>(state.range(0));
}

BENCHMARK(BM_BuildBigScene_Grid6D)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_BuildBigScene_Chain)
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Args({4000000, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace msd

BENCHMARK_MAIN();
