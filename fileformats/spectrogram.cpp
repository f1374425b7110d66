#include "fileformats/spectrogram.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

namespace msd::render {

Spectrogram ComputeSpectrogram(std::span<const float> mono, double sampleRate,
                               const SpectrogramOptions& options) {
  const int n = options.fftSize;
  if (!(sampleRate > 0.0)) throw std::invalid_argument("spectrogram: sample rate must be > 0");
  if (n < 2 || n % 2 != 0) throw std::invalid_argument("spectrogram: FFT size must be even");
  if (options.hop <= 0) throw std::invalid_argument("spectrogram: hop must be > 0");

  // Periodic Hann window: w[i] = 0.5 - 0.5 cos(2 pi i / N).
  std::vector<float> window(n);
  double windowSum = 0.0;
  for (int i = 0; i < n; ++i) {
    window[i] = static_cast<float>(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / n));
    windowSum += window[i];
  }
  const float scale = static_cast<float>(2.0 / windowSum);

  const long long length = static_cast<long long>(mono.size());
  const long long frameCount = length / options.hop + 1;
  if (frameCount > kMaxSpectrogramFrames)
    throw std::invalid_argument("spectrogram: " + std::to_string(frameCount) + " frames; at most " +
                                std::to_string(kMaxSpectrogramFrames) +
                                " (a larger hop, or a shorter sound)");
  const int frames = static_cast<int>(frameCount);
  const int bins = n / 2 + 1;
  if (frameCount * bins > kMaxSpectrogramCells)
    throw std::invalid_argument("spectrogram: " + std::to_string(frameCount) + " frames x " +
                                std::to_string(bins) +
                                " bins = " + std::to_string(frameCount * bins) +
                                " cells; at most " + std::to_string(kMaxSpectrogramCells) +
                                " (a larger hop, a smaller FFT, or a shorter sound)");

  Spectrogram out;
  out.sampleRate = sampleRate;
  out.fftSize = n;
  out.hop = options.hop;
  out.floorDb = options.floorDb;
  out.db.Resize(frames, bins);

  Eigen::FFT<float> fft;
  fft.SetFlag(Eigen::FFT<float>::HalfSpectrum);
  std::vector<float> frame(n);
  std::vector<std::complex<float>> spectrum;
  // Magnitudes below this give floorDb; comparing magnitudes saves a log per quiet bin.
  const float floorMagnitude = std::pow(10.0f, options.floorDb / 20.0f);
  for (int k = 0; k < frames; ++k) {
    const long long start = static_cast<long long>(k) * options.hop - n / 2;
    for (int i = 0; i < n; ++i) {
      const long long s = start + i;
      frame[i] = (s >= 0 && s < length) ? mono[static_cast<std::size_t>(s)] * window[i] : 0.0f;
    }
    fft.fwd(spectrum, frame);
    for (int b = 0; b < bins; ++b) {
      // DC and Nyquist have no mirror image: half the scale makes a constant read its level.
      const float binScale = (b == 0 || b == n / 2) ? 0.5f * scale : scale;
      const float magnitude = std::abs(spectrum[b]) * binScale;
      out.db(k, b) = magnitude > floorMagnitude ? 20.0f * std::log10(magnitude) : options.floorDb;
    }
  }
  return out;
}

}  // namespace msd::render
