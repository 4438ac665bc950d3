// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The free-boundary conformal map of an intrinsic triangulation. The energy
// is the paper's area-weighted LSCM energy E_C = sum area·(1/2|J|² - det J)
// (Eq. 4; CGAL's LSCM_parameterizer_3 weights by area² and minimizes another
// quadratic), reported as E_C / A, A the UV area. sum area·det J = A is a
// boundary term, so E_C with two pinned vertices is an SPD quadratic; but its
// minimizer depends on the pins, and the reported ratio is not minimized by
// it. By default the map is therefore the free-boundary minimizer of E_C / A
// (in the spirit of the spectral conformal parameterization of Mullen, Tong,
// Alliez and Desbrun 2008, with the UV area as the normalization): an
// eigenvector of the smallest positive eigenvalue of the pencil
// L_C u = lambda A u (L_C, A the Hessians of E_C and of the UV area; A is
// indefinite). The ratio is invariant under similarities, so two vertices of
// the minimizer can be fixed: it is computed by a fixed-point (inverse)
// iteration on the one factorization of the pinned LSCM matrix, started at
// the pinned minimizer, keeping the iterate with the lowest ratio (see
// `internal::pinned_conformal_solve`). Explicit pins (`conformal_pins`) give
// exactly the pinned minimizer of E_C. The result is scaled to the surface
// area.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_CONFORMAL_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_CONFORMAL_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

namespace internal {

/// Refinement steps of the default conformal map towards the free-boundary
/// minimizer of the reported energy (see `pinned_conformal_solve`).
constexpr int conformal_free_boundary_steps = 30;

/// Dijkstra distances over the intrinsic edge graph from `source`.
template <class GT>
std::vector<double> graph_distances(const Intrinsic_triangulation<GT>& tr, std::size_t source) {
  const auto& m = tr.mesh();
  std::vector<double> d(tr.number_of_vertices(), std::numeric_limits<double>::infinity());
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[source] = 0;
  q.emplace(0.0, source);
  while (!q.empty()) {
    const Item it = q.top();
    q.pop();
    if (it.first > d[it.second]) continue;
    for (auto h : CGAL::halfedges_around_target(m.halfedge(tr.vertex(it.second)), m)) {
      const std::size_t w = m.source(h).idx();
      const double nd = it.first + tr.length(h);
      if (nd < d[w]) {
        d[w] = nd;
        q.emplace(nd, w);
      }
    }
  }
  return d;
}

/// Two boundary vertices far apart: a double sweep of Dijkstra's algorithm
/// (farthest boundary vertex from loop[0], then the farthest from that one),
/// with their graph distance. Only vertices that touch a nondegenerate
/// triangle are candidates (a vertex whose triangles all have zero area is
/// not held by the energy, so pinning it would pin nothing); if there is
/// none, all boundary vertices are.
template <class GT>
std::pair<std::array<std::size_t, 2>, double>
far_boundary_pair(const Intrinsic_triangulation<GT>& tr, const std::vector<std::size_t>& loop,
                  const std::vector<Face_data>& faces) {
  std::vector<bool> held(tr.number_of_vertices(), false);
  for (const Face_data& f : faces)
    if (!f.rest.is_degenerate())
      for (int k = 0; k < 3; ++k)
        held[f.v[k]] = true;
  std::vector<std::size_t> candidates;
  for (std::size_t v : loop)
    if (held[v]) candidates.push_back(v);
  if (candidates.empty()) candidates = loop;
  auto farthest = [&candidates](const std::vector<double>& d) {
    std::size_t best = candidates[0];
    for (std::size_t v : candidates)
      if (std::isfinite(d[v]) && d[v] > d[best]) best = v;
    return best;
  };
  const std::size_t b = farthest(graph_distances(tr, candidates[0]));
  const std::vector<double> db = graph_distances(tr, b);
  const std::size_t a = farthest(db);
  return {{{b, a}}, db[a]};
}

/// Hessian of the signed UV area 1/2 sum_i x_i (y_{i+1} - y_{i-1}) of a
/// triangle, in the order (x_0, y_0, x_1, ...). Constant: the area is
/// quadratic in the UVs.
inline Eigen::Matrix<double, 6, 6> uv_area_hessian() {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    H(2 * i, 2 * j + 1) += 0.5;
    H(2 * j + 1, 2 * i) += 0.5;
    H(2 * i, 2 * k + 1) -= 0.5;
    H(2 * k + 1, 2 * i) -= 0.5;
  }
  return H;
}

