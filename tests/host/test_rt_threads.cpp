// Issue 29: a model ticked by two threads (`[model] threads = 2`) through the real
// AudioEngine::Process and ScenePlayer, under the interposer of rt_interpose.cpp: neither the
// callback nor the tick's worker (which calls the probe's enter and leave around its share of
// each tick, engine/tick_threads.h) allocates, frees, locks a mutex or waits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "host/audio_engine.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "tests/host/rt_engine.h"

namespace msd::host {
namespace {

// A 40 x 40 3-D plate: 4,720 elements, over Model::kMinThreadedElements.
constexpr const char* kPlate = R"(
[model]
dims = 3
tick_rate = "audio"
threads = 2
[[generate]]
type = "grid"
name = "plate"
rows = 40
cols = 40
spacing = [1, 1]
fixed_border = true
link = { name = "plate", frequency_hz = 1500, rest_length = 0.5, decay_s = 2 }
[[note]]
type = "strike"
mass = 820
axis = "z"
hammer_mass = 2
stiffness = 0.05
speed = 300
contact = 1
[[listen]]
mass = 500
axis = "z"
gain = 16
)";

TEST(RtSafetyThreads, CallbackAndWorkersNeitherAllocateNorLockNorWait) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 64;
  constexpr int kBlocks = 300;
  auto scene = std::make_shared<const Scene>(LoadSceneText(kPlate, "plate.toml", kRate));
  auto player = std::make_unique<ScenePlayer>(scene, kRate, 256);
  bool threaded = false;
  for (const std::string& w : player->Warnings())
    threaded |= w.find("threads: 2 threads tick the model") != std::string::npos;
  ASSERT_TRUE(threaded) << "the plate should run on 2 threads";
  EngineConfig config = RtConfig(kRate);
  ProbedEngine engine(config, std::move(player));
  SpscQueue<HostMidiEvent>& keys = engine.AddMidiSource();
  std::vector<float> out(kFrames * 2);
  double energy = 0;
  bool finite = true;
  const RtWindow window;
  for (int b = 0; b < kBlocks; ++b) {
    if (b % 50 == 0) keys.TryPush(HostMidiEvent{SteadyNowNs(), 0x90, 60, 110});
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    for (float v : out) energy += double(v) * v, finite &= std::isfinite(v);
  }
  const RtCounts rt = window.Counts();
  // The worker is counted: it enters the probe once a tick, beside the callbacks.
  EXPECT_GE(rt.callbacks, static_cast<std::uint64_t>(kBlocks) * kFrames);
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(rt.waits, 0u);
  EXPECT_TRUE(finite);
  EXPECT_GT(energy, 0.0);  // the plate sounds
}

}  // namespace
}  // namespace msd::host
