// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Per-triangle evaluation of any DistortionEnergy from the triangle's three
// intrinsic edge lengths and its three UVs: the area and the inverse surface
// frame are precomputed once per triangle (Rest_triangle, valid until the
// triangle is flipped away; the linear map from UVs to the Jacobian derives
// from the frame), then value,
// gradient and (projected) Hessian with respect to the six UV coordinates are
// a few small fixed-size products. Used by the position optimizers, by the
// flip pass (Eq. 8 compares the energies of two old and two new triangles)
// and by reporting.
//
// Conventions: triangle (i, j, k) with lengths (l_ij, l_jk, l_ki) is laid out
// with x_i = 0, x_j on the positive x axis, x_k above it; X = [x_j - x_i,
// x_k - x_i], U = [u_j - u_i, u_k - u_i], J = U X^-1 (surface -> plane, the
// paper's J_t^-1), energy = area · D(J). The six unknowns are ordered
// (u_i.x, u_i.y, u_j.x, u_j.y, u_k.x, u_k.y); vec(J) is column-major.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_TRIANGLE_ENERGY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_TRIANGLE_ENERGY_H

#include <CGAL/Intrinsic_parameterization/internal/triangle_geometry.h>

#include <Eigen/Core>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationEnergies
/// What a triangle's energy needs from its geometry, precomputed from its
/// three edge lengths: surface area and inverse frame X^-1. The constant 4x6
/// matrix with vec(J) = dJ_du · (u_i, u_j, u_k) is derived from X^-1 on
/// demand (`dJ_du()`), so that the per-face data of the optimizers stays
/// small (48 bytes).
///
/// A degenerate triangle (zero area by the stable Heron formula: collinear,
/// violating the triangle inequality, a zero or non-finite length) has
/// `area == 0` and zero `X_inv`/`dJ_du()`; it contributes 0 to every energy,
/// barrier ones included, with zero gradient and Hessian (as `uv_energy.py`,
/// which skips such triangles).
struct Rest_triangle {
  Eigen::Matrix2d X_inv = Eigen::Matrix2d::Zero(); ///< inverse surface frame
  double area = 0;                                 ///< surface area

  /// A degenerate triangle.
  Rest_triangle() = default;

  /// The triangle with sides |ij| = `l_ij`, |jk| = `l_jk`, |ki| = `l_ki`.
  Rest_triangle(double l_ij, double l_jk, double l_ki) {
    const double a = internal::triangle_area(l_ij, l_jk, l_ki);
    if (!(a > 0) || !(l_ij > 0)) return;
    const internal::Triangle_layout t = internal::layout_triangle(l_ij, l_jk, l_ki);
    Eigen::Matrix2d Xi;
    Xi << 1.0 / t.xj, -t.xk / (t.xj * t.yk), //
        0.0, 1.0 / t.yk;
    if (!Xi.allFinite()) return;
    area = a;
    X_inv = Xi;
  }

  /// dvec(J)/du, the 4x6 matrix with vec(J) = dJ_du · (u_i, u_j, u_k):
  /// J(r, c) = sum_m U(r, m) X_inv(m, c) with U(r, 0) = u_j[r] - u_i[r],
  /// U(r, 1) = u_k[r] - u_i[r]. Zero for a degenerate triangle.
  Eigen::Matrix<double, 4, 6> dJ_du() const {
    Eigen::Matrix<double, 4, 6> D = Eigen::Matrix<double, 4, 6>::Zero();
    for (int c = 0; c < 2; ++c)
      for (int r = 0; r < 2; ++r) {
        const int row = r + 2 * c;
        D(row, r) = -(X_inv(0, c) + X_inv(1, c));
        D(row, 2 + r) = X_inv(0, c);
        D(row, 4 + r) = X_inv(1, c);
      }
    return D;
  }

  /// Whether the triangle has zero area (and contributes nothing).
  bool is_degenerate() const { return !(area > 0); }
};

/// \ingroup PkgIntrinsicParameterizationEnergies
/// The Jacobian J = [u_j - u_i, u_k - u_i] X^-1 of the map from the surface
/// triangle `t` to its UV image (zero for a degenerate `t`).
inline Eigen::Matrix2d triangle_jacobian(const Rest_triangle& t, const Eigen::Vector2d& ui,
                                         const Eigen::Vector2d& uj, const Eigen::Vector2d& uk) {
  Eigen::Matrix2d U;
  U.col(0) = uj - ui;
  U.col(1) = uk - ui;
  return U * t.X_inv;
}

