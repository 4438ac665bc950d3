// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Normal coordinates (Gillespie, Sharp & Crane 2021, "Integer coordinates for
// intrinsic geometry processing") of a flip-only intrinsic triangulation: per
// intrinsic edge the number of input edges crossing it (-1 when it is an
// input edge), per intrinsic halfedge its "roundabout", the CCW index of the
// first input halfedge at or after it around its source. They are a
// Flip_observer and are updated exactly, in O(1) integer arithmetic, by every
// flip, so the combinatorics of the common subdivision (Common_subdivision.h)
// never depend on floating-point tracing. The formulas are those of
// design/normal_coordinates.md; test_normal_coordinates.cpp checks them
// against a brute-force model of the input-edge arcs through a diamond.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_NORMAL_COORDINATES_H
#define CGAL_INTRINSIC_PARAMETERIZATION_NORMAL_COORDINATES_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

/// Arcs of input edges inside one intrinsic triangle (v0, v1, v2) whose sides
/// s0 = v0v1, s1 = v1v2, s2 = v2v0 are crossed n0, n1, n2 ≥ 0 times (an
/// input-edge side counts 0). `fan[i]`: arcs that start at corner v_i and
/// cross the opposite side (at most one corner has fans); `cut[i]`: arcs that
/// cut corner v_i (cross both sides at v_i).
struct Corner_counts {
  int fan[3];
  int cut[3];
};

/// Corner counts from the three crossing numbers (negative values count as
/// 0). Returns false when the numbers are not those of any arc system: the
/// sum minus the fans is odd (then `cc` is unspecified).
inline bool corner_counts(int n0, int n1, int n2, Corner_counts& cc) {
  n0 = (std::max)(n0, 0);
  n1 = (std::max)(n1, 0);
  n2 = (std::max)(n2, 0);
  // corner v0 is opposite s1, v1 opposite s2, v2 opposite s0
  cc.fan[0] = (std::max)(0, n1 - n0 - n2);
  cc.fan[1] = (std::max)(0, n2 - n0 - n1);
  cc.fan[2] = (std::max)(0, n0 - n1 - n2);
  const int c0 = (std::max)(0, n0 + n2 - n1) - cc.fan[1] - cc.fan[2];
  const int c1 = (std::max)(0, n0 + n1 - n2) - cc.fan[0] - cc.fan[2];
  const int c2 = (std::max)(0, n1 + n2 - n0) - cc.fan[0] - cc.fan[1];
  cc.cut[0] = c0 / 2;
  cc.cut[1] = c1 / 2;
  cc.cut[2] = c2 / 2;
  return (c0 % 2 == 0) && (c1 % 2 == 0) && (c2 % 2 == 0) && c0 >= 0 && c1 >= 0 && c2 >= 0;
}

/// Normal coordinates of the new edge of a flip.
struct Flipped_normal_coordinates {
  int n_kl;         ///< crossings of the new edge kl (-1: kl is an input edge)
  std::size_t r_kl; ///< roundabout of k->l
  std::size_t r_lk; ///< roundabout of l->k
  bool consistent;  ///< false if the input numbers are not those of an arc system
};

