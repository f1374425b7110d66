#include "instruments/play/expression.h"

#include <algorithm>
#include <cmath>

namespace msd {

double BendOf(int value14) noexcept {
  return std::clamp((value14 - 8192) / 8192.0, -1.0, 1.0);
}

namespace {
double SourceOf(ExpressionSource source, const ExpressionSources& s) noexcept {
  switch (source) {
    case ExpressionSource::kBend:
      return s.bend;
    case ExpressionSource::kPressure:
      return s.pressure;
    case ExpressionSource::kSlide:
      return s.slide;
    case ExpressionSource::kReleaseVelocity:
      return s.releaseVelocity;
  }
  return 0.0;
}
}  // namespace

double ExpressionValue(const ExpressionDef& e, const ExpressionSources& s,
                       double bendRange) noexcept {
  const double v = SourceOf(e.source, s);
  if (e.followsBendRange) return v * bendRange;
  const double t = std::clamp(e.source == ExpressionSource::kBend ? (v + 1.0) / 2.0 : v, 0.0, 1.0);
  if (e.exponential) return e.outMin * std::pow(e.outMax / e.outMin, t);
  return e.outMin + t * (e.outMax - e.outMin);
}

}  // namespace msd
