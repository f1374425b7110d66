// Stability limits of each integrator, derived from its exact linear map (issue 6).
//
// For a mass M on a spring K and damper D to ground, each scheme of engine/step.cpp is, per
// substep h = 1/S, a fixed 2x2 linear map; it is stable when the map's spectral radius is at
// most 1. With k = h²K/M and c = hD/M (docs/accuracy.md derives each):
//   kMsd, kSymplecticEuler  z² - (2 - k - c) z + (1 - c):  k + 2c < 4, c < 2
//   kCentredDamping         z² - (2 - k - c(2-k-c)/2) z + (1 - c + c²/2):
//                           k (1 - c/2) < 4 - 2c + c², c < 2
//   kVelocityVerlet         trace 2 - k - c + kc/4 + c²/2, det 1 - c + c²/2 - kc/4:
//                           k < 4 - 2c + c², c < 2
//   kRk4                    R(Z) = I + Z + Z²/2 + Z³/6 + Z⁴/24, Z = [[0,1],[-k,-c]]:
//                           undamped k < 8 (ωh < 2√2); damped, found numerically.
#pragma once

#include <Eigen/Dense>

#include "engine/defs.h"
#include "engine/integrator_names.h"

namespace msd::analysis {

// One substep's exact linear map, with k = h²K/M and c = hD/M: on (x, h·v) for the velocity
// schemes, on (x[n], x[n-1]) for the two-step ones. A tick is its S-th power.
Eigen::Matrix2d SubstepMap(IntegratorKind kind, double k, double c);

// Spectral radius of one substep's map, with k = h²K/M and c = hD/M.
double SpectralRadius(IntegratorKind kind, double k, double c);

// The largest K/M (per tick², Te = 1) at which `kind` with `substeps` substeps stays stable
// for the given D/M (per tick): bisection on SpectralRadius <= 1. 0 if unstable for all K.
double StiffnessLimit(IntegratorKind kind, int substeps, double dOverM);

// The closed form where there is one (every kind but damped kRk4); NaN otherwise.
double StiffnessLimitClosedForm(IntegratorKind kind, int substeps, double dOverM);

}  // namespace msd::analysis
