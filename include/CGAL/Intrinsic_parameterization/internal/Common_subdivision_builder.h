// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The extraction behind `make_common_subdivision()` (Common_subdivision.h):
// every input edge is traced through the intrinsic triangles with the
// integer slot arithmetic of the normal coordinates, the strip of crossed
// triangles is unfolded from its lengths to place the crossings, and each
// intrinsic face is sliced into its pieces, written directly as
// `Surface_mesh` connectivity numbered in advance from the crossing counts.
// Not documented API.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_COMMON_SUBDIVISION_BUILDER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_COMMON_SUBDIVISION_BUILDER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

namespace internal {

// The UVs argument of a subdivision without UVs (no "v:uv" map).
struct No_uv {};

// Whether the input mesh is a CGAL::Surface_mesh (whose indices, without
// garbage, are the positions in vertices(tm) and faces(tm)).
template <class Mesh>
struct Is_CGAL_surface_mesh : std::false_type {};
template <class P>
struct Is_CGAL_surface_mesh<CGAL::Surface_mesh<P>> : std::true_type {};

// UVs given as a vector (of Eigen::Vector2d, Point_2, anything with x(), y()).
template <class P>
inline bool get_vertex_uv(const std::vector<P>& uv, std::size_t i, double& u, double& v) {
  if (i >= uv.size()) return false;
  u = CGAL::to_double(uv[i].x());
  v = CGAL::to_double(uv[i].y());
  return true;
}
// UVs given as a property map keyed by the triangulation's vertex descriptor.
template <class Map>
inline bool get_vertex_uv(const Map& uv, std::size_t i, double& u, double& v) {
  typedef typename boost::property_traits<Map>::key_type Key;
  const auto p = get(uv, Key(i)); // vertex i of the triangulation
  u = CGAL::to_double(p.x());
  v = CGAL::to_double(p.y());
  return true;
}
inline bool get_vertex_uv(const No_uv&, std::size_t, double&, double&) {
  return false;
}

// Arithmetic of the unfolded strips: double. Long double changed no error
// figure of the subdivision (the errors are those of the flipped intrinsic
// lengths) and made the tracing slower (measurements: benchmark/README.md,
// section "Common subdivision: precision of the unfolded strips").
typedef double Unfolding_real;
struct Planar_vector {
  Unfolding_real x, y;
};
inline Planar_vector operator-(Planar_vector a, Planar_vector b) {
  return {a.x - b.x, a.y - b.y};
}
inline Unfolding_real planar_cross(Planar_vector a, Planar_vector b) {
  return a.x * b.y - a.y * b.x;
}
inline Unfolding_real planar_dot(Planar_vector a, Planar_vector b) {
  return a.x * b.x + a.y * b.y;
}

// Apex k of the triangle with sides l_ij, l_jk, l_ki in the frame where i is
// the origin and j = (1, 0), with y > 0 (Kahan's Heron for the height, one
// division).
inline Planar_vector unit_frame_apex(double l_ij, double l_jk, double l_ki) {
  const Unfolding_real e = l_ij, b = l_jk, a = l_ki;
  Unfolding_real s[3] = {e, a, b};
  if (s[0] < s[1]) std::swap(s[0], s[1]);
  if (s[1] < s[2]) std::swap(s[1], s[2]);
  if (s[0] < s[1]) std::swap(s[0], s[1]);
  const Unfolding_real h = (s[0] + (s[1] + s[2])) * (s[2] - (s[0] - s[1])) *
                           (s[2] + (s[0] - s[1])) * (s[0] + (s[1] - s[2]));
  const Unfolding_real r = 1 / (2 * e * e);
  return {((e - b) * (e + b) + a * a) * r, h > 0 ? std::sqrt(h) * r : Unfolding_real(0)};
}

// Whether the points p, q, r (double coordinates) are certainly not
// collinear: a component of the rounded cross product (q − p) × (r − p)
// exceeds the bound 4.001·2⁻⁵³·(|a| + |b|) on its rounding error, where a and
// b are its two rounded products (three roundings each from the exact
// differences, one for the subtraction); the products must be far from
// underflow, and an overflow gives NaN, which fails. `zero` is set when
// all three rounded components are 0.
inline bool surely_not_collinear_3(double px, double py, double pz, double qx, double qy, double qz,
                                   double rx, double ry, double rz, bool& zero) {
  const double ux = qx - px, uy = qy - py, uz = qz - pz;
  const double vx = rx - px, vy = ry - py, vz = rz - pz;
  const double k = 6e-16, tiny = 1e-290;
  // one component usually decides
  const double a0 = uy * vz, b0 = uz * vy, c0 = a0 - b0, s0 = std::abs(a0) + std::abs(b0);
  zero = false;
  if (std::abs(c0) > k * s0 && s0 > tiny) return true;
  const double a1 = uz * vx, b1 = ux * vz, c1 = a1 - b1, s1 = std::abs(a1) + std::abs(b1);
  const double a2 = ux * vy, b2 = uy * vx, c2 = a2 - b2, s2 = std::abs(a2) + std::abs(b2);
  zero = c0 == 0 && c1 == 0 && c2 == 0;
  return (std::abs(c1) > k * s1 && s1 > tiny) || (std::abs(c2) > k * s2 && s2 > tiny);
}

// Fills `out` (a `Common_subdivision`; a parameter so that this header does
// not depend on the public one, which includes it) in four steps:
// check_input() (and the input vertices), trace_all() (the crossings, from
// the normal coordinates), place_vertices() (their 3D points and UVs) and
// slice_faces() (the connectivity, piece by piece).
template <class GeomTraits, class TriangleMesh, class VertexPointMap, class UVs, class Subdivision>
class Common_subdivision_builder {
  typedef Intrinsic_triangulation<GeomTraits> Tr;
  typedef Normal_coordinates<GeomTraits> NC;
  typedef typename Tr::Triangle_mesh Intrinsic_mesh;
  typedef typename Intrinsic_mesh::size_type Intrinsic_size;
  typedef typename Tr::halfedge_descriptor halfedge_descriptor;
  typedef typename Tr::edge_descriptor edge_descriptor;
  typedef typename Tr::vertex_descriptor vertex_descriptor;
  typedef typename Tr::face_descriptor face_descriptor;
  typedef typename Subdivision::Mesh Out_mesh;
  typedef typename Out_mesh::Halfedge_index Out_halfedge;
  typedef typename Out_mesh::Vertex_index Out_vertex;
  typedef typename Out_mesh::Face_index Out_face;
  typedef typename Out_mesh::size_type Out_size;
  typedef typename Subdivision::Kernel Out_kernel;
  typedef typename Subdivision::Point_3 Point_3;
  typedef typename Subdivision::Point_2 Point_2;
  typedef typename Subdivision::Crossing_record Crossing_record;
  static constexpr std::size_t npos = NC::npos;
  static constexpr std::uint32_t unseen = (std::numeric_limits<std::uint32_t>::max)();

  struct Strip_crossing {
    Planar_vector a, b; // unfolded positions of source(x) and target(x)
    std::uint32_t id;   // crossing id
    bool forward;       // x == halfedge(edge(x))
  };
  // An arc of the fan at u = source(s) across next(s): input halfedge q (CCW
  // index at u), crossing next(s) at `slot` from its source.
  struct Fan_arc {
    std::uint32_t s, u, q;
    int slot;
  };

