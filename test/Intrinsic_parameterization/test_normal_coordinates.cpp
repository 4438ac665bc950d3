// Tests of the normal coordinates (Normal_coordinates.h):
//  1. the O(1) flip update against a brute-force model of the arcs of input
//     edges through a diamond (random non-crossing chord systems of a convex
//     quadrilateral: fans, corner cuts, arcs through opposite sides, input
//     edges on the diagonal or the sides), zero mismatches required;
//  2. on real meshes, after random admissible flips and after planar
//     Delaunay flipping, the coordinates equal those found by tracing every
//     input edge geometrically through the intrinsic triangulation (straight
//     rays in unfolded triangles, directions from signpost angles kept by an
//     independent observer), and the invariants of the coordinates hold.
#define BOOST_TEST_MODULE test_normal_coordinates
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>
#include <CGAL/Intrinsic_parameterization/planar_intrinsic_Delaunay.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/io.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "test_support.h"

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef IP::Intrinsic_triangulation<> Tr;
typedef IP::Normal_coordinates<> NC;
typedef Tr::halfedge_descriptor halfedge_descriptor;
typedef Tr::edge_descriptor edge_descriptor;
typedef Tr::vertex_descriptor vertex_descriptor;

namespace {

// ---------------------------------------------------------------------------
// 1. Brute-force arc model of a diamond.
//
// The diamond (i, l, j, k) is a convex quadrilateral, counterclockwise, with
// T1 = (i, j, k) and T2 = (j, i, l). Its boundary is parametrised by [0, 4):
// i = 0, l = 1, j = 2, k = 3; side il = (0,1), lj = (1,2), jk = (2,3),
// ki = (3,4). Input edges meet the diamond in straight chords whose endpoints
// are vertices or points on the sides; two chords cross iff their endpoints
// interleave (convexity), and chords of input edges never cross.

struct End {
  int vertex; // 0..3 = i, l, j, k; -1 for a point on a side
  int side;   // for a side point: 0..3 = il, lj, jk, ki
  double pos; // position on the boundary
};

bool touches(const End& e, int side) {
  if (e.vertex < 0) return e.side == side;
  // vertex v (at position v) touches sides v and v - 1
  return side == e.vertex || side == (e.vertex + 3) % 4;
}

struct Chord {
  End a, b;
};

bool same_point(const End& x, const End& y) {
  return x.vertex >= 0 && x.vertex == y.vertex;
}

bool strictly_inside(double lo, double hi, double x) {
  return lo < x && x < hi;
}

// Whether chord c crosses the segment between boundary positions (p, q) given
// as chord ends (endpoints shared = no crossing).
bool crosses(const Chord& c, const End& p, const End& q) {
  if (same_point(c.a, p) || same_point(c.a, q) || same_point(c.b, p) || same_point(c.b, q))
    return false;
  const double lo = std::min(p.pos, q.pos), hi = std::max(p.pos, q.pos);
  return strictly_inside(lo, hi, c.a.pos) != strictly_inside(lo, hi, c.b.pos);
}

struct Diamond_config {
  bool side_is_input[4];     // il, lj, jk, ki coincide with input edges
  std::vector<Chord> chords; // including the vertex-vertex chords i-j and k-l
};

End vertex_end(int v) {
  return End{v, -1, double(v)};
}

Diamond_config random_config(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  Diamond_config c;
  for (bool& b : c.side_is_input)
    b = U(rng) < 0.25;
  const double mode = U(rng);
  if (mode < 0.2)
    c.chords.push_back({vertex_end(0), vertex_end(2)}); // ij is an input edge
  else if (mode < 0.4)
    c.chords.push_back({vertex_end(3), vertex_end(1)}); // kl will be one
  const double p_vertex = 0.15 + 0.5 * U(rng);          // from corner-cut heavy to fan heavy
  const int attempts = int(U(rng) * 16);
  auto random_end = [&](End& e) {
    if (U(rng) < p_vertex) {
      e = vertex_end(int(U(rng) * 4) % 4);
      return true;
    }
    const int s = int(U(rng) * 4) % 4;
    if (c.side_is_input[s]) return false;
    double x = U(rng);
    if (x <= 0 || x >= 1) return false;
    e = End{-1, s, s + x};
    return true;
  };
  for (int t = 0; t < attempts; ++t) {
    Chord ch;
    if (!random_end(ch.a) || !random_end(ch.b)) continue;
    if (same_point(ch.a, ch.b)) continue;
    bool bad = false;
    for (int s = 0; s < 4 && !bad; ++s)
      bad = touches(ch.a, s) && touches(ch.b, s);
    if (bad) continue; // the chord would lie on a side
    for (const Chord& o : c.chords) {
      if ((same_point(o.a, ch.a) && same_point(o.b, ch.b)) ||
          (same_point(o.a, ch.b) && same_point(o.b, ch.a)) || crosses(o, ch.a, ch.b)) {
        bad = true;
        break;
      }
    }
    if (!bad) c.chords.push_back(ch);
  }
  return c;
}

struct Model_counts {
  int n_side[4]; // il, lj, jk, ki
  int n_ij, n_kl;
  IP::internal::Corner_counts t1, t2; // T1 = (i, j, k), T2 = (j, i, l)
  int ends_k_before_kl, ends_l_before_lk, deg_k_in_diamond, deg_l_in_diamond;
};

bool is_vv(const Chord& c, int u, int v) {
  return (c.a.vertex == u && c.b.vertex == v) || (c.a.vertex == v && c.b.vertex == u);
}

Model_counts model_counts(const Diamond_config& c) {
  Model_counts m{};
  for (int s = 0; s < 4; ++s) {
    m.n_side[s] = 0;
    if (c.side_is_input[s]) m.n_side[s] = -1;
  }
  bool ij = false, kl = false;
  for (const Chord& ch : c.chords) {
    for (const End* e : {&ch.a, &ch.b})
      if (e->vertex < 0) ++m.n_side[e->side];
    ij = ij || is_vv(ch, 0, 2);
    kl = kl || is_vv(ch, 3, 1);
  }
  m.n_ij = 0;
  m.n_kl = 0;
  for (const Chord& ch : c.chords) {
    if (crosses(ch, vertex_end(0), vertex_end(2))) ++m.n_ij;
    if (crosses(ch, vertex_end(3), vertex_end(1))) ++m.n_kl;
  }
  if (ij) m.n_ij = -1;
  if (kl) m.n_kl = -1;

  // arcs in T1 and T2, classified directly from the chord endpoints
  auto side_pt = [](const End& e, int s) { return e.vertex < 0 && e.side == s; };
  auto in_open = [](const End& e, double lo, double hi) { return lo < e.pos && e.pos < hi; };
  for (int t = 0; t < 3; ++t)
    m.t1.fan[t] = m.t1.cut[t] = m.t2.fan[t] = m.t2.cut[t] = 0;
  for (const Chord& ch : c.chords) {
    for (int flip = 0; flip < 2; ++flip) {
      const End& x = flip ? ch.b : ch.a;
      const End& y = flip ? ch.a : ch.b;
      // fans (counted from the vertex end)
      if (x.vertex == 0 && side_pt(y, 2)) ++m.t1.fan[0];    // i -> jk
      if (x.vertex == 2 && side_pt(y, 3)) ++m.t1.fan[1];    // j -> ki
      if (x.vertex == 3 && in_open(y, 0, 2)) ++m.t1.fan[2]; // k -> through ij
      if (x.vertex == 2 && side_pt(y, 0)) ++m.t2.fan[0];    // j -> il
      if (x.vertex == 0 && side_pt(y, 1)) ++m.t2.fan[1];    // i -> lj
      if (x.vertex == 1 && in_open(y, 2, 4)) ++m.t2.fan[2]; // l -> through ij
      // corner cuts (counted from the side-point end that is on the corner's T side)
      if (side_pt(x, 3) && in_open(y, 0, 2)) ++m.t1.cut[0]; // ki and ij: corner i of T1
      if (side_pt(x, 2) && in_open(y, 0, 2)) ++m.t1.cut[1]; // jk and ij: corner j of T1
      if (side_pt(x, 1) && in_open(y, 2, 4)) ++m.t2.cut[0]; // lj and ij: corner j of T2
      if (side_pt(x, 0) && in_open(y, 2, 4)) ++m.t2.cut[1]; // il and ij: corner i of T2
    }
    if ((side_pt(ch.a, 2) && side_pt(ch.b, 3)) || (side_pt(ch.a, 3) && side_pt(ch.b, 2)))
      ++m.t1.cut[2]; // jk and ki: corner k
    if ((side_pt(ch.a, 0) && side_pt(ch.b, 1)) || (side_pt(ch.a, 1) && side_pt(ch.b, 0)))
      ++m.t2.cut[2]; // il and lj: corner l
  }

  // input halfedges around k in the diamond, CCW from k->i (position 0 = 4) to
  // k->j (position 2); around l from l->j (2) to l->i (4)
  m.ends_k_before_kl = c.side_is_input[3] ? 1 : 0;
  m.deg_k_in_diamond = (c.side_is_input[3] ? 1 : 0) + (c.side_is_input[2] ? 1 : 0);
  m.ends_l_before_lk = c.side_is_input[1] ? 1 : 0;
  m.deg_l_in_diamond = (c.side_is_input[1] ? 1 : 0) + (c.side_is_input[0] ? 1 : 0);
  for (const Chord& ch : c.chords) {
    for (int flip = 0; flip < 2; ++flip) {
      const End& x = flip ? ch.b : ch.a;
      const End& y = flip ? ch.a : ch.b;
      if (x.vertex == 3) {
        ++m.deg_k_in_diamond;
        const double p = y.vertex == 0 ? 0.0 : y.pos;
        if (p < 1) ++m.ends_k_before_kl;
      }
      if (x.vertex == 1) {
        ++m.deg_l_in_diamond;
        const double p = y.vertex == 0 ? 4.0 : y.pos;
        if (p < 3) ++m.ends_l_before_lk;
      }
    }
  }
  return m;
}

bool same_counts(const IP::internal::Corner_counts& a, const IP::internal::Corner_counts& b) {
  for (int t = 0; t < 3; ++t)
    if (a.fan[t] != b.fan[t] || a.cut[t] != b.cut[t]) return false;
  return true;
}

// ---------------------------------------------------------------------------
// 2. Geometric tracing through the intrinsic triangulation.

std::string repo_mesh(const std::string& name) {
  return std::string(IP_TEST_DATA) + "/meshes/" + name + ".off";
}

// Signpost angles: the direction of every intrinsic halfedge at its source,
// measured CCW from the first input halfedge (index 0 of the normal
// coordinates' order), in the intrinsic metric. Kept through flips from
// corner angles of the new triangles only (no normal coordinates involved).
struct Signposts : Tr::Flip_observer {
  std::vector<double> theta;                    // per halfedge
  std::vector<double> cone;                     // per vertex: total angle
  std::vector<char> border;                     // per vertex
  std::vector<std::vector<double>> input_theta; // per vertex, per CCW input index
  std::vector<std::vector<std::size_t>> input_target;

