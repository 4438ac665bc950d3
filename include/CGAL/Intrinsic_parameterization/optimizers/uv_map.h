// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The UV map of an intrinsic triangulation and what every optimizer needs to
// read it: storage (one Eigen::Vector2d per vertex index), the boundary loop
// in order and its placement on a circle by arc length, the total energy of
// a map for any DistortionEnergy (raw and in the paper's reporting
// convention) and its gradient, and the exact count of UV triangles that are
// not positively oriented (CGAL::Epick's orientation is exact on doubles).
// Everything is computed from edge lengths and UVs, never from 3D positions.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_UV_MAP_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_UV_MAP_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// UV coordinates indexed by vertex index (`uv[v.idx()]`; vertex i of an
/// `Intrinsic_triangulation` is the i-th input vertex).
typedef std::vector<Eigen::Vector2d> UV_map;

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The vertex indices of the (single) boundary loop of `tr`, starting at the
/// smallest boundary vertex index and following the border halfedges (the
/// order of CGAL's `halfedges_around_face` on a border halfedge, i.e.
/// clockwise seen from the counterclockwise faces). Empty when `tr` has no
/// boundary or more than one boundary loop; then `status`, if given, says which.
template <class GT>
std::vector<std::size_t> boundary_loop(const Intrinsic_triangulation<GT>& tr,
                                       Optimizer_status* status = nullptr) {
  typedef typename Intrinsic_triangulation<GT>::halfedge_descriptor halfedge_descriptor;
  const auto& m = tr.mesh();
  std::size_t n_border = 0;
  halfedge_descriptor start;
  bool found = false;
  for (halfedge_descriptor h : m.halfedges()) {
    if (!m.is_border(h)) continue;
    ++n_border;
    if (!found || m.source(h).idx() < m.source(start).idx()) {
      start = h;
      found = true;
    }
  }
  std::vector<std::size_t> loop;
  if (status) *status = Optimizer_status::OK;
  if (!found) {
    if (status) *status = Optimizer_status::NO_BOUNDARY;
    return loop;
  }
  halfedge_descriptor h = start;
  do {
    loop.push_back(m.source(h).idx());
    h = m.next(h);
  } while (h != start && loop.size() <= n_border);
  if (loop.size() != n_border) {
    if (status) *status = Optimizer_status::MULTIPLE_BOUNDARIES;
    loop.clear();
  }
  return loop;
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Places the vertices of `loop` (as returned by `boundary_loop()`) on the
/// circle of centre `center` and radius `radius`, at angles -2π s/L, s the
/// arc length from `loop[0]` along the boundary edges and L the boundary
/// length (CGAL's `Circular_border_arc_length_parameterizer_3` convention).
/// With `min_spacing` > 0, every boundary edge counts as at least
/// `min_spacing` · L / (number of boundary edges) long, so that zero-length
/// boundary edges still give distinct points. `uv` must have one entry per
/// vertex. Returns false, changing nothing, if L is zero or not finite.
template <class GT>
bool place_boundary_on_circle(const Intrinsic_triangulation<GT>& tr,
                              const std::vector<std::size_t>& loop, const Eigen::Vector2d& center,
                              double radius, UV_map& uv, double min_spacing = 0) {
  if (loop.empty()) return false;
  const auto& m = tr.mesh();
  std::vector<double> s(loop.size() + 1, 0.0);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto a = tr.vertex(loop[i]), b = tr.vertex(loop[(i + 1) % loop.size()]);
    const auto h = m.halfedge(a, b);
    if (h == m.null_halfedge()) return false;
    s[i + 1] = s[i] + tr.length(h);
  }
  double L = s.back();
  if (!(L > 0) || !std::isfinite(L)) return false;
  if (min_spacing > 0) {
    const double floor = min_spacing * L / static_cast<double>(loop.size());
    std::vector<double> t(s.size(), 0.0);
    for (std::size_t i = 0; i + 1 < s.size(); ++i)
      t[i + 1] = t[i] + std::max(s[i + 1] - s[i], floor);
    s.swap(t);
    L = s.back();
  }
  const double pi = 3.14159265358979323846;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const double angle = -s[i] * (2.0 * pi / L);
    uv[loop[i]] = center + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return true;
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// How many UV triangles are not positively oriented, decided exactly with
/// `CGAL::Epick::Orientation_2` on the double coordinates.
struct Orientation_count {
  std::size_t inverted = 0;   ///< clockwise UV triangles
  std::size_t degenerate = 0; ///< UV triangles with collinear corners
  /// Index of the first face counted (or `npos`).
  std::size_t first_bad_face = static_cast<std::size_t>(-1);
  std::size_t not_positive() const { return inverted + degenerate; }
};

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Counts the faces of `tr` whose UV triangle (corners in face order) is
/// clockwise or degenerate, exactly. `uv` must have one entry per vertex.
template <class GT>
Orientation_count count_inverted_triangles(const Intrinsic_triangulation<GT>& tr,
                                           const UV_map& uv) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_2 P;
  const K::Orientation_2 orientation = K().orientation_2_object();
  const auto& m = tr.mesh();
  CGAL_precondition(uv.size() == m.number_of_vertices());
  typedef typename Intrinsic_triangulation<GT>::Triangle_mesh::Face_index Face_index;
  // (in parallel: counts add, the first bad face is the smallest index)
  return internal::deterministic_reduce(
      m.number_of_faces() + m.number_of_removed_faces(), Orientation_count(),
      [&](std::size_t i) {
        Orientation_count c;
        const Face_index f(static_cast<typename Face_index::size_type>(i));
        if (m.is_removed(f)) return c;
        const auto h = m.halfedge(f);
        const Eigen::Vector2d& a = uv[m.source(h).idx()];
        const Eigen::Vector2d& b = uv[m.target(h).idx()];
        const Eigen::Vector2d& d = uv[m.target(m.next(h)).idx()];
        const CGAL::Orientation o = orientation(P(a.x(), a.y()), P(b.x(), b.y()), P(d.x(), d.y()));
        if (o == CGAL::POSITIVE) return c;
        (o == CGAL::NEGATIVE ? c.inverted : c.degenerate) = 1;
        c.first_bad_face = i;
        return c;
      },
      [](const Orientation_count& x, const Orientation_count& y) {
        Orientation_count c;
        c.inverted = x.inverted + y.inverted;
        c.degenerate = x.degenerate + y.degenerate;
        c.first_bad_face = (std::min)(x.first_bad_face, y.first_bad_face);
        return c;
      });
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Counts the pairs of boundary edges of the disk `tr` whose UV segments
/// intersect (exactly) although they are not consecutive along the
/// boundary loop, plus the consecutive pairs that fold back onto each
/// other: 0 exactly when the boundary's image is a simple closed curve. A
/// map without inverted or degenerate triangles whose boundary count is 0 is
/// injective (a locally injective map of a disk is injective when its
/// boundary image is simple), so this detects a free boundary that overlaps
/// itself. Uses CGAL's `box_self_intersection_d` on the segments' boxes.
template <class GT>
std::size_t count_boundary_self_intersections(const Intrinsic_triangulation<GT>& tr,
                                              const UV_map& uv) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_2 P;
  typedef K::Segment_2 S;
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t> Box;
  const std::vector<std::size_t> loop = boundary_loop(tr);
  const std::size_t n = loop.size();
  if (n < 3 || uv.size() != tr.number_of_vertices()) return 0;
  std::vector<S> seg(n);
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = uv[loop[i]], &b = uv[loop[(i + 1) % n]];
    seg[i] = S(P(a.x(), a.y()), P(b.x(), b.y()));
    boxes.emplace_back(seg[i].bbox(), i);
  }
  std::size_t count = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    std::size_t i = x.info(), j = y.info();
    if (i > j) std::swap(i, j);
    if (j == i + 1 || (i == 0 && j == n - 1)) {
      // consecutive: they share a vertex; overlap iff collinear and folding back
      const std::size_t first = (i == 0 && j == n - 1) ? j : i, second = first == i ? j : i;
      const P& s = seg[first].target();
      const P &p = seg[first].source(), &q = seg[second].target();
      if (CGAL::orientation(s, p, q) == CGAL::COLLINEAR &&
          (p.x() - s.x()) * (q.x() - s.x()) + (p.y() - s.y()) * (q.y() - s.y()) > 0)
        ++count;
      return;
    }
    if (CGAL::do_intersect(seg[i], seg[j])) ++count;
  });
  return count;
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The energy of a UV map: raw sum of area · D(J), the signed UV area
/// sum of area · det J (over nondegenerate triangles), and the reported value
/// (raw / UV area for energies with `report_divided_by_uv_area`, else raw).
struct Energy_value {
  double raw = 0;
  double uv_area = 0;
  double reported = 0;
};