 public:
  Common_subdivision_builder(const TriangleMesh& tm, VertexPointMap vpm, const Tr& tr, const NC& nc,
                             const UVs& uv, Subdivision& out)
      : m_input_mesh(tm), m_input_points(vpm), m_tr(tr), m_nc(nc), m_uv(uv), m_out(out),
        m_intrinsic_mesh(tr.mesh()) {}

  void run() {
    typedef std::chrono::steady_clock Clock;
    const auto t0 = Clock::now();
    if (!check_input()) return fail();
    const auto t_in = Clock::now();
    if (!trace_all()) return fail();
    const auto t1 = Clock::now();
    if (!place_vertices()) return fail();
    const auto t2 = Clock::now();
    if (!slice_faces()) return fail();
    const auto t3 = Clock::now();
    auto& st = m_out.m_stats;
    st.input_vertices = m_vertex_count;
    st.input_faces = m_nc.number_of_input_faces();
    st.intrinsic_faces = m_intrinsic_mesh.number_of_faces();
    st.crossings = m_crossing_count;
    st.vertices = m_out.m_mesh.number_of_vertices();
    st.faces = m_out.m_mesh.number_of_faces();
    st.vertex_ratio = m_vertex_count ? double(st.vertices) / double(m_vertex_count) : 0.0;
    st.seconds_input = std::chrono::duration<double>(t_in - t0).count();
    st.seconds_trace = std::chrono::duration<double>(t1 - t_in).count();
    st.seconds_vertices = std::chrono::duration<double>(t2 - t1).count();
    st.seconds_slice = std::chrono::duration<double>(t3 - t2).count();
    st.seconds = std::chrono::duration<double>(t3 - t0).count();
  }

 private:
  void fail() {
    m_out.m_mesh.clear();
    m_out.m_has_uv = false;
    if (m_out.m_error.empty()) m_out.m_error = "common subdivision: unknown failure";
  }
  bool error(const std::string& s) {
    m_out.m_error = s;
    return false;
  }
  // "intrinsic face f" followed by `what` (kept out of the hot functions, which
  // stay small)
  bool face_error(std::size_t f, const char* what) {
    return error("intrinsic face " + std::to_string(f) + what);
  }

  // ---------------------------------------------------------------------------
  bool check_input() {
    if (!m_nc.is_valid()) return error("normal coordinates are not valid: " + m_nc.error());
    if (&m_nc.triangulation() != &m_tr)
      return error("the normal coordinates belong to another intrinsic triangulation");
    if (!m_tr.is_valid()) return error("invalid intrinsic triangulation: " + m_tr.error());
    if (m_intrinsic_mesh.has_garbage()) // (flips never remove elements)
      return error("the intrinsic triangulation has removed elements");
    const std::size_t nv = m_tr.number_of_vertices();
    if (m_nc.number_of_input_vertices() != nv)
      return error("the normal coordinates do not match the triangulation's vertices");
    // crossing slots: edge e owns ids first[e] .. first[e] + n⁺_e - 1, from source(halfedge(e))
    const std::size_t ne = m_intrinsic_mesh.number_of_edges();
    m_first_crossing.resize(ne + 1);
    std::size_t total = 0, kept = 0;
    for (std::size_t e = 0; e < ne; ++e) {
      const int n = m_nc.n(edge_descriptor(static_cast<Intrinsic_size>(e)));
      m_first_crossing[e] = static_cast<std::uint32_t>(total);
      kept += n == -1 ? 1 : 0;
      total += static_cast<std::size_t>(n > 0 ? n : 0);
      if (total >= (std::numeric_limits<std::uint32_t>::max)() / 8)
        return error("the common subdivision would be too large for a Surface_mesh");
    }
    m_first_crossing[ne] = static_cast<std::uint32_t>(total);
    m_input_edges_kept = kept;
    m_vertex_count = nv;
    m_crossing_count = total;
    // input vertex index = position in vertices(tm)
    if constexpr (Is_CGAL_surface_mesh<TriangleMesh>::value) {
      if (!m_input_mesh.has_garbage())
        return check_input_with(
            [](typename TriangleMesh::Vertex_index v) { return static_cast<std::size_t>(v.idx()); },
            true);
    }
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor in_vertex;
    auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m_input_mesh);
    std::size_t count = 0;
    for (in_vertex v : vertices(m_input_mesh))
      put(index, v, count++);
    return check_input_with([&index](in_vertex v) { return get(index, v); }, false);
  }

