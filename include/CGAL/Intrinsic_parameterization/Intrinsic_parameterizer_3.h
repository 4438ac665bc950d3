// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package as a CGAL Surface_mesh_parameterization strategy: a model of
// the `Parameterizer_3` concept, so that
//   CGAL::Surface_mesh_parameterization::parameterize(mesh, parameterizer, bhd, uvmap)
// runs Algorithm 1 (UV optimization alternating with intrinsic flips) with no
// change to CGAL user code. It adapts `parameterize(Intrinsic_triangulation&, ...)`
// of parameterize.h: input checks with CGAL error codes (and a message naming
// the element), optional warm start from the UVs already in the map (e.g.
// another CGAL parameterizer's result), and the last run's statistics and
// intrinsic triangulation kept for the caller, because CGAL's `parameterize()`
// takes the parameterizer by value.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTRINSIC_PARAMETERIZER_3_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTRINSIC_PARAMETERIZER_3_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationRef
/// The message of a `CGAL::Surface_mesh_parameterization::Error_code`, by a
/// `switch` over the enum (CGAL 5.5's `get_error_message()` is off by one
/// from `ERROR_NO_TOPOLOGICAL_BALL` on).
inline const char* parameterizer_error_message(CGAL::Surface_mesh_parameterization::Error_code c) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  switch (c) {
  case SMP::OK:
    return "success";
  case SMP::ERROR_EMPTY_MESH:
    return "input mesh is empty";
  case SMP::ERROR_NON_TRIANGULAR_MESH:
    return "input mesh is not triangular";
  case SMP::ERROR_NO_TOPOLOGICAL_DISC:
    return "input mesh is not a topological disc";
  case SMP::ERROR_NO_TOPOLOGICAL_BALL:
    return "input mesh is not a topological ball";
  case SMP::ERROR_BORDER_TOO_SHORT:
    return "the border is too short";
  case SMP::ERROR_NON_CONVEX_BORDER:
    return "this parameterization method requires a convex border";
  case SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM:
    return "the optimization failed (linear system or energy)";
  case SMP::ERROR_NO_1_TO_1_MAPPING:
    return "the result has inverted or degenerate UV triangles, or the start had";
  case SMP::ERROR_WRONG_PARAMETER:
    return "invalid parameter (input geometry, start UVs, halfedge or option)";
  }
  return "unknown error code";
}

