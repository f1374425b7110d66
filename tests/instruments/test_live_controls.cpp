// The tick rate and the integrator changed while a scene plays (SceneCommand::kSetTickRate,
// kSetIntegrator; the GUI panel and play's terminal send them): the ticks follow the new rate
// from the next tick, the speeds carry over to the new integrator, and what cannot be done on
// the audio thread is refused and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr double kPlayRate = 48000;
constexpr int kBlock = 256;

std::shared_ptr<const Scene> Additive() {
  return LoadScene(SourcePath("presets/additive/additive.toml"));
}

void Play(ScenePlayer& p, double seconds) {
  std::vector<float> out(kBlock * p.Channels());
  for (int n = static_cast<int>(seconds * kPlayRate); n > 0; n -= kBlock)
    p.Process({}, out, std::min(n, kBlock));
}

SceneCommand TickRate(float hz) {
  SceneCommand c = SceneCommand::SetTickRate{hz};
  return c;
}

SceneCommand Integrator(IntegratorKind kind, int substeps) {
  SceneCommand c = SceneCommand::SetIntegrator{kind, substeps};
  return c;
}

TEST(LiveControls, TickRateHoldsFromTheNextTick) {
  ScenePlayer p(Additive(), kPlayRate, kBlock);
  ASSERT_EQ(p.TickRate(), 100.0);  // presets/additive: tick_rate = 100
  Play(p, 0.5);
  EXPECT_EQ(p.Counters().ticks, 50u);
  p.Apply(TickRate(400));
  EXPECT_EQ(p.TickRate(), 400.0);
  Play(p, 1.0);
  // 50 ticks, then 400 in the next second (the first at once: ticks restart from there).
  EXPECT_NEAR(static_cast<double>(p.Counters().ticks), 450.0, 1.0);
  p.Apply(TickRate(1e9f));  // clamped to one tick per sample
  EXPECT_EQ(p.TickRate(), kPlayRate);
  p.Apply(TickRate(std::numeric_limits<float>::quiet_NaN()));  // ignored
  EXPECT_EQ(p.TickRate(), kPlayRate);
  p.Apply(TickRate(0.001f));
  EXPECT_EQ(p.TickRate(), 1.0);
}

TEST(LiveControls, TheModelRunsInTicksSoFasterTicksRunItFaster) {
  // The model's time is its ticks (Te = 1, eq. 4.5): at twice the tick rate the thrown chain
  // moves twice as fast. 0.2 s after a change to 200 Hz it is exactly where it is 0.4 s
  // later at 100 Hz: the same 190 ticks.
  ScenePlayer slow(Additive(), kPlayRate, kBlock), fast(Additive(), kPlayRate, kBlock);
  Play(slow, 1.5);
  Play(fast, 1.5);
  fast.Apply(TickRate(200));
  Play(slow, 0.4);
  Play(fast, 0.2);
  EXPECT_EQ(slow.Counters().ticks, fast.Counters().ticks);  // 150 + 40 either way
  for (int id = 0; id < 30; ++id)
    EXPECT_DOUBLE_EQ(slow.MassValue(id, 0, 0), fast.MassValue(id, 0, 0)) << "mass " << id;
}

TEST(LiveControls, IntegratorSwitchCarriesTheSpeeds) {
  ScenePlayer p(Additive(), kPlayRate, kBlock);
  ASSERT_TRUE(p.CanSwitchIntegrator());
  Play(p, 1.5);  // mass 25 thrown at 1 s: the chain moves
  std::vector<double> before;
  for (int id = 0; id < 30; ++id) before.push_back(p.MassValue(id, 0, 1));
  p.Apply(Integrator(IntegratorKind::kSymplecticEuler, 2));
  EXPECT_EQ(p.Integrator(), IntegratorKind::kSymplecticEuler);
  EXPECT_EQ(p.Substeps(), 2);
  double moving = 0;
  for (int id = 0; id < 30; ++id) {
    EXPECT_NEAR(p.MassValue(id, 0, 1), before[id], 1e-6 * (1 + std::abs(before[id]))) << id;
    moving = std::max(moving, std::abs(before[id]));
  }
  EXPECT_GT(moving, 1e-4);  // the speeds compared were not all zero
  Play(p, 0.5);
  p.Apply(Integrator(IntegratorKind::kRk4, 1));
  Play(p, 0.5);
  p.Apply(Integrator(IntegratorKind::kMsd, 1));
  Play(p, 0.5);
  EXPECT_EQ(p.Integrator(), IntegratorKind::kMsd);
  EXPECT_EQ(p.Counters().guardEvents, 0u);
  EXPECT_EQ(p.Counters().commandsRefused, 0u);
  p.Apply(Integrator(static_cast<IntegratorKind>(9), 1));  // no such integrator
  p.Apply(Integrator(IntegratorKind::kRk4, 0));            // no substeps
  EXPECT_EQ(p.Counters().commandsRefused, 2u);
  EXPECT_EQ(p.Integrator(), IntegratorKind::kMsd);
}

TEST(LiveControls, LargeModelsRefuseTheIntegratorSwitch) {
  // 13-D with 6,000 masses: 78,000 position values, over the 65,536 whose scratch rows a
  // player keeps, so a switch would allocate on the audio thread: refused.
  const auto path = std::filesystem::temp_directory_path() / "msd_test_large13.msd";
  {
    std::ofstream out(path);
    out << "dims 13\n";
    for (int i = 0; i < 6000; ++i) {
      out << "mass m mobile 1 " << i;
      for (int a = 1; a < 13; ++a) out << " 0";
      out << "\n";
    }
  }
  ScenePlayer p(LoadScene(path.string()), kPlayRate, kBlock);
  EXPECT_FALSE(p.CanSwitchIntegrator());
  p.Apply(Integrator(IntegratorKind::kRk4, 1));
  EXPECT_EQ(p.Integrator(), IntegratorKind::kMsd);
  EXPECT_EQ(p.Counters().commandsRefused, 1u);
}

}  // namespace
}  // namespace msd::test
