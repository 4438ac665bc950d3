// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The one place where the command-line tool writes a parameterization to
// disk (everything but stats.json): DIR/uv.obj + uv.mtl + checker.png, and,
// when the intrinsic triangulation differs from the input one, DIR/intrinsic.obj
// + intrinsic_lengths.txt (reloadable with read_intrinsic_obj()); and
// DIR/layout.svg, the intrinsic triangles in UV shaded by their distortion
// density.
//
// uv.obj is the input triangulation with the result's per-vertex UVs when no
// edge was flipped (then that is exactly the computed map), and otherwise the
// common subdivision of input and intrinsic triangulations (Common_subdivision.h,
// from the normal coordinates that followed every flip), whose per-vertex UVs
// reproduce the intrinsic map exactly. `uv_obj_energy` is the energy of the
// file as written, evaluated from its own 3D positions and UVs, so stats.json
// is checkable against uv_energy.py.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_TOOLS_EXPORT_RESULT_H
#define CGAL_INTRINSIC_PARAMETERIZATION_TOOLS_EXPORT_RESULT_H

#include <CGAL/Intrinsic_parameterization/IO/checker_texture.h>
#include <CGAL/Intrinsic_parameterization/IO/write_intrinsic_obj.h>
#include <CGAL/Intrinsic_parameterization/IO/write_layout_svg.h>
#include <CGAL/Intrinsic_parameterization/IO/write_textured_obj.h>
#include <CGAL/Intrinsic_parameterization/Common_subdivision.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace tools {

/// What `export_result()` wrote.
struct Export_report {
  bool ok = true;
  std::string message;               ///< the first failure, naming the file
  std::vector<std::string> files;    ///< file names written, relative to the output directory
  std::vector<std::string> warnings; ///< files deliberately not written, and why
  /// `false`: uv.obj is the input triangulation with the result's UVs (the
  /// computed map exactly only if `triangulation_changed` is false).
  bool uv_obj_is_common_subdivision = false;
  bool triangulation_changed = false; ///< some edge of the input was flipped
  /// Energy of uv.obj as written (what uv_energy.py measures on it).
  Energy_value uv_obj_energy;
  /// The common subdivision, when it was extracted (else zeros).
  Common_subdivision_statistics subdivision;
  double seconds = 0;
};

/// Options of `export_result()`.
struct Export_options {
  bool write_texture = IO::checker_png_supported(); ///< checker.png (needs libpng)
  bool write_layout_svg = true;
  int svg_size_px = 2048;
};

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

// Whether `tr` has exactly the edges of `input` (same vertex pairs).
template <class GT>
bool same_edges(const Intrinsic_triangulation<GT>& input, const Intrinsic_triangulation<GT>& tr) {
  if (input.number_of_edges() != tr.number_of_edges()) return false;
  const auto& m = tr.mesh();
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    if (!input.are_adjacent(input.vertex(m.source(h).idx()), input.vertex(m.target(h).idx())))
      return false;
  }
  return true;
}

} // namespace internal

