#pragma once
// Short-time Fourier transform of a mono signal, as magnitudes in dB.
//
// Frame k is centred on sample k*hop: it covers samples [k*hop - N/2, k*hop + N/2), with zeros
// outside the signal, and is weighted by a periodic Hann window. There are floor(len/hop) + 1
// frames. Magnitudes are scaled by 2/sum(window), so a full-scale sine (amplitude 1) that sits
// on a bin reads 0 dB (and a constant of 1 reads 0 dB at DC); dB = 20*log10(magnitude), floored at
// floorDb.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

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

// A rows x columns table of floats in one std::vector, row by row. It keeps Eigen out of the
// units that read spectrograms: Eigen/Core preprocessed to 132,000 lines in each of them
// (issue 25); only spectrogram.cpp's FFT uses Eigen now.
class DbMatrix {
 public:
  DbMatrix() = default;
  DbMatrix(int rows, int columns, float value = 0.0f)
      : rows_(rows),
        columns_(columns),
        cells_(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns), value) {}

  int rows() const { return rows_; }
  int cols() const { return columns_; }
  // Every cell becomes `value`.
  void Resize(int rows, int columns, float value = 0.0f) { *this = DbMatrix(rows, columns, value); }

  float& operator()(int row, int column) { return cells_[Cell(row, column)]; }
  float operator()(int row, int column) const { return cells_[Cell(row, column)]; }
  std::span<const float> Row(int row) const {
    return std::span<const float>(cells_).subspan(Cell(row, 0), static_cast<std::size_t>(columns_));
  }

  // The largest and the smallest cell; -inf and +inf when the matrix is empty.
  float Max() const {
    return cells_.empty() ? -std::numeric_limits<float>::infinity()
                          : *std::max_element(cells_.begin(), cells_.end());
  }
  float Min() const {
    return cells_.empty() ? std::numeric_limits<float>::infinity()
                          : *std::min_element(cells_.begin(), cells_.end());
  }
  // The first `columns` columns of every row.
  DbMatrix LeftColumns(int columns) const {
    DbMatrix out(rows_, columns);
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < columns; ++c) out(r, c) = (*this)(r, c);
    return out;
  }

 private:
  std::size_t Cell(int row, int column) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(column);
  }

  int rows_ = 0;
  int columns_ = 0;
  std::vector<float> cells_;
};

struct Spectrogram {
  DbMatrix db;  // frames() x bins(): row k is frame k, column b is bin b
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
