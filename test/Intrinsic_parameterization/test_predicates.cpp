// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tests of the exact filtered predicates of predicates.h against two
// independent exact references:
//  * `rational_reference`: the square-root-free formulation of ARCHITECTURE.md
//    §4 (signs of N_k·√H_l + N_l·√H_k via comparison of squares, H by Heron in
//    the squared lengths), evaluated directly in CGAL::Exact_rational with no
//    filter. It is a different formula and code path from predicates.h (which
//    uses cosine sums). Used on the 1e6 random diamonds, because CORE::Expr is
//    far too slow for 1e6 cases in a few seconds; there it is evaluated in
//    CGAL::Mpzf for speed (Exact_rational re-checks the first 1e5).
//  * `core_reference`: the cotangent sums with real square roots,
//    N_k/√H_k + N_l/√H_l etc. (multiplied by √H_k·√H_l), whose sign
//    CORE::Expr decides exactly. Used on
//    all adversarial diamonds (exactly degenerate, cocircular, needles and
//    their nextafter / ±1e-15 perturbations) and on a random subset: ≥ 1e4 cases.
// Zero disagreements are required. The naive cosine-law predicates of
// reference_predicates.h are shown to fail on some adversarial cases.

#define BOOST_TEST_MODULE Intrinsic_parameterization_predicates
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/predicates.h>
#include "reference_predicates.h"

#include <CGAL/CORE_Expr.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <ostream>
#include <random>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;

namespace {

struct Diamond {
  double l_ij, l_jk, l_ki, l_il, l_lj;
};

/// The same diamond seen from the other side: i <-> j, k <-> l.
Diamond swapped(const Diamond& d) {
  return {d.l_ij, d.l_il, d.l_lj, d.l_jk, d.l_ki};
}

struct Answer {
  bool valid_k, valid_l, convex;
  CGAL::Sign delaunay; // ZERO when a triangle is invalid (documented behaviour)
  bool operator==(const Answer& o) const {
    return valid_k == o.valid_k && valid_l == o.valid_l && convex == o.convex &&
           delaunay == o.delaunay;
  }
};

std::ostream& operator<<(std::ostream& os, const Answer& a) {
  return os << "{valid " << a.valid_k << a.valid_l << ", convex " << a.convex << ", delaunay "
            << int(a.delaunay) << "}";
}

std::ostream& operator<<(std::ostream& os, const Diamond& d) {
  const auto old = os.precision(17);
  os << "{" << d.l_ij << ", " << d.l_jk << ", " << d.l_ki << ", " << d.l_il << ", " << d.l_lj
     << "}";
  os.precision(old);
  return os;
}

// (the Delaunay sign of two valid triangles by the entry point without the
// validity tests, which delaunay_sign() otherwise uses)
Answer predicates_answer(const Diamond& d) {
  const bool valid_k = IP::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki),
             valid_l = IP::is_valid_triangle(d.l_ij, d.l_lj, d.l_il);
  return {valid_k, valid_l, IP::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj),
          valid_k && valid_l
              ? IP::delaunay_sign_of_valid_triangles(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj)
              : IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj)};
}

Answer naive_answer(const Diamond& d) {
  return {IP::naive::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki),
          IP::naive::is_valid_triangle(d.l_ij, d.l_lj, d.l_il),
          IP::naive::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj),
          IP::naive::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj)};
}

bool finite(const Diamond& d) {
  return std::isfinite(d.l_ij) && std::isfinite(d.l_jk) && std::isfinite(d.l_ki) &&
         std::isfinite(d.l_il) && std::isfinite(d.l_lj);
}

// ---------------------------------------------------------------- references

typedef CGAL::Exact_rational QT;

template <class NT>
bool exact_valid(const NT& a, const NT& b, const NT& c) {
  return CGAL::is_positive(a) && CGAL::is_positive(b) && CGAL::is_positive(c) && a < b + c &&
         b < c + a && c < a + b;
}

/// 16·area² from the squared side lengths.
template <class NT>
NT heron16(const NT& A, const NT& B, const NT& C) {
  const NT S = A * B + B * C + C * A;
  return S + S - A * A - B * B - C * C;
}

/// Exact sign of x·√X + y·√Y for X, Y > 0, without square roots.
template <class NT>
CGAL::Sign sign_of_root_sum(const NT& x, const NT& X, const NT& y, const NT& Y) {
  const CGAL::Sign sx = CGAL::sign(x), sy = CGAL::sign(y);
  if (sx == sy) return sx;
  if (sx == CGAL::ZERO) return sy;
  if (sy == CGAL::ZERO) return sx;
  return sx * CGAL::sign(NT(x * x * X - y * y * Y));
}

