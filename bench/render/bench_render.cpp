// Offline render speed of each bundled instrument: seconds of audio per second of CPU,
// through the same callback path as live play (issue 4: at least 100x real time).
// Loading the scene and its sound file is left out of the timing.
#include <benchmark/benchmark.h>

#include "fileformats/midi_file.h"
#include "instruments/scene/scene.h"
#include "render/offline_render.h"

namespace {

void BM_Render(benchmark::State& state, const char* preset) {
  auto scene = msd::LoadScene(preset);
  msd::render::OfflineRenderOptions o;
  o.seconds = 8.0;
  o.sampleRate = 48000.0;
  o.blockFrames = 256;
  if (!scene->Def().demoMidi.empty()) o.midi = msd::render::ReadMidiFile(scene->Def().demoMidi);
  for (auto _ : state) {
    state.PauseTiming();
    msd::ScenePlayer player(scene, o.sampleRate, o.blockFrames);  // loads and resamples sounds
    state.ResumeTiming();
    auto r = msd::render::RenderOffline(player, o);
    benchmark::DoNotOptimize(r.interleaved.data());
  }
  // Audio seconds rendered per CPU second: the real-time factor.
  state.counters["x_realtime"] = benchmark::Counter(
      o.seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Render, additive, "additive")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Render, granular, "granular")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Render, scale13, "scale13")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Render, sine, "sine")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
