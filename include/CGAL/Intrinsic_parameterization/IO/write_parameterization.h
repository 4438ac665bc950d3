// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A parameterization result to the files a viewer opens:
// DIR/uv.obj + uv.mtl + checker.png (the textured mesh), DIR/intrinsic.obj +
// intrinsic_lengths.txt when the intrinsic triangulation differs from the
// input one (reloadable with read_intrinsic_obj()), and DIR/layout.svg (the
// intrinsic triangles in UV, shaded by their distortion density).
//
// uv.obj is the input mesh with the result's per-vertex UVs when no edge was
// flipped (then that is exactly the computed map), and otherwise the common
// subdivision of input and intrinsic triangulations that parameterize()
// extracted, whose per-vertex UVs reproduce the intrinsic map exactly. This
// is what the command-line tool writes; stats.json is
// IO/write_stats_json.h.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_PARAMETERIZATION_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_PARAMETERIZATION_H

#include <CGAL/Intrinsic_parameterization/IO/checker_texture.h>
#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>
#include <CGAL/Intrinsic_parameterization/IO/write_intrinsic_obj.h>
#include <CGAL/Intrinsic_parameterization/IO/write_layout_svg.h>
#include <CGAL/Intrinsic_parameterization/IO/write_textured_obj.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {

/// What `write_parameterization()` wrote.
struct Export_report {
  bool ok = true;
  std::string message;               ///< the first failure, naming the file
  std::vector<std::string> files;    ///< file names written, relative to the output directory
  std::vector<std::string> warnings; ///< files deliberately not written, and why
  /// `false`: uv.obj is the input mesh with the result's UVs (the computed
  /// map exactly only if `triangulation_changed` is false).
  bool uv_obj_is_common_subdivision = false;
  bool triangulation_changed = false; ///< some edge of the input was flipped
  /// Energy of uv.obj as written (what uv_energy.py measures on it).
  Energy_value uv_obj_energy;
  /// The common subdivision's statistics, when uv.obj is one (else zeros).
  Common_subdivision_statistics subdivision;
  /// The similarity from the result's UVs to the `vt` of uv.obj (and the UVs
  /// of intrinsic.obj): `uv_obj_energy` is in the result's scale, so
  /// uv_energy.py reproduces it on uv.obj's `vt` mapped back by its inverse.
  UV_transform uv_transform;
  /// Inverted / degenerate triangles of uv.obj, by exact orientation of its
  /// `vt` as written (after `uv_transform`).
  std::size_t uv_obj_inverted_triangles = 0, uv_obj_degenerate_triangles = 0;
  int checker_squares = 0; ///< squares per side of checker.png
  double seconds = 0;
};

/// Options of `write_parameterization()`.
struct Export_options {
  bool write_texture = checker_png_supported(); ///< checker.png (needs libpng)
  bool write_layout_svg = true;
  int svg_size_px = 2048;
  /// uv.obj has per-vertex normals (`vn`, angle-weighted), for smooth shading.
  bool write_normals = true;
  /// `true` (default): uv.obj and intrinsic.obj hold the layout fitted into
  /// [0,1]² by one similarity (`UV_transform::fit_unit_square()` of the UV
  /// bounding box), what texturing tools expect; `false`: the optimizer's
  /// own scale, whose energies uv_energy.py measures directly.
  bool fit_unit_square = true;
  /// Checker squares per side of checker.png; 0 (default):
  /// `automatic_checker_squares()` of the layout.
  int checker_squares = 0;
  /// The input mesh's own unit normals by input vertex index (e.g. from
  /// `read_vertex_normals()`), used for the `vn` of uv.obj where finite
  /// (a common-subdivision vertex on an input edge gets the normalized
  /// interpolation of its endpoints'); empty (default): angle-weighted normals.
  std::vector<std::array<double, 3>> input_normals;
};

namespace internal {

// The normal at `loc` from per-input-vertex normals `normals` (`vertex` maps
// the location's vertex indices to indices into `normals`); NaN when unknown.
template <class Vertex_to_input>
std::array<double, 3> normal_at(const Subdivision_vertex_location& loc,
                                const std::vector<std::array<double, 3>>& normals,
                                Vertex_to_input vertex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto get_normal = [&](std::size_t v) {
    const std::size_t i = vertex(v);
    return i < normals.size() ? normals[i] : std::array<double, 3>{{nan, nan, nan}};
  };
  if (loc.input_vertex != Subdivision_vertex_location::npos) return get_normal(loc.input_vertex);
  if (loc.edge_source == Subdivision_vertex_location::npos) return {{nan, nan, nan}};
  const std::array<double, 3> a = get_normal(loc.edge_source), b = get_normal(loc.edge_target);
  const double t = loc.edge_parameter;
  std::array<double, 3> n = {
      {(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], (1 - t) * a[2] + t * b[2]}};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0) || !std::isfinite(len)) return {{nan, nan, nan}};
  for (double& c : n)
    c /= len;
  return n;
}

} // namespace internal