/// \ingroup PkgIntrinsicParameterizationEnergies
/// Signed UV area of the triangle, 1/2 cross(u_j - u_i, u_k - u_i) (equal to
/// area · det J); 0 for a degenerate `t`, so that sums of it are the
/// normalisation of the conformal energy used by `uv_energy.py`.
inline double triangle_uv_area(const Rest_triangle& t, const Eigen::Vector2d& ui,
                               const Eigen::Vector2d& uj, const Eigen::Vector2d& uk) {
  if (t.is_degenerate()) return 0.0;
  const Eigen::Vector2d a = uj - ui, b = uk - ui;
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

/// \ingroup PkgIntrinsicParameterizationEnergies
/// area · D(J): the triangle's contribution to the energy. 0 for a
/// degenerate `t`; +infinity for a barrier energy and det J <= 0.
template <class DistortionEnergy>
double triangle_energy(const DistortionEnergy& energy, const Rest_triangle& t,
                       const Eigen::Vector2d& ui, const Eigen::Vector2d& uj,
                       const Eigen::Vector2d& uk) {
  if (t.is_degenerate()) return 0.0;
  return t.area * energy.density(triangle_jacobian(t, ui, uj, uk));
}

/// \ingroup PkgIntrinsicParameterizationEnergies
/// Convenience: the energy of the triangle with lengths (`l_ij`, `l_jk`,
/// `l_ki`) and UVs (`ui`, `uj`, `uk`), without keeping the precomputation.
template <class DistortionEnergy>
double triangle_energy(const DistortionEnergy& energy, double l_ij, double l_jk, double l_ki,
                       const Eigen::Vector2d& ui, const Eigen::Vector2d& uj,
                       const Eigen::Vector2d& uk) {
  return triangle_energy(energy, Rest_triangle(l_ij, l_jk, l_ki), ui, uj, uk);
}

/// \ingroup PkgIntrinsicParameterizationEnergies
/// Gradient of `triangle_energy()` with respect to (u_i, u_j, u_k):
/// area · dJ_du()^T vec(dD/dJ). Zero for a degenerate `t`, where the density
/// is infinite (barrier) and where the evaluation overflows.
template <class DistortionEnergy>
Eigen::Matrix<double, 6, 1>
triangle_energy_gradient(const DistortionEnergy& energy, const Rest_triangle& t,
                         const Eigen::Vector2d& ui, const Eigen::Vector2d& uj,
                         const Eigen::Vector2d& uk) {
  if (t.is_degenerate()) return Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Matrix2d G = energy.density_gradient(triangle_jacobian(t, ui, uj, uk));
  const Eigen::Matrix<double, 6, 1> g =
      t.area * (t.dJ_du().transpose() * Eigen::Map<const Eigen::Vector4d>(G.data()));
  return g.allFinite() ? g : Eigen::Matrix<double, 6, 1>::Zero();
}

/// \ingroup PkgIntrinsicParameterizationEnergies
/// Hessian of `triangle_energy()` with respect to (u_i, u_j, u_k):
/// area · dJ_du()^T H dJ_du() with H = `energy.density_hessian(J,
/// project_to_psd)`. With `project_to_psd` (default) it is positive
/// semi-definite, as needed by a Newton solver. Zero for a degenerate `t`,
/// where the density is infinite (barrier) and where the evaluation
/// overflows.
template <class DistortionEnergy>
Eigen::Matrix<double, 6, 6>
triangle_energy_hessian(const DistortionEnergy& energy, const Rest_triangle& t,
                        const Eigen::Vector2d& ui, const Eigen::Vector2d& uj,
                        const Eigen::Vector2d& uk, bool project_to_psd = true) {
  if (t.is_degenerate()) return Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Matrix4d H =
      energy.density_hessian(triangle_jacobian(t, ui, uj, uk), project_to_psd);
  const Eigen::Matrix<double, 4, 6> D = t.dJ_du();
  const Eigen::Matrix<double, 6, 6> K = t.area * (D.transpose() * H * D);
  return K.allFinite() ? K : Eigen::Matrix<double, 6, 6>::Zero();
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_TRIANGLE_ENERGY_H
