// Oscillator bank cost, reported as ns per partial per sample (issue 3: target <= 2 ns).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "synth/oscillator_bank.h"

namespace {

constexpr float kRate = 48000.0f;

// args: partials, block size, channels, retarget (1 = every amplitude re-targeted every
// block, so the bank is always gliding), sounding (partials with a non-zero amplitude; the
// rest are skipped). The counter divides by all partials, sounding or not.
void BM_OscillatorBank(benchmark::State& state) {
  const auto partials = static_cast<std::size_t>(state.range(0));
  const auto block = static_cast<std::size_t>(state.range(1));
  const int channels = static_cast<int>(state.range(2));
  const bool retarget = state.range(3) != 0;
  const auto sounding = static_cast<std::size_t>(state.range(4));
  msd::synth::OscillatorBank bank(partials, channels);
  bank.Init(kRate);
  for (std::size_t i = 0; i < partials; ++i) {
    bank.SetFrequency(i, 20.0f + 19.0f * static_cast<float>(i));
    bank.SetAmplitude(i, i < sounding ? 0.5f / static_cast<float>(partials) : 0.0f);
    bank.SetPan(i, static_cast<float>(i % 11) / 10.0f);
  }
  std::vector<float> left(block), right(block);
  bank.ProcessBlock(left, right);
  float flip = 1.0f;
  for (auto _ : state) {
    if (retarget) {
      flip = -flip;
      for (std::size_t i = 0; i < sounding; ++i) bank.SetAmplitude(i, flip * 0.3f / partials);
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
    ->ArgNames({"partials", "block", "channels", "retarget", "sounding"})
    ->Args({1024, 64, 1, 0, 1024})
    ->Args({1024, 64, 1, 1, 1024})
    ->Args({1024, 64, 2, 0, 1024})
    ->Args({1024, 64, 2, 1, 1024})
    ->Args({1024, 512, 1, 0, 1024})
    ->Args({1024, 64, 1, 0, 128});

}  // namespace