namespace internal {

inline CGAL::Surface_mesh_parameterization::Error_code to_parameterizer_error(Validation_code c) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  switch (c) {
  case Validation_code::OK:
    return SMP::OK;
  case Validation_code::EMPTY_MESH:
    return SMP::ERROR_EMPTY_MESH;
  case Validation_code::NON_TRIANGLE_FACE:
    return SMP::ERROR_NON_TRIANGULAR_MESH;
  case Validation_code::INVALID_FACE_INDEX:
  case Validation_code::NON_MANIFOLD_EDGE:
  case Validation_code::NON_MANIFOLD_VERTEX:
  case Validation_code::INCONSISTENT_ORIENTATION:
  case Validation_code::MULTIPLE_COMPONENTS:
  case Validation_code::NO_BOUNDARY:
  case Validation_code::MULTIPLE_BOUNDARIES:
  case Validation_code::NONZERO_GENUS:
  case Validation_code::ISOLATED_VERTEX:
    return SMP::ERROR_NO_TOPOLOGICAL_DISC;
  case Validation_code::FILE_UNREADABLE:
  case Validation_code::NON_FINITE_COORDINATE:
  case Validation_code::ZERO_LENGTH_EDGE:
  case Validation_code::DEGENERATE_FACE:
    return SMP::ERROR_WRONG_PARAMETER;
  }
  return SMP::ERROR_WRONG_PARAMETER;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationRef
///
/// The class `Intrinsic_parameterizer_3` computes a parameterization of a
/// disk-topology triangle mesh that minimizes the distortion energy
/// `DistortionEnergy_` not only over the UV positions of the vertices but also
/// over the intrinsic triangulations of the input surface: UV optimization
/// alternates with intrinsic edge flips that lower the energy (Algorithm 1 of
/// K. Akalin, U. Finnendahl, O. Sorkine-Hornung, M. Alexa, *Mesh
/// Parameterization Meets Intrinsic Triangulations*, Computer Graphics Forum
/// 2024). The surface geometry is unchanged; the UV map is piecewise affine on
/// the triangles of the final intrinsic triangulation (`triangulation()`),
/// which in general are not the input faces: to render the map exactly, use
/// the common subdivision of both triangulations. With
/// `Parameterization_options::set_flips(false)` the result is the plain
/// optimum of the energy on the input triangulation.
///
/// The border is free, except for `Harmonic_energy`, whose border is fixed on
/// a circle by arc length (CGAL's `Circular_border_arc_length_parameterizer_3`
/// convention); no border parameterizer is used.
///
/// <b>What the UV map holds.</b> CGAL's `Parameterizer_3` contract is a UV
/// per vertex that is a map on the mesh's own faces. So by default
/// (`default_options()`) the parameterizer optimizes the positions only, on
/// the input triangulation: the written UVs are the optimum of the energy on
/// the mesh's faces. With flips (`Parameterization_options::set_flips(true)`)
/// the optimized map is piecewise affine on the triangles of the final
/// intrinsic triangulation (`triangulation()`), and the UVs written at the
/// vertices, read on the mesh's faces, are a different map: its energy on
/// the mesh's faces is reported by `input_faces_energy()` and its inverted
/// faces by `inverted_input_faces()`; the exact rendering of the flipped
/// result is the common subdivision in `result().subdivision`.
///
/// <b>`OK` means no face of the mesh is inverted.</b> Whatever the energy and
/// the options, `parameterize()` returns `ERROR_NO_1_TO_1_MAPPING` when a
/// face of the mesh, or a triangle of the intrinsic triangulation, is
/// inverted or degenerate in UV (exact orientation tests; the UVs are
/// written nonetheless). `Symmetric_Dirichlet_energy` (the default) is a
/// barrier against inversion: positions-only it never inverts a face; the
/// other energies may. A free border may still overlap itself far away:
/// `OK` means locally injective.
///
/// The input must be a single connected triangulated topological disk: the
/// connected component of the border halfedge must be the whole mesh (CGAL's
/// `parameterize()` would otherwise parameterize that component only; here
/// the mesh is refused, parameterize each component through a
/// `CGAL::Face_filtered_graph` instead), with no exactly degenerate triangle
/// (unless `Validation_options::allow_degenerate_faces` is set in
/// `Parameterization_options::validation`, or `Parameterization_options::
/// mollify`, which parameterizes zero-length edges and zero-area faces on
/// the intrinsically mollified metric).
///
/// Copies of a parameterizer share the record of the last call (CGAL's
/// `parameterize()` works on a copy), so do not run copies concurrently.
///
/// \cgalModels `Parameterizer_3`
///
/// \tparam TriangleMesh_ a model of `FaceListGraph` and `HalfedgeListGraph`
///         with an internal vertex point map (e.g. `CGAL::Surface_mesh`).
/// \tparam DistortionEnergy_ a model of `DistortionEnergy`.<br>
///         <b>%Default:</b>
/// \code
///   CGAL::Intrinsic_parameterization::Symmetric_Dirichlet_energy
/// \endcode
///
/// \sa `CGAL::Intrinsic_parameterization::parameterize()`
template <class TriangleMesh_, class DistortionEnergy_ = Symmetric_Dirichlet_energy>
class Intrinsic_parameterizer_3 {
 public:
  /// Triangle mesh type
  typedef TriangleMesh_ Triangle_mesh;
  typedef TriangleMesh_ TriangleMesh;
  /// Distortion energy type
  typedef DistortionEnergy_ Energy;
  /// Mesh halfedge type
  typedef typename boost::graph_traits<Triangle_mesh>::halfedge_descriptor halfedge_descriptor;
  /// What the last call computed (see `parameterize.h`)
  typedef Parameterization_result<> Result;
  /// The CGAL error code returned by `parameterize()`
  typedef CGAL::Surface_mesh_parameterization::Error_code Parameterizer_error_code;

