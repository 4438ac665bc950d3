// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Projected Newton descent with an inversion-free line search, for the
// symmetric Dirichlet energy (paper Eq. 5) and any other DistortionEnergy
// with a PSD-projected Hessian: per-triangle projected Hessians from the
// energy traits, assembled into a sparse matrix whose pattern is analysed
// once, a tiny diagonal regularization for the rigid null space, then a line
// search that starts below the smallest step at which a UV triangle would
// degenerate (the smallest positive root of det(U + t dU) over all
// triangles) and backtracks until the Armijo condition holds and every
// triangle is positively oriented by the exact predicate. The energy is
// therefore monotone and every iterate injective. Start: the given UV map
// (warm start, e.g. after a flip pass), or Tutte's embedding.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_NEWTON_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_NEWTON_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_workspace.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Tutte_embedding.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

namespace internal {

inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Smallest t > 0 at which the triangle (a, b, c) moved by (da, db, dc)
/// degenerates: the smallest positive root of det(t) = A t² + B t + C, the
/// doubled signed area of the moved triangle (+inf if none).
inline double triangle_step_to_degeneracy(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                          const Eigen::Vector2d& c, const Eigen::Vector2d& da,
                                          const Eigen::Vector2d& db, const Eigen::Vector2d& dc) {
  const Eigen::Vector2d e1 = b - a, e2 = c - a, d1 = db - da, d2 = dc - da;
  const double A = cross2(d1, d2), B = cross2(e1, d2) + cross2(d1, e2), C = cross2(e1, e2);
  const double inf = std::numeric_limits<double>::infinity();
  if (A == 0) return B < 0 ? -C / B : inf;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return inf;
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  double t = inf;
  const double r1 = q / A, r2 = q != 0 ? C / q : inf;
  if (r1 > 0) t = std::min(t, r1);
  if (r2 > 0) t = std::min(t, r2);
  return t;
}

/// Smallest t > 0 with det(U + t dU) = 0 over all triangles, +inf if none
/// (U = [u_j - u_i, u_k - u_i], dU the same for the packed direction `d`).
/// (In parallel: a minimum does not depend on the order.)
inline double max_step_to_degeneracy(const std::vector<Face_data>& faces, const UV_map& uv,
                                     const Eigen::VectorXd& d) {
  return deterministic_reduce(
      faces.size(), std::numeric_limits<double>::infinity(),
      [&](std::size_t i) {
        const Face_data& f = faces[i];
        return triangle_step_to_degeneracy(uv[f.v[0]], uv[f.v[1]], uv[f.v[2]],
                                           d.segment<2>(2 * f.v[0]), d.segment<2>(2 * f.v[1]),
                                           d.segment<2>(2 * f.v[2]));
      },
      [](double t_min, double t) { return t < t_min ? t : t_min; });
}

/// Every UV triangle is positively oriented (exact predicate; in parallel).
inline bool all_positively_oriented(const std::vector<Face_data>& faces, const UV_map& uv) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_2 P;
  const K::Orientation_2 orientation = K().orientation_2_object();
  return !parallel_any_of(faces.size(), [&](std::size_t i) {
    const Face_data& f = faces[i];
    const Eigen::Vector2d &a = uv[f.v[0]], &b = uv[f.v[1]], &c = uv[f.v[2]];
    return orientation(P(a.x(), a.y()), P(b.x(), b.y()), P(c.x(), c.y())) != CGAL::POSITIVE;
  });
}

/// The start of an iterative free-boundary optimizer without an initial
/// map: Tutte's embedding, scaled to the surface area if asked.
template <class GT>
bool tutte_start(const Intrinsic_triangulation<GT>& tr, const std::vector<Face_data>& faces,
                 const Optimizer_options& opt, UV_map& uv, Optimizer_result& r) {
  const Optimizer_result t = tutte_embedding(tr, uv, opt);
  if (!t.ok()) return fail(r, t.status, "Tutte start: " + t.message);
  if (opt.normalize_start_area) {
    double A = 0;
    for (const Face_data& f : faces)
      A += triangle_uv_area(f.rest, uv[f.v[0]], uv[f.v[1]], uv[f.v[2]]);
    const double S = surface_area(faces);
    if (A > 0 && S > 0) scale_uv(uv, opt.circle_center, std::sqrt(S / A));
  }
  return true;
}

