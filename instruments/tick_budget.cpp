#include "instruments/tick_budget.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/integrator_names.h"

namespace msd {

int ForceEvaluations(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kMsd:
    case IntegratorKind::kSymplecticEuler:
      return 1;
    case IntegratorKind::kCentredDamping:
    case IntegratorKind::kVelocityVerlet:
      return 2;
    case IntegratorKind::kRk4:
      return 4;
  }
  return 4;
}

TickCost MeasureTickCost(const std::shared_ptr<const Scene>& scene, double sampleRate) {
  ScenePlayer player(scene, sampleRate, 1);
  player.Apply(SceneCommand::SetTickRate{sampleRate});  // one tick a frame
  std::vector<float> out(static_cast<std::size_t>(player.Channels()));
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  double elapsed = 0;
  for (int frame = 0; frame < 4096 && (frame == 0 || elapsed < 0.02); ++frame) {
    player.Process({}, out, 1);
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const std::uint64_t ticks = player.Counters().ticks;
  TickCost cost;
  if (ticks > 0)
    cost.secondsPerEvaluation = elapsed / static_cast<double>(ticks) /
                                (ForceEvaluations(player.Integrator()) * player.Substeps());
  return cost;
}

TickBudget::TickBudget(TickCost cost, double sampleRate, double tickRate, IntegratorKind kind,
                       int substeps)
    : cost_(cost), sampleRate_(sampleRate), clock_{tickRate, kind, substeps} {}

TickBudget TickBudget::Of(const ScenePlayer& player, TickCost cost) {
  return TickBudget(cost, player.SampleRate(), player.TickRate(), player.Integrator(),
                    player.Substeps());
}

TickBudget::Clock TickBudget::After(const SceneCommand& command) const {
  Clock c = clock_;
  if (const auto* r = command.As<SceneCommand::SetTickRate>()) c.hz = r->hz;
  if (const auto* in = command.As<SceneCommand::SetIntegrator>()) {
    c.kind = in->kind;
    c.substeps = in->substeps;
  }
  c.hz = std::clamp(c.hz, 1.0, sampleRate_);  // as the player clamps it
  return c;
}

double TickBudget::Load(const SceneCommand& command) const {
  const Clock c = After(command);
  return c.hz * cost_.secondsPerEvaluation * ForceEvaluations(c.kind) * c.substeps;
}

std::string TickBudget::Refusal(const SceneCommand& command) const {
  const bool rate = command.As<SceneCommand::SetTickRate>() != nullptr;
  if ((!rate && command.As<SceneCommand::SetIntegrator>() == nullptr) ||
      cost_.secondsPerEvaluation <= 0)
    return "";
  const double load = Load(command);
  // A setting that lowers the load is never refused (a scene may start over the budget).
  if (load <= kTickBudget || load < Load(SceneCommand{})) return "";
  const Clock c = After(command);
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: %s at %g Hz x %d substep%s would take %.0f %% of the audio thread (a force "
                "evaluation of this model takes %.3g us here); at most %.0f %%: refused",
                rate ? "tickrate" : "integrator", IntegratorName(c.kind), c.hz, c.substeps,
                c.substeps == 1 ? "" : "s", 100 * load, cost_.secondsPerEvaluation * 1e6,
                100 * kTickBudget);
  return line;
}

void TickBudget::Accept(const SceneCommand& command) {
  clock_ = After(command);
}

}  // namespace msd
