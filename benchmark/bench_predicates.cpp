// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Benchmark of the exact filtered predicates of predicates.h against the naive
// cosine-law versions (test/Intrinsic_parameterization/reference_predicates.h),
// the exact stage alone (Mpzf, Exact_rational) and an interval-filtered version
// of the N·√H formulation of ARCHITECTURE.md §4. Prints ns/call (median of
// several runs) and the fraction of calls that needed the exact fallback, on
// well-shaped and on mixed (needles, near-degenerate, integer) random diamonds.

#include <CGAL/Intrinsic_parameterization/predicates.h>
#include "../test/Intrinsic_parameterization/reference_predicates.h"

#include <CGAL/Exact_rational.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace po = boost::program_options;

namespace {

struct Diamond {
  double l_ij, l_jk, l_ki, l_il, l_lj;
};

typedef std::mt19937_64 Rng;
double uniform(Rng& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

Diamond from_layout(double xk, double yk, double xl, double yl, double s) {
  return {s, s * std::hypot(xk - 1, yk), s * std::hypot(xk, yk), s * std::hypot(xl, yl),
          s * std::hypot(xl - 1, yl)};
}

/// i = (0,0), j = (1,0), k above and l below, at random: about half convex.
Diamond well_shaped(Rng& rng) {
  return from_layout(uniform(rng, -1, 2), uniform(rng, 0.05, 1.5), uniform(rng, -1, 2),
                     -uniform(rng, 0.05, 1.5),
                     std::ldexp(uniform(rng, 0.5, 1), int(rng() % 21) - 10));
}

/// Well-shaped, needles, nearly degenerate at i, small integer lengths.
Diamond mixed(Rng& rng) {
  switch (rng() % 4) {
  case 0:
  default:
    return well_shaped(rng);
  case 1: {
    const double h = std::pow(10.0, -uniform(rng, 4, 15));
    return from_layout(uniform(rng, -1, 2), h, uniform(rng, -1, 2), -uniform(rng, 0.0, 1) * h, 1);
  }
  case 2: {
    const double xk = uniform(rng, -1.5, 1.5), yk = uniform(rng, 0.1, 1.5),
                 t = uniform(rng, 0.2, 3);
    return from_layout(xk, yk, -t * xk + uniform(rng, -1e-12, 1e-12), -t * yk, 1);
  }
  case 3: {
    auto len = [&] { return double(1 + rng() % 12); };
    return {len(), len(), len(), len(), len()};
  }
  }
}

/// ARCHITECTURE §4 as written: sign of x·√X + y·√Y by comparing squares,
/// filtered by intervals, exact fallback in Mpzf. For comparison only.
template <class NT>
typename CGAL::Same_uncertainty_nt<bool, NT>::type root_sum_positive(const NT& x, const NT& X,
                                                                     const NT& y, const NT& Y) {
  // x√X + y√Y > 0  <=>  (x > 0 or y > 0) and (x ≥ 0 or x²X < y²Y) and (y ≥ 0 or y²Y < x²X)
  return CGAL_AND_3(CGAL_OR(CGAL::is_positive(x), CGAL::is_positive(y)),
                    CGAL_OR(!CGAL::is_negative(x), x * x * X < y * y * Y),
                    CGAL_OR(!CGAL::is_negative(y), y * y * Y < x * x * X));
}
template <class NT>
typename CGAL::Same_uncertainty_nt<bool, NT>::type
convex_by_heron(const NT& ij, const NT& jk, const NT& ki, const NT& il, const NT& lj) {
  const NT L = ij * ij;
  const NT Hk = (ij + jk + ki) * (jk + ki - ij) * (ij - jk + ki) * (ij + jk - ki);
  const NT Hl = (ij + lj + il) * (lj + il - ij) * (ij - lj + il) * (ij + lj - il);
  const NT Pk = (ki - jk) * (ki + jk), Pl = (il - lj) * (il + lj);
  return CGAL_AND(root_sum_positive(NT(L + Pk), Hl, NT(L + Pl), Hk),
                  root_sum_positive(NT(L - Pk), Hl, NT(L - Pl), Hk));
}
bool convex_by_heron_filtered(const Diamond& d) {
  if (!IP::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki) ||
      !IP::is_valid_triangle(d.l_ij, d.l_lj, d.l_il))
    return false;
  {
    CGAL::Protect_FPU_rounding<true> p;
    typedef IP::internal::Length_interval I;
    const CGAL::Uncertain<bool> r =
        convex_by_heron(I(d.l_ij), I(d.l_jk), I(d.l_ki), I(d.l_il), I(d.l_lj));
    if (CGAL::is_certain(r)) return CGAL::get_certain(r);
  }
  typedef IP::internal::Exact_length_nt E;
  return convex_by_heron(E(d.l_ij), E(d.l_jk), E(d.l_ki), E(d.l_il), E(d.l_lj));
}

/// Median over `runs` of the ns per call of `f` over `passes` sweeps of `data`.
template <class F>
double time_ns(const std::vector<Diamond>& data, int passes, int runs, F f, long& sink) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    long count = 0;
    for (int p = 0; p < passes; ++p)
      for (const Diamond& d : data)
        count += long(f(d));
    const auto stop = std::chrono::steady_clock::now();
    sink += count;
    t.push_back(std::chrono::duration<double, std::nano>(stop - start).count() /
                (double(passes) * double(data.size())));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000000;
  int passes = 10, runs = 5;
  std::size_t n_rational = 200000;
  po::options_description opts("bench_predicates: ns/call of the length predicates");
  opts.add_options()("help,h", "this help")("diamonds,n", po::value(&n)->default_value(n),
                                            "random diamonds in the data set")(
      "passes,p", po::value(&passes)->default_value(passes), "sweeps of the set per run")(
      "runs,r", po::value(&runs)->default_value(runs), "runs (the median is reported)")(
      "rational", po::value(&n_rational)->default_value(n_rational),
      "diamonds for the slow exact-only Exact_rational row (0 to skip)");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  if (vm.count("help")) {
    opts.print(std::cout);
    return 0;
  }
  if (n == 0 || passes <= 0 || runs <= 0) return 1;

