// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Input validation: is a face graph a usable input for intrinsic
// parameterization, i.e. one connected triangulated topological disk with
// finite coordinates and no exactly degenerate triangle? Every failure is
// reported as a code plus a message that names the offending element (vertex,
// edge or face index), so that a user can find and fix it. Nothing here
// throws, asserts on user input, or prints. Geometric decisions (coincident
// points, collinear corners) use the exact predicates of the point's kernel.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_VALIDATE_MESH_H
#define CGAL_INTRINSIC_PARAMETERIZATION_VALIDATE_MESH_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// Why an input was rejected (or `OK`). The message table of
/// `validation_code_message()` is a `switch` over this enum, so that it cannot
/// drift out of step with it.
enum class Validation_code {
  OK = 0,          ///< valid input
  FILE_UNREADABLE, ///< the file cannot be opened, has an unsupported extension, or cannot be parsed
  EMPTY_MESH,      ///< no vertex or no face
  INVALID_FACE_INDEX,       ///< a face refers to a vertex index that does not exist
  NON_FINITE_COORDINATE,    ///< a coordinate is NaN or infinite
  NON_MANIFOLD_EDGE,        ///< an edge is shared by more than two faces
  NON_MANIFOLD_VERTEX,      ///< the faces around a vertex form more than one fan
  INCONSISTENT_ORIENTATION, ///< two faces traverse a shared edge in the same direction
  MULTIPLE_COMPONENTS,      ///< more than one connected component
  NO_BOUNDARY,              ///< the surface is closed
  MULTIPLE_BOUNDARIES,      ///< more than one boundary loop (e.g. an annulus)
  NONZERO_GENUS,            ///< one component, one boundary loop, but handles (not a disk)
  ZERO_LENGTH_EDGE,         ///< the two endpoints of an edge are at the same position
  DEGENERATE_FACE,          ///< a face has collinear corners or repeats a vertex
  NON_TRIANGLE_FACE,        ///< a face has more than three vertices
  ISOLATED_VERTEX           ///< a vertex is used by no face
};

/// Number of enumerators of `Validation_code` (keep `ISOLATED_VERTEX` last).
constexpr std::size_t number_of_validation_codes =
    static_cast<std::size_t>(Validation_code::ISOLATED_VERTEX) + 1;

/// A one-sentence, element-independent description of `code`. The element
/// itself is named in `Validation_result::message`.
inline const char* validation_code_message(Validation_code code) {
  switch (code) {
  case Validation_code::OK:
    return "the mesh is a valid disk-topology triangle mesh";
  case Validation_code::FILE_UNREADABLE:
    return "the file could not be opened or parsed";
  case Validation_code::EMPTY_MESH:
    return "the mesh has no vertex or no face";
  case Validation_code::INVALID_FACE_INDEX:
    return "a face refers to a vertex index that does not exist";
  case Validation_code::NON_FINITE_COORDINATE:
    return "a vertex has a non-finite (NaN or infinite) coordinate";
  case Validation_code::NON_MANIFOLD_EDGE:
    return "an edge is shared by more than two faces";
  case Validation_code::NON_MANIFOLD_VERTEX:
    return "the faces around a vertex do not form a single fan";
  case Validation_code::INCONSISTENT_ORIENTATION:
    return "two faces traverse a shared edge in the same direction (inconsistent orientation)";
  case Validation_code::MULTIPLE_COMPONENTS:
    return "the mesh has more than one connected component";
  case Validation_code::NO_BOUNDARY:
    return "the mesh is closed; a disk needs exactly one boundary loop";
  case Validation_code::MULTIPLE_BOUNDARIES:
    return "the mesh has more than one boundary loop";
  case Validation_code::NONZERO_GENUS:
    return "the mesh has one boundary loop but handles: it is not a topological disk";
  case Validation_code::ZERO_LENGTH_EDGE:
    return "an edge has zero length (its two endpoints coincide)";
  case Validation_code::DEGENERATE_FACE:
    return "a face is degenerate (collinear corners or a repeated vertex)";
  case Validation_code::NON_TRIANGLE_FACE:
    return "a face is not a triangle";
  case Validation_code::ISOLATED_VERTEX:
    return "a vertex is not used by any face";
  }
  return "unknown validation code";
}

