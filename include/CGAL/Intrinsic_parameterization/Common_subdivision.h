// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The common subdivision of the input mesh and an intrinsic triangulation:
// the ordinary triangle mesh whose pieces are the overlaps of input faces and
// intrinsic faces. Its combinatorics come only from the normal coordinates
// (Normal_coordinates.h): every input edge is traced through the intrinsic
// triangles with integer slot arithmetic. Floating point only places the
// crossings, by unfolding the strip of crossed intrinsic triangles from their
// lengths. A crossing gets its 3D position by interpolation along the input
// edge and its UV by interpolation along the intrinsic edge, so per-vertex
// UVs on the result reproduce the intrinsic parameterization exactly: the map
// is affine on every piece. This is what an OBJ export must contain for an
// independent checker to see the intrinsic energies.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_COMMON_SUBDIVISION_H
#define CGAL_INTRINSIC_PARAMETERIZATION_COMMON_SUBDIVISION_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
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
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// Where a vertex of the common subdivision lies on the input surface.
/// Either it is an input vertex (`input_vertex != npos`), or it is the
/// crossing of an input edge and an intrinsic edge: the point
/// (1 − t)·p(edge_source) + t·p(edge_target) with t = `edge_parameter`,
/// which is also the point at parameter `intrinsic_parameter` from
/// `source(halfedge(intrinsic_edge))` along the intrinsic edge.
struct Subdivision_vertex_location {
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  std::size_t input_vertex = npos;   ///< input vertex index, or npos for a crossing
  std::size_t input_edge = npos;     ///< input edge id (`Normal_coordinates` numbering)
  std::size_t edge_source = npos;    ///< input vertex index of the edge's source (the lower index)
  std::size_t edge_target = npos;    ///< input vertex index of the edge's target
  double edge_parameter = 0;         ///< t along the input edge, in [0, 1]
  std::size_t intrinsic_edge = npos; ///< intrinsic edge index (`tr.mesh()` edge index)
  double intrinsic_parameter = 0;    ///< t along the intrinsic edge, in [0, 1]
  bool is_input_vertex() const { return input_vertex != npos; }
};

/// Counts and timings of one extraction.
struct Common_subdivision_statistics {
  std::size_t input_vertices = 0;
  std::size_t input_faces = 0;
  std::size_t intrinsic_faces = 0;
  std::size_t crossings = 0; ///< Σ_e max(n_e, 0): vertices added to the input vertices
  std::size_t vertices = 0;  ///< = input_vertices + crossings
  std::size_t faces = 0;
  double vertex_ratio = 0; ///< vertices / input_vertices
  /// crossing parameters that left [0, 1] (or met a non-transversal layout)
  /// and were clamped, or were moved to keep the order along an edge
  std::size_t clamped_parameters = 0;
  /// max over traced input edges of | |unfolded u→w| − |input u→w| | / |input u→w|:
  /// how well the unfolded intrinsic strips reproduce the input geometry
  double max_unfolding_error = 0;
  /// faces whose three 3D points are collinear in floating point (possible only
  /// where crossings lie within rounding of each other; expected 0)
  std::size_t zero_area_faces = 0;
  double seconds = 0;          ///< whole extraction
  /// checking the input mesh and UVs against the triangulation, allocating
  /// the result and writing the input vertices into it
  double seconds_input = 0;
  double seconds_trace = 0;    ///< tracing and placing the crossings
  double seconds_slice = 0;    ///< slicing intrinsic faces into pieces (the mesh connectivity)
  double seconds_vertices = 0; ///< positions, locations and UVs of the vertices
};

/// \ingroup PkgIntrinsicParameterizationRef
/// The common subdivision of an input triangle mesh and an intrinsic
/// triangulation of it, as a `CGAL::Surface_mesh` with properties:
/// - `"v:uv"` (`Point_2`), when per-vertex UVs of the intrinsic triangulation
///   were given: affine on every piece, equal to the intrinsic map;
/// - `"f:input_face"` (`std::size_t`): the input face (position in `faces(tm)`)
///   containing the face;
/// - `"f:intrinsic_face"` (`std::size_t`): the intrinsic face (index in
///   `tr.mesh()`) containing it.
/// Vertex `i < input_vertices` is input vertex `i`, the others are crossings;
/// `location(v)` (or `location_map()`) says where a vertex lies, and
/// `input_edge_vertices(i)` lists the vertices along input edge `i` in order.
/// Produced by `make_common_subdivision()`.
class Common_subdivision {
 public:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  typedef Kernel::Point_3 Point_3;
  typedef Kernel::Point_2 Point_2;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef Mesh::Vertex_index vertex_descriptor;
  typedef Mesh::Face_index face_descriptor;
  typedef Mesh::Property_map<vertex_descriptor, Point_2> UV_map;
  typedef Mesh::Property_map<face_descriptor, std::size_t> Face_index_map;

  /// False when the extraction failed; `error()` says why (naming the face
  /// or edge at fault) and the mesh is then empty.
  bool is_valid() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

  const Mesh& mesh() const { return m_mesh; }
  Mesh& mesh() { return m_mesh; }
  const Common_subdivision_statistics& statistics() const { return m_stats; }

  bool has_uv() const { return m_has_uv; }
  UV_map uv_map() const { return m_uv; }

  /// Where vertex `v` lies on the input surface (computed from compact
  /// per-crossing records, not stored per vertex).
  Subdivision_vertex_location location(vertex_descriptor v) const {
    Subdivision_vertex_location loc;
    const std::size_t i = static_cast<std::size_t>(v.idx());
    if (i < m_stats.input_vertices) {
      loc.input_vertex = i;
      return loc;
    }
    const Crossing_record& c = m_crossings[i - m_stats.input_vertices];
    loc.input_edge = c.input_edge;
    loc.edge_source = m_edge_ends[2 * std::size_t(c.input_edge)];
    loc.edge_target = m_edge_ends[2 * std::size_t(c.input_edge) + 1];
    loc.edge_parameter = c.edge_parameter;
    loc.intrinsic_edge = c.intrinsic_edge;
    loc.intrinsic_parameter = c.intrinsic_parameter;
    return loc;
  }
  /// A readable property map (`get(map, v)`, `map[v]`, returning by value)
  /// over `location()`; it refers to this object, which must outlive it.
  class Location_map {
   public:
    typedef vertex_descriptor key_type;
    typedef Subdivision_vertex_location value_type;
    typedef Subdivision_vertex_location reference;
    typedef boost::readable_property_map_tag category;
    Location_map() = default;
    explicit Location_map(const Common_subdivision* s) : m_s(s) {}
    Subdivision_vertex_location operator[](vertex_descriptor v) const { return m_s->location(v); }
    friend Subdivision_vertex_location get(const Location_map& m, vertex_descriptor v) {
      return m[v];
    }

