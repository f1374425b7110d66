#pragma once
// Tick positions and labels for the spectrogram's axes.

#include <string>
#include <vector>

namespace msd::render {

struct Tick {
  double value;
  std::string label;
};

// 1, 2 or 5 times a power of ten, the smallest such step giving at most maxTicks intervals.
double NiceStep(double span, int maxTicks);

// Ticks at multiples of a nice step in [lo, hi], labelled with as many decimals as the step
// needs ("0", "0.5", "1"; "0.25").
std::vector<Tick> LinearTicks(double lo, double hi, int maxTicks);

// Frequency ticks for a linear axis: like LinearTicks, labelled "500", "1k", "1.5k", "10k".
std::vector<Tick> LinearFrequencyTicks(double lo, double hi, int maxTicks);

// Frequency ticks for a log axis: 1, 2, 5 times powers of ten in [lo, hi], labelled as above.
std::vector<Tick> LogFrequencyTicks(double lo, double hi);

// value with exactly `decimals` digits after the point ("0.50" for 0.5, 2), as printf's %.*f.
std::string FixedLabel(double value, int decimals);

// "20", "500", "1k", "1.5k", "12k".
std::string FrequencyLabel(double hz);

}  // namespace msd::render
