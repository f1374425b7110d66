#include "fileformats/axis_ticks.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace msd::render {

namespace {

std::string Fixed(double value, int decimals) {
  char buffer[64];
  const auto r =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  return std::string(buffer, r.ptr);
}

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
  const double step = NiceStep(hi - lo, maxTicks);
  const int decimals = DecimalsFor(step);
  for (long long i = static_cast<long long>(std::ceil(lo / step - 1e-9));; ++i) {
    const double v = i * step;
    if (v > hi + step * 1e-9) break;
    ticks.push_back({v, Fixed(v, decimals)});
  }
  return ticks;
}

std::string FrequencyLabel(double hz) {
  if (hz < 1000.0) return Fixed(hz, DecimalsFor(hz));
  const double k = hz / 1000.0;
  return Fixed(k, std::min(DecimalsFor(k), 1)) + "k";
}

std::vector<Tick> LinearFrequencyTicks(double lo, double hi, int maxTicks) {
  std::vector<Tick> ticks = LinearTicks(lo, hi, maxTicks);
  for (Tick& t : ticks) t.label = FrequencyLabel(t.value);
  return ticks;
}

std::vector<Tick> LogFrequencyTicks(double lo, double hi) {
  std::vector<Tick> ticks;
  if (!(lo > 0.0) || !(hi > lo)) return ticks;
  for (double power = std::pow(10.0, std::floor(std::log10(lo))); power <= hi; power *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * power;
      if (v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9)) ticks.push_back({v, FrequencyLabel(v)});
    }
  }
  return ticks;
}

}  // namespace msd::render