/// ARCHITECTURE §4 formulation in an exact number type, no filter.
template <class NT = QT>
Answer rational_reference(const Diamond& d) {
  Answer r{false, false, false, CGAL::ZERO};
  if (!finite(d)) return r;
  const NT ij(d.l_ij), jk(d.l_jk), ki(d.l_ki), il(d.l_il), lj(d.l_lj);
  r.valid_k = exact_valid(ij, jk, ki);
  r.valid_l = exact_valid(ij, lj, il);
  if (!(r.valid_k && r.valid_l)) return r;
  const NT L = ij * ij, Ak = ki * ki, Bk = jk * jk, Al = il * il, Bl = lj * lj;
  const NT Hk = heron16(L, Ak, Bk), Hl = heron16(L, Al, Bl);
  const NT Nk = L + Ak - Bk, Nl = L + Al - Bl, Mk = L + Bk - Ak, Ml = L + Bl - Al;
  r.convex = sign_of_root_sum(Nk, Hl, Nl, Hk) == CGAL::POSITIVE &&
             sign_of_root_sum(Mk, Hl, Ml, Hk) == CGAL::POSITIVE;
  r.delaunay = sign_of_root_sum(NT(Ak + Bk - L), Hl, NT(Al + Bl - L), Hk);
  return r;
}

/// Signs by CORE::Expr for lengths in a safe range (see core_reference()).
Answer core_reference_unscaled(const Diamond& d) {
  typedef CORE::Expr ET;
  Answer r{false, false, false, CGAL::ZERO};
  if (!finite(d)) return r;
  const ET ij(d.l_ij), jk(d.l_jk), ki(d.l_ki), il(d.l_il), lj(d.l_lj);
  r.valid_k = exact_valid(ij, jk, ki);
  r.valid_l = exact_valid(ij, lj, il);
  if (!(r.valid_k && r.valid_l)) return r;
  // 16·area² by Heron's product formula; √ of it is 4·area
  const ET Rk = CGAL::sqrt((ij + jk + ki) * (-ij + jk + ki) * (ij - jk + ki) * (ij + jk - ki));
  const ET Rl = CGAL::sqrt((ij + lj + il) * (-ij + lj + il) * (ij - lj + il) * (ij + lj - il));
  // cot of the corner between sides p, q opposite o is (p² + q² − o²) / R;
  // a sum of two cotangents times R_k·R_l > 0 has the same sign
  auto num = [](const ET& p, const ET& q, const ET& o) { return p * p + q * q - o * o; };
  const ET at_i = num(ij, ki, jk) * Rl + num(ij, il, lj) * Rk; // ∝ sin(angle sum at i)
  const ET at_j = num(ij, jk, ki) * Rl + num(ij, lj, il) * Rk;
  r.convex = CGAL::sign(at_i) == CGAL::POSITIVE && CGAL::sign(at_j) == CGAL::POSITIVE;
  r.delaunay = CGAL::sign(num(ki, jk, ij) * Rl + num(il, lj, ij) * Rk);
  return r;
}

/// Cotangent sums with real square roots, signs decided exactly by CORE::Expr.
/// CORE's own double filter is unsound when its products underflow (with
/// lengths ~1e-180 it reports sign 0 for quantities ~1e-720 > 0, and may take
/// a divisor for zero). All signs are invariant under scaling, so the lengths
/// are first scaled exactly by a power of two to a maximum in [1, 2); when the
/// smallest one stays below 2^-200 the filter is turned off for that call.
Answer core_reference(const Diamond& d0) {
  if (!finite(d0) || !(std::min({d0.l_ij, d0.l_jk, d0.l_ki, d0.l_il, d0.l_lj}) > 0))
    return {false, false, false, CGAL::ZERO};
  const int e = std::ilogb(std::max({d0.l_ij, d0.l_jk, d0.l_ki, d0.l_il, d0.l_lj}));
  const Diamond d{std::ldexp(d0.l_ij, -e), std::ldexp(d0.l_jk, -e), std::ldexp(d0.l_ki, -e),
                  std::ldexp(d0.l_il, -e), std::ldexp(d0.l_lj, -e)};
  bool exact_scaling = true; // false if a small length became subnormal
  for (double x0 : {d0.l_ij, d0.l_jk, d0.l_ki, d0.l_il, d0.l_lj})
    exact_scaling = exact_scaling && std::ldexp(std::ldexp(x0, -e), e) == x0;
  if (exact_scaling && std::min({d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj}) >= 0x1p-200)
    return core_reference_unscaled(d);
  struct Filter_off {
    bool old = CORE::setFpFilterFlag(false);
    ~Filter_off() { CORE::setFpFilterFlag(old); }
  } off;
  return core_reference_unscaled(exact_scaling ? d : d0);
}

// ---------------------------------------------------------------- generators

typedef std::mt19937_64 Rng;

