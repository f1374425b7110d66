#include "instruments/play/tick_budget.h"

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
  cost.elements = player.EditedElements();
  if (ticks > 0)
    cost.secondsPerEvaluation = elapsed / static_cast<double>(ticks) /
                                (ForceEvaluations(player.Integrator()) * player.Substeps());
  return cost;
}

TickBudget::TickBudget(TickCost cost, double sampleRate, double tickRate, IntegratorKind kind,
                       int substeps)
    : cost_(cost),
      sampleRate_(sampleRate),
      clock_{tickRate, kind, substeps},
      elements_(cost.elements) {}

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

double TickBudget::Load(const Clock& c, std::size_t elements) const {
  // The measured evaluation, scaled to the model's size now (unknown sizes: as measured).
  const double scale = cost_.elements > 0 && elements > 0
                           ? static_cast<double>(elements) / static_cast<double>(cost_.elements)
                           : 1.0;
  return c.hz * cost_.secondsPerEvaluation * scale * ForceEvaluations(c.kind) * c.substeps;
}

double TickBudget::EvaluationSeconds() const {
  return Load(Clock{1.0, IntegratorKind::kMsd, 1}, elements_);
}

double TickBudget::Load(const SceneCommand& command) const {
  return Load(After(command), elements_);
}

double TickBudget::LoadAt(std::size_t elements) const {
  return Load(clock_, elements);
}

std::string TickBudget::SizeRefusal(std::size_t elements) const {
  if (cost_.secondsPerEvaluation <= 0 || elements <= elements_) return "";
  const double load = LoadAt(elements);
  if (load <= kTickBudget) return "";
  char line[256];
  std::snprintf(line, sizeof line,
                "edit: %zu masses + links at %g Hz (%s x %d substep%s) would take %.0f %% of the "
                "audio thread; at most %.0f %%: refused",
                elements, clock_.hz, IntegratorName(clock_.kind), clock_.substeps,
                clock_.substeps == 1 ? "" : "s", 100 * load, 100 * kTickBudget);
  return line;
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
                c.substeps == 1 ? "" : "s", 100 * load, EvaluationSeconds() * 1e6,
                100 * kTickBudget);
  return line;
}

void TickBudget::Accept(const SceneCommand& command) {
  clock_ = After(command);
}

}  // namespace msd