  // `indexed`: TriangleMesh is a Surface_mesh without garbage, whose vertex and
  // face indices are their positions in vertices(tm) and faces(tm)
  template <class Index>
  bool check_input_with(const Index& index, bool indexed) {
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor in_vertex;
    typedef typename boost::graph_traits<TriangleMesh>::face_descriptor in_face;
    typedef typename boost::property_traits<VertexPointMap>::value_type In_point;
    typedef typename CGAL::Kernel_traits<In_point>::Kernel In_kernel;
    CGAL::Cartesian_converter<In_kernel, Out_kernel> to_out;
    const std::size_t nv = m_vertex_count;
    std::size_t count;
    if constexpr (Is_CGAL_surface_mesh<TriangleMesh>::value)
      count =
          m_input_mesh.number_of_vertices(); // (those of vertices(tm), without a walk over them)
    else
      count = static_cast<std::size_t>(
          std::distance(vertices(m_input_mesh).begin(), vertices(m_input_mesh).end()));
    if (count != nv)
      return error("the input mesh has " + std::to_string(count) +
                   " vertices, the intrinsic triangulation " + std::to_string(nv));
    if (!prepare_output()) return false;

    // input points, written directly as the first vertices of the result
    for (in_vertex v : vertices(m_input_mesh)) {
      const std::size_t i = index(v);
      const Point_3 p = to_out(get(m_input_points, v));
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        return error("input vertex " + std::to_string(i) + " has a non-finite coordinate");
      m_out_points[i] = p;
    }
    // faces: same order and corners as when the normal coordinates were made;
    // zero-area faces are reported (no layout of them can place crossings),
    // unless the triangulation is mollified: the crossings are then placed
    // by the valid mollified triangles, and a crossing's 3D point, on an
    // input edge, still lies on the (zero-area) input face; the pieces of
    // such a face have zero 3D area and are counted in zero_area_faces.
    const bool mollified = m_tr.is_mollified();
    const std::size_t nf = m_nc.number_of_input_faces();
    const typename In_kernel::Collinear_3 collinear;
    m_input_float_degenerate = false;
    auto check_face = [&](std::size_t f, const std::size_t* c, const In_point* p) {
      bool same = false;
      for (int r = 0; r < 3 && !same; ++r)
        same = c[0] == m_nc.input_face_vertex(f, r) &&
               c[1] == m_nc.input_face_vertex(f, (r + 1) % 3) &&
               c[2] == m_nc.input_face_vertex(f, (r + 2) % 3);
      if (!same)
        return error("input face " + std::to_string(f) +
                     " differs from the mesh the intrinsic triangulation was built from");
      bool surely = false, zero = true;
      if constexpr (std::is_same<typename In_kernel::FT, double>::value)
        surely = surely_not_collinear_3(p[0].x(), p[0].y(), p[0].z(), p[1].x(), p[1].y(), p[1].z(),
                                        p[2].x(), p[2].y(), p[2].z(), zero);
      if (zero) m_input_float_degenerate = true; // zero_area_faces counted per piece then
      if (!surely && !mollified && collinear(p[0], p[1], p[2]))
        return error("input face " + std::to_string(f) + " (vertices " + std::to_string(c[0]) +
                     ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
                     ") has zero area: its corners are collinear or coincide, so crossings "
                     "inside it cannot be placed (repair degenerate faces first, or mollify the "
                     "triangulation: Intrinsic_triangulation::mollify())");
      return true;
    };
    std::size_t c[3];
    In_point p[3];
    if constexpr (Is_CGAL_surface_mesh<TriangleMesh>::value) {
      if (indexed) {
        const std::size_t nf_tm = m_input_mesh.number_of_faces();
        if (nf_tm > nf) return error("the input mesh has more faces than the normal coordinates");
        if (nf_tm < nf) return error("the input mesh has fewer faces than the normal coordinates");
        for (std::size_t f = 0; f < nf; ++f) {
          typedef typename TriangleMesh::Face_index SF;
          const auto h0 =
              m_input_mesh.halfedge(SF(static_cast<typename TriangleMesh::size_type>(f)));
          const auto h1 = m_input_mesh.next(h0), h2 = m_input_mesh.next(h1);
          if (m_input_mesh.next(h2) != h0)
            return error("input face " + std::to_string(f) + " is not a triangle");
          const auto v0 = m_input_mesh.target(h0), v1 = m_input_mesh.target(h1),
                     v2 = m_input_mesh.target(h2);
          c[0] = v0.idx();
          c[1] = v1.idx();
          c[2] = v2.idx();
          p[0] = get(m_input_points, v0);
          p[1] = get(m_input_points, v1);
          p[2] = get(m_input_points, v2);
          if constexpr (std::is_same<typename In_kernel::FT, double>::value) {
            // the common case inline: same corners (in some rotation), surely not collinear
            const std::size_t n0 = m_nc.input_face_vertex(f, 0), n1 = m_nc.input_face_vertex(f, 1),
                              n2 = m_nc.input_face_vertex(f, 2);
            bool zero;
            if (((c[0] == n0 && c[1] == n1 && c[2] == n2) ||
                 (c[0] == n1 && c[1] == n2 && c[2] == n0) ||
                 (c[0] == n2 && c[1] == n0 && c[2] == n1)) &&
                surely_not_collinear_3(p[0].x(), p[0].y(), p[0].z(), p[1].x(), p[1].y(), p[1].z(),
                                       p[2].x(), p[2].y(), p[2].z(), zero))
              continue;
          }
          if (!check_face(f, c, p)) return false;
        }
        return check_uv();
      }
    }
    std::size_t f = 0;
    for (in_face fd : faces(m_input_mesh)) {
      if (f >= nf) return error("the input mesh has more faces than the normal coordinates");
      int k = 0;
      for (in_vertex v : CGAL::vertices_around_face(halfedge(fd, m_input_mesh), m_input_mesh)) {
        if (k == 3) return error("input face " + std::to_string(f) + " is not a triangle");
        c[k] = index(v);
        p[k] = get(m_input_points, v);
        ++k;
      }
      if (k != 3) return error("input face " + std::to_string(f) + " is not a triangle");
      if (!check_face(f, c, p)) return false;
      ++f;
    }
    if (f != nf) return error("the input mesh has fewer faces than the normal coordinates");
    return check_uv();
  }

  // UVs of the input vertices, written directly into the result
  bool check_uv() {
    if (m_has_uv) {
      double u, v;
      for (std::size_t i = 0; i < m_vertex_count; ++i) {
        if (!get_vertex_uv(m_uv, i, u, v))
          return error("the UV array has fewer entries (" + std::to_string(i) + ") than vertices");
        if (!std::isfinite(u) || !std::isfinite(v))
          return error("the UV of vertex " + std::to_string(i) + " is not finite");
        m_out_uvs[i] = Point_2(u, v);
      }
    }
    m_crossing_faces.resize(m_crossing_count);
    return true;
  }

  // Sizes the result from the crossing counts: V + C vertices, E + 3C edges,
  // F + 2C faces (see slice_faces()), and creates its property maps.
  bool prepare_output() {
    Subdivision& out = m_out;
    Out_mesh& mesh = out.m_mesh;
    mesh.clear();
    const std::size_t nverts = m_vertex_count + m_crossing_count;
    m_face_count = m_intrinsic_mesh.number_of_faces() + 2 * m_crossing_count;
    const std::size_t nedges = m_intrinsic_mesh.number_of_edges() + 3 * m_crossing_count;
    if (nedges >= (std::numeric_limits<std::uint32_t>::max)() / 2)
      return error("the common subdivision would be too large for a Surface_mesh");
    mesh.resize(static_cast<Out_size>(nverts), static_cast<Out_size>(nedges),
                static_cast<Out_size>(m_face_count));
    double u, v;
    m_has_uv = m_vertex_count > 0 && get_vertex_uv(m_uv, 0, u, v);
    out.m_has_uv = m_has_uv;
    if (m_has_uv) out.m_uv = mesh.template add_property_map<Out_vertex, Point_2>("v:uv").first;
    out.m_input_face = mesh.template add_property_map<Out_face, std::size_t>("f:input_face").first;
    out.m_intrinsic_face =
        mesh.template add_property_map<Out_face, std::size_t>("f:intrinsic_face").first;
    // the property arrays are std::vectors: write them through plain pointers
    m_out_points = nverts ? &mesh.point(Out_vertex(0)) : nullptr;
    m_out_uvs = m_has_uv && nverts ? &out.m_uv[Out_vertex(0)] : nullptr;
    m_out_input_face = m_face_count ? &out.m_input_face[Out_face(0)] : nullptr;
    m_out_intrinsic_face = m_face_count ? &out.m_intrinsic_face[Out_face(0)] : nullptr;
    out.m_stats.input_vertices = m_vertex_count;
    return true;
  }

  std::size_t crossing_id(halfedge_descriptor x, int k_from_source) const {
    const std::size_t e = x.idx() / 2;
    if (x.idx() % 2 == 0) return m_first_crossing[e] + static_cast<std::size_t>(k_from_source);
    return m_first_crossing[e + 1] - 1 - static_cast<std::size_t>(k_from_source);
  }
  bool forward(halfedge_descriptor x) const { return x.idx() % 2 == 0; } // x == halfedge(edge(x))