  Signposts(const Tr& tr, const NC& nc) {
    const auto& m = tr.mesh();
    theta.assign(m.number_of_halfedges(), 0);
    cone.assign(m.number_of_vertices(), 0);
    border.assign(m.number_of_vertices(), 0);
    input_theta.resize(m.number_of_vertices());
    input_target.resize(m.number_of_vertices());
    for (vertex_descriptor v : m.vertices()) {
      border[v.idx()] = tr.is_border(v);
      const std::size_t d = nc.input_degree(v);
      // find the halfedge of input index 0 through its target, then sweep CCW
      const std::size_t t0 = nc.input_halfedge(nc.input_halfedge_id(v, 0)).target;
      halfedge_descriptor start;
      for (halfedge_descriptor h : CGAL::halfedges_around_source(v, m))
        if (m.target(h).idx() == t0) start = h;
      BOOST_TEST_REQUIRE(start != halfedge_descriptor());
      double a = 0;
      halfedge_descriptor h = start;
      for (std::size_t q = 0; q < d; ++q) {
        BOOST_TEST_REQUIRE(nc.input_halfedge(nc.input_halfedge_id(v, q)).target ==
                               m.target(h).idx(),
                           "input order at vertex " << v.idx() << " is not CCW");
        theta[h.idx()] = a;
        input_theta[v.idx()].push_back(a);
        input_target[v.idx()].push_back(m.target(h).idx());
        if (!m.is_border(h)) a += tr.opposite_angle(m.next(h));
        h = m.opposite(m.prev(h));
      }
      BOOST_TEST_REQUIRE(h == start);
      cone[v.idx()] = a;
    }
  }
  double wrap(std::size_t v, double x) const {
    if (border[v]) return x;
    const double c = cone[v];
    x = std::fmod(x, c);
    if (x < 0) x += c;
    return x;
  }
  void after_flip(const Tr& tr, halfedge_descriptor h) override {
    const auto& m = tr.mesh();
    const halfedge_descriptor o = m.opposite(h);
    // k->l follows k->i (= next(o)) by the angle of (l, k, i) at k
    theta[h.idx()] = wrap(m.source(h).idx(), theta[m.next(o).idx()] + tr.opposite_angle(m.prev(o)));
    // l->k follows l->j (= next(h)) by the angle of (k, l, j) at l
    theta[o.idx()] = wrap(m.source(o).idx(), theta[m.next(h).idx()] + tr.opposite_angle(m.prev(h)));
  }
};

struct V2 {
  double x, y;
};
V2 operator-(V2 a, V2 b) {
  return {a.x - b.x, a.y - b.y};
}
V2 operator+(V2 a, V2 b) {
  return {a.x + b.x, a.y + b.y};
}
V2 operator*(double s, V2 a) {
  return {s * a.x, s * a.y};
}
double cross(V2 a, V2 b) {
  return a.x * b.y - a.y * b.x;
}
double dot(V2 a, V2 b) {
  return a.x * b.x + a.y * b.y;
}

// apex of face(g) given the positions of source(g) and target(g)
V2 apex(const Tr& tr, halfedge_descriptor g, V2 ps, V2 pt) {
  const IP::internal::Triangle_layout L = tr.layout(g);
  V2 e1 = pt - ps;
  const double len = std::sqrt(dot(e1, e1));
  e1 = (1.0 / len) * e1;
  const V2 e2{-e1.y, e1.x};
  return ps + L.xk * e1 + L.yk * e2;
}

struct Geometric_coordinates {
  std::vector<int> n; // per intrinsic edge
  std::size_t unreliable = 0;
  std::size_t traced = 0;
};

// Traces every input edge (once, from its lower-index end) as a straight ray
// through the unfolded intrinsic triangles.
Geometric_coordinates trace_geometrically(const Tr& tr, const NC& nc, const Signposts& sp) {
  const auto& m = tr.mesh();
  Geometric_coordinates g;
  g.n.assign(m.number_of_edges(), 0);
  const double tol_angle = 1e-9;
  for (vertex_descriptor u : m.vertices()) {
    const std::size_t d = nc.input_degree(u);
    for (std::size_t q = 0; q < d; ++q) {
      const std::size_t w = sp.input_target[u.idx()][q];
      if (w < u.idx()) continue;
      ++g.traced;
      const double th = sp.input_theta[u.idx()][q];
      const double L = std::sqrt(CGAL::squared_distance(m.point(u), m.point(vertex_descriptor(w))));
      // the sector at u that holds the direction
      halfedge_descriptor best;
      double best_delta = 1e300;
      bool coincident = false;
      for (halfedge_descriptor h : CGAL::halfedges_around_source(u, m)) {
        double delta = th - sp.theta[h.idx()];
        if (!sp.border[u.idx()]) delta = sp.wrap(u.idx(), delta);
        const double to_h =
            sp.border[u.idx()] ? std::abs(delta) : std::min(delta, sp.cone[u.idx()] - delta);
        if (to_h < tol_angle) {
          coincident = true;
          best = h;
          break;
        }
        if (!m.is_border(h) && delta >= 0 && delta < best_delta) {
          best_delta = delta;
          best = h;
        }
      }
      if (coincident) {
        if (m.target(best).idx() == w && std::abs(tr.length(best) - L) <= 1e-9 * L)
          g.n[m.edge(best).idx()] = -1;
        else
          ++g.unreliable;
        continue;
      }
      if (best == halfedge_descriptor()) {
        ++g.unreliable;
        continue;
      }
      const V2 U{0, 0};
      const V2 dir{std::cos(best_delta), std::sin(best_delta)};
      V2 ps{tr.length(best), 0};
      V2 pc = apex(tr, best, U, ps);
      // exit through the side opposite u
      halfedge_descriptor x = m.next(best);
      V2 xa = ps, xb = pc;
      bool ok = true;
      std::size_t steps = 0;
      for (;;) {
        // ray parameter at the crossing of segment (xa, xb)
        const V2 e = xb - xa;
        const double den = cross(dir, e);
        const double along = den != 0 ? cross(xa - U, e) / den : 1e300;
        if (!(along < L * (1 - 1e-12)) || m.is_border(m.opposite(x))) {
          ok = false; // the ray ends inside the face or leaves the surface
          break;
        }
        ++g.n[m.edge(x).idx()];
        const halfedge_descriptor gh = m.opposite(x); // xb -> xa
        const V2 pa = xb, pb = xa;
        const V2 c = apex(tr, gh, pa, pb);
        const double side = cross(dir, c - U);
        const double ahead = dot(c - U, dir);
        if (std::abs(side) <= 1e-9 * L) { // the ray meets the apex
          const vertex_descriptor cv = m.target(m.next(gh));
          ok = cv.idx() == w && std::abs(ahead - L) <= 1e-7 * L;
          break;
        }
        if (side > 0) { // apex on the left: leave through target(gh) -> apex
          x = m.next(gh);
          xa = pb;
          xb = c;
        } else { // leave through apex -> source(gh)
          x = m.prev(gh);
          xa = c;
          xb = pa;
        }
        if (++steps > 10 * m.number_of_edges() + 100) {
          ok = false;
          break;
        }
      }
      if (!ok) ++g.unreliable;
    }
  }
  return g;
}

// Roundabouts from the signposts: first input halfedge at or after h.
std::size_t expected_roundabout(const Signposts& sp, const Tr& tr, halfedge_descriptor h) {
  const std::size_t v = tr.mesh().source(h).idx();
  const std::vector<double>& in = sp.input_theta[v];
  double th = sp.theta[h.idx()];
  if (!sp.border[v] && th > sp.cone[v] - 1e-9) th = 0;
  for (std::size_t q = 0; q < in.size(); ++q)
    if (in[q] >= th - 1e-9) return q;
  return 0;
}

struct Comparison {
  std::size_t n_mismatch = 0, r_mismatch = 0, unreliable = 0, traced = 0, crossings = 0,
              input_edges_kept = 0;
};

Comparison compare_with_tracing(const Tr& tr, const NC& nc, const Signposts& sp) {
  Comparison c;
  const Geometric_coordinates g = trace_geometrically(tr, nc, sp);
  c.unreliable = g.unreliable;
  c.traced = g.traced;
  const auto& m = tr.mesh();
  for (edge_descriptor e : m.edges()) {
    if (g.n[e.idx()] != nc.n(e)) {
      if (c.n_mismatch < 5)
        BOOST_TEST_MESSAGE("edge " << e.idx() << ": traced " << g.n[e.idx()]
                                   << ", normal coordinate " << nc.n(e));
      ++c.n_mismatch;
    }
    c.crossings += std::max(nc.n(e), 0);
    if (nc.n(e) == -1) ++c.input_edges_kept;
  }
  for (halfedge_descriptor h : m.halfedges())
    if (expected_roundabout(sp, tr, h) != nc.roundabout(h)) ++c.r_mismatch;
  return c;
}

// Parity/triangle conditions checked independently of the library's helper.
std::size_t parity_violations(const Tr& tr, const NC& nc) {
  std::size_t bad = 0;
  const auto& m = tr.mesh();
  for (auto f : m.faces()) {
    const halfedge_descriptor h = m.halfedge(f);
    const int a = nc.crossings(h), b = nc.crossings(m.next(h)), c = nc.crossings(m.prev(h));
    const int mx = std::max({a, b, c});
    const int excess = mx - (a + b + c - mx); // > 0: fans from the opposite corner
    if (excess <= 0 && (a + b + c) % 2 != 0) ++bad;
  }
  return bad;
}

void random_flips(Tr& tr, std::mt19937_64& rng, std::size_t attempts, std::size_t& done) {
  const std::size_t ne = tr.number_of_edges();
  std::uniform_int_distribution<std::size_t> pick(0, ne - 1);
  for (std::size_t t = 0; t < attempts; ++t) {
    const edge_descriptor e(static_cast<Tr::Triangle_mesh::size_type>(pick(rng)));
    if (tr.is_border(e)) continue;
    const Tr::Diamond d = tr.diamond(e);
    if (tr.check_flip(d) != IP::Flip_status::OK) continue;
    // keep the triangles away from needles so that geometric tracing stays reliable
    const double kl = Tr::flipped_length(d);
    const double L = std::max({d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj, kl});
    if (std::min(IP::internal::triangle_area(kl, d.l_lj, d.l_jk),
                 IP::internal::triangle_area(kl, d.l_ki, d.l_il)) < 1e-5 * L * L)
      continue;
    tr.flip(d, kl);
    ++done;
  }
}

} // namespace