/// Writes the result `result` of parameterizing `mesh` (whose intrinsic
/// triangulation before any flip is `input_triangulation`; `nc`, when not
/// null, are the normal coordinates that followed every flip of the
/// triangulation `nc->triangulation()`, equal to `*result.triangulation`) for `energy`
/// into the existing directory `dir`: uv.obj/uv.mtl (+ checker.png),
/// intrinsic.obj + intrinsic_lengths.txt when the triangulation changed, and
/// layout.svg. Vertex i of the files is the i-th vertex of `vertices(mesh)`.
/// On failure the report names the file and the problem; files written
/// before the failure stay.
template <class Point_3, class GT, class DistortionEnergy>
Export_report export_result(const std::string& dir, const CGAL::Surface_mesh<Point_3>& mesh,
                            const Intrinsic_triangulation<GT>& input_triangulation,
                            const Parameterization_result<GT>& result,
                            const DistortionEnergy& energy,
                            const Normal_coordinates<GT>* nc,
                            const Export_options& options = Export_options()) {
  typedef typename CGAL::Surface_mesh<Point_3>::Vertex_index Vertex_index;
  const auto t0 = std::chrono::steady_clock::now();
  Export_report rep;
  auto finish = [&](bool ok, const std::string& message) {
    rep.ok = ok;
    rep.message = message;
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  };
  const std::size_t n = input_triangulation.number_of_vertices();
  if (!result.triangulation || result.uv.size() != n || mesh.number_of_vertices() != n)
    return finish(false, "export_result: the result has no UVs or triangulation for the " +
                             std::to_string(n) + " input vertices");
  const Intrinsic_triangulation<GT>& tr = *result.triangulation;
  rep.triangulation_changed = !internal::same_edges(input_triangulation, tr);

  IO::Textured_obj_options obj_options;
  obj_options.write_texture = options.write_texture;
  std::string error;
  std::vector<std::vector<typename Common_subdivision::Point_2>> input_polylines;
  bool written = false;
  if (rep.triangulation_changed && nc != nullptr) {
    // ---- uv.obj: the common subdivision with its exact per-vertex UVs
    const Common_subdivision sub = make_common_subdivision(mesh, nc->triangulation(), *nc, result.uv);
    if (sub.is_valid()) {
      if (!IO::write_textured_obj(dir, sub.mesh(), sub.uv_map(), error, obj_options))
        return finish(false, error);
      rep.uv_obj_is_common_subdivision = true;
      rep.subdivision = sub.statistics();
      // its energy from its own 3D positions and UVs (independent of the intrinsic lengths)
      const Intrinsic_triangulation<GT> sub_tr(sub.mesh());
      UV_map sub_uv(sub.mesh().number_of_vertices());
      for (auto v : sub.mesh().vertices()) {
        const auto p = get(sub.uv_map(), v);
        sub_uv[v.idx()] = Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      }
      rep.uv_obj_energy = evaluate_energy(energy, sub_tr, sub_uv);
      input_polylines = sub.input_edge_polylines_uv();
      written = true;
    } else {
      rep.warnings.push_back("common subdivision not extracted (" + sub.error() +
                             "): uv.obj holds the input triangulation with the intrinsic UVs");
    }
  }
  if (!written) {
    // ---- uv.obj: input connectivity, result UVs (vertex i <-> i-th vertex of mesh)
    std::vector<Eigen::Vector2d> by_index(mesh.num_vertices(), Eigen::Vector2d::Zero());
    std::size_t i = 0;
    for (Vertex_index v : mesh.vertices()) by_index[std::size_t(v)] = result.uv[i++];
    internal::UV_vector_map<Vertex_index> uv_map;
    uv_map.by_index = &by_index;
    if (!IO::write_textured_obj(dir, mesh, uv_map, error, obj_options)) return finish(false, error);
    rep.uv_obj_energy = evaluate_energy(energy, input_triangulation, result.uv);
  }
  rep.files.push_back("uv.obj");
  rep.files.push_back("uv.mtl");
  if (options.write_texture) rep.files.push_back(obj_options.texture_filename);

  // ---- intrinsic faces, UVs and lengths
  const auto& m = tr.mesh();
  std::vector<std::array<double, 2>> uvs(n);
  for (std::size_t v = 0; v < n; ++v)
    uvs[v] = {{result.uv[v].x(), result.uv[v].y()}};
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<double> density;
  faces.reserve(m.number_of_faces());
  density.reserve(m.number_of_faces());
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const std::size_t a = m.source(h).idx(), b = m.target(h).idx(), c = m.target(m.next(h)).idx();
    faces.push_back({{a, b, c}});
    const std::array<double, 3> L = tr.face_lengths(h);
    const Rest_triangle rest(L[0], L[1], L[2]);
    density.push_back(rest.is_degenerate() ? std::numeric_limits<double>::quiet_NaN()
                                           : energy.density(triangle_jacobian(
                                                 rest, result.uv[a], result.uv[b], result.uv[c])));
  }

  if (rep.triangulation_changed) {
    std::vector<std::array<double, 3>> points(n);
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
    } else {
      if (!IO::write_intrinsic_obj(IO::internal::join_path(dir, "intrinsic.obj"),
                                   IO::internal::join_path(dir, "intrinsic_lengths.txt"), points,
                                   uvs, faces, lengths, error))
        return finish(false, error);
      rep.files.push_back("intrinsic.obj");
      rep.files.push_back("intrinsic_lengths.txt");
    }
  }

  if (options.write_layout_svg) {
    IO::Svg_layout_options svg;
    svg.size_px = options.svg_size_px;
    // short: the legend is about 25 characters wide
    const std::string name = DistortionEnergy::name();
    svg.colormap_label = (name == "symmetric_dirichlet" ? std::string("sym. Dirichlet")
                          : name == "arap"              ? std::string("ARAP")
                                                        : name) +
                         " density";
    // input edges: their images through the crossings (only when they differ
    // from the intrinsic edges, i.e. after flips)
    std::vector<std::vector<std::array<double, 2>>> polylines;
    polylines.reserve(input_polylines.size());
    for (const auto& pl : input_polylines) {
      polylines.emplace_back();
      for (const auto& p : pl) polylines.back().push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y())}});
    }
    svg.draw_input_edges = !polylines.empty();
    if (!IO::write_layout_svg(IO::internal::join_path(dir, "layout.svg"), uvs, faces, density,
                              polylines, error, svg))
      return finish(false, error);
    rep.files.push_back("layout.svg");
  }
  return finish(true, "");
}

} // namespace tools
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_TOOLS_EXPORT_RESULT_H
