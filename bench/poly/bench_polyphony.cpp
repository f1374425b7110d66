// [scene] polyphony = 32 on a 3-D model of 199 elements (an 8 x 9 grid: 72 masses, 127
// links, border fixed, under tension), struck, at 48 kHz in 64-frame blocks through
// ScenePlayer::Process (the path of render, play and a plugin). The argument is how many
// copies sound (held notes); the rest are free and not ticked. The counter `core` is the
// block's CPU time over its real time (64 / 48000 s): ≤ 0.5 is the issue's target at 32.
//
// BM_Polyphony32 runs the default layout (wide where the model allows: engine/wide_model.h).
// BM_Layout/{wide,loop}/N compare, in one run, the copies laid out wide against the loop over
// copies (Polyphony with PolyphonyLayout::kLoop), 64 frames of Polyphony::Frame a block.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "engine/denormals.h"
#include "instruments/play/polyphony.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace {

constexpr double kRate = 48000;
constexpr int kFrames = 64;

constexpr const char* kScene = R"(
[scene]
polyphony = 32
[model]
dims = 3
tick_rate = "audio"
[[generate]]
type = "grid"
name = "plate"
rows = 8
cols = 9
spacing = [1, 1]
fixed_border = true
link = { name = "plate", frequency_hz = 1500, rest_length = 0.5, decay_s = 2 }
[[note]]
type = "strike"
mass = 20
axis = "z"
hammer_mass = 2
stiffness = 0.05
speed = 300
contact = 1
[[listen]]
mass = 30
axis = "z"
gain = 16
)";

void BM_Polyphony32(benchmark::State& state) {
  msd::ScopedFlushDenormals flush;
  auto scene = std::make_shared<const msd::Scene>(msd::LoadSceneText(kScene, "bench.toml", kRate));
  msd::ScenePlayer player(scene, kRate, kFrames);
  const int sounding = static_cast<int>(state.range(0));
  std::vector<msd::MidiMessage> notes;
  for (int i = 0; i < sounding; ++i)
    notes.push_back({0, 0x90, static_cast<std::uint8_t>(36 + i), 100});
  std::vector<float> out(kFrames);
  player.Process(notes, out, kFrames);
  for (int i = 0; i < 10; ++i) player.Process({}, out, kFrames);  // the hammers fly off
  for (auto _ : state) {
    player.Process({}, out, kFrames);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["core"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames / kRate,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["s_per_copy_block"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * (sounding > 0 ? sounding : 1),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Polyphony32)->Arg(0)->Arg(1)->Arg(8)->Arg(32)->Unit(benchmark::kMicrosecond);

void Layout(benchmark::State& state, msd::PolyphonyLayout layout) {
  msd::ScopedFlushDenormals flush;
  const msd::SceneDef def = msd::LoadSceneText(kScene, "bench.toml", kRate);
  msd::Polyphony poly(def, kRate, layout);
  if ((layout == msd::PolyphonyLayout::kAuto) != poly.Wide()) {
    state.SkipWithError(poly.LayoutNote().c_str());
    return;
  }
  const int sounding = static_cast<int>(state.range(0));
  for (int i = 0; i < sounding; ++i) poly.NoteOn(36 + i, 100);
  float frame[1];
  auto block = [&] {
    for (int f = 0; f < kFrames; ++f) {
      frame[0] = 0.0f;
      poly.Frame(frame, 1);
      benchmark::DoNotOptimize(frame[0]);
    }
  };
  for (int i = 0; i < 10; ++i) block();  // the hammers fly off
  for (auto _ : state) block();
  state.counters["core"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames / kRate,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["s_per_copy_block"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * (sounding > 0 ? sounding : 1),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(Layout, wide, msd::PolyphonyLayout::kAuto)
    ->Arg(0)
    ->Arg(1)
    ->Arg(8)
    ->Arg(16)
    ->Arg(17)
    ->Arg(32)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Layout, loop, msd::PolyphonyLayout::kLoop)
    ->Arg(0)
    ->Arg(1)
    ->Arg(8)
    ->Arg(16)
    ->Arg(17)
    ->Arg(32)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
