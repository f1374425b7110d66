#pragma once
// Two sound files compared channel by channel through the STFT and the regression metric
// (docs/spectrogram.md, docs/regression.md): what `msdsynth compare` and `msdsynth check` run.
//
// Each channel's spectrogram (bins up to maxHz) is compared with CompareSpectrogramSets, so a
// swapped pan is seen, and each channel on its own (CompareEachChannel): a sound differs when
// any one of its channels does, however many (up to 64) agree. Sounds of different lengths are
// compared over the shorter one and fail. Different rates or channel counts cannot be compared:
// they throw.

#include <string>
#include <vector>

#include "fileformats/spectrogram.h"
#include "fileformats/spectrogram_compare.h"
#include "fileformats/wav_reader.h"

namespace msd::render {

// The defaults are those of the project's goldens (tests/golden).
struct SoundCompareOptions {
  int fftSize = 4096;  // 11.7 Hz bins at 48 kHz
  int hop = 2400;      // 50 ms at 48 kHz
  double maxHz = 0.0;  // keep the bins at or below this; 0: up to Nyquist
  CompareTolerance tolerance{60.0, 0.5, 3.0};
};

// The largest deviations within one second of the sound or one octave band.
struct DeviationSpan {
  double lo = 0.0, hi = 0.0;  // seconds, or Hz
  double worstFrameDb = 0.0;  // the largest frame LSD (seconds only)
  double largestDb = 0.0;     // the largest |dB difference| of a cell
  double meanDb = 0.0;        // the mean |dB difference| of the active cells (bands only)
};

struct SoundComparison {
  CompareResult metric;  // the channels as one set (fileformats/spectrogram_compare.h)
  // Each channel on its own, over the set's active cells: one result a channel.
  std::vector<CompareResult> perChannel;
  CompareTolerance tolerance;
  int channels = 0;
  double sampleRate = 0.0;
  std::size_t referenceFrames = 0, candidateFrames = 0;
  bool lengthsDiffer = false;
  bool same = false;          // the set and every channel passed, and the lengths agree
  double worstSeconds = 0.0;  // the worst frame's time
  double largestHz = 0.0;     // the largest cell's frequency
  std::vector<DeviationSpan> perSecond, perOctave;
  // The compared spectrograms, one per channel (bins up to maxHz), for the diff picture.
  std::vector<Spectrogram> reference, candidate;

  // The channels (0-based) whose own result failed.
  std::vector<int> DifferingChannels() const;

  // "same|differs: mean M dB (tolerance D), worst frame W dB at T s (tolerance F), largest bin
  // deviation B dB at HZ Hz", then, for a sound of more than one channel with channels that
  // differ, "; channel C differs: mean M dB, worst frame W dB" for each (1-based).
  std::string Line() const;
};

// One channel of interleaved frames.
std::vector<float> Channel(const WavData& data, int channel);

// The bins at or below maxHz (all when maxHz <= 0).
Spectrogram KeepBinsBelow(const Spectrogram& s, double maxHz);

// Throws std::invalid_argument when rates or channel counts differ or a sound is empty.
SoundComparison CompareSounds(const WavData& reference, const WavData& candidate,
                              const SoundCompareOptions& options = {});

}  // namespace msd::render
