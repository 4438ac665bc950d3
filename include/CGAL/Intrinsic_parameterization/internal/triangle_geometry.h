// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Floating-point geometry of one triangle given only its three edge lengths:
// area (Kahan's stable Heron), planar layout, corner angles and cotangents.
// These are constructions (rounded); every *decision* on lengths goes through
// the exact predicates of predicates.h instead.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_TRIANGLE_GEOMETRY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_TRIANGLE_GEOMETRY_H

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

/// Area of a triangle with side lengths `a`, `b`, `c`, by Kahan's numerically
/// stable arrangement of Heron's formula. Returns 0 for (near-)degenerate or
/// invalid length triples instead of NaN.
inline double triangle_area(double a, double b, double c) {
  // sort so that a >= b >= c
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? 0.25 * std::sqrt(p) : 0.0;
}

/// Planar layout of the triangle (i, j, k) with |ij| = l_ij, |jk| = l_jk,
/// |ki| = l_ki: i at the origin, j on the positive x axis, k in the upper half
/// plane (counterclockwise orientation). Returned as {x_j, x_k, y_k}.
struct Triangle_layout {
  double xj, xk, yk;
};

inline Triangle_layout layout_triangle(double l_ij, double l_jk, double l_ki) {
  Triangle_layout t;
  t.xj = l_ij;
  t.xk = (l_ij * l_ij + l_ki * l_ki - l_jk * l_jk) / (2.0 * l_ij);
  // height from the stable area rather than sqrt(l_ki^2 - xk^2)
  t.yk = 2.0 * triangle_area(l_ij, l_jk, l_ki) / l_ij;
  return t;
}

/// Cotangent of the angle opposite the side of length `a` in the triangle with
/// sides `a`, `b`, `c`: (b² + c² − a²) / (4·area). Returns 0 for a degenerate
/// triangle (callers that care check validity with the exact predicates).
inline double cotan_opposite(double a, double b, double c) {
  const double area = triangle_area(a, b, c);
  if (!(area > 0)) return 0.0;
  return (b * b + c * c - a * a) / (4.0 * area);
}

/// Angle opposite the side of length `a`, in [0, π], via atan2 of the stable
/// area (accurate also for needles, unlike acos of the cosine law).
inline double angle_opposite(double a, double b, double c) {
  const double area = triangle_area(a, b, c);
  return std::atan2(4.0 * area, b * b + c * c - a * a);
}

/// Length of the new diagonal kl of the diamond made of the triangles
/// (i, j, k) and (j, i, l) sharing the edge ij, from its five lengths: both
/// triangles are laid out on either side of ij and |kl| is measured. The
/// layout is evaluated in extended precision (`long double`) and rounded once,
/// so that flipping an edge and flipping it back restores its length to a few
/// ulps on well-conditioned diamonds. The coordinates are kept multiplied by
/// 2·|ij| (x from the law of cosines, y = 4·area by Heron), so that the only
/// division is the final one.
inline double flipped_diagonal_length(double l_ij, double l_jk, double l_ki, double l_il,
                                      double l_lj) {
  typedef long double R;
  const R e = l_ij, a = l_ki, b = l_jk, c = l_il, d = l_lj;
  // 2e times the x coordinates of k and l along ij (i at the origin)
  const R xk = (e - b) * (e + b) + a * a;
  const R xl = (e - d) * (e + d) + c * c;
  auto four_area = [e](R p, R q) { // 4·area of the triangle with sides e, p, q (2e·height)
    R s[3] = {e, p, q};
    if (s[0] < s[1]) std::swap(s[0], s[1]);
    if (s[1] < s[2]) std::swap(s[1], s[2]);
    if (s[0] < s[1]) std::swap(s[0], s[1]);
    const R h = (s[0] + (s[1] + s[2])) * (s[2] - (s[0] - s[1])) * (s[2] + (s[0] - s[1])) *
                (s[0] + (s[1] - s[2]));
    return h > 0 ? std::sqrt(h) : R(0);
  };
  const R dx = xk - xl;
  const R dy = four_area(a, b) + four_area(c, d);
  return static_cast<double>(std::sqrt(dx * dx + dy * dy) / (2 * e));
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_TRIANGLE_GEOMETRY_H
