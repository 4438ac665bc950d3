// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The intrinsic triangulation: a mutable connectivity copy of the input mesh
// (vertex i <-> i-th input vertex) stored as a CGAL::Surface_mesh with one
// length per edge. Edges are changed only by flips; the geometry of every
// triangle is known from its three lengths alone. Decisions (triangle
// validity, convexity, Delaunay) use the exact predicates of predicates.h;
// the new length of a flipped edge is a construction from the diamond layout.
// Dependent data (normal coordinates, energy caches) follow flips through
// Flip_observer callbacks.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTRINSIC_TRIANGULATION_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTRINSIC_TRIANGULATION_H

#include <CGAL/Intrinsic_parameterization/internal/triangle_geometry.h>
#include <CGAL/Intrinsic_parameterization/internal/float_environment.h>
#include <CGAL/Intrinsic_parameterization/predicates.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/squared_distance_3.h>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// Why a flip is refused (or `OK`). The message table below matches it.
enum class Flip_status {
  OK = 0,
  BOUNDARY_EDGE,        ///< the edge has a border face on one side
  NOT_CONVEX,           ///< the intrinsic diamond is not strictly convex (decided exactly)
  SAME_OPPOSITE_VERTEX, ///< both opposite vertices are the same vertex (k == l)
  EDGE_EXISTS,          ///< the new edge kl is already an edge: the graph would not stay simple
  DEGREE_TOO_LOW,       ///< an endpoint would drop below degree 3 (interior) or 2 (boundary)
  DEGENERATE_RESULT     ///< convex, but so close to flat at k or l that the rounded new
                        ///< length gives a triangle violating the strict triangle inequality
};

/// A message for each `Flip_status`, in enum order.
inline const char* flip_status_message(Flip_status s) {
  static const char* const msg[] = {
      "flip is admissible",
      "edge is on the boundary",
      "intrinsic diamond is not strictly convex",
      "both opposite vertices are the same vertex",
      "the flipped edge already exists (triangulation would not stay simple)",
      "an endpoint would drop below its minimal degree",
      "the flipped triangles would be degenerate after rounding the new length"};
  return msg[static_cast<int>(s)];
}

inline std::ostream& operator<<(std::ostream& os, Flip_status s) {
  return os << flip_status_message(s);
}