  // ---------------------------------------------------------------------------
  // Tracing: every input edge not coinciding with an intrinsic edge is traced
  // from its lower-index endpoint, combinatorially.
  bool trace_all() {
    const std::size_t n_in_edges = m_nc.number_of_input_edges();
    Subdivision& out = m_out;
    out.m_edge_ends.assign(m_nc.input_edge_vertices_data(),
                           m_nc.input_edge_vertices_data() + 2 * n_in_edges);
    out.m_edge_first.assign(n_in_edges, 0);
    out.m_edge_count.assign(n_in_edges, 0); // > 0 once traced
    out.m_edge_walk.resize(m_crossing_count);
    m_walk_written = 0;
    out.m_crossings.resize(m_crossing_count);
    Crossing_record* cr = out.m_crossings.data();
    for (std::size_t c = 0; c < m_crossing_count; ++c)
      cr[c].input_edge = unseen;
    std::size_t traced = 0;
    std::vector<Strip_crossing> strip;
    strip.reserve(64);
    // Fans (arcs from a corner across the opposite side; at most one corner of a
    // face has them) cross that side more often than the two others together:
    // found from the crossed halfedges alone, in one pass over the edges. Their
    // arcs are listed first and traced after (see trace_fans()).
    std::vector<Fan_arc> arcs;
    // (two per traced input edge, one at each end)
    arcs.reserve(2 * (n_in_edges - (std::min)(n_in_edges, m_input_edges_kept)));
    halfedge_descriptor inconsistent; // the first fan face of no arc system, if any
    const std::size_t ne = m_intrinsic_mesh.number_of_edges();
    for (std::size_t e = 0; e < ne && inconsistent == halfedge_descriptor(); ++e) {
      if (m_first_crossing[e + 1] == m_first_crossing[e]) continue; // uncrossed
      for (int side = 0; side < 2; ++side) {
        const halfedge_descriptor x(static_cast<Intrinsic_size>(2 * e + side));
        if (m_intrinsic_mesh.is_border(x)) continue;
        const halfedge_descriptor s = m_intrinsic_mesh.prev(x); // leaves the corner opposite x
        if (m_nc.crossings(x) <= m_nc.crossings(s) + m_nc.crossings(m_intrinsic_mesh.next(x)))
          continue;
        if (!list_fan(s, arcs)) {
          inconsistent = s;
          break;
        }
      }
    }
    if (!trace_fans(arcs, strip, traced)) return false;
    if (inconsistent != halfedge_descriptor())
      return face_error(m_intrinsic_mesh.face(inconsistent).idx(),
                        ": crossing numbers of no arc system");
    if (traced + m_input_edges_kept != n_in_edges)
      return error(
          std::to_string(n_in_edges - (std::min)(n_in_edges, traced + m_input_edges_kept)) +
          " input edges were not found in the trace (inconsistent normal coordinates)");
    // every slot reached (each at most once: m_walk_written counts them); keep the order
    // along every intrinsic edge crossed more than once (exact from the slots)
    if (m_walk_written != m_crossing_count)
      return error("a crossing slot was not reached by any input edge");
    // (the slots of an edge are consecutive: a crossing follows the previous
    // one on its edge when both are on the same edge)
    for (std::size_t c = 1; c < m_crossing_count; ++c)
      if (cr[c].intrinsic_edge == cr[c - 1].intrinsic_edge)
        if (cr[c].intrinsic_parameter < cr[c - 1].intrinsic_parameter) {
          cr[c].intrinsic_parameter = cr[c - 1].intrinsic_parameter;
          ++out.m_stats.clamped_parameters;
        }
    return true;
  }

  // Lists the arcs of the fan at source(s) across the side next(s) of face(s);
  // false if the face's crossing numbers are of no arc system.
  bool list_fan(halfedge_descriptor s, std::vector<Fan_arc>& arcs) const {
    Corner_counts cc;
    if (!m_nc.corner_counts(s, cc)) return false;
    // (sources as targets of the face's halfedges: their records are at hand)
    const vertex_descriptor u = m_intrinsic_mesh.target(m_intrinsic_mesh.prev(s));
    const std::size_t du = m_nc.input_degree(u);
    const std::size_t base = m_nc.roundabout(s) + (m_nc.n(s) == -1 ? 1 : 0);
    for (int t = 0; t < cc.fan[0]; ++t) {
      const std::size_t q = wrap(base + static_cast<std::size_t>(t), du);
      arcs.push_back({static_cast<std::uint32_t>(s.idx()), static_cast<std::uint32_t>(u.idx()),
                      static_cast<std::uint32_t>(q), cc.cut[1] + t});
    }
    return true;
  }

  // Traces the input edges of the listed fan arcs (in their order) whose other
  // end has the higher index. Which ones those are is read for all arcs
  // first: the input halfedge records of the corners are scattered in memory,
  // and these independent reads overlap, where reading each one just before
  // its trace waited for it every time.
  bool trace_fans(std::vector<Fan_arc>& arcs, std::vector<Strip_crossing>& strip,
                  std::size_t& traced) {
    // keep those traced from here, in order, without a branch per arc (which
    // way it goes is as good as random)
    std::size_t kept = 0;
    for (const Fan_arc& a : arcs) {
      arcs[kept] = a;
      kept += m_nc.input_halfedge(m_nc.input_halfedge_id(vertex_descriptor(a.u), a.q)).target >= a.u
                  ? 1
                  : 0;
    }
    arcs.resize(kept);
    const std::size_t n_in_edges = m_nc.number_of_input_edges();
    for (const Fan_arc& a : arcs) {
      const halfedge_descriptor s(static_cast<Intrinsic_size>(a.s));
      const vertex_descriptor u(static_cast<Intrinsic_size>(a.u));
      const std::size_t H = m_nc.input_halfedge_id(u, a.q);
      const typename NC::Input_halfedge ih = m_nc.input_halfedge(H);
      if (ih.edge >= n_in_edges || ih.target >= m_vertex_count)
        return error("input halfedge " + std::to_string(H) + " is out of range");
      if (m_out.m_edge_count[ih.edge] != 0)
        return error("input edge " + std::to_string(ih.edge) + " found twice");
      // the input face right of u->w lies left of the previous CCW input halfedge at u
      const std::size_t du = m_nc.input_degree(u);
      const std::size_t H_right = m_nc.input_halfedge_id(u, a.q == 0 ? du - 1 : a.q - 1);
      if (!trace(s, a.slot, ih, H_right, strip)) return false;
      ++traced;
    }
    return true;
  }

  // i mod d (d > 0) for the indices around a vertex, which rarely exceed d
  // (cheaper than a division)
  static std::size_t wrap(std::size_t i, std::size_t d) {
    if (i < d) return i;
    i -= d;
    return i < d ? i : i % d;
  }

  bool invalid_triangle(halfedge_descriptor g) {
    return face_error(m_intrinsic_mesh.face(g).idx(),
                      " violates the strict triangle inequality: it cannot be laid out");
  }

