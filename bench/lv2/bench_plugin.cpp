// The plugin's cost beside the standalone callback's, in one run: per bundled preset, the
// plugin run through lilv (tests/lv2/lilv_test_host.h: the preset restored through its state
// and the worker, then run() in 64-frame blocks at 48 kHz) and the live host's callback
// (AudioEngine::Process, as bench/host) with the same MIDI: three notes held, then a note or
// a CC every block. "core_pct" is the thread's CPU time per block over the block's duration.
#include <benchmark/benchmark.h>

#include <time.h>

#include <memory>
#include <string>
#include <vector>

#include "host/audio_engine.h"
#include "tests/lv2/lilv_test_host.h"

namespace {

constexpr double kRate = 48000;
constexpr int kFrames = 64;

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// The MIDI of block `block`: what bench/host's callback gets too.
template <typename Send>
void BlockMidi(std::uint64_t block, Send send) {
  const std::uint8_t key = static_cast<std::uint8_t>(48 + block % 24);
  if (block % 8 == 0) send(0x90, key, 90);
  if (block % 8 == 4) send(0x80, static_cast<std::uint8_t>(key - 4), 0);
  if (block % 8 == 2) send(0xB0, 1, static_cast<std::uint8_t>(block % 128));
}

void BM_Plugin(benchmark::State& state, const std::string& preset) {
  static msd::lv2test::PluginWorld world(MSD_LV2_BUNDLE_DIR);
  msd::lv2test::TestInstance plugin(world, kRate, kFrames);
  plugin.Activate();
  plugin.RestorePreset(std::string(msd::lv2test::kNs) + "preset-" + preset);
  plugin.Settle();
  for (std::uint8_t n : {60, 64, 67}) plugin.QueueMidi(0, 0x90, n, 100);
  for (int i = 0; i < 750; ++i) plugin.Run(kFrames, nullptr, nullptr);
  std::uint64_t block = 0;
  const double cpu0 = ThreadCpuSeconds();
  for (auto _ : state) {
    BlockMidi(block, [&](std::uint8_t s, std::uint8_t a, std::uint8_t b) {
      plugin.QueueMidi(0, s, a, b);
    });
    plugin.Run(kFrames, nullptr, nullptr);
    ++block;
  }
  const double cpuPerBlock = (ThreadCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
  state.counters["core_pct"] = 100.0 * cpuPerBlock / (kFrames / kRate);
}

void BM_Standalone(benchmark::State& state, const std::string& preset) {
  msd::host::EngineConfig config;
  config.sampleRate = kRate;
  config.maxBlockFrames = kFrames;
  const std::string file =
      std::string(MSD_LV2_BUNDLE_DIR) + "/scenes/" + preset + "/" + preset + ".toml";
  auto player = std::make_unique<msd::ScenePlayer>(msd::LoadScene(file), kRate, kFrames);
  msd::host::AudioEngine engine(config, std::move(player));
  auto& midi = engine.AddMidiSource();
  std::vector<float> out(kFrames * 2);
  std::int64_t now = 0;
  const std::int64_t blockNs = static_cast<std::int64_t>(1e9 * kFrames / kRate);
  for (std::uint8_t n : {60, 64, 67}) midi.TryPush({0, 0x90, n, 100});
  for (int i = 0; i < 750; ++i) engine.Process(out.data(), kFrames, now += blockNs, false);
  std::uint64_t block = 0;
  const double cpu0 = ThreadCpuSeconds();
  for (auto _ : state) {
    BlockMidi(block, [&](std::uint8_t s, std::uint8_t a, std::uint8_t b) {
      midi.TryPush({now, s, a, b});
    });
    engine.Process(out.data(), kFrames, now += blockNs, false);
    benchmark::DoNotOptimize(out.data());
    ++block;
  }
  const double cpuPerBlock = (ThreadCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
  state.counters["core_pct"] = 100.0 * cpuPerBlock / (kFrames / kRate);
}

}  // namespace

// Interleaved per preset, so that both sides of a ratio see the same machine load.
#define MSD_PAIR(name)                                       \
  BENCHMARK_CAPTURE(BM_Standalone, name, std::string(#name)) \
      ->Repetitions(5)                                       \
      ->ReportAggregatesOnly(true)                           \
      ->MinTime(0.3);                                        \
  BENCHMARK_CAPTURE(BM_Plugin, name, std::string(#name))     \
      ->Repetitions(5)                                       \
      ->ReportAggregatesOnly(true)                           \
      ->MinTime(0.3)
MSD_PAIR(additive);
MSD_PAIR(granular);
MSD_PAIR(scale13);
MSD_PAIR(sine);

BENCHMARK_MAIN();