/// One call of `minimize_projected_newton()`, in named steps: the start
/// (checks, Tutte or the given map), the system (pattern and analysis, kept
/// in the workspace), then iterations of direction (assembly, regularized
/// factorization, solve), stopping tests, line search and extrapolation.
template <class DistortionEnergy, class GT>
class Projected_newton {
 public:
  Projected_newton(const DistortionEnergy& energy, const Intrinsic_triangulation<GT>& tr,
                   UV_map& uv, const Optimizer_options& options)
      : m_energy(energy), m_tr(tr), m_uv(uv), m_options(options),
        m_ws(options.workspace ? *options.workspace : m_local_workspace),
        m_log(log_stream(options)) {}

  Optimizer_result run() {
    if (!start() || !prepare_system()) {
      m_r.seconds = m_timer.seconds();
      return m_r;
    }
    iterate();
    finish();
    return m_r;
  }

 private:
  // The checked start map and its energy; false (with `m_r` saying why) on failure.
  bool start() {
    if (!check_triangulation(m_tr, m_options, m_r)) return false;
    m_faces = face_data(m_tr);
    m_warm = !m_uv.empty();
    if (m_warm ? !check_uv(m_tr, m_uv, m_r) : !tutte_start(m_tr, m_faces, m_options, m_uv, m_r))
      return false;
    if (!check_positive_orientation(m_tr, m_uv, m_r, Optimizer_status::INITIAL_UV_INVERTED))
      return false;
    m_E = raw_energy(m_energy, m_faces, m_uv);
    if (!std::isfinite(m_E)) {
      fail(m_r, Optimizer_status::NON_FINITE_ENERGY, "at the start");
      return false;
    }
    return true;
  }

  // The Hessian's pattern and symbolic analysis (reused from the workspace
  // when the faces are those of its last call) and the iteration buffers.
  bool prepare_system() {
    m_tiny = 1e-12 * surface_area(m_faces);
    m_n = m_uv.size();
    m_n2 = static_cast<int>(2 * m_n);
    std::vector<int> free_index(m_n2);
    std::iota(free_index.begin(), free_index.end(), 0);
    if (!m_ws.newton.prepare(m_faces, free_index, m_n2, m_options.linear_solver, true,
                             m_ws.mutable_statistics())) {
      fail(m_r, Optimizer_status::SOLVER_FAILED, "symbolic analysis of the Hessian failed");
      return false;
    }
    m_g.resize(m_n2, 1);
    m_trial.resize(m_n);
    m_extra.resize(m_n);
    m_r.energy_history.push_back(m_E);
    if (m_options.verbose)
      m_log << "newton (" << DistortionEnergy::name() << ", " << linear_solver_name(solver().kind())
            << "): start energy " << m_E << (m_warm ? " (given UVs)" : " (Tutte)") << "\n";
    return true;
  }

  Face_matrix_assembler<2>& hessian() { return m_ws.newton.matrix(); }
  Sparse_spd_solver& solver() { return m_ws.newton.solver(); }

