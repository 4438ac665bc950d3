// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Naive floating-point versions of the predicates of predicates.h, as one
// would write them from the law of cosines: angles by acos, sums compared
// with π, cotangents from cos/sin. They are what the exact predicates are
// compared against in test_predicates.cpp (which shows that they err on
// degenerate inputs) and in bench_predicates.cpp (speed). Not for production.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_TEST_REFERENCE_PREDICATES_H
#define CGAL_INTRINSIC_PARAMETERIZATION_TEST_REFERENCE_PREDICATES_H

#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace naive {

/// Triangle inequality in double arithmetic (sums rounded).
inline bool is_valid_triangle(double a, double b, double c) {
  return a > 0 && b > 0 && c > 0 && a < b + c && b < c + a && c < a + b;
}

/// Cosine of the angle between the sides `b` and `c` (opposite `a`), clamped.
inline double cos_opposite(double a, double b, double c) {
  return std::clamp((b * b + c * c - a * a) / (2.0 * b * c), -1.0, 1.0);
}

/// Angle opposite `a`, by acos of the law of cosines.
inline double angle_opposite(double a, double b, double c) {
  return std::acos(cos_opposite(a, b, c));
}

/// Angle sums at i and j of the diamond (i, j, k), (j, i, l) compared with π.
inline bool is_strictly_convex_diamond(double l_ij, double l_jk, double l_ki, double l_il,
                                       double l_lj) {
  if (!is_valid_triangle(l_ij, l_jk, l_ki) || !is_valid_triangle(l_ij, l_lj, l_il)) return false;
  const double pi = 3.14159265358979323846;
  const double at_i = angle_opposite(l_jk, l_ij, l_ki) + angle_opposite(l_lj, l_ij, l_il);
  const double at_j = angle_opposite(l_ki, l_ij, l_jk) + angle_opposite(l_il, l_ij, l_lj);
  return at_i < pi && at_j < pi;
}

/// Sign of cot α + cot β with cot = cos / sqrt(1 − cos²) from the law of cosines.
inline CGAL::Sign delaunay_sign(double l_ij, double l_jk, double l_ki, double l_il, double l_lj) {
  if (!is_valid_triangle(l_ij, l_jk, l_ki) || !is_valid_triangle(l_ij, l_lj, l_il))
    return CGAL::ZERO;
  const double ca = cos_opposite(l_ij, l_jk, l_ki), cb = cos_opposite(l_ij, l_lj, l_il);
  const double s = ca / std::sqrt(1.0 - ca * ca) + cb / std::sqrt(1.0 - cb * cb);
  return s > 0 ? CGAL::POSITIVE : (s < 0 ? CGAL::NEGATIVE : CGAL::ZERO);
}

} // namespace naive
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_TEST_REFERENCE_PREDICATES_H