   private:
    const Common_subdivision* m_s = nullptr;
  };
  Location_map location_map() const { return Location_map(this); }
  Face_index_map input_face_map() const { return m_input_face; }
  Face_index_map intrinsic_face_map() const { return m_intrinsic_face; }

  /// Number of input edges (`Normal_coordinates` numbering).
  std::size_t number_of_input_edges() const { return m_edge_ends.size() / 2; }
  /// Endpoints (input vertex indices, source < target) of input edge `i`.
  std::size_t input_edge_source(std::size_t i) const { return m_edge_ends[2 * i]; }
  std::size_t input_edge_target(std::size_t i) const { return m_edge_ends[2 * i + 1]; }
  /// The subdivision vertices along input edge `i`, from its source to its
  /// target (both included).
  std::vector<vertex_descriptor> input_edge_vertices(std::size_t i) const {
    std::vector<vertex_descriptor> r;
    r.reserve(m_edge_count[i] + 2);
    r.push_back(vertex_descriptor(static_cast<Mesh::size_type>(m_edge_ends[2 * i])));
    for (std::size_t k = m_edge_first[i]; k < m_edge_first[i] + m_edge_count[i]; ++k)
      r.push_back(vertex_descriptor(static_cast<Mesh::size_type>(m_edge_walk[k])));
    r.push_back(vertex_descriptor(static_cast<Mesh::size_type>(m_edge_ends[2 * i + 1])));
    return r;
  }
  /// The input edges as polylines in UV (empty without UVs): the images of
  /// the input mesh's edges under the intrinsic parameterization.
  std::vector<std::vector<Point_2>> input_edge_polylines_uv() const {
    std::vector<std::vector<Point_2>> res;
    if (!m_has_uv) return res;
    res.resize(number_of_input_edges());
    for (std::size_t i = 0; i < res.size(); ++i)
      for (vertex_descriptor v : input_edge_vertices(i))
        res[i].push_back(m_uv[v]);
    return res;
  }

  /// \cond SKIP_IN_MANUAL
  // one per crossing (vertex input_vertices + id)
  struct Crossing_record {
    std::uint32_t input_edge, intrinsic_edge;
    double edge_parameter, intrinsic_parameter;
  };
  // filled by the extraction
  Mesh m_mesh;
  std::string m_error;
  Common_subdivision_statistics m_stats;
  bool m_has_uv = false;
  UV_map m_uv;
  Face_index_map m_input_face, m_intrinsic_face;
  std::vector<std::uint32_t> m_edge_ends; // source, target (source < target) of each input edge
  std::vector<std::uint32_t> m_edge_first, m_edge_count;
  std::vector<std::uint32_t> m_edge_walk; // vertex ids of the crossings, edge by edge
  std::vector<Crossing_record> m_crossings;
  /// \endcond
};

