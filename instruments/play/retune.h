// Retuning a copy of an audio-rate model to a note ([scene] polyphony, docs/scenes.md).
//
// Scaling every stiffness by s scales the stiffness matrix over mass, so every eigenvalue λ
// of K φ = λ M φ becomes s λ and the shapes stay. In the report's scheme (eq. 4.5) a mode of
// eigenvalue λ, undamped, turns by ω per tick with 2 (1 − cos ω) = λ (engine/tuning.h), so
// s = 2 (1 − cos ω*) / λ₁ puts the lowest mode on the note's ω*. Damped, the product of the
// mode's roots is r² = 1 − μ with μ = φᵀ C φ its damping eigenvalue, which does not depend on
// K: the lowest mode keeps its decay when D is left as it is (a D scale of 1). The scheme
// stays stable while s·λ_max < 4, which bounds the playable range.
#pragma once

#include <string>
#include <vector>

#include "instruments/play/physics.h"
#include "instruments/scene/scene.h"

namespace msd {

struct Retuning {
  bool tuned = false;    // false: the copies play as loaded
  std::string note;      // why it is untuned, or the playable range: for the load-time note
  double lambda1 = 0;    // lowest non-zero eigenvalue of M⁻¹K, per tick²
  double lambdaMax = 0;  // highest
  int highestNote = 127;
  // The model's links (hammers excluded), by creation number, with K and D as loaded.
  std::vector<int> links;
  std::vector<double> stiffness, damping;
  // The lowest mode's shape, M-weighted (q = Σ weight·(x − rest)), on (mass id, axis).
  std::vector<int> modeMass, modeAxis;
  std::vector<double> modeWeight, modeRest;
  // How much of the links' damping the lowest mode feels. A link's damper acts along the link
  // (u), so the mode's damping eigenvalue from D = α·K is α·φᵀ(Σ K_l u_l u_lᵀ)φ = α·reach·λ₁:
  // reach is 1 when the masses move along their links (a string), 0 when they move across
  // them (a plate under tension struck across its plane).
  double reach = 0;
  double lowestModeDamping = 0;  // μ = φᵀ(Σ D_l u_l u_lᵀ)φ from the links' own D, per tick
};

// The release's time constant: release_s is the time a released note takes to fall 20 dB
// (60 dB in 3 × release_s), so the 1/e time is release_s / ln 10.
double ReleaseTimeConstant(double releaseTicks);

// Analyses the scene's model (its masses and links, without the strike hammers) at its
// rate. Untuned, with the reason in `note`, when the modal analysis cannot handle it.
// Off the audio thread.
Retuning AnalyseRetuning(const SceneDef& def);

// The note's target ω* (radians per tick, A4 = 440 Hz) and the stiffness scale for it.
double NoteOmega(double note, double tickRate);
double StiffnessScale(const Retuning& r, double note, double tickRate);

// Sets every link of `physics` to K·s and D + extra·K·s (extra ≥ 0: the release's
// stiffness-proportional damping). Audio thread: no allocation.
void ApplyRetuning(const Retuning& r, ModelAccess& physics, double s, double extra) noexcept;

// The stiffness-proportional damping α (D = α·K·s) that gives the lowest mode of a copy
// scaled by s the decay time `ticks` (1/e), capped so the highest mode stays stable; 0 when the
// links' dampers do not reach the lowest mode (reach < kMinReach: the release fades instead).
inline constexpr double kMinReach = 0.5;
double ReleaseDamping(const Retuning& r, double s, double ticks);

}  // namespace msd