namespace internal {

/// A face of the triangulation as the optimizers see it: its three vertex
/// indices (corner order of `halfedge(f)`) and its rest geometry.
struct Face_data {
  std::array<int, 3> v;
  Rest_triangle rest;
};

/// The faces of `tr` in face-index order (precondition: no removed faces).
template <class GT>
std::vector<Face_data> face_data(const Intrinsic_triangulation<GT>& tr) {
  const auto& m = tr.mesh();
  std::vector<Face_data> faces(m.number_of_faces());
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    Face_data& d = faces[f.idx()];
    d.v = {{static_cast<int>(m.source(h).idx()), static_cast<int>(m.target(h).idx()),
            static_cast<int>(m.target(m.next(h)).idx())}};
    const std::array<double, 3> L = tr.face_lengths(h);
    d.rest = Rest_triangle(L[0], L[1], L[2]);
  }
  return faces;
}

template <class DistortionEnergy>
double reported_energy(double raw, double uv_area) {
  return DistortionEnergy::report_divided_by_uv_area ? raw / uv_area : raw;
}

// The sums of (energy, UV area) over `n` faces, `terms(i)` giving face i's,
// in the fixed blocked order of `deterministic_reduce()`: every energy sum of
// the package goes through it, so they agree to the bit for every thread count.
template <class Terms>
Energy_value sum_energy_terms(std::size_t n, const Terms& terms) {
  const Eigen::Vector2d s = deterministic_reduce(
      n, Eigen::Vector2d(0, 0), terms,
      [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) -> Eigen::Vector2d { return x + y; });
  Energy_value e;
  e.raw = s[0];
  e.uv_area = s[1];
  return e;
}

