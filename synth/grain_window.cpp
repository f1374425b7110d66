#include "synth/grain_window.h"

#include <cmath>

namespace msd::synth {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kTukeyAlpha = 0.5;

double Hann(double t) {
  return 0.5 - 0.5 * std::cos(kTwoPi * t);
}

double Tukey(double t) {
  const double edge = 0.5 * kTukeyAlpha;
  if (t < edge) return 0.5 - 0.5 * std::cos(kTwoPi * t / kTukeyAlpha);
  if (t > 1.0 - edge) return 0.5 - 0.5 * std::cos(kTwoPi * (1.0 - t) / kTukeyAlpha);
  return 1.0;
}

double Triangle(double t) {
  return 1.0 - std::fabs(2.0 * t - 1.0);
}

template <typename F>
std::vector<float> Tabulate(F shape) {
  std::vector<float> table(GrainWindowTables::kSize + 1);
  for (int i = 0; i <= GrainWindowTables::kSize; ++i) {
    table[i] = static_cast<float>(shape(static_cast<double>(i) / GrainWindowTables::kSize));
  }
  return table;
}
}  // namespace

GrainWindowTables::GrainWindowTables()
    : hann_(Tabulate(Hann)), tukey_(Tabulate(Tukey)), triangle_(Tabulate(Triangle)) {}

const float* GrainWindowTables::Table(GrainWindow window) const {
  switch (window) {
    case GrainWindow::kTukey:
      return tukey_.data();
    case GrainWindow::kTriangle:
      return triangle_.data();
    case GrainWindow::kHann:
    default:
      return hann_.data();
  }
}

}  // namespace msd::synth