 private:
  typedef typename boost::graph_traits<Triangle_mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Triangle_mesh>::face_descriptor face_descriptor;

  struct Record {
    Parameterizer_error_code code = CGAL::Surface_mesh_parameterization::OK;
    std::string message;
    bool has_result = false;
    Result result;
    Energy_value input_faces_energy;
    Orientation_count input_faces_orientation;
  };

 public:
  /// The default options of the parameterizer: positions only (no flips),
  /// so that the UVs are a map on the mesh's faces, and no common
  /// subdivision.
  static Parameterization_options default_options() {
    return Parameterization_options().set_flips(false).set_common_subdivision(false);
  }

  /// Creates a parameterizer with `options` (flips, initial triangulation,
  /// flip order, optimizer options, input validation, common subdivision)
  /// and the energy object `energy`.
  explicit Intrinsic_parameterizer_3(const Parameterization_options& options = default_options(),
                                     const Energy& energy = Energy())
      : m_options(options), m_energy(energy), m_last(std::make_shared<Record>()) {}

  /// The options of the next call.
  const Parameterization_options& options() const { return m_options; }
  Parameterization_options& options() { return m_options; }

  /// With `true`, `parameterize()` starts the iterative optimizers
  /// (symmetric Dirichlet, ARAP) from the UVs already in `uvmap` instead of
  /// their default start, e.g. from the result of another CGAL parameterizer
  /// (for symmetric Dirichlet the start must have no inverted triangle,
  /// otherwise `ERROR_NO_1_TO_1_MAPPING` is returned). The linear solves
  /// (harmonic, conformal) do not use a start. Default: `false`.
  Intrinsic_parameterizer_3& set_initial_uv_from_uvmap(bool b) {
    m_warm_start = b;
    return *this;
  }
  bool initial_uv_from_uvmap() const { return m_warm_start; }