// ---------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(flip_update_matches_arc_model) {
  std::mt19937_64 rng(20260613);
  const std::size_t N = 200000;
  std::size_t mismatch_n = 0, mismatch_r = 0, mismatch_corner = 0, wrong_variant = 0,
              inconsistent = 0;
  std::size_t kl_input = 0, ij_input = 0, side_input = 0, with_fans = 0, with_cuts = 0, through = 0,
              with_fans_kl = 0;
  for (std::size_t t = 0; t < N; ++t) {
    const Diamond_config c = random_config(rng);
    const Model_counts m = model_counts(c);
    // input degrees of k and l: the halfedges inside the diamond plus some outside
    std::uniform_int_distribution<int> extra(0, 3);
    const std::size_t d_k = std::max<std::size_t>(1, m.deg_k_in_diamond + extra(rng));
    const std::size_t d_l = std::max<std::size_t>(1, m.deg_l_in_diamond + extra(rng));
    const std::size_t r_ki = std::uniform_int_distribution<std::size_t>(0, d_k - 1)(rng);
    const std::size_t r_lj = std::uniform_int_distribution<std::size_t>(0, d_l - 1)(rng);
    const int n_il = m.n_side[0], n_lj = m.n_side[1], n_jk = m.n_side[2], n_ki = m.n_side[3];

    IP::internal::Corner_counts t1, t2;
    const bool ok1 = IP::internal::corner_counts(m.n_ij, n_jk, n_ki, t1);
    const bool ok2 = IP::internal::corner_counts(m.n_ij, n_il, n_lj, t2);
    if (!ok1 || !ok2 || !same_counts(t1, m.t1) || !same_counts(t2, m.t2)) ++mismatch_corner;

    const IP::internal::Flipped_normal_coordinates f = IP::internal::flipped_normal_coordinates(
        m.n_ij, n_jk, n_ki, n_il, n_lj, r_ki, r_lj, d_k, d_l);
    if (!f.consistent) ++inconsistent;
    if (f.n_kl != m.n_kl) {
      if (mismatch_n < 5)
        BOOST_TEST_MESSAGE("n_kl: formula " << f.n_kl << ", model " << m.n_kl << " (n_ij " << m.n_ij
                                            << ", sides " << n_il << " " << n_lj << " " << n_jk
                                            << " " << n_ki << ")");
      ++mismatch_n;
    }
    if (f.r_kl != (r_ki + m.ends_k_before_kl) % d_k) ++mismatch_r;
    if (f.r_lk != (r_lj + m.ends_l_before_lk) % d_l) ++mismatch_r;

    // a plausible but wrong variant (no [n_ij = -1] term, no pairing term)
    // must be caught by the model: shows that the model discriminates
    const int wrong =
        m.t1.cut[2] + m.t2.cut[2] + m.t1.fan[0] + m.t1.fan[1] + m.t2.fan[0] + m.t2.fan[1];
    if (wrong != m.n_kl) ++wrong_variant;

    // coverage of the configurations the brief asks for
    kl_input += m.n_kl == -1;
    ij_input += m.n_ij == -1;
    side_input += (n_il == -1 || n_lj == -1 || n_jk == -1 || n_ki == -1);
    const bool fans =
        m.t1.fan[0] + m.t1.fan[1] + m.t1.fan[2] + m.t2.fan[0] + m.t2.fan[1] + m.t2.fan[2] > 0;
    with_fans += fans;
    with_fans_kl += fans && m.n_kl == -1 && (m.t1.fan[2] > 0);
    with_cuts +=
        m.t1.cut[0] + m.t1.cut[1] + m.t1.cut[2] + m.t2.cut[0] + m.t2.cut[1] + m.t2.cut[2] > 0;
    through += m.n_kl > 0 && m.n_ij > 0;
  }
  std::cout << "arc model: " << N << " diamonds; mismatches n_kl " << mismatch_n << ", roundabouts "
            << mismatch_r << ", corner counts " << mismatch_corner << ", flagged inconsistent "
            << inconsistent << "; wrong variant caught " << wrong_variant
            << " times; coverage: kl input " << kl_input << ", ij input " << ij_input
            << ", outer input sides " << side_input << ", fans " << with_fans << ", cuts "
            << with_cuts << ", crossing both diagonals " << through << std::endl;
  BOOST_TEST(mismatch_n == 0u);
  BOOST_TEST(mismatch_r == 0u);
  BOOST_TEST(mismatch_corner == 0u);
  BOOST_TEST(inconsistent == 0u);
  BOOST_TEST(wrong_variant > 0u);
  for (std::size_t cov :
       {kl_input, ij_input, side_input, with_fans, with_cuts, through, with_fans_kl})
    BOOST_TEST(cov > N / 100);
}

