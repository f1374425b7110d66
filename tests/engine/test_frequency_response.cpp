// The report's fig. 4.7: M = 100, K = 10, a force Dirac into the mass, and the spectrum of its
// displacement against the continuous eq. 3.19 and the exact transfer function of the scheme.
//
// The three damping values are μ = 1, 10 and 100 (ζ = 0.016, 0.16 and 1.6): with these the
// gap at high frequency reaches the report's "up to 15 dB" (14.65 dB at Nyquist for μ = 100).
//
// The discrete transfer function, from eq. 4.5 and the code: with e[n] the displacement and a
// force f[0] = 1 applied before step 0 (so e[0] = 0, e[1] = 1/M),
//   M (e[n+1] - 2 e[n] + e[n-1]) = f[n] - K e[n] - D (e[n] - e[n-1]),
// and with E(z) = Σ e[n] z^-n, Σ e[n+1] z^-n = z E(z) since e[0] = 0, so
//   H(z) = 1 / (M (z - 2 + z⁻¹) + D (1 - z⁻¹) + K)
//        = z⁻¹ / (M (1 - z⁻¹)² + z⁻¹ (D (1 - z⁻¹) + K)).
// The form 1/(M(1 - z⁻¹)² + D(1 - z⁻¹) + K)·z⁻¹ would put the spring and damper a tick later
// than the code (and eq. 4.11) does; it is not the scheme's response.
#include <cmath>
#include <complex>
#include <vector>

#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

constexpr double kM = 100, kK = 10;
using C = std::complex<double>;

C Discrete(double w, double d) {
  const C z = std::polar(1.0, w);
  return 1.0 / (kM * (z - 2.0 + 1.0 / z) + d * (1.0 - 1.0 / z) + kK);
}
C Continuous(double w, double d) {  // eq. 3.19 with s = jω, Te = 1
  const C s(0, w);
  return 1.0 / (kM * s * s + d * s + kK);
}
double Db(double ratio) {
  return 20 * std::log10(ratio);
}

// The displacement after a Dirac at tick 0, over 2^16 ticks: the slowest case (μ = 1) decays
// by e^-327 in that time, so the DFT sum equals the transfer function to rounding.
std::vector<double> DiracResponse(double d) {
  Model<double> model(1);
  model.AddMass(Mass(1, false, {-1}));
  model.AddMass(Mass(kM, true, {0}));
  model.AddLink(Link(0, 1, kK, d));
  model.AddForce(1, 0, 1.0);
  auto e = Trace(model, 1, 0, 1 << 16);
  // Once |e| is below an ulp of L = 1 + e, L - L0 rounds to 0 and the mass stays put at
  // ~1e-16: the tail below 1e-12 of the peak is rounding, not response. Dropping it also
  // keeps the DFTs quick.
  double peak = 0;
  for (double x : e) peak = std::max(peak, std::abs(x));
  while (e.size() > 2 && std::abs(e.back()) < 1e-12 * peak) e.pop_back();
  EXPECT_LT(e.size(), 1u << 15) << "the response has not died out";
  return e;
}

// Σ e[n] e^{-jωn} (the DFT at bin ω N / 2π), with a phasor that is renormalised as it turns.
C Dft(const std::vector<double>& e, double w) {
  const C step = std::polar(1.0, -w);
  C phasor = 1, sum = 0;
  for (size_t n = 0; n < e.size(); ++n) {
    sum += e[n] * phasor;
    phasor *= step;
    if ((n & 1023) == 1023) phasor /= std::abs(phasor);
  }
  return sum;
}

class Fig47 : public ::testing::TestWithParam<double> {};

