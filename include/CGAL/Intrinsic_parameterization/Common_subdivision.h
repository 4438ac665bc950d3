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
#include <CGAL/Intrinsic_parameterization/internal/Common_subdivision_builder.h>

#include <CGAL/Intrinsic_parameterization/internal/float_environment.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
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
  double seconds = 0; ///< whole extraction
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
  /// The `"v:uv"` property map (not `UV_map`, the optimizers' vector indexed by vertex index).
  typedef Mesh::Property_map<vertex_descriptor, Point_2> Vertex_uv_map;
  typedef Mesh::Property_map<face_descriptor, std::size_t> Face_index_map;

  /// False when the extraction failed; `error()` says why (naming the face
  /// or edge at fault) and the mesh is then empty.
  bool is_valid() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

  const Mesh& mesh() const { return m_mesh; }
  Mesh& mesh() { return m_mesh; }
  const Common_subdivision_statistics& statistics() const { return m_stats; }

  bool has_uv() const { return m_has_uv; }
  Vertex_uv_map uv_map() const { return m_uv; }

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
  Vertex_uv_map m_uv;
  Face_index_map m_input_face, m_intrinsic_face;
  std::vector<std::uint32_t> m_edge_ends; // source, target (source < target) of each input edge
  std::vector<std::uint32_t> m_edge_first, m_edge_count;
  std::vector<std::uint32_t> m_edge_walk; // vertex ids of the crossings, edge by edge
  std::vector<Crossing_record> m_crossings;
  /// \endcond
};

/// Extracts the common subdivision of the input mesh `tm` (vertex points
/// `vpm`) and the intrinsic triangulation `tr` built from it, whose normal
/// coordinates `nc` followed every flip. `uv` gives per-vertex UVs of the
/// intrinsic triangulation, indexed by vertex index: a `std::vector` of
/// `Eigen::Vector2d` or `Point_2` (anything with `x()`, `y()`), or a property
/// map keyed by `Intrinsic_triangulation::vertex_descriptor`. The result has
/// V + Σ_e max(n_e, 0) vertices.
///
/// Failures are reported by `Common_subdivision::error()`, never by NaN:
/// input faces of zero area (collinear or coinciding corners; accepted when
/// `tr.is_mollified()`, see `Intrinsic_triangulation::mollify()`: their
/// pieces then have zero 3D area), intrinsic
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
  const internal::Default_subnormals_guard ieee_subnormals; // (internal/float_environment.h)
  Common_subdivision out;
  internal::Common_subdivision_builder<GeomTraits, TriangleMesh, VertexPointMap, UVs,
                                       Common_subdivision>
      b(tm, vpm, tr, nc, uv, out);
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
