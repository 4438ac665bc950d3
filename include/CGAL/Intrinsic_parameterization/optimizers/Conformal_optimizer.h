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
// the minimizer can be fixed: it is computed by Rayleigh-Ritz on a Krylov
// space of the one factorization of the pinned LSCM matrix, started at the
// pinned minimizer, keeping the iterate with the lowest ratio (see
// `internal::pinned_conformal_solve`). That matrix is assembled as
// E_C = E_D - A suggests (`internal::Conformal_system`): two copies of the
// cotan Laplacian coupled only on the boundary, where A lives. Explicit pins
// (`conformal_pins`) give exactly the pinned minimizer of E_C. The result is
// scaled to the surface area.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_CONFORMAL_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_CONFORMAL_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>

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

/// E_C / A of `uv` (+infinity when the UV area is not positive).
inline double conformal_ratio(const Conformal_energy& energy, const std::vector<Face_data>& faces,
                              const UV_map& uv) {
  const Energy_value e = evaluate_energy(energy, faces, uv);
  return e.uv_area > 0 ? e.raw / e.uv_area : std::numeric_limits<double>::infinity();
}

/// The Hessian of E_C = E_D - A split as that identity suggests (the paper's
/// Eq. 4), in the dofs 2v + c: `dirichlet`, the scalar cotan Laplacian L
/// (n x n, the weak spring of `degenerate_triangle_stiffness` on zero-area
/// triangles), shared by x and y, E_D = 1/2 (xᵀLx + yᵀLy); and `area_edges`,
/// the directed edges (i, j) that carry the UV area A = 1/2 sum (x_i y_j -
/// x_j y_i). The per-face area terms of an edge between two nondegenerate
/// triangles cancel (exactly, as +-1 counts), so only the boundary of the
/// nondegenerate region is left: the coupled matrix diag(L, L) - M_A has the
/// pattern of two scalar Laplacians plus a boundary-sized coupling, a factor
/// with about twice (not eight times) the work of L's, where the assembly of
/// the per-face 6x6 Hessians couples every x to every y structurally.
struct Conformal_system {
  Sparse_matrix dirichlet;
  std::vector<std::array<int, 2>> area_edges; // (with multiplicity)

  Conformal_system(const std::vector<Face_data>& faces, std::size_t n) {
    std::vector<int> all(n);
    for (std::size_t v = 0; v < n; ++v)
      all[v] = static_cast<int>(v);
    Face_matrix_assembler<1> L;
    L.initialize(faces, all, static_cast<int>(n));
    // the directed edges as an antisymmetric matrix of counts: entry (i, j)
    // is the number of nondegenerate faces with edge i -> j minus those
    // with j -> i
    Eigen::Matrix3d turn;
    turn << 0, 1, -1, -1, 0, 1, 1, -1, 0;
    for (std::size_t fi = 0; fi < faces.size(); ++fi)
      if (!faces[fi].rest.is_degenerate()) L.add(fi, turn);
    const Sparse_matrix& C = L.matrix();
    for (int j = 0; j < C.outerSize(); ++j)
      for (Sparse_matrix::InnerIterator it(C, j); it; ++it)
        for (int k = 0; k < static_cast<int>(it.value()); ++k) // positive counts: i -> j
          area_edges.push_back({{static_cast<int>(it.row()), j}});
    L.set_zero();
    for (std::size_t fi = 0; fi < faces.size(); ++fi)
      L.add(fi, cotan_stiffness(faces[fi].rest));
    dirichlet = L.matrix();
  }

  /// M_A u (A = 1/2 uᵀ M_A u), `u` and the result in the dofs 2v + c.
  Eigen::VectorXd area_times(const Eigen::VectorXd& u) const {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(u.size());
    for (const std::array<int, 2>& e : area_edges) {
      const int i = e[0], j = e[1];
      y[2 * i] += 0.5 * u[2 * j + 1];
      y[2 * j + 1] += 0.5 * u[2 * i];
      y[2 * j] -= 0.5 * u[2 * i + 1];
      y[2 * i + 1] -= 0.5 * u[2 * j];
    }
    return y;
  }
  /// (diag(L, L) - M_A) u.
  Eigen::VectorXd hessian_times(const Eigen::VectorXd& u) const {
    const Eigen::Index n = dirichlet.rows();
    Eigen::Map<const Eigen::Matrix<double, 2, Eigen::Dynamic>> U(u.data(), 2, n);
    Eigen::VectorXd y(u.size());
    Eigen::Map<Eigen::Matrix<double, 2, Eigen::Dynamic>> Y(y.data(), 2, n);
    Y = (dirichlet * U.transpose()).transpose(); // L symmetric
    return y - area_times(u);
  }

