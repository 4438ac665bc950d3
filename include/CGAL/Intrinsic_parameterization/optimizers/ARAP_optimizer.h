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
// energy, so it is monotone. Start: the given UV map (warm start), or the
// conformal map, or Tutte's embedding where the conformal map has inverted
// triangles.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Conformal_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>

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
///   triangle pinned at its current UV; L is factorized once per call;
/// - stop: relative energy decrease of an iteration at most
///   `options.relative_energy_tolerance` (`converged`, also when the energy
///   is below 1e-12 · surface area), or `options.max_iterations`
///   (`hit_iteration_cap`). The energy is monotone non-increasing.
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
  if (!internal::check_triangulation(tr, r)) {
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
      for (int k = 0; k < 3; ++k) pin = std::min(pin, static_cast<std::size_t>(f.v[k]));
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
  internal::Face_matrix_assembler<1> L;
  L.initialize(faces, free_index, nf);
  std::vector<Eigen::Matrix<double, 3, 2>> B(faces.size());
  Eigen::MatrixXd rhs_pin = Eigen::MatrixXd::Zero(nf, 2);
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const internal::Face_data& f = faces[fi];
    B[fi] = f.rest.is_degenerate() ? Eigen::Matrix<double, 3, 2>::Zero()
                                   : internal::scalar_gradient_operator(f.rest);
    const Eigen::Matrix3d K = internal::cotan_stiffness(f.rest);
    L.add(fi, K);
    for (int a = 0; a < 3; ++a) {
      const int ra = free_index[f.v[a]];
      if (ra < 0) continue;
      for (int b = 0; b < 3; ++b)
        if (free_index[f.v[b]] < 0) rhs_pin.row(ra) -= K(a, b) * uv[f.v[b]].transpose();
    }
  }
  const int bad = internal::first_unconstrained_row(L);
  if (bad >= 0) {
    internal::fail(r, Optimizer_status::UNCONSTRAINED_VERTEX,
                   "vertex " + std::to_string(free_vertex[bad]));
    r.seconds = timer.seconds();
    return r;
  }
  Sparse_spd_solver solver(options.linear_solver);
  if (!solver.compute(L.matrix())) {
    internal::fail(r, Optimizer_status::SOLVER_FAILED,
                   std::string(linear_solver_name(solver.kind())) +
                       " factorization of the cotan Laplacian failed");
    r.seconds = timer.seconds();
    return r;
  }
  double E = internal::raw_energy(energy, faces, uv);
  const double floor = 1e-12 * internal::surface_area(faces);
  r.energy_history.push_back(E);
  if (options.verbose)
    log << "arap (" << linear_solver_name(solver.kind()) << "): start energy " << E
        << (warm ? " (given UVs)" : "") << "\n";
  Eigen::MatrixXd rhs(nf, 2), X;
  bool stopped = E <= floor;
  if (stopped) r.converged = true;
  for (int it = 0; it < options.max_iterations && !stopped; ++it) {
    // local step: closest rotations; global step right-hand side
    rhs = rhs_pin;
    for (std::size_t fi = 0; fi < faces.size(); ++fi) {
      const internal::Face_data& f = faces[fi];
      if (f.rest.is_degenerate()) continue;
      const Eigen::Matrix2d J = triangle_jacobian(f.rest, uv[f.v[0]], uv[f.v[1]], uv[f.v[2]]);
      const Eigen::Matrix2d R = ARAP_energy::closest_rotation(J);
      // d/dw_c of area·1/2|Bᵀw_c - R_c|² contributes area·B R_cᵀ to the rhs
      const Eigen::Matrix<double, 3, 2> C = f.rest.area * (B[fi] * R.transpose());
      for (int a = 0; a < 3; ++a) {
        const int ra = free_index[f.v[a]];
        if (ra >= 0) rhs.row(ra) += C.row(a);
      }
    }
    if (!solver.solve(rhs, X)) {
      internal::fail(r, Optimizer_status::SOLVER_FAILED,
                     "non-finite solution at iteration " + std::to_string(it));
      break;
    }
    for (int i = 0; i < nf; ++i) uv[free_vertex[i]] = X.row(i).transpose();
    const double E_new = internal::raw_energy(energy, faces, uv);
    const double decrease = E - E_new;
    E = E_new;
    r.energy_history.push_back(E);
    ++r.iterations;
    if (options.verbose)
      log << "  iteration " << r.iterations << ": energy " << E << ", " << timer.seconds()
          << " s\n";
    if (decrease <= options.relative_energy_tolerance * std::max(std::abs(E), floor) ||
        E <= floor)
      r.converged = stopped = true;
  }
  if (r.ok() && !stopped) r.hit_iteration_cap = true;
  if (r.ok()) internal::finish_result(energy, tr, faces, uv, timer, r);
  r.seconds = timer.seconds();
  if (options.verbose)
    log << "arap: " << (r.ok() ? "ok" : r.message) << ", " << r.iterations << " iterations, "
        << (r.converged ? "converged" : "not converged") << (r.hit_iteration_cap ? " (cap)" : "")
        << ", energy " << r.energy << ", " << r.inverted_triangles
        << " non-positive triangles, " << r.seconds << " s\n";
  return r;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H
