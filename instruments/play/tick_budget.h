// What a live setting of the clock costs (issue 11, "settings the machine cannot afford"):
// `tickrate 192000` with `integrator rk4 63` asks for more than the audio thread's period.
// A tick costs the force evaluations of its integrator (one for the report's scheme, eq. 4.5;
// four for RK4) times its substeps, each about as dear as the others on one model. The cost
// of one evaluation is measured once per scene, on the control thread, by timing a player of
// the same scene, and scales with the model's masses + links as live edits change them (a
// force evaluation is one pass over each, eq. 4.1-4.5). A live tick rate or integrator whose
// ticks would take more than a share of real time is refused with one line, before it is
// posted to the audio thread, and so is a live edit that would grow the model past it.
// Control thread only.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "engine/defs.h"
#include "instruments/play/scene_player.h"

namespace msd {

// Force evaluations (EvalForces passes, engine/step.cpp) in one substep of each integrator.
int ForceEvaluations(IntegratorKind kind);

// The share of the audio thread's time the model's ticks may take; the rest is for the
// voices, the mapping and the host.
inline constexpr double kTickBudget = 0.5;

struct TickCost {
  double secondsPerEvaluation = 0;  // 0: unknown (no tick was measured); nothing is refused
  std::size_t elements = 0;         // masses + links of the model measured; 0: unknown
};

// Times a player of `scene` ticking once a frame, frame by frame, for about 20 ms (at most
// 4,096 ticks, at least one). Allocates; throws what ScenePlayer throws.
TickCost MeasureTickCost(const std::shared_ptr<const Scene>& scene, double sampleRate);

// The live clock (tick rate, integrator, substeps) as the control thread last set it, and the
// check of the next SetTickRate or SetIntegrator against the budget.
class TickBudget {
 public:
  TickBudget(TickCost cost, double sampleRate, double tickRate, IntegratorKind kind, int substeps);
  // For the player's scene as it plays now.
  static TickBudget Of(const ScenePlayer& player, TickCost cost);

  // The share of real time the ticks would take with `command` applied (other commands: now).
  double Load(const SceneCommand& command) const;
  // "" when `command` is affordable, lowers the load, or is not a clock command; else the
  // refusal, one line "tickrate: ..." or "integrator: ...".
  std::string Refusal(const SceneCommand& command) const;
  // Records an accepted command (after it was posted).
  void Accept(const SceneCommand& command);

  // The model's size as the edits posted so far leave it (ScenePlayer::EditedElements).
  void SetElements(std::size_t elements) { elements_ = elements; }
  // The share of real time the ticks would take at `elements` masses + links, the clock as now.
  double LoadAt(std::size_t elements) const;
  // "" when a model of `elements` is affordable or not larger than now; else one line
  // "edit: ...: refused".
  std::string SizeRefusal(std::size_t elements) const;

 private:
  struct Clock {
    double hz;
    IntegratorKind kind;
    int substeps;
  };
  Clock After(const SceneCommand& command) const;  // the clock with `command` applied
  double Load(const Clock& clock, std::size_t elements) const;
  double EvaluationSeconds() const;  // one force evaluation at the model's size now

  TickCost cost_;
  double sampleRate_;
  Clock clock_;
  std::size_t elements_;
};

}  // namespace msd
