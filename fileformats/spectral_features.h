#pragma once
// Per-frame measures of a spectrogram, for the instruments' behaviour tests.

#include <vector>

#include "fileformats/spectrogram.h"

namespace msd::render {

// Amplitude-weighted mean frequency of each frame, in Hz: sum(f_k |X_k|) / sum(|X_k|) over bins
// in [loHz, hiHz] (hiHz <= 0: up to Nyquist), with |X_k| = 10^(dB/20). Bins at the floor count
// as silence; a silent frame gives 0.
std::vector<double> SpectralCentroid(const Spectrogram& spectrogram, double loHz = 0.0,
                                     double hiHz = 0.0);

// Frequency of the loudest bin of each frame within [loHz, hiHz] (hiHz <= 0: up to Nyquist),
// refined by a parabola through the dB values of that bin and its two neighbours. A silent
// frame gives 0.
std::vector<double> DominantPeakHz(const Spectrogram& spectrogram, double loHz = 0.0,
                                   double hiHz = 0.0);

// Energy of each frame in the bins whose centre is within [loHz, hiHz] (hiHz <= 0: up to
// Nyquist), in dB:
// 10*log10(sum |X_k|^2), floored at the spectrogram's floor.
std::vector<double> BandEnergyDb(const Spectrogram& spectrogram, double loHz, double hiHz);

}  // namespace msd::render
