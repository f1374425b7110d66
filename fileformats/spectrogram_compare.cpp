#include "fileformats/spectrogram_compare.h"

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

bool SameShape(const Spectrogram& a, const Spectrogram& b) {
  return a.frames() == b.frames() && a.bins() == b.bins() && a.sampleRate == b.sampleRate &&
         a.hop == b.hop && a.fftSize == b.fftSize;
}

}  // namespace

CompareResult CompareSpectrograms(const Spectrogram& a, const Spectrogram& b,
                                  const CompareTolerance& tol) {
  return CompareSpectrogramSets(std::span(&a, 1), std::span(&b, 1), tol);
}

namespace {

bool SameShapes(std::span<const Spectrogram> as, std::span<const Spectrogram> bs) {
  bool same = !as.empty() && as.size() == bs.size();
  for (std::size_t c = 0; same && c < as.size(); ++c)
    same = SameShape(as[c], as[0]) && SameShape(as[c], bs[c]);
  return same;
}

// The active cells' threshold: activeRangeDb below the loudest cell of any channel of either.
float ActiveThreshold(std::span<const Spectrogram> as, std::span<const Spectrogram> bs,
                      const CompareTolerance& tol) {
  float loudest = -1e30f;
  for (std::size_t c = 0; c < as.size(); ++c)
    loudest = std::max({loudest, as[c].db.Max(), bs[c].db.Max()});
  return loudest - static_cast<float>(tol.activeRangeDb);
}

// A result of `frames` x `bins`, with nothing counted yet.
CompareResult Empty(int frames, int bins) {
  CompareResult result;
  result.sameShape = true;
  result.frameLsd.assign(frames, 0.0);
  result.frameLargestDb.assign(frames, 0.0);
  result.binLargestDb.assign(bins, 0.0);
  result.binSumAbsDb.assign(bins, 0.0);
  result.binCells.assign(bins, 0);
  return result;
}

// Channel `channel`'s active cells added into `result`; their |a - b| summed into `sumAbs`.
void AddChannel(const Spectrogram& a, const Spectrogram& b, float threshold, int channel,
                CompareResult& result, double& sumAbs) {
  for (int f = 0; f < a.frames(); ++f) {
    double sumSquares = 0.0;
    int cells = 0;
    for (int k = 0; k < a.bins(); ++k) {
      const float x = a.db(f, k);
      const float y = b.db(f, k);
      if (x < threshold && y < threshold) continue;
      const double d = static_cast<double>(x) - y;
      const double ad = std::fabs(d);
      sumAbs += ad;
      sumSquares += d * d;
      ++cells;
      result.binSumAbsDb[k] += ad;
      ++result.binCells[k];
      result.binLargestDb[k] = std::max(result.binLargestDb[k], ad);
      result.frameLargestDb[f] = std::max(result.frameLargestDb[f], ad);
      if (result.largestFrame < 0 || ad > result.largestDb) {
        result.largestDb = ad;
        result.largestFrame = f;
        result.largestBin = k;
        result.largestChannel = channel;
      }
    }
    if (cells == 0) continue;
    result.activeCells += cells;
    const double lsd = std::sqrt(sumSquares / cells);
    result.frameLsd[f] = std::max(result.frameLsd[f], lsd);
    if (result.worstFrame < 0 || lsd > result.worstFrameLsd) {
      result.worstFrameLsd = lsd;
      result.worstFrame = f;
      result.worstChannel = channel;
    }
  }
}

void Judge(CompareResult& result, double sumAbs, const CompareTolerance& tol) {
  if (result.activeCells > 0) result.meanAbsDb = sumAbs / result.activeCells;
  result.passed = result.meanAbsDb <= tol.meanAbsDb && result.worstFrameLsd <= tol.worstFrameLsd;
}

}  // namespace

CompareResult CompareSpectrogramSets(std::span<const Spectrogram> as,
                                     std::span<const Spectrogram> bs, const CompareTolerance& tol) {
  if (!SameShapes(as, bs)) return CompareResult{};
  CompareResult result = Empty(as[0].frames(), as[0].bins());
  if (as[0].frames() == 0 || as[0].bins() == 0) {
    result.passed = true;
    return result;
  }
  const float threshold = ActiveThreshold(as, bs, tol);
  double sumAbs = 0.0;
  for (std::size_t c = 0; c < as.size(); ++c)
    AddChannel(as[c], bs[c], threshold, static_cast<int>(c), result, sumAbs);
  Judge(result, sumAbs, tol);
  return result;
}

std::vector<CompareResult> CompareEachChannel(std::span<const Spectrogram> as,
                                              std::span<const Spectrogram> bs,
                                              const CompareTolerance& tol) {
  std::vector<CompareResult> out;
  if (!SameShapes(as, bs)) return std::vector<CompareResult>(std::max(as.size(), bs.size()));
  const bool empty = as[0].frames() == 0 || as[0].bins() == 0;
  const float threshold = empty ? 0.0f : ActiveThreshold(as, bs, tol);
  for (std::size_t c = 0; c < as.size(); ++c) {
    CompareResult r = Empty(as[0].frames(), as[0].bins());
    double sumAbs = 0.0;
    if (!empty) AddChannel(as[c], bs[c], threshold, static_cast<int>(c), r, sumAbs);
    Judge(r, sumAbs, tol);
    out.push_back(std::move(r));
  }
  return out;
}

std::string CompareResult::Summary(const CompareTolerance& tol) const {
  if (!sameShape) return "FAIL: spectrograms differ in shape (frames, bins, rate, FFT size or hop)";
  return std::string(passed ? "pass" : "FAIL") + ": mean |dB diff| " + Num(meanAbsDb) + " (tol " +
         Num(tol.meanAbsDb) + "), worst frame LSD " + Num(worstFrameLsd) + " dB at frame " +
         std::to_string(worstFrame) + " (tol " + Num(tol.worstFrameLsd) + "), " +
         std::to_string(activeCells) + " active cells";
}

}  // namespace msd::render