/// The enumerator's name as written in the source, e.g. `"NON_MANIFOLD_EDGE"`
/// (for logs and command-line output).
inline const char* validation_code_name(Validation_code code) {
  switch (code) {
  case Validation_code::OK:
    return "OK";
  case Validation_code::FILE_UNREADABLE:
    return "FILE_UNREADABLE";
  case Validation_code::EMPTY_MESH:
    return "EMPTY_MESH";
  case Validation_code::INVALID_FACE_INDEX:
    return "INVALID_FACE_INDEX";
  case Validation_code::NON_FINITE_COORDINATE:
    return "NON_FINITE_COORDINATE";
  case Validation_code::NON_MANIFOLD_EDGE:
    return "NON_MANIFOLD_EDGE";
  case Validation_code::NON_MANIFOLD_VERTEX:
    return "NON_MANIFOLD_VERTEX";
  case Validation_code::INCONSISTENT_ORIENTATION:
    return "INCONSISTENT_ORIENTATION";
  case Validation_code::MULTIPLE_COMPONENTS:
    return "MULTIPLE_COMPONENTS";
  case Validation_code::NO_BOUNDARY:
    return "NO_BOUNDARY";
  case Validation_code::MULTIPLE_BOUNDARIES:
    return "MULTIPLE_BOUNDARIES";
  case Validation_code::NONZERO_GENUS:
    return "NONZERO_GENUS";
  case Validation_code::ZERO_LENGTH_EDGE:
    return "ZERO_LENGTH_EDGE";
  case Validation_code::DEGENERATE_FACE:
    return "DEGENERATE_FACE";
  case Validation_code::NON_TRIANGLE_FACE:
    return "NON_TRIANGLE_FACE";
  case Validation_code::ISOLATED_VERTEX:
    return "ISOLATED_VERTEX";
  }
  return "UNKNOWN";
}

/// Outcome of a validation. `message` names the first offending element in
/// index order (0-based vertex and face indices, in file order for meshes
/// read by `read_disk_mesh()`); `notices` lists repairs that were applied or
/// facts worth knowing that did not prevent success.
struct Validation_result {
  Validation_code code = Validation_code::OK; ///< `OK` or the first failure found
  std::string message;                        ///< what failed, naming the element
  std::vector<std::string> notices;           ///< non-fatal remarks and applied repairs

  /// `true` iff `code == Validation_code::OK`.
  bool ok() const { return code == Validation_code::OK; }
};

/// Options of `validate_disk_triangle_mesh()` and `read_disk_mesh()`.
struct Validation_options {
  /// When reading a file, refuse to repair: a non-triangle face gives
  /// `NON_TRIANGLE_FACE` and an isolated vertex `ISOLATED_VERTEX` instead of a
  /// notice. (`validate_disk_triangle_mesh()` never repairs, so both are
  /// always errors there.)
  bool strict = false;
  /// Accept exactly degenerate triangles: collinear corners
  /// (`DEGENERATE_FACE`) and edges whose endpoints coincide
  /// (`ZERO_LENGTH_EDGE`, which makes its faces degenerate). They are then
  /// counted in a notice. Downstream intrinsic algorithms need strictly valid
  /// triangles, so this is only for callers that handle such faces themselves.
  bool allow_degenerate_faces = false;
  /// `true` (default): one component, one boundary loop, genus 0 (a disk).
  /// `false`: any number of components, boundary loops and handles, i.e. any
  /// orientable 2-manifold triangle mesh (what `compute_cut_graph()` cuts
  /// into disks); the other checks are the same.
  bool require_disk = true;
  /// When reading a file, also apply CGAL's polygon soup repairs
  /// (`Polygon_mesh_processing::repair_polygon_soup()` and
  /// `orient_polygon_soup()`: duplicate points merged, degenerate and
  /// duplicate faces removed, faces reoriented, non-manifold vertices and
  /// edges split), each reported in a notice; a non-orientable surface stays
  /// refused. Vertex indices then refer to the repaired mesh. Off by default.
  bool repair = false;
};