  // H (PSD-projected per triangle or not) and g at the current UVs: the
  // per-face terms in parallel, each sum in face order (bit-identical for
  // every thread count; see Face_matrix_assembler::assemble()).
  void assemble(bool project) {
    Face_matrix_assembler<2>& H = hessian();
    m_face_gradient.resize(m_faces.size());
    H.assemble(m_faces.size(), [&](std::size_t fi, Eigen::Matrix<double, 6, 6>& K) {
      const Face_data& f = m_faces[fi];
      if (f.rest.is_degenerate()) return false;
      const Eigen::Vector2d &a = m_uv[f.v[0]], &b = m_uv[f.v[1]], &c = m_uv[f.v[2]];
      K = triangle_energy_hessian(m_energy, f.rest, a, b, c, project);
      m_face_gradient[fi] = triangle_energy_gradient(m_energy, f.rest, a, b, c);
      return true;
    });
    const std::vector<int>&start = H.corner_start(), &corners = H.corners();
    parallel_for_each_index(m_n, [&](std::size_t v) {
      Eigen::Vector2d g(0, 0);
      for (int cc = start[v]; cc < start[v + 1]; ++cc) {
        const std::size_t fi = static_cast<std::size_t>(corners[cc] / 3);
        if (!m_faces[fi].rest.is_degenerate())
          g += m_face_gradient[fi].segment<2>(2 * (corners[cc] % 3));
      }
      m_g.block<2, 1>(2 * v, 0) = g;
    });
  }

  // Factorizes H + mu diag(H), with a floor for rows whose diagonal
  // vanishes (mu raised 100-fold up to `max_retries` times while the
  // factorization fails), and solves for d = -(H + mu diag(H))⁻¹ g.
  // (`regularize()` has set the diagonal for mu = `newton_regularization`.)
  bool factorize_and_solve(int max_retries) {
    Face_matrix_assembler<2>& H = hessian();
    bool factored = solver().factorize(H.matrix());
    for (int retry = 0; retry < max_retries && !factored; ++retry) {
      m_mu = std::max(100 * m_mu, 1e-12);
      H.set_regularized_diagonal(m_diag, m_mu, m_diag_floor);
      factored = solver().factorize(H.matrix());
    }
    return factored && solver().solve(-m_g, m_d);
  }

  // Keeps the assembled diagonal in `m_diag` and sets H + mu diag(H) (with
  // the floor) for mu = `newton_regularization`.
  void regularize() {
    Face_matrix_assembler<2>& H = hessian();
    H.get_diagonal(m_diag);
    m_diag_floor = 1e-6 * std::max(std::abs(H.trace()) / m_n2, std::numeric_limits<double>::min());
    m_mu = m_options.newton_regularization;
    H.set_regularized_diagonal(m_diag, m_mu, m_diag_floor);
  }