  /// The rows and columns of diag(L, L) - M_A whose `free_index` (of the
  /// dofs 2v + c) is not negative, numbered by it (in increasing dof order),
  /// and `rhs` = -(that matrix's columns of the fixed dofs) times `u`'s
  /// fixed values.
  Sparse_matrix free_block(const std::vector<int>& free_index, int n_free, const Eigen::VectorXd& u,
                           Eigen::VectorXd& rhs) const {
    // the coupling entries (column dof, row dof, value) of -M_A, by column
    std::vector<std::vector<std::pair<int, double>>> coupling(free_index.size());
    for (const std::array<int, 2>& e : area_edges) {
      const int i = e[0], j = e[1];
      coupling[2 * j + 1].emplace_back(2 * i, -0.5);
      coupling[2 * i].emplace_back(2 * j + 1, -0.5);
      coupling[2 * i + 1].emplace_back(2 * j, 0.5);
      coupling[2 * j].emplace_back(2 * i + 1, 0.5);
    }
    rhs = Eigen::VectorXd::Zero(n_free);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(2 * static_cast<std::size_t>(dirichlet.nonZeros()) + 4 * area_edges.size());
    for (int w = 0; w < dirichlet.outerSize(); ++w)
      for (int c = 0; c < 2; ++c) {
        const int col = 2 * w + c, fc = free_index[col];
        auto put = [&](int row, double value) {
          const int fr = free_index[row];
          if (fr < 0) return;
          if (fc >= 0)
            entries.emplace_back(fr, fc, value);
          else
            rhs[fr] -= value * u[col];
        };
        for (Sparse_matrix::InnerIterator it(dirichlet, w); it; ++it)
          put(2 * static_cast<int>(it.row()) + c, it.value());
        for (const std::pair<int, double>& e : coupling[col])
          put(e.first, e.second);
      }
    Sparse_matrix K(n_free, n_free);
    K.setFromTriplets(entries.begin(), entries.end());
    return K;
  }
};

