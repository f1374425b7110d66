// Linearised modes of a model about its current positions (issue 6).
//
// For plain links, the stiffness of a link of length L, rest length L0 and unit direction u,
// linearised, is K [u uᵀ + (1 - L0/L)(I - u uᵀ)]: K along the link, the tension over the
// length across it. Assembled over the mobile masses' coordinates with the diagonal mass
// matrix, K φ = ω² M φ is solved with Eigen's GeneralizedSelfAdjointEigenSolver; the shapes
// come out M-orthonormal, so a modal coordinate is q = φᵀ M (x - x_eq).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "engine/model.h"

namespace msd::analysis {

struct Modes {
  Eigen::VectorXd omega2;             // ascending, per tick²
  Eigen::MatrixXd shapes;             // one column per mode, M-orthonormal
  Eigen::VectorXd mass;               // the diagonal of M, one value per coordinate
  std::vector<int> dofMass, dofAxis;  // the coordinate -> (mass index, axis)
};

// Plain linear links only (P = 1, no limits, no ground damping); damping is ignored.
// Throws std::invalid_argument for any other link kind.
template <typename S>
Modes LinearisedModes(const Model<S>& model);

}  // namespace msd::analysis