double uniform(Rng& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

/// Lengths of the diamond i = (0,0), j = (1,0), k = (xk, yk), l = (xl, yl), scaled.
Diamond from_layout(double xk, double yk, double xl, double yl, double scale) {
  return {scale, scale * std::hypot(xk - 1, yk), scale * std::hypot(xk, yk),
          scale * std::hypot(xl, yl), scale * std::hypot(xl - 1, yl)};
}

/// Mixed random diamonds: well-shaped, needles, huge ratios, random lengths,
/// small integers, nearly degenerate and nearly cocircular.
Diamond random_diamond(Rng& rng) {
  const int kind = int(rng() % 8);
  const double scale = std::ldexp(uniform(rng, 0.5, 1), int(rng() % 41) - 20);
  switch (kind) {
  case 0: // well-shaped, convex or not
  default:
    return from_layout(uniform(rng, -1, 2), uniform(rng, 0.05, 1.5), uniform(rng, -1, 2),
                       -uniform(rng, 0.05, 1.5), scale);
  case 1: { // needles: tiny heights or a tiny edge
    const double h = std::pow(10.0, -uniform(rng, 4, 15));
    if (rng() % 2)
      return from_layout(uniform(rng, -1, 2), h, uniform(rng, -1, 2), -uniform(rng, 0.0, 1) * h,
                         scale);
    return from_layout(h * uniform(rng, -1, 1), h * uniform(rng, 0.1, 1), uniform(rng, -1, 2),
                       -uniform(rng, 0.05, 1), scale);
  }
  case 2: { // huge ratios and huge / tiny magnitudes
    const double big = std::pow(10.0, uniform(rng, -200, 200));
    Diamond d = from_layout(uniform(rng, -1, 2), uniform(rng, 1e-3, 1e3), uniform(rng, -1, 2),
                            -uniform(rng, 1e-3, 1e3), 1.0);
    d = {d.l_ij * big, d.l_jk * big, d.l_ki * big, d.l_il * big, d.l_lj * big};
    return d;
  }
  case 3: { // log-uniform independent lengths (often invalid)
    auto len = [&] { return std::pow(2.0, uniform(rng, -3, 3)); };
    return {len(), len(), len(), len(), len()};
  }
  case 4: { // small integers: many exact ties
    auto len = [&] { return double(1 + rng() % 12); };
    return {len(), len(), len(), len(), len()};
  }
  case 5: { // nearly degenerate at i or at j: k, i, l almost collinear
    const double xk = uniform(rng, -1.5, 1.5), yk = uniform(rng, 0.1, 1.5);
    const double t = uniform(rng, 0.2, 3), e = uniform(rng, -1e-12, 1e-12);
    Diamond d = from_layout(xk, yk, -t * xk + e, -t * yk, scale);
    return rng() % 2 ? swapped(d) : d;
  }
  case 6: { // nearly cocircular: four points on a circle
    double a[4];
    for (double& x : a)
      x = uniform(rng, 0, 2 * M_PI);
    std::sort(a, a + 4);
    auto p = [&](int m) { return std::array<double, 2>{std::cos(a[m]), std::sin(a[m])}; };
    auto dist = [](std::array<double, 2> u, std::array<double, 2> v) {
      return std::hypot(u[0] - v[0], u[1] - v[1]);
    };
    // CCW corners (i, l, j, k) = a[0..3]
    return {scale * dist(p(0), p(2)), scale * dist(p(2), p(3)), scale * dist(p(3), p(0)),
            scale * dist(p(0), p(1)), scale * dist(p(1), p(2))};
  }
  case 7: { // diamond with one triangle almost flat (valid or not by an ulp)
    Diamond d = from_layout(uniform(rng, -1, 2), uniform(rng, 0.05, 1.5), uniform(rng, -1, 2),
                            -uniform(rng, 0.05, 1.5), 1.0);
    d.l_lj = d.l_ij + d.l_il;
    for (int s = int(rng() % 5) - 2; s != 0; s += (s > 0 ? -1 : 1))
      d.l_lj = std::nextafter(d.l_lj, s > 0 ? 1e300 : 0.0);
    return d;
  }
  }
}

// ---------------------------------------------------------------- adversarial sets

/// Integer diamonds with the angle sum at i exactly π: i = (0,0) on the
/// segment from k = (−a, 0) to l = (b, 0), j = (u, v) with integer distances.
std::vector<Diamond> degenerate_at_i() {
  std::vector<Diamond> out;
  auto isqrt = [](std::int64_t n) -> std::int64_t {
    const std::int64_t r = std::int64_t(std::llround(std::sqrt(double(n))));
    return r * r == n ? r : -1;
  };
  for (std::int64_t v = 1; v <= 40; ++v)
    for (std::int64_t u = -40; u <= 40; ++u) {
      const std::int64_t ij = isqrt(u * u + v * v);
      if (ij < 0) continue;
      std::vector<std::array<std::int64_t, 2>> ks, ls; // (a, |jk|), (b, |lj|)
      for (std::int64_t a = 1; a <= 80; ++a) {
        const std::int64_t jk = isqrt((u + a) * (u + a) + v * v);
        if (jk > 0) ks.push_back({a, jk});
        const std::int64_t lj = isqrt((u - a) * (u - a) + v * v);
        if (lj > 0) ls.push_back({a, lj});
      }
      for (auto k : ks)
        for (auto l : ls)
          out.push_back({double(ij), double(k[1]), double(k[0]), double(l[0]), double(l[1])});
    }
  // keep an evenly spread subset of at most 80 (CORE::Expr time)
  std::vector<Diamond> kept;
  const std::size_t stride = out.size() / 80 + 1;
  for (std::size_t m = 0; m < out.size(); m += stride)
    kept.push_back(out[m]);
  return kept;
}

/// Integer cyclic quadrilaterals: points at angles 2φ on a circle, where the
/// φ have rational sine and cosine, so every chord 2R·|sin(φ1 − φ2)| is an
/// integer for a suitable R. Corners (i, l, j, k) counterclockwise.
std::vector<Diamond> cocircular() {
  std::vector<Diamond> out;
  // (cos, sin, 1) · hyp with sin ≥ 0 : angles φ in [0, π)
  std::vector<std::array<std::int64_t, 3>> t = {{1, 0, 1}, {0, 1, 1}};
  for (std::int64_t m = 2; m <= 3; ++m)
    for (std::int64_t n = 1; n < m; ++n)
      if (std::gcd(m, n) == 1 && (m - n) % 2 == 1) {
        const std::int64_t c = m * m - n * n, s = 2 * m * n, h = m * m + n * n;
        for (auto cs : {std::array<std::int64_t, 3>{c, s, h}, {-c, s, h}, {s, c, h}, {-s, c, h}})
          t.push_back(cs);
      }
  std::sort(t.begin(), t.end(), [](const auto& p, const auto& q) {
    return std::atan2(double(p[1]), double(p[0])) < std::atan2(double(q[1]), double(q[0]));
  });
  const std::size_t n = t.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t e = c + 1; e < n; ++e) {
          const std::size_t q[4] = {a, b, c, e};
          std::int64_t H = 1;
          for (std::size_t m : q)
            H *= t[m][2];
          auto chord = [&](std::size_t p, std::size_t r) {
            const std::int64_t num = t[p][1] * t[r][0] - t[p][0] * t[r][1];
            return double(H / (t[p][2] * t[r][2]) * (num < 0 ? -num : num));
          };
          // i = a, l = b, j = c, k = e
          out.push_back({chord(a, c), chord(c, e), chord(e, a), chord(a, b), chord(b, c)});
        }
  // rectangles and Thales diamonds on a common integer diameter
  const std::int64_t legs[][3] = {{3, 4, 5},    {6, 8, 10},   {5, 12, 13},  {8, 15, 17},
                                  {7, 24, 25},  {15, 20, 25}, {20, 21, 29}, {16, 63, 65},
                                  {33, 56, 65}, {39, 52, 65}, {25, 60, 65}};
  for (auto& p : legs)
    for (auto& q : legs)
      if (p[2] == q[2]) {
        out.push_back({double(p[2]), double(p[0]), double(p[1]), double(q[0]), double(q[1])});
        out.push_back({double(p[2]), double(p[1]), double(p[0]), double(q[0]), double(q[1])});
      }
  return out;
}

