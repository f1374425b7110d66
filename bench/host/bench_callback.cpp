// The live callback's cost per bundled preset, run offline: AudioEngine::Process (MIDI from
// the queue, the scene, sanitising, the recorder's ring push) at 48 kHz in 64-frame blocks.
// "core_pct" is the time per block over the block's duration: the share of one core the
// preset takes while playing. A few notes are held, and a note or a CC arrives every block.
#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "host/audio_engine.h"
#include "host/recorder.h"
#include "host/snapshot_feed.h"

namespace {

constexpr double kRate = 48000;
constexpr int kFrames = 64;

// CPU time of this thread: on shared cores, wall time would count other programs' turns.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// withDisplay: the GUI's side of the audio thread's work, the snapshot published after each
// tick into the triple buffer (host/snapshot_feed.h), as `play --gui` sets it up.
void BM_Callback(benchmark::State& state, const std::string& preset, bool withDisplay = false) {
  msd::host::EngineConfig config;
  config.sampleRate = kRate;
  config.maxBlockFrames = kFrames;
  auto player = std::make_unique<msd::ScenePlayer>(msd::LoadScene(preset), kRate, kFrames);
  std::unique_ptr<msd::host::SnapshotFeed> feed;
  if (withDisplay) {
    const msd::SceneSnapshot shape = player->MakeSnapshot();
    feed = std::make_unique<msd::host::SnapshotFeed>(shape.massCapacity, shape.linkCapacity,
                                                     shape.dimsCapacity);
    feed->SetActive(player.get());
    player->SetTickObserver(feed->Observer());
  }
  msd::host::AudioEngine engine(config, std::move(player));
  auto& midi = engine.AddMidiSource();
  std::vector<float> out(kFrames * 2);
  std::int64_t now = 0;
  const std::int64_t blockNs = static_cast<std::int64_t>(1e9 * kFrames / kRate);
  // Warm up: one second with three notes held, as a player would.
  for (std::uint8_t n : {60, 64, 67}) midi.TryPush({0, 0x90, n, 100});
  for (int i = 0; i < 750; ++i) engine.Process(out.data(), kFrames, now += blockNs, false);
  std::uint64_t block = 0;
  const double cpu0 = ThreadCpuSeconds();
  for (auto _ : state) {
    const std::uint8_t key = static_cast<std::uint8_t>(48 + block % 24);
    if (block % 8 == 0) midi.TryPush({now, 0x90, key, 90});
    if (block % 8 == 4) midi.TryPush({now, 0x80, static_cast<std::uint8_t>(key - 4), 0});
    if (block % 8 == 2) midi.TryPush({now, 0xB0, 1, static_cast<std::uint8_t>(block % 128)});
    engine.Process(out.data(), kFrames, now += blockNs, false);
    benchmark::DoNotOptimize(out.data());
    ++block;
  }
  const double cpuPerBlock = (ThreadCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
  state.counters["core_pct"] = 100.0 * cpuPerBlock / (kFrames / kRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Callback, additive, std::string("additive"))
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_Callback, granular, std::string("granular"))
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_Callback, scale13, std::string("scale13"))
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_Callback, sine, std::string("sine"))
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);

// The same callback with the display's snapshots published, for the GUI's cost (issue 7).
BENCHMARK_CAPTURE(BM_Callback, additive_display, std::string("additive"), true)
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_Callback, granular_display, std::string("granular"), true)
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);
BENCHMARK_CAPTURE(BM_Callback, scale13_display, std::string("scale13"), true)
    ->Repetitions(7)
    ->ReportAggregatesOnly(true)
    ->MinTime(0.5);

BENCHMARK_MAIN();
