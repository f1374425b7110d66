// `msdsynth accuracy --quick`'s sweep: the cells it must get right.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/analysis/accuracy.h"
#include "engine/analysis/fit.h"

namespace msd::analysis {
namespace {

TEST(AccuracySweep, QuickSweepMeasuresWhatTheoryPredicts) {
  const auto results = RunSweep(SweepOptions::Quick());
  ASSERT_EQ(results.size(), 8u);  // 2 integrators x 2 precisions x 2 substeps
  for (const ConfigResult& c : results) {
    EXPECT_GT(c.nsPerElement, 0);
    EXPECT_TRUE(c.modalStable);
    for (const OscillatorResult& r : c.oscillators) {
      const bool msdOver =
          c.kind == IntegratorKind::kMsd && c.substeps == 1 && r.kOverM + 2 * r.dOverM >= 4;
      EXPECT_EQ(r.stable, !msdOver) << r.kOverM << " " << r.zeta;
      if (!r.stable || c.kind != IntegratorKind::kMsd || r.zeta != 0) continue;
      // Undamped, the report's scheme rings at acos(1 - h²K/2M) / h exactly (tuning.h).
      const double h = 1.0 / c.substeps;
      const double theory = std::acos(1 - h * h * r.kOverM / 2) / h;
      EXPECT_NEAR(r.omegaMeasured, theory, c.isFloat ? 1e-5 * theory : 1e-9 * theory);
    }
    for (const EnergyResult& e : c.energy)
      if (c.kind == IntegratorKind::kMsd && e.stable) {
        EXPECT_LT(e.drift, c.isFloat ? 1e-2 : 1e-9);
      }
  }
}

TEST(AccuracySweep, CsvMarksUnstableCells) {
  const auto results = RunSweep(SweepOptions::Quick());
  char* buf = nullptr;
  size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  WriteSweepCsv(f, results);
  std::fclose(f);
  const std::string csv(buf, len);
  std::free(buf);
  EXPECT_EQ(csv.rfind("integrator,precision,substeps,", 0), 0u);
  EXPECT_NE(csv.find("msd,double,1,3.9,0.1,0.394968,unstable,1.96494"), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
}

TEST(AccuracySweep, ZeroCrossingsAgreeWithTheFit) {
  std::vector<double> x(20000);
  for (size_t n = 0; n < x.size(); ++n) x[n] = std::cos(0.0123 * n + 0.4);
  EXPECT_NEAR(FitOscillation(x).omega, 0.0123, 1e-12);
  EXPECT_NEAR(ZeroCrossingOmega(x), 0.0123, 1e-7);
}

}  // namespace
}  // namespace msd::analysis