namespace internal {

struct No_uv {};

template <class TM>
struct Subdivision_is_surface_mesh : std::false_type {};
template <class P>
struct Subdivision_is_surface_mesh<CGAL::Surface_mesh<P>> : std::true_type {};

// UVs given as a vector (of Eigen::Vector2d, Point_2, anything with x(), y()).
template <class P>
inline bool subdivision_uv(const std::vector<P>& uv, std::size_t i, double& u, double& v) {
  if (i >= uv.size()) return false;
  u = CGAL::to_double(uv[i].x());
  v = CGAL::to_double(uv[i].y());
  return true;
}
// UVs given as a property map keyed by the triangulation's vertex descriptor.
template <class Map>
inline bool subdivision_uv(const Map& uv, std::size_t i, double& u, double& v) {
  typedef typename boost::property_traits<Map>::key_type Key;
  const auto p = get(uv, Key(i)); // vertex i of the triangulation
  u = CGAL::to_double(p.x());
  v = CGAL::to_double(p.y());
  return true;
}
inline bool subdivision_uv(const No_uv&, std::size_t, double&, double&) {
  return false;
}

// Precision of the unfolded strips. The error of a crossing grows along the
// strip, and in a thin intrinsic triangle it is amplified by the ratio of its
// length to its height; measured on the corpus (corpus_sweep, every mesh below
// 20k faces after Delaunay flipping) and on the repository meshes after
// random flips, long double changed no error figure of the subdivision
// (lengths ≤ 1.0e-13, energies ≤ 8.6e-15 relative with either), the errors
// being those of the flipped intrinsic lengths, while it made the tracing
// ~20% slower (x87 arithmetic, library square roots).
typedef double Sub_real;
struct Sub_v2 {
  Sub_real x, y;
};
inline Sub_v2 operator-(Sub_v2 a, Sub_v2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Sub_real sub_cross(Sub_v2 a, Sub_v2 b) {
  return a.x * b.y - a.y * b.x;
}
inline Sub_real sub_dot(Sub_v2 a, Sub_v2 b) {
  return a.x * b.x + a.y * b.y;
}

// Apex k of the triangle with sides l_ij, l_jk, l_ki in the frame where i is
// the origin and j = (1, 0), with y > 0 (Kahan's Heron for the height, one
// division).
inline Sub_v2 sub_unit_apex(double l_ij, double l_jk, double l_ki) {
  const Sub_real e = l_ij, b = l_jk, a = l_ki;
  Sub_real s[3] = {e, a, b};
  if (s[0] < s[1]) std::swap(s[0], s[1]);
  if (s[1] < s[2]) std::swap(s[1], s[2]);
  if (s[0] < s[1]) std::swap(s[0], s[1]);
  const Sub_real h = (s[0] + (s[1] + s[2])) * (s[2] - (s[0] - s[1])) * (s[2] + (s[0] - s[1])) *
                     (s[0] + (s[1] - s[2]));
  const Sub_real r = 1 / (2 * e * e);
  return {((e - b) * (e + b) + a * a) * r, h > 0 ? std::sqrt(h) * r : Sub_real(0)};
}

// Whether the points p, q, r (double coordinates) are certainly not
// collinear: a component of the rounded cross product (q − p) × (r − p)
// exceeds the bound 4.001·2⁻⁵³·(|a| + |b|) on its rounding error, where a and
// b are its two rounded products (three roundings each from the exact
// differences, one for the subtraction); the products must be far from
// underflow, and an overflow gives NaN, which fails. `zero` is set when
// all three rounded components are 0.
inline bool sub_surely_not_collinear(double px, double py, double pz, double qx, double qy,
                                     double qz, double rx, double ry, double rz, bool& zero) {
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

template <class GeomTraits, class TriangleMesh, class VertexPointMap, class UVs>
class Common_subdivision_builder {
  typedef Intrinsic_triangulation<GeomTraits> Tr;
  typedef Normal_coordinates<GeomTraits> NC;
  typedef typename Tr::Triangle_mesh TM;
  typedef typename TM::size_type TM_size;
  typedef typename Tr::halfedge_descriptor halfedge_descriptor;
  typedef typename Tr::edge_descriptor edge_descriptor;
  typedef typename Tr::vertex_descriptor vertex_descriptor;
  typedef typename Tr::face_descriptor face_descriptor;
  typedef Common_subdivision::Mesh Out_mesh;
  typedef Out_mesh::Halfedge_index Out_halfedge;
  typedef Out_mesh::Vertex_index Out_vertex;
  typedef Out_mesh::Face_index Out_face;
  typedef Out_mesh::size_type Out_size;
  typedef Common_subdivision::Point_3 Point_3;
  typedef Common_subdivision::Point_2 Point_2;
  static constexpr std::size_t npos = NC::npos;
  static constexpr std::uint32_t unseen = (std::numeric_limits<std::uint32_t>::max)();

  struct Strip_crossing {
    Sub_v2 a, b;      // unfolded positions of source(x) and target(x)
    std::uint32_t id; // crossing id
    bool forward;     // x == halfedge(edge(x))
  };
  // An arc of the fan at u = source(s) across next(s): input halfedge q (CCW
  // index at u), crossing next(s) at `slot` from its source.
  struct Fan_arc {
    std::uint32_t s, u, q;
    int slot;
  };

 public:
  Common_subdivision_builder(const TriangleMesh& tm, VertexPointMap vpm, const Tr& tr, const NC& nc,
                             const UVs& uv, Common_subdivision& out)
      : m_tm(tm), m_vpm(vpm), m_tr(tr), m_nc(nc), m_uv(uv), m_out(out), m_m(tr.mesh()) {}

  void run() {
    typedef std::chrono::steady_clock Clock;
    const auto t0 = Clock::now();
    if (!check_input()) return fail();
    const auto t_in = Clock::now();
    if (!trace_all()) return fail();
    const auto t1 = Clock::now();
    if (!place_vertices()) return fail();
    const auto t2 = Clock::now();
    if (!slice_all()) return fail();
    const auto t3 = Clock::now();
    Common_subdivision_statistics& st = m_out.m_stats;
    st.input_vertices = m_nv;
    st.input_faces = m_nc.number_of_input_faces();
    st.intrinsic_faces = m_m.number_of_faces();
    st.crossings = m_total;
    st.vertices = m_out.m_mesh.number_of_vertices();
    st.faces = m_out.m_mesh.number_of_faces();
    st.vertex_ratio = m_nv ? double(st.vertices) / double(m_nv) : 0.0;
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
    if (m_m.has_garbage()) // (flips never remove elements)
      return error("the intrinsic triangulation has removed elements");
    const std::size_t nv = m_tr.number_of_vertices();
    if (m_nc.number_of_input_vertices() != nv)
      return error("the normal coordinates do not match the triangulation's vertices");
    // crossing slots: edge e owns ids off[e] .. off[e] + n⁺_e - 1, from source(halfedge(e))
    const std::size_t ne = m_m.number_of_edges();
    m_off.resize(ne + 1);
    std::size_t total = 0, kept = 0;
    for (std::size_t e = 0; e < ne; ++e) {
      const int n = m_nc.n(edge_descriptor(static_cast<TM_size>(e)));
      m_off[e] = static_cast<std::uint32_t>(total);
      kept += n == -1 ? 1 : 0;
      total += static_cast<std::size_t>(n > 0 ? n : 0);
      if (total >= (std::numeric_limits<std::uint32_t>::max)() / 8)
        return error("the common subdivision would be too large for a Surface_mesh");
    }
    m_off[ne] = static_cast<std::uint32_t>(total);
    m_input_edges_in_tr = kept;
    m_nv = nv;
    m_total = total;
    // input vertex index = position in vertices(tm)
    if constexpr (Subdivision_is_surface_mesh<TriangleMesh>::value) {
      if (!m_tm.has_garbage())
        return check_input_with(
            [](typename TriangleMesh::Vertex_index v) { return static_cast<std::size_t>(v.idx()); },
            true);
    }
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor in_vertex;
    auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), m_tm);
    std::size_t count = 0;
    for (in_vertex v : vertices(m_tm))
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
    CGAL::Cartesian_converter<In_kernel, Common_subdivision::Kernel> to_out;
    const std::size_t nv = m_nv;
    std::size_t count;
    if constexpr (Subdivision_is_surface_mesh<TriangleMesh>::value)
      count = m_tm.number_of_vertices(); // (those of vertices(tm), without a walk over them)
    else
      count = static_cast<std::size_t>(std::distance(vertices(m_tm).begin(), vertices(m_tm).end()));
    if (count != nv)
      return error("the input mesh has " + std::to_string(count) +
                   " vertices, the intrinsic triangulation " + std::to_string(nv));
    if (!prepare_output()) return false;

    // input points, written directly as the first vertices of the result
    for (in_vertex v : vertices(m_tm)) {
      const std::size_t i = index(v);
      const Point_3 p = to_out(get(m_vpm, v));
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        return error("input vertex " + std::to_string(i) + " has a non-finite coordinate");
      m_points[i] = p;
    }
    // faces: same order and corners as when the normal coordinates were made;
    // zero-area faces are reported (no layout of them can place crossings)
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
        surely = sub_surely_not_collinear(p[0].x(), p[0].y(), p[0].z(), p[1].x(), p[1].y(),
                                          p[1].z(), p[2].x(), p[2].y(), p[2].z(), zero);
      if (zero) m_input_float_degenerate = true; // zero_area_faces counted per piece then
      if (!surely && collinear(p[0], p[1], p[2]))
        return error("input face " + std::to_string(f) + " (vertices " + std::to_string(c[0]) +
                     ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
                     ") has zero area: its corners are collinear or coincide, so crossings "
                     "inside it cannot be placed (remove or repair degenerate faces first)");
      return true;
    };
    std::size_t c[3];
    In_point p[3];
    if constexpr (Subdivision_is_surface_mesh<TriangleMesh>::value) {
      if (indexed) {
        const std::size_t nf_tm = m_tm.number_of_faces();
        if (nf_tm > nf) return error("the input mesh has more faces than the normal coordinates");
        if (nf_tm < nf) return error("the input mesh has fewer faces than the normal coordinates");
        for (std::size_t f = 0; f < nf; ++f) {
          typedef typename TriangleMesh::Face_index SF;
          const auto h0 = m_tm.halfedge(SF(static_cast<typename TriangleMesh::size_type>(f)));
          const auto h1 = m_tm.next(h0), h2 = m_tm.next(h1);
          if (m_tm.next(h2) != h0)
            return error("input face " + std::to_string(f) + " is not a triangle");
          const auto v0 = m_tm.target(h0), v1 = m_tm.target(h1), v2 = m_tm.target(h2);
          c[0] = v0.idx();
          c[1] = v1.idx();
          c[2] = v2.idx();
          p[0] = get(m_vpm, v0);
          p[1] = get(m_vpm, v1);
          p[2] = get(m_vpm, v2);
          if constexpr (std::is_same<typename In_kernel::FT, double>::value) {
            // the common case inline: same corners (in some rotation), surely not collinear
            const std::size_t n0 = m_nc.input_face_vertex(f, 0), n1 = m_nc.input_face_vertex(f, 1),
                              n2 = m_nc.input_face_vertex(f, 2);
            bool zero;
            if (((c[0] == n0 && c[1] == n1 && c[2] == n2) ||
                 (c[0] == n1 && c[1] == n2 && c[2] == n0) ||
                 (c[0] == n2 && c[1] == n0 && c[2] == n1)) &&
                sub_surely_not_collinear(p[0].x(), p[0].y(), p[0].z(), p[1].x(), p[1].y(), p[1].z(),
                                         p[2].x(), p[2].y(), p[2].z(), zero))
              continue;
          }
          if (!check_face(f, c, p)) return false;
        }
        return check_uv();
      }
    }
    std::size_t f = 0;
    for (in_face fd : faces(m_tm)) {
      if (f >= nf) return error("the input mesh has more faces than the normal coordinates");
      int k = 0;
      for (in_vertex v : CGAL::vertices_around_face(halfedge(fd, m_tm), m_tm)) {
        if (k == 3) return error("input face " + std::to_string(f) + " is not a triangle");
        c[k] = index(v);
        p[k] = get(m_vpm, v);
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
      for (std::size_t i = 0; i < m_nv; ++i) {
        if (!subdivision_uv(m_uv, i, u, v))
          return error("the UV array has fewer entries (" + std::to_string(i) + ") than vertices");
        if (!std::isfinite(u) || !std::isfinite(v))
          return error("the UV of vertex " + std::to_string(i) + " is not finite");
        m_uvs[i] = Point_2(u, v);
      }
    }
    m_side.resize(m_total);
    return true;
  }

  // Sizes the result from the crossing counts: V + C vertices, E + 3C edges,
  // F + 2C faces (see slice_all()), and creates its property maps.
  bool prepare_output() {
    Common_subdivision& out = m_out;
    Out_mesh& mesh = out.m_mesh;
    mesh.clear();
    const std::size_t nverts = m_nv + m_total;
    m_nfaces = m_m.number_of_faces() + 2 * m_total;
    const std::size_t nedges = m_m.number_of_edges() + 3 * m_total;
    if (nedges >= (std::numeric_limits<std::uint32_t>::max)() / 2)
      return error("the common subdivision would be too large for a Surface_mesh");
    mesh.resize(static_cast<Out_size>(nverts), static_cast<Out_size>(nedges),
                static_cast<Out_size>(m_nfaces));
    double u, v;
    m_has_uv = m_nv > 0 && subdivision_uv(m_uv, 0, u, v);
    out.m_has_uv = m_has_uv;
    if (m_has_uv) out.m_uv = mesh.add_property_map<Out_vertex, Point_2>("v:uv").first;
    out.m_input_face = mesh.add_property_map<Out_face, std::size_t>("f:input_face").first;
    out.m_intrinsic_face = mesh.add_property_map<Out_face, std::size_t>("f:intrinsic_face").first;
    // the property arrays are std::vectors: write them through plain pointers
    m_points = nverts ? &mesh.point(Out_vertex(0)) : nullptr;
    m_uvs = m_has_uv && nverts ? &out.m_uv[Out_vertex(0)] : nullptr;
    m_face_input = m_nfaces ? &out.m_input_face[Out_face(0)] : nullptr;
    m_face_intrinsic = m_nfaces ? &out.m_intrinsic_face[Out_face(0)] : nullptr;
    out.m_stats.input_vertices = m_nv;
    return true;
  }

  std::size_t crossing_id(halfedge_descriptor x, int k_from_source) const {
    const std::size_t e = x.idx() / 2;
    if (x.idx() % 2 == 0) return m_off[e] + static_cast<std::size_t>(k_from_source);
    return m_off[e + 1] - 1 - static_cast<std::size_t>(k_from_source);
  }
  bool forward(halfedge_descriptor x) const { return x.idx() % 2 == 0; } // x == halfedge(edge(x))

  // ---------------------------------------------------------------------------
  // Tracing: every input edge not coinciding with an intrinsic edge is traced
  // from its lower-index endpoint, combinatorially.
  bool trace_all() {
    const std::size_t n_in_edges = m_nc.number_of_input_edges();
    Common_subdivision& out = m_out;
    out.m_edge_ends.assign(m_nc.input_edge_vertices_data(),
                           m_nc.input_edge_vertices_data() + 2 * n_in_edges);
    out.m_edge_first.assign(n_in_edges, 0);
    out.m_edge_count.assign(n_in_edges, 0); // > 0 once traced
    out.m_edge_walk.resize(m_total);
    m_walk = 0;
    out.m_crossings.resize(m_total);
    Common_subdivision::Crossing_record* cr = out.m_crossings.data();
    for (std::size_t c = 0; c < m_total; ++c)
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
    arcs.reserve(2 * (n_in_edges - (std::min)(n_in_edges, m_input_edges_in_tr)));
    halfedge_descriptor inconsistent; // the first fan face of no arc system, if any
    const std::size_t ne = m_m.number_of_edges();
    for (std::size_t e = 0; e < ne && inconsistent == halfedge_descriptor(); ++e) {
      if (m_off[e + 1] == m_off[e]) continue; // uncrossed
      for (int side = 0; side < 2; ++side) {
        const halfedge_descriptor x(static_cast<TM_size>(2 * e + side));
        if (m_m.is_border(x)) continue;
        const halfedge_descriptor s = m_m.prev(x); // leaves the corner opposite x
        if (m_nc.crossings(x) <= m_nc.crossings(s) + m_nc.crossings(m_m.next(x))) continue;
        if (!list_fan(s, arcs)) {
          inconsistent = s;
          break;
        }
      }
    }
    if (!trace_fans(arcs, strip, traced)) return false;
    if (inconsistent != halfedge_descriptor())
      return face_error(m_m.face(inconsistent).idx(), ": crossing numbers of no arc system");
    if (traced + m_input_edges_in_tr != n_in_edges)
      return error(
          std::to_string(n_in_edges - (std::min)(n_in_edges, traced + m_input_edges_in_tr)) +
          " input edges were not found in the trace (inconsistent normal coordinates)");
    // every slot reached (each at most once: m_walk counts them); keep the order
    // along every intrinsic edge crossed more than once (exact from the slots)
    if (m_walk != m_total) return error("a crossing slot was not reached by any input edge");
    // (the slots of an edge are consecutive: a crossing follows the previous
    // one on its edge when both are on the same edge)
    for (std::size_t c = 1; c < m_total; ++c)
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
    const vertex_descriptor u = m_m.target(m_m.prev(s));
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
      const halfedge_descriptor s(static_cast<TM_size>(a.s));
      const vertex_descriptor u(static_cast<TM_size>(a.u));
      const std::size_t H = m_nc.input_halfedge_id(u, a.q);
      const typename NC::Input_halfedge ih = m_nc.input_halfedge(H);
      if (ih.edge >= n_in_edges || ih.target >= m_nv)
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
    return face_error(m_m.face(g).idx(),
                      " violates the strict triangle inequality: it cannot be laid out");
  }

  // Traces the input halfedge `ih` from u = source(h), crossing next(h) first,
  // at `slot` from its source.
  bool trace(halfedge_descriptor h, int slot, const typename NC::Input_halfedge& ih,
             std::size_t H_right, std::vector<Strip_crossing>& strip) {
    const vertex_descriptor u = m_m.target(m_m.prev(h));
    const std::size_t w = ih.target;
    const std::size_t H_opp = ih.opposite;
    const std::uint32_t in_edge = static_cast<std::uint32_t>(ih.edge);
    Common_subdivision& out = m_out;
    out.m_edge_first[in_edge] = static_cast<std::uint32_t>(m_walk);
    std::uint32_t* walk = out.m_edge_walk.data();
    // input faces left of the traced halfedge u->w and right of it
    const std::uint32_t face_left = face32(ih.face);
    const std::uint32_t face_right = face32(m_nc.input_halfedge(H_right).face);
    Common_subdivision::Crossing_record* cr = out.m_crossings.data();
    strip.clear();

    // first face (u, a, b): the arc leaves through a->b at `slot` from a (cut(a) + t
    // for arc t of the fan)
    halfedge_descriptor x = m_m.next(h);
    const std::array<double, 3> l0 = m_tr.face_lengths(h);
    if (!is_valid_triangle(l0[0], l0[1], l0[2])) return invalid_triangle(h);
    const Sub_v2 U{0, 0};
    const Sub_v2 A{l0[0], 0};
    const Sub_v2 B0 = sub_unit_apex(l0[0], l0[1], l0[2]);
    const Sub_v2 B{B0.x * A.x, B0.y * A.x};
    Sub_v2 xs = A, xt = B;
    int px = slot;
    Sub_v2 W{0, 0};
    for (std::size_t step = 0;; ++step) {
      const int nx = m_nc.crossings(x);
      if (px < 0 || px >= nx || step > m_total)
        return error("tracing input edge " + std::to_string(in_edge) + " from vertex " +
                     std::to_string(u.idx()) + " left the slots of intrinsic edge " +
                     std::to_string(x.idx() / 2) + " (inconsistent normal coordinates)");
      const std::size_t id = crossing_id(x, px);
      if (cr[id].input_edge != unseen)
        return error("crossing slot " + std::to_string(px) + " of intrinsic edge " +
                     std::to_string(x.idx() / 2) + " reached twice");
      cr[id].input_edge = in_edge;
      cr[id].intrinsic_edge = static_cast<std::uint32_t>(x.idx() / 2);
      const halfedge_descriptor g = m_m.opposite(x); // the face we enter
      // the input halfedge entering face(halfedge(e)) is u->w if g is that halfedge: its
      // left face lies on the side of source(halfedge(e)) along the edge
      if (forward(g))
        m_side[id] = {{face_left, face_right}};
      else
        m_side[id] = {{face_right, face_left}};
      walk[m_walk++] = static_cast<std::uint32_t>(m_nv + id); // each slot once: < m_total
      strip.push_back({xs, xt, static_cast<std::uint32_t>(id), forward(x)});
      if (m_m.is_border(g))
        return error("tracing input edge " + std::to_string(in_edge) +
                     " reached the border at intrinsic edge " + std::to_string(x.idx() / 2));
      const int p = nx - 1 - px; // slot from source(g)
      const Sub_v2 gs = xt, gt = xs;
      // apex of face(g) from the unfolded source and target of g (gt - gs has the
      // intrinsic length of g up to rounding)
      const std::array<double, 3> l = m_tr.face_lengths(g);
      if (!is_valid_triangle(l[0], l[1], l[2])) return invalid_triangle(g);
      const Sub_v2 L = sub_unit_apex(l[0], l[1], l[2]);
      const Sub_v2 d = gt - gs;
      const Sub_v2 C{gs.x + L.x * d.x - L.y * d.y, gs.y + L.x * d.y + L.y * d.x};
      if (!std::isfinite(static_cast<double>(C.x)) || !std::isfinite(static_cast<double>(C.y)))
        return error("intrinsic face " + std::to_string(m_m.face(g).idx()) +
                     " could not be laid out while tracing input edge " + std::to_string(in_edge));
      const halfedge_descriptor gn = m_m.next(g), gp = m_m.prev(g);
      Corner_counts cc;
      if (!internal::corner_counts(nx, m_nc.n(gn), m_nc.n(gp), cc))
        return face_error(m_m.face(g).idx(), ": crossing numbers of no arc system");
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
        const vertex_descriptor c = m_m.target(gn);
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
    const Sub_v2 UW = W - U;
    const Sub_real len2 = sub_dot(UW, UW);
    const Point_3& p_u = m_points[u.idx()];
    const Point_3& p_w = m_points[w];
    const double L3 = std::sqrt(CGAL::to_double(CGAL::squared_distance(p_u, p_w)));
    if (!(len2 > 0) || !std::isfinite(static_cast<double>(len2)))
      return error("input edge " + std::to_string(in_edge) + " unfolds to a degenerate segment");
    const double unfold_err = std::abs(std::sqrt(static_cast<double>(len2)) - L3) / L3;
    if (unfold_err > out.m_stats.max_unfolding_error) out.m_stats.max_unfolding_error = unfold_err;
    const Sub_real inv_len2 = 1 / len2;
    Sub_real s_prev = 0;
    for (const Strip_crossing& sc : strip) {
      const Sub_real da = sub_cross(UW, sc.a - U), db = sub_cross(UW, sc.b - U);
      Sub_real tx;
      if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
        tx = da / (da - db);
      } else { // not transversal in floating point: take the nearer endpoint
        tx = std::abs(da) <= std::abs(db) ? 0.0 : 1.0;
        ++out.m_stats.clamped_parameters;
      }
      if (!(tx >= 0)) tx = 0;
      if (!(tx <= 1)) tx = 1;
      const Sub_v2 X{sc.a.x + tx * (sc.b.x - sc.a.x), sc.a.y + tx * (sc.b.y - sc.a.y)};
      Sub_real s = sub_dot(X - U, UW) * inv_len2;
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
    const Common_subdivision::Crossing_record* cr = m_out.m_crossings.data();
    const std::uint32_t* ends = m_out.m_edge_ends.data();
    Point_3* P = m_points;
    for (std::size_t c = 0; c < m_total; ++c) {
      const std::uint32_t in_e = cr[c].input_edge;
      const double s = cr[c].edge_parameter;
      const Point_3& pa = P[ends[2 * in_e]];
      const Point_3& pb = P[ends[2 * in_e + 1]];
      const Point_3 p(pa.x() + s * (pb.x() - pa.x()), pa.y() + s * (pb.y() - pa.y()),
                      pa.z() + s * (pb.z() - pa.z()));
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        return error("crossing on intrinsic edge " + std::to_string(cr[c].intrinsic_edge) +
                     " got a non-finite position");
      P[m_nv + c] = p;
      if (m_has_uv) {
        const halfedge_descriptor h(static_cast<TM_size>(2 * cr[c].intrinsic_edge));
        const Point_2& a = m_uvs[m_m.source(h).idx()];
        const Point_2& b = m_uvs[m_m.target(h).idx()];
        const double t = cr[c].intrinsic_parameter;
        m_uvs[m_nv + c] = Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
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
  std::uint32_t pt(halfedge_descriptor x, int k) const {
    return static_cast<std::uint32_t>(m_nv + crossing_id(x, k));
  }
  // subdivision halfedge along x on its segment s (0..n⁺(x)) counted from source(x)
  std::uint32_t seg(halfedge_descriptor x, int s) const {
    // (segment n⁺ - s from source(halfedge(e)) if x is its opposite: e + off[e + 1] - s)
    const std::size_t e = x.idx() / 2;
    if (forward(x))
      return static_cast<std::uint32_t>(2 * (e + m_off[e] + static_cast<std::size_t>(s)));
    return static_cast<std::uint32_t>(2 * (e + m_off[e + 1] - static_cast<std::size_t>(s)) + 1);
  }
  // the same for an uncrossed side (its only segment)
  std::uint32_t seg0(halfedge_descriptor x) const {
    const std::size_t e = x.idx() / 2;
    return static_cast<std::uint32_t>(2 * (e + m_off[e]) + x.idx() % 2);
  }

  // input face containing segment s (0..n⁺) of side x, counted from source(x)
  std::size_t segment_face(halfedge_descriptor x, int s) const {
    const int n = m_nc.n(x);
    const vertex_descriptor a = m_m.target(m_m.prev(x));
    if (n == -1) { // x is an input halfedge (else inconsistent coordinates: no face)
      const typename NC::Input_halfedge& ih =
          m_nc.input_halfedge(m_nc.input_halfedge_id(a, m_nc.roundabout(x)));
      return ih.target == m_m.target(x).idx() ? ih.face : npos;
    }
    if (n == 0) {
      const std::size_t d = m_nc.input_degree(a);
      return m_nc.input_halfedge(m_nc.input_halfedge_id(a, (m_nc.roundabout(x) + d - 1) % d)).face;
    }
    // side 0 of a crossing faces source(halfedge(e)), side 1 its target
    const std::size_t e = x.idx() / 2;
    std::uint32_t r;
    if (forward(x))
      r = s < n ? m_side[m_off[e] + s][0] : m_side[m_off[e] + n - 1][1];
    else
      r = s < n ? m_side[m_off[e + 1] - 1 - s][1] : m_side[m_off[e]][0];
    return r == unseen ? npos : std::size_t(r);
  }
  static std::uint32_t face32(std::size_t f) {
    return f == npos ? unseen : static_cast<std::uint32_t>(f);
  }

  // One triangle of the result: halfedges h0 (a -> b), h1 (b -> c), h2 (c -> a).
  void triangle(std::uint32_t h0, std::uint32_t h1, std::uint32_t h2, std::uint32_t a,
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
    m_face_input[k] = in_face;
    m_face_intrinsic[k] = f;
    if (test_area) {
      const Point_3& p = m_points[a];
      const Point_3& q = m_points[b];
      const Point_3& r = m_points[c];
      const double ux = q.x() - p.x(), uy = q.y() - p.y(), uz = q.z() - p.z();
      const double vx = r.x() - p.x(), vy = r.y() - p.y(), vz = r.z() - p.z();
      const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      if (!(cx * cx + cy * cy + cz * cz > 0)) ++m_out.m_stats.zero_area_faces;
    }
  }

  // A convex piece: vertices pv[0..m) and the halfedges pe[i] from pv[i] to
  // pv[i + 1]; it lies in the input face of segment s of side x.
  bool piece(const std::uint32_t* pv, const std::uint32_t* pe, int m, halfedge_descriptor x, int s,
             std::size_t f) {
    const std::size_t in_face = segment_face(x, s);
    if (in_face == npos)
      return face_error(f,
                        ": a piece was assigned to the border (inconsistent normal coordinates)");
    std::uint32_t diag_prev = 0; // halfedge p0 -> p_i of the previous fan diagonal
    for (int i = 1; i + 1 < m; ++i) {
      if (m_next_face >= m_nfaces || (i + 2 < m && m_next_inner >= m_inner_end))
        return face_error(f, ": pieces do not match the crossing counts (internal error)");
      const std::uint32_t e0 = i == 1 ? pe[0] : diag_prev;
      const std::uint32_t e1 = pe[i];
      std::uint32_t e2;
      if (i + 2 == m) {
        e2 = pe[m - 1];
      } else {
        const std::uint32_t d = static_cast<std::uint32_t>(2 * m_next_inner++); // p0 -> p_{i+1}
        e2 = d + 1;
        diag_prev = d;
      }
      triangle(e0, e1, e2, pv[0], pv[i], pv[i + 1], in_face, f, true);
    }
    return true;
  }

  bool slice_all() {
    Common_subdivision& out = m_out;
    Out_mesh& mesh = out.m_mesh;
    const std::size_t ne = m_m.number_of_edges();
    const std::size_t nedges = ne + 3 * m_total;
    m_next_face = 0;
    m_next_inner = ne + m_total;
    out.m_stats.zero_area_faces = 0;
    const std::size_t nf = m_m.number_of_faces();
    for (std::size_t fi = 0; fi < nf; ++fi) {
      const face_descriptor f(static_cast<TM_size>(fi));
      halfedge_descriptor g = m_m.halfedge(f);
      const halfedge_descriptor g0 = g, gn0 = m_m.next(g0), gp0 = m_m.prev(g0);
      {
        const halfedge_descriptor gn = gn0, gp = gp0;
        if (m_nc.n(g) <= 0 && m_nc.n(gn) <= 0 && m_nc.n(gp) <= 0) {
          // one piece, the face, which is an input face: the one of the same index
          // (with the same first halfedge) unless flips moved it
          const std::uint32_t A = m_m.target(gp).idx(), B = m_m.target(g).idx(),
                              C = m_m.target(gn).idx();
          std::size_t in_face = fi;
          if (B != m_nc.input_face_vertex(fi, 0) || C != m_nc.input_face_vertex(fi, 1) ||
              A != m_nc.input_face_vertex(fi, 2)) {
            in_face = segment_face(g, 0);
            if (in_face == npos)
              return face_error(fi, ": a piece was assigned to the border (inconsistent normal "
                                    "coordinates)");
          }
          if (m_next_face >= m_nfaces)
            return face_error(fi, ": pieces do not match the crossing counts (internal error)");
          // (the area of an input face was tested in check_input())
          triangle(seg0(g), seg0(gn), seg0(gp), A, B, C, in_face, fi, m_input_float_degenerate);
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
        g = r == 1 ? m_m.next(g) : m_m.prev(g);
        const Corner_counts c0 = cc;
        for (int i = 0; i < 3; ++i) {
          cc.fan[i] = c0.fan[(i + r) % 3];
          cc.cut[i] = c0.cut[(i + r) % 3];
        }
      }
      m_inner_end =
          m_next_inner +
          static_cast<std::size_t>(m_nc.crossings(g0) + m_nc.crossings(gn0) + m_nc.crossings(gp0));
      if (!slice(f.idx(), g, cc)) return false;
      if (m_next_inner != m_inner_end)
        return face_error(f.idx(), ": pieces do not match the crossing counts (internal error)");
    }
    if (m_next_face != m_nfaces)
      return error("the pieces do not match the crossing counts (internal error)");
    // each vertex's halfedge: an incoming one, the border one at a border vertex,
    // whose border halfedge is linked here (border edges are uncrossed)
    for (std::size_t v = 0; v < m_nv; ++v) {
      const vertex_descriptor vd(static_cast<TM_size>(v));
      halfedge_descriptor h = m_m.halfedge(vd);
      if (h == TM::null_halfedge()) continue; // isolated (not in a valid triangulation)
      if (m_tr.is_border(vd) && !m_m.is_border(h))
        for (halfedge_descriptor k : CGAL::halfedges_around_target(h, m_m))
          if (m_m.is_border(k)) {
            h = k;
            break;
          }
      const Out_vertex ov(static_cast<Out_size>(v));
      if (!m_m.is_border(h)) {
        mesh.set_halfedge(ov, Out_halfedge(seg(h, m_nc.crossings(h)))); // ends at target(h)
        continue;
      }
      if (m_nc.n(h) != -1)
        return error("border edge " + std::to_string(h.idx() / 2) + " is crossed by input edges");
      const Out_halfedge b(seg0(h));
      mesh.set_face(b, Out_mesh::null_face());
      mesh.set_target(b, ov);
      mesh.set_next(b, Out_halfedge(seg0(m_m.next(h))));
      mesh.set_halfedge(ov, b);
    }
    // a crossing's: segment k of halfedge(e) (id e + c) ends at crossing c = off[e] + k
    const Common_subdivision::Crossing_record* cr = out.m_crossings.data();
    for (std::size_t c = 0; c < m_total; ++c)
      mesh.set_halfedge(Out_vertex(static_cast<Out_size>(m_nv + c)),
                        Out_halfedge(static_cast<Out_size>(2 * (cr[c].intrinsic_edge + c))));
    // every halfedge must now be linked (its next is set: its target, never null,
    // is set along with it, by triangle() or above)
    for (Out_size i = 0; i < static_cast<Out_size>(2 * nedges); ++i) {
      const Out_halfedge h(i);
      if (mesh.next(h) == Out_mesh::null_halfedge())
        return error("subdivision halfedge " + std::to_string(i) +
                     " was not linked (internal error)");
    }
    return true;
  }

  bool slice(std::size_t f, halfedge_descriptor g, const Corner_counts& cc) {
    const halfedge_descriptor gn = m_m.next(g), gp = m_m.prev(g);
    const std::uint32_t A = m_m.target(gp).idx(), B = m_m.target(g).idx(), C = m_m.target(gn).idx();
    const int nAB = m_nc.crossings(g), nBC = m_nc.crossings(gn), nCA = m_nc.crossings(gp);
    const int cA = cc.cut[0], cB = cc.cut[1], cC = cc.cut[2], eC = cc.fan[2];
    // inner edge ids of the arcs: corner A, corner B, corner C, fans from C.
    // Corner arc k runs from P_k (on the side leaving the corner) to Q_k (on
    // the side entering it); fan t runs from C to its point on AB.
    const std::size_t arcA = m_next_inner, arcB = arcA + cA, arcC = arcB + cB, fanC = arcC + cC;
    m_next_inner = fanC + eC;
    auto fwd = [](std::size_t id) { return static_cast<std::uint32_t>(2 * id); };
    auto rev = [](std::size_t id) { return static_cast<std::uint32_t>(2 * id + 1); };
    std::uint32_t pv[6], pe[6];
    // the pieces cutting corners (none in most crossed faces: single fans)
    if (cA > 0 || cB > 0 || cC > 0) {
      const struct {
        std::uint32_t v;
        halfedge_descriptor out, in;
        int c, n_in;
        std::size_t arcs;
      } corners[3] = {
          {A, g, gp, cA, nCA, arcA}, {B, gn, g, cB, nAB, arcB}, {C, gp, gn, cC, nBC, arcC}};
      for (const auto& k : corners) {
        if (k.c == 0) continue;
        pv[0] = k.v;
        pv[1] = pt(k.out, 0);
        pv[2] = pt(k.in, k.n_in - 1);
        pe[0] = seg(k.out, 0);
        pe[1] = fwd(k.arcs);
        pe[2] = seg(k.in, k.n_in);
        if (!piece(pv, pe, 3, k.out, 0, f)) return false;
        for (int i = 0; i + 1 < k.c; ++i) {
          pv[0] = pt(k.out, i);
          pv[1] = pt(k.out, i + 1);
          pv[2] = pt(k.in, k.n_in - 2 - i);
          pv[3] = pt(k.in, k.n_in - 1 - i);
          pe[0] = seg(k.out, i + 1);
          pe[1] = fwd(k.arcs + i + 1);
          pe[2] = seg(k.in, k.n_in - 1 - i);
          pe[3] = rev(k.arcs + i);
          if (!piece(pv, pe, 4, k.out, i + 1, f)) return false;
        }
      }
    }
    int m = 0;
    if (eC > 0) {
      for (int t = 0; t + 1 < eC; ++t) { // sector between fans t and t + 1
        pv[0] = pt(g, cA + t);
        pv[1] = pt(g, cA + t + 1);
        pv[2] = C;
        pe[0] = seg(g, cA + t + 1);
        pe[1] = rev(fanC + t + 1);
        pe[2] = fwd(fanC + t);
        if (!piece(pv, pe, 3, g, cA + t + 1, f)) return false;
      }
      // left of the first fan
      pv[m] = cA > 0 ? pt(g, cA - 1) : A;
      pe[m++] = seg(g, cA);
      pv[m] = pt(g, cA);
      pe[m++] = rev(fanC);
      pv[m] = C;
      pe[m++] = seg(gp, nCA - cA);
      if (cA > 0) {
        pv[m] = pt(gp, nCA - cA);
        pe[m++] = rev(arcA + cA - 1);
      }
      if (!piece(pv, pe, m, g, cA, f)) return false;
      // right of the last fan
      m = 0;
      pv[m] = pt(g, cA + eC - 1);
      pe[m++] = seg(g, cA + eC);
      if (cB > 0) {
        pv[m] = pt(g, nAB - cB);
        pe[m++] = rev(arcB + cB - 1);
        pv[m] = pt(gn, cB - 1);
        pe[m++] = seg(gn, cB);
      } else {
        pv[m] = B;
        pe[m++] = seg(gn, 0);
      }
      pv[m] = C;
      pe[m++] = fwd(fanC + eC - 1);
      return piece(pv, pe, m, g, cA + eC, f);
    }
    // the central piece
    pv[m] = cA > 0 ? pt(g, cA - 1) : A;
    pe[m++] = seg(g, cA);
    if (cB > 0) {
      pv[m] = pt(g, nAB - cB);
      pe[m++] = rev(arcB + cB - 1);
      pv[m] = pt(gn, cB - 1);
      pe[m++] = seg(gn, cB);
    } else {
      pv[m] = B;
      pe[m++] = seg(gn, 0);
    }
    if (cC > 0) {
      pv[m] = pt(gn, nBC - cC);
      pe[m++] = rev(arcC + cC - 1);
      pv[m] = pt(gp, cC - 1);
      pe[m++] = seg(gp, cC);
    } else {
      pv[m] = C;
      pe[m++] = seg(gp, 0);
    }
    if (cA > 0) {
      pv[m] = pt(gp, nCA - cA);
      pe[m++] = rev(arcA + cA - 1);
    }
    return piece(pv, pe, m, g, cA, f);
  }

  const TriangleMesh& m_tm;
  VertexPointMap m_vpm;
  const Tr& m_tr;
  const NC& m_nc;
  const UVs& m_uv;
  Common_subdivision& m_out;
  const TM& m_m;

  bool m_has_uv = false;
  // some input face has a rounded cross product of 0 (its pieces are then tested too)
  bool m_input_float_degenerate = true;
  std::size_t m_nv = 0, m_total = 0;
  std::size_t m_walk = 0;              // entries of m_edge_walk written
  std::size_t m_input_edges_in_tr = 0; // intrinsic edges with n = -1
  std::vector<std::uint32_t> m_off;    // per intrinsic edge: its first crossing id
  // per crossing: the input faces on the side of source(halfedge(e)) and of its target
  std::vector<std::array<std::uint32_t, 2>> m_side;
  std::size_t m_nfaces = 0, m_next_face = 0, m_next_inner = 0, m_inner_end = 0;
  // the result's property arrays
  Point_3* m_points = nullptr;
  Point_2* m_uvs = nullptr;
  std::size_t* m_face_input = nullptr;
  std::size_t* m_face_intrinsic = nullptr;
};

} // namespace internal

/// Extracts the common subdivision of the input mesh `tm` (vertex points
/// `vpm`) and the intrinsic triangulation `tr` built from it, whose normal
/// coordinates `nc` followed every flip. `uv` gives per-vertex UVs of the
/// intrinsic triangulation, indexed by vertex index: a `std::vector` of
/// `Eigen::Vector2d` or `Point_2` (anything with `x()`, `y()`), or a property
/// map keyed by `Intrinsic_triangulation::vertex_descriptor`. The result has
/// V + Σ_e max(n_e, 0) vertices.
///
/// Failures are reported by `Common_subdivision::error()`, never by NaN:
/// input faces of zero area (collinear or coinciding corners), intrinsic
/// triangles violating the triangle inequality among those crossed by input
/// edges (the only ones laid out: an uncrossed intrinsic triangle is an input
/// face and is output as such), a mesh that is not the one the triangulation
/// was built from, non-finite points or UVs, inconsistent normal coordinates.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (the input mesh)
/// \tparam VertexPointMap a readable property map from its vertices to points
template <class TriangleMesh, class VertexPointMap, class GeomTraits, class UVs>
Common_subdivision make_common_subdivision(const TriangleMesh& tm, VertexPointMap vpm,
                                           const Intrinsic_triangulation<GeomTraits>& tr,
                                           const Normal_coordinates<GeomTraits>& nc,
                                           const UVs& uv) {
  Common_subdivision out;
  internal::Common_subdivision_builder<GeomTraits, TriangleMesh, VertexPointMap, UVs> b(
      tm, vpm, tr, nc, uv, out);
  b.run();
  return out;
}

/// Same, with the internal vertex point map of `tm`.
template <class TriangleMesh, class GeomTraits, class UVs>
Common_subdivision
make_common_subdivision(const TriangleMesh& tm, const Intrinsic_triangulation<GeomTraits>& tr,
                        const Normal_coordinates<GeomTraits>& nc, const UVs& uv) {
  return make_common_subdivision(tm, get(CGAL::vertex_point, tm), tr, nc, uv);
}

/// Same, without UVs (no `"v:uv"` map).
template <class TriangleMesh, class GeomTraits>
Common_subdivision make_common_subdivision(const TriangleMesh& tm,
                                           const Intrinsic_triangulation<GeomTraits>& tr,
                                           const Normal_coordinates<GeomTraits>& nc) {
  return make_common_subdivision(tm, get(CGAL::vertex_point, tm), tr, nc, internal::No_uv());
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_COMMON_SUBDIVISION_H
