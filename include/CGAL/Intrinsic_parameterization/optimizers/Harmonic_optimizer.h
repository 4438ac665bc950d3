// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The discrete harmonic map of an intrinsic triangulation (paper Eq. 3):
// boundary fixed on a circle by arc length, interior by one sparse SPD solve
// with the intrinsic cotan Laplacian. The weights are not clamped: negative
// cotan weights are the intrinsic truth, and the Laplacian is still positive
// semidefinite because it is the Hessian of a sum of per-triangle energies
// area·1/2|grad u|² >= 0; restricted to the interior vertices of a connected
// triangulation it is definite as long as no vertex touches only zero-area
// triangles; those get a 1e-10 uniform spring (see
// degenerate_triangle_stiffness) that keeps it definite. Also: the same fixed-boundary
// minimization for any other quadratic energy, from its traits' Hessians.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_HARMONIC_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_HARMONIC_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

namespace internal {

template <class GT>
bool place_circle_boundary(const Intrinsic_triangulation<GT>& tr, const Optimizer_options& opt,
                           UV_map& uv, std::vector<bool>& on_boundary, Optimizer_result& r) {
  std::vector<std::size_t> loop;
  if (!checked_boundary_loop(tr, loop, r)) return false;
  if (!place_boundary_on_circle(tr, loop, opt.circle_center, opt.circle_radius, uv))
    return fail(r, Optimizer_status::BORDER_TOO_SHORT, "zero or non-finite boundary length");
  on_boundary.assign(tr.number_of_vertices(), false);
  for (std::size_t v : loop)
    on_boundary[v] = true;
  return true;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes the harmonic energy (`Harmonic_energy`) of `tr` with the
/// boundary fixed on the circle `options.circle_center`,
/// `options.circle_radius` by arc length (by default CGAL's
/// `Circular_border_arc_length_parameterizer_3` circle, so that the result
/// equals CGAL's `Discrete_conformal_map_parameterizer_3` on the input
/// triangulation). One sparse SPD solve with the intrinsic cotan Laplacian.
/// `uv` is resized to one entry per vertex; its input values are ignored (the
/// minimizer is unique). Zero-area triangles contribute no energy; in the
/// matrix they get a uniform spring 10^10 times weaker than a well-shaped
/// triangle, which places the vertices they alone touch near their
/// neighbours and keeps the matrix definite.
template <class GT>
Optimizer_result harmonic_map(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                              const Optimizer_options& options = Optimizer_options()) {
  internal::Wall_timer timer;
  Optimizer_result r;
  const Harmonic_energy energy;
  if (!internal::check_triangulation(tr, options, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  uv.assign(tr.number_of_vertices(), Eigen::Vector2d::Zero());
  std::vector<bool> fixed;
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  if (internal::place_circle_boundary(tr, options, uv, fixed, r) &&
      internal::solve_scalar_dirichlet(
          faces, fixed,
          [&faces](std::size_t f) { return internal::cotan_stiffness(faces[f].rest); }, true,
          options.linear_solver, uv, r)) {
    r.iterations = 1;
    r.converged = true;
  }
  if (r.ok()) internal::finish_result(energy, tr, faces, uv, timer, r);
  r.seconds = timer.seconds();
  if (options.verbose)
    internal::log_stream(options) << "harmonic: " << (r.ok() ? "ok" : r.message) << ", energy "
                                  << r.energy << ", " << r.inverted_triangles
                                  << " non-positive triangles, " << r.seconds << " s\n";
  return r;
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes a quadratic `DistortionEnergy` (`is_quadratic`) of `tr` with
/// the boundary fixed on the circle of `options` (as `harmonic_map()`), by
/// one exact Newton step assembled from the traits' Hessians (both UV
/// coordinates coupled). For `Harmonic_energy` it gives `harmonic_map()`'s
/// result (which is cheaper: one scalar Laplacian).
template <class DistortionEnergy, class GT>
Optimizer_result
minimize_quadratic_fixed_boundary(const DistortionEnergy& energy,
                                  const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                  const Optimizer_options& options = Optimizer_options()) {
  internal::Wall_timer timer;
  Optimizer_result r;
  if (!internal::check_triangulation(tr, options, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  if (uv.size() != tr.number_of_vertices() || !internal::all_finite(uv))
    uv.assign(tr.number_of_vertices(), Eigen::Vector2d::Zero());
  std::vector<bool> on_boundary;
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  if (internal::place_circle_boundary(tr, options, uv, on_boundary, r)) {
    std::vector<bool> fixed(2 * uv.size());
    for (std::size_t v = 0; v < uv.size(); ++v)
      fixed[2 * v] = fixed[2 * v + 1] = on_boundary[v];
    if (internal::quadratic_solve(energy, faces, fixed, options.linear_solver, uv, r)) {
      r.iterations = 1;
      r.converged = true;
    }
  }
  if (r.ok()) internal::finish_result(energy, tr, faces, uv, timer, r);
  r.seconds = timer.seconds();
  return r;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_HARMONIC_OPTIMIZER_H
