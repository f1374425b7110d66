// Oscillator bank cost, reported as ns per partial per sample (issue 3: target <= 2 ns).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "synth/oscillator_bank.h"

namespace {

constexpr float kRate = 48000.0f;

// args: partials, block size, channels, glide (1 = amplitudes re-targeted every block).
void BM_OscillatorBank(benchmark::State& state) {
  const auto partials = static_cast<std::size_t>(state.range(0));
  const auto block = static_cast<std::size_t>(state.range(1));
  const int channels = static_cast<int>(state.range(2));
  const bool retarget = state.range(3) != 0;
  msd::synth::OscillatorBank bank(partials, channels);
  bank.Init(kRate);
  for (std::size_t i = 0; i < partials; ++i) {
    bank.SetFrequency(i, 20.0f + 19.0f * static_cast<float>(i));
    bank.SetAmplitude(i, 0.5f / static_cast<float>(partials));
    bank.SetPan(i, static_cast<float>(i % 11) / 10.0f);
  }
  std::vector<float> left(block), right(block);
  bank.ProcessBlock(left, right);
  float flip = 1.0f;
  for (auto _ : state) {
    if (retarget) {
      flip = -flip;
      for (std::size_t i = 0; i < partials; ++i) bank.SetAmplitude(i, flip * 0.3f / partials);
    }
    if (channels == 2) {
      bank.ProcessBlock(left, right);
    } else {
      bank.ProcessBlock(left);
    }
    benchmark::DoNotOptimize(left.data());
    benchmark::DoNotOptimize(right.data());
    benchmark::ClobberMemory();
  }
  const double work = static_cast<double>(partials) * static_cast<double>(block);
  state.counters["ns_per_partial_sample"] = benchmark::Counter(
      work, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_OscillatorBank)
    ->ArgNames({"partials", "block", "channels", "retarget"})
    ->Args({1024, 64, 1, 0})
    ->Args({1024, 64, 1, 1})
    ->Args({1024, 64, 2, 0})
    ->Args({1024, 512, 1, 0})
    ->Args({4096, 64, 1, 0});

}  // namespace
