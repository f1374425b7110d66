// MPE under a flood (docs/mpe.md): the real AudioEngine::Process with a polyphonic
// ScenePlayer, fed from another thread with 16 channels of pitch bend, channel pressure and
// slide (CC 74) at 1 kHz each (48,000 messages a second), notes at 500 a second across the
// member channels, poly aftertouch, RPN 0 and RPN 6 (zones reconfigured while notes sound).
// Every message reaches a copy: retuning glides, [[expression]] links and mic gains, held
// forces. 0 allocations, frees, locks and waits in the callback (rt_interpose.cpp).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "host/audio_engine.h"
#include "instruments/play/polyphony.h"
#include "instruments/play/scene_player.h"
#include "tests/host/rt_engine.h"

namespace msd::host {
namespace {

// keys in the lower zone, with a pitch expression from the slide too (every message retunes),
// or the bowed preset (bow D and a mic's gain from pressure and slide, a held force).
std::shared_ptr<const msd::Scene> MpeScene(const std::string& name) {
  SceneDef def = LoadScene(name)->Def();
  if (name == "keys") {
    def.mpe.zone = true;
    def.mpe.members = 15;
    ExpressionDef bend;
    bend.source = ExpressionSource::kBend;
    bend.param = ExpressionParam::kPitch;
    bend.followsBendRange = true;
    def.expressions.push_back(bend);
    ExpressionDef slide;
    slide.source = ExpressionSource::kSlide;
    slide.param = ExpressionParam::kDamping;
    for (std::size_t l = 0; l < def.links.size(); ++l) slide.links.push_back(static_cast<int>(l));
    slide.outMin = 0;
    slide.outMax = 2 * def.links.at(0).damping;
    def.expressions.push_back(slide);
  }
  return std::make_shared<msd::Scene>(std::move(def));
}

class RtSafetyMpe : public ::testing::TestWithParam<std::string> {};

TEST_P(RtSafetyMpe, SixteenChannelsOfExpressionAtOneKilohertzNeitherAllocateLockNorWait) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 64;
  constexpr int kBlocks = 1500;  // 2 s of audio
  EngineConfig config = RtConfig(kRate);
  config.midiQueueCapacity = 16384;
  auto owned = std::make_unique<ScenePlayer>(MpeScene(GetParam()), kRate, 256);
  const ScenePlayer* player = owned.get();
  ASSERT_NE(player->Polyphonic(), nullptr);
  ProbedEngine engine(config, std::move(owned));
  SpscQueue<HostMidiEvent>& controller = engine.AddMidiSource();
  std::atomic<bool> done{false};
  std::atomic<long> sent{0}, dropped{0}, notes{0};
  std::thread midi([&] {
    const auto start = std::chrono::steady_clock::now();
    const auto push = [&](std::uint8_t s, std::uint8_t d1, std::uint8_t d2) {
      if (controller.TryPush(HostMidiEvent{SteadyNowNs(), s, d1, d2}))
        sent.fetch_add(1);
      else
        dropped.fetch_add(1);
    };
    for (int ms = 0; !done.load();) {
      if (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(ms)) {
        std::this_thread::sleep_for(std::chrono::microseconds(100));
        continue;
      }
      // Every millisecond, on each of the 16 channels: a bend, a pressure and a slide.
      for (int ch = 0; ch < 16; ++ch) {
        const int bend = 8192 + static_cast<int>(4000 * std::sin(0.01 * ms + ch));
        push(static_cast<std::uint8_t>(0xE0 | ch), static_cast<std::uint8_t>(bend & 0x7F),
             static_cast<std::uint8_t>(bend >> 7));
        push(static_cast<std::uint8_t>(0xD0 | ch), static_cast<std::uint8_t>((ms + 8 * ch) % 128),
             0);
        push(static_cast<std::uint8_t>(0xB0 | ch), 74,
             static_cast<std::uint8_t>((3 * ms + ch) % 128));
      }
      // 500 notes a second: one every 2 ms on the next member channel, and the one before off.
      if (ms % 2 == 0) {
        const int n = ms / 2, ch = 1 + n % 15;
        const std::uint8_t key = static_cast<std::uint8_t>(36 + (n * 5) % 48);
        push(static_cast<std::uint8_t>(0x90 | ch), key, static_cast<std::uint8_t>(1 + n % 127));
        notes.fetch_add(1);
        const int before = 1 + (n + 14) % 15;
        push(static_cast<std::uint8_t>(0x80 | before),
             static_cast<std::uint8_t>(36 + ((n - 1) * 5 + 48) % 48), 40);
        push(static_cast<std::uint8_t>(0xA0 | ch), key, static_cast<std::uint8_t>(n % 128));
      }
      // Now and then RPN 0 on a member, and the zone configured again (RPN 6 on channel 1).
      if (ms % 250 == 0) {
        const bool zone = ms % 500 == 0;
        const std::uint8_t ch = zone ? 0 : 3;
        push(static_cast<std::uint8_t>(0xB0 | ch), 101, 0);
        push(static_cast<std::uint8_t>(0xB0 | ch), 100, zone ? 6 : 0);
        push(static_cast<std::uint8_t>(0xB0 | ch), 6, zone ? 15 : 24);
      }
      ++ms;
    }
  });
  std::vector<float> out(kFrames * 2);
  const RtWindow window;
  for (int i = 0; i < kBlocks; ++i) {
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    std::this_thread::sleep_for(std::chrono::microseconds(1333));  // about real time
  }
  const RtCounts rt = window.Counts();
  done.store(true);
  midi.join();
  EXPECT_EQ(rt.callbacks, static_cast<std::uint64_t>(kBlocks));
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(rt.waits, 0u);
  const SceneCounters c = player->Counters();
  // About 48,000 expression messages a second for 2 s or more, and 500 notes a second.
  EXPECT_GT(sent.load(), 80000);
  EXPECT_GT(notes.load(), 800);
  EXPECT_GT(c.midiEvents, 80000u);
  EXPECT_EQ(player->Polyphonic()->Zones().LowerMembers(), 15);
  std::printf("[rt-mpe] %s: %ld messages sent (%ld dropped by a full queue), %llu played\n",
              GetParam().c_str(), sent.load(), dropped.load(),
              static_cast<unsigned long long>(c.midiEvents));
  bool finite = true;
  for (float v : out) finite &= std::isfinite(v);
  EXPECT_TRUE(finite);
}

INSTANTIATE_TEST_SUITE_P(Mpe, RtSafetyMpe, ::testing::Values("bowed", "keys"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace msd::host