/// E_C / A of `uv` (+infinity when the UV area is not positive).
inline double conformal_ratio(const Conformal_energy& energy, const std::vector<Face_data>& faces,
                              const UV_map& uv) {
  const Energy_value e = evaluate_energy(energy, faces, uv);
  return e.uv_area > 0 ? e.raw / e.uv_area : std::numeric_limits<double>::infinity();
}

/// The step t minimizing the ratio E_C / A on the line u(t) = `a` + t (`b` -
/// `a`) (1 when no other point of the line is better). E_C and A are
/// quadratic: with the bilinear forms e_0 = E(a), e_1 = E(a, d), e_2 = E(d)
/// and a_0, a_1, a_2 likewise for A (d = b - a), the stationary points of
/// (e_0 + 2t e_1 + t² e_2) / (a_0 + 2t a_1 + t² a_2) solve
/// (e_2 a_1 - e_1 a_2) t² + (e_2 a_0 - e_0 a_2) t + (e_1 a_0 - e_0 a_1) = 0.
/// Per face E = area (1/2 |J|² - det J) and A = area det J, J the Jacobian.
inline double best_ratio_step(const std::vector<Face_data>& faces, const UV_map& a,
                              const UV_map& b) {
  double e0 = 0, e1 = 0, e2 = 0, a0 = 0, a1 = 0, a2 = 0;
  for (const Face_data& f : faces) {
    if (f.rest.is_degenerate()) continue;
    Eigen::Matrix2d Ua, Ud;
    Ua.col(0) = a[f.v[1]] - a[f.v[0]];
    Ua.col(1) = a[f.v[2]] - a[f.v[0]];
    Ud.col(0) = (b[f.v[1]] - a[f.v[1]]) - (b[f.v[0]] - a[f.v[0]]);
    Ud.col(1) = (b[f.v[2]] - a[f.v[2]]) - (b[f.v[0]] - a[f.v[0]]);
    const Eigen::Matrix2d Ja = Ua * f.rest.X_inv, Jd = Ud * f.rest.X_inv;
    const double w = f.rest.area;
    const double daa = Ja(0, 0) * Ja(1, 1) - Ja(0, 1) * Ja(1, 0);
    const double ddd = Jd(0, 0) * Jd(1, 1) - Jd(0, 1) * Jd(1, 0);
    const double dad = 0.5 * (Ja(0, 0) * Jd(1, 1) + Jd(0, 0) * Ja(1, 1) - Ja(0, 1) * Jd(1, 0) -
                              Jd(0, 1) * Ja(1, 0));
    e0 += w * (0.5 * Ja.squaredNorm() - daa);
    e1 += w * (0.5 * Ja.cwiseProduct(Jd).sum() - dad);
    e2 += w * (0.5 * Jd.squaredNorm() - ddd);
    a0 += w * daa;
    a1 += w * dad;
    a2 += w * ddd;
  }
  auto ratio_at = [&](double t) {
    const double A = a0 + t * (2 * a1 + t * a2);
    return A > 0 ? (e0 + t * (2 * e1 + t * e2)) / A : std::numeric_limits<double>::infinity();
  };
  const double q2 = e2 * a1 - e1 * a2, q1 = e2 * a0 - e0 * a2, q0 = e1 * a0 - e0 * a1;
  double roots[2] = {1.0, 1.0};
  if (q2 != 0) {
    const double disc = q1 * q1 - 4 * q2 * q0;
    if (disc >= 0) {
      const double s = -0.5 * (q1 + std::copysign(std::sqrt(disc), q1));
      roots[0] = s / q2;
      if (s != 0) roots[1] = q0 / s;
    }
  } else if (q1 != 0) {
    roots[0] = -q0 / q1;
  }
  double best_t = 1.0, best = ratio_at(1.0);
  for (double t : roots)
    if (std::isfinite(t) && std::abs(t) <= 1e3 && ratio_at(t) < best) {
      best = ratio_at(t);
      best_t = t;
    }
  return best_t;
}

