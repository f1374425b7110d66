// The granular instrument (§5.1.3, fig. 5.6): CC gestures raise L0 at t1 = 2 s, raise K at
// t2 = 4 s and lower L0 at t3 = 6 s. The texture's spectrum changes; its fundamental, the
// source's 110 Hz, does not.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/spectral_features.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr int kGrainFft = 4096;  // 11.7 Hz bins: the 110 Hz fundamental is well resolved
constexpr int kGrainHop = 1200;  // 25 ms
constexpr double kGestureSeconds[3] = {2.0, 4.0, 6.0};
constexpr double kF0 = 110.0;

// The preset's render with its CC gestures from the n-th on left out (n = 3: all of them).
render::Spectrogram RenderWithCcs(int keep) {
  SceneDef def = LoadPresetDef("granular");
  std::vector<GestureDef> gestures;
  int ccs = 0;
  for (const GestureDef& g : def.gestures)
    if (g.kind != GestureDef::Kind::kControlChange || ccs++ < keep) gestures.push_back(g);
  EXPECT_EQ(ccs, 3) << "the demo should hold the report's three CC gestures";
  def.gestures = gestures;
  return Analyse(RenderMono(def, RenderSpec{}), kGrainFft, kGrainHop);
}

struct CentroidStats {
  double mean = 0.0, stddev = 0.0;
};

// The centroid (50 Hz up) over [t + 0.3, t + 1.8]: the net answers a CC within a few tenths of
// a second (its links ring at 0.7 Hz, and 1.4 Hz once K is raised).
CentroidStats CentroidAfter(const render::Spectrogram& s, double t) {
  const std::vector<double> c = render::SpectralCentroid(s, 50.0);
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (int f = FrameAt(s, t + 0.3); f <= FrameAt(s, t + 1.8); ++f, ++n) {
    sum += c[f];
    squares += c[f] * c[f];
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean))};
}

TEST(Granular, EachGestureMovesTheCentroid) {
  const render::Spectrogram full = RenderWithCcs(3);
  const std::vector<double> centroid = render::SpectralCentroid(full, 50.0);
  for (int i = 0; i < 3; ++i) {
    const double t = kGestureSeconds[i];
    // Against the same render without this gesture (and the later ones): the two agree up to
    // t, so a difference after t is the gesture's own and not the net settling from its push.
    const render::Spectrogram without = RenderWithCcs(i);
    EXPECT_EQ(MeanOver(full, centroid, t - 1.0, t - 0.1),
              MeanOver(without, render::SpectralCentroid(without, 50.0), t - 1.0, t - 0.1))
        << "the renders should agree until the gesture";
    const CentroidStats with = CentroidAfter(full, t), alone = CentroidAfter(without, t);
    const double shift = with.mean / alone.mean - 1.0;
    std::cout << "[granular] t" << i + 1 << " = " << t << " s: centroid "
              << MeanOver(full, centroid, t - 0.6, t - 0.1) << " Hz before, " << with.mean
              << " Hz after (sd " << with.stddev << "); without the gesture " << alone.mean
              << " Hz (sd " << alone.stddev << "): " << 100.0 * shift << " %\n";
    if (i == 1) {
      // K: with every link's K scaled alike the net's rest shape does not change, only how
      // fast it moves: the timbre swings more, and its mean moves less.
      EXPECT_GT(std::abs(shift), 0.05);
      EXPECT_GT(with.stddev, 1.2 * alone.stddev);
    } else {
      // L0: the net's rest shape changes, so do the read heads' places in the source.
      EXPECT_GT(std::abs(shift), 0.25);
    }
  }
}

// The long-term spectrum of [t0, t1]: the mean power of its frames, as a one-frame
// spectrogram. Grains overlap with random phases, so one frame's 110 Hz line is speckled over
// the grain's bandwidth (1 / 90 ms); the mean over a second is smooth again.
render::Spectrogram MeanSpectrum(const render::Spectrogram& s, double t0, double t1) {
  render::Spectrogram out = s;
  out.db.Resize(1, s.bins());
  const int f0 = FrameAt(s, t0), f1 = FrameAt(s, t1);
  for (int b = 0; b < s.bins(); ++b) {
    double power = 0.0;
    for (int f = f0; f <= f1; ++f) power += std::pow(10.0, s.db(f, b) / 10.0);
    out.db(0, b) = static_cast<float>(10.0 * std::log10(power / (f1 - f0 + 1)));
  }
  return out;
}

TEST(Granular, FundamentalStaysAt110Hz) {
  const render::Spectrogram full = RenderWithCcs(3);
  for (double t0 = 0.5; t0 < 7.0; t0 += 0.5) {
    const render::Spectrogram mean = MeanSpectrum(full, t0, t0 + 1.0);
    const double f0 = render::DominantPeakHz(mean, 50.0, 1000.0)[0];
    const double h2 = render::DominantPeakHz(mean, 165.0, 275.0)[0];
    std::cout << "[granular] " << t0 << ".." << t0 + 1.0 << " s: peak " << f0 << " Hz, 2nd " << h2
              << " Hz\n";
    // A semitone is 6.5 Hz here: the pitch holds while the CCs reshape the texture.
    EXPECT_NEAR(f0, kF0, 3.5) << t0;
    EXPECT_NEAR(h2, 2.0 * kF0, 4.0) << t0;
  }
}

}  // namespace
}  // namespace msd::test