  long sink = 0;
  for (const char* set : {"well-shaped", "mixed"}) {
    Rng rng(42);
    std::vector<Diamond> data(n);
    for (Diamond& d : data)
      d = (set[0] == 'w') ? well_shaped(rng) : mixed(rng);

    std::size_t valid = 0, convex = 0, fb_convex = 0, fb_delaunay = 0, naive_convex_wrong = 0,
                naive_delaunay_wrong = 0;
    for (const Diamond& d : data) {
      if (!IP::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki) ||
          !IP::is_valid_triangle(d.l_ij, d.l_lj, d.l_il))
        continue;
      ++valid;
      const bool c = IP::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
      convex += c;
      fb_convex += !CGAL::is_certain(
          IP::internal::convex_at_i_and_j_filter(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
      fb_delaunay += !CGAL::is_certain(
          IP::internal::delaunay_sign_filter(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
      naive_convex_wrong +=
          IP::naive::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj) != c;
      naive_delaunay_wrong += IP::naive::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj) !=
                              IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
    }

    const long calls = long(n) * passes;
    std::printf("\n%s diamonds: %zu (x %d passes = %ld calls per run, median of %d runs)\n", set, n,
                passes, calls, runs);
    std::printf("  both triangles valid %.1f%%, strictly convex %.1f%% of valid\n",
                100.0 * double(valid) / double(n), 100.0 * double(convex) / double(valid));
    std::printf("  exact fallback: convexity %.4f%%, Delaunay %.4f%% of valid diamonds\n",
                100.0 * double(fb_convex) / double(valid),
                100.0 * double(fb_delaunay) / double(valid));
    std::printf("  naive answers differing from exact: convexity %zu, Delaunay sign %zu\n",
                naive_convex_wrong, naive_delaunay_wrong);
    std::printf("  %-52s %10s\n", "predicate", "ns/call");

    auto row = [&](const char* name, double ns) { std::printf("  %-52s %10.1f\n", name, ns); };
    row("is_strictly_convex_diamond (filtered, exact)",
        time_ns(
            data, passes, runs,
            [](const Diamond& d) {
              return IP::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
            },
            sink));
    row("naive::is_strictly_convex_diamond (acos sums)",
        time_ns(
            data, passes, runs,
            [](const Diamond& d) {
              return IP::naive::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
            },
            sink));
    row("delaunay_sign (filtered, exact)",
        time_ns(
            data, passes, runs,
            [](const Diamond& d) {
              return int(IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
            },
            sink));
    row("naive::delaunay_sign (cos/sqrt(1-cos^2))",
        time_ns(
            data, passes, runs,
            [](const Diamond& d) {
              return int(IP::naive::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
            },
            sink));
    row("is_valid_triangle x2 (exact, double only)",
        time_ns(
            data, passes, runs,
            [](const Diamond& d) {
              return IP::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki) &&
                     IP::is_valid_triangle(d.l_ij, d.l_lj, d.l_il);
            },
            sink));
    row("convexity, section-4 N*sqrt(H) form (filtered)",
        time_ns(data, passes, runs, convex_by_heron_filtered, sink));
    row("convexity, exact stage only (Mpzf)",
        time_ns(
            data, 1, runs,
            [](const Diamond& d) {
              return IP::internal::convex_at_i_and_j_exact(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
            },
            sink));
    row("delaunay_sign, exact stage only (Mpzf)",
        time_ns(
            data, 1, runs,
            [](const Diamond& d) {
              return int(IP::internal::delaunay_sign_exact(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
            },
            sink));
    if (n_rational > 0) {
      const std::vector<Diamond> sub(data.begin(), data.begin() + std::min(n, n_rational));
      row("convexity, exact stage only (Exact_rational)",
          time_ns(
              sub, 1, runs,
              [](const Diamond& d) {
                typedef CGAL::Exact_rational Q;
                return bool(IP::internal::convex_at_i_and_j(Q(d.l_ij), Q(d.l_jk), Q(d.l_ki),
                                                            Q(d.l_il), Q(d.l_lj)));
              },
              sink));
    }
  }
  std::printf("\n(checksum %ld)\n", sink);
  return 0;
}
