// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The symmetric Dirichlet energy, paper Eq. 5 (Smith & Schaefer 2015):
// D(J) = 1/2 (||J||_F^2 + ||J^-1||_F^2), +infinity when det J <= 0. A barrier
// against inversion, non-convex; minimized by projected Newton from an
// inversion-free start. Built on Isotropic_energy_base with the closed-form
// twist and flip eigenvalues, and a closed-form density that needs no SVD.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_SYMMETRIC_DIRICHLET_ENERGY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_SYMMETRIC_DIRICHLET_ENERGY_H

#include <CGAL/Intrinsic_parameterization/energies/Isotropic_energy_base.h>
#include <CGAL/Intrinsic_parameterization/energies/Optimizer_kind.h>

#include <Eigen/Core>

#include <limits>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationEnergies
/// The symmetric Dirichlet energy D(J) = 1/2 (s1² + s2² + s1⁻² + s2⁻²) =
/// 1/2 ||J||_F^2 (1 + 1/det² J) for det J > 0, and +infinity for
/// det J <= 0 (inverted or degenerate UV triangles), as in the paper and in
/// `uv_energy.py`. An isometry gives D = 2. Gradient and Hessian are zero
/// where D is infinite.
/// \cgalModels `DistortionEnergy`
class Symmetric_Dirichlet_energy : public Isotropic_energy_base<Symmetric_Dirichlet_energy> {
 public:
  static constexpr bool is_quadratic = false;
  static constexpr bool needs_fixed_boundary = false;
  static constexpr bool is_barrier = true;
  static constexpr bool report_divided_by_uv_area = false;
  static constexpr Optimizer_kind default_optimizer = Optimizer_kind::Newton;
  static const char* name() { return "symmetric_dirichlet"; }

  /// 1/2 ||J||² (1 + 1/det²) (||J^-1|| = ||J|| / |det| for 2x2), +inf if det J <= 0.
  double density(const Eigen::Matrix2d& J) const {
    const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    if (!(det > 0)) return std::numeric_limits<double>::infinity();
    return 0.5 * J.squaredNorm() * (1.0 + 1.0 / (det * det));
  }

  /// psi(s1, s2) = 1/2 (s1² + s2² + s1⁻² + s2⁻²), +inf if s2 <= 0.
  double psi(double s1, double s2) const {
    if (!(s2 > 0)) return std::numeric_limits<double>::infinity();
    return 0.5 * (s1 * s1 + s2 * s2 + 1.0 / (s1 * s1) + 1.0 / (s2 * s2));
  }
  /// (s_i - s_i⁻³)_i.
  Eigen::Vector2d psi_gradient(double s1, double s2) const {
    return Eigen::Vector2d(s1 - 1.0 / (s1 * s1 * s1), s2 - 1.0 / (s2 * s2 * s2));
  }
  /// diag(1 + 3 s_i⁻⁴).
  Eigen::Matrix2d psi_hessian(double s1, double s2) const {
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    H(0, 0) = 1.0 + 3.0 / (s1 * s1 * s1 * s1);
    H(1, 1) = 1.0 + 3.0 / (s2 * s2 * s2 * s2);
    return H;
  }
  /// 1 - (s1² - s1 s2 + s2²) / (s1 s2)³, the limit-free form of (psi_1 + psi_2)/(s1 + s2).
  double twist_eigenvalue(double s1, double s2, const Eigen::Vector2d&) const {
    const double p = s1 * s2;
    return 1.0 - (s1 * s1 - s1 * s2 + s2 * s2) / (p * p * p);
  }
  /// 1 + (s1² + s1 s2 + s2²) / (s1 s2)³, the limit-free form of (psi_1 - psi_2)/(s1 - s2).
  double flip_eigenvalue(double s1, double s2, const Eigen::Vector2d&) const {
    const double p = s1 * s2;
    return 1.0 + (s1 * s1 + s1 * s2 + s2 * s2) / (p * p * p);
  }
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_SYMMETRIC_DIRICHLET_ENERGY_H
