// The membrane preset's modes: the frequencies measured in its mic's sound against those the
// Eigen modal analysis (engine/analysis/modal.h) predicts for the discrete scheme. Undamped,
// eq. 4.5 on a mode of eigenvalue λ (per tick²) is x[n+1] = (2 - λ) x[n] - x[n-1], whose
// roots are e^{±jω} with cos ω = 1 - λ/2: ω = arccos(1 - λ/2) per tick, not √λ. At the
// membrane's 0.07 rad a tick the two differ by 0.02 %, at its highest modes by 2 %.
// Prints the table of docs/figures.md ("[modes]" lines).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/analysis/modal.h"
#include "instruments/scene/scene_model.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

struct Mode {
  double hz;      // predicted, arccos form
  double sqrtHz;  // the continuous √λ form, for comparison
  double weight;  // |φ(strike) φ(mic)|: how loud the mic should hear it
};

// The magnitude at `hz` of a Hann-windowed signal (a direct DFT at any frequency; the
// phasor turns by multiplication).
double Magnitude(const std::vector<double>& windowed, double hz, double rate) {
  const double w = 2 * std::numbers::pi * hz / rate;
  const double c = std::cos(w), s = std::sin(w);
  double pr = 1, pi = 0, re = 0, im = 0;
  for (double x : windowed) {
    re += x * pr;
    im -= x * pi;
    const double t = pr * c - pi * s;
    pi = pr * s + pi * c;
    pr = t;
  }
  return std::hypot(re, im);
}

// The largest peak within ±1 % of `hz`: a 0.2 Hz scan, then 0.01 Hz around its best.
double PeakNear(const std::vector<double>& windowed, double hz) {
  double best = 0, bestHz = hz;
  auto scan = [&](double lo, double hi, double step) {
    for (double f = lo; f <= hi; f += step) {
      const double a = Magnitude(windowed, f, kRate);
      if (a > best) best = a, bestHz = f;
    }
  };
  scan(hz * 0.99, hz * 1.01, 0.2);
  scan(bestHz - 0.2, bestHz + 0.2, 0.01);
  return bestHz;
}

TEST(MembraneModes, MeasuredPeaksMatchTheDiscreteSchemesModes) {
  SceneDef def = LoadPresetDef("membrane");
  const int strike = def.notes.at(0).masses.at(0), mic = def.listens.at(0).mass;
  // The model the analysis takes: the membrane without its hammer (a contact link with
  // Lmax) and without ground damping (its shift of the frequencies is ~1e-7 relative).
  SceneDef bare = def;
  bare.hammerMasses.clear();
  bare.hammerLinks.clear();
  for (LinkDef& l : bare.links) l.groundDamping = 0;
  const Model<double> model = BuildSceneModel<double>(bare, IntegratorKind::kMsd, 1);
  const analysis::Modes modes = analysis::LinearisedModes(model);
  const int zs = model.MassIndexOfId(strike), zm = model.MassIndexOfId(mic);
  std::vector<Mode> across;  // modes across the plane (z): what a strike on z excites
  double loudest = 0;
  for (int k = 0; k < modes.omega2.size(); ++k) {
    double s = 0, m = 0, zNorm = 0;
    for (int d = 0; d < modes.shapes.rows(); ++d) {
      if (modes.dofAxis[d] != 2) continue;
      zNorm += modes.shapes(d, k) * modes.shapes(d, k);
      if (modes.dofMass[d] == zs) s = modes.shapes(d, k);
      if (modes.dofMass[d] == zm) m = modes.shapes(d, k);
    }
    if (zNorm < 0.5) continue;  // an in-plane mode
    const double lambda = modes.omega2[k];
    const double toHz = kRate / (2 * std::numbers::pi);
    across.push_back({std::acos(1 - lambda / 2) * toHz, std::sqrt(lambda) * toHz, std::abs(s * m)});
    loudest = std::max(loudest, std::abs(s * m));
  }
  ASSERT_EQ(across.size(), 100u);  // the 10 x 10 inner masses, on z

  // One strike, 2 s of the mic, no other note.
  RenderSpec spec;
  spec.seconds = 2.0;
  spec.midi = {render::TimedMidiEvent{0.0, 0x90, 60, 100}};
  def.gestures.clear();
  const std::vector<float> sound = RenderMono(def, spec);

  std::vector<double> windowed(sound.size());
  for (size_t i = 0; i < sound.size(); ++i)
    windowed[i] = sound[i] * (0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(i) /
                                                   static_cast<double>(sound.size())));
  int checked = 0;
  double previous = -1;
  for (const Mode& m : across) {
    // The audible, separate modes: loud at the mic, not a degenerate twin of the last one.
    if (m.weight < 0.05 * loudest || m.hz > 4000 || std::abs(m.hz - previous) < 1.0) continue;
    previous = m.hz;
    const double measured = PeakNear(windowed, m.hz);
    const double err = (measured - m.hz) / m.hz, sqrtErr = (measured - m.sqrtHz) / m.sqrtHz;
    std::printf(
        "[modes] %8.2f Hz predicted (sqrt form %8.2f), %8.2f Hz measured, %+.3f %% "
        "(sqrt form %+.3f %%)\n",
        m.hz, m.sqrtHz, measured, 100 * err, 100 * sqrtErr);
    EXPECT_LT(std::abs(err), 0.005) << m.hz;
    // Above 1 kHz the measurement tells the two forms apart: arccos is the scheme's.
    if (m.hz > 1000) {
      EXPECT_LT(10 * std::abs(err), std::abs(sqrtErr)) << m.hz;
    }
    if (++checked == 8) break;
  }
  EXPECT_EQ(checked, 8);
}

}  // namespace
}  // namespace msd::test
