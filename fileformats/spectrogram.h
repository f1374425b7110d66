#pragma once
// Short-time Fourier transform of a mono signal, as magnitudes in dB.
//
// Frame k is centred on sample k*hop: it covers samples [k*hop - N/2, k*hop + N/2), with zeros
// outside the signal, and is weighted by a periodic Hann window. There are floor(len/hop) + 1
// frames. Magnitudes are scaled by 2/sum(window), so a full-scale sine (amplitude 1) that sits
// on a bin reads 0 dB (and a constant of 1 reads 0 dB at DC); dB = 20*log10(magnitude), floored at
// floorDb.

#include <span>

#include <Eigen/Core>

namespace msd::render {

// The most frames one spectrogram holds (2^20), checked before anything is allocated.
inline constexpr long long kMaxSpectrogramFrames = 1LL << 20;
// And frames x bins (the dB matrix, 4 B a cell: 128 MB): --fft 65536 --hop 2 on 2 s asked for
// 12 GB.
inline constexpr long long kMaxSpectrogramCells = 1LL << 25;

struct SpectrogramOptions {
  int fftSize = 2048;  // N: a power of two is fastest but any even size works
  int hop = 512;
  float floorDb = -120.0f;
};

struct Spectrogram {
  Eigen::MatrixXf db;  // frames() x bins(): row k is frame k, column b is bin b
  double sampleRate = 0.0;
  int fftSize = 0;
  int hop = 0;
  float floorDb = -120.0f;

  int frames() const { return static_cast<int>(db.rows()); }
  int bins() const { return static_cast<int>(db.cols()); }  // fftSize/2 + 1
  double binHz() const { return sampleRate / fftSize; }
  double BinFrequency(int bin) const { return bin * binHz(); }
  double FrameSeconds(int frame) const { return static_cast<double>(frame) * hop / sampleRate; }
};

// Throws std::invalid_argument on a non-positive rate, an odd or non-positive size or hop.
Spectrogram ComputeSpectrogram(std::span<const float> mono, double sampleRate,
                               const SpectrogramOptions& options = {});

}  // namespace msd::render
