#include "engine/analysis/modal.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace msd::analysis {

template <typename S>
Modes LinearisedModes(const Model<S>& model) {
  const int dims = model.Dims();
  Modes modes;
  std::vector<int> first(model.MassCount(), -1);
  for (int m = 0; m < model.MassCount(); ++m) {
    if (!model.Masses().IsMobile(m)) continue;
    first[m] = static_cast<int>(modes.dofMass.size());
    for (int a = 0; a < dims; ++a) {
      modes.dofMass.push_back(m);
      modes.dofAxis.push_back(a);
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(modes.dofMass.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  modes.mass.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) modes.mass(i) = model.Masses().Mass(modes.dofMass[i]);
  for (int l = 0; l < model.LinkCount(); ++l) {
    if (model.Links().Kind(l) != LinkKind::kPlain || model.Links().Power(l) != S(1) ||
        model.Links().GroundDamping(l) != S(0) || model.Links().MinLength(l) > S(0) ||
        model.Links().MaxLength(l) < std::numeric_limits<S>::infinity())
      throw std::invalid_argument("LinearisedModes: plain linear links only");
    const int a = model.Links().Mass1(l), b = model.Links().Mass2(l);
    Eigen::VectorXd d(dims);
    for (int c = 0; c < dims; ++c)
      d(c) = double(model.Masses().Position(a, c)) - model.Masses().Position(b, c);
    const double len = d.norm();
    if (!(len > 0)) throw std::invalid_argument("LinearisedModes: a link of zero length");
    const Eigen::VectorXd u = d / len;
    const double stiff = model.Links().Stiffness(l);
    const Eigen::MatrixXd block =
        stiff *
        (u * u.transpose() + (1 - double(model.Links().RestLength(l)) / len) *
                                 (Eigen::MatrixXd::Identity(dims, dims) - u * u.transpose()));
    // Energy ½ (xa - xb)ᵀ B (xa - xb): +B on the diagonal blocks, -B off them.
    for (int p : {a, b})
      for (int q : {a, b}) {
        if (first[p] < 0 || first[q] < 0) continue;
        k.block(first[p], first[q], dims, dims) += (p == q ? 1.0 : -1.0) * block;
      }
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      k, Eigen::MatrixXd(modes.mass.asDiagonal()));
  if (solver.info() != Eigen::Success) throw std::runtime_error("LinearisedModes: no solution");
  modes.omega2 = solver.eigenvalues();
  modes.shapes = solver.eigenvectors();
  return modes;
}

template Modes LinearisedModes(const Model<float>&);
template Modes LinearisedModes(const Model<double>&);

}  // namespace msd::analysis