namespace internal {

// Readable property map vertex -> UV (Eigen::Vector2d has x() and y()).
template <class Vertex_index>
struct UV_vector_map {
  typedef Vertex_index key_type;
  typedef Eigen::Vector2d value_type;
  typedef Eigen::Vector2d reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<Eigen::Vector2d>* by_index = nullptr;
  friend Eigen::Vector2d get(const UV_vector_map& m, Vertex_index v) {
    return (*m.by_index)[std::size_t(v)];
  }
};

// The short label of the layout's colour scale (about 25 characters fit).
inline std::string density_label(const std::string& energy_name) {
  return (energy_name == "symmetric_dirichlet" ? std::string("sym. Dirichlet")
          : energy_name == "arap"              ? std::string("ARAP")
                                               : energy_name) +
         " density";
}

// intrinsic.obj + intrinsic_lengths.txt: input points, UVs, intrinsic faces
// and edge lengths; a warning instead when a length cannot be stored.
template <class GT>
bool write_intrinsic_files(const std::string& dir, const Intrinsic_triangulation<GT>& tr,
                           const std::vector<std::array<double, 2>>& uvs,
                           const std::vector<std::array<std::size_t, 3>>& faces,
                           Export_report& rep) {
  const auto& m = tr.mesh();
  std::vector<std::array<double, 3>> points(m.number_of_vertices());
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    points[v.idx()] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  std::vector<std::tuple<std::size_t, std::size_t, double>> lengths;
  lengths.reserve(m.number_of_edges());
  std::size_t bad_lengths = 0;
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    lengths.emplace_back(m.source(h).idx(), m.target(h).idx(), tr.length(e));
    if (!(tr.length(e) > 0) || !std::isfinite(tr.length(e))) ++bad_lengths;
  }
  if (bad_lengths > 0) {
    // only with degenerate input accepted on purpose: the format needs positive lengths
    rep.warnings.push_back("intrinsic.obj not written: " + std::to_string(bad_lengths) +
                           " intrinsic edge(s) have zero or non-finite length, which "
                           "intrinsic_lengths.txt cannot store");
    return true;
  }
  std::string error;
  if (!write_intrinsic_obj(join_path(dir, "intrinsic.obj"), join_path(dir, "intrinsic_lengths.txt"),
                           points, uvs, faces, lengths, error)) {
    rep.message = error;
    return false;
  }
  rep.files.push_back("intrinsic.obj");
  rep.files.push_back("intrinsic_lengths.txt");
  return true;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationIO
/// Writes the result `result` of `parameterize()` (run with
/// `Parameterization_options::common_subdivision`, the default) into the
/// existing directory `dir`: uv.obj/uv.mtl (+ checker.png), intrinsic.obj +
/// intrinsic_lengths.txt when the triangulation changed, and layout.svg.
/// By default the UVs of the files are fitted into [0,1]² (see
/// `Export_options::fit_unit_square`; the report gives the transform).
/// Vertex i of the files is input vertex i. On failure the report names the
/// file and the problem; files written before the failure stay.
template <class GT>
Export_report write_parameterization(const std::string& dir,
                                     const Parameterization_result<GT>& result,
                                     const Export_options& options = Export_options()) {
  const auto t0 = std::chrono::steady_clock::now();
  Export_report rep;
  auto finish = [&](bool ok, const std::string& message) {
    rep.ok = ok;
    if (!message.empty()) rep.message = message;
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  };
  if (!result.has_texture_data())
    return finish(false, "write_parameterization: the result has no UVs, triangulation or input "
                         "triangulation (run parameterize() successfully with "
                         "Parameterization_options::common_subdivision)");
  const Intrinsic_triangulation<GT>& tr = *result.triangulation;
  const Intrinsic_triangulation<GT>& input = *result.input_triangulation;
  const std::size_t n = input.number_of_vertices();
  rep.triangulation_changed = result.triangulation_changed;
  rep.uv_obj_energy = result.textured_mesh_energy;
  if (result.inverted_triangles > 0 || result.degenerate_uv_triangles > 0)
    rep.warnings.push_back(std::to_string(result.inverted_triangles) + " inverted and " +
                           std::to_string(result.degenerate_uv_triangles) +
                           " degenerate UV triangle(s) in the result");
  if (result.boundary_self_intersections > 0)
    rep.warnings.push_back("the UV boundary overlaps itself (" +
                           std::to_string(result.boundary_self_intersections) +
                           " intersecting pair(s) of boundary edges)");

  // ---- uv.obj: the common subdivision with its exact per-vertex UVs, or
  // the input mesh with the result's UVs
  std::array<double, 2> lo = {{0, 0}}, hi = {{0, 0}};
  for (std::size_t v = 0; v < n; ++v)
    for (int c = 0; c < 2; ++c) {
      lo[c] = v ? (std::min)(lo[c], result.uv[v][c]) : result.uv[v][c];
      hi[c] = v ? (std::max)(hi[c], result.uv[v][c]) : result.uv[v][c];
    }
  if (options.fit_unit_square) rep.uv_transform = UV_transform::fit_unit_square(lo, hi);
  const double tiles = rep.uv_transform.scale * (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  const double extent = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  rep.checker_squares =
      options.checker_squares > 0
          ? options.checker_squares
          : automatic_checker_squares(input.number_of_faces(),
                                      extent > 0 ? std::abs(result.uv_area) / (extent * extent) : 0,
                                      tiles);
  Textured_obj_options obj_options;
  obj_options.write_texture = options.write_texture;
  obj_options.write_normals = options.write_normals;
  obj_options.uv_transform = rep.uv_transform;
  obj_options.checker_squares = rep.checker_squares;
  Textured_obj_summary written;
  std::string error;
  if (result.subdivision && !options.input_normals.empty()) {
    const Common_subdivision& sub = *result.subdivision;
    obj_options.vertex_normals.resize(sub.mesh().number_of_vertices());
    for (auto v : sub.mesh().vertices())
      obj_options.vertex_normals[v.idx()] = internal::normal_at(
          sub.location(v), options.input_normals, [](std::size_t i) { return i; });
  } else {
    obj_options.vertex_normals = options.input_normals;
  }
  if (result.subdivision) {
    if (!write_textured_obj(dir, result.subdivision->mesh(), result.subdivision->uv_map(), error,
                            obj_options, written))
      return finish(false, error);
    rep.uv_obj_is_common_subdivision = true;
    rep.subdivision = result.subdivision->statistics();
  } else {
    if (result.triangulation_changed)
      rep.warnings.push_back("common subdivision not extracted (" + result.subdivision_error +
                             "): uv.obj holds the input triangulation with the intrinsic UVs");
    typedef typename Intrinsic_triangulation<GT>::vertex_descriptor Vertex_index;
    internal::UV_vector_map<Vertex_index> uv_map;
    uv_map.by_index = &result.uv;
    if (!write_textured_obj(dir, input.mesh(), uv_map, error, obj_options, written))
      return finish(false, error);
  }
  rep.uv_obj_inverted_triangles = written.inverted_uv_faces;
  rep.uv_obj_degenerate_triangles = written.degenerate_uv_faces;
  if (written.inverted_uv_faces + written.degenerate_uv_faces >
      result.inverted_triangles + result.degenerate_uv_triangles)
    rep.warnings.push_back("uv.obj has " + std::to_string(written.inverted_uv_faces) +
                           " inverted and " + std::to_string(written.degenerate_uv_faces) +
                           " degenerate UV triangle(s) as written");
  rep.files.push_back("uv.obj");
  rep.files.push_back("uv.mtl");
  if (options.write_texture) rep.files.push_back(obj_options.texture_filename);

  // ---- intrinsic faces and UVs, for intrinsic.obj and the layout
  const auto& m = tr.mesh();
  std::vector<std::array<double, 2>> uvs(n);
  for (std::size_t v = 0; v < n; ++v)
    uvs[v] = rep.uv_transform(result.uv[v].x(), result.uv[v].y());
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(m.number_of_faces());
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    faces.push_back({{std::size_t(m.source(h).idx()), std::size_t(m.target(h).idx()),
                      std::size_t(m.target(m.next(h)).idx())}});
  }
  if (result.triangulation_changed && !internal::write_intrinsic_files(dir, tr, uvs, faces, rep))
    return finish(false, "");

  if (options.write_layout_svg) {
    Svg_layout_options svg;
    svg.size_px = options.svg_size_px;
    svg.colormap_label = internal::density_label(result.energy_name);
    // input edges: their images through the crossings (only when they differ
    // from the intrinsic edges, i.e. after flips)
    std::vector<std::vector<std::array<double, 2>>> polylines;
    if (result.subdivision)
      for (const auto& pl : result.subdivision->input_edge_polylines_uv()) {
        polylines.emplace_back();
        for (const auto& p : pl)
          polylines.back().push_back(
              rep.uv_transform(CGAL::to_double(p.x()), CGAL::to_double(p.y())));
      }
    svg.draw_input_edges = !polylines.empty();
    if (!write_layout_svg(internal::join_path(dir, "layout.svg"), uvs, faces, result.face_density,
                          polylines, error, svg))
      return finish(false, error);
    rep.files.push_back("layout.svg");
  }
  return finish(true, "");
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_PARAMETERIZATION_H
