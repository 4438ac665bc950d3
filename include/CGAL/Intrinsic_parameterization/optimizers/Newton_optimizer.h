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
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

namespace internal {

inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Smallest t > 0 with det(U + t dU) = 0 over all triangles, +inf if none
/// (U = [u_j - u_i, u_k - u_i], dU the same for the direction `d`).
inline double max_step_to_degeneracy(const std::vector<Face_data>& faces, const UV_map& uv,
                                     const Eigen::VectorXd& d) {
  double t_min = std::numeric_limits<double>::infinity();
  for (const Face_data& f : faces) {
    const Eigen::Vector2d a = uv[f.v[1]] - uv[f.v[0]], b = uv[f.v[2]] - uv[f.v[0]];
    const Eigen::Vector2d da = d.segment<2>(2 * f.v[1]) - d.segment<2>(2 * f.v[0]);
    const Eigen::Vector2d db = d.segment<2>(2 * f.v[2]) - d.segment<2>(2 * f.v[0]);
    // det(t) = A t² + B t + C
    const double A = cross2(da, db), B = cross2(a, db) + cross2(da, b), C = cross2(a, b);
    double t = std::numeric_limits<double>::infinity();
    if (A == 0) {
      if (B < 0) t = -C / B;
    } else {
      const double disc = B * B - 4 * A * C;
      if (disc >= 0) {
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        const double r1 = q / A, r2 = q != 0 ? C / q : std::numeric_limits<double>::infinity();
        if (r1 > 0) t = std::min(t, r1);
        if (r2 > 0) t = std::min(t, r2);
      }
    }
    if (t < t_min) t_min = t;
  }
  return t_min;
}

/// Every UV triangle is positively oriented (exact predicate).
inline bool all_positively_oriented(const std::vector<Face_data>& faces, const UV_map& uv) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_2 P;
  const K::Orientation_2 orientation = K().orientation_2_object();
  for (const Face_data& f : faces) {
    const Eigen::Vector2d &a = uv[f.v[0]], &b = uv[f.v[1]], &c = uv[f.v[2]];
    if (orientation(P(a.x(), a.y()), P(b.x(), b.y()), P(c.x(), c.y())) != CGAL::POSITIVE)
      return false;
  }
  return true;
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
  internal::Wall_timer timer;
  Optimizer_result r;
  if (!internal::check_triangulation(tr, options, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  const bool warm = !uv.empty();
  if (warm ? !internal::check_uv(tr, uv, r) : !internal::tutte_start(tr, faces, options, uv, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  if (!internal::check_positive_orientation(tr, uv, r, Optimizer_status::INITIAL_UV_INVERTED)) {
    r.seconds = timer.seconds();
    return r;
  }
  double E = internal::raw_energy(energy, faces, uv);
  if (!std::isfinite(E)) {
    internal::fail(r, Optimizer_status::NON_FINITE_ENERGY, "at the start");
    r.seconds = timer.seconds();
    return r;
  }
  std::ostream& log = internal::log_stream(options);
  const double tiny = 1e-12 * internal::surface_area(faces);
  const std::size_t n = uv.size();
  const int n2 = static_cast<int>(2 * n);
  std::vector<int> free_index(n2);
  std::iota(free_index.begin(), free_index.end(), 0);
  Optimizer_workspace local_workspace;
  Optimizer_workspace& ws = options.workspace ? *options.workspace : local_workspace;
  if (!ws.newton.prepare(faces, free_index, n2, options.linear_solver, true,
                         ws.mutable_statistics())) {
    internal::fail(r, Optimizer_status::SOLVER_FAILED, "symbolic analysis of the Hessian failed");
    r.seconds = timer.seconds();
    return r;
  }
  internal::Face_matrix_assembler<2>& H = ws.newton.matrix();
  Sparse_spd_solver& solver = ws.newton.solver();
  Eigen::MatrixXd g(n2, 1), d;
  std::vector<double> diag;
  UV_map trial(n), extra(n);
  r.energy_history.push_back(E);
  if (options.verbose)
    log << "newton (" << DistortionEnergy::name() << ", " << linear_solver_name(solver.kind())
        << "): start energy " << E << (warm ? " (given UVs)" : " (Tutte)") << "\n";
  bool stopped = false;
  double t_assemble = 0, t_factor = 0, t_search = 0; // seconds, for the verbose log
  // Assembles H (projected or not) and g, regularizes and factorizes H,
  // solves for d. Returns false if the factorization or the solve fails.
  double mu = options.newton_regularization;
  auto newton_direction = [&](bool project, int max_retries) {
    const double t0 = timer.seconds();
    H.set_zero();
    g.setZero();
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const internal::Face_data& f = faces[fi];
      if (f.rest.is_degenerate()) continue;
      const Eigen::Vector2d &a = uv[f.v[0]], &b = uv[f.v[1]], &c = uv[f.v[2]];
      H.add(fi, triangle_energy_hessian(energy, f.rest, a, b, c, project));
      const Eigen::Matrix<double, 6, 1> gf = triangle_energy_gradient(energy, f.rest, a, b, c);
      for (int k = 0; k < 3; ++k)
        g.block<2, 1>(2 * f.v[k], 0) += gf.segment<2>(2 * k);
    }
    const double t1 = timer.seconds();
    t_assemble += t1 - t0;
    // H + mu diag(H), with a floor for rows whose diagonal vanishes
    H.get_diagonal(diag);
    const double diag_floor =
        1e-6 * std::max(std::abs(H.trace()) / n2, std::numeric_limits<double>::min());
    mu = options.newton_regularization;
    H.set_regularized_diagonal(diag, mu, diag_floor);
    bool factored = solver.factorize(H.matrix());
    for (int retry = 0; retry < max_retries && !factored; ++retry) {
      mu = std::max(100 * mu, 1e-12);
      H.set_regularized_diagonal(diag, mu, diag_floor);
      factored = solver.factorize(H.matrix());
    }
    const bool ok = factored && solver.solve(-g, d);
    t_factor += timer.seconds() - t1;
    return ok;
  };
  // a warm start in the same workspace continues where the last call was
  bool try_exact = warm && ws.newton_near_convergence;
  for (int it = 0; it < options.max_iterations && !stopped; ++it) {
    // Near convergence the unprojected Hessian (positive definite at a strict
    // minimum) restores quadratic convergence where clamped eigenvalues of
    // the per-triangle projections would make it linear; it is used only
    // when it is positive definite and gives a descent direction.
    bool exact = try_exact && newton_direction(false, 0) && g.col(0).dot(d.col(0)) < 0;
    if (!exact && !newton_direction(true, 5)) {
      internal::fail(r, Optimizer_status::SOLVER_FAILED,
                     std::string(linear_solver_name(solver.kind())) + " at iteration " +
                         std::to_string(it));
      break;
    }
    if (options.gradient_tolerance > 0 &&
        g.lpNorm<Eigen::Infinity>() <= options.gradient_tolerance) {
      r.converged = stopped = true;
      break;
    }
    const double t2 = timer.seconds();
    const double gd = g.col(0).dot(d.col(0));
    const double scale = std::max(std::abs(E), tiny);
    if (!(gd < 0) || -0.5 * gd <= options.relative_energy_tolerance * scale) {
      r.converged = stopped = true; // no predicted decrease left
      break;
    }
    const double t_flip = internal::max_step_to_degeneracy(faces, uv, d.col(0));
    double t = std::min(1.0, options.max_step_fraction * t_flip);
    bool accepted = false;
    double E_trial = E;
    for (int ls = 0; ls < 64 && t > 0; ++ls, t *= 0.5) {
      for (std::size_t v = 0; v < n; ++v)
        trial[v] = uv[v] + t * d.block<2, 1>(2 * v, 0);
      if (!internal::all_positively_oriented(faces, trial)) continue;
      E_trial = internal::raw_energy(energy, faces, trial);
      if (std::isfinite(E_trial) && E_trial <= E + options.armijo_constant * t * gd) {
        accepted = true;
        break;
      }
    }
    // Extrapolation: a full step that was limited neither by the Armijo test
    // nor by t_flip is doubled while the energy keeps decreasing (at most
    // 8x, below max_step_fraction · t_flip). From a strongly compressed start
    // (Tutte) the Newton model of a barrier underestimates the step.
    if (accepted && t == 1.0 && options.newton_extrapolation) {
      for (double t2x = 2.0; t2x <= 8.0 && t2x <= options.max_step_fraction * t_flip; t2x *= 2) {
        for (std::size_t v = 0; v < n; ++v)
          extra[v] = uv[v] + t2x * d.block<2, 1>(2 * v, 0);
        if (!internal::all_positively_oriented(faces, extra)) break;
        const double E2 = internal::raw_energy(energy, faces, extra);
        if (!(E2 < E_trial)) break;
        E_trial = E2;
        t = t2x;
        trial.swap(extra);
      }
    }
    t_search += timer.seconds() - t2;
    if (!accepted) {
      r.message = "line search found no decrease at iteration " + std::to_string(it) +
                  " (predicted decrease " + std::to_string(-0.5 * gd) + ")";
      stopped = true;
      break;
    }
    try_exact =
        options.newton_exact_hessian_near_convergence && t >= 1.0 && -0.5 * gd <= 1e-3 * scale;
    uv.swap(trial);
    const double decrease = E - E_trial;
    E = E_trial;
    r.energy_history.push_back(E);
    ++r.iterations;
    if (options.verbose)
      log << "  iteration " << r.iterations << ": energy " << E << ", step " << t << " (t_flip "
          << t_flip << "), decrement " << -gd << (exact ? ", exact Hessian" : "") << ", mu " << mu
          << ", " << timer.seconds() << " s (assembly " << t_assemble << ", factorization "
          << t_factor << ", line search " << t_search << ")\n";
    if (decrease <= options.relative_energy_tolerance * std::max(std::abs(E), tiny))
      r.converged = stopped = true;
    else if (decrease <= options.pause_relative_decrease * std::max(std::abs(E), tiny))
      stopped = true; // paused
  }
  ws.newton_near_convergence = try_exact;
  if (r.ok() && !stopped) r.hit_iteration_cap = true;
  if (r.ok()) internal::finish_result(energy, tr, faces, uv, timer, r);
  r.seconds = timer.seconds();
  if (options.verbose)
    log << "newton: " << (r.ok() ? "ok" : r.message) << ", " << r.iterations << " iterations, "
        << (r.converged ? "converged" : "not converged") << (r.hit_iteration_cap ? " (cap)" : "")
        << ", energy " << r.energy << ", " << r.seconds << " s\n";
  return r;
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
