// The additive instrument (§5.1.2, fig. 5.4): mass 25 is thrown at t = 1 s; its x and y
// speeds feed partials 0 (110 Hz) and 1 (220 Hz). Its partials must rise first, and when it
// hits an x wall its x speed, and the 110 Hz partial with it, drop to zero.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "fileformats/spectral_features.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr int kMass = 25;
constexpr int kFft = 2048;  // 23.4 Hz bins, 43 ms: partials 110 Hz apart stay apart
constexpr int kHop = 240;   // 5 ms

struct AdditiveRun {
  render::Spectrogram spec;
  std::vector<float> partialHz;
  std::vector<double> x, vx, vy;  // mass 25 after each tick
  double tickRate = 0.0;
};

AdditiveRun RenderThrow() {
  const SceneDef def = LoadPresetDef("additive");
  AdditiveRun run;
  run.partialHz = def.voices.at(0).frequencies;
  run.tickRate = def.clock.hz;
  RenderSpec spec;
  spec.tickObserver = [&run](const ScenePlayer& p) {
    run.x.push_back(p.MassValue(kMass, 0, 0));
    run.vx.push_back(p.MassValue(kMass, 0, 1));
    run.vy.push_back(p.MassValue(kMass, 1, 1));
  };
  run.spec = Analyse(RenderMono(def, spec), kFft, kHop);
  return run;
}

std::vector<double> PartialBand(const AdditiveRun& run, int partial) {
  const double f = run.partialHz.at(partial);
  return render::BandEnergyDb(run.spec, f - 40.0, f + 40.0);
}

TEST(Additive, Mass25sPartialsRiseFirstAfterTheThrow) {
  const AdditiveRun run = RenderThrow();
  ASSERT_EQ(run.partialHz.size(), 16u);
  // dB: 30 dB under a partial at full level (-21 dB in these bands), and above the skirts
  // that a full-level neighbour 110 Hz away leaks into a band (about -60 dB).
  constexpr double kThreshold = -50.0;
  std::vector<double> riseSeconds;
  for (int p = 0; p < 16; ++p) {
    const std::vector<double> band = PartialBand(run, p);
    // Nothing sounds before the hand takes mass 25.
    EXPECT_LT(MaxOver(run.spec, band, 0.0, 0.95), -100.0) << "partial " << p;
    const int f = FirstFrameAbove(run.spec, band, 0.95, kThreshold);
    riseSeconds.push_back(f < 0 ? 1e9 : run.spec.FrameSeconds(f));
  }
  std::cout << "[additive] partials rise at (s):";
  for (double t : riseSeconds) std::cout << " " << t;
  std::cout << "\n";
  // Mass 25's own partials sound as soon as it moves (the grab, t = 1 s) ...
  EXPECT_NEAR(riseSeconds[0], 1.0, 0.05);
  EXPECT_NEAR(riseSeconds[1], 1.0, 0.05);
  // ... and every other partial only later, once the energy has crossed the links.
  const double first = std::max(riseSeconds[0], riseSeconds[1]);
  for (int p = 2; p < 16; ++p) EXPECT_GT(riseSeconds[p], first + 0.1) << "partial " << p;
  // The energy reaches the nearest masses first, then the farther ones (§5.1.2). The chosen
  // masses 22, 28, 19, 15, 11, 7, 3 are 3, 3, 6, 10, 14, 18, 22 links from mass 25; a mass
  // rises when the first of its two partials does.
  std::vector<double> massRise;
  for (int i = 1; i < 8; ++i)
    massRise.push_back(std::min(riseSeconds[2 * i], riseSeconds[2 * i + 1]));
  EXPECT_LT(std::max(massRise[0], massRise[1]), massRise[2]);  // 3 links before 6
  for (int i = 2; i + 1 < 7; ++i) EXPECT_LE(massRise[i], massRise[i + 1]) << "mass #" << i + 1;
  EXPECT_LT(massRise[2], massRise[3]);  // 6 before 10
  EXPECT_LT(massRise[3], massRise[4]);  // 10 before 14
  EXPECT_LT(massRise[4], 8.0) << "the energy should reach 14 links along in the 8 s";
}

TEST(Additive, WallHitSilencesTheXSpeedPartial) {
  const AdditiveRun run = RenderThrow();
  // The first tick after the throw where mass 25 rests on an x wall (|x| = 1, vx = 0).
  const auto released = static_cast<std::size_t>(1.2 * run.tickRate);
  std::size_t hit = 0, end = 0;
  for (std::size_t k = released; k < run.vx.size(); ++k)
    if (run.vx[k] == 0.0 && std::abs(run.x[k]) == 1.0) {
      hit = k;
      break;
    }
  ASSERT_GT(hit, 0u) << "mass 25 never rests on an x wall";
  for (end = hit; end < run.vx.size() && run.vx[end] == 0.0; ++end) {
  }
  // The state after tick k is at k / tickRate, as in `msdsynth render --trace`: the grab
  // of t = 1 s shows at tick 100.
  const double tHit = static_cast<double>(hit) / run.tickRate;
  const double tLeave = static_cast<double>(end) / run.tickRate;
  std::cout << "[additive] mass 25 on the x wall from " << tHit << " s to " << tLeave << " s\n";
  // The report's hit is at t = 5 s; the preset's throw lands mass 25 there at 4.78 s.
  EXPECT_NEAR(tHit, 4.78, 0.1);
  ASSERT_GE(tLeave - tHit, 0.1) << "too short a rest to hear";
  // Its y speed goes on: the wall stops x only.
  EXPECT_GT(std::abs(run.vy[hit + 5]), 1e-3);

  const std::vector<double> x110 = PartialBand(run, 0);
  const std::vector<double> y220 = PartialBand(run, 1);
  const double before = MeanOver(run.spec, x110, tHit - 0.25, tHit - 0.05);
  const double during = MeanOver(run.spec, x110, tHit + 0.05, tLeave - 0.05);
  const double y220During = MeanOver(run.spec, y220, tHit + 0.05, tLeave - 0.05);
  std::cout << "[additive] 110 Hz band " << before << " dB before the hit, " << during
            << " dB on the wall; 220 Hz band " << y220During << " dB on the wall\n";
  EXPECT_GT(before, -45.0) << "the 110 Hz partial should sound before the hit";
  EXPECT_LT(during, before - 30.0) << "the 110 Hz partial must drop while vx = 0";
  // The 220 Hz partial (y speed) keeps sounding: the drop is the x partial's alone.
  EXPECT_GT(y220During, during + 20.0);
}

}  // namespace
}  // namespace msd::test
