// How far a retuned copy's upper partials drift from their ratios (docs/figures.md, "Polyphony:
// partial ratios against note"). Retuning scales every eigenvalue λ of M⁻¹K by s; in the
// report's scheme (eq. 4.5) an undamped mode turns by ω = arccos(1 − sλ/2) per tick, so the
// ratio ω_k/ω_1 of mode k to the lowest leaves its continuous value sqrt(λ_k/λ_1) as sλ grows:
// it grows (arccos(1 − x/2) ≈ √x (1 + x/24)), to π/ω_1 for the highest mode at the playable
// limit (sλ_max = 4): the upper partials go sharp. The partials are the modes the note's
// exciter reaches (its mass and axis in the mode's shape; the in-plane modes of a mesh struck
// across it are not heard). The test prints the drift in cents against note for keys and bell
// from the modal analysis of the discrete scheme, and checks it against renders: two upper
// partials of two notes, each measured on its mode's coordinate by the order-2 fit of the
// accuracy study, are within 0.5 cent of arccos(1 − sλ/2), while at the top of the range the
// drift is well over that.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <vector>

#include "engine/analysis/fit.h"
#include "engine/analysis/modal.h"
#include "instruments/play/polyphony.h"
#include "instruments/scene/scene_model.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

struct Partials {
  analysis::Modes modes;
  std::vector<int> pick;  // mode indices: the lowest, then the next distinct ones, the highest
  std::vector<int> massIds;
};

Partials Analyse(const SceneDef& def, int upper) {
  SceneDef bare = def;
  bare.hammerMasses.clear();
  bare.hammerLinks.clear();
  const Model<double> model = BuildSceneModel<double>(bare, IntegratorKind::kMsd, 1);
  Partials p;
  p.modes = analysis::LinearisedModes(model);
  const auto& w = p.modes.omega2;
  const double top = w(w.size() - 1);
  // The exciter's coordinate (the first binding's first mass, on its axis).
  const int target = model.MassIndexOfId(def.notes.at(0).masses.at(0));
  int dof = -1;
  for (std::size_t i = 0; i < p.modes.dofMass.size(); ++i)
    if (p.modes.dofMass[i] == target && p.modes.dofAxis[i] == def.notes[0].axis)
      dof = static_cast<int>(i);
  EXPECT_GE(dof, 0);
  auto reached = [&](int mode) {
    return std::abs(p.modes.shapes(dof, mode)) >
           1e-3 * p.modes.shapes.col(mode).cwiseAbs().maxCoeff();
  };
  for (int i = 0; i < w.size() && static_cast<int>(p.pick.size()) <= upper; ++i) {
    if (w(i) <= 1e-9 * top) continue;
    if (!p.pick.empty() && (!reached(i) || w(i) < w(p.pick.back()) * (1 + 1e-6))) continue;
    p.pick.push_back(i);  // the lowest (the one retuned), then distinct partials reached
  }
  int last = static_cast<int>(w.size() - 1);
  while (last > 0 && !reached(last)) --last;
  p.pick.push_back(last);
  for (int m : p.modes.dofMass) p.massIds.push_back(model.MassId(m));
  return p;
}

double Omega(double s, double lambda) {
  return std::acos(1.0 - s * lambda / 2.0);
}
double Cents(double ratio) {
  return 1200.0 * std::log2(ratio);
}

// Drift of mode `k` of a copy scaled by s: its ratio to the lowest against the continuous one.
double Drift(const Partials& p, double s, int k) {
  const auto& w = p.modes.omega2;
  const double l1 = w(p.pick[0]), lk = w(p.pick[k]);
  return Cents((Omega(s, lk) / Omega(s, l1)) / std::sqrt(lk / l1));
}

