#include "fileformats/sound_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fileformats/axis_ticks.h"

namespace msd::render {

namespace {

std::vector<DeviationSpan> PerSecond(const CompareResult& r, const Spectrogram& s) {
  std::vector<DeviationSpan> out;
  for (int f = 0; f < static_cast<int>(r.frameLsd.size()); ++f) {
    const auto second = static_cast<std::size_t>(std::floor(s.FrameSeconds(f)));
    while (out.size() <= second) {
      const double lo = static_cast<double>(out.size());
      out.push_back({lo, lo + 1.0});
    }
    out[second].worstFrameDb = std::max(out[second].worstFrameDb, r.frameLsd[f]);
    out[second].largestDb = std::max(out[second].largestDb, r.frameLargestDb[f]);
  }
  return out;
}

// Octave bands centred on 1 kHz·2^k (edges at centre/√2 and centre·√2); bin 0 (DC) joins the
// lowest band that is used.
std::vector<DeviationSpan> PerOctave(const CompareResult& r, const Spectrogram& s) {
  std::vector<DeviationSpan> out;
  std::vector<long long> cells;
  const double lowest = 1000.0 * std::pow(2.0, -6.5);  // 11 Hz: the 15.6 Hz band's lower edge
  for (int b = 0; b < static_cast<int>(r.binLargestDb.size()); ++b) {
    const double hz = std::max(s.BinFrequency(b), lowest);
    const auto band = static_cast<std::size_t>(std::floor(std::log2(hz / lowest)));
    while (out.size() <= band) {
      const double lo = lowest * std::pow(2.0, static_cast<double>(out.size()));
      out.push_back({lo, 2.0 * lo});
      cells.push_back(0);
    }
    out[band].largestDb = std::max(out[band].largestDb, r.binLargestDb[b]);
    out[band].meanDb += r.binSumAbsDb[b];
    cells[band] += r.binCells[b];
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i].meanDb = cells[i] > 0 ? out[i].meanDb / static_cast<double>(cells[i]) : 0.0;
  return out;
}

std::string Figure(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

std::vector<float> Channel(const WavData& data, int channel) {
  const std::size_t frames = data.frames();
  std::vector<float> out(frames);
  for (std::size_t f = 0; f < frames; ++f) out[f] = data.interleaved[f * data.channels + channel];
  return out;
}

Spectrogram KeepBinsBelow(const Spectrogram& s, double maxHz) {
  if (maxHz <= 0.0) return s;
  Spectrogram out = s;
  const int bins = std::min(s.bins(), static_cast<int>(std::floor(maxHz / s.binHz())) + 1);
  out.db = s.db.LeftColumns(bins);
  return out;
}

SoundComparison CompareSounds(const WavData& ref, const WavData& cand,
                              const SoundCompareOptions& o) {
  if (ref.sampleRate != cand.sampleRate)
    throw std::invalid_argument("sample rates differ: " + std::to_string(ref.sampleRate) +
                                " Hz against " + std::to_string(cand.sampleRate) + " Hz");
  if (ref.channels != cand.channels)
    throw std::invalid_argument("channel counts differ: " + std::to_string(ref.channels) +
                                " against " + std::to_string(cand.channels));
  if (ref.frames() == 0 || cand.frames() == 0) throw std::invalid_argument("a sound is empty");
  SoundComparison out;
  out.tolerance = o.tolerance;
  out.channels = ref.channels;
  out.sampleRate = ref.sampleRate;
  out.referenceFrames = ref.frames();
  out.candidateFrames = cand.frames();
  out.lengthsDiffer = out.referenceFrames != out.candidateFrames;
  const std::size_t frames = std::min(out.referenceFrames, out.candidateFrames);
  SpectrogramOptions so;
  so.fftSize = o.fftSize;
  so.hop = o.hop;
  for (int c = 0; c < ref.channels; ++c) {
    std::vector<float> a = Channel(ref, c), b = Channel(cand, c);
    a.resize(frames);
    b.resize(frames);
    out.reference.push_back(KeepBinsBelow(ComputeSpectrogram(a, ref.sampleRate, so), o.maxHz));
    out.candidate.push_back(KeepBinsBelow(ComputeSpectrogram(b, ref.sampleRate, so), o.maxHz));
  }
  out.metric = CompareSpectrogramSets(out.reference, out.candidate, o.tolerance);
  out.perChannel = CompareEachChannel(out.reference, out.candidate, o.tolerance);
  out.same = out.metric.passed && out.DifferingChannels().empty() && !out.lengthsDiffer;
  const Spectrogram& s = out.reference.front();
  if (out.metric.worstFrame >= 0) out.worstSeconds = s.FrameSeconds(out.metric.worstFrame);
  if (out.metric.largestBin >= 0) out.largestHz = s.BinFrequency(out.metric.largestBin);
  out.perSecond = PerSecond(out.metric, s);
  out.perOctave = PerOctave(out.metric, s);
  return out;
}

std::vector<int> SoundComparison::DifferingChannels() const {
  std::vector<int> out;
  for (std::size_t c = 0; c < perChannel.size(); ++c)
    if (!perChannel[c].passed) out.push_back(static_cast<int>(c));
  return out;
}

std::string SoundComparison::Line() const {
  std::string line = std::string(same ? "same" : "differs") + ": mean " + Figure(metric.meanAbsDb) +
                     " dB (tolerance " + Figure(tolerance.meanAbsDb) + "), worst frame " +
                     Figure(metric.worstFrameLsd) + " dB at " + FixedLabel(worstSeconds, 2) +
                     " s (tolerance " + Figure(tolerance.worstFrameLsd) +
                     "), largest bin deviation " + Figure(metric.largestDb) + " dB at " +
                     FixedLabel(largestHz, 1) + " Hz";
  if (channels > 1)
    for (int c : DifferingChannels())
      line += "; channel " + std::to_string(c + 1) + " differs: mean " +
              Figure(perChannel[c].meanAbsDb) + " dB, worst frame " +
              Figure(perChannel[c].worstFrameLsd) + " dB";
  return line;
}

}  // namespace msd::render
