// A string of N masses between two grounds, written as a .mdl in memory the way MIMS writes
// one (springDamper K = 0.1, Z = 0.001, a force input and a position output): how long it
// takes to load (parse and build the player, no compile step) and to render one second at
// 48 kHz through the player's path. Run: build/bench/mdl/bench_mdl (docs/mdl.md, "Big models").
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "instruments/play/scene_player.h"
#include "instruments/scene/mdl_scene.h"
#include "render/default_note.h"
#include "render/offline_render.h"

namespace msd {
namespace {

std::string StringMdl(int n) {
  std::string t = "@K param 0.1\n@Z param 0.001\n@g0 ground 0.\n";
  for (int i = 0; i < n; ++i) t += "@m" + std::to_string(i) + " mass 1 0. 0.\n";
  t += "@g1 ground 0.\n@l0 springDamper @g0 @m0 K Z\n";
  for (int i = 1; i < n; ++i)
    t += "@l" + std::to_string(i) + " springDamper @m" + std::to_string(i - 1) + " @m" +
         std::to_string(i) + " K Z\n";
  t += "@l" + std::to_string(n) + " springDamper @m" + std::to_string(n - 1) + " @g1 K Z\n";
  t += "@in1 frcInput @m" + std::to_string(n / 7) + "\n@out1 posOutput @m" + std::to_string(n / 3) +
       "\n";
  return t;
}

// Parse, scene and player (its model built, its plan compiled): what `render` does before
// its first sample.
void BM_LoadMdlString(benchmark::State& state) {
  const std::string text = StringMdl(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto scene = std::make_shared<Scene>(SceneFromMdlText(text, "string.mdl", 48000));
    ScenePlayer player(scene, 48000, 256);
    benchmark::DoNotOptimize(player);
  }
  state.SetLabel(std::to_string(state.range(0)) + " masses");
}
BENCHMARK(BM_LoadMdlString)->Arg(1000)->Unit(benchmark::kMillisecond);

// The same string as one `string` macro line (docs/mdl.md, "Macros"), played and heard at
// points between its masses.
void BM_LoadMdlMacroString(benchmark::State& state) {
  const std::string text = "@s string " + std::to_string(state.range(0) + 2) +
                           " 1 0.1 0.001 0.\n@in1 frcInput [@s 0.14]\n@out1 posOutput [@s 0.33]\n";
  for (auto _ : state) {
    auto scene = std::make_shared<Scene>(SceneFromMdlText(text, "string.mdl", 48000));
    ScenePlayer player(scene, 48000, 256);
    benchmark::DoNotOptimize(player);
  }
  state.SetLabel(std::to_string(state.range(0)) + " mobile masses, one macro line");
}
BENCHMARK(BM_LoadMdlMacroString)->Arg(1000)->Unit(benchmark::kMillisecond);

// One second of sound (48,000 ticks) with the default note; "x real time" is 1 s over the
// time it took.
void BM_RenderMdlString(benchmark::State& state) {
  auto scene = std::make_shared<Scene>(
      SceneFromMdlText(StringMdl(static_cast<int>(state.range(0))), "string.mdl", 48000));
  render::OfflineRenderOptions ro;
  ro.seconds = 1.0;
  ro.sampleRate = 48000;
  ro.midi = render::DefaultNote(scene->Def());
  ScenePlayer player(scene, 48000, 256);
  for (auto _ : state) benchmark::DoNotOptimize(render::RenderOffline(player, ro));
  state.counters["x_real_time"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(state.range(0)) + " masses, 1 s at 48 kHz");
}
BENCHMARK(BM_RenderMdlString)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace msd

BENCHMARK_MAIN();
