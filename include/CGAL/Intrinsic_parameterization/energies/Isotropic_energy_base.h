// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A CRTP base that turns an isotropic distortion density given as a function
// psi(s1, s2) of the *signed* singular values of the 2x2 Jacobian into the
// J-level interface of the DistortionEnergy concept: density, gradient dD/dJ
// and the (optionally PSD-projected) 4x4 Hessian. The Hessian is assembled
// from its analytic eigensystem (Smith, De Goes & Kim 2019, "Analytic
// eigensystems for isotropic distortion energies"): two "scaling" modes whose
// 2x2 block is the Hessian of psi, plus a "twist" and a "flip" mode with
// closed-form eigenvalues. Projection onto the PSD cone is then a clamp of
// four eigenvalues, with no iterative eigensolver. A new energy (e.g. MIPS)
// needs only psi and its first and second derivatives.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_ISOTROPIC_ENERGY_BASE_H
#define CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_ISOTROPIC_ENERGY_BASE_H

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

/// The signed SVD of a 2x2 matrix J = [[a, b], [c, d]], written as the sum of
/// a conformal and an anticonformal part, J = q·Rot(alpha) + r·Refl(beta),
/// with Rot(alpha) = [[cos, -sin], [sin, cos]] and Refl(beta) =
/// [[cos, sin], [sin, -cos]]. Then s1 = q + r >= |s2|, s2 = q - r (computed
/// as det/s1 so that its sign is exactly the sign of the computed det), and
/// Rot(alpha) is the rotation closest to J. No trigonometric call is made:
/// the cosines and sines come from normalizing (E, H) and (F, G) below; an
/// undefined angle (q = 0 or r = 0) is taken as 0.
struct Signed_svd_2 {
  double s1 = 0, s2 = 0;       // signed singular values, s1 >= |s2|, sign(s2) = sign(det)
  double det = 0, fro2 = 0;    // det J and ||J||_F^2
  double q = 0, r = 0;         // conformal and anticonformal magnitudes
  double c_rot = 1, s_rot = 0; // cos, sin of alpha (closest rotation)
  double c_ref = 1, s_ref = 0; // cos, sin of beta
};

inline Signed_svd_2 signed_svd_2(const Eigen::Matrix2d& J) {
  Signed_svd_2 s;
  const double a = J(0, 0), b = J(0, 1), c = J(1, 0), d = J(1, 1);
  const double E = 0.5 * (a + d), F = 0.5 * (a - d), G = 0.5 * (c + b), H = 0.5 * (c - b);
  s.q = std::sqrt(E * E + H * H);
  s.r = std::sqrt(F * F + G * G);
  if (s.q > 0) {
    s.c_rot = E / s.q;
    s.s_rot = H / s.q;
  }
  if (s.r > 0) {
    s.c_ref = F / s.r;
    s.s_ref = G / s.r;
  }
  s.det = a * d - b * c;
  s.fro2 = a * a + b * b + c * c + d * d;
  s.s1 = s.q + s.r;
  s.s2 = s.s1 > 0 ? s.det / s.s1 : 0.0;
  return s;
}

/// Clamps to [-1e300, 1e300] so that products with the unit-bounded
/// eigenvector entries cannot form inf * 0. NaN is kept (and caught by the
/// final finiteness check of the callers).
inline double clamp_huge(double x) {
  return x > 1e300 ? 1e300 : (x < -1e300 ? -1e300 : x);
}