/// The flip update of normal_coordinates.md. Diamond of the edge ij with
/// T1 = (i, j, k) and T2 = (j, i, l); `n_*` are the crossing numbers before
/// the flip (-1: input edge), `r_ki`, `r_lj` the roundabouts of k->i and
/// l->j, `d_k`, `d_l` the input degrees of k and l.
inline Flipped_normal_coordinates flipped_normal_coordinates(int n_ij, int n_jk, int n_ki, int n_il,
                                                             int n_lj, std::size_t r_ki,
                                                             std::size_t r_lj, std::size_t d_k,
                                                             std::size_t d_l) {
  Flipped_normal_coordinates res;
  Corner_counts t1, t2;
  // T1 = (i, j, k): corners 0 = i, 1 = j, 2 = k; T2 = (j, i, l): 0 = j, 1 = i, 2 = l
  const bool ok1 = corner_counts(n_ij, n_jk, n_ki, t1);
  const bool ok2 = corner_counts(n_ij, n_il, n_lj, t2);
  const int ci1 = t1.cut[0], cj1 = t1.cut[1], ck1 = t1.cut[2];
  const int ei1 = t1.fan[0], ej1 = t1.fan[1], ek1 = t1.fan[2];
  const int cj2 = t2.cut[0], ci2 = t2.cut[1], cl2 = t2.cut[2];
  const int ej2 = t2.fan[0], ei2 = t2.fan[1], el2 = t2.fan[2];
  // Arcs through ij pair up slot by slot; (|ci1-ci2| + |cj1-cj2| - ek1 - el2)/2
  // counts the arcs entering at one side of k and leaving at one side of l,
  // and is -1 exactly when one fan from k meets one fan from l (kl is an
  // input edge; then every other term is 0).
  const int twice = std::abs(ci1 - ci2) + std::abs(cj1 - cj2) - ek1 - el2;
  res.n_kl = ck1 + cl2 + ei1 + ej1 + ei2 + ej2 + twice / 2 + (n_ij == -1 ? 1 : 0);
  res.consistent = ok1 && ok2 && (twice % 2 == 0) && res.n_kl >= -1 && d_k > 0 && d_l > 0;
  const int nkl = (std::max)(res.n_kl, 0);
  const int pil = (std::max)(n_il, 0), pki = (std::max)(n_ki, 0);
  const int pjk = (std::max)(n_jk, 0), plj = (std::max)(n_lj, 0);
  // CCW at k: k->i, k->l, k->j; the fans from k in (l, k, i) lie between k->i and k->l
  const std::size_t fan_k = static_cast<std::size_t>((std::max)(0, pil - pki - nkl));
  const std::size_t fan_l = static_cast<std::size_t>((std::max)(0, pjk - plj - nkl));
  res.r_kl = d_k ? (r_ki + (n_ki == -1 ? 1 : 0) + fan_k) % d_k : 0;
  res.r_lk = d_l ? (r_lj + (n_lj == -1 ? 1 : 0) + fan_l) % d_l : 0;
  return res;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationRef
/// Normal coordinates of an `Intrinsic_triangulation` with respect to the
/// input mesh it was built from, kept exact through flips.
///
/// - `n(e)`: the number of input edges crossing the intrinsic edge `e`, or −1
///   when `e` coincides with an input edge (initially −1 everywhere);
/// - `roundabout(h)`: the index, in the counterclockwise order of the input
///   halfedges leaving `source(h)`, of the first input halfedge at or after
///   `h` (at a boundary vertex index 0 is the outgoing border edge whose face
///   is interior, so that the CCW sweep covers the faces);
/// - the input connectivity itself (captured at construction): for each
///   vertex its input halfedges in CCW order with their targets, edges and
///   faces, the corners of each input face and the endpoints of each input
///   edge.
///
/// The object registers itself as a `Flip_observer` of the triangulation
/// given to the constructor and unregisters in its destructor; it is neither
/// copyable nor movable. It must be constructed *before* the first flip: the
/// triangulation's connectivity at that time is taken as the input mesh
/// (`Common_subdivision` verifies it against the actual input mesh).
///
/// \tparam GeomTraits the geometric traits of the triangulation.
template <class GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Normal_coordinates : public Intrinsic_triangulation<GeomTraits>::Flip_observer {
 public:
  typedef Intrinsic_triangulation<GeomTraits> Triangulation;
  typedef typename Triangulation::Triangle_mesh Triangle_mesh;
  typedef typename Triangulation::vertex_descriptor vertex_descriptor;
  typedef typename Triangulation::halfedge_descriptor halfedge_descriptor;
  typedef typename Triangulation::edge_descriptor edge_descriptor;
  typedef typename Triangulation::face_descriptor face_descriptor;

  /// "No such element" for input faces (border) and similar indices.
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

  /// An input halfedge: its target vertex, its input edge, the input face on
  /// its left (`npos` for a border halfedge) and the global id of its opposite.
  struct Input_halfedge {
    std::size_t target;
    std::size_t edge;
    std::size_t face;
    std::size_t opposite;
  };

  /// Captures the input connectivity from `tr` (which must not have been
  /// flipped yet), initialises all coordinates and attaches to `tr`.
  explicit Normal_coordinates(Triangulation& tr) : m_tr(&tr) {
    init();
    tr.add_observer(this);
  }
  ~Normal_coordinates() override {
    if (m_tr) m_tr->remove_observer(this);
  }
  Normal_coordinates(const Normal_coordinates&) = delete;
  Normal_coordinates& operator=(const Normal_coordinates&) = delete;

  /// False if the triangulation was invalid or a flip met inconsistent
  /// numbers (never expected; `error()` says what happened).
  bool is_valid() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

  const Triangulation& triangulation() const { return *m_tr; }

  /// Crossing number of an intrinsic edge (−1: it is an input edge).
  int n(edge_descriptor e) const { return m_n[e.idx()]; }
  int n(halfedge_descriptor h) const { return m_n[h.idx() / 2]; }
  /// max(n, 0).
  int crossings(edge_descriptor e) const { return (std::max)(m_n[e.idx()], 0); }
  int crossings(halfedge_descriptor h) const { return (std::max)(m_n[h.idx() / 2], 0); }
  /// Whether the intrinsic edge coincides with an input edge.
  bool is_input_edge(edge_descriptor e) const { return m_n[e.idx()] == -1; }
  /// Σ_e max(n_e, 0): the number of crossing vertices of the common subdivision.
  std::size_t total_crossings() const { return m_total; }

  /// Roundabout of an intrinsic halfedge, in [0, input_degree(source(h))).
  std::size_t roundabout(halfedge_descriptor h) const { return m_r[h.idx()]; }

  /// Corner counts of `face(h)` with corners (source(h), target(h), third
  /// vertex) (precondition: `h` is not a border halfedge). Returns false on
  /// inconsistent numbers.
  bool corner_counts(halfedge_descriptor h, internal::Corner_counts& cc) const {
    const Triangle_mesh& m = m_tr->mesh();
    // (prev(h) = next(next(h)) in a triangle, read along with next(h))
    return internal::corner_counts(n(h), n(m.next(h)), n(m.prev(h)), cc);
  }

  // --- input connectivity -------------------------------------------------
  std::size_t number_of_input_vertices() const { return m_in_offset.size() - 1; }
  std::size_t number_of_input_edges() const { return m_in_edge_count; }
  std::size_t number_of_input_faces() const { return m_in_face_vertices.size() / 3; }
  /// Number of input halfedges leaving vertex `v`.
  std::size_t input_degree(vertex_descriptor v) const {
    return m_in_offset[v.idx() + 1] - m_in_offset[v.idx()];
  }
  /// Global id of the input halfedge with CCW index `q` at `v`.
  std::size_t input_halfedge_id(vertex_descriptor v, std::size_t q) const {
    return m_in_offset[v.idx()] + q;
  }
  /// Source vertex index and CCW index of the input halfedge with global id `id`.
  std::size_t input_halfedge_source(std::size_t id) const {
    return static_cast<std::size_t>(std::upper_bound(m_in_offset.begin(), m_in_offset.end(), id) -
                                    m_in_offset.begin() - 1);
  }
  /// (returned by value: stored as 32-bit integers)
  Input_halfedge input_halfedge(std::size_t id) const {
    const Compact_halfedge& c = m_in_halfedges[id];
    return {c.target, c.edge, c.face == no_face32 ? npos : std::size_t(c.face), c.opposite};
  }
  std::size_t number_of_input_halfedges() const { return m_in_halfedges.size(); }
  /// Corner `c` (0, 1, 2) of input face `f`, counterclockwise.
  std::size_t input_face_vertex(std::size_t f, int c) const {
    return m_in_face_vertices[3 * f + c];
  }
  /// Endpoints of input edge `i` (input vertex indices, source < target).
  std::size_t input_edge_source(std::size_t i) const { return m_in_edge_vertices[2 * i]; }
  std::size_t input_edge_target(std::size_t i) const { return m_in_edge_vertices[2 * i + 1]; }
  /// \cond SKIP_IN_MANUAL
  // source, target of every input edge, contiguous (for copying)
  const std::uint32_t* input_edge_vertices_data() const { return m_in_edge_vertices.data(); }
  /// \endcond

  // --- Flip_observer --------------------------------------------------------
  void before_flip(const Triangulation& tr, halfedge_descriptor h) override {
    const Triangle_mesh& m = tr.mesh();
    const halfedge_descriptor hn = m.next(h), hp = m.next(hn); // j->k, k->i
    const halfedge_descriptor o = m.opposite(h);
    const halfedge_descriptor on = m.next(o), op = m.next(on); // i->l, l->j
    const vertex_descriptor k = m.target(hn), l = m.target(on);
    m_pending =
        internal::flipped_normal_coordinates(n(h), n(hn), n(hp), n(on), n(op), m_r[hp.idx()],
                                             m_r[op.idx()], input_degree(k), input_degree(l));
    m_pending_old = (std::max)(n(h), 0);
    m_pending_h = h;
  }
  void after_flip(const Triangulation& tr, halfedge_descriptor h) override {
    if (h != m_pending_h) { // a flip we did not see begin: recompute nothing, report
      if (m_error.empty()) m_error = "after_flip without before_flip";
      return;
    }
    if (!m_pending.consistent && m_error.empty())
      m_error = "inconsistent normal coordinates around edge " + std::to_string(h.idx() / 2) +
                " at a flip";
    m_n[h.idx() / 2] = m_pending.n_kl;
    m_r[h.idx()] = static_cast<std::uint32_t>(m_pending.r_kl);
    m_r[tr.mesh().opposite(h).idx()] = static_cast<std::uint32_t>(m_pending.r_lk);
    m_total = m_total - m_pending_old + static_cast<std::size_t>((std::max)(m_pending.n_kl, 0));
    m_pending_h = halfedge_descriptor();
  }

  /// Checks the invariants of the coordinates and returns an empty string or
  /// the first violation: per face the parity/consistency of the crossing
  /// numbers; roundabouts in range; around every vertex, consecutive
  /// roundabouts differ by the number of input halfedges in the sector
  /// between them and these add up to the input degree; an intrinsic
  /// halfedge with n = −1 points at an input halfedge with the same target;
  /// border edges are input edges.
  std::string check_invariants() const {
    const Triangle_mesh& m = m_tr->mesh();
    for (face_descriptor f : m.faces()) {
      internal::Corner_counts cc;
      if (!corner_counts(m.halfedge(f), cc))
        return "face " + std::to_string(f.idx()) + ": crossing numbers of no arc system";
    }
    for (edge_descriptor e : m.edges()) {
      if (m_n[e.idx()] < -1) return "edge " + std::to_string(e.idx()) + ": n < -1";
      if (m.is_border(e) && m_n[e.idx()] != -1)
        return "border edge " + std::to_string(e.idx()) + " is not an input edge";
    }
    for (vertex_descriptor v : m.vertices()) {
      const std::size_t d = input_degree(v);
      std::size_t sum = 0;
      for (halfedge_descriptor h : CGAL::halfedges_around_source(v, m)) {
        if (m_r[h.idx()] >= d)
          return "halfedge " + std::to_string(h.idx()) + ": roundabout out of range";
        if (n(h) == -1 &&
            m_in_halfedges[input_halfedge_id(v, m_r[h.idx()])].target != m.target(h).idx())
          return "halfedge " + std::to_string(h.idx()) +
                 ": input edge, but its roundabout names another input halfedge";
        if (m.is_border(h)) { // last CCW halfedge at a boundary vertex
          sum += 1;
          if (m_r[h.idx()] != d - 1)
            return "border halfedge " + std::to_string(h.idx()) + ": roundabout is not d - 1";
          continue;
        }
        internal::Corner_counts cc;
        corner_counts(h, cc);
        const std::size_t width = (n(h) == -1 ? 1u : 0u) + static_cast<std::size_t>(cc.fan[0]);
        sum += width;
        const halfedge_descriptor next_ccw = m.opposite(m.prev(h));
        if ((m_r[h.idx()] + width) % d != m_r[next_ccw.idx()])
          return "halfedge " + std::to_string(h.idx()) +
                 ": roundabout of the next CCW halfedge does not match the sector";
      }
      if (sum != d)
        return "vertex " + std::to_string(v.idx()) + ": sectors hold " + std::to_string(sum) +
               " input halfedges, input degree is " + std::to_string(d);
    }
    return std::string();
  }

 private:
  void init() {
    const Triangle_mesh& m = m_tr->mesh();
    if (!m_tr->is_valid()) {
      m_error = "invalid triangulation: " + m_tr->error();
    }
    m_n.assign(m.number_of_edges(), -1);
    m_r.assign(m.number_of_halfedges(), 0);
    m_total = 0;
    m_in_edge_count = m.number_of_edges();
    const std::size_t nv = m.number_of_vertices();
    m_in_offset.assign(nv + 1, 0);
    if (m.number_of_halfedges() >= no_face32 || m.number_of_faces() >= no_face32) {
      if (m_error.empty()) m_error = "the triangulation is too large for 32-bit indices";
      return;
    }
    m_in_halfedges.assign(m.number_of_halfedges(), Compact_halfedge{0, 0, no_face32, 0});
    std::vector<std::size_t> id_of(m.number_of_halfedges(), npos);
    std::size_t next_id = 0;
    for (vertex_descriptor v : m.vertices()) {
      m_in_offset[v.idx()] = static_cast<std::uint32_t>(next_id);
      if (m.is_isolated(v)) continue;
      // start: at a boundary vertex the outgoing halfedge whose opposite is border
      halfedge_descriptor start = m.opposite(m.halfedge(v));
      for (halfedge_descriptor h : CGAL::halfedges_around_source(v, m))
        if (m.is_border(m.opposite(h))) {
          start = h;
          break;
        }
      halfedge_descriptor h = start;
      std::size_t q = 0;
      do {
        m_r[h.idx()] = static_cast<std::uint32_t>(q++);
        id_of[h.idx()] = next_id;
        Compact_halfedge& ih = m_in_halfedges[next_id++];
        ih.target = m.target(h).idx();
        ih.edge = m.edge(h).idx();
        ih.face = m.is_border(h) ? no_face32 : m.face(h).idx();
        h = m.opposite(m.prev(h)); // next CCW around v
      } while (h != start && q <= m.number_of_halfedges());
    }
    m_in_offset[nv] = static_cast<std::uint32_t>(next_id);
    m_in_halfedges.resize(next_id);
    for (halfedge_descriptor h : m.halfedges())
      if (id_of[h.idx()] != npos && id_of[m.opposite(h).idx()] != npos)
        m_in_halfedges[id_of[h.idx()]].opposite =
            static_cast<std::uint32_t>(id_of[m.opposite(h).idx()]);
    m_in_edge_vertices.resize(2 * m.number_of_edges());
    for (edge_descriptor e : m.edges()) {
      const std::size_t a = m.source(m.halfedge(e)).idx(), b = m.target(m.halfedge(e)).idx();
      m_in_edge_vertices[2 * e.idx()] = static_cast<std::uint32_t>((std::min)(a, b));
      m_in_edge_vertices[2 * e.idx() + 1] = static_cast<std::uint32_t>((std::max)(a, b));
    }
    m_in_face_vertices.clear();
    m_in_face_vertices.reserve(3 * m.number_of_faces());
    for (face_descriptor f : m.faces())
      for (vertex_descriptor v : CGAL::vertices_around_face(m.halfedge(f), m))
        m_in_face_vertices.push_back(v.idx());
    if (m_in_face_vertices.size() != 3 * m.number_of_faces() && m_error.empty())
      m_error = "the triangulation has a non-triangular face";
  }

  Triangulation* m_tr;
  std::vector<int> m_n;
  // 32-bit storage (the public accessors return std::size_t): smaller, so
  // that the extraction's random accesses stay in cache
  struct Compact_halfedge {
    std::uint32_t target, edge, face, opposite;
  };
  static constexpr std::uint32_t no_face32 = (std::numeric_limits<std::uint32_t>::max)();
  std::vector<std::uint32_t> m_r;
  std::size_t m_total = 0;
  std::size_t m_in_edge_count = 0;
  std::vector<std::uint32_t> m_in_offset;
  std::vector<Compact_halfedge> m_in_halfedges;
  std::vector<std::uint32_t> m_in_face_vertices;
  std::vector<std::uint32_t> m_in_edge_vertices; // 2 per input edge
  std::string m_error;
  internal::Flipped_normal_coordinates m_pending{};
  std::size_t m_pending_old = 0;
  halfedge_descriptor m_pending_h;
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_NORMAL_COORDINATES_H
