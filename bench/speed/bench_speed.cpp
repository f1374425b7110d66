// Issue 29, one model at the audio rate: ns per element-update (tick time over masses + links)
// and the share of real time at 48 kHz, for the 3-D struck plate (a `grid` generator of
// SIDE x SIDE masses in the x-y plane, border fixed, links under tension, moving across the
// plane) and the `membrane` preset, in the old scattering kernels and the new gathered layout
// (Model::SetGatherLayout) in one binary, so their ratio is measured in one run.
//
//   plate/LAYOUT/SIDE            LAYOUT 0: scattering (the kernels before issue 29), 1: gathered
//   threads/N/SIDE               gathered, N threads (engine/tick_threads.h)
//   membrane/LAYOUT/GROUND       the preset with its ground damping (1) or with it set to 0
//
// Each iteration is one 64-sample block of ticks. Counters: ns_per_elem, elements, and
// x_realtime = tick time x 48000 (1 = the whole of one core's real time at 48 kHz).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "engine/denormals.h"
#include "engine/model.h"
#include "engine/tick_threads.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"

namespace {

constexpr double kRate = 48000;
constexpr int kBlock = 64;

std::string PlateScene(int side) {
  const std::string n = std::to_string(side);
  return "[model]\ndims = 3\ntick_rate = \"audio\"\n[[generate]]\ntype = \"grid\"\n"
         "name = \"plate\"\nrows = " +
         n + "\ncols = " + n +
         "\nspacing = [1, 1]\nfixed_border = true\n"
         "link = { name = \"plate\", frequency_hz = 1500, rest_length = 0.5, decay_s = 2 }\n";
}

msd::Model<double> Build(const msd::SceneDef& def) {
  msd::Model<double> model = msd::BuildSceneModel<double>(def, def.integrator, def.substeps);
  // Struck: the middle masses thrown across the plane, so every link moves.
  for (int i = model.MassCount() / 3; i < model.MassCount() / 2; i += 7) model.SetSpeed(i, 2, 0.01);
  return model;
}

void Tick(benchmark::State& state, msd::Model<double>& model) {
  const msd::ScopedFlushDenormals flush;
  for (int i = 0; i < 480; ++i) model.StepFlushed();  // 10 ms in
  for (auto _ : state) {
    for (int t = 0; t < kBlock; ++t) model.StepFlushed();
    benchmark::DoNotOptimize(model.Position(0, 2));
  }
  const double elements = model.MassCount() + model.LinkCount();
  const double ticks = static_cast<double>(state.iterations()) * kBlock;
  state.counters["elements"] = elements;
  state.counters["ns_per_elem"] = benchmark::Counter(
      ticks * elements * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["x_realtime"] =
      benchmark::Counter(ticks / kRate, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Plate(benchmark::State& state) {
  msd::Model<double> model = Build(msd::LoadSceneText(PlateScene(state.range(1)), "plate.toml"));
  model.SetGatherLayout(state.range(0) ? msd::GatherLayout::kOn : msd::GatherLayout::kOff);
  Tick(state, model);
}
BENCHMARK(BM_Plate)
    ->Name("plate")
    ->ArgsProduct({{0, 1}, {8, 16, 32, 64}})
    ->Unit(benchmark::kMicrosecond);

void BM_Threads(benchmark::State& state) {
  msd::TickThreads pool(static_cast<int>(state.range(0)));
  msd::Model<double> model = Build(msd::LoadSceneText(PlateScene(state.range(1)), "plate.toml"));
  model.SetGatherLayout(msd::GatherLayout::kOn);
  model.SetThreads(&pool);
  model.SetMinThreadedElements(0);  // the plot shows where two threads start to pay
  if (model.ThreadsUsed() != pool.Count()) {
    state.SkipWithError("under Model::kMinThreadedElements: ticked on one thread");
    return;
  }
  Tick(state, model);
}
// 3 SIDE^2 - 2 SIDE elements: 19 -> 1,045, 64 -> 12,160, 183 -> 100,101.
BENCHMARK(BM_Threads)
    ->Name("threads")
    ->ArgsProduct({{1, 2}, {19, 26, 37, 52, 64, 74, 104, 130, 183}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_Membrane(benchmark::State& state) {
  msd::Model<double> model =
      Build(msd::LoadSceneFile(std::string(MSD_PRESETS) + "/membrane/membrane.toml", kRate));
  if (state.range(1) == 0)
    for (int l = 0; l < model.LinkCount(); ++l) model.SetGroundDamping(l, 0.0);
  model.SetGatherLayout(state.range(0) ? msd::GatherLayout::kOn : msd::GatherLayout::kOff);
  Tick(state, model);
}
BENCHMARK(BM_Membrane)
    ->Name("membrane")
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
