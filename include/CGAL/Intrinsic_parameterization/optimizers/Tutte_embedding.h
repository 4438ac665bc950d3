// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tutte's embedding of an intrinsic triangulation: boundary on a circle by
// arc length, every interior vertex at the average of its neighbours
// (uniform weights), one sparse SPD solve. With a strictly convex boundary
// polygon the map is injective (Tutte 1963, Floater 2003) whatever the
// lengths, which makes it the guaranteed inversion-free start of the
// barrier energies (symmetric Dirichlet). The floating-point result is
// checked with the exact orientation predicate, and a failure is reported
// (naming the face) instead of being passed on.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_TUTTE_EMBEDDING_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_TUTTE_EMBEDDING_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Computes Tutte's uniform-weight embedding of `tr` into `uv` (resized to
/// one entry per vertex; its input values are ignored). The boundary goes
/// on the circle `options.circle_center`, `options.circle_radius` by arc
/// length (see `place_boundary_on_circle()`; boundary edges shorter than
/// `options.tutte_min_boundary_spacing` times the mean are lengthened to
/// it), the interior by one sparse
/// SPD solve (`options.linear_solver`). Zero-area intrinsic triangles need
/// no special care: the weights do not depend on the geometry.
///
/// The result has `status == NOT_INJECTIVE`, naming the first face, if the
/// computed UVs have a triangle that is not positively oriented (exact
/// test); this can only come from rounding on extreme inputs. `energy` is
/// the uniform spring energy that Tutte's map minimizes,
/// 1/2 sum over edges |u_i - u_j|² (boundary edges counted 1/2), and
/// `reported_energy` equals it.
template <class GT>
Optimizer_result tutte_embedding(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                 const Optimizer_options& options = Optimizer_options()) {
  internal::Wall_timer timer;
  Optimizer_result r;
  std::vector<std::size_t> loop;
  if (!internal::check_triangulation(tr, options, r) ||
      !internal::checked_boundary_loop(tr, loop, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  const std::size_t n = tr.number_of_vertices();
  uv.assign(n, Eigen::Vector2d::Zero());
  if (!place_boundary_on_circle(tr, loop, options.circle_center, options.circle_radius, uv,
                                options.tutte_min_boundary_spacing)) {
    internal::fail(r, Optimizer_status::BORDER_TOO_SHORT, "zero or non-finite boundary length");
    r.seconds = timer.seconds();
    return r;
  }
  std::vector<bool> fixed(n, false);
  for (std::size_t v : loop)
    fixed[v] = true;
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  const Eigen::Matrix3d K = internal::uniform_stiffness();
  if (internal::solve_scalar_dirichlet(
          faces, fixed, [&K](std::size_t) { return K; }, false, options.linear_solver, uv, r)) {
    r.iterations = 1;
    r.converged = true;
    internal::check_positive_orientation(tr, uv, r, Optimizer_status::NOT_INJECTIVE);
  }
  double E = 0, A = 0;
  for (const internal::Face_data& f : faces) {
    for (int a = 0; a < 3; ++a)
      E += 0.25 * (uv[f.v[a]] - uv[f.v[(a + 1) % 3]]).squaredNorm();
    A += triangle_uv_area(f.rest, uv[f.v[0]], uv[f.v[1]], uv[f.v[2]]);
  }
  r.energy = r.reported_energy = E;
  r.uv_area = A;
  r.inverted_triangles = count_inverted_triangles(tr, uv).not_positive();
  r.seconds = timer.seconds();
  if (options.verbose)
    internal::log_stream(options) << "tutte: " << r.message << (r.ok() ? "ok" : "") << ", "
                                  << r.inverted_triangles << " non-positive triangles, "
                                  << r.seconds << " s\n";
  return r;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_TUTTE_EMBEDDING_H