/// Projection of the symmetric 2x2 matrix `H` onto the PSD cone, in closed
/// form: with eigenvalues l+ >= l-, it is H if l- >= 0, 0 if l+ <= 0, else
/// l+ v v^T with v v^T = (H - l- I) / (l+ - l-).
inline Eigen::Matrix2d project_to_psd_2(const Eigen::Matrix2d& H) {
  const double m = 0.5 * (H(0, 0) + H(1, 1)), h = 0.5 * (H(0, 0) - H(1, 1)), b = H(0, 1);
  const double rad = std::sqrt(h * h + b * b);
  const double lp = m + rad, lm = m - rad;
  if (lm >= 0) return H;
  if (lp <= 0) return Eigen::Matrix2d::Zero();
  Eigen::Matrix2d P = H;
  P.diagonal().array() -= lm;
  return (lp / (lp - lm)) * P;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationEnergies
/// CRTP base implementing `density()`, `density_gradient()` and
/// `density_hessian()` of the concept `DistortionEnergy` for an isotropic
/// density D(J) = psi(s1, s2) of the signed singular values of J
/// (s1 >= |s2|, s2 < 0 iff det J < 0).
///
/// `Derived` must provide the static members of `DistortionEnergy` and
/// - `double psi(double s1, double s2) const`,
/// - `Eigen::Vector2d psi_gradient(double s1, double s2) const` (d psi / d(s1, s2)),
/// - `Eigen::Matrix2d psi_hessian(double s1, double s2) const`,
///
/// with psi symmetric, psi(s1, s2) = psi(s2, s1). It may also hide
/// `density()` (for a more accurate closed form), `twist_eigenvalue()` and
/// `flip_eigenvalue()` (closed forms avoiding the divided differences below).
///
/// When `Derived::is_barrier` and det J <= 0, `density()` is +infinity and
/// the gradient and Hessian are zero (they are not defined there; a
/// descent method must never step onto such a J). Where an evaluation
/// overflows, the gradient or Hessian returned is zero rather than NaN.
template <class Derived>
class Isotropic_energy_base {
 public:
  /// D(J) = psi(s1, s2); +infinity for a barrier energy when det J <= 0.
  double density(const Eigen::Matrix2d& J) const {
    const internal::Signed_svd_2 s = internal::signed_svd_2(J);
    if (Derived::is_barrier && !(s.det > 0)) return std::numeric_limits<double>::infinity();
    return derived().psi(s.s1, s.s2);
  }

  /// dD/dJ = U diag(psi_1, psi_2) V^T for J = U diag(s1, s2) V^T.
  Eigen::Matrix2d density_gradient(const Eigen::Matrix2d& J) const {
    const internal::Signed_svd_2 s = internal::signed_svd_2(J);
    if (Derived::is_barrier && !(s.det > 0)) return Eigen::Matrix2d::Zero();
    const Eigen::Vector2d g = derived().psi_gradient(s.s1, s.s2);
    const double gp = internal::clamp_huge(0.5 * (g[0] + g[1]));
    const double gm = internal::clamp_huge(0.5 * (g[0] - g[1]));
    // U diag(g1, g2) V^T = gp Rot(alpha) + gm Refl(beta)
    Eigen::Matrix2d G;
    G << gp * s.c_rot + gm * s.c_ref, -gp * s.s_rot + gm * s.s_ref, //
        gp * s.s_rot + gm * s.s_ref, gp * s.c_rot - gm * s.c_ref;
    return G.allFinite() ? G : Eigen::Matrix2d::Zero();
  }

  /// d²D/dvec(J)² (vec column-major: (J00, J10, J01, J11)). With
  /// `project_to_psd`, its projection onto the PSD cone (negative
  /// eigenvalues clamped to 0), computed from the analytic eigensystem.
  Eigen::Matrix4d density_hessian(const Eigen::Matrix2d& J, bool project_to_psd) const {
    const internal::Signed_svd_2 s = internal::signed_svd_2(J);
    if (Derived::is_barrier && !(s.det > 0)) return Eigen::Matrix4d::Zero();
    const Eigen::Vector2d g = derived().psi_gradient(s.s1, s.s2);
    Eigen::Matrix2d Hs = derived().psi_hessian(s.s1, s.s2).unaryExpr(&internal::clamp_huge);
    double lt = internal::clamp_huge(derived().twist_eigenvalue(s.s1, s.s2, g));
    double lf = internal::clamp_huge(derived().flip_eigenvalue(s.s1, s.s2, g));
    if (project_to_psd) {
      Hs = internal::project_to_psd_2(Hs);
      lt = std::max(lt, 0.0);
      lf = std::max(lf, 0.0);
    }
    // Orthonormal eigenmatrices, vectorized: vec Rot(alpha) = (c, s, -s, c),
    // vec Refl(beta) = (c, s, s, -c); scaling modes d1,2 = (Rot ± Refl)/2,
    // twist Rot(alpha + pi/2)/sqrt2, flip Refl(beta + pi/2)/sqrt2.
    const double cr = s.c_rot, sr = s.s_rot, cf = s.c_ref, sf = s.s_ref;
    const double h = std::sqrt(0.5);
    Eigen::Matrix4d B;
    B.col(0) << 0.5 * (cr + cf), 0.5 * (sr + sf), 0.5 * (-sr + sf), 0.5 * (cr - cf);
    B.col(1) << 0.5 * (cr - cf), 0.5 * (sr - sf), 0.5 * (-sr - sf), 0.5 * (cr + cf);
    B.col(2) << -h * sr, h * cr, -h * cr, -h * sr;
    B.col(3) << -h * sf, h * cf, h * cf, h * sf;
    Eigen::Matrix4d L = Eigen::Matrix4d::Zero();
    L.topLeftCorner<2, 2>() = Hs;
    L(2, 2) = lt;
    L(3, 3) = lf;
    const Eigen::Matrix4d H = B * L * B.transpose();
    return H.allFinite() ? H : Eigen::Matrix4d::Zero();
  }

  /// Eigenvalue of the twist mode, (psi_1 + psi_2) / (s1 + s2), given the
  /// gradient `g` of psi at (s1, s2). Near s1 + s2 = 0 the divided
  /// difference is replaced by its second-order accurate limit
  /// (psi_11 + 2 psi_12 + psi_22) / 2 at ((s1 - s2)/2, -(s1 - s2)/2), which
  /// assumes psi(s1, s2) = psi(-s2, -s1) there; energies singular at
  /// s1 + s2 = 0 (ARAP) hide this function.
  double twist_eigenvalue(double s1, double s2, const Eigen::Vector2d& g) const {
    const double sum = s1 + s2, scale = std::abs(s1) + std::abs(s2);
    if (std::abs(sum) > divided_difference_threshold * scale) return (g[0] + g[1]) / sum;
    const double m = 0.5 * (s1 - s2);
    const Eigen::Matrix2d H = derived().psi_hessian(m, -m);
    return 0.5 * (H(0, 0) + H(1, 1)) + H(0, 1);
  }

  /// Eigenvalue of the flip mode, (psi_1 - psi_2) / (s1 - s2). Near
  /// s1 = s2 (every similarity, in particular the isometries) the divided
  /// difference is replaced by its second-order accurate limit
  /// (psi_11 - 2 psi_12 + psi_22) / 2 at the midpoint ((s1+s2)/2, (s1+s2)/2).
  double flip_eigenvalue(double s1, double s2, const Eigen::Vector2d& g) const {
    const double diff = s1 - s2, scale = std::abs(s1) + std::abs(s2);
    if (std::abs(diff) > divided_difference_threshold * scale) return (g[0] - g[1]) / diff;
    const double m = 0.5 * (s1 + s2);
    const Eigen::Matrix2d H = derived().psi_hessian(m, m);
    return 0.5 * (H(0, 0) + H(1, 1)) - H(0, 1);
  }

  /// Relative gap below which a divided difference of psi' is replaced by
  /// its limit: about cbrt(machine epsilon), which balances the cancellation
  /// error (eps / gap) against the O(gap²) error of the limit.
  static constexpr double divided_difference_threshold = 1e-5;

 protected:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_ISOTROPIC_ENERGY_BASE_H