template <class DistortionEnergy>
Energy_value evaluate_energy(const DistortionEnergy& energy, const std::vector<Face_data>& faces,
                             const UV_map& uv) {
  Energy_value e = sum_energy_terms(faces.size(), [&](std::size_t i) {
    const Face_data& f = faces[i];
    const Eigen::Vector2d &a = uv[f.v[0]], &b = uv[f.v[1]], &c = uv[f.v[2]];
    return Eigen::Vector2d(triangle_energy(energy, f.rest, a, b, c),
                           triangle_uv_area(f.rest, a, b, c));
  });
  e.reported = reported_energy<DistortionEnergy>(e.raw, e.uv_area);
  return e;
}

/// Raw energy only (+infinity as soon as a barrier triangle is infinite);
/// the same sum as `evaluate_energy().raw`, to the bit.
template <class DistortionEnergy>
double raw_energy(const DistortionEnergy& energy, const std::vector<Face_data>& faces,
                  const UV_map& uv) {
  return deterministic_reduce(
      faces.size(), 0.0,
      [&](std::size_t i) {
        const Face_data& f = faces[i];
        return triangle_energy(energy, f.rest, uv[f.v[0]], uv[f.v[1]], uv[f.v[2]]);
      },
      [](double x, double y) { return x + y; });
}

template <class DistortionEnergy>
Eigen::VectorXd energy_gradient(const DistortionEnergy& energy, const std::vector<Face_data>& faces,
                                const UV_map& uv) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(uv.size()));
  for (const Face_data& f : faces) {
    const Eigen::Matrix<double, 6, 1> gf =
        triangle_energy_gradient(energy, f.rest, uv[f.v[0]], uv[f.v[1]], uv[f.v[2]]);
    for (int a = 0; a < 3; ++a)
      g.segment<2>(2 * f.v[a]) += gf.segment<2>(2 * a);
  }
  return g;
}

inline bool all_finite(const UV_map& uv) {
  for (const Eigen::Vector2d& p : uv)
    if (!p.allFinite()) return false;
  return true;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The energy of the UV map `uv` on `tr` (see `Energy_value`). `uv` must
/// have one entry per vertex.
template <class DistortionEnergy, class GT>
Energy_value evaluate_energy(const DistortionEnergy& energy, const Intrinsic_triangulation<GT>& tr,
                             const UV_map& uv) {
  // one face at a time (same terms, same order as on `internal::face_data(tr)`)
  // (removed faces add zeros)
  const auto& m = tr.mesh();
  CGAL_precondition(uv.size() == m.number_of_vertices());
  typedef typename Intrinsic_triangulation<GT>::Triangle_mesh::Face_index Face_index;
  Energy_value e = internal::sum_energy_terms(
      m.number_of_faces() + m.number_of_removed_faces(), [&](std::size_t i) {
        const Face_index f(static_cast<typename Face_index::size_type>(i));
        if (m.is_removed(f)) return Eigen::Vector2d(0, 0);
        const auto h = m.halfedge(f);
        const std::array<double, 3> L = tr.face_lengths(h);
        const Rest_triangle t(L[0], L[1], L[2]);
        const Eigen::Vector2d &a = uv[m.source(h).idx()], &b = uv[m.target(h).idx()],
                              &c = uv[m.target(m.next(h)).idx()];
        return Eigen::Vector2d(triangle_energy(energy, t, a, b, c), triangle_uv_area(t, a, b, c));
      });
  e.reported = internal::reported_energy<DistortionEnergy>(e.raw, e.uv_area);
  return e;
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Gradient of the raw energy with respect to the UVs, of size
/// 2 · number_of_vertices, ordered (u_0.x, u_0.y, u_1.x, ...). Zero
/// contributions from degenerate or (barrier) inverted triangles.
template <class DistortionEnergy, class GT>
Eigen::VectorXd energy_gradient(const DistortionEnergy& energy,
                                const Intrinsic_triangulation<GT>& tr, const UV_map& uv) {
  return internal::energy_gradient(energy, internal::face_data(tr), uv);
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_UV_MAP_H