namespace internal {

template <class Point>
bool is_finite_point(const Point& p) {
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

template <class Point>
std::string point_to_string(const Point& p) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << CGAL::to_double(p.x()) << " " << CGAL::to_double(p.y()) << " "
     << CGAL::to_double(p.z()) << ")";
  return os.str();
}

inline Validation_result make_failure(Validation_code code, const std::string& message,
                                      std::vector<std::string> notices = {}) {
  Validation_result r;
  r.code = code;
  r.message = message;
  r.notices = std::move(notices);
  return r;
}

} // namespace internal

/// Checks that `tm` is a valid input for intrinsic parameterization, in this
/// order (the first failure is returned, naming the element with the lowest
/// index):
/// at least one face (`EMPTY_MESH`); every face a triangle
/// (`NON_TRIANGLE_FACE`); every vertex used by a face (`ISOLATED_VERTEX`);
/// finite coordinates (`NON_FINITE_COORDINATE`); manifold vertices
/// (`NON_MANIFOLD_VERTEX`); one connected component (`MULTIPLE_COMPONENTS`);
/// a boundary (`NO_BOUNDARY`), exactly one boundary loop
/// (`MULTIPLE_BOUNDARIES`) and Euler characteristic 1 (`NONZERO_GENUS`); no
/// edge with coincident endpoints (`ZERO_LENGTH_EDGE`) and no triangle with
/// collinear corners (`DEGENERATE_FACE`), both decided exactly with the
/// kernel of the point type and skipped by `options.allow_degenerate_faces`.
/// Coincident vertices that share no edge (cut seams) are legitimate.
///
/// Since the mesh is not modified, non-triangle faces and isolated vertices
/// are always errors here (`read_disk_mesh()` repairs them unless strict).
/// Edge manifoldness and orientation are implied by the halfedge structure.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
///         (e.g. `CGAL::Surface_mesh`, `CGAL::Polyhedron_3`).
/// \tparam VertexPointMap a model of `ReadablePropertyMap` from
///         `boost::graph_traits<TriangleMesh>::vertex_descriptor` to a point
///         type of a CGAL kernel (`Epick`, `Epeck`, ...).
/// \param tm the mesh; vertex and face indices in messages come from
///        `CGAL::get_initialized_vertex_index_map(tm)` (resp. face), i.e.
///        iteration order unless the mesh has its own indices.
/// \param vpm the vertex positions.
/// \param options see `Validation_options`.
template <class TriangleMesh, class VertexPointMap>
Validation_result validate_disk_triangle_mesh(const TriangleMesh& tm, VertexPointMap vpm,
                                              const Validation_options& options = {}) {
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  namespace PMP = CGAL::Polygon_mesh_processing;
  using internal::make_failure;

  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm);
  auto vid = [&](vertex_descriptor v) { return static_cast<std::size_t>(get(vim, v)); };
  auto fid = [&](face_descriptor f) { return static_cast<std::size_t>(get(fim, f)); };
  // "face 12 (vertices 3 7 9)", in face order starting at the smallest index
  auto describe_face = [&](face_descriptor f) {
    std::vector<std::size_t> ids;
    for (vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm))
      ids.push_back(vid(v));
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    std::ostringstream os;
    os << "face " << fid(f) << " (vertices";
    for (std::size_t i : ids)
      os << " " << i;
    os << ")";
    return os.str();
  };

  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  const std::size_t nf = static_cast<std::size_t>(num_faces(tm));
  if (nv == 0 || nf == 0) {
    std::ostringstream os;
    os << "the mesh has " << nv << " vertices and " << nf << " faces";
    return make_failure(Validation_code::EMPTY_MESH, os.str());
  }

  // Triangles only.
  {
    std::size_t count = 0;
    face_descriptor first = GT::null_face();
    std::size_t first_degree = 0;
    for (face_descriptor f : faces(tm)) {
      const std::size_t d =
          static_cast<std::size_t>(halfedges_around_face(halfedge(f, tm), tm).size());
      if (d != 3) {
        if (count++ == 0) {
          first = f;
          first_degree = d;
        }
      }
    }
    if (count > 0) {
      std::ostringstream os;
      os << describe_face(first) << " has " << first_degree << " vertices; " << count
         << " face(s) are not triangles (triangulate them, e.g. with "
            "Polygon_mesh_processing::triangulate_faces())";
      return make_failure(Validation_code::NON_TRIANGLE_FACE, os.str());
    }
  }

  // Isolated vertices (a halfedge structure has no other way to hold an
  // unused vertex).
  {
    std::size_t count = 0;
    vertex_descriptor first = GT::null_vertex();
    for (vertex_descriptor v : vertices(tm)) {
      if (halfedge(v, tm) == GT::null_halfedge()) {
        if (count++ == 0) first = v;
      }
    }
    if (count > 0) {
      std::ostringstream os;
      os << "vertex " << vid(first) << " is not used by any face; " << count
         << " isolated vertex(es) in total (remove them, e.g. with "
            "Polygon_mesh_processing::remove_isolated_vertices())";
      return make_failure(Validation_code::ISOLATED_VERTEX, os.str());
    }
  }

  // Finite coordinates, before any predicate sees the points.
  for (vertex_descriptor v : vertices(tm)) {
    const Point& p = get(vpm, v);
    if (!internal::is_finite_point(p)) {
      std::ostringstream os;
      os << "vertex " << vid(v) << " has a non-finite coordinate " << internal::point_to_string(p);
      return make_failure(Validation_code::NON_FINITE_COORDINATE, os.str());
    }
  }

  // Pinched vertices (several fans around one vertex).
  {
    // one halfedge per umbrella of each non-manifold vertex, pointing to it
    std::vector<halfedge_descriptor> umbrellas;
    PMP::non_manifold_vertices(tm, std::back_inserter(umbrellas));
    if (!umbrellas.empty()) {
      std::vector<std::size_t> ids;
      for (halfedge_descriptor h : umbrellas)
        ids.push_back(vid(target(h, tm)));
      std::sort(ids.begin(), ids.end());
      const std::size_t best = ids.front();
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      std::ostringstream os;
      os << "vertex " << best << " is non-manifold: the faces around it do not form a single fan; "
         << ids.size() << " non-manifold vertex(es) in total";
      return make_failure(Validation_code::NON_MANIFOLD_VERTEX, os.str());
    }
  }

  // One connected component.
  if (options.require_disk) {
    auto fcm = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
    const std::size_t nc = static_cast<std::size_t>(
        PMP::connected_components(tm, fcm, CGAL::parameters::face_index_map(fim)));
    if (nc > 1) {
      std::vector<std::size_t> size(nc, 0);
      std::vector<face_descriptor> first(nc, GT::null_face());
      for (face_descriptor f : faces(tm)) {
        const std::size_t c = get(fcm, f);
        if (size[c]++ == 0) first[c] = f;
      }
      std::ostringstream os;
      os << "the mesh has " << nc << " connected components:";
      const std::size_t shown = (std::min)(nc, std::size_t(5));
      for (std::size_t c = 0; c < shown; ++c)
        os << (c ? "," : "") << " one of " << size[c] << " face(s) (first: face " << fid(first[c])
           << ")";
      if (shown < nc) os << ", ...";
      os << " (keep one, e.g. with Polygon_mesh_processing::keep_largest_connected_components())";
      return make_failure(Validation_code::MULTIPLE_COMPONENTS, os.str());
    }
  }

  // Exactly one boundary loop, and a disk's Euler characteristic.
  if (options.require_disk) {
    std::vector<halfedge_descriptor> cycles;
    PMP::extract_boundary_cycles(tm, std::back_inserter(cycles));
    if (cycles.empty())
      return make_failure(Validation_code::NO_BOUNDARY,
                          "the mesh is closed (no boundary edge): cut it open to a disk first");
    if (cycles.size() > 1) {
      std::ostringstream os;
      os << "the mesh has " << cycles.size() << " boundary loops:";
      const std::size_t shown = (std::min)(cycles.size(), std::size_t(5));
      for (std::size_t c = 0; c < shown; ++c)
        os << (c ? "," : "") << " one through vertex " << vid(target(cycles[c], tm)) << " ("
           << halfedges_around_face(cycles[c], tm).size() << " edges)";
      if (shown < cycles.size()) os << ", ...";
      os << "; a disk has exactly one";
      return make_failure(Validation_code::MULTIPLE_BOUNDARIES, os.str());
    }
    const long long chi = static_cast<long long>(nv) - static_cast<long long>(num_edges(tm)) +
                          static_cast<long long>(nf);
    if (chi != 1) {
      std::ostringstream os;
      os << "the mesh has one component and one boundary loop, but V - E + F = " << nv << " - "
         << num_edges(tm) << " + " << nf << " = " << chi << " (a disk has 1): genus "
         << (1 - chi) / 2;
      return make_failure(Validation_code::NONZERO_GENUS, os.str());
    }
  }

  // Exact geometric degeneracies.
  std::vector<std::string> notices;
  {
    typename Kernel::Equal_3 equal = Kernel().equal_3_object();
    std::size_t count = 0;
    edge_descriptor first;
    for (edge_descriptor e : edges(tm)) {
      if (equal(get(vpm, source(e, tm)), get(vpm, target(e, tm)))) {
        if (count++ == 0) first = e;
      }
    }
    if (count > 0) {
      std::size_t a = vid(source(first, tm)), b = vid(target(first, tm));
      if (b < a) std::swap(a, b);
      std::ostringstream os;
      os << "edge (" << a << "," << b << ") has zero length: vertices " << a << " and " << b
         << " are both at " << internal::point_to_string(get(vpm, source(first, tm))) << "; "
         << count << " zero-length edge(s) in total";
      if (!options.allow_degenerate_faces)
        return make_failure(Validation_code::ZERO_LENGTH_EDGE, os.str());
      notices.push_back("accepted (allow_degenerate_faces): " + os.str());
    }
  }
  {
    typename Kernel::Collinear_3 collinear = Kernel().collinear_3_object();
    std::size_t count = 0;
    face_descriptor first = GT::null_face();
    for (face_descriptor f : faces(tm)) {
      const halfedge_descriptor h = halfedge(f, tm);
      if (collinear(get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                    get(vpm, target(next(h, tm), tm)))) {
        if (count++ == 0) first = f;
      }
    }
    if (count > 0) {
      std::ostringstream os;
      os << describe_face(first) << " has zero area (its corners are collinear); " << count
         << " degenerate face(s) in total";
      if (!options.allow_degenerate_faces)
        return make_failure(Validation_code::DEGENERATE_FACE, os.str());
      notices.push_back("accepted (allow_degenerate_faces): " + os.str());
    }
  }

  Validation_result result;
  result.notices = std::move(notices);
  std::ostringstream os;
  os << "valid disk triangle mesh: " << nv << " vertices, " << num_edges(tm) << " edges, " << nf
     << " faces";
  result.message = os.str();
  return result;
}

/// Same as above, with the internal vertex point map of `tm`
/// (`get(CGAL::vertex_point, tm)`).
template <class TriangleMesh>
Validation_result validate_disk_triangle_mesh(const TriangleMesh& tm,
                                              const Validation_options& options = {}) {
  return validate_disk_triangle_mesh(tm, get(CGAL::vertex_point, tm), options);
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_VALIDATE_MESH_H