BOOST_AUTO_TEST_CASE(corner_counts_reject_odd_sums) {
  IP::internal::Corner_counts cc;
  BOOST_TEST(!IP::internal::corner_counts(1, 1, 1, cc)); // three arcs cannot pair up
  BOOST_TEST(IP::internal::corner_counts(2, 1, 1, cc));
  BOOST_TEST(cc.cut[0] + cc.cut[1] + cc.cut[2] == 2);
  BOOST_TEST(IP::internal::corner_counts(5, 1, 1, cc)); // 3 fans from v2, cuts at v0 and v1
  BOOST_TEST(cc.fan[2] == 3);
  BOOST_TEST(cc.cut[0] == 1);
  BOOST_TEST(cc.cut[1] == 1);
  BOOST_TEST(cc.cut[2] == 0);
}

BOOST_AUTO_TEST_CASE(initial_coordinates) {
  Mesh sm;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(repo_mesh("instyx_hemisphere_small"), sm));
  Tr tr(sm);
  NC nc(tr);
  BOOST_TEST_REQUIRE(nc.is_valid());
  BOOST_TEST(nc.check_invariants() == "");
  BOOST_TEST(nc.total_crossings() == 0u);
  BOOST_TEST(nc.number_of_input_edges() == sm.number_of_edges());
  BOOST_TEST(nc.number_of_input_faces() == sm.number_of_faces());
  for (auto e : tr.mesh().edges())
    BOOST_TEST(nc.n(e) == -1);
  std::size_t sum_deg = 0;
  for (auto v : tr.mesh().vertices())
    sum_deg += nc.input_degree(v);
  BOOST_TEST(sum_deg == 2 * sm.number_of_edges());
  // the captured input connectivity: edge endpoints (source < target), the
  // input halfedges' targets, edges, faces (npos on the border) and opposites
  for (auto e : tr.mesh().edges()) {
    const auto h = tr.mesh().halfedge(e);
    const std::size_t a = tr.mesh().source(h).idx(), b = tr.mesh().target(h).idx();
    BOOST_TEST(nc.input_edge_source(e.idx()) == std::min(a, b));
    BOOST_TEST(nc.input_edge_target(e.idx()) == std::max(a, b));
  }
  std::size_t border = 0, border_sm = 0;
  for (auto h : sm.halfedges())
    border_sm += sm.is_border(h) ? 1 : 0;
  for (auto v : tr.mesh().vertices())
    for (std::size_t q = 0; q < nc.input_degree(v); ++q) {
      border += nc.input_halfedge(nc.input_halfedge_id(v, q)).face == NC::npos ? 1 : 0;
      const std::size_t id = nc.input_halfedge_id(v, q);
      const NC::Input_halfedge ih = nc.input_halfedge(id);
      BOOST_TEST(nc.input_halfedge_source(id) == v.idx());
      BOOST_TEST((ih.target == nc.input_edge_source(ih.edge) ||
                  ih.target == nc.input_edge_target(ih.edge)));
      BOOST_TEST(nc.input_halfedge(ih.opposite).opposite == id);
      BOOST_TEST(nc.input_halfedge(ih.opposite).target == v.idx());
      BOOST_TEST((ih.face == NC::npos || ih.face < nc.number_of_input_faces()));
    }
  BOOST_TEST(border == border_sm);
  BOOST_TEST(border > 0u);
  // stale coordinates (flips the observer did not see) are detected
  Tr tr2(sm);
  NC nc2(tr2);
  std::mt19937_64 rng(3);
  std::size_t done = 0;
  random_flips(tr2, rng, 200, done);
  BOOST_TEST_REQUIRE(done > 0u);
  BOOST_TEST_REQUIRE(nc2.check_invariants() == "");
  tr2.remove_observer(&nc2);
  std::size_t more = 0;
  random_flips(tr2, rng, 50, more);
  tr2.add_observer(&nc2);
  BOOST_TEST_REQUIRE(more > 0u);
  BOOST_TEST(nc2.check_invariants() != "");
}

