// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The ARAP density plus a barrier against inversion that is zero unless a
// triangle is compressed below a small fraction of its area: the energy the
// injective ARAP mode minimizes by projected Newton once the bounded
// local/global iteration stalls (see optimizers/ARAP_optimizer.h). ARAP has
// no barrier, so its minimum under the constraint "every triangle positively
// oriented" is an infimum on degenerate maps, and a descent bounded by the
// first inversion stalls wherever one triangle is pushed towards it. The
// barrier term is that of Incremental Potential Contact (Li et al. 2020,
// Eq. 6) applied to x = det J: b(x) = -(x - delta)² ln(x / delta) for
// 0 < x < delta, 0 for x >= delta, +inf for x <= 0; it is C² at delta, so the
// density equals ARAP's on every triangle keeping more than `delta` of its
// area, and the reported energy of the injective mode is the plain ARAP one.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_ARAP_BARRIER_ENERGY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_ARAP_BARRIER_ENERGY_H

#include <CGAL/Intrinsic_parameterization/energies/Isotropic_energy_base.h>
#include <CGAL/Intrinsic_parameterization/energies/Optimizer_kind.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationEnergies
/// D(J) = 1/2 |J - R|² + `weight` · b(det J), with b the finite-support
/// barrier b(x) = -(x - `support`)² ln(x / `support`) on (0, `support`), 0
/// above, +infinity for det J <= 0. The first term is `ARAP_energy`'s
/// density; the second only acts on triangles whose UV area is below
/// `support` times their surface area. Optimized by projected Newton with
/// an inversion-free line search (`minimize_projected_newton()`).
/// \cgalModels `DistortionEnergy`
class ARAP_barrier_energy : public Isotropic_energy_base<ARAP_barrier_energy> {
 public:
  static constexpr bool is_quadratic = false;
  static constexpr bool needs_fixed_boundary = false;
  static constexpr bool is_barrier = true;
  static constexpr bool report_divided_by_uv_area = false;
  static constexpr Optimizer_kind default_optimizer = Optimizer_kind::Newton;
  static const char* name() { return "arap_barrier"; }

  /// Precondition: `weight` >= 0, 0 < `support`.
  explicit ARAP_barrier_energy(double weight = 1.0, double support = 0.1)
      : m_weight(weight), m_delta(support) {}

  double weight() const { return m_weight; }
  double support() const { return m_delta; }

  /// ARAP's 1/2 ((s1 - 1)² + (s2 - 1)²) + weight · b(s1 s2), +inf if s2 <= 0.
  double psi(double s1, double s2) const {
    if (!(s2 > 0)) return std::numeric_limits<double>::infinity();
    return 0.5 * ((s1 - 1.0) * (s1 - 1.0) + (s2 - 1.0) * (s2 - 1.0)) + m_weight * b(s1 * s2);
  }
  /// (s1 - 1 + weight b'(x) s2, s2 - 1 + weight b'(x) s1), x = s1 s2.
  Eigen::Vector2d psi_gradient(double s1, double s2) const {
    const double d1 = m_weight * b1(s1 * s2);
    return Eigen::Vector2d(s1 - 1.0 + d1 * s2, s2 - 1.0 + d1 * s1);
  }
  /// I + weight [[b'' s2², b'' x + b'], [b'' x + b', b'' s1²]].
  Eigen::Matrix2d psi_hessian(double s1, double s2) const {
    const double x = s1 * s2, d1 = m_weight * b1(x), d2 = m_weight * b2(x);
    Eigen::Matrix2d H;
    H << 1.0 + d2 * s2 * s2, d2 * x + d1, d2 * x + d1, 1.0 + d2 * s1 * s1;
    return H;
  }
  /// (psi_1 + psi_2) / (s1 + s2) in closed form: ARAP's 1 - 2 / (s1 + s2),
  /// plus weight b'(x) (the barrier's divided difference is exactly b').
  double twist_eigenvalue(double s1, double s2, const Eigen::Vector2d&) const {
    return 1.0 - 2.0 / std::max(s1 + s2, 1e-100) + m_weight * b1(s1 * s2);
  }
  /// (psi_1 - psi_2) / (s1 - s2) in closed form: 1 - weight b'(x).
  double flip_eigenvalue(double s1, double s2, const Eigen::Vector2d&) const {
    return 1.0 - m_weight * b1(s1 * s2);
  }

 private:
  // b and its first two derivatives (x > 0)
  double b(double x) const {
    if (x >= m_delta) return 0.0;
    const double y = x - m_delta;
    return -y * y * std::log(x / m_delta);
  }
  double b1(double x) const {
    if (x >= m_delta) return 0.0;
    const double y = x - m_delta;
    return -2.0 * y * std::log(x / m_delta) - y * y / x;
  }
  double b2(double x) const {
    if (x >= m_delta) return 0.0;
    const double y = x - m_delta;
    return -2.0 * std::log(x / m_delta) - 4.0 * y / x + y * y / (x * x);
  }

  double m_weight, m_delta;
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_ENERGIES_ARAP_BARRIER_ENERGY_H
