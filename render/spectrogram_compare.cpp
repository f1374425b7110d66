#include "render/spectrogram_compare.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace msd::render {

namespace {

std::string Num(double v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 4);
  return std::string(buffer, r.ptr);
}

}  // namespace

CompareResult CompareSpectrograms(const Spectrogram& a, const Spectrogram& b,
                                  const CompareTolerance& tol) {
  CompareResult result;
  result.sameShape = a.frames() == b.frames() && a.bins() == b.bins() &&
                     a.sampleRate == b.sampleRate && a.hop == b.hop && a.fftSize == b.fftSize;
  if (!result.sameShape) return result;
  if (a.frames() == 0 || a.bins() == 0) {
    result.passed = true;
    return result;
  }

  const float threshold =
      std::max(a.db.maxCoeff(), b.db.maxCoeff()) - static_cast<float>(tol.activeRangeDb);
  double sumAbs = 0.0;
  for (int f = 0; f < a.frames(); ++f) {
    double sumSquares = 0.0;
    int cells = 0;
    for (int k = 0; k < a.bins(); ++k) {
      const float x = a.db(f, k);
      const float y = b.db(f, k);
      if (x < threshold && y < threshold) continue;
      const double d = static_cast<double>(x) - y;
      sumAbs += std::fabs(d);
      sumSquares += d * d;
      ++cells;
    }
    if (cells == 0) continue;
    result.activeCells += cells;
    const double lsd = std::sqrt(sumSquares / cells);
    if (result.worstFrame < 0 || lsd > result.worstFrameLsd) {
      result.worstFrameLsd = lsd;
      result.worstFrame = f;
    }
  }
  if (result.activeCells > 0) result.meanAbsDb = sumAbs / result.activeCells;
  result.passed = result.meanAbsDb <= tol.meanAbsDb && result.worstFrameLsd <= tol.worstFrameLsd;
  return result;
}

std::string CompareResult::Summary(const CompareTolerance& tol) const {
  if (!sameShape) return "FAIL: spectrograms differ in shape (frames, bins, rate, FFT size or hop)";
  return std::string(passed ? "pass" : "FAIL") + ": mean |dB diff| " + Num(meanAbsDb) + " (tol " +
         Num(tol.meanAbsDb) + "), worst frame LSD " + Num(worstFrameLsd) + " dB at frame " +
         std::to_string(worstFrame) + " (tol " + Num(tol.worstFrameLsd) + "), " +
         std::to_string(activeCells) + " active cells";
}

}  // namespace msd::render
