// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The planar intrinsic Delaunay triangulation (paper Sec. 6): Lawson flipping
// of non-Delaunay edges, restricted to flips that keep the triangulation a
// simple planar triangulation of the disk (no self-loop, no duplicate edge,
// interior degrees ≥ 3). Because of the restriction the result need not be
// the intrinsic Delaunay triangulation; edges that stay non-Delaunay are
// reported as blocked.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_PLANAR_INTRINSIC_DELAUNAY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_PLANAR_INTRINSIC_DELAUNAY_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// What `make_planar_intrinsic_Delaunay()` did.
struct Delaunay_flip_statistics {
  std::size_t flips = 0;   ///< flips performed
  std::size_t blocked = 0; ///< non-Delaunay edges left because a flip would break simplicity
  std::size_t blocked_edge_exists = 0; ///< ... of which: the new edge already exists
  std::size_t blocked_degree = 0;      ///< ... of which: an endpoint's degree would be too low
  std::size_t rounding_ties =
      0;                       ///< non-Delaunay edges whose flipped edge would be non-Delaunay too:
                               ///< a cocircular quad whose rounded lengths make both diagonals
                               ///< fail the exact test; left unflipped (no endless flipping)
  std::size_t candidates = 0;  ///< edges popped from the queue
  bool hit_flip_limit = false; ///< stopped by `max_flips` (not expected in practice)
};

/// Flips non-Delaunay interior edges of `tr` (FIFO queue of all edges; after a
/// flip the four outer edges of the diamond are enqueued) while every flip is
/// admissible (`check_flip() == Flip_status::OK`) and the new edge passes the
/// Delaunay test too (see `rounding_ties`). The Delaunay test is exact on the
/// stored lengths; its signs stay cached in `tr` (see
/// `Intrinsic_triangulation::cached_delaunay_sign()`). `max_flips` (0: 50 ×
/// number of edges) guards against endless flipping on adversarial rounding;
/// hitting it is reported.
template <class GeomTraits>
Delaunay_flip_statistics make_planar_intrinsic_Delaunay(Intrinsic_triangulation<GeomTraits>& tr,
                                                        std::size_t max_flips = 0) {
  typedef Intrinsic_triangulation<GeomTraits> Tr;
  typedef typename Tr::edge_descriptor edge_descriptor;
  typedef typename Tr::halfedge_descriptor halfedge_descriptor;
  const auto& m = tr.mesh();
  if (max_flips == 0) max_flips = 50 * tr.number_of_edges() + 100;

  Delaunay_flip_statistics st;
  const std::size_t ne = m.number_of_edges();
  // FIFO of edges as a ring buffer: an edge is queued at most once at a time
  // (`queued`), so `ne` slots suffice and nothing is allocated per flip.
  std::vector<edge_descriptor> ring(ne + 1);
  std::size_t head = 0, tail = 0, size = 0;
  std::vector<char> queued(ne, 0);
  // Edges found non-Delaunay and left unflipped (blocked, rounding tie) when
  // last examined: the only candidates for the final statistics, since every
  // edge whose diamond changes is queued and examined again.
  std::vector<char> left(ne, 0);
  std::vector<edge_descriptor> left_list;
  auto enqueue = [&](edge_descriptor e) {
    queued[e.idx()] = 1;
    ring[tail] = e;
    if (++tail == ring.size()) tail = 0;
    ++size;
  };
  auto mark_left = [&](edge_descriptor e) {
    if (!left[e.idx()]) {
      left[e.idx()] = 1;
      left_list.push_back(e);
    }
  };
  for (edge_descriptor e : m.edges())
    if (!m.is_border(e)) enqueue(e);
  auto push = [&](halfedge_descriptor h) {
    const edge_descriptor e = m.edge(h);
    if (!queued[e.idx()] && !m.is_border(e)) enqueue(e);
  };
  // A blocked edge can become flippable when a flip elsewhere removes the
  // edge that blocked it or raises an endpoint's degree: when the queue runs
  // dry, blocked edges are swept back in until a sweep finds none.
  std::vector<edge_descriptor> blocked;
  for (;;) {
    while (size > 0) {
      const edge_descriptor e = ring[head];
      if (++head == ring.size()) head = 0;
      --size;
      queued[e.idx()] = 0;
      ++st.candidates;
      if (tr.cached_delaunay_sign(e) != CGAL::NEGATIVE) {
        left[e.idx()] = 0;
        continue;
      }
      mark_left(e);
      const typename Tr::Diamond d = tr.diamond(e);
      double new_length = 0;
      if (tr.check_flip_non_Delaunay(d, new_length) != Flip_status::OK) {
        blocked.push_back(e);
        continue;
      }
      if (st.flips == max_flips) {
        st.hit_flip_limit = true;
        break;
      }
      const typename Tr::Diamond f = Tr::flipped_diamond(d, new_length);
      // (both new triangles are valid: check_flip() tested them)
      const CGAL::Sign fs =
          delaunay_sign_of_valid_triangles(f.l_ij, f.l_jk, f.l_ki, f.l_il, f.l_lj);
      if (fs == CGAL::NEGATIVE) continue; // rounding tie
      const halfedge_descriptor h = tr.flip(d, new_length, fs);
      left[e.idx()] = 0; // Delaunay now (tested just above)
      ++st.flips;
      const halfedge_descriptor o = m.opposite(h);
      push(m.next(h));
      push(m.prev(h));
      push(m.next(o));
      push(m.prev(o));
    }
    if (st.hit_flip_limit) break;
    bool again = false;
    for (edge_descriptor e : blocked)
      if (tr.cached_delaunay_sign(e) == CGAL::NEGATIVE && tr.check_flip(e) == Flip_status::OK) {
        push(m.halfedge(e));
        again = true;
      }
    blocked.clear();
    if (!again) break;
  }
  // Final classification of the edges that are not locally Delaunay. After a
  // complete run these are among `left_list`; after hitting the flip limit
  // unexamined edges may be too, so every edge is checked.
  auto classify = [&](edge_descriptor e) {
    if (tr.cached_delaunay_sign(e) != CGAL::NEGATIVE) return;
    const typename Tr::Diamond d = tr.diamond(e);
    const Flip_status s = tr.check_flip(d);
    if (s == Flip_status::OK) {
      ++st.rounding_ties;
      return;
    }
    ++st.blocked;
    if (s == Flip_status::EDGE_EXISTS) ++st.blocked_edge_exists;
    if (s == Flip_status::DEGREE_TOO_LOW) ++st.blocked_degree;
  };
  if (st.hit_flip_limit) {
    for (edge_descriptor e : m.edges())
      classify(e);
  } else {
    for (edge_descriptor e : left_list)
      if (left[e.idx()]) classify(e);
  }
  return st;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_PLANAR_INTRINSIC_DELAUNAY_H