/// The conformal map with the vertices `pins` fixed at their `uv` values
/// (the others are ignored): the minimizer u_0 of E_C, one SPD solve with
/// K = (diag(L, L) - M_A) restricted to the free dofs (`Conformal_system`).
/// With `max_refinements` > 0 the result is then moved towards the
/// free-boundary minimizer of E_C / A (see the file comment) on the same
/// factorization, by Rayleigh-Ritz on the Krylov space of u_0 and
/// T = K^-1 (M_A ·)_free (zero on the pins). That minimizer, scaled to keep
/// the pins, is u_0 + w with K w = lambda (M_A (u_0 + w))_free, so it is the
/// series sum_k lambda^k T^k u_0. The fixed-point iteration used before
/// (K w_{k+1} = -K_FP u_P + rho_k (M_A u_k)_F, rho_k the ratio of u_k) sums
/// it term by term, contracting by lambda_1 / nu_1 per step (nu_1 the
/// smallest positive eigenvalue with both pins at the origin), which tends
/// to 1 under refinement: 13 solves at 20k faces, 29 at 1.28M. Its iterates
/// lie in the same Krylov spaces, so the Rayleigh-Ritz minimum after k steps
/// is never above its k-th iterate; measured, 8-9 solves from 20k to 1.28M
/// faces (benchmark/README.md, bench_scale). Each step is one solve, two
/// sparse products and two small dense eigenproblems (the minimum of
/// uᵀKu / uᵀM_A u over the span: the largest eigenvalue of the projected
/// pencil, on the directions where the projected K is not negligible), with
/// the basis orthonormalized twice by classical Gram-Schmidt (the basis is
/// at most `max_refinements` + 1 vectors; Eigen has no incremental
/// orthonormalization). The iterate with the lowest ratio is kept; the
/// iteration stops when the ratio decreases by less than `tolerance`
/// (relative) or stops decreasing, or when `callbacks`' `iteration_callback`
/// (if any), called after each refinement with the ratio, asks to stop
/// (`r.stopped`). Returns the number of solves, 0 on failure (`r` says why).
inline int pinned_conformal_solve(const std::vector<Face_data>& faces,
                                  const std::array<std::size_t, 2>& pins, Linear_solver kind,
                                  int max_refinements, double tolerance, UV_map& uv,
                                  Optimizer_result& r,
                                  const Optimizer_options* callbacks = nullptr) {
  const Conformal_energy energy;
  const std::size_t n = uv.size(), n2 = 2 * n;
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
  const Conformal_system system(faces, n);
  Eigen::VectorXd u0(n2);
  for (std::size_t v = 0; v < n; ++v)
    u0.segment<2>(2 * v) = uv[v];
  Eigen::VectorXd rhs0;
  const Sparse_matrix K = system.free_block(free_index, nf, u0, rhs0);
  for (int i = 0; i < nf; ++i)
    if (!(K.coeff(i, i) > 0)) {
      fail(r, Optimizer_status::UNCONSTRAINED_VERTEX, "vertex " + std::to_string(free_dof[i] / 2));
      return 0;
    }
  Sparse_spd_solver solver(kind);
  if (!solver.compute(K)) {
    fail(r, Optimizer_status::SOLVER_FAILED,
         std::string(linear_solver_name(solver.kind())) +
             " factorization failed (matrix not positive definite)");
    return 0;
  }
  auto to_uv = [&](const Eigen::VectorXd& u) {
    for (std::size_t v = 0; v < n; ++v)
      uv[v] = u.segment<2>(2 * v);
  };
  // the solve of K with right-hand side b, into the free dofs of a full vector
  Eigen::MatrixXd X;
  auto solve_into = [&](const Eigen::VectorXd& b, Eigen::VectorXd& u) {
    if (!solver.solve(b, X) || !X.allFinite()) return false;
    for (int i = 0; i < nf; ++i)
      u[static_cast<Eigen::Index>(free_dof[i])] = X(i, 0);
    return true;
  };
  if (!solve_into(rhs0, u0)) {
    fail(r, Optimizer_status::SOLVER_FAILED, "non-finite solution");
    return 0;
  }
  to_uv(u0);
  int solves = 1;
  if (max_refinements <= 0) return solves;
  double best_ratio = conformal_ratio(energy, faces, uv);
  if (!(best_ratio > 0) || !std::isfinite(best_ratio)) return solves; // exact, or no area
  UV_map best = uv;
  // the basis Q, orthonormal, with the projected matrices QᵀHQ and QᵀM_AQ
  // (H the full Hessian diag(L, L) - M_A)
  const int max_basis = max_refinements + 1;
  std::vector<Eigen::VectorXd> Q;
  Eigen::MatrixXd Hq = Eigen::MatrixXd::Zero(max_basis, max_basis), Mq = Hq;
  auto append = [&](Eigen::VectorXd q) {
    for (int pass = 0; pass < 2; ++pass)
      for (const Eigen::VectorXd& p : Q)
        q -= p.dot(q) * p;
    const double norm = q.norm();
    if (!(norm > 0) || !std::isfinite(norm)) return false;
    q /= norm;
    const Eigen::VectorXd hq = system.hessian_times(q), mq = system.area_times(q);
    const int k = static_cast<int>(Q.size());
    for (int i = 0; i < k; ++i) {
      Hq(i, k) = Hq(k, i) = Q[i].dot(hq);
      Mq(i, k) = Mq(k, i) = Q[i].dot(mq);
    }
    Hq(k, k) = q.dot(hq);
    Mq(k, k) = q.dot(mq);
    Q.push_back(std::move(q));
    return true;
  };
  append(u0);
  Eigen::VectorXd next = Eigen::VectorXd::Zero(n2), b(nf);
  while (static_cast<int>(Q.size()) < max_basis) {
    const Eigen::VectorXd m = system.area_times(Q.back());
    for (int i = 0; i < nf; ++i)
      b[i] = m[static_cast<Eigen::Index>(free_dof[i])];
    if (!solve_into(b, next)) break;
    ++solves;
    if (!append(next)) break;
    // Rayleigh-Ritz: the largest sigma of Mq c = sigma Hq c (Hq positive
    // definite on the span: E_C > 0 but on translations, which the pins
    // exclude), on the directions where Hq is not negligible
    const int k = static_cast<int>(Q.size());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eh(Hq.topLeftCorner(k, k));
    if (eh.info() != Eigen::Success) break;
    const double top = eh.eigenvalues().maxCoeff();
    std::vector<int> kept;
    for (int i = 0; i < k; ++i)
      if (eh.eigenvalues()[i] > 1e-13 * top) kept.push_back(i);
    Eigen::MatrixXd W(k, kept.size());
    for (std::size_t i = 0; i < kept.size(); ++i)
      W.col(i) = eh.eigenvectors().col(kept[i]) / std::sqrt(eh.eigenvalues()[kept[i]]);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> em(W.transpose() * Mq.topLeftCorner(k, k) * W);
    if (em.info() != Eigen::Success) break;
    Eigen::Index top_index;
    if (!(em.eigenvalues().maxCoeff(&top_index) > 0)) break;
    const Eigen::VectorXd c = W * em.eigenvectors().col(top_index);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n2);
    for (int i = 0; i < k; ++i)
      u += c[i] * Q[i];
    to_uv(u);
    const double ratio = conformal_ratio(energy, faces, uv);
    if (!(ratio < best_ratio)) break;
    const bool small_step = best_ratio - ratio <= tolerance * ratio;
    best_ratio = ratio;
    best = uv;
    if (small_step) break;
    if (callbacks && !continue_after_iteration(*callbacks, solves, ratio, r)) break;
  }
  uv.swap(best);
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
