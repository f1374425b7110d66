// Granular cost, reported as ns per active grain per sample (issue 3: target <= 5 ns with
// 256 grains).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "synth/granular.h"

namespace {

constexpr float kRate = 48000.0f;

// args: source channels, output channels. 8 heads; grains of 0.5 s at 64 grains/s per head
// keep the 256-grain pool full (8 * 64 * 0.5 = 256), so nearly all grains are active.
void BM_Granular(benchmark::State& state) {
  const int sourceChannels = static_cast<int>(state.range(0));
  const bool stereoOut = state.range(1) == 2;
  constexpr std::size_t kBlock = 64;
  const std::size_t frames = 10 * 48000;
  std::vector<float> source(frames * sourceChannels);
  for (std::size_t i = 0; i < source.size(); ++i)
    source[i] = std::sin(0.001f * static_cast<float>(i));
  msd::synth::Granular granular({.maxGrains = 256, .numHeads = 8, .seed = 7});
  granular.Init(kRate);
  granular.SetSource(source.data(), frames, sourceChannels);
  granular.SetGrainLength(0.5f);
  granular.SetDensity(64.0f);
  granular.SetPitch(1.25f);
  granular.SetPositionJitter(0.1f);
  granular.SetTimingJitter(0.2f);
  for (int h = 0; h < 8; ++h) {
    granular.SetHeadPosition(h, 0.1f * static_cast<float>(h));
    granular.SetHeadGain(h, 0.1f);
  }
  std::vector<float> left(kBlock), right(kBlock);
  for (int i = 0; i < 2000; ++i) granular.ProcessBlock(left);  // fill the pool
  double grainSamples = 0.0;
  for (auto _ : state) {
    grainSamples += static_cast<double>(granular.ActiveGrains()) * kBlock;
    if (stereoOut) {
      granular.ProcessBlock(left, right);
    } else {
      granular.ProcessBlock(left);
    }
    benchmark::DoNotOptimize(left.data());
    benchmark::DoNotOptimize(right.data());
    benchmark::ClobberMemory();
  }
  state.counters["active_grains"] = grainSamples / kBlock / static_cast<double>(state.iterations());
  state.counters["ns_per_grain_sample"] =
      benchmark::Counter(grainSamples, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Granular)->ArgNames({"source_ch", "out_ch"})->Args({1, 1})->Args({2, 2})->Args({1, 2});

}  // namespace