TEST_P(Fig47, DftIsTheSchemesExactTransferFunction) {
  const double d = GetParam();
  const auto e = DiracResponse(d);
  EXPECT_EQ(e[0], 0.0);
  EXPECT_DOUBLE_EQ(e[1], 1 / kM);  // the Dirac acts in step 0
  double worst = 0;
  for (int i = 1; i <= 256; ++i) {
    const double w = M_PI * i / 256;
    worst = std::max(worst, std::abs(Dft(e, w) - Discrete(w, d)) / std::abs(Discrete(w, d)));
  }
  // And finely across the resonance, where |H| is largest and varies fastest.
  for (double w = 0.25; w < 0.40; w += 0.0005)
    worst = std::max(worst, std::abs(Dft(e, w) - Discrete(w, d)) / std::abs(Discrete(w, d)));
  EXPECT_LT(worst, 1e-9);
}

TEST_P(Fig47, Eq319AgreesAtLowFrequencyAndNearResonance) {
  const double d = GetParam();
  const auto e = DiracResponse(d);
  const double w0 = std::sqrt(kK / kM);
  // Below resonance the two agree within 0.25 dB.
  for (double w = 0.01; w <= 0.2 * w0; w += 0.01)
    EXPECT_LT(std::abs(Db(std::abs(Dft(e, w)) / std::abs(Continuous(w, d)))), 0.25) << w;
  if (d < 2 * std::sqrt(kK * kM)) {
    // Resonant cases: the peaks have the same height and nearly the same place (the report:
    // "les fréquences de résonance sont similaires"). Lightly damped, the real part of the
    // scheme's denominator, K - (2M - D)(1 - cos ω), vanishes at 2 asin(sqrt(K/(4M - 2D))),
    // 1.007 ω0 for μ = 1, where eq. 3.19 peaks at ω0 sqrt(1 - 2ζ²).
    double wPeakD = 0, peakD = 0, wPeakC = 0, peakC = 0;
    for (double w = 0.8 * w0; w < 1.2 * w0; w += 2e-5) {
      const double a = std::abs(Dft(e, w)), c = std::abs(Continuous(w, d));
      if (a > peakD) peakD = a, wPeakD = w;
      if (c > peakC) peakC = c, wPeakC = w;
    }
    EXPECT_LT(std::abs(Db(peakD / peakC)), 0.2);
    EXPECT_NEAR(wPeakD / wPeakC, 1.0, 0.04);
    if (d == 1.0) {
      EXPECT_NEAR(wPeakD / (2 * std::asin(std::sqrt(kK / (4 * kM - 2 * d)))), 1.0, 3e-4);
    }
  } else {
    // Overdamped (μ = 100): no peak, and within 0.6 dB from 0.5 ω0 to 1.5 ω0.
    for (double w = 0.5 * w0; w <= 1.5 * w0; w += 0.01)
      EXPECT_LT(std::abs(Db(std::abs(Dft(e, w)) / std::abs(Continuous(w, d)))), 0.6) << w;
  }
}

INSTANTIATE_TEST_SUITE_P(Damping, Fig47, ::testing::Values(1.0, 10.0, 100.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "mu" + std::to_string(static_cast<int>(info.param));
                         });

// The high-frequency gap the report saw: the scheme's mass term 4M sin²(ω/2) falls short of
// Mω², and D(1 - cos ω) adds to K, so the scheme rings louder up high; more with more damping.
TEST(Fig47Gap, HighFrequencyGapGrowsWithDampingToFifteenDb) {
  double previous = 0;
  for (double d : {1.0, 10.0, 100.0}) {
    const auto e = DiracResponse(d);
    const double gapAt1 = Db(std::abs(Dft(e, 1.0)) / std::abs(Continuous(1.0, d)));
    const double gapAtNyquist = Db(std::abs(Dft(e, M_PI)) / std::abs(Continuous(M_PI, d)));
    EXPECT_GT(gapAt1, 0.5);
    EXPECT_GT(gapAtNyquist, gapAt1);
    EXPECT_GT(gapAtNyquist, previous);
    previous = gapAtNyquist;
    if (d == 1.0) {
      EXPECT_NEAR(gapAtNyquist, 8.02, 0.05);
    }
  }
  EXPECT_NEAR(previous, 14.65, 0.05);  // μ = 100: the report's "up to 15 dB"
}

}  // namespace
}  // namespace msd::test
