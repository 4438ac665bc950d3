// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// ARAP parameterization (paper Eq. 6, Liu et al. 2008) of an intrinsic
// triangulation by local/global iterations with a free boundary. Local step:
// per triangle the rotation closest to its Jacobian, from the same signed SVD
// as ARAP_energy (so an inverted triangle is measured against a rotation, and
// the local step's minimum is exactly the traits' density). Global step: the
// UVs minimizing sum area·1/2|J - R|² for fixed rotations, a Poisson problem
// with the intrinsic cotan Laplacian, whose matrix does not change: it is
// factorized once per call (one vertex pinned for translation) and every
// iteration costs two back-substitutions. Both steps can only lower the
// energy, so it is monotone; Anderson acceleration of the fixed-point map
// (kept only when it lowers the energy further) cuts the number of
// iterations on meshes where local/global converges slowly. Start: the given UV map (warm start),
// or the conformal map, or Tutte's embedding where the conformal map has inverted triangles.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Conformal_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_workspace.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes the ARAP energy (`ARAP_energy`, sum area · 1/2 |J - R|²) of
/// `tr` with a free boundary by local/global iterations.
/// - start: `uv` if it is not empty (warm start; one finite entry per
///   vertex, inverted triangles allowed, else BAD_INITIAL_UV), otherwise
///   `conformal_map()`, replaced by the area-normalized Tutte embedding if the
///   conformal map has a non-positively oriented triangle;
/// - local step: R_t = `ARAP_energy::closest_rotation(J_t)`;
/// - global step: L u = b(R) for both coordinates, L the intrinsic cotan
///   Laplacian with the smallest-index vertex that touches a nondegenerate
///   triangle pinned at its current UV; L is factorized once per call, at
///   the first global step (not at all when the start is already at the
///   energy floor), or not at all when `options.workspace` holds it for the
///   same triangulation;
/// - acceleration: with `options.arap_anderson_depth` > 0, Anderson
///   acceleration of the local/global fixed-point map, an accelerated iterate
///   being kept only if its energy is below that of the plain step;
/// - stop: relative energy decrease of an iteration at most
///   `options.relative_energy_tolerance` (`converged`, also when the energy
///   is below 1e-12 · surface area), `options.max_iterations`
///   (`hit_iteration_cap`), or a decrease at most
///   `options.pause_relative_decrease` · |E| (neither). The energy is
///   monotone non-increasing.
///
/// Zero-area triangles contribute no energy and get the weak spring of
/// `harmonic_map()` in the Laplacian. Injectivity is not
/// guaranteed: see `inverted_triangles`.
template <class GT>
Optimizer_result arap_local_global(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                   const Optimizer_options& options = Optimizer_options()) {
  internal::Wall_timer timer;
  Optimizer_result r;
  const ARAP_energy energy;
  if (!internal::check_triangulation(tr, options, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  std::ostream& log = internal::log_stream(options);
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  const bool warm = !uv.empty();
  if (warm) {
    if (!internal::check_uv(tr, uv, r)) {
      r.seconds = timer.seconds();
      return r;
    }
  } else {
    Optimizer_options quiet = options;
    quiet.verbose = false;
    const Optimizer_result c = conformal_map(tr, uv, quiet);
    if (!c.ok() || c.inverted_triangles > 0) {
      if (options.verbose)
        log << "arap: conformal start " << (c.ok() ? "has inverted triangles" : c.message)
            << ", starting from Tutte\n";
      if (!internal::tutte_start(tr, faces, quiet, uv, r)) {
        r.seconds = timer.seconds();
        return r;
      }
    }
  }
  const std::size_t n = uv.size();
  // pin the first vertex that touches a nondegenerate triangle
  std::size_t pin = n;
  for (const internal::Face_data& f : faces)
    if (!f.rest.is_degenerate())
      for (int k = 0; k < 3; ++k)
        pin = std::min(pin, static_cast<std::size_t>(f.v[k]));
  if (pin == n) {
    internal::fail(r, Optimizer_status::UNCONSTRAINED_VERTEX,
                   "every triangle is degenerate (zero area)");
    r.seconds = timer.seconds();
    return r;
  }
  std::vector<int> free_index(n, -1);
  std::vector<std::size_t> free_vertex;
  for (std::size_t v = 0; v < n; ++v)
    if (v != pin) {
      free_index[v] = static_cast<int>(free_vertex.size());
      free_vertex.push_back(v);
    }
  const int nf = static_cast<int>(free_vertex.size());
  Optimizer_workspace local_workspace;
  Optimizer_workspace& ws = options.workspace ? *options.workspace : local_workspace;
  std::vector<Eigen::Matrix<double, 3, 2>> B(faces.size());
  std::vector<Eigen::Matrix3d> K(faces.size()); // cotan stiffness, also for the factorization
  Eigen::MatrixXd rhs_pin = Eigen::MatrixXd::Zero(nf, 2);
  std::vector<double> diagonal(nf, 0.0); // of the Laplacian, to find unconstrained rows
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const internal::Face_data& f = faces[fi];
    B[fi] = f.rest.is_degenerate() ? Eigen::Matrix<double, 3, 2>::Zero()
                                   : internal::scalar_gradient_operator(f.rest);
    K[fi] = internal::cotan_stiffness(f.rest);
    for (int a = 0; a < 3; ++a) {
      const int ra = free_index[f.v[a]];
      if (ra < 0) continue;
      diagonal[ra] += K[fi](a, a);
      for (int b = 0; b < 3; ++b)
        if (free_index[f.v[b]] < 0) rhs_pin.row(ra) -= K[fi](a, b) * uv[f.v[b]].transpose();
    }
  }
  for (int i = 0; i < nf; ++i)
    if (!(diagonal[i] > 0)) {
      internal::fail(r, Optimizer_status::UNCONSTRAINED_VERTEX,
                     "vertex " + std::to_string(free_vertex[i]));
      r.seconds = timer.seconds();
      return r;
    }
  // The factorized Laplacian, made on the first global step: a call that
  // stops before any (a start at the energy floor, e.g. a developable
  // surface, in every outer iteration of its alternation) skips the
  // analysis and factorization. False with `r` failed if they fail.
  Sparse_spd_solver* solver = nullptr;
  auto factorize_laplacian = [&]() {
    if (!ws.laplacian.prepare(faces, free_index, nf, options.linear_solver, false,
                              ws.mutable_statistics()))
      return internal::fail(r, Optimizer_status::SOLVER_FAILED,
                            "symbolic analysis of the cotan Laplacian failed");
    solver = &ws.laplacian.solver();
    // same faces as the last factorization in this workspace: it holds
    if (ws.laplacian.same_values() && solver->is_factorized()) {
      ++ws.mutable_statistics().reused_factorizations;
      return true;
    }
    internal::Face_matrix_assembler<1>& L = ws.laplacian.matrix();
    L.set_zero();
    for (std::size_t fi = 0; fi < faces.size(); ++fi)
      L.add(fi, K[fi]);
    if (!solver->factorize(L.matrix())) {
      ws.laplacian.invalidate_values();
      return internal::fail(r, Optimizer_status::SOLVER_FAILED,
                            std::string(linear_solver_name(solver->kind())) +
                                " factorization of the cotan Laplacian failed");
    }
    return true;
  };
  double E = internal::raw_energy(energy, faces, uv);
  const double floor = 1e-12 * internal::surface_area(faces);
  r.energy_history.push_back(E);
  if (options.verbose)
    log << "arap (" << linear_solver_name(resolve_linear_solver(options.linear_solver))
        << "): start energy " << E << (warm ? " (given UVs)" : "") << "\n";
  Eigen::MatrixXd rhs(nf, 2), G;
  // one local/global step from `from`: G = the global solution (free rows)
  auto local_global = [&](const UV_map& from) {
    rhs = rhs_pin;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const internal::Face_data& f = faces[fi];
      if (f.rest.is_degenerate()) continue;
      const Eigen::Matrix2d J = triangle_jacobian(f.rest, from[f.v[0]], from[f.v[1]], from[f.v[2]]);
      const Eigen::Matrix2d R = ARAP_energy::closest_rotation(J);
      // d/dw_c of area·1/2|Bᵀw_c - R_c|² contributes area·B R_cᵀ to the rhs
      const Eigen::Matrix<double, 3, 2> C = f.rest.area * (B[fi] * R.transpose());
      for (int a = 0; a < 3; ++a) {
        const int ra = free_index[f.v[a]];
        if (ra >= 0) rhs.row(ra) += C.row(a);
      }
    }
    return (solver || factorize_laplacian()) && solver->solve(rhs, G);
  };
  auto write = [&](const Eigen::MatrixXd& X, UV_map& out) {
    for (int i = 0; i < nf; ++i)
      out[free_vertex[i]] = X.row(i).transpose();
  };
  // Anderson acceleration of the fixed-point map u -> G(u) (Peng et al.
  // 2018, "Anderson acceleration for geometry optimization and physics
  // simulation"): the accelerated iterate is kept only when its energy is
  // below that of the plain local/global step, so the energy stays monotone.
  const int depth = std::max(0, options.arap_anderson_depth);
  const Eigen::Index dim = 2 * static_cast<Eigen::Index>(nf);
  // (buffers allocated once: an iteration allocates nothing)
  Eigen::MatrixXd dF(dim, depth), dG(dim, depth), A(nf, 2);
  Eigen::VectorXd f(depth > 0 ? dim : 0), f_prev, g_prev, theta;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
  int stored = 0, next_column = 0, accelerated = 0;
  Eigen::MatrixXd U(nf, 2);
  for (int i = 0; i < nf; ++i)
    U.row(i) = uv[free_vertex[i]].transpose();
  UV_map uv_plain = uv;
  bool stopped = E <= floor;
  if (stopped) r.converged = true;
  for (int it = 0; it < options.max_iterations && !stopped; ++it) {
    if (!local_global(uv)) {
      if (r.ok())
        internal::fail(r, Optimizer_status::SOLVER_FAILED,
                       "non-finite solution at iteration " + std::to_string(it));
      break;
    }
    write(G, uv_plain);
    double E_new = internal::raw_energy(energy, faces, uv_plain);
    bool used_aa = false;
    if (depth > 0) {
      const Eigen::Map<const Eigen::VectorXd> g(G.data(), dim), u(U.data(), dim);
      f = g - u;
      if (f_prev.size() > 0) { // columns 0, 1, ... then a ring buffer
        dF.col(next_column) = f - f_prev;
        dG.col(next_column) = g - g_prev;
        stored = std::min(stored + 1, depth);
        next_column = (next_column + 1) % depth;
      }
      f_prev = f;
      g_prev = g;
      if (stored > 0) {
        qr.compute(dF.leftCols(stored));
        theta = qr.solve(f);
        Eigen::Map<Eigen::VectorXd>(A.data(), dim) = g;
        Eigen::Map<Eigen::VectorXd>(A.data(), dim).noalias() -= dG.leftCols(stored) * theta;
        if (theta.allFinite() && A.allFinite()) {
          write(A, uv);
          const double E_aa = internal::raw_energy(energy, faces, uv);
          if (E_aa < E_new) {
            E_new = E_aa;
            U = A;
            used_aa = true;
            ++accelerated;
          }
        }
      }
    }
    if (!used_aa) {
      uv.swap(uv_plain);
      U = G;
    }
    const double decrease = E - E_new;
    E = E_new;
    r.energy_history.push_back(E);
    ++r.iterations;
    if (options.verbose)
      log << "  iteration " << r.iterations << ": energy " << E << (used_aa ? " (accelerated)" : "")
          << ", " << timer.seconds() << " s\n";
    if (decrease <= options.relative_energy_tolerance * std::max(std::abs(E), floor) || E <= floor)
      r.converged = stopped = true;
    else if (decrease <= options.pause_relative_decrease * std::max(std::abs(E), floor))
      stopped = true; // paused
  }
  if (r.ok() && !stopped) r.hit_iteration_cap = true;
  if (r.ok()) internal::finish_result(energy, tr, faces, uv, timer, r);
  r.seconds = timer.seconds();
  if (options.verbose)
    log << "arap: " << (r.ok() ? "ok" : r.message) << ", " << r.iterations << " iterations, "
        << (r.converged ? "converged" : "not converged") << (r.hit_iteration_cap ? " (cap)" : "")
        << " (" << accelerated << " accelerated), energy " << r.energy << ", "
        << r.inverted_triangles << " non-positive triangles, " << r.seconds << " s\n";
  return r;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H
