#pragma once

// Spectrum helpers for the synth tests: Hann-windowed FFT (Eigen's unsupported FFT) and the
// bin of the largest peak.

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace msd::synth::test {

// Magnitudes of bins 0..N/2 of the Hann-windowed signal (N = x.size()).
inline std::vector<double> MagnitudeSpectrum(const std::vector<float>& x) {
  const std::size_t n = x.size();
  std::vector<double> windowed(n);
  for (std::size_t i = 0; i < n; ++i) {
    windowed[i] = x[i] * (0.5 - 0.5 * std::cos(2.0 * M_PI * static_cast<double>(i) / n));
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, windowed);
  std::vector<double> mag(n / 2 + 1);
  for (std::size_t k = 0; k <= n / 2; ++k) mag[k] = std::abs(spectrum[k]);
  return mag;
}

inline std::size_t PeakBin(const std::vector<float>& x) {
  const std::vector<double> mag = MagnitudeSpectrum(x);
  std::size_t best = 1;
  for (std::size_t k = 1; k < mag.size(); ++k) {
    if (mag[k] > mag[best]) best = k;
  }
  return best;
}

// Peak frequency in Hz, refined by parabolic interpolation of the log magnitudes.
inline double PeakFrequency(const std::vector<float>& x, double sampleRate) {
  const std::vector<double> mag = MagnitudeSpectrum(x);
  const std::size_t k = PeakBin(x);
  double offset = 0.0;
  if (k > 0 && k + 1 < mag.size()) {
    const double a = std::log(mag[k - 1] + 1e-30);
    const double b = std::log(mag[k] + 1e-30);
    const double c = std::log(mag[k + 1] + 1e-30);
    offset = 0.5 * (a - c) / (a - 2.0 * b + c);
  }
  return (static_cast<double>(k) + offset) * sampleRate / static_cast<double>(x.size());
}

inline std::size_t ExpectedBin(double hz, double sampleRate, std::size_t n) {
  return static_cast<std::size_t>(std::lround(hz * static_cast<double>(n) / sampleRate));
}

}  // namespace msd::synth::test