/// Needle diamonds with integer / dyadic lengths.
std::vector<Diamond> needles() {
  std::vector<Diamond> out;
  for (double n : {10.0, 1e4, 1e8, 1e15, 9007199254740991.0}) {
    out.push_back({1, n, n, n, n});             // two thin isosceles on a short edge
    out.push_back({2 * n - 1, n, n, n, n});     // two flat valid triangles
    out.push_back({2 * n, n, n, n, n});         // two exactly flat triangles (invalid)
    out.push_back({2 * n - 1, n, n - 1, n, n}); // invalid: n + n − 1 == 2n − 1
    out.push_back({n, n, 1, 1, n});             // needles with the long edge shared
    out.push_back({n, n + 1, 2, 2, n + 1});
    out.push_back({n + 1, n, 2, n, 2});
  }
  return out;
}

/// Perturbations of d: each length by ±1 nextafter step and by a relative
/// ±1e-15, and all five lengths at once by random ±1 ulp.
void add_perturbations(const Diamond& d, std::vector<Diamond>& out, Rng& rng) {
  auto at = [](Diamond& e, int m) -> double& {
    double* p[5] = {&e.l_ij, &e.l_jk, &e.l_ki, &e.l_il, &e.l_lj};
    return *p[m];
  };
  for (int m = 0; m < 5; ++m) {
    for (int steps : {-1, 1}) {
      Diamond e = d;
      double& x = at(e, m);
      for (int s = 0; s < std::abs(steps); ++s)
        x = std::nextafter(x, steps > 0 ? 2 * x : 0.0);
      out.push_back(e);
    }
    for (double rel : {-1e-15, 1e-15}) {
      Diamond e = d;
      at(e, m) *= 1 + rel;
      out.push_back(e);
    }
  }
  Diamond e = d;
  for (int m = 0; m < 5; ++m)
    at(e, m) = std::nextafter(at(e, m), rng() % 2 ? 2 * at(e, m) : 0.0);
  out.push_back(e);
}

struct Adversarial {
  std::vector<Diamond> degenerate, cocircular, needles, all;
};

const Adversarial& adversarial() {
  static const Adversarial a = [] {
    Adversarial r;
    for (const Diamond& d : degenerate_at_i()) {
      r.degenerate.push_back(d);
      r.degenerate.push_back(swapped(d)); // degenerate at j
      for (double s : {0x1p-40, 0x1p+40}) // exact scalings stay degenerate
        r.degenerate.push_back({d.l_ij * s, d.l_jk * s, d.l_ki * s, d.l_il * s, d.l_lj * s});
    }
    for (const Diamond& d : cocircular()) {
      r.cocircular.push_back(d);
      r.cocircular.push_back(swapped(d));
    }
    r.needles = needles();
    Rng rng(12345);
    for (const auto* set : {&r.degenerate, &r.cocircular, &r.needles})
      for (const Diamond& d : *set) {
        r.all.push_back(d);
        add_perturbations(d, r.all, rng);
        // rounded, non-dyadic scalings: nearly degenerate
        r.all.push_back({d.l_ij * 0.1, d.l_jk * 0.1, d.l_ki * 0.1, d.l_il * 0.1, d.l_lj * 0.1});
      }
    return r;
  }();
  return a;
}

} // namespace

