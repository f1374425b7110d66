#include "fileformats/spectral_features.h"

#include <algorithm>
#include <cmath>

namespace msd::render {

namespace {

struct BinRange {
  int first, last;  // inclusive; first > last when empty
};

BinRange BinsIn(const Spectrogram& s, double loHz, double hiHz) {
  const double hi = hiHz > 0.0 ? hiHz : s.BinFrequency(s.bins() - 1);
  BinRange r;
  r.first = std::max(0, static_cast<int>(std::ceil(loHz / s.binHz() - 1e-9)));
  r.last = std::min(s.bins() - 1, static_cast<int>(std::floor(hi / s.binHz() + 1e-9)));
  return r;
}

}  // namespace

std::vector<double> SpectralCentroid(const Spectrogram& s, double loHz, double hiHz) {
  const BinRange r = BinsIn(s, loHz, hiHz);
  std::vector<double> out(s.frames(), 0.0);
  for (int f = 0; f < s.frames(); ++f) {
    double weighted = 0.0, total = 0.0;
    for (int k = r.first; k <= r.last; ++k) {
      if (s.db(f, k) <= s.floorDb) continue;
      const double magnitude = std::pow(10.0, s.db(f, k) / 20.0);
      weighted += s.BinFrequency(k) * magnitude;
      total += magnitude;
    }
    if (total > 0.0) out[f] = weighted / total;
  }
  return out;
}

std::vector<double> DominantPeakHz(const Spectrogram& s, double loHz, double hiHz) {
  const BinRange r = BinsIn(s, loHz, hiHz);
  std::vector<double> out(s.frames(), 0.0);
  for (int f = 0; f < s.frames() && r.first <= r.last; ++f) {
    int best = r.first;
    for (int k = r.first + 1; k <= r.last; ++k) {
      if (s.db(f, k) > s.db(f, best)) best = k;
    }
    if (s.db(f, best) <= s.floorDb) continue;
    double offset = 0.0;
    if (best > 0 && best < s.bins() - 1) {
      // Vertex of the parabola through (-1, a), (0, b), (1, c): p = (a - c) / (2 (a - 2b + c)).
      const double a = s.db(f, best - 1), b = s.db(f, best), c = s.db(f, best + 1);
      const double curvature = a - 2.0 * b + c;
      if (curvature < 0.0) offset = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
    }
    out[f] = (best + offset) * s.binHz();
  }
  return out;
}

std::vector<double> BandEnergyDb(const Spectrogram& s, double loHz, double hiHz) {
  const BinRange r = BinsIn(s, loHz, hiHz);
  std::vector<double> out(s.frames(), s.floorDb);
  for (int f = 0; f < s.frames(); ++f) {
    double power = 0.0;
    for (int k = r.first; k <= r.last; ++k) {
      if (s.db(f, k) > s.floorDb) power += std::pow(10.0, s.db(f, k) / 10.0);
    }
    if (power > 0.0) out[f] = std::max<double>(s.floorDb, 10.0 * std::log10(power));
  }
  return out;
}

}  // namespace msd::render
