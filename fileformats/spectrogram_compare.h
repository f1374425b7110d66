#pragma once
// The spectrogram regression metric (docs/spectrogram.md).
//
// Two spectrograms of the same shape are compared over their active cells: the cells where
// either is within activeRangeDb of the louder of the two maxima. Over those cells:
//   meanAbsDb     = mean |a - b| in dB;
//   worstFrameLsd = max over frames of sqrt(mean over the frame's active cells of (a - b)^2),
//                   the log-spectral distance in dB (a frame with no active cell scores 0).
// They pass when meanAbsDb <= tolerance.meanAbsDb and worstFrameLsd <= tolerance.worstFrameLsd.
//
// Several channels are compared as one set: the active threshold is taken from the loudest
// cell of any channel, the mean pools the active cells of every channel, and the worst frame
// and the largest cell are the worst over the channels.

#include <span>
#include <string>
#include <vector>

#include "fileformats/spectrogram.h"

namespace msd::render {

struct CompareTolerance {
  double activeRangeDb = 60.0;
  double meanAbsDb = 1.0;
  double worstFrameLsd = 6.0;
};

struct CompareResult {
  bool sameShape = false;  // false: frames, bins, rate or hop differ, and the result fails
  long long activeCells = 0;
  double meanAbsDb = 0.0;
  double worstFrameLsd = 0.0;
  int worstFrame = -1;  // -1 when no frame has an active cell
  int worstChannel = -1;
  // The active cell with the largest |a - b|: its value, frame, bin and channel (-1: none).
  double largestDb = 0.0;
  int largestFrame = -1;
  int largestBin = -1;
  int largestChannel = -1;
  // Per frame (over the channels): the largest LSD and the largest |a - b|; 0 without active
  // cells. Per bin (over frames and channels): the largest |a - b|, the sum of |a - b| and
  // the count of active cells.
  std::vector<double> frameLsd, frameLargestDb;
  std::vector<double> binLargestDb, binSumAbsDb;
  std::vector<long long> binCells;
  bool passed = false;

  // One line for a test failure message, e.g.
  // "FAIL: mean |dB diff| 12.3 (tol 1), worst frame LSD 25.1 dB at frame 40 (tol 6), 812 cells".
  std::string Summary(const CompareTolerance& tolerance) const;
};

CompareResult CompareSpectrograms(const Spectrogram& reference, const Spectrogram& candidate,
                                  const CompareTolerance& tolerance = {});

// The channels of two sounds, channel c of one against channel c of the other. The sets must
// have the same size and every pair the same shape.
CompareResult CompareSpectrogramSets(std::span<const Spectrogram> reference,
                                     std::span<const Spectrogram> candidate,
                                     const CompareTolerance& tolerance = {});

// Each channel on its own, over the set's active cells (the threshold from the loudest cell of
// any channel, as above): a channel that differs fails its own result even when the pooled
// mean of many channels would hide it. One result a channel; all fail when the shapes differ.
std::vector<CompareResult> CompareEachChannel(std::span<const Spectrogram> reference,
                                              std::span<const Spectrogram> candidate,
                                              const CompareTolerance& tolerance = {});

}  // namespace msd::render