  /// Parameterizes `mesh`, whose border contains `bhd`, and writes the UV of
  /// every vertex into `uvmap` and `true` into `vpmap` (`false` for every
  /// vertex when no UV could be computed). Vertex `i` of the intrinsic
  /// triangulation is the `i`-th vertex of `vertices(mesh)`; `vimap` (distinct
  /// indices, as CGAL's `parameterize()` passes it) matches the face corners
  /// to the vertices.
  ///
  /// \tparam VertexUVMap a model of `ReadWritePropertyMap` from
  ///         `vertex_descriptor` to a 2D point type constructible from two
  ///         `double` (e.g. the `Point_2` of the mesh's kernel).
  /// \tparam VertexIndexMap a model of `ReadablePropertyMap` from
  ///         `vertex_descriptor` to an integer index.
  /// \tparam VertexParameterizedMap a model of `ReadWritePropertyMap` from
  ///         `vertex_descriptor` to `bool`.
  ///
  /// \return `OK`, or the first problem: `ERROR_EMPTY_MESH`,
  ///         `ERROR_WRONG_PARAMETER` (`bhd` is not a border halfedge, a
  ///         non-finite coordinate, a zero-length edge or a degenerate
  ///         triangle, a bad start UV or option), `ERROR_NON_TRIANGULAR_MESH`,
  ///         `ERROR_NO_TOPOLOGICAL_DISC` (the mesh is not one triangulated
  ///         disk, e.g. `bhd`'s component is not the whole mesh),
  ///         `ERROR_BORDER_TOO_SHORT`, `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM` (an
  ///         optimizer failed), `ERROR_NO_1_TO_1_MAPPING` (an inverted or
  ///         degenerate UV triangle among the mesh's faces or the intrinsic
  ///         triangles of the result, or in a warm start for symmetric
  ///         Dirichlet). `error_message()` says what and where.
  template <class VertexUVMap, class VertexIndexMap, class VertexParameterizedMap>
  Parameterizer_error_code parameterize(Triangle_mesh& mesh, halfedge_descriptor bhd,
                                        VertexUVMap uvmap, VertexIndexMap vimap,
                                        VertexParameterizedMap vpmap) {
    namespace SMP = CGAL::Surface_mesh_parameterization;
    typedef typename boost::property_traits<VertexUVMap>::value_type Point_2;
    typedef boost::graph_traits<Triangle_mesh> GT;

    *m_last = Record();
    auto fail = [&](Parameterizer_error_code code, const std::string& message) {
      for (vertex_descriptor v : vertices(mesh))
        put(vpmap, v, false);
      m_last->code = code;
      m_last->message = message;
      return code;
    };

    const std::size_t nf = static_cast<std::size_t>(faces(mesh).size());
    if (nf == 0 || vertices(mesh).size() == 0)
      return fail(SMP::ERROR_EMPTY_MESH, "the mesh has no face");
    if (bhd == GT::null_halfedge() || !CGAL::is_border(bhd, mesh))
      return fail(SMP::ERROR_WRONG_PARAMETER,
                  "the given halfedge is not a border halfedge of the mesh (pass e.g. "
                  "Polygon_mesh_processing::longest_border(mesh).first)");

    // CGAL's parameterize() restricts itself to bhd's connected component;
    // here that component must be the whole mesh.
    std::vector<face_descriptor> component;
    component.reserve(nf);
    CGAL::Polygon_mesh_processing::connected_component(face(opposite(bhd, mesh), mesh), mesh,
                                                       std::back_inserter(component));
    if (component.size() != nf)
      return fail(SMP::ERROR_NO_TOPOLOGICAL_DISC,
                  "the connected component of the border halfedge has " +
                      std::to_string(component.size()) + " of the mesh's " + std::to_string(nf) +
                      " faces: the mesh has several components (parameterize each one, e.g. "
                      "through a CGAL::Face_filtered_graph)");

    if (m_options.validate_input) {
      const Validation_result v =
          validate_disk_triangle_mesh(mesh, m_options.effective_validation());
      if (!v.ok())
        return fail(internal::to_parameterizer_error(v.code),
                    std::string(validation_code_name(v.code)) + ": " + v.message);
    } else if (!CGAL::is_triangle_mesh(mesh)) {
      return fail(SMP::ERROR_NON_TRIANGULAR_MESH, "the mesh has a face that is not a triangle");
    }

    Intrinsic_triangulation<> tr(mesh, get(CGAL::vertex_point, mesh), vimap);
    if (!tr.is_valid()) return fail(SMP::ERROR_NO_TOPOLOGICAL_DISC, tr.error());
    const Intrinsic_triangulation<> input_faces = tr; // tr receives the flips

    UV_map start;
    if (m_warm_start) {
      start.reserve(tr.number_of_vertices());
      for (vertex_descriptor v : vertices(mesh)) {
        const Point_2 p = get(uvmap, v);
        start.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
        if (!start.back().allFinite())
          return fail(SMP::ERROR_WRONG_PARAMETER, "the start UV of vertex " +
                                                      std::to_string(start.size() - 1) +
                                                      " is not finite");
      }
      if (Energy::is_barrier) {
        const Orientation_count c = count_inverted_triangles(tr, start);
        if (c.not_positive() > 0)
          return fail(SMP::ERROR_NO_1_TO_1_MAPPING,
                      "the start UVs have " + std::to_string(c.inverted) + " inverted and " +
                          std::to_string(c.degenerate) + " degenerate triangles (first: face " +
                          std::to_string(c.first_bad_face) + "), but " + Energy::name() +
                          " needs an inversion-free start");
      }
    }

    m_last->result = CGAL::Intrinsic_parameterization::parameterize(tr, m_energy, start, m_options);
    const Result& res = m_last->result;
    m_last->has_result = true;
    if (res.uv.size() != tr.number_of_vertices())
      return fail(res.code == Error_code::OPTIMIZER_FAILED ? SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM
                  : res.code == Error_code::INVALID_OPTION ? SMP::ERROR_WRONG_PARAMETER
                                                           : SMP::ERROR_NO_TOPOLOGICAL_DISC,
                  res.message);

    std::size_t i = 0;
    for (vertex_descriptor v : vertices(mesh)) {
      put(uvmap, v, Point_2(res.uv[i].x(), res.uv[i].y()));
      put(vpmap, v, true);
      ++i;
    }
    // the map the UV map holds, on the mesh's own faces
    m_last->input_faces_energy = evaluate_energy(m_energy, input_faces, res.uv);
    m_last->input_faces_orientation = count_inverted_triangles(input_faces, res.uv);
    const Orientation_count& on_faces = m_last->input_faces_orientation;
    if (on_faces.not_positive() > 0) {
      m_last->code = SMP::ERROR_NO_1_TO_1_MAPPING;
      m_last->message =
          std::to_string(on_faces.inverted) + " inverted and " +
          std::to_string(on_faces.degenerate) + " degenerate UV triangles among the mesh's " +
          std::to_string(input_faces.number_of_faces()) + " faces (first: face " +
          std::to_string(on_faces.first_bad_face) + "; the UVs are written anyway): " +
          (m_options.alternation.flips
               ? "with flips the map is affine on the intrinsic triangles, not on the mesh's "
                 "faces (render result().subdivision, extracted with Parameterization_options::"
                 "set_common_subdivision(true), or parameterize without flips)"
           : Energy::is_barrier
               ? std::string("the barrier of ") + Energy::name() + " should have prevented them"
               : std::string(Energy::name()) + " does not prevent inversion");
      return m_last->code;
    }
    if (res.inverted_triangles > 0 || res.degenerate_uv_triangles > 0) {
      m_last->code = SMP::ERROR_NO_1_TO_1_MAPPING;
      m_last->message =
          std::to_string(res.inverted_triangles) + " inverted and " +
          std::to_string(res.degenerate_uv_triangles) +
          " degenerate UV triangles in the intrinsic triangulation (the UVs are "
          "written anyway): " +
          (Energy::is_barrier
               ? std::string("the barrier of ") + Energy::name() + " should have prevented them"
               : std::string(Energy::name()) + " does not prevent inversion");
      return m_last->code;
    }
    m_last->code = SMP::OK;
    return SMP::OK;
  }