/// \ingroup PkgIntrinsicParameterizationRef
/// An intrinsic triangulation of a triangle mesh with disk (or any manifold)
/// topology: the connectivity is a `CGAL::Surface_mesh` (a model of
/// `MutableFaceGraph`, usable through `boost::graph_traits`) whose vertex
/// points are the input positions, and each edge carries its intrinsic length.
/// Only `flip()` changes the connectivity; halfedge, edge, vertex and face
/// descriptors stay valid across flips (an edge keeps its descriptor, its two
/// halfedges are re-targeted).
///
/// Halfedge convention of a diamond: for an interior edge with halfedge
/// `h = i->j`, `face(h) = (i, j, k)` and `face(opposite(h)) = (j, i, l)`.
/// After `flip(edge(h))`, `h` is `k->l` in face `(k, l, j)` and `opposite(h)`
/// is `l->k` in face `(l, k, i)`.
///
/// \tparam GeomTraits a CGAL kernel for the stored points, `CGAL::Epick` by default.
template <class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Intrinsic_triangulation {
 public:
  typedef GeomTraits Geom_traits;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Triangle_mesh;
  typedef boost::graph_traits<Triangle_mesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::edge_descriptor edge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename Triangle_mesh::template Property_map<edge_descriptor, double> Edge_length_map;

  /// Receives every flip: `before_flip` sees the old diamond, `after_flip`
  /// the new one; `h` is the same halfedge descriptor in both calls.
  struct Flip_observer {
    virtual ~Flip_observer() = default;
    virtual void before_flip(const Intrinsic_triangulation&, halfedge_descriptor) {}
    virtual void after_flip(const Intrinsic_triangulation&, halfedge_descriptor) {}
  };

  /// The five lengths and four vertices of the diamond around an interior edge.
  struct Diamond {
    halfedge_descriptor h; ///< i -> j
    vertex_descriptor i, j, k, l;
    double l_ij, l_jk, l_ki, l_il, l_lj;
  };

  /// Builds the intrinsic triangulation of the triangle mesh `tm`, with the
  /// lengths measured from the points of `vpm`. Vertex `i` of the result is
  /// the `i`-th vertex of `vertices(tm)`. If `tm` is not a valid triangle
  /// mesh, `is_valid()` is false and `error()` says why (validate the input
  /// with `validate_disk_triangle_mesh()` first to get a precise message).
  template <class TriangleMesh, class VertexPointMap>
  Intrinsic_triangulation(const TriangleMesh& tm, VertexPointMap vpm) {
    build(tm, vpm, CGAL::get_initialized_vertex_index_map(tm));
  }

  /// Same, with the internal vertex point map of `tm`.
  template <class TriangleMesh>
  explicit Intrinsic_triangulation(const TriangleMesh& tm) {
    build(tm, get(CGAL::vertex_point, tm), CGAL::get_initialized_vertex_index_map(tm));
  }

  /// Same, matching the face corners to `vertices(tm)` through the vertex
  /// index map `vim` (distinct indices; e.g. a user's `vertex_index_map`
  /// named parameter) instead of the mesh's own.
  template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
  Intrinsic_triangulation(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim) {
    build(tm, vpm, vim);
  }

  Intrinsic_triangulation(const Intrinsic_triangulation& other) { *this = other; }
  Intrinsic_triangulation& operator=(const Intrinsic_triangulation& other) {
    if (this == &other) return *this;
    m_mesh = other.m_mesh; // copies all properties
    m_length = m_mesh.template property_map<edge_descriptor, double>("e:ip_length").first;
    m_on_border = other.m_on_border;
    m_degree = other.m_degree;
    m_delaunay = other.m_delaunay;
    m_all_faces_valid = other.m_all_faces_valid;
    m_components = other.m_components;
    m_border_edges = other.m_border_edges;
    m_error = other.m_error;
    m_mollified = other.m_mollified;
    m_mollification_delta = other.m_mollification_delta;
    m_mollification_margin = other.m_mollification_margin;
    m_observers.clear(); // observers belong to one object
    return *this;
  }

  bool is_valid() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

  /// The connectivity (vertex points are the input positions).
  const Triangle_mesh& mesh() const { return m_mesh; }
  std::size_t number_of_vertices() const { return m_mesh.number_of_vertices(); }
  std::size_t number_of_edges() const { return m_mesh.number_of_edges(); }
  std::size_t number_of_faces() const { return m_mesh.number_of_faces(); }

  /// Intrinsic edge lengths as a property map (read-only use intended).
  Edge_length_map edge_length_map() const { return m_length; }
  double length(edge_descriptor e) const { return m_length[e]; }
  double length(halfedge_descriptor h) const { return m_length[m_mesh.edge(h)]; }

  bool is_border(edge_descriptor e) const { return m_mesh.is_border(e); }
  bool is_border(vertex_descriptor v) const { return m_on_border[v.idx()]; }
  /// Number of border edges (flips never change them).
  std::size_t number_of_border_edges() const {
    if (m_border_edges != not_counted) return m_border_edges;
    std::size_t n = 0; // (construction stopped early: invalid input)
    for (edge_descriptor e : m_mesh.edges())
      n += m_mesh.is_border(e) ? 1 : 0;
    return n;
  }
  std::size_t degree(vertex_descriptor v) const { return m_degree[v.idx()]; }
  /// Number of connected components (of the vertices used by faces; flips
  /// never change it). The optimizers need 1: a component without the
  /// boundary loop, or without pinned vertices, has no defined map.
  std::size_t number_of_connected_components() const { return m_components; }

  /// Lengths (|h|, |next(h)|, |next(next(h))|) of the face of `h`.
  std::array<double, 3> face_lengths(halfedge_descriptor h) const {
    // (prev(h) is next(next(h)) in a triangle; read beside next(h), not after it)
    return {length(h), length(m_mesh.next(h)), length(m_mesh.prev(h))};
  }

  /// Planar layout of `face(h)` with `source(h)` at the origin and `target(h)`
  /// on the positive x axis (see internal::layout_triangle()).
  internal::Triangle_layout layout(halfedge_descriptor h) const {
    const std::array<double, 3> L = face_lengths(h);
    return internal::layout_triangle(L[0], L[1], L[2]);
  }

  /// Intrinsic area of a face (Kahan's Heron formula).
  double area(face_descriptor f) const {
    const std::array<double, 3> L = face_lengths(m_mesh.halfedge(f));
    return internal::triangle_area(L[0], L[1], L[2]);
  }
  double total_area() const {
    double a = 0;
    for (face_descriptor f : m_mesh.faces())
      a += area(f);
    return a;
  }

  /// Angle of `face(h)` at the corner opposite `h` (0 for a border halfedge).
  double opposite_angle(halfedge_descriptor h) const {
    if (m_mesh.is_border(h)) return 0.0;
    const std::array<double, 3> L = face_lengths(h);
    return internal::angle_opposite(L[0], L[1], L[2]);
  }
  /// Cotangent of the angle opposite `h` in `face(h)` (0 for a border halfedge).
  double cotan(halfedge_descriptor h) const {
    if (m_mesh.is_border(h)) return 0.0;
    const std::array<double, 3> L = face_lengths(h);
    return internal::cotan_opposite(L[0], L[1], L[2]);
  }
  /// The cotan-Laplace weight ½(cot α + cot β) of an edge.
  double cotan_weight(edge_descriptor e) const {
    const halfedge_descriptor h = m_mesh.halfedge(e);
    return 0.5 * (cotan(h) + cotan(m_mesh.opposite(h)));
  }

  /// Whether every face satisfies the strict triangle inequality (exactly).
  bool has_valid_triangles(face_descriptor* bad = nullptr) const {
    for (face_descriptor f : m_mesh.faces()) {
      const std::array<double, 3> L = face_lengths(m_mesh.halfedge(f));
      if (!is_valid_triangle(L[0], L[1], L[2])) {
        if (bad) *bad = f;
        return false;
      }
    }
    return true;
  }

  /// The default relative margin of `mollify()`: Sharp & Crane's 1e-6 of the
  /// mean edge length.
  static constexpr double default_mollification_margin = 1e-6;

  /// Intrinsic mollification (N. Sharp, K. Crane, "A Laplacian for
  /// nonmanifold triangle meshes", SGP 2020, Sec. 4.5): adds the smallest
  /// δ ≥ 0 to every edge length such that every face satisfies the triangle
  /// inequality with margin ε, l_ij + l_jk − l_ki ≥ ε at every corner, with
  /// ε = `relative_margin` × the mean edge length; δ = max(0, max over
  /// corners of ε − l_ij − l_jk + l_ki). Zero-length edges and zero-area
  /// faces of the input then become small valid triangles, and every energy,
  /// flip and the common subdivision run on the result; faces that already
  /// had the margin change by δ relative to their size (δ = 0 when all do:
  /// nothing changes). When rounding of l + δ would still leave a triangle
  /// without a strict triangle inequality (edges longer than ~1e10 × the
  /// mean), δ is doubled until none does. Call it before any flip: the lengths of
  /// flipped edges are not re-derived. Returns δ; on a triangulation whose
  /// edges all have zero length (nothing to measure the margin against) or
  /// with a non-finite or non-positive `relative_margin`, `is_valid()`
  /// becomes false and `error()` says why. Calling it again does nothing.
  double mollify(double relative_margin = default_mollification_margin) {
    if (!is_valid() || m_mollified) return m_mollification_delta;
    if (!(relative_margin > 0) || !std::isfinite(relative_margin)) {
      m_error = "mollification margin must be a finite number > 0, got " +
                std::to_string(relative_margin);
      return 0.0;
    }
    double sum = 0;
    for (edge_descriptor e : m_mesh.edges())
      sum += m_length[e];
    const double mean = m_mesh.number_of_edges() ? sum / double(m_mesh.number_of_edges()) : 0.0;
    if (!(mean > 0) || !std::isfinite(mean)) {
      m_error = "cannot mollify: the mean edge length is " + std::to_string(mean) +
                " (every edge has zero length)";
      return 0.0;
    }
    const double eps = relative_margin * mean;
    double delta = 0;
    for (face_descriptor f : m_mesh.faces()) {
      const std::array<double, 3> L = face_lengths(m_mesh.halfedge(f));
      for (int c = 0; c < 3; ++c)
        // (the excess first: exactly 0 for a zero-length edge, so that δ = ε)
        delta = (std::max)(delta, eps - (L[c] + L[(c + 1) % 3] - L[(c + 2) % 3]));
    }
    m_mollified = true;
    m_mollification_margin = eps;
    if (delta > 0) {
      std::vector<double> original(m_mesh.number_of_edges());
      for (edge_descriptor e : m_mesh.edges())
        original[e.idx()] = m_length[e];
      for (int attempt = 0;; ++attempt) {
        for (edge_descriptor e : m_mesh.edges())
          m_length[e] = original[e.idx()] + delta;
        face_descriptor bad;
        if (has_valid_triangles(&bad)) break;
        if (attempt == 63 || !std::isfinite(2 * delta)) {
          m_error = "mollification failed: face " + std::to_string(bad.idx()) +
                    " violates the triangle inequality after adding " + std::to_string(delta) +
                    " to every edge";
          return delta;
        }
        delta *= 2;
      }
      m_delaunay.assign(m_mesh.number_of_edges(), unknown_sign);
      m_all_faces_valid = 1;
    }
    m_mollification_delta = delta;
    return delta;
  }
  /// Whether `mollify()` ran on this triangulation (or the one it was copied from).
  bool is_mollified() const { return m_mollified; }
  /// The δ added to every edge by `mollify()` (0 if none or not mollified).
  double mollification_delta() const { return m_mollification_delta; }
  /// The absolute margin ε of `mollify()` (0 if not mollified).
  double mollification_margin() const { return m_mollification_margin; }

  /// The diamond of an interior edge (precondition: `!is_border(e)`).
  Diamond diamond(edge_descriptor e) const {
    CGAL_precondition(!m_mesh.is_border(e));
    Diamond d;
    d.h = m_mesh.halfedge(e);
    // prev() instead of next(next()): the same halfedge in a triangle, read
    // beside next() rather than after it (a shorter chain of dependent loads)
    const halfedge_descriptor n = m_mesh.next(d.h), nn = m_mesh.prev(d.h);
    const halfedge_descriptor o = m_mesh.opposite(d.h), on = m_mesh.next(o), onn = m_mesh.prev(o);
    d.i = m_mesh.source(d.h);
    d.j = m_mesh.target(d.h);
    d.k = m_mesh.target(n);
    d.l = m_mesh.target(on);
    d.l_ij = length(d.h);
    d.l_jk = length(n);
    d.l_ki = length(nn);
    d.l_il = length(on);
    d.l_lj = length(onn);
    return d;
  }

  /// Exact local Delaunay test (cot α + cot β ≥ 0); border edges are Delaunay.
  bool is_locally_delaunay(edge_descriptor e) const { return delaunay_sign(e) != CGAL::NEGATIVE; }

  /// Exact sign of cot α + cot β of an interior edge (see the free function
  /// `delaunay_sign()`); `CGAL::POSITIVE` for a border edge. Uses the cached
  /// sign when `cached_delaunay_sign()` has stored it since the edge's
  /// diamond last changed.
  CGAL::Sign delaunay_sign(edge_descriptor e) const {
    if (e.idx() < m_delaunay.size() && m_delaunay[e.idx()] != unknown_sign)
      return static_cast<CGAL::Sign>(m_delaunay[e.idx()]);
    return compute_delaunay_sign(e);
  }
  /// Same, and stores the sign: a flip forgets the signs of the five edges
  /// of its diamond (the only edges whose diamonds it changes), so repeated
  /// tests of unchanged edges (e.g. a flip pass after Delaunay flipping)
  /// cost a load.
  CGAL::Sign cached_delaunay_sign(edge_descriptor e) {
    if (e.idx() >= m_delaunay.size()) return compute_delaunay_sign(e); // invalid input
    signed char& c = m_delaunay[e.idx()];
    if (c == unknown_sign) {
      if (m_all_faces_valid < 0) m_all_faces_valid = has_valid_triangles() ? 1 : 0;
      c = static_cast<signed char>(compute_delaunay_sign(e));
    }
    return static_cast<CGAL::Sign>(c);
  }

  /// Whether some edge is not locally Delaunay (`delaunay_sign()` negative):
  /// after Delaunay flipping, which leaves every sign cached, a scan of one
  /// byte per edge. Signs not cached are computed and cached.
  bool has_non_Delaunay_edge() {
    // (the cached byte read here directly: through cached_delaunay_sign() and
    // the edge range the scan costs twice as much; benchmark/README.md,
    // section "Flip pass: the Delaunay prefilter")
    const std::size_t ne = m_mesh.number_of_edges();
    const signed char negative = static_cast<signed char>(CGAL::NEGATIVE);
    for (std::size_t e = 0; e < ne; ++e) {
      const signed char c = e < m_delaunay.size() ? m_delaunay[e] : unknown_sign;
      if (c == negative) return true;
      if (c == unknown_sign && cached_delaunay_sign(edge_descriptor(e)) == CGAL::NEGATIVE)
        return true;
    }
    return false;
  }

  /// Whether `e` may be flipped so that the triangulation stays a simple,
  /// planar triangulation of the same disk: interior edge, exact strict
  /// intrinsic convexity, `k != l`, `kl` not already an edge, interior
  /// endpoints keep degree ≥ 3 and boundary endpoints ≥ 2, and both new
  /// triangles, with the new length as it will be stored, satisfy the strict
  /// triangle inequality (exactly). Nothing changes.
  Flip_status check_flip(edge_descriptor e) const {
    if (m_mesh.is_border(e)) return Flip_status::BOUNDARY_EDGE;
    return check_flip(diamond(e));
  }
  Flip_status check_flip(const Diamond& d) const {
    double new_length;
    return check_flip(d, new_length);
  }
  /// Same as `check_flip(d)`; when the status is `OK`, `new_length` receives
  /// `flipped_length(d)` (computed once, for `flip(d, new_length)`).
  Flip_status check_flip(const Diamond& d, double& new_length) const {
    return check_flip_impl(d, new_length, true);
  }
  /// Same as `check_flip(d, new_length)` for the diamond of an edge that is
  /// not locally Delaunay (precondition: `delaunay_sign() == CGAL::NEGATIVE`).
  /// Such a diamond is strictly convex, so that test is skipped: with α, β
  /// the angles opposite ij, the angles at i and j sum to 2π − (α + β) < π.
  Flip_status check_flip_non_Delaunay(const Diamond& d, double& new_length) const {
    CGAL_precondition(CGAL::Intrinsic_parameterization::delaunay_sign(
                          d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj) == CGAL::NEGATIVE);
    return check_flip_impl(d, new_length, false);
  }
  /// Whether both triangles of the flipped diamond, with the new length `n`,
  /// satisfy the strict triangle inequality (exactly).
  static bool flipped_triangles_are_valid(const Diamond& d, double n) {
    return is_valid_triangle(n, d.l_lj, d.l_jk) && is_valid_triangle(n, d.l_ki, d.l_il);
  }
  /// Same as `check_flip(d)`, when the caller has computed `flipped_length(d)`.
  Flip_status check_flip_with_length(const Diamond& d, double flipped) const {
    const Flip_status s = check_flip_before_length(d);
    if (s != Flip_status::OK) return s;
    return flipped_triangles_are_valid(d, flipped) ? Flip_status::OK
                                                   : Flip_status::DEGENERATE_RESULT;
  }

  /// Whether `u` and `v` are joined by an edge (walks around the one of
  /// lower degree, both ways at once from its first halfedge until the two
  /// walks meet: the walk is a chain of dependent loads, and two chains of
  /// half the length overlap their memory waits).
  bool are_adjacent(vertex_descriptor u, vertex_descriptor v) const {
    if (m_degree[v.idx()] < m_degree[u.idx()]) std::swap(u, v);
    const std::size_t d = m_degree[u.idx()];           // = halfedges ending at u
    if (d == 0) return false;                          // isolated vertex
    halfedge_descriptor a = m_mesh.halfedge(u), b = a; // end at u
    if (m_mesh.source(a) == v) return true;
    // positions 1, 2, ... counterclockwise for a, d - 1, d - 2, ... for b
    std::size_t pa = 1, pb = d - 1;
    for (; pa < pb; ++pa, --pb) {
      a = m_mesh.opposite(m_mesh.next(a));
      b = m_mesh.prev(m_mesh.opposite(b));
      if (m_mesh.source(a) == v || m_mesh.source(b) == v) return true;
    }
    return pa == pb && m_mesh.source(m_mesh.opposite(m_mesh.next(a))) == v;
  }

  /// Length the edge would have after a flip (precondition: strictly convex
  /// diamond), the other diagonal of the unfolded diamond, computed in long
  /// double and rounded once. Defined answers at the limits of `double`:
  /// a diagonal above the largest double is +inf, and a non-finite length
  /// never enters the triangulation: `flipped_triangles_are_valid()` and so
  /// `check_flip()` refuse it (`Flip_status::DEGENERATE_RESULT`). After an
  /// accepted flip the two new triangles satisfy the strict triangle
  /// inequality exactly with the stored (rounded) length; the new diamond is
  /// strictly convex, and its edge Delaunay when the old one was not, in
  /// exact arithmetic on the unrounded length, but the exact tests on the
  /// stored length may disagree for diamonds within rounding of degeneracy
  /// or cocircularity. Callers re-test rather than assume (the flip pass
  /// re-evaluates every candidate; the Delaunay flipping counts such
  /// "rounding ties" and caps its flips). Subnormal lengths are valid
  /// lengths: the entry points run with flush-to-zero and
  /// denormals-are-zero off (internal/float_environment.h).
  static double flipped_length(const Diamond& d) {
    return internal::flipped_diagonal_length(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj);
  }
  double flipped_length(edge_descriptor e) const { return flipped_length(diamond(e)); }

  /// The diamond the edge of `d` would have after a flip giving it
  /// `new_length`: edge k->l, with (i, j, k, l) of the result being
  /// (k, l, j, i). Nothing changes in the triangulation.
  static Diamond flipped_diamond(const Diamond& d, double new_length) {
    Diamond f;
    f.h = d.h;
    f.i = d.k;
    f.j = d.l;
    f.k = d.j;
    f.l = d.i;
    f.l_ij = new_length;
    f.l_jk = d.l_lj;
    f.l_ki = d.l_jk;
    f.l_il = d.l_ki;
    f.l_lj = d.l_il;
    return f;
  }

  /// Flips `e` (precondition: `check_flip(e) == Flip_status::OK`) and returns
  /// its halfedge, now `k->l`. Observers are notified before and after.
  halfedge_descriptor flip(edge_descriptor e) {
    const Diamond d = diamond(e);
    return flip(d, flipped_length(d));
  }
  /// Flips the edge of the diamond `d` (taken from the current triangulation)
  /// and gives it the length `new_length` computed by the caller.
  halfedge_descriptor flip(const Diamond& d, double new_length) {
    CGAL_precondition(check_flip(d) == Flip_status::OK);
    for (Flip_observer* o : m_observers)
      o->before_flip(*this, d.h);
    const halfedge_descriptor o = m_mesh.opposite(d.h);
    for (halfedge_descriptor g :
         {d.h, m_mesh.next(d.h), m_mesh.prev(d.h), m_mesh.next(o), m_mesh.prev(o)})
      if (m_mesh.edge(g).idx() < m_delaunay.size()) m_delaunay[m_mesh.edge(g).idx()] = unknown_sign;
    CGAL::Euler::flip_edge(d.h, m_mesh);
    m_length[m_mesh.edge(d.h)] = new_length;
    --m_degree[d.i.idx()];
    --m_degree[d.j.idx()];
    ++m_degree[d.k.idx()];
    ++m_degree[d.l.idx()];
    for (Flip_observer* o : m_observers)
      o->after_flip(*this, d.h);
    return d.h;
  }

  /// Same, when the caller has computed `new_edge_sign`, the exact
  /// `delaunay_sign()` of the new edge (of the five lengths of
  /// `flipped_diamond(d, new_length)`): it is cached for the new edge.
  halfedge_descriptor flip(const Diamond& d, double new_length, CGAL::Sign new_edge_sign) {
    const halfedge_descriptor h = flip(d, new_length);
    const std::size_t e = m_mesh.edge(h).idx();
    if (e < m_delaunay.size()) m_delaunay[e] = static_cast<signed char>(new_edge_sign);
    return h;
  }

  /// Flips `e` when `check_flip(e)` allows it; returns the status.
  Flip_status flip_if_possible(edge_descriptor e) {
    if (m_mesh.is_border(e)) return Flip_status::BOUNDARY_EDGE;
    const Diamond d = diamond(e);
    const Flip_status s = check_flip(d);
    if (s == Flip_status::OK) flip(d, flipped_length(d));
    return s;
  }

  void add_observer(Flip_observer* o) { m_observers.push_back(o); }
  void remove_observer(Flip_observer* o) {
    m_observers.erase(std::remove(m_observers.begin(), m_observers.end(), o), m_observers.end());
  }

  /// Vertex with index `i` (vertex i <-> i-th input vertex).
  vertex_descriptor vertex(std::size_t i) const { return vertex_descriptor(i); }

 private:
  Flip_status check_flip_impl(const Diamond& d, double& new_length, bool test_convexity) const {
    // The length (defined for any diamond) first: its arithmetic then runs
    // while the adjacency walk waits for memory, instead of after it.
    const double n = flipped_length(d);
    const Flip_status s = check_flip_before_length(d, test_convexity);
    if (s != Flip_status::OK) return s;
    if (!flipped_triangles_are_valid(d, n)) return Flip_status::DEGENERATE_RESULT;
    new_length = n;
    return Flip_status::OK;
  }

  // check_flip()'s tests that do not need the new length, in its order
  // (the convexity test only with `test_convexity`)
  Flip_status check_flip_before_length(const Diamond& d, bool test_convexity = true) const {
    if (d.k == d.l) return Flip_status::SAME_OPPOSITE_VERTEX;
    if (test_convexity && !is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj))
      return Flip_status::NOT_CONVEX;
    if (degree(d.i) <= (is_border(d.i) ? 2u : 3u) || degree(d.j) <= (is_border(d.j) ? 2u : 3u))
      return Flip_status::DEGREE_TOO_LOW;
    if (are_adjacent(d.k, d.l)) return Flip_status::EDGE_EXISTS;
    return Flip_status::OK;
  }

  CGAL::Sign compute_delaunay_sign(edge_descriptor e) const {
    if (m_mesh.is_border(e)) return CGAL::POSITIVE;
    const Diamond d = diamond(e);
    return m_all_faces_valid == 1
               ? delaunay_sign_of_valid_triangles(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj)
               : CGAL::Intrinsic_parameterization::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il,
                                                                 d.l_lj);
  }

  template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
  void build(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim) {
    const internal::Default_subnormals_guard ieee_subnormals; // (internal/float_environment.h)
    typedef typename boost::property_traits<VertexPointMap>::value_type In_point;
    typedef typename CGAL::Kernel_traits<In_point>::Kernel In_kernel;
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor in_vertex;
    typedef typename boost::graph_traits<TriangleMesh>::face_descriptor in_face;
    CGAL::Cartesian_converter<In_kernel, GeomTraits> to_here;

    m_length = m_mesh.template add_property_map<edge_descriptor, double>("e:ip_length", 0.0).first;
    std::vector<in_vertex> in_vertices;
    for (in_vertex v : vertices(tm))
      in_vertices.push_back(v);
    const std::size_t nv = in_vertices.size();
    m_mesh.reserve(nv, 3 * num_faces(tm) / 2 + nv, num_faces(tm));
    // vertex -> position in vertices(tm): through the index map into a
    // vector when its indices are distinct, else a std::map
    std::vector<std::size_t> slot;
    bool by_index = true;
    for (std::size_t i = 0; i < nv && by_index; ++i) {
      const std::size_t k = static_cast<std::size_t>(get(vim, in_vertices[i]));
      if (k >= 4 * nv + 16) {
        by_index = false;
        break;
      }
      if (k >= slot.size()) slot.resize(k + 1, nv);
      if (slot[k] != nv) by_index = false; // not distinct
      slot[k] = i;
    }
    std::map<in_vertex, std::size_t> index;
    if (!by_index)
      for (std::size_t i = 0; i < nv; ++i)
        index.emplace(in_vertices[i], i);
    auto position = [&](in_vertex v) -> std::size_t {
      if (by_index) {
        const std::size_t k = static_cast<std::size_t>(get(vim, v));
        return k < slot.size() ? slot[k] : nv;
      }
      const auto it = index.find(v);
      return it == index.end() ? nv : it->second;
    };
    for (std::size_t i = 0; i < nv; ++i)
      m_mesh.add_vertex(to_here(get(vpm, in_vertices[i])));
    std::vector<vertex_descriptor> corners;
    std::size_t face_count = 0;
    for (in_face f : faces(tm)) {
      corners.clear();
      for (in_vertex v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
        const std::size_t i = position(v);
        if (i >= nv) {
          m_error = "face " + std::to_string(face_count) + " has a vertex outside vertices()";
          return;
        }
        corners.push_back(vertex_descriptor(static_cast<typename Triangle_mesh::size_type>(i)));
      }
      if (corners.size() != 3) {
        m_error = "face " + std::to_string(face_count) + " is not a triangle";
        return;
      }
      if (m_mesh.add_face(corners) == Triangle_mesh::null_face()) {
        m_error = "face " + std::to_string(face_count) +
                  " could not be added (non-manifold or inconsistently oriented input)";
        return;
      }
      ++face_count;
    }
    for (edge_descriptor e : m_mesh.edges()) {
      const halfedge_descriptor h = m_mesh.halfedge(e);
      const vertex_descriptor a = m_mesh.source(h), b = m_mesh.target(h);
      const double d2 = CGAL::to_double(
          CGAL::squared_distance(get(vpm, in_vertices[a.idx()]), get(vpm, in_vertices[b.idx()])));
      m_length[e] = std::sqrt(d2);
      if (!std::isfinite(m_length[e])) {
        m_error = "edge " + std::to_string(e.idx()) + " (vertices " + std::to_string(a.idx()) +
                  ", " + std::to_string(b.idx()) +
                  ") has a non-finite length (non-finite or overflowing coordinates)";
        return;
      }
    }
    // degrees and border flags in one sweep over the halfedges (each
    // halfedge ends at one vertex; a border halfedge marks its target)
    m_delaunay.assign(m_mesh.number_of_edges(), unknown_sign);
    m_on_border.assign(nv, false);
    m_degree.assign(nv, 0);
    m_border_edges = 0;
    for (halfedge_descriptor h : m_mesh.halfedges()) {
      const std::size_t t = m_mesh.target(h).idx();
      ++m_degree[t];
      if (m_mesh.is_border(h)) {
        m_on_border[t] = true;
        ++m_border_edges; // (one border halfedge per border edge)
      }
    }
    // connected components of the vertices used by faces (Boost's union-find
    // over the edges); flips never change them
    std::vector<std::size_t> rank(nv, 0), parent(nv);
    boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
    for (std::size_t v = 0; v < nv; ++v)
      sets.make_set(v);
    for (edge_descriptor e : m_mesh.edges())
      sets.union_set(std::size_t(m_mesh.source(m_mesh.halfedge(e)).idx()),
                     std::size_t(m_mesh.target(m_mesh.halfedge(e)).idx()));
    m_components = 0;
    for (std::size_t v = 0; v < nv; ++v)
      if (m_degree[v] > 0 && sets.find_set(v) == v) ++m_components;
  }

  Triangle_mesh m_mesh;
  Edge_length_map m_length;
  std::vector<bool> m_on_border;
  std::vector<std::size_t> m_degree;
  // cached `delaunay_sign()` per edge index, `unknown_sign` when not known
  std::vector<signed char> m_delaunay;
  static constexpr signed char unknown_sign = 2;
  // Whether every face satisfies the strict triangle inequality (-1: not
  // known yet; found by the first `cached_delaunay_sign()`). Flips keep it:
  // they need a strictly convex diamond (two valid triangles) and make two
  // valid ones (`check_flip()`), so Delaunay signs then skip that test.
  signed char m_all_faces_valid = -1;
  std::size_t m_components = 0;
  static constexpr std::size_t not_counted = static_cast<std::size_t>(-1);
  std::size_t m_border_edges = not_counted; // counted by build()
  bool m_mollified = false;
  double m_mollification_delta = 0, m_mollification_margin = 0;
  std::string m_error;
  std::vector<Flip_observer*> m_observers;
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTRINSIC_TRIANGULATION_H