/// The conformal map with the vertices `pins` fixed at their `uv` values
/// (the others are ignored): the minimizer of E_C, one SPD solve. With
/// `max_refinements` > 0 the result is then moved to the free-boundary
/// minimizer of E_C / A (see the file comment) by the iteration
/// L_WW w_{k+1} = -L_WP u_P + rho_k (A u_k)_W, rho_k = E_C(u_k) / A(u_k), on
/// the same factorization (W the free coordinates, P the pinned ones): a
/// fixed point satisfies L_C u = rho A u away from the pins, and since the
/// ratio is invariant under similarities, fixing two vertices of its
/// minimizer loses nothing. Near the minimizer the error contracts by
/// lambda_1 / nu_1 per step (lambda_1 the minimum ratio, nu_1 the smallest
/// positive eigenvalue of the pencil with both pins at the origin). The
/// iterate with the lowest ratio is kept; the iteration stops when the ratio
/// decreases by less than `tolerance` (relative) or stops decreasing, or
/// when `callbacks`' `iteration_callback` (if any), called after each
/// refinement with the ratio, asks to stop (`r.stopped`).
/// Returns the number of solves, 0 on failure (`r` says why).
inline int pinned_conformal_solve(const std::vector<Face_data>& faces,
                                  const std::array<std::size_t, 2>& pins, Linear_solver kind,
                                  int max_refinements, double tolerance, UV_map& uv,
                                  Optimizer_result& r,
                                  const Optimizer_options* callbacks = nullptr) {
  const Conformal_energy energy;
  const std::size_t n2 = 2 * uv.size();
  std::vector<int> free_index(n2, -1);
  std::vector<std::size_t> free_dof;
  for (std::size_t d = 0; d < n2; ++d)
    if (d / 2 != pins[0] && d / 2 != pins[1]) {
      free_index[d] = static_cast<int>(free_dof.size());
      free_dof.push_back(d);
    }
  for (std::size_t d : free_dof)
    uv[d / 2][d % 2] = 0.0;
  const int nf = static_cast<int>(free_dof.size());
  if (nf == 0) return 1;
  Face_matrix_assembler<2> L;
  L.initialize(faces, free_index, nf);
  Eigen::MatrixXd rhs0 = Eigen::MatrixXd::Zero(nf, 1);
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face_data& f = faces[fi];
    const Eigen::Matrix<double, 6, 6> K =
        f.rest.is_degenerate() ? degenerate_triangle_stiffness_2()
                               : triangle_energy_hessian(energy, f.rest, zero, zero, zero, false);
    L.add(fi, K);
    Eigen::Matrix<double, 6, 1> u;
    for (int a = 0; a < 3; ++a)
      u.segment<2>(2 * a) = uv[f.v[a]];
    if (u.isZero()) continue;
    const Eigen::Matrix<double, 6, 1> g = K * u; // the gradient of the pinned values
    for (int k = 0; k < 6; ++k) {
      const int row = L.dof(f, k);
      if (row >= 0) rhs0(row, 0) -= g[k];
    }
  }
  const int bad = first_unconstrained_row(L);
  if (bad >= 0) {
    fail(r, Optimizer_status::UNCONSTRAINED_VERTEX, "vertex " + std::to_string(free_dof[bad] / 2));
    return 0;
  }
  Sparse_spd_solver solver(kind);
  if (!solver.compute(L.matrix())) {
    fail(r, Optimizer_status::SOLVER_FAILED,
         std::string(linear_solver_name(solver.kind())) +
             " factorization failed (matrix not positive definite)");
    return 0;
  }
  const Eigen::Matrix<double, 6, 6> H = uv_area_hessian();
  Eigen::MatrixXd rhs = rhs0, X;
  UV_map best;
  double best_ratio = std::numeric_limits<double>::infinity();
  int solves = 0;
  for (int k = 0;; ++k) {
    if (!solver.solve(rhs, X) || !X.allFinite()) {
      if (k > 0) break; // keep the best refinement
      fail(r, Optimizer_status::SOLVER_FAILED, "non-finite solution");
      return 0;
    }
    ++solves;
    for (int i = 0; i < nf; ++i)
      uv[free_dof[i] / 2][free_dof[i] % 2] = X(i, 0);
    if (max_refinements <= 0) return solves;
    double ratio = std::numeric_limits<double>::infinity();
    if (k > 0) {
      // extrapolate along the step: the best point of the line through the
      // last iterate and its image (t = 1 is the plain fixed-point step)
      const double t = best_ratio_step(faces, best, uv);
      if (t != 1.0) {
        UV_map plain = uv;
        for (std::size_t d : free_dof)
          uv[d / 2][d % 2] = best[d / 2][d % 2] + t * (plain[d / 2][d % 2] - best[d / 2][d % 2]);
        ratio = conformal_ratio(energy, faces, uv);
        if (!(ratio < best_ratio)) { // rounding: fall back to the plain step
          uv.swap(plain);
          ratio = std::numeric_limits<double>::infinity();
        }
      }
    }
    if (!(ratio < std::numeric_limits<double>::infinity()))
      ratio = conformal_ratio(energy, faces, uv);
    if (!(ratio < best_ratio)) break;
    const bool small_step = best_ratio - ratio <= tolerance * ratio;
    best_ratio = ratio;
    best = uv;
    if (small_step || k >= max_refinements) break;
    if (callbacks && !continue_after_iteration(*callbacks, solves, ratio, r)) break;
    rhs = rhs0;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const Face_data& f = faces[fi];
      if (f.rest.is_degenerate()) continue;
      Eigen::Matrix<double, 6, 1> u;
      for (int a = 0; a < 3; ++a)
        u.segment<2>(2 * a) = uv[f.v[a]];
      const Eigen::Matrix<double, 6, 1> au = ratio * (H * u);
      for (int c = 0; c < 6; ++c) {
        const int row = L.dof(f, c);
        if (row >= 0) rhs(row, 0) += au[c];
      }
    }
  }
  if (!best.empty()) uv.swap(best);
  return solves;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes the reported conformal energy (`Conformal_energy`, area-weighted,
/// divided by the UV area) of `tr` with a free boundary. By default two
/// boundary vertices far apart that touch a nondegenerate triangle are
/// pinned at (0, 0) and (d, 0), d their graph distance, the pinned minimizer
/// of the energy is computed by one sparse SPD solve, and then refined on the
/// same factorization towards the free-boundary minimizer of the reported
/// energy (the two pins keep their places; the others, boundary included,
/// move; `iterations` counts the solves). With `options.conformal_pins` set,
/// exactly those two vertices are pinned and the result is the minimizer of
/// the energy for them (one solve). With `options.normalize_conformal_area`
/// the map is then scaled about the first pin to the surface area. `uv` is
/// resized to one entry per vertex; its input values are ignored (the result
/// is a deterministic function of `tr`). `reported_energy` is the energy
/// divided by the UV area. Zero-area triangles contribute no energy and get
/// the weak spring of `harmonic_map()` in the matrix. Injectivity is not
/// guaranteed (the free boundary may overlap): see `inverted_triangles`.
template <class GT>
Optimizer_result conformal_map(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                               const Optimizer_options& options = Optimizer_options()) {
  internal::Wall_timer timer;
  Optimizer_result r;
  const Conformal_energy energy;
  std::vector<std::size_t> loop;
  if (!internal::check_triangulation(tr, options, r) ||
      !internal::checked_boundary_loop(tr, loop, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  const std::size_t n = tr.number_of_vertices();
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  std::array<std::size_t, 2> pins;
  double dist = 0;
  const bool explicit_pins = options.conformal_pins[0] >= 0 || options.conformal_pins[1] >= 0;
  if (explicit_pins) {
    const long a = options.conformal_pins[0], b = options.conformal_pins[1];
    if (a < 0 || b < 0 || a >= static_cast<long>(n) || b >= static_cast<long>(n) || a == b) {
      internal::fail(r, Optimizer_status::INVALID_OPTION,
                     "conformal pins " + std::to_string(a) + ", " + std::to_string(b) +
                         " are not two distinct vertices");
      r.seconds = timer.seconds();
      return r;
    }
    pins = {{static_cast<std::size_t>(a), static_cast<std::size_t>(b)}};
    dist = internal::graph_distances(tr, pins[0])[pins[1]];
  } else {
    const auto p = internal::far_boundary_pair(tr, loop, faces);
    pins = p.first;
    dist = p.second;
  }
  if (!(dist > 0) || !std::isfinite(dist)) dist = 1.0; // scale is normalized below anyway
  uv.assign(n, Eigen::Vector2d::Zero());
  uv[pins[1]] = Eigen::Vector2d(dist, 0.0);
  const int refinements = explicit_pins ? 0 : internal::conformal_free_boundary_steps;
  const int solves = internal::pinned_conformal_solve(faces, pins, options.linear_solver,
                                                      refinements, 1e-6, uv, r, &options);
  if (solves > 0) {
    r.iterations = solves;
    r.converged = !r.stopped;
    if (options.normalize_conformal_area) {
      const Energy_value e = internal::evaluate_energy(energy, faces, uv);
      const double A = internal::surface_area(faces);
      if (e.uv_area > 0 && A > 0) internal::scale_uv(uv, uv[pins[0]], std::sqrt(A / e.uv_area));
    }
    internal::finish_result(energy, tr, faces, uv, timer, r);
    if (r.ok() && !(r.uv_area > 0))
      internal::fail(r, Optimizer_status::NON_FINITE_ENERGY,
                     "the UV area is not positive, the reported energy is undefined");
  }
  r.seconds = timer.seconds();
  if (options.verbose)
    internal::log_stream(options) << "conformal: " << (r.ok() ? "ok" : r.message) << ", pins "
                                  << pins[0] << " " << pins[1] << ", energy " << r.energy
                                  << ", reported " << r.reported_energy << ", "
                                  << r.inverted_triangles << " non-positive triangles, "
                                  << r.seconds << " s\n";
  return r;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_CONFORMAL_OPTIMIZER_H