BOOST_AUTO_TEST_CASE(coordinates_match_geometric_tracing) {
  const std::vector<std::string> names = {
      "instyx_hemisphere_small", "libigl_grid",  "instyx_cathead", "cgal_nefertiti", "optcuts_cat",
      "cgal_alstom_test4_cc0",   "cgal_patch-20"};
  std::mt19937_64 rng(7);
  for (const std::string& name : names) {
    Mesh sm;
    BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(repo_mesh(name), sm), name);
    for (int run = 0; run < 2; ++run) {
      Tr tr(sm);
      NC nc(tr);
      Signposts sp(tr, nc);
      tr.add_observer(&sp);
      const auto t0 = std::chrono::steady_clock::now();
      std::size_t flips = 0;
      if (run == 0) random_flips(tr, rng, 40 * tr.number_of_edges(), flips);
      BOOST_TEST_REQUIRE(nc.is_valid(), nc.error());
      BOOST_TEST(nc.check_invariants() == "", name);
      BOOST_TEST(parity_violations(tr, nc) == 0u);
      const Comparison c1 = compare_with_tracing(tr, nc, sp);
      const IP::Delaunay_flip_statistics st = IP::make_planar_intrinsic_Delaunay(tr);
      BOOST_TEST(nc.check_invariants() == "", name);
      BOOST_TEST(parity_violations(tr, nc) == 0u);
      const Comparison c2 = compare_with_tracing(tr, nc, sp);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << name << (run == 0 ? " random flips " : " input ") << flips << ": crossings "
                << c1.crossings << ", n mismatches " << c1.n_mismatch << ", roundabout mismatches "
                << c1.r_mismatch << ", unreliable traces " << c1.unreliable << "/" << c1.traced
                << "; then Delaunay (" << st.flips << " flips): crossings " << c2.crossings
                << ", input edges kept " << c2.input_edges_kept << ", n mismatches "
                << c2.n_mismatch << ", roundabout mismatches " << c2.r_mismatch << ", unreliable "
                << c2.unreliable << "  [" << secs << " s]" << std::endl;
      BOOST_TEST(c1.unreliable == 0u, name);
      BOOST_TEST(c2.unreliable == 0u, name);
      BOOST_TEST(c1.n_mismatch == 0u, name);
      BOOST_TEST(c1.r_mismatch == 0u, name);
      BOOST_TEST(c2.n_mismatch == 0u, name);
      BOOST_TEST(c2.r_mismatch == 0u, name);
      if (run == 0) BOOST_TEST(c1.crossings > 0u);
      tr.remove_observer(&sp);
    }
  }
}

