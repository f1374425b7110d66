#include "fileformats/axis_ticks.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace msd::render {

std::string FixedLabel(double value, int decimals) {
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  return std::string(buffer, r.ptr);
}

namespace {

int DecimalsFor(double step) {
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) -
                                   std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  return decimals;
}

}  // namespace

double NiceStep(double span, int maxTicks) {
  if (!(span > 0.0) || maxTicks < 1) return 1.0;
  const double raw = span / maxTicks;
  double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (;;) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * power >= raw * (1.0 - 1e-9)) return m * power;
    }
    power *= 10.0;
  }
}

std::vector<Tick> LinearTicks(double lo, double hi, int maxTicks) {
  std::vector<Tick> ticks;
  // An infinite or NaN range (a sound of +-3.4e38 floats has an infinite dB range) has no
  // ticks; the loop below is bounded whatever the range.
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi >= lo)) return ticks;
  const double step = NiceStep(hi - lo, maxTicks);
  if (!std::isfinite(step) || !(step > 0.0)) return ticks;
  const int decimals = DecimalsFor(step);
  const double first = std::ceil(lo / step - 1e-9);
  if (!(std::fabs(first) < 1e15)) return ticks;  // beyond exact integers in a double
  const long long limit = 2LL * std::max(maxTicks, 1) + 2;
  for (long long i = static_cast<long long>(first), k = 0; k < limit; ++i, ++k) {
    const double v = static_cast<double>(i) * step;
    if (v > hi + step * 1e-9) break;
    ticks.push_back({v, FixedLabel(v, decimals)});
  }
  return ticks;
}

std::string FrequencyLabel(double hz) {
  if (hz < 1000.0) return FixedLabel(hz, DecimalsFor(hz));
  const double k = hz / 1000.0;
  return FixedLabel(k, std::min(DecimalsFor(k), 1)) + "k";
}

std::vector<Tick> LinearFrequencyTicks(double lo, double hi, int maxTicks) {
  std::vector<Tick> ticks = LinearTicks(lo, hi, maxTicks);
  for (Tick& t : ticks) t.label = FrequencyLabel(t.value);
  return ticks;
}

std::vector<Tick> LogFrequencyTicks(double lo, double hi) {
  std::vector<Tick> ticks;
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi)) return ticks;
  for (double power = std::pow(10.0, std::floor(std::log10(lo))); power <= hi; power *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * power;
      if (v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9)) ticks.push_back({v, FrequencyLabel(v)});
    }
  }
  return ticks;
}

}  // namespace msd::render