void PrintTable(const char* name, const SceneDef& d, const Partials& p) {
  const Polyphony poly(d, kRate);
  const Retuning& r = poly.Tuning();
  std::printf("[partials] %s: ratios at load", name);
  for (std::size_t k = 1; k < p.pick.size(); ++k)
    std::printf(" %.4f", std::sqrt(p.modes.omega2(p.pick[k]) / p.modes.omega2(p.pick[0])));
  std::printf(" (last: the highest mode reached)\n[partials] %s: note, f1 Hz, drift in cents:",
              name);
  std::printf("\n");
  for (int note = 24; note <= r.highestNote; note += 12) {
    const int n = note + 12 > r.highestNote ? r.highestNote : note;
    const double s = StiffnessScale(r, n, kRate);
    std::printf("[partials] %s | %d | %.1f |", name, n, 440.0 * std::pow(2.0, (n - 69) / 12.0));
    for (std::size_t k = 1; k < p.pick.size(); ++k) std::printf(" %.2f |", Drift(p, s, k));
    std::printf("\n");
    if (n == r.highestNote) break;
  }
}

// Mode k's coordinate q = Σ φ M (x − rest) in the copy playing `note`, fitted.
double Measured(const SceneDef& d, const Partials& p, int note, int k, int ticks) {
  Polyphony poly(d, kRate);
  const int mode = p.pick[k];
  const auto& m = p.modes;
  std::vector<double> rest;  // copy 0 at load, before its note moves it
  for (int i = 0; i < m.shapes.rows(); ++i)
    rest.push_back(poly.CopyModel(0).MassValue(p.massIds[i], m.dofAxis[i], 0));
  poly.NoteOn(note, 100);
  const int copy = poly.CopyOfNote(note);
  EXPECT_EQ(copy, 0);
  std::vector<double> q;
  for (int t = 0; t < ticks; ++t) {
    float f[1] = {0.0f};
    poly.Frame(f, 1);
    if (t < 200) continue;  // the hammer has left
    double v = 0;
    for (int i = 0; i < m.shapes.rows(); ++i)
      v += m.shapes(i, mode) * m.mass(i) *
           (poly.CopyModel(copy).MassValue(p.massIds[i], m.dofAxis[i], 0) - rest[i]);
    q.push_back(v);
  }
  const analysis::OscillationFit fit = analysis::FitOscillation(q);
  EXPECT_TRUE(fit.oscillates) << note << " mode " << k;
  EXPECT_LT(fit.residual, 1e-3) << note << " mode " << k;
  return fit.omega;
}

void CheckAgainstRenders(const SceneDef& d, const Partials& p, std::initializer_list<int> notes) {
  const Retuning r = Polyphony(d, kRate).Tuning();
  for (int note : notes) {
    const double s = StiffnessScale(r, note, kRate);
    for (int k : {1, 2}) {
      const double predicted = Omega(s, p.modes.omega2(p.pick[k]));
      const double measured = Measured(d, p, note, k, 4000);
      const double off = Cents(measured / predicted);
      std::printf(
          "[partials] measured: note %d partial %d: %.3f cent from arccos(1 - s lambda/2); "
          "drift %.2f cent\n",
          note, k + 1, off, Drift(p, s, k));
      EXPECT_LT(std::abs(off), 0.5) << note << " partial " << k + 1;
    }
  }
}

SceneDef Preset(const char* name) {
  SceneDef d = LoadPresetDef(name);
  d.gestures.clear();
  return d;
}

TEST(PolyphonyPartials, KeysDriftAgainstNoteMatchesRenders) {
  const SceneDef d = Preset("keys");
  const Partials p = Analyse(d, 4);
  PrintTable("keys", d, p);
  const int top = Polyphony(d, kRate).Tuning().highestNote;
  // At the top of the range the upper partials have drifted by far more than the check's
  // tolerance: the check tells the drift from none.
  EXPECT_GT(Drift(p, StiffnessScale(Polyphony(d, kRate).Tuning(), top, kRate), 2), 5.0);
  CheckAgainstRenders(d, p, {48, top - 6});
}

TEST(PolyphonyPartials, BellDriftAgainstNoteMatchesRenders) {
  const SceneDef d = Preset("bell");
  const Partials p = Analyse(d, 4);
  PrintTable("bell", d, p);
  const int top = Polyphony(d, kRate).Tuning().highestNote;
  EXPECT_GT(Drift(p, StiffnessScale(Polyphony(d, kRate).Tuning(), top, kRate), 2), 5.0);
  CheckAgainstRenders(d, p, {60, top - 6});
}

}  // namespace
}  // namespace msd::test
