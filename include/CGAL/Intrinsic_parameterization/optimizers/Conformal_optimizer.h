// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The free-boundary conformal map of an intrinsic triangulation: the minimizer
// of the paper's area-weighted LSCM energy sum area·(1/2|J|² - det J)
// (Eq. 4; CGAL's LSCM_parameterizer_3 weights by area² and minimizes another
// quadratic) with two boundary vertices pinned far apart, by one sparse SPD
// solve. sum area·det J is the UV area, a boundary term, so the energy only
// couples the interior through the harmonic part and the boundary stays free.
// The minimizer is unique up to the similarity fixed by the pins; it is scaled
// to the surface area, and reported divided by its UV area.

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

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes the conformal energy (`Conformal_energy`, area-weighted) of
/// `tr` with a free boundary: two vertices are pinned, at (0, 0) and
/// (d, 0), d their graph distance (`options.conformal_pins`, by default two
/// boundary vertices far apart that touch a nondegenerate triangle), and the rest follows from one
/// sparse SPD solve. With `options.normalize_conformal_area` the map is then scaled about the first
/// pin to the surface area. `uv` is resized to one entry per vertex; its input values are ignored
/// (the minimizer is unique for given pins). `reported_energy` is the energy divided by the UV
/// area. Zero-area triangles contribute no energy and get the weak spring of `harmonic_map()` in
/// the matrix. Injectivity is not guaranteed (the free boundary may overlap): see
/// `inverted_triangles`.
template <class GT>
Optimizer_result conformal_map(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                               const Optimizer_options& options = Optimizer_options()) {
  internal::Wall_timer timer;
  Optimizer_result r;
  const Conformal_energy energy;
  std::vector<std::size_t> loop;
  if (!internal::check_triangulation(tr, r) || !internal::checked_boundary_loop(tr, loop, r)) {
    r.seconds = timer.seconds();
    return r;
  }
  const std::size_t n = tr.number_of_vertices();
  const std::vector<internal::Face_data> faces = internal::face_data(tr);
  std::array<std::size_t, 2> pins;
  double dist = 0;
  if (options.conformal_pins[0] >= 0 || options.conformal_pins[1] >= 0) {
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
  std::vector<bool> fixed(2 * n, false);
  for (std::size_t p : pins)
    fixed[2 * p] = fixed[2 * p + 1] = true;
  if (internal::quadratic_solve(energy, faces, fixed, options.linear_solver, uv, r)) {
    r.iterations = 1;
    r.converged = true;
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