  /// The energy (reporting convention) of the UVs written by the last
  /// successful optimization, evaluated on the mesh's own faces: the
  /// result's energy without flips, that of a different map with flips.
  double input_faces_energy() const { return m_last->input_faces_energy.reported; }
  /// The mesh's faces that the written UVs invert or make degenerate (exact
  /// orientation; `inverted` and `degenerate` counts, first such face).
  const Orientation_count& inverted_input_faces() const { return m_last->input_faces_orientation; }

  /// Whether a call has run an optimization (so that `result()` is filled).
  bool has_result() const { return m_last->has_result; }
  /// The result of the last call: energies (reported and raw), inverted
  /// triangles, per-outer-iteration records, timings, the intrinsic
  /// triangulation and the UVs by vertex index.
  const Result& result() const { return m_last->result; }
  /// The error code returned by the last call.
  Parameterizer_error_code error_code() const { return m_last->code; }
  /// What went wrong in the last call, naming the element (empty on success).
  const std::string& error_message() const { return m_last->message; }
  /// The final intrinsic triangulation of the last call (null before a
  /// successful optimization); vertex `i` is the `i`-th vertex of the mesh.
  std::shared_ptr<const Intrinsic_triangulation<>> triangulation() const {
    return m_last->result.triangulation;
  }

 private:
  Parameterization_options m_options;
  Energy m_energy;
  bool m_warm_start = false;
  std::shared_ptr<Record> m_last;
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTRINSIC_PARAMETERIZER_3_H