  // Conjugate gradients on (H + mu diag(H)) d = -g, preconditioned by the
  // solver's factorization of an earlier Hessian of the same pattern: true
  // when the relative residual reaches `reuse_tolerance` within
  // `max_reuse_steps` (then `m_d` is the iterate, a descent direction since
  // CG from 0 decreases the quadratic model). Written by hand because
  // Eigen's ConjugateGradient wants a preconditioner type that owns its
  // factorization, and this one belongs to the workspace.
  bool solve_with_kept_factor() {
    const Sparse_matrix& A = hessian().matrix();
    const double g_norm = m_g.norm();
    if (!(g_norm > 0)) return false;
    Eigen::MatrixXd r = -m_g, z, p, Ap;
    m_d.setZero(m_n2, 1);
    if (!solver().solve(r, z)) return false;
    p = z;
    double rz = r.col(0).dot(z.col(0));
    for (int k = 0; k < max_reuse_steps; ++k) {
      Ap.noalias() = A * p;
      const double pAp = p.col(0).dot(Ap.col(0));
      if (!(pAp > 0)) return false;
      const double alpha = rz / pAp;
      m_d += alpha * p;
      r -= alpha * Ap;
      ++m_reuse_steps;
      if (r.norm() <= reuse_tolerance * g_norm) return m_d.allFinite();
      if (!solver().solve(r, z)) return false;
      const double rz_next = r.col(0).dot(z.col(0));
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
    return false;
  }

  // The Newton direction `m_d` (and the gradient `m_g`); false if the
  // factorization or the solve fails. With a factorization kept from an
  // earlier iteration (projected Hessian only), conjugate gradients
  // preconditioned by it first (`newton_reuse_factorization`).
  bool direction(bool project, int max_retries) {
    const double t0 = m_timer.seconds();
    assemble(project);
    const double t1 = m_timer.seconds();
    m_t_assemble += t1 - t0;
    regularize();
    // (a factor older than the last iteration's rarely passes: refactorize)
    bool ok = project && m_options.newton_reuse_factorization && solver().is_factorized() &&
              m_factor_age < max_factor_age && solve_with_kept_factor();
    if (ok) {
      ++m_reused;
      ++m_factor_age;
    } else {
      ok = factorize_and_solve(max_retries);
      m_factor_age = 0;
    }
    m_t_factor += m_timer.seconds() - t1;
    return ok;
  }

  // out = uv + t d
  void move_along_direction(double t, UV_map& out) const {
    parallel_for_each_index(
        m_n, [&](std::size_t v) { out[v] = m_uv[v] + t * m_d.block<2, 1>(2 * v, 0); });
  }

  // Backtracking from `t` (halved up to 64 times) until the Armijo condition
  // holds with a finite energy and every triangle is positively oriented:
  // then `m_trial` holds the UVs at `t`, `E_trial` their energy.
  bool line_search(double gd, double& t, double& E_trial) {
    for (int ls = 0; ls < 64 && t > 0; ++ls, t *= 0.5) {
      move_along_direction(t, m_trial);
      if (!all_positively_oriented(m_faces, m_trial)) continue;
      E_trial = raw_energy(m_energy, m_faces, m_trial);
      if (std::isfinite(E_trial) && E_trial <= m_E + m_options.armijo_constant * t * gd)
        return true;
    }
    return false;
  }

  // A full step that was limited neither by the Armijo test nor by t_flip
  // is doubled while the energy keeps decreasing (at most 8x, below
  // max_step_fraction · t_flip). From a strongly compressed start (Tutte)
  // the Newton model of a barrier underestimates the step.
  void extrapolate(double t_flip, double& t, double& E_trial) {
    for (double t2x = 2.0; t2x <= 8.0 && t2x <= m_options.max_step_fraction * t_flip; t2x *= 2) {
      move_along_direction(t2x, m_extra);
      if (!all_positively_oriented(m_faces, m_extra)) break;
      const double E2 = raw_energy(m_energy, m_faces, m_extra);
      if (!(E2 < E_trial)) break;
      E_trial = E2;
      t = t2x;
      m_trial.swap(m_extra);
    }
  }

  // Iterations until a stopping test, a failure or `max_iterations`.
  void iterate() {
    // a warm start in the same workspace continues where the last call was
    bool try_exact = m_warm && m_ws.newton_near_convergence;
    bool stopped = false;
    for (int it = 0; it < m_options.max_iterations && !stopped; ++it)
      stopped = !iteration(it, try_exact);
    m_ws.newton_near_convergence = try_exact;
    if (m_r.ok() && !stopped) m_r.hit_iteration_cap = true;
  }

  // One iteration; false when the optimizer stops there (converged, paused,
  // no step passing the line search, or a solver failure).
  bool iteration(int it, bool& try_exact) {
    // Near convergence the unprojected Hessian (positive definite at a strict
    // minimum) restores quadratic convergence where clamped eigenvalues of
    // the per-triangle projections would make it linear; it is used only
    // when it is positive definite and gives a descent direction.
    const bool exact = try_exact && direction(false, 0) && m_g.col(0).dot(m_d.col(0)) < 0;
    if (!exact && !direction(true, 5)) {
      fail(m_r, Optimizer_status::SOLVER_FAILED,
           std::string(linear_solver_name(solver().kind())) + " at iteration " +
               std::to_string(it));
      return false;
    }
    if (m_options.gradient_tolerance > 0 &&
        m_g.lpNorm<Eigen::Infinity>() <= m_options.gradient_tolerance) {
      m_r.converged = true;
      return false;
    }
    const double t2 = m_timer.seconds();
    const double gd = m_g.col(0).dot(m_d.col(0));
    const double scale = std::max(std::abs(m_E), m_tiny);
    if (!(gd < 0) || -0.5 * gd <= m_options.relative_energy_tolerance * scale) {
      m_r.converged = true; // no predicted decrease left
      return false;
    }
    const double t_flip = max_step_to_degeneracy(m_faces, m_uv, m_d.col(0));
    double t = std::min(1.0, m_options.max_step_fraction * t_flip);
    double E_trial = m_E;
    const bool accepted = line_search(gd, t, E_trial);
    if (accepted && t == 1.0 && m_options.newton_extrapolation) extrapolate(t_flip, t, E_trial);
    m_t_search += m_timer.seconds() - t2;
    if (!accepted) {
      m_r.message = "line search found no decrease at iteration " + std::to_string(it) +
                    " (predicted decrease " + std::to_string(-0.5 * gd) + ")";
      return false;
    }
    try_exact =
        m_options.newton_exact_hessian_near_convergence && t >= 1.0 && -0.5 * gd <= 1e-3 * scale;
    return take_step(t, t_flip, gd, exact, E_trial);
  }

  // Moves to the accepted trial UVs; false when the decrease stops the
  // optimizer (converged, or paused at `pause_relative_decrease`).
  bool take_step(double t, double t_flip, double gd, bool exact, double E_trial) {
    m_uv.swap(m_trial);
    const double decrease = m_E - E_trial;
    m_E = E_trial;
    m_r.energy_history.push_back(m_E);
    ++m_r.iterations;
    if (m_options.verbose)
      m_log << "  iteration " << m_r.iterations << ": energy " << m_E << ", step " << t
            << " (t_flip " << t_flip << "), decrement " << -gd << (exact ? ", exact Hessian" : "")
            << ", mu " << m_mu << ", " << m_timer.seconds() << " s (assembly " << m_t_assemble
            << ", factorization " << m_t_factor << ", line search " << m_t_search << "; "
            << m_reused << " directions by " << m_reuse_steps << " CG steps on a kept factor)\n";
    if (decrease <= m_options.relative_energy_tolerance * std::max(std::abs(m_E), m_tiny)) {
      m_r.converged = true;
      return false;
    }
    if (decrease <= m_options.pause_relative_decrease * std::max(std::abs(m_E), m_tiny))
      return false; // paused
    return continue_after_iteration(m_options, m_r.iterations, m_E, m_r);
  }

  void finish() {
    if (m_r.ok()) finish_result(m_energy, m_tr, m_faces, m_uv, m_timer, m_r);
    m_r.seconds = m_timer.seconds();
    if (m_options.verbose)
      m_log << "newton: " << (m_r.ok() ? "ok" : m_r.message) << ", " << m_r.iterations
            << " iterations, " << (m_r.converged ? "converged" : "not converged")
            << (m_r.hit_iteration_cap ? " (cap)" : "") << ", energy " << m_r.energy << ", "
            << m_r.seconds << " s\n";
  }

  const DistortionEnergy& m_energy;
  const Intrinsic_triangulation<GT>& m_tr;
  UV_map& m_uv;
  const Optimizer_options& m_options;
  Optimizer_workspace m_local_workspace; // (before m_ws, which may refer to it)
  Optimizer_workspace& m_ws;
  std::ostream& m_log;
  Wall_timer m_timer;
  Optimizer_result m_r;
  std::vector<Face_data> m_faces;
  bool m_warm = false;
  double m_E = 0;    // energy of the current UVs
  double m_tiny = 0; // energy scale below which decreases are relative to it
  std::size_t m_n = 0;
  int m_n2 = 0;
  Eigen::MatrixXd m_g, m_d;   // gradient, direction
  std::vector<double> m_diag; // the assembled diagonal of H
  double m_diag_floor = 0;
  std::vector<Eigen::Matrix<double, 6, 1>> m_face_gradient; // assemble()'s per-face gradients
  UV_map m_trial, m_extra; // line search and extrapolation iterates
  double m_mu = 0;         // regularization of the last factorization
  double m_t_assemble = 0, m_t_factor = 0, m_t_search = 0; // seconds, for the verbose log
  int m_reused = 0, m_reuse_steps = 0; // directions on a kept factor, their CG steps (log)
  int m_factor_age = 0;                // directions solved on the kept factor since it was computed
  // CG on a kept factor: accepted relative residual, steps before
  // refactorizing, directions per factorization (measurements:
  // benchmark/README.md, section "Newton: Hessian reuse")
  static constexpr double reuse_tolerance = 1e-2;
  static constexpr int max_reuse_steps = 8;
  static constexpr int max_factor_age = 1;
};
} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes `energy` over the UVs of `tr` with a free boundary by
/// projected Newton descent:
/// - start: `uv` if it is not empty (warm start; it must have one finite
///   entry per vertex and only positively oriented triangles, else
///   BAD_INITIAL_UV / INITIAL_UV_INVERTED naming the face), otherwise
///   Tutte's embedding (`tutte_embedding()`, scaled to the surface area
///   with `options.normalize_start_area`);
/// - direction: d = -(H + μI)⁻¹ g with H the sum of the per-triangle
///   PSD-projected Hessians of the traits, and μI replaced by
///   `options.newton_regularization` · max(H_ii, 1e-6 · trace(H)/dim) on the
///   diagonal (the translations, and rotations where twist modes are clamped,
///   are in the null space of H; a scale-free Levenberg–Marquardt-like term);
///   the sparsity pattern is analysed once per call (or kept in
///   `options.workspace`, see `Optimizer_workspace`); once a full (or
///   extrapolated) step
///   predicts a relative decrease below 1e-3, the next iteration first tries
///   the unprojected Hessian (`options.newton_exact_hessian_near_convergence`),
///   which is kept if it is positive definite and gives a descent direction;
/// - step: t = min(1, `options.max_step_fraction` · t_flip), t_flip the
///   smallest positive step at which some UV triangle (zero-area intrinsic
///   triangles included) degenerates, halved until the Armijo condition
///   holds with a finite energy and every triangle is positively oriented
///   (exact test); a full step accepted at once is then doubled up to three
///   times while the energy keeps decreasing (`options.newton_extrapolation`).
///   Iterates are therefore injective and the energy monotone.
/// - stop: half the Newton decrement -g·d/2 (the predicted decrease) or the
///   decrease of an iteration at most `options.relative_energy_tolerance`
///   · |E|, or the largest gradient entry at most `options.gradient_tolerance`
///   (`converged`); `options.max_iterations` (`hit_iteration_cap`); a
///   decrease at most `options.pause_relative_decrease` · |E| (neither); or
///   no step passing the line search (`converged` false, message says so).
///
/// Zero-area intrinsic triangles contribute no energy, gradient or Hessian;
/// they are only kept positively oriented by the line search.
template <class DistortionEnergy, class GT>
Optimizer_result minimize_projected_newton(const DistortionEnergy& energy,
                                           const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                           const Optimizer_options& options = Optimizer_options()) {
  const internal::Thread_scope threads(options.threads, options.blas_threads);
  return internal::Projected_newton<DistortionEnergy, GT>(energy, tr, uv, options).run();
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// `minimize_projected_newton()` for the symmetric Dirichlet energy.
template <class GT>
Optimizer_result
minimize_symmetric_dirichlet(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                             const Optimizer_options& options = Optimizer_options()) {
  return minimize_projected_newton(Symmetric_Dirichlet_energy(), tr, uv, options);
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_NEWTON_OPTIMIZER_H