// Disabled by default: run with --run_test=corpus_tracing_sweep. The same
// comparison with geometric tracing on every shared mesh under 5k faces
// (random flips, then planar Delaunay flipping).
BOOST_AUTO_TEST_CASE(corpus_tracing_sweep, *boost::unit_test::disabled()) {
  namespace fs = std::filesystem;
  const std::vector<fs::path> files = ip_test::corpus_files("corpus_tracing_sweep");
  if (files.empty()) return;
  std::mt19937_64 rng(5);
  std::size_t meshes = 0, mismatches = 0, unreliable = 0, traced = 0;
  for (const fs::path& p : files) {
    Mesh sm;
    if (!CGAL::IO::read_polygon_mesh(p.string(), sm) || sm.is_empty() ||
        sm.number_of_faces() >= 5000)
      continue;
    Tr tr(sm);
    if (!tr.is_valid() || !tr.has_valid_triangles()) continue;
    NC nc(tr);
    Signposts sp(tr, nc);
    tr.add_observer(&sp);
    std::size_t flips = 0;
    random_flips(tr, rng, 10 * tr.number_of_edges(), flips);
    const Comparison c1 = compare_with_tracing(tr, nc, sp);
    IP::make_planar_intrinsic_Delaunay(tr);
    const Comparison c2 = compare_with_tracing(tr, nc, sp);
    const std::string inv = nc.check_invariants();
    BOOST_TEST(inv == "", p.filename() << ": " << inv);
    std::cout << p.filename().string() << ": " << flips << " random flips, crossings "
              << c1.crossings << ", mismatches n/r " << c1.n_mismatch << "/" << c1.r_mismatch
              << ", unreliable " << c1.unreliable << "; Delaunay: crossings " << c2.crossings
              << ", mismatches n/r " << c2.n_mismatch << "/" << c2.r_mismatch << ", unreliable "
              << c2.unreliable << std::endl;
    mismatches += c1.n_mismatch + c1.r_mismatch + c2.n_mismatch + c2.r_mismatch;
    unreliable += c1.unreliable + c2.unreliable;
    traced += c1.traced + c2.traced;
    ++meshes;
    tr.remove_observer(&sp);
  }
  std::cout << "corpus_tracing_sweep: " << meshes << " meshes, " << traced
            << " traced input edges, " << mismatches << " mismatches, " << unreliable
            << " unreliable traces" << std::endl;
  BOOST_TEST(mismatches == 0u);
}
