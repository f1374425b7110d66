// Physical units to model units, converted once at load, so the tick never
// pays for them. Te = 1 at the tick.
#pragma once

#include <cmath>
#include <numbers>

namespace msd::tuning {

// K that makes the report's scheme (eq. 4.5) oscillate at `hertz` for a mass M on a
// spring to ground, at `tickRate` ticks per second. Undamped, the scheme's characteristic
// polynomial z^2 - (2 - K/M) z + 1 has roots e^{±jω} with 2 cos ω = 2 - K/M, so
// K = 2 M (1 - cos ω), ω = 2π f / tickRate. Exact, not the ω² M of the continuous system.
inline double StiffnessForFrequency(double hertz, double mass, double tickRate) {
  const double omega = 2.0 * std::numbers::pi * hertz / tickRate;
  return 2.0 * mass * (1.0 - std::cos(omega));
}

// D that makes the amplitude decay by 1/e in `seconds` in the report's scheme. The
// product of its roots is 1 - D/M = r^2 with r = e^{-1/(τ·tickRate)}, so
// D = M (1 - e^{-2/(τ·tickRate)}).
inline double DampingForDecayTime(double seconds, double mass, double tickRate) {
  return mass * (1.0 - std::exp(-2.0 / (seconds * tickRate)));
}

// D for a damping ratio ζ of the continuous system (eq. 3.15, α = μ/2m): μ = 2 ζ sqrt(k m),
// with k given in model units per tick², so the result is per tick too.
inline double DampingForRatio(double zeta, double stiffness, double mass) {
  return 2.0 * zeta * std::sqrt(stiffness * mass);
}

// The frequency in Hz at which the report's scheme oscillates for K and M, undamped.
inline double FrequencyForStiffness(double stiffness, double mass, double tickRate) {
  const double c = 1.0 - stiffness / (2.0 * mass);
  return std::acos(std::fmax(-1.0, std::fmin(1.0, c))) * tickRate / (2.0 * std::numbers::pi);
}

}  // namespace msd::tuning