// ====================================================================== tests

BOOST_AUTO_TEST_CASE(valid_triangle_degenerate_and_perturbed) {
  BOOST_TEST(!IP::is_valid_triangle(1, 2, 3));
  BOOST_TEST(!IP::is_valid_triangle(3, 1, 2));
  BOOST_TEST(IP::is_valid_triangle(3, 4, 5));
  BOOST_TEST(IP::is_valid_triangle(1, 1, 1));
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dmax = std::numeric_limits<double>::max();
  const double dmin = std::numeric_limits<double>::denorm_min();
  for (double bad : {inf, -inf, nan, -1.0, 0.0, -0.0}) {
    BOOST_TEST(!IP::is_valid_triangle(bad, 1, 1));
    BOOST_TEST(!IP::is_valid_triangle(1, bad, 1));
    BOOST_TEST(!IP::is_valid_triangle(1, 1, bad));
  }
  BOOST_TEST(IP::is_valid_triangle(dmax, dmax, dmax)); // sums overflow, answer does not
  BOOST_TEST(IP::is_valid_triangle(dmin, dmin, dmin));
  BOOST_TEST(!IP::is_valid_triangle(dmin, dmin, 2 * dmin));

  Rng rng(7);
  std::size_t checked = 0, exact_sums = 0;
  for (int it = 0; it < 20000; ++it) {
    // x + y exact when both are multiples of the same power of two with few bits
    const int e = int(rng() % 200) - 100;
    double x = std::ldexp(double(1 + rng() % (1u << 26)), e);
    double y = std::ldexp(double(1 + rng() % (1u << 26)), e - int(rng() % 20));
    if (it % 2) { // arbitrary doubles: fl(x + y) may round
      x = uniform(rng, 0, 1) * std::ldexp(1.0, e);
      y = uniform(rng, 0, 1) * std::ldexp(1.0, e);
    }
    const double s = x + y;
    if (QT(s) == QT(x) + QT(y)) ++exact_sums;
    std::vector<double> zs = {s, std::abs(x - y)};
    for (double z0 : {s, std::abs(x - y)})
      for (int k = 1; k <= 3; ++k) {
        double up = z0, down = z0;
        for (int m = 0; m < k; ++m) {
          up = std::nextafter(up, inf);
          down = std::nextafter(down, 0.0);
        }
        zs.push_back(up);
        zs.push_back(down);
      }
    for (double z : zs) {
      const bool ref = exact_valid(QT(x), QT(y), QT(z));
      BOOST_TEST(IP::is_valid_triangle(x, y, z) == ref);
      BOOST_TEST(IP::is_valid_triangle(z, x, y) == ref);
      BOOST_TEST(IP::is_valid_triangle(y, z, x) == ref);
      ++checked;
    }
  }
  BOOST_TEST(exact_sums > 5000u); // the exactly degenerate (x, y, x + y) cases did occur
  BOOST_TEST_MESSAGE("is_valid_triangle: " << checked << " triples checked");
}

