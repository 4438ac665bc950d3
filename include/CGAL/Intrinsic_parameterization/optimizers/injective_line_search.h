// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The bounded line search of the injective mode (`Optimizer_options::
// injective`): from a UV map whose triangles are all positively oriented,
// move towards a target map (e.g. the global step of ARAP's local/global
// iteration) by the largest step that keeps every triangle positively
// oriented. As in SLIM (Rabinovich et al. 2017, Sec. 4.3, after Smith &
// Schaefer 2015), the first step at which some triangle degenerates is the
// smallest positive root of a quadratic in the step per triangle
// (`max_step_to_degeneracy()`, shared with projected Newton); the step is a
// fraction of it (at most 1), then halved until every triangle is positively
// oriented by the exact predicate and the energy did not increase. Every
// accepted map is therefore injective on each triangle, whatever rounding
// did to the root. As one thin triangle would bound the step of the whole
// map, a second candidate freezes the vertices of the triangles that bound
// it (an active set) and lets the rest of the map take its full step.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_INJECTIVE_LINE_SEARCH_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_INJECTIVE_LINE_SEARCH_H

#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

/// What `injective_line_search()` did.
struct Injective_step {
  /// The accepted step in [0, 1] along the chosen direction (0: no step was
  /// accepted, `out` = `from`).
  double step = 0;
  /// The energy at `out`.
  double energy = 0;
  /// The full step to `to` would have come closer than the allowed fraction
  /// to a degenerate triangle.
  bool bounded = false;
  /// The accepted step is along the direction with frozen vertices.
  bool frozen = false;
  /// Vertices frozen in that direction.
  std::size_t frozen_vertices = 0;
};

/// The largest step of t0, t0/2, t0/4, ... (at most 40 halvings, t0 =
/// min(1, `fraction` · the first degeneracy along `d`)) from `from` along
/// `d` whose triangles are all positively oriented (exact predicate) and
/// whose energy `energy(u)` is at most `E_max`; written into `out`. False
/// (and `out` unspecified) without one.
template <class Energy>
bool bounded_step_along(const std::vector<Face_data>& faces, const UV_map& from,
                        const Eigen::VectorXd& d, double fraction, double E_max, Energy&& energy,
                        UV_map& out, double& t, double& E) {
  t = std::min(1.0, fraction * max_step_to_degeneracy(faces, from, d));
  out.resize(from.size());
  for (int halvings = 0; halvings <= 40 && t > 0; ++halvings, t *= 0.5) {
    parallel_for_each_index(from.size(),
                            [&](std::size_t v) { out[v] = from[v] + t * d.segment<2>(2 * v); });
    if (!all_positively_oriented(faces, out)) continue; // (the tests run in parallel)
    E = energy(out);
    if (E <= E_max) return true;
  }
  return false;
}

/// Moves the positively oriented map `from` towards `to`, keeping every
/// triangle positively oriented (exact predicate) and the energy
/// (`energy(u)`) at most `E_from`, the energy of `from`:
/// - when the full step keeps every triangle away from degeneracy (no
///   triangle reaches a degenerate shape before 1 / `fraction` of the step),
///   it is taken (halved until the exact test and the energy agree);
/// - otherwise two candidates are compared and the lower energy is kept:
///   the uniform step min(1, `fraction` · t_flip) along to - from (halved
///   likewise; SLIM's bound), and the same along the direction in which the
///   vertices of every triangle that would come too close to degeneracy are
///   frozen (repeated a few times, as freezing a vertex changes its
///   neighbours' triangles). A single thin triangle would otherwise bound
///   the step of the whole map and the iteration would stall long before
///   the rest of it converges.
/// `out` = `from` (and `step` = 0) when no candidate is accepted.
/// Precondition: every triangle of `from` is positively oriented and
/// 0 < `fraction` <= 1.
template <class Energy>
Injective_step injective_line_search(const std::vector<Face_data>& faces, const UV_map& from,
                                     const UV_map& to, double fraction, double E_from,
                                     Energy&& energy, UV_map& out) {
  const std::size_t n = from.size();
  Eigen::VectorXd d(2 * n);
  for (std::size_t v = 0; v < n; ++v)
    d.segment<2>(2 * v) = to[v] - from[v];
  Injective_step s;
  s.energy = E_from;
  const double t_flip = max_step_to_degeneracy(faces, from, d);
  s.bounded = fraction * t_flip < 1.0;
  double t = 0, E = E_from;
  if (bounded_step_along(faces, from, d, fraction, E_from, energy, out, t, E)) {
    s.step = t;
    s.energy = E;
  }
  if (!s.bounded) {
    if (s.step == 0) out = from;
    return s;
  }
  // the direction with frozen vertices
  std::vector<char> frozen(n, 0);
  Eigen::VectorXd df = d;
  bool changed = true;
  for (int round = 0; round < 8 && changed; ++round) {
    changed = false;
    for (const Face_data& f : faces) {
      const int i = f.v[0], j = f.v[1], k = f.v[2];
      if (frozen[i] && frozen[j] && frozen[k]) continue;
      const double tf = triangle_step_to_degeneracy(from[i], from[j], from[k], df.segment<2>(2 * i),
                                                    df.segment<2>(2 * j), df.segment<2>(2 * k));
      if (fraction * tf >= 1.0) continue;
      for (int v : {i, j, k})
        if (!frozen[v]) {
          frozen[v] = 1;
          df.segment<2>(2 * v).setZero();
          ++s.frozen_vertices;
          changed = true;
        }
    }
  }
  UV_map candidate;
  double tf = 0, Ef = E_from;
  if (df.squaredNorm() > 0 && // (every moving vertex frozen: no candidate)
      bounded_step_along(faces, from, df, fraction, E_from, energy, candidate, tf, Ef) &&
      (s.step == 0 || Ef < s.energy)) {
    out.swap(candidate);
    s.step = tf;
    s.energy = Ef;
    s.frozen = true;
  }
  if (s.step == 0) out = from;
  return s;
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_INJECTIVE_LINE_SEARCH_H