  // Traces the input halfedge `ih` from u = source(h), crossing next(h) first,
  // at `slot` from its source.
  bool trace(halfedge_descriptor h, int slot, const typename NC::Input_halfedge& ih,
             std::size_t H_right, std::vector<Strip_crossing>& strip) {
    const vertex_descriptor u = m_intrinsic_mesh.target(m_intrinsic_mesh.prev(h));
    const std::size_t w = ih.target;
    const std::size_t H_opp = ih.opposite;
    const std::uint32_t in_edge = static_cast<std::uint32_t>(ih.edge);
    Subdivision& out = m_out;
    out.m_edge_first[in_edge] = static_cast<std::uint32_t>(m_walk_written);
    std::uint32_t* walk = out.m_edge_walk.data();
    // input faces left of the traced halfedge u->w and right of it
    const std::uint32_t face_left = compact_face_id(ih.face);
    const std::uint32_t face_right = compact_face_id(m_nc.input_halfedge(H_right).face);
    Crossing_record* cr = out.m_crossings.data();
    strip.clear();

    // first face (u, a, b): the arc leaves through a->b at `slot` from a (cut(a) + t
    // for arc t of the fan)
    halfedge_descriptor x = m_intrinsic_mesh.next(h);
    const std::array<double, 3> l0 = m_tr.face_lengths(h);
    if (!is_valid_triangle(l0[0], l0[1], l0[2])) return invalid_triangle(h);
    const Planar_vector U{0, 0};
    const Planar_vector A{l0[0], 0};
    const Planar_vector B0 = unit_frame_apex(l0[0], l0[1], l0[2]);
    const Planar_vector B{B0.x * A.x, B0.y * A.x};
    Planar_vector xs = A, xt = B;
    int px = slot;
    Planar_vector W{0, 0};
    for (std::size_t step = 0;; ++step) {
      const int nx = m_nc.crossings(x);
      if (px < 0 || px >= nx || step > m_crossing_count)
        return error("tracing input edge " + std::to_string(in_edge) + " from vertex " +
                     std::to_string(u.idx()) + " left the slots of intrinsic edge " +
                     std::to_string(x.idx() / 2) + " (inconsistent normal coordinates)");
      const std::size_t id = crossing_id(x, px);
      if (cr[id].input_edge != unseen)
        return error("crossing slot " + std::to_string(px) + " of intrinsic edge " +
                     std::to_string(x.idx() / 2) + " reached twice");
      cr[id].input_edge = in_edge;
      cr[id].intrinsic_edge = static_cast<std::uint32_t>(x.idx() / 2);
      const halfedge_descriptor g = m_intrinsic_mesh.opposite(x); // the face we enter
      // the input halfedge entering face(halfedge(e)) is u->w if g is that halfedge: its
      // left face lies on the side of source(halfedge(e)) along the edge
      if (forward(g))
        m_crossing_faces[id] = {{face_left, face_right}};
      else
        m_crossing_faces[id] = {{face_right, face_left}};
      walk[m_walk_written++] =
          static_cast<std::uint32_t>(m_vertex_count + id); // each slot once: < m_crossing_count
      strip.push_back({xs, xt, static_cast<std::uint32_t>(id), forward(x)});
      if (m_intrinsic_mesh.is_border(g))
        return error("tracing input edge " + std::to_string(in_edge) +
                     " reached the border at intrinsic edge " + std::to_string(x.idx() / 2));
      const int p = nx - 1 - px; // slot from source(g)
      const Planar_vector gs = xt, gt = xs;
      // apex of face(g) from the unfolded source and target of g (gt - gs has the
      // intrinsic length of g up to rounding)
      const std::array<double, 3> l = m_tr.face_lengths(g);
      if (!is_valid_triangle(l[0], l[1], l[2])) return invalid_triangle(g);
      const Planar_vector L = unit_frame_apex(l[0], l[1], l[2]);
      const Planar_vector d = gt - gs;
      const Planar_vector C{gs.x + L.x * d.x - L.y * d.y, gs.y + L.x * d.y + L.y * d.x};
      if (!std::isfinite(static_cast<double>(C.x)) || !std::isfinite(static_cast<double>(C.y)))
        return error("intrinsic face " + std::to_string(m_intrinsic_mesh.face(g).idx()) +
                     " could not be laid out while tracing input edge " + std::to_string(in_edge));
      const halfedge_descriptor gn = m_intrinsic_mesh.next(g), gp = m_intrinsic_mesh.prev(g);
      Corner_counts cc;
      if (!internal::corner_counts(nx, m_nc.n(gn), m_nc.n(gp), cc))
        return face_error(m_intrinsic_mesh.face(g).idx(), ": crossing numbers of no arc system");
      const int cA = cc.cut[0], eC = cc.fan[2];
      if (p < cA) { // cut corner source(g): leave through apex -> source(g)
        x = gp;
        px = m_nc.crossings(x) - 1 - p;
        xs = C;
        xt = gs;
      } else if (p >= cA + eC) { // cut corner target(g): leave through target(g) -> apex
        x = gn;
        px = nx - 1 - p;
        xs = gt;
        xt = C;
      } else {                             // end at the apex
        const halfedge_descriptor ca = gp; // apex -> source(g)
        const vertex_descriptor c = m_intrinsic_mesh.target(gn);
        const std::size_t dc = m_nc.input_degree(c);
        const std::size_t q = wrap(m_nc.roundabout(ca) + (m_nc.n(ca) == -1 ? 1 : 0) +
                                       static_cast<std::size_t>(p - cA),
                                   dc);
        if (c.idx() != w || m_nc.input_halfedge_id(c, q) != H_opp)
          return error("tracing input edge " + std::to_string(in_edge) + " from vertex " +
                       std::to_string(u.idx()) + " ended at vertex " + std::to_string(c.idx()) +
                       " instead of " + std::to_string(w) + " (inconsistent normal coordinates)");
        W = C;
        break;
      }
    }
    out.m_edge_count[in_edge] = static_cast<std::uint32_t>(strip.size());
    // geometry: intersect the straight segment U W with every crossed edge
    const Planar_vector UW = W - U;
    const Unfolding_real len2 = planar_dot(UW, UW);
    const Point_3& p_u = m_out_points[u.idx()];
    const Point_3& p_w = m_out_points[w];
    const double L3 = std::sqrt(CGAL::to_double(CGAL::squared_distance(p_u, p_w)));
    if (!(len2 > 0) || !std::isfinite(static_cast<double>(len2)))
      return error("input edge " + std::to_string(in_edge) + " unfolds to a degenerate segment");
    // (a mollified input edge has the intrinsic length L3 + δ)
    const double L_in = L3 + m_tr.mollification_delta();
    const double unfold_err = std::abs(std::sqrt(static_cast<double>(len2)) - L_in) / L_in;
    if (unfold_err > out.m_stats.max_unfolding_error) out.m_stats.max_unfolding_error = unfold_err;
    const Unfolding_real inv_len2 = 1 / len2;
    Unfolding_real s_prev = 0;
    for (const Strip_crossing& sc : strip) {
      const Unfolding_real da = planar_cross(UW, sc.a - U), db = planar_cross(UW, sc.b - U);
      Unfolding_real tx;
      if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
        tx = da / (da - db);
      } else { // not transversal in floating point: take the nearer endpoint
        tx = std::abs(da) <= std::abs(db) ? 0.0 : 1.0;
        ++out.m_stats.clamped_parameters;
      }
      if (!(tx >= 0)) tx = 0;
      if (!(tx <= 1)) tx = 1;
      const Planar_vector X{sc.a.x + tx * (sc.b.x - sc.a.x), sc.a.y + tx * (sc.b.y - sc.a.y)};
      Unfolding_real s = planar_dot(X - U, UW) * inv_len2;
      if (!(s >= s_prev)) {
        if (s < s_prev) ++out.m_stats.clamped_parameters;
        s = s_prev;
      }
      if (!(s <= 1)) {
        s = 1;
        ++out.m_stats.clamped_parameters;
      }
      s_prev = s;
      cr[sc.id].edge_parameter = static_cast<double>(s);
      cr[sc.id].intrinsic_parameter = static_cast<double>(sc.forward ? tx : 1 - tx);
    }
    return true;
  }

  // ---------------------------------------------------------------------------
  // Vertex data of the crossings: 3D along the input edge, UV along the
  // intrinsic edge (the input vertices were written by check_input()).
  bool place_vertices() {
    const Crossing_record* cr = m_out.m_crossings.data();
    const std::uint32_t* ends = m_out.m_edge_ends.data();
    Point_3* P = m_out_points;
    for (std::size_t c = 0; c < m_crossing_count; ++c) {
      const std::uint32_t in_e = cr[c].input_edge;
      const double s = cr[c].edge_parameter;
      const Point_3& pa = P[ends[2 * in_e]];
      const Point_3& pb = P[ends[2 * in_e + 1]];
      const Point_3 p(pa.x() + s * (pb.x() - pa.x()), pa.y() + s * (pb.y() - pa.y()),
                      pa.z() + s * (pb.z() - pa.z()));
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        return error("crossing on intrinsic edge " + std::to_string(cr[c].intrinsic_edge) +
                     " got a non-finite position");
      P[m_vertex_count + c] = p;
      if (m_has_uv) {
        const halfedge_descriptor h(static_cast<Intrinsic_size>(2 * cr[c].intrinsic_edge));
        const Point_2& a = m_out_uvs[m_intrinsic_mesh.source(h).idx()];
        const Point_2& b = m_out_uvs[m_intrinsic_mesh.target(h).idx()];
        const double t = cr[c].intrinsic_parameter;
        m_out_uvs[m_vertex_count + c] =
            Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
      }
    }
    return true;
  }

  // ---------------------------------------------------------------------------
  // Slicing each intrinsic face into the pieces of its overlap with input
  // faces, written directly as Surface_mesh connectivity. Everything is
  // numbered in advance from the crossing counts: with C = Σ_e n⁺_e the result
  // has V + C vertices, F + 2C triangles (a face with k boundary points is cut
  // into k − 2 triangles) and E + 3C edges: the n⁺_e + 1 segments of each
  // intrinsic edge, then, per intrinsic face, its n⁺_ab + n⁺_bc + n⁺_ca inner
  // edges (the arcs of input edges first, then the fan diagonals of pieces).

  // subdivision vertex at slot k (from source(x)) of the side x
  std::uint32_t crossing_vertex(halfedge_descriptor x, int k) const {
    return static_cast<std::uint32_t>(m_vertex_count + crossing_id(x, k));
  }
  // subdivision halfedge along x on its segment s (0..n⁺(x)) counted from source(x)
  std::uint32_t segment_halfedge(halfedge_descriptor x, int s) const {
    // (segment n⁺ - s from source(halfedge(e)) if x is its opposite: e + first[e + 1] - s)
    const std::size_t e = x.idx() / 2;
    if (forward(x))
      return static_cast<std::uint32_t>(2 *
                                        (e + m_first_crossing[e] + static_cast<std::size_t>(s)));
    return static_cast<std::uint32_t>(
        2 * (e + m_first_crossing[e + 1] - static_cast<std::size_t>(s)) + 1);
  }
  // the same for an uncrossed side (its only segment)
  std::uint32_t uncrossed_halfedge(halfedge_descriptor x) const {
    const std::size_t e = x.idx() / 2;
    return static_cast<std::uint32_t>(2 * (e + m_first_crossing[e]) + x.idx() % 2);
  }

  // input face containing segment s (0..n⁺) of side x, counted from source(x)
  std::size_t segment_face(halfedge_descriptor x, int s) const {
    const int n = m_nc.n(x);
    const vertex_descriptor a = m_intrinsic_mesh.target(m_intrinsic_mesh.prev(x));
    if (n == -1) { // x is an input halfedge (else inconsistent coordinates: no face)
      const typename NC::Input_halfedge& ih =
          m_nc.input_halfedge(m_nc.input_halfedge_id(a, m_nc.roundabout(x)));
      return ih.target == m_intrinsic_mesh.target(x).idx() ? ih.face : npos;
    }
    if (n == 0) {
      const std::size_t d = m_nc.input_degree(a);
      return m_nc.input_halfedge(m_nc.input_halfedge_id(a, (m_nc.roundabout(x) + d - 1) % d)).face;
    }
    // side 0 of a crossing faces source(halfedge(e)), side 1 its target
    const std::size_t e = x.idx() / 2;
    std::uint32_t r;
    if (forward(x))
      r = s < n ? m_crossing_faces[m_first_crossing[e] + s][0]
                : m_crossing_faces[m_first_crossing[e] + n - 1][1];
    else
      r = s < n ? m_crossing_faces[m_first_crossing[e + 1] - 1 - s][1]
                : m_crossing_faces[m_first_crossing[e]][0];
    return r == unseen ? npos : std::size_t(r);
  }
  static std::uint32_t compact_face_id(std::size_t f) {
    return f == npos ? unseen : static_cast<std::uint32_t>(f);
  }

  // One triangle of the result: halfedges h0 (a -> b), h1 (b -> c), h2 (c -> a).
  void add_triangle(std::uint32_t h0, std::uint32_t h1, std::uint32_t h2, std::uint32_t a,
                    std::uint32_t b, std::uint32_t c, std::size_t in_face, std::size_t f,
                    bool test_area) {
    Out_mesh& mesh = m_out.m_mesh;
    const std::size_t k = m_next_face++;
    const Out_face fd(static_cast<Out_size>(k));
    const Out_halfedge g0(h0), g1(h1), g2(h2);
    mesh.set_halfedge(fd, g0);
    mesh.set_face(g0, fd);
    mesh.set_face(g1, fd);
    mesh.set_face(g2, fd);
    mesh.set_next(g0, g1);
    mesh.set_next(g1, g2);
    mesh.set_next(g2, g0);
    mesh.set_target(g0, Out_vertex(static_cast<Out_size>(b)));
    mesh.set_target(g1, Out_vertex(static_cast<Out_size>(c)));
    mesh.set_target(g2, Out_vertex(static_cast<Out_size>(a)));
    m_out_input_face[k] = in_face;
    m_out_intrinsic_face[k] = f;
    if (test_area) {
      const Point_3& p = m_out_points[a];
      const Point_3& q = m_out_points[b];
      const Point_3& r = m_out_points[c];
      const double ux = q.x() - p.x(), uy = q.y() - p.y(), uz = q.z() - p.z();
      const double vx = r.x() - p.x(), vy = r.y() - p.y(), vz = r.z() - p.z();
      const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      if (!(cx * cx + cy * cy + cz * cz > 0)) ++m_out.m_stats.zero_area_faces;
    }
  }

  bool slice_faces() {
    Subdivision& out = m_out;
    Out_mesh& mesh = out.m_mesh;
    const std::size_t ne = m_intrinsic_mesh.number_of_edges();
    const std::size_t nedges = ne + 3 * m_crossing_count;
    m_next_face = 0;
    m_next_inner_edge = ne + m_crossing_count;
    out.m_stats.zero_area_faces = 0;
    const std::size_t nf = m_intrinsic_mesh.number_of_faces();
    for (std::size_t fi = 0; fi < nf; ++fi) {
      const face_descriptor f(static_cast<Intrinsic_size>(fi));
      halfedge_descriptor g = m_intrinsic_mesh.halfedge(f);
      const halfedge_descriptor g0 = g, gn0 = m_intrinsic_mesh.next(g0),
                                gp0 = m_intrinsic_mesh.prev(g0);
      {
        const halfedge_descriptor gn = gn0, gp = gp0;
        if (m_nc.n(g) <= 0 && m_nc.n(gn) <= 0 && m_nc.n(gp) <= 0) {
          // one piece, the face, which is an input face: the one of the same index
          // (with the same first halfedge) unless flips moved it
          const std::uint32_t A = m_intrinsic_mesh.target(gp).idx(),
                              B = m_intrinsic_mesh.target(g).idx(),
                              C = m_intrinsic_mesh.target(gn).idx();
          std::size_t in_face = fi;
          if (B != m_nc.input_face_vertex(fi, 0) || C != m_nc.input_face_vertex(fi, 1) ||
              A != m_nc.input_face_vertex(fi, 2)) {
            in_face = segment_face(g, 0);
            if (in_face == npos)
              return face_error(fi, ": a piece was assigned to the border (inconsistent normal "
                                    "coordinates)");
          }
          if (m_next_face >= m_face_count)
            return face_error(fi, ": pieces do not match the crossing counts (internal error)");
          // (the area of an input face was tested in check_input())
          add_triangle(uncrossed_halfedge(g), uncrossed_halfedge(gn), uncrossed_halfedge(gp), A, B,
                       C, in_face, fi, m_input_float_degenerate);
          continue;
        }
      }
      Corner_counts cc;
      if (!m_nc.corner_counts(g, cc))
        return face_error(f.idx(), ": crossing numbers of no arc system");
      // rotate so that fans, if any, start at the apex (corner 2): the corner
      // counts rotate with the corners
      const int r = cc.fan[0] > 0 ? 1 : cc.fan[1] > 0 ? 2 : 0;
      if (r != 0) {
        g = r == 1 ? m_intrinsic_mesh.next(g) : m_intrinsic_mesh.prev(g);
        const Corner_counts c0 = cc;
        for (int i = 0; i < 3; ++i) {
          cc.fan[i] = c0.fan[(i + r) % 3];
          cc.cut[i] = c0.cut[(i + r) % 3];
        }
      }
      m_inner_edge_end =
          m_next_inner_edge +
          static_cast<std::size_t>(m_nc.crossings(g0) + m_nc.crossings(gn0) + m_nc.crossings(gp0));
      if (!slice_face(f.idx(), g, cc)) return false;
      if (m_next_inner_edge != m_inner_edge_end)
        return face_error(f.idx(), ": pieces do not match the crossing counts (internal error)");
    }
    if (m_next_face != m_face_count)
      return error("the pieces do not match the crossing counts (internal error)");
    // each vertex's halfedge: an incoming one, the border one at a border vertex,
    // whose border halfedge is linked here (border edges are uncrossed)
    for (std::size_t v = 0; v < m_vertex_count; ++v) {
      const vertex_descriptor vd(static_cast<Intrinsic_size>(v));
      halfedge_descriptor h = m_intrinsic_mesh.halfedge(vd);
      if (h == Intrinsic_mesh::null_halfedge()) continue; // isolated (not in a valid triangulation)
      if (m_tr.is_border(vd) && !m_intrinsic_mesh.is_border(h))
        for (halfedge_descriptor k : CGAL::halfedges_around_target(h, m_intrinsic_mesh))
          if (m_intrinsic_mesh.is_border(k)) {
            h = k;
            break;
          }
      const Out_vertex ov(static_cast<Out_size>(v));
      if (!m_intrinsic_mesh.is_border(h)) {
        mesh.set_halfedge(
            ov, Out_halfedge(segment_halfedge(h, m_nc.crossings(h)))); // ends at target(h)
        continue;
      }
      if (m_nc.n(h) != -1)
        return error("border edge " + std::to_string(h.idx() / 2) + " is crossed by input edges");
      const Out_halfedge b(uncrossed_halfedge(h));
      mesh.set_face(b, Out_mesh::null_face());
      mesh.set_target(b, ov);
      mesh.set_next(b, Out_halfedge(uncrossed_halfedge(m_intrinsic_mesh.next(h))));
      mesh.set_halfedge(ov, b);
    }
    // a crossing's: segment k of halfedge(e) (id e + c) ends at crossing c = first[e] + k
    const Crossing_record* cr = out.m_crossings.data();
    for (std::size_t c = 0; c < m_crossing_count; ++c)
      mesh.set_halfedge(Out_vertex(static_cast<Out_size>(m_vertex_count + c)),
                        Out_halfedge(static_cast<Out_size>(2 * (cr[c].intrinsic_edge + c))));
    // every halfedge must now be linked (its next is set: its target, never null,
    // is set along with it, by add_triangle() or above)
    for (Out_size i = 0; i < static_cast<Out_size>(2 * nedges); ++i) {
      const Out_halfedge h(i);
      if (mesh.next(h) == Out_mesh::null_halfedge())
        return error("subdivision halfedge " + std::to_string(i) +
                     " was not linked (internal error)");
    }
    return true;
  }

  // A convex piece of an intrinsic face, counterclockwise: its corners
  // (subdivision vertices) and, for each corner, the subdivision halfedge
  // from it to the next corner.
  struct Piece {
    std::uint32_t vertex[6], side[6];
    int size = 0;
    void add(std::uint32_t v, std::uint32_t h) {
      vertex[size] = v;
      side[size++] = h;
    }
  };

  // Writes piece p, which lies in the input face of segment s of side x, as
  // a fan of triangles from its first corner.
  bool add_piece(const Piece& p, halfedge_descriptor x, int s, std::size_t f) {
    const std::size_t in_face = segment_face(x, s);
    if (in_face == npos)
      return face_error(f,
                        ": a piece was assigned to the border (inconsistent normal coordinates)");
    const int m = p.size;
    std::uint32_t diag_prev = 0; // halfedge p0 -> p_i of the previous fan diagonal
    for (int i = 1; i + 1 < m; ++i) {
      if (m_next_face >= m_face_count || (i + 2 < m && m_next_inner_edge >= m_inner_edge_end))
        return face_error(f, ": pieces do not match the crossing counts (internal error)");
      const std::uint32_t e0 = i == 1 ? p.side[0] : diag_prev;
      const std::uint32_t e1 = p.side[i];
      std::uint32_t e2;
      if (i + 2 == m) {
        e2 = p.side[m - 1];
      } else {
        const std::uint32_t d =
            static_cast<std::uint32_t>(2 * m_next_inner_edge++); // p0 -> p_{i+1}
        e2 = d + 1;
        diag_prev = d;
      }
      add_triangle(e0, e1, e2, p.vertex[0], p.vertex[i], p.vertex[i + 1], in_face, f, true);
    }
    return true;
  }

  // The two subdivision halfedges of inner edge `id` (an arc or a diagonal).
  static std::uint32_t inner_forward(std::size_t id) { return static_cast<std::uint32_t>(2 * id); }
  static std::uint32_t inner_backward(std::size_t id) {
    return static_cast<std::uint32_t>(2 * id + 1);
  }

  // Corner v of a face, between the side `in` entering it (crossed n_in
  // times) and the side `out` leaving it, cut by c arcs: the inner edges
  // arcs, ..., arcs + c - 1, from the tip outwards.
  struct Corner {
    std::uint32_t v;
    halfedge_descriptor out, in;
    int c, n_in;
    std::size_t arcs;
  };

  // The pieces between the arcs cutting corner k: a triangle at the tip,
  // then quadrilaterals.
  bool slice_corner(const Corner& k, std::size_t f) {
    Piece tip;
    tip.add(k.v, segment_halfedge(k.out, 0));
    tip.add(crossing_vertex(k.out, 0), inner_forward(k.arcs));
    tip.add(crossing_vertex(k.in, k.n_in - 1), segment_halfedge(k.in, k.n_in));
    if (!add_piece(tip, k.out, 0, f)) return false;
    for (int i = 0; i + 1 < k.c; ++i) {
      Piece band;
      band.add(crossing_vertex(k.out, i), segment_halfedge(k.out, i + 1));
      band.add(crossing_vertex(k.out, i + 1), inner_forward(k.arcs + i + 1));
      band.add(crossing_vertex(k.in, k.n_in - 2 - i), segment_halfedge(k.in, k.n_in - 1 - i));
      band.add(crossing_vertex(k.in, k.n_in - 1 - i), inner_backward(k.arcs + i));
      if (!add_piece(band, k.out, i + 1, f)) return false;
    }
    return true;
  }

  // The boundary of a piece reaching corner k along side k.in: along the
  // outermost arc cutting it, if any (then leaving continues from the arc's
  // end on k.out), else through the corner itself.
  void enter_corner(Piece& p, const Corner& k) const {
    if (k.c > 0) p.add(crossing_vertex(k.in, k.n_in - k.c), inner_backward(k.arcs + k.c - 1));
  }
  void leave_corner(Piece& p, const Corner& k) const {
    if (k.c > 0)
      p.add(crossing_vertex(k.out, k.c - 1), segment_halfedge(k.out, k.c));
    else
      p.add(k.v, segment_halfedge(k.out, 0));
  }

  // Slices the crossed intrinsic face f into its pieces; g is rotated so
  // that fans, if any, start at the apex C = target(next(g)).
  bool slice_face(std::size_t f, halfedge_descriptor g, const Corner_counts& cc) {
    const halfedge_descriptor gn = m_intrinsic_mesh.next(g), gp = m_intrinsic_mesh.prev(g);
    const std::uint32_t A = m_intrinsic_mesh.target(gp).idx(), B = m_intrinsic_mesh.target(g).idx(),
                        C = m_intrinsic_mesh.target(gn).idx();
    const int nAB = m_nc.crossings(g), nBC = m_nc.crossings(gn), nCA = m_nc.crossings(gp);
    const int cA = cc.cut[0], cB = cc.cut[1], cC = cc.cut[2], eC = cc.fan[2];
    // inner edge ids of the arcs: corner A, corner B, corner C, fans from C.
    // Corner arc k runs from P_k (on the side leaving the corner) to Q_k (on
    // the side entering it); fan t runs from C to its point on AB.
    const std::size_t arcA = m_next_inner_edge, arcB = arcA + cA, arcC = arcB + cB,
                      fanC = arcC + cC;
    m_next_inner_edge = fanC + eC;
    const Corner corner_A{A, g, gp, cA, nCA, arcA}, corner_B{B, gn, g, cB, nAB, arcB},
        corner_C{C, gp, gn, cC, nBC, arcC};
    // the pieces cutting corners (none in most crossed faces: single fans)
    if (cA > 0 || cB > 0 || cC > 0)
      for (const Corner* k : {&corner_A, &corner_B, &corner_C})
        if (k->c > 0 && !slice_corner(*k, f)) return false;
    if (eC > 0) {
      for (int t = 0; t + 1 < eC; ++t) { // sector between fans t and t + 1
        Piece sector;
        sector.add(crossing_vertex(g, cA + t), segment_halfedge(g, cA + t + 1));
        sector.add(crossing_vertex(g, cA + t + 1), inner_backward(fanC + t + 1));
        sector.add(C, inner_forward(fanC + t));
        if (!add_piece(sector, g, cA + t + 1, f)) return false;
      }
      Piece left; // of the first fan
      leave_corner(left, corner_A);
      left.add(crossing_vertex(g, cA), inner_backward(fanC));
      left.add(C, segment_halfedge(gp, nCA - cA));
      enter_corner(left, corner_A);
      if (!add_piece(left, g, cA, f)) return false;
      Piece right; // of the last fan
      right.add(crossing_vertex(g, cA + eC - 1), segment_halfedge(g, cA + eC));
      enter_corner(right, corner_B);
      leave_corner(right, corner_B);
      right.add(C, inner_forward(fanC + eC - 1));
      return add_piece(right, g, cA + eC, f);
    }
    Piece central;
    leave_corner(central, corner_A);
    enter_corner(central, corner_B);
    leave_corner(central, corner_B);
    enter_corner(central, corner_C);
    leave_corner(central, corner_C);
    enter_corner(central, corner_A);
    return add_piece(central, g, cA, f);
  }

  const TriangleMesh& m_input_mesh;
  VertexPointMap m_input_points;
  const Tr& m_tr;
  const NC& m_nc;
  const UVs& m_uv;
  Subdivision& m_out;
  const Intrinsic_mesh& m_intrinsic_mesh;

  bool m_has_uv = false;
  // some input face has a rounded cross product of 0 (its pieces are then tested too)
  bool m_input_float_degenerate = true;
  std::size_t m_vertex_count = 0, m_crossing_count = 0;
  std::size_t m_walk_written = 0;              // entries of m_edge_walk written
  std::size_t m_input_edges_kept = 0;          // intrinsic edges with n = -1
  std::vector<std::uint32_t> m_first_crossing; // per intrinsic edge: its first crossing id
  // per crossing: the input faces on the side of source(halfedge(e)) and of its target
  std::vector<std::array<std::uint32_t, 2>> m_crossing_faces;
  std::size_t m_face_count = 0, m_next_face = 0, m_next_inner_edge = 0, m_inner_edge_end = 0;
  // the result's property arrays
  Point_3* m_out_points = nullptr;
  Point_2* m_out_uvs = nullptr;
  std::size_t* m_out_input_face = nullptr;
  std::size_t* m_out_intrinsic_face = nullptr;
};

} // namespace internal

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_COMMON_SUBDIVISION_BUILDER_H
