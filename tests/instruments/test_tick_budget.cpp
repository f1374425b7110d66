// Settings the machine cannot afford (issue 11): a live tick rate or integrator whose ticks
// would pass the audio thread's budget is refused with one line. The cost is injected here
// (the check is arithmetic on it), so the tests do not depend on the machine's speed.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "instruments/play/tick_budget.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

TEST(TickBudget, ForceEvaluationsFollowTheSteps) {
  EXPECT_EQ(ForceEvaluations(IntegratorKind::kMsd), 1);
  EXPECT_EQ(ForceEvaluations(IntegratorKind::kSymplecticEuler), 1);
  EXPECT_EQ(ForceEvaluations(IntegratorKind::kCentredDamping), 2);
  EXPECT_EQ(ForceEvaluations(IntegratorKind::kVelocityVerlet), 2);
  EXPECT_EQ(ForceEvaluations(IntegratorKind::kRk4), 4);
}

TEST(TickBudget, AClockThePeriodCannotHoldIsRefused) {
  // 1 us a force evaluation, playing at 200 Hz with the report's scheme, at 48 kHz.
  TickBudget b(TickCost{1e-6}, 48000, 200, IntegratorKind::kMsd, 1);
  EXPECT_NEAR(b.Load(SceneCommand{}), 200 * 1e-6, 1e-12);
  // tickrate 192000 is clamped to the sample rate, as the player does: 4.8 % of real time.
  const SceneCommand fast = SceneCommand::SetTickRate{192000};
  EXPECT_NEAR(b.Load(fast), 48000 * 1e-6, 1e-12);
  EXPECT_EQ(b.Refusal(fast), "");
  b.Accept(fast);
  // Then rk4 with 63 substeps: 48000 x 4 x 63 evaluations a second, 1210 % of real time.
  const SceneCommand rk4 = SceneCommand::SetIntegrator{IntegratorKind::kRk4, 63};
  EXPECT_NEAR(b.Load(rk4), 48000 * 1e-6 * 4 * 63, 1e-9);
  const std::string why = b.Refusal(rk4);
  EXPECT_EQ(why,
            "integrator: rk4 at 48000 Hz x 63 substeps would take 1210 % of the audio thread (a "
            "force evaluation of this model takes 1 us here); at most 50 %: refused");
  // Just within the budget: 48000 x 4 x 2 x 1 us = 38 %.
  EXPECT_EQ(b.Refusal(SceneCommand::SetIntegrator{IntegratorKind::kRk4, 2}), "");
  // Other commands are never refused; an unknown cost refuses nothing.
  EXPECT_EQ(b.Refusal(SceneCommand::SetTonic{60}), "");
  EXPECT_EQ(TickBudget(TickCost{}, 48000, 48000, IntegratorKind::kMsd, 1).Refusal(rk4), "");
}

TEST(TickBudget, TheTickRateIsCheckedAgainstTheIntegratorInUse) {
  // rk4 x 63 at 200 Hz is 5 % of real time; raising the tick rate is what passes the budget.
  TickBudget b(TickCost{1e-6}, 48000, 200, IntegratorKind::kRk4, 63);
  const std::string why = b.Refusal(SceneCommand::SetTickRate{192000});
  EXPECT_EQ(why.rfind("tickrate: rk4 at 48000 Hz x 63 substeps would take 1210 %", 0), 0u) << why;
  EXPECT_EQ(b.Refusal(SceneCommand::SetTickRate{1000}), "");  // 25 %
}

TEST(TickBudget, ASettingThatLowersTheLoadIsKept) {
  // A scene that starts over the budget may still be brought down, step by step.
  TickBudget b(TickCost{1e-6}, 48000, 48000, IntegratorKind::kRk4, 64);
  EXPECT_GT(b.Load(SceneCommand{}), 1.0);
  EXPECT_EQ(b.Refusal(SceneCommand::SetIntegrator{IntegratorKind::kRk4, 32}), "");
  EXPECT_NE(b.Refusal(SceneCommand::SetTickRate{48000}), "");  // not lower: over, refused
}

TEST(TickBudget, TheCostScalesWithTheModelAsEditsGrowIt) {
  // 1 us an evaluation measured on 100 masses + links, at 48 kHz a tick a sample: 4.8 %.
  TickBudget b(TickCost{1e-6, 100}, 48000, 48000, IntegratorKind::kMsd, 1);
  EXPECT_NEAR(b.Load(SceneCommand{}), 0.048, 1e-12);
  EXPECT_NEAR(b.LoadAt(1000), 0.48, 1e-12);  // ten times the elements, ten times the cost
  EXPECT_EQ(b.SizeRefusal(1000), "");        // 48 %: within
  const std::string why = b.SizeRefusal(1100);
  EXPECT_EQ(why,
            "edit: 1100 masses + links at 48000 Hz (msd x 1 substep) would take 53 % of the audio "
            "thread; at most 50 %: refused");
  // Once the model is that large, the clock is checked against its size: msd at 48 kHz is
  // kept (not higher than now), but two evaluations a tick no longer fit.
  b.SetElements(1000);
  EXPECT_NEAR(b.Load(SceneCommand{}), 0.48, 1e-12);
  const std::string verlet =
      b.Refusal(SceneCommand::SetIntegrator{IntegratorKind::kVelocityVerlet, 1});
  EXPECT_EQ(verlet.rfind("integrator: verlet at 48000 Hz x 1 substep would take 96 %", 0), 0u)
      << verlet;
  // A smaller model is never refused, nor any size when the cost is unknown.
  EXPECT_EQ(b.SizeRefusal(999), "");
  b.SetElements(2000);
  EXPECT_EQ(b.SizeRefusal(1500), "");
  EXPECT_EQ(TickBudget(TickCost{}, 48000, 48000, IntegratorKind::kMsd, 1).SizeRefusal(1 << 22), "");
}

TEST(TickBudget, TheEditedSizeIsTheCopysAfterEachPreparedEdit) {
  // The size the budget is told is the control thread's copy of the model, edit by edit, and
  // an edit taken back leaves it as it was.
  const auto scene = LoadScene(std::string(MSD_SOURCE_DIR) + "/presets/examples/string.msd");
  ScenePlayer player(scene, 48000, 64);
  const std::size_t atLoad = player.EditedElements();
  EXPECT_GT(atLoad, 0u);
  SceneEdit* e = player.PrepareEdit("mass extra mobile 1 0.5");
  EXPECT_EQ(player.EditedElements(), atLoad + 1);
  player.CancelEdit(e);
  EXPECT_EQ(player.EditedElements(), atLoad);
  EXPECT_EQ(MeasureTickCost(scene, 48000).elements, atLoad);
}

TEST(TickBudget, TheCostOfAModelIsMeasured) {
  // The measurement itself: a real player of the string, timed. Only its sense is checked.
  const auto scene = LoadScene(std::string(MSD_SOURCE_DIR) + "/presets/examples/string.msd");
  const TickCost c = MeasureTickCost(scene, 48000);
  EXPECT_GT(c.secondsPerEvaluation, 0);
  EXPECT_LT(c.secondsPerEvaluation, 0.02);  // the whole measurement is about 20 ms
  EXPECT_TRUE(std::isfinite(c.secondsPerEvaluation));
}

}  // namespace
}  // namespace msd
