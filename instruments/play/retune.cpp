#include "instruments/play/retune.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/analysis/modal.h"
#include "instruments/scene/scene_model.h"

namespace msd {

double NoteOmega(double note, double tickRate) {
  const double hz = 440.0 * std::pow(2.0, (note - 69.0) / 12.0);
  return 2.0 * std::numbers::pi * hz / tickRate;
}

double StiffnessScale(const Retuning& r, double note, double tickRate) {
  return 2.0 * (1.0 - std::cos(NoteOmega(note, tickRate))) / r.lambda1;
}

namespace {

// Retuning::reach and lowestModeDamping: the lowest mode's relative motion along each link.
void MeasureReach(const Model<double>& model, const analysis::Modes& modes, int mode, Retuning& r) {
  const int dims = model.Dims();
  std::vector<double> phi(static_cast<std::size_t>(model.MassCount()) * dims, 0.0);
  for (int i = 0; i < modes.shapes.rows(); ++i)
    phi[static_cast<std::size_t>(modes.dofMass[i]) * dims + modes.dofAxis[i]] =
        modes.shapes(i, mode);
  double along = 0, damping = 0;  // φᵀ(Σ K u uᵀ)φ and φᵀ(Σ D u uᵀ)φ (φ is M-orthonormal)
  for (int l = 0; l < model.LinkCount(); ++l) {
    const int a = model.LinkMass1(l), b = model.LinkMass2(l);
    double length2 = 0, dot = 0;
    for (int x = 0; x < dims; ++x) {
      const double u = model.Position(b, x) - model.Position(a, x);
      length2 += u * u;
      dot += u * (phi[static_cast<std::size_t>(b) * dims + x] -
                  phi[static_cast<std::size_t>(a) * dims + x]);
    }
    if (!(length2 > 0)) continue;
    const double projected = dot * dot / length2;
    along += std::abs(model.Stiffness(l)) * projected;
    damping += std::abs(model.Damping(l)) * projected;
  }
  r.reach = along / r.lambda1;
  r.lowestModeDamping = damping;
}

// The load-time note's part on damping, where the links' dampers cannot do what their
// decay_s (or D) says: the lowest mode moves across the links.
std::string ReachNote(const Retuning& r, double tickRate) {
  if (r.reach >= kMinReach) return "";
  std::string note =
      "; the lowest mode moves across the links (reach " + std::to_string(r.reach) +
      " of their dampers), so a note-off fades the output over release_s instead of damping it";
  bool damped = false;
  for (double d : r.damping) damped |= d != 0.0;
  if (!damped) return note;
  const double mu = r.lowestModeDamping;
  // r² = 1 − μ, r = e^{−1/τ}: τ = −2 / ln(1 − μ) ticks.
  const double seconds = mu > 0 && mu < 1 ? -2.0 / std::log1p(-mu) / tickRate : HUGE_VAL;
  if (!(seconds < 1e3))
    return note +
           "; the links' damping (decay_s, D) acts along them and does not damp the "
           "lowest mode (its 1/e time is over 1000 s): a held note rings on";
  return note +
         "; the links' damping (decay_s, D) acts along them: the lowest mode decays "
         "(1/e) in " +
         std::to_string(seconds) + " s";
}

}  // namespace

double ReleaseTimeConstant(double releaseTicks) {
  return releaseTicks / std::log(10.0);
}

Retuning AnalyseRetuning(const SceneDef& def) {
  Retuning r;
  SceneDef bare = def;  // the instrument without its hammers
  bare.hammerMasses.clear();
  bare.hammerLinks.clear();
  // A bow (kind = "bow", mi.lib nlBow) is a friction on the relative speed with no stiffness:
  // like a hammer's contact, not part of the instrument's modes. It stays in the model, as a
  // link of no force (K = D = 0), so that the creation numbers do not move, and it is left
  // out of the links a retuning sets (its D is the bow's pressure: docs/mpe.md).
  std::vector<char> bow(bare.links.size(), 0);
  for (std::size_t l = 0; l < bare.links.size(); ++l) {
    LinkDef& d = bare.links[l];
    if (d.kind != LinkKind::kSignedBow) continue;
    bow[l] = 1;
    d.kind = LinkKind::kPlain;
    d.stiffness = d.damping = 0;
    d.power = 1;
  }
  const Model<double> model = BuildSceneModel<double>(bare, IntegratorKind::kMsd, 1);
  for (int l = 0; l < model.LinkCount(); ++l) {
    const int id = model.LinkId(l);
    if (id < static_cast<int>(bow.size()) && bow[id]) continue;
    r.links.push_back(model.LinkId(l));
    r.stiffness.push_back(model.Stiffness(l));
    r.damping.push_back(model.Damping(l));
  }
  int dofs = 0;
  for (int m = 0; m < model.MassCount(); ++m) dofs += model.IsMobile(m) ? model.Dims() : 0;
  if (dofs > kMaxModalDofs) {  // the loader refuses it when a note retunes
    r.note = "polyphony: played untuned (" + std::to_string(dofs) +
             " degrees of freedom; the modal analysis takes at most " +
             std::to_string(kMaxModalDofs) + ")";
    return r;
  }
  analysis::Modes modes;
  try {
    modes = analysis::LinearisedModes(model);
  } catch (const std::exception& e) {
    r.note =
        std::string("polyphony: played untuned (the modal analysis cannot handle this model: ") +
        e.what() + ")";
    return r;
  }
  const auto& w = modes.omega2;
  const double top = w.size() ? w(w.size() - 1) : 0.0;
  int first = -1;
  for (int i = 0; i < w.size(); ++i)
    if (w(i) > 1e-9 * top) {
      first = i;
      break;
    }
  if (first < 0) {
    r.note = "polyphony: played untuned (the model has no oscillating mode)";
    return r;
  }
  r.tuned = true;
  r.lambda1 = w(first);
  r.lambdaMax = top;
  for (int i = 0; i < modes.shapes.rows(); ++i) {
    r.modeMass.push_back(model.MassId(modes.dofMass[i]));
    r.modeAxis.push_back(modes.dofAxis[i]);
    r.modeWeight.push_back(modes.shapes(i, first) * modes.mass(i));
    r.modeRest.push_back(model.Position(modes.dofMass[i], modes.dofAxis[i]));
  }
  MeasureReach(model, modes, first, r);
  // s·λ_max < 4 ⇔ 1 − cos ω* < 2 λ₁/λ_max; and ω* < π.
  r.highestNote = -1;
  for (int n = 0; n <= 127; ++n) {
    const double omega = NoteOmega(n, def.clock.hz);
    if (omega < std::numbers::pi && StiffnessScale(r, n, def.clock.hz) * r.lambdaMax < 4.0)
      r.highestNote = n;
  }
  r.note = "polyphony: tuned by the lowest mode (" + std::to_string(std::sqrt(r.lambda1)) +
           " rad/tick as loaded); playable up to note " + std::to_string(r.highestNote) +
           ", higher notes are clamped to it" + ReachNote(r, def.clock.hz);
  return r;
}

void ApplyRetuning(const Retuning& r, ModelAccess& physics, double s, double extra) noexcept {
  for (std::size_t i = 0; i < r.links.size(); ++i) {
    const double k = r.stiffness[i] * s;
    physics.SetLinkParam(CcParam::kStiffness, r.links[i], k);
    physics.SetLinkParam(CcParam::kDamping, r.links[i], r.damping[i] + extra * k);
  }
}

double ReleaseDamping(const Retuning& r, double s, double ticks) {
  if (!r.tuned || !(ticks > 0) || r.reach < kMinReach) return 0.0;
  // r² = 1 − μ with r = e^{−1/ticks} (engine/tuning.h); μ₁ = α·s·reach·λ₁ for D = α·K·s.
  const double mu = 1.0 - std::exp(-2.0 / ticks);
  double alpha = mu / (s * r.reach * r.lambda1);
  // The highest mode, λ = s·λ_max, μ = α·λ: its roots stay inside while λ + 2μ < 4.
  const double lam = s * r.lambdaMax;
  alpha = std::min(alpha, 0.9 * (4.0 - lam) / (2.0 * lam));
  return std::max(alpha, 0.0);
}

}  // namespace msd