BOOST_AUTO_TEST_CASE(adversarial_sets_are_what_they_claim) {
  const Adversarial& a = adversarial();
  BOOST_TEST(a.degenerate.size() >= 100u);
  BOOST_TEST(a.cocircular.size() >= 100u);
  // exactly degenerate: valid triangles, angle sum exactly π at i or j -> not convex
  for (const Diamond& d : a.degenerate) {
    const Answer r = rational_reference(d);
    BOOST_TEST((r.valid_k && r.valid_l && !r.convex));
  }
  // cocircular: exactly ZERO, and strictly convex
  for (const Diamond& d : a.cocircular) {
    const Answer r = rational_reference(d);
    BOOST_TEST((r.valid_k && r.valid_l && r.convex && r.delaunay == CGAL::ZERO));
    BOOST_TEST(IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj) == CGAL::ZERO);
    BOOST_TEST(IP::is_locally_delaunay(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
    BOOST_TEST(!IP::is_strictly_locally_delaunay(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
  }
}

BOOST_AUTO_TEST_CASE(adversarial_against_core_expr) {
  const Adversarial& a = adversarial();
  std::vector<Diamond> cases = a.all;
  Rng rng(99);
  while (cases.size() < std::max<std::size_t>(12000, a.all.size() + 5000))
    cases.push_back(random_diamond(rng));
  std::size_t disagreements = 0, rational_disagreements = 0, naive_mistakes = 0, fallbacks = 0,
              zeros = 0, exactly_flat = 0, non_delaunay = 0, non_delaunay_not_convex = 0;
  for (const Diamond& d : cases) {
    const Answer ref = core_reference(d);
    const Answer got = predicates_answer(d);
    // a non-Delaunay edge's diamond is strictly convex (the angles at i and j
    // sum to 2π − (α + β) < π): planar Delaunay flipping skips that test
    if (ref.delaunay == CGAL::NEGATIVE) {
      ++non_delaunay;
      if (!ref.convex) ++non_delaunay_not_convex;
    }
    if (!(got == ref)) {
      ++disagreements;
      BOOST_TEST_MESSAGE("disagreement on " << d << ": got " << got << ", reference " << ref);
    }
    if (!(rational_reference(d) == ref)) ++rational_disagreements;
    if (std::size_t(&d - cases.data()) < a.all.size()) {
      if (naive_answer(d).convex != ref.convex) ++naive_mistakes;
      if (ref.valid_k && ref.valid_l) {
        if (!CGAL::is_certain(
                IP::internal::convex_at_i_and_j_filter(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj)))
          ++fallbacks;
        if (ref.delaunay == CGAL::ZERO) ++zeros;
      }
      if (!ref.valid_k || !ref.valid_l) ++exactly_flat;
    }
  }
  BOOST_TEST(disagreements == 0u);
  BOOST_TEST(rational_disagreements == 0u); // the two references agree too
  BOOST_TEST(cases.size() >= 10000u);
  BOOST_TEST(fallbacks > 0u); // the exact stage was exercised
  BOOST_TEST(zeros > 0u);
  BOOST_TEST(exactly_flat > 0u);
  BOOST_TEST(non_delaunay > 1000u);
  BOOST_TEST(non_delaunay_not_convex == 0u);
  // why exactness matters: the acos angle-sum test gets some of these wrong
  BOOST_TEST(naive_mistakes > 0u);
  BOOST_TEST_MESSAGE("CORE::Expr reference: " << cases.size() << " diamonds (" << a.all.size()
                                              << " adversarial), " << fallbacks
                                              << " exact fallbacks, " << naive_mistakes
                                              << " naive convexity mistakes");
}

BOOST_AUTO_TEST_CASE(random_against_rational_reference) {
  // 1e6 mixed random diamonds against the §4 square-free formulation, no
  // filter, evaluated in Mpzf (Exact_rational takes ~7 µs per diamond, too slow
  // for 1e6 in a few seconds; it re-checks the first 1e5). See the file comment.
  Rng rng(2026);
  const std::size_t n = 1000000;
  std::size_t disagreements = 0, convex = 0, valid = 0, zero = 0, negative = 0, swap_mismatch = 0,
              reference_disagreements = 0, negative_not_convex = 0;
  for (std::size_t it = 0; it < n; ++it) {
    const Diamond d = random_diamond(rng);
    const Answer got = predicates_answer(d);
    const Answer ref = rational_reference<CGAL::Mpzf>(d);
    if (it < n / 10 && !(rational_reference<QT>(d) == ref)) ++reference_disagreements;
    if (!(got == ref)) {
      if (++disagreements <= 10)
        BOOST_TEST_MESSAGE("disagreement on " << d << ": got " << got << ", reference " << ref);
    }
    // relabelling i <-> j, k <-> l describes the same diamond
    const Diamond s = swapped(d);
    if (IP::is_strictly_convex_diamond(s.l_ij, s.l_jk, s.l_ki, s.l_il, s.l_lj) != got.convex ||
        IP::delaunay_sign(s.l_ij, s.l_jk, s.l_ki, s.l_il, s.l_lj) != got.delaunay)
      ++swap_mismatch;
    if (ref.delaunay == CGAL::NEGATIVE && !ref.convex) ++negative_not_convex; // see above
    valid += ref.valid_k && ref.valid_l;
    convex += ref.convex;
    zero += ref.valid_k && ref.valid_l && ref.delaunay == CGAL::ZERO;
    negative += ref.delaunay == CGAL::NEGATIVE;
  }
  BOOST_TEST(disagreements == 0u);
  BOOST_TEST(swap_mismatch == 0u);
  BOOST_TEST(reference_disagreements == 0u);
  BOOST_TEST(negative_not_convex == 0u);
  // the mix is a mix: both answers occur often
  BOOST_TEST(valid > n / 2);
  BOOST_TEST(convex > n / 5);
  BOOST_TEST(valid - convex > n / 10);
  BOOST_TEST(negative > n / 20);
  BOOST_TEST(zero > 0u);
  BOOST_TEST_MESSAGE("random: " << n << " diamonds, " << valid << " valid, " << convex
                                << " convex, " << zero << " cocircular");
}

BOOST_AUTO_TEST_CASE(semi_static_filter_boundary) {
  // Diamonds whose polynomials are within a few hundred ulps of zero
  // (cocircular and flat-at-i quads perturbed by k·2^-52 relative, k small),
  // at scales around the filter's range limits 2^±200: whenever the
  // semi-static stage answers, the answer is the exact one; it must answer
  // often (most cases) and also abstain near zero (the later stages decide).
  Rng rng(4242);
  std::vector<Diamond> base;
  const Adversarial& a = adversarial();
  base.insert(base.end(), a.cocircular.begin(), a.cocircular.end());
  base.insert(base.end(), a.degenerate.begin(), a.degenerate.end());
  for (int it = 0; it < 300; ++it) { // rounded cocircular and nearly flat ones
    Diamond d = random_diamond(rng);
    while (
        !(rational_reference<CGAL::Mpzf>(d).valid_k && rational_reference<CGAL::Mpzf>(d).valid_l))
      d = random_diamond(rng);
    base.push_back(d);
  }
  auto at = [](Diamond& e, int m) -> double& {
    double* p[5] = {&e.l_ij, &e.l_jk, &e.l_ki, &e.l_il, &e.l_lj};
    return *p[m];
  };
  std::size_t cases = 0, decided_delaunay = 0, abstained_delaunay = 0, decided_convex = 0,
              abstained_convex = 0, near_decided = 0, disagreements = 0;
  const double scales[] = {1.0,      0x1p-199, 0x1p-200, 0x1p-201, 0x1p+199,
                           0x1p+200, 0x1p+201, 0.1,      3.0e-61,  1.0e60};
  for (const Diamond& d0 : base)
    for (int k : {0, 1, -1, 2, -3, 5, 8, -13, 21, 64, -200}) {
      Diamond d = d0;
      const int m = int(rng() % 5);
      at(d, m) *= 1 + k * 0x1p-52;
      const double s = scales[rng() % (sizeof(scales) / sizeof(scales[0]))];
      for (int q = 0; q < 5; ++q)
        at(d, q) *= s;
      const Answer ref = rational_reference<CGAL::Mpzf>(d);
      ++cases;
      if (!(predicates_answer(d) == ref)) ++disagreements;
      if (!(ref.valid_k && ref.valid_l)) continue;
      const CGAL::Uncertain<CGAL::Sign> ds =
          IP::internal::delaunay_sign_semi_static(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
      if (CGAL::is_certain(ds)) {
        ++decided_delaunay;
        if (CGAL::get_certain(ds) != ref.delaunay) ++disagreements;
        // |P| / M below 2^-40: decided within ~1000x of the error bound
        const double L = d.l_ij * d.l_ij, sk = d.l_ki * d.l_ki + d.l_jk * d.l_jk,
                     sl = d.l_il * d.l_il + d.l_lj * d.l_lj;
        const double P = (sk - L) * d.l_il * d.l_lj + (sl - L) * d.l_ki * d.l_jk;
        const double M = (sk + L) * d.l_il * d.l_lj + (sl + L) * d.l_ki * d.l_jk;
        if (std::abs(P) < 0x1p-40 * M) ++near_decided;
      } else {
        ++abstained_delaunay;
      }
      const CGAL::Uncertain<bool> cs =
          IP::internal::convex_at_i_and_j_semi_static(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
      if (CGAL::is_certain(cs)) {
        ++decided_convex;
        if (CGAL::get_certain(cs) != ref.convex) ++disagreements;
      } else {
        ++abstained_convex;
      }
    }
  BOOST_TEST(disagreements == 0u);
  BOOST_TEST(decided_delaunay > cases / 3);
  BOOST_TEST(decided_convex > cases / 3);
  BOOST_TEST(abstained_delaunay > 100u);
  BOOST_TEST(abstained_convex > 100u);
  BOOST_TEST(near_decided > 100u);
  BOOST_TEST_MESSAGE("semi-static boundary: "
                     << cases << " diamonds, Delaunay decided " << decided_delaunay << " ("
                     << near_decided << " within 2^-40 of zero), abstained " << abstained_delaunay
                     << "; convexity decided " << decided_convex << ", abstained "
                     << abstained_convex);
}

BOOST_AUTO_TEST_CASE(integer_stage_against_exact_stage) {
  // The 128/256-bit integer stage, where it applies (exponents within 8),
  // agrees with the Mpzf stage on the adversarial sets, their perturbations
  // and scalings, and random diamonds; it must apply to most of them.
  std::vector<Diamond> cases = adversarial().all;
  Rng rng(777);
  for (int it = 0; it < 200000; ++it)
    cases.push_back(random_diamond(rng));
  std::size_t applied_d = 0, applied_c = 0, valid = 0, disagreements = 0, zeros = 0;
  for (const Diamond& d : cases) {
    if (!(IP::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki) &&
          IP::is_valid_triangle(d.l_ij, d.l_lj, d.l_il)))
      continue;
    ++valid;
    const CGAL::Uncertain<CGAL::Sign> s =
        IP::internal::delaunay_sign_integer(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
    if (CGAL::is_certain(s)) {
      ++applied_d;
      const CGAL::Sign e =
          IP::internal::delaunay_sign_exact(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
      if (CGAL::get_certain(s) != e) ++disagreements;
      zeros += e == CGAL::ZERO;
    }
    const CGAL::Uncertain<bool> c =
        IP::internal::convex_at_i_and_j_integer(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
    if (CGAL::is_certain(c)) {
      ++applied_c;
      if (CGAL::get_certain(c) !=
          IP::internal::convex_at_i_and_j_exact(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj))
        ++disagreements;
    }
  }
  BOOST_TEST(disagreements == 0u);
#ifdef __SIZEOF_INT128__
  BOOST_TEST(applied_d > valid / 2);
  BOOST_TEST(applied_c > valid / 2);
  BOOST_TEST(zeros > 100u); // exactly cocircular cases decided by the integer stage
#endif
  BOOST_TEST_MESSAGE("integer stage: " << valid << " valid diamonds, Delaunay decided " << applied_d
                                       << " (" << zeros << " zero), convexity " << applied_c);
}

BOOST_AUTO_TEST_CASE(exact_stage_number_types_agree) {
  // the generic polynomials give the same answers in Mpzf and Exact_rational
  for (const Diamond& d : adversarial().all) {
    const bool a =
        IP::internal::convex_at_i_and_j(QT(d.l_ij), QT(d.l_jk), QT(d.l_ki), QT(d.l_il), QT(d.l_lj));
    BOOST_TEST(a == IP::internal::convex_at_i_and_j_exact(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
    BOOST_TEST(IP::internal::delaunay_sign_of(QT(d.l_ij), QT(d.l_jk), QT(d.l_ki), QT(d.l_il),
                                              QT(d.l_lj)) ==
               IP::internal::delaunay_sign_exact(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
  }
}

BOOST_AUTO_TEST_CASE(non_finite_diamonds) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {inf, -inf, nan, -1.0, 0.0})
    for (int m = 0; m < 5; ++m) {
      double l[5] = {5, 3, 4, 3, 4};
      l[m] = bad;
      BOOST_TEST(!IP::is_strictly_convex_diamond(l[0], l[1], l[2], l[3], l[4]));
      BOOST_TEST(IP::delaunay_sign(l[0], l[1], l[2], l[3], l[4]) == CGAL::ZERO);
    }
  // finite but huge and tiny (the interval stage overflows / underflows):
  // dyadic scalings keep the rectangle cocircular and 12-13-5 / 9-15 degenerate
  for (double s : {0x1p+1000, 0x1p-1000, 0x1p-1070}) {
    BOOST_TEST(IP::is_strictly_convex_diamond(5 * s, 3 * s, 4 * s, 3 * s, 4 * s));
    BOOST_TEST(IP::delaunay_sign(5 * s, 3 * s, 4 * s, 3 * s, 4 * s) == CGAL::ZERO);
    BOOST_TEST(!IP::is_strictly_convex_diamond(12 * s, 13 * s, 5 * s, 9 * s, 15 * s));
    BOOST_TEST(IP::delaunay_sign(12 * s, 13 * s, 5 * s, 9 * s, 15 * s) == CGAL::POSITIVE);
  }
  for (double s : {1e300, 1e-300}) { // rounded scalings: compare with the reference
    const Diamond d{12 * s, 13 * s, 5 * s, 9 * s, 15 * s};
    BOOST_TEST(predicates_answer(d) == rational_reference(d));
  }
}

BOOST_AUTO_TEST_CASE(uv_quad_against_rational_orientation) {
  typedef CGAL::Epick::Point_2 P;
  auto exact_orientation = [](const P& p, const P& q, const P& r) {
    const QT det = (QT(q.x()) - QT(p.x())) * (QT(r.y()) - QT(p.y())) -
                   (QT(q.y()) - QT(p.y())) * (QT(r.x()) - QT(p.x()));
    return CGAL::sign(det);
  };
  auto reference = [&](const P& i, const P& j, const P& k, const P& l) {
    return exact_orientation(i, l, j) == CGAL::POSITIVE &&
           exact_orientation(l, j, k) == CGAL::POSITIVE &&
           exact_orientation(j, k, i) == CGAL::POSITIVE &&
           exact_orientation(k, i, l) == CGAL::POSITIVE;
  };
  // unit square: corners (i, l, j, k) counterclockwise
  BOOST_TEST(IP::is_strictly_convex_uv_quad(P(0, 0), P(1, 1), P(0, 1), P(1, 0)));
  BOOST_TEST(!IP::is_strictly_convex_uv_quad(P(0, 0), P(1, 1), P(1, 0), P(0, 1))); // clockwise
  BOOST_TEST(!IP::is_strictly_convex_uv_quad(P(0, 0), P(2, 0), P(1, 1), P(1, 0))); // l on ij
  BOOST_TEST(!IP::is_strictly_convex_uv_quad(P(0, 0), P(1, 1), P(0, 1), P(0.25, 0.25))); // dart
  BOOST_TEST(!IP::is_strictly_convex_uv_quad(P(0, 0), P(1, 1), P(0, 1), P(2, 2)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(!IP::is_strictly_convex_uv_quad(P(0, 0), P(1, 1), P(0, 1), P(nan, 0)));

  Rng rng(31);
  std::size_t disagreements = 0, positives = 0, collinear = 0;
  for (int it = 0; it < 60000; ++it) {
    std::array<P, 4> p;
    const int kind = it % 3;
    for (P& q : p) {
      if (kind == 0) // small integers: many collinear triples
        q = P(double(rng() % 5), double(rng() % 5));
      else if (kind == 1)
        q = P(uniform(rng, -1, 1), uniform(rng, -1, 1));
      else { // nearly collinear: on the line y = 0.1·x + 0.3, rounded
        const double x = uniform(rng, -1, 1);
        q = P(x, 0.1 * x + 0.3);
      }
    }
    const bool ref = reference(p[0], p[1], p[2], p[3]);
    if (IP::is_strictly_convex_uv_quad(p[0], p[1], p[2], p[3]) != ref) ++disagreements;
    positives += ref;
    collinear += exact_orientation(p[0], p[3], p[1]) == CGAL::ZERO;
  }
  BOOST_TEST(disagreements == 0u);
  BOOST_TEST(positives > 1000u);
  BOOST_TEST(collinear > 1000u);
}
