// Frequency and decay of a recorded oscillation (issue 6).
//
// Every integrator of the engine is, on a linear oscillator, a fixed linear map per tick on a
// two-value state, so by Cayley-Hamilton the recorded position obeys exactly
// x[n+2] = a x[n+1] - b x[n], with z^2 - a z + b the map's characteristic polynomial. A least
// squares fit of (a, b) over the whole record (Prony's method of order 2) gives its roots
// r e^{±jθ}: θ is the frequency in radians per tick, -ln r the decay rate. Unlike a DFT peak
// it has no window or bin bias, and it works for a record of one period as for a thousand.
#pragma once

#include <cstddef>
#include <span>

namespace msd::analysis {

struct OscillationFit {
  bool oscillates = false;  // complex roots; false for a real (over-damped) pair
  double omega = 0;         // θ, radians per tick
  double radius = 0;        // r = |z|; the decay rate is -ln r per tick
  double residual = 0;      // rms of the fit's equation error, relative to the rms of x
};

// Fit over x[0 .. x.size()); needs at least 8 samples.
OscillationFit FitOscillation(std::span<const double> x);

// The number of samples from the start to the last one with |x| >= threshold (at least 8 or
// x.size()): a damped record is cut where it reaches the rounding floor.
std::size_t UsefulLength(std::span<const double> x, double threshold);

// Cross-check: the frequency (radians per tick) from a straight-line fit of the
// linearly-interpolated zero-crossing times against their count. 0 if fewer than 3 crossings.
double ZeroCrossingOmega(std::span<const double> x);

}  // namespace msd::analysis
