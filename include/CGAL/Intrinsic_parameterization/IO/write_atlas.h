// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A packed atlas (Atlas.h) as one textured mesh: every chart that succeeded
// contributes its textured mesh (its common subdivision once flipped, else
// the chart itself) with its packed UVs, so that the UVs are discontinuous
// exactly along the seams (a seam vertex has one copy per chart side, at
// the same position). write_atlas() writes it as uv.obj + uv.mtl +
// checker.png, with layout.svg and intrinsic.obj of all charts;
// atlas_stats_json() is the atlas's stats.json.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_ATLAS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_ATLAS_H

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/checker_texture.h>
#include <CGAL/Intrinsic_parameterization/IO/json_writer.h>
#include <CGAL/Intrinsic_parameterization/IO/write_intrinsic_obj.h>
#include <CGAL/Intrinsic_parameterization/IO/write_layout_svg.h>
#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/IO/write_stats_json.h>
#include <CGAL/Intrinsic_parameterization/IO/write_textured_obj.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// The textured mesh of an atlas: the union of its packed charts.
struct Atlas_textured_mesh {
  typedef CGAL::Epick::Point_3 Point_3;
  typedef CGAL::Epick::Point_2 Point_2;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  Mesh mesh;
  Mesh::Property_map<Mesh::Vertex_index, Point_2> uv;
  std::vector<std::size_t> chart_of_face; ///< by face index of `mesh`
  /// With input normals: the normal of each vertex of `mesh` (NaN where unknown).
  std::vector<std::array<double, 3>> normal;
};

/// The union of the packed charts of `atlas` with their packed UVs; with
/// `input_normals` (by input vertex index) also each vertex's normal.
template <class Point_3>
Atlas_textured_mesh
atlas_textured_mesh(const Atlas_result<Point_3>& atlas,
                    const std::vector<std::array<double, 3>>* input_normals = nullptr) {
  typedef Atlas_textured_mesh::Mesh Mesh;
  Atlas_textured_mesh out;
  out.uv =
      out.mesh.add_property_map<Mesh::Vertex_index, Atlas_textured_mesh::Point_2>("v:uv").first;
  for (std::size_t c = 0; c < atlas.charts.size(); ++c) {
    const Atlas_chart<Point_3>& ac = atlas.charts[c];
    if (!ac.packed) continue;
    // its textured mesh: the subdivision, or the chart with its own UVs
    auto to_input = [&](std::size_t v) { return ac.chart.input_vertex[v]; };
    auto add = [&](const auto& mesh, auto point_of, auto uv_of, auto location_of) {
      std::vector<Mesh::Vertex_index> id(mesh.number_of_vertices());
      for (auto v : mesh.vertices()) {
        const auto p = point_of(v);
        id[v.idx()] = out.mesh.add_vertex(Atlas_textured_mesh::Point_3(
            CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
        const Eigen::Vector2d w = ac.offset + ac.scale * uv_of(v);
        out.uv[id[v.idx()]] = Atlas_textured_mesh::Point_2(w.x(), w.y());
        if (input_normals)
          out.normal.push_back(IO::internal::normal_at(location_of(v), *input_normals, to_input));
      }
      for (auto f : mesh.faces()) {
        std::vector<Mesh::Vertex_index> corners;
        for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          corners.push_back(id[v.idx()]);
        out.mesh.add_face(corners);
        out.chart_of_face.push_back(c);
      }
    };
    if (ac.result.subdivision) {
      const auto& sub = *ac.result.subdivision;
      add(
          sub.mesh(), [&](auto v) { return sub.mesh().point(v); },
          [&](auto v) {
            const auto p = get(sub.uv_map(), v);
            return Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
          },
          [&](auto v) { return sub.location(v); });
    } else {
      add(
          ac.chart.mesh, [&](auto v) { return ac.chart.mesh.point(v); },
          [&](auto v) { return ac.result.uv[v.idx()]; },
          [&](auto v) {
            Subdivision_vertex_location loc;
            loc.input_vertex = v.idx();
            return loc;
          });
    }
  }
  return out;
}

namespace IO {

/// \ingroup PkgIntrinsicParameterizationIO
/// Writes the packed charts of `atlas` into the existing directory `dir`:
/// uv.obj + uv.mtl (+ checker.png), one mesh whose UVs are the atlas layout
/// (in [0,1]² by default), discontinuous along the seams; layout.svg, every
/// chart's intrinsic triangles in the atlas shaded by their distortion
/// density, with the images of the input edges; and, when a chart's
/// triangulation changed, intrinsic.obj + intrinsic_lengths.txt, the charts'
/// intrinsic triangulations (chart vertices, packed UVs, intrinsic faces and
/// lengths). The faces of chart c form the group `chart_<c>` of uv.obj;
/// `options.input_normals` (by input vertex index) give its `vn` where
/// finite (`write_normals` and `fit_unit_square` do not apply: normals are
/// always written, and the layout is `Atlas_options`' packing).
/// The checker has `checker_squares` squares across the texture (0:
/// `automatic_checker_squares()` of the layout). The report lists the files
/// and the first failure, and counts uv.obj's inverted triangles as written.
template <class Point_3>
Export_report write_atlas(const std::string& dir, const Atlas_result<Point_3>& atlas,
                          const Export_options& options) {
  const bool write_texture = options.write_texture;
  const int checker_squares = options.checker_squares;
  const int svg_size_px = options.svg_size_px;
  Export_report rep;
  auto fail = [&](const std::string& message) {
    rep.ok = false;
    rep.message = message;
    return rep;
  };
  const Atlas_textured_mesh t =
      atlas_textured_mesh(atlas, options.input_normals.empty() ? nullptr : &options.input_normals);
  // the layout's extent and the fraction of its square the charts cover
  double lo[2] = {0, 0}, hi[2] = {0, 0}, covered = 0;
  bool any = false;
  for (const Atlas_chart<Point_3>& ac : atlas.charts) {
    if (!ac.packed) continue;
    covered += std::abs(ac.result.uv_area) * ac.scale * ac.scale;
    for (std::size_t v = 0; v < ac.result.uv.size(); ++v) {
      const Eigen::Vector2d w = packed_uv(ac, v);
      for (int c = 0; c < 2; ++c) {
        lo[c] = any ? (std::min)(lo[c], w[c]) : w[c];
        hi[c] = any ? (std::max)(hi[c], w[c]) : w[c];
      }
      any = true;
    }
  }
  const double extent = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  rep.checker_squares =
      checker_squares > 0 ? checker_squares
                          : automatic_checker_squares(t.mesh.number_of_faces(),
                                                      extent > 0 ? covered / (extent * extent) : 0,
                                                      extent > 0 ? extent : 1);
  rep.uv_transform.scale = atlas.uv_scale;
  Textured_obj_options o;
  o.write_texture = write_texture;
  o.checker_squares = rep.checker_squares;
  o.write_normals = true; // shared across the seams: smooth shading
  o.face_groups = t.chart_of_face;
  o.vertex_normals = t.normal;
  Textured_obj_summary written;
  std::string error;
  if (!write_textured_obj(dir, t.mesh, t.uv, error, o, written)) return fail(error);
  rep.uv_obj_inverted_triangles = written.inverted_uv_faces;
  rep.uv_obj_degenerate_triangles = written.degenerate_uv_faces;
  rep.files.push_back("uv.obj");
  rep.files.push_back("uv.mtl");
  if (write_texture) rep.files.push_back(o.texture_filename);

  // the charts' intrinsic triangulations, one after the other
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<double> density;
  std::vector<std::tuple<std::size_t, std::size_t, double>> lengths;
  std::vector<std::vector<std::array<double, 2>>> polylines;
  bool changed = false, lengths_ok = true;
  for (const Atlas_chart<Point_3>& ac : atlas.charts) {
    if (!ac.packed || !ac.result.triangulation) continue;
    const auto& tr = *ac.result.triangulation;
    const auto& m = tr.mesh();
    const std::size_t first = points.size();
    changed = changed || ac.result.triangulation_changed;
    for (auto v : m.vertices()) {
      const auto& p = m.point(v);
      points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
      const Eigen::Vector2d w = packed_uv(ac, v.idx());
      uvs.push_back({{w.x(), w.y()}});
    }
    for (auto f : m.faces()) {
      const auto h = m.halfedge(f);
      faces.push_back({{first + m.source(h).idx(), first + m.target(h).idx(),
                        first + m.target(m.next(h)).idx()}});
      density.push_back(f.idx() < ac.result.face_density.size()
                            ? ac.result.face_density[f.idx()]
                            : std::numeric_limits<double>::quiet_NaN());
    }
    for (auto e : m.edges()) {
      const auto h = m.halfedge(e);
      lengths.emplace_back(first + m.source(h).idx(), first + m.target(h).idx(), tr.length(e));
      lengths_ok = lengths_ok && tr.length(e) > 0 && std::isfinite(tr.length(e));
    }
    if (ac.result.subdivision)
      for (const auto& pl : ac.result.subdivision->input_edge_polylines_uv()) {
        polylines.emplace_back();
        for (const auto& p : pl) {
          const Eigen::Vector2d w = ac.offset + ac.scale * Eigen::Vector2d(CGAL::to_double(p.x()),
                                                                           CGAL::to_double(p.y()));
          polylines.back().push_back({{w.x(), w.y()}});
        }
      }
  }
  if (changed && lengths_ok) {
    if (!write_intrinsic_obj(internal::join_path(dir, "intrinsic.obj"),
                             internal::join_path(dir, "intrinsic_lengths.txt"), points, uvs, faces,
                             lengths, error))
      return fail(error);
    rep.files.push_back("intrinsic.obj");
    rep.files.push_back("intrinsic_lengths.txt");
  } else if (changed) {
    rep.warnings.push_back("intrinsic.obj not written: an intrinsic edge has zero or non-finite "
                           "length, which intrinsic_lengths.txt cannot store");
  }
  if (!options.write_layout_svg) return rep;
  Svg_layout_options svg;
  svg.size_px = svg_size_px;
  svg.colormap_label = internal::density_label(
      atlas.charts.empty() ? std::string() : std::string(atlas.charts[0].result.energy_name));
  svg.draw_input_edges = !polylines.empty();
  if (!write_layout_svg(internal::join_path(dir, "layout.svg"), uvs, faces, density, polylines,
                        error, svg))
    return fail(error);
  rep.files.push_back("layout.svg");
  return rep;
}

/// The same with the default `Export_options` but these (the layout is
/// always the packed one; `fit_unit_square` is `Atlas_options`').
template <class Point_3>
Export_report write_atlas(const std::string& dir, const Atlas_result<Point_3>& atlas,
                          bool write_texture = checker_png_supported(), int checker_squares = 0,
                          int svg_size_px = 2048) {
  Export_options options;
  options.write_texture = write_texture;
  options.checker_squares = checker_squares;
  options.svg_size_px = svg_size_px;
  return write_atlas(dir, atlas, options);
}

namespace internal {

template <class Result>
void write_chart_result(internal::Json_writer& j, const Result& r) {
  j.member("status", r.ok() ? "ok" : error_code_message(r.code));
  j.member("message", r.message);
  j.member("energy", r.energy);
  j.member("raw_energy", r.raw_energy);
  j.member("start_raw_energy", r.start_raw_energy);
  j.member("stopped", r.stopped());
  j.member("inverted_triangles", r.inverted_triangles);
  j.member("degenerate_uv_triangles", r.degenerate_uv_triangles);
  j.member("boundary_self_intersections", r.boundary_self_intersections);
  j.member("uv_obj_energy", r.textured_mesh_energy.reported);
  // (Parameterization_options::mollify: the chart's energy is of its mollified metric)
  j.member("mollification_delta", r.mollification_delta);
  j.member("flips", r.alternation.total_flips);
  j.member("outer_iterations", r.alternation.iterations.size());
  j.member("position_iterations", r.position_iterations);
  j.member("seconds", r.seconds_total);
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationIO
/// The stats.json of an atlas: input and the topology of each component,
/// the cut (seam edges, seam length, also relative to sqrt(surface area)),
/// per chart its energy (the optimizer's scale), flips, inverted triangles
/// and time, the factor `uv_obj_scale` from the optimizers' scale to the
/// packed UVs, and the phases' seconds; `info` gives what the atlas does not
/// know (input path, notices, status, load and export times).
template <class Atlas>
std::string atlas_stats_json(const Atlas& atlas, const char* energy, bool divided,
                             const Run_information& info, const std::string& seams_file = "",
                             const Export_report* exported = nullptr) {
  internal::Json_writer j;
  j.begin_object();
  internal::write_run_header(j, info, atlas.surface_area);
  j.key("components").begin_array();
  for (const Component_topology& t : atlas.components) {
    j.begin_object();
    j.member("faces", t.faces);
    j.member("genus", t.genus);
    j.member("boundary_loops", t.boundary_loops);
    j.member("topology", t.description());
    j.member("cut_edges", t.cut_edges);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  j.member("energy_name", energy);
  j.member("energy_convention", divided ? "per chart: sum of area * density, divided by its UV area"
                                        : "sum of area * density");
  j.member("cut", seams_file.empty() ? "cut graph" : "user seams");
  j.member("seams_file", seams_file);
  j.member("charts", atlas.charts.size());
  j.member("failed_charts", atlas.failed_charts());
  j.member("seam_edges", atlas.seam_edges);
  j.member("seam_length", atlas.seam_length);
  j.member("seam_length_relative",
           atlas.surface_area > 0 ? atlas.seam_length / std::sqrt(atlas.surface_area) : 0.0);
  // energies in the optimizers' scale; uv.obj holds uv_obj_scale x those UVs
  double energy_sum = 0;
  std::size_t inverted = 0;
  for (const auto& c : atlas.charts)
    if (c.packed) {
      energy_sum += c.result.energy;
      inverted += c.result.inverted_triangles;
    }
  j.member("energy", divided ? std::numeric_limits<double>::quiet_NaN() : energy_sum);
  std::size_t boundary_intersections = 0;
  for (const auto& c : atlas.charts)
    if (c.packed) boundary_intersections += c.result.boundary_self_intersections;
  j.member("inverted_triangles", inverted);
  j.member("boundary_self_intersections", boundary_intersections);
  // per chart c: vt = offset_c + scale_c * uv (its "offset" and "scale");
  // uv_obj_scale is the common factor of the fit into [0,1]^2
  j.member("uv_obj_scale", atlas.uv_scale);
  if (exported) {
    j.member("uv_obj_inverted_triangles", exported->uv_obj_inverted_triangles);
    j.member("uv_obj_degenerate_triangles", exported->uv_obj_degenerate_triangles);
    j.member("checker_squares", exported->checker_squares);
  }
  j.key("charts_detail").begin_array();
  for (std::size_t c = 0; c < atlas.charts.size(); ++c) {
    const auto& ac = atlas.charts[c];
    j.begin_object();
    j.member("chart", c);
    j.member("component", ac.chart.component);
    j.member("faces", ac.chart.mesh.number_of_faces());
    j.member("vertices", ac.chart.mesh.number_of_vertices());
    j.member("surface_area", ac.surface_area);
    j.member("packed", ac.packed);
    j.member("scale", ac.scale);
    j.key("offset").begin_array();
    j.value(ac.offset.x());
    j.value(ac.offset.y());
    j.end_array();
    internal::write_chart_result(j, ac.result);
    j.end_object();
  }
  j.end_array();
  j.key("files").begin_array();
  if (exported)
    for (const std::string& f : exported->files)
      j.value(f);
  j.value("stats.json");
  j.end_array();
  j.key("warnings").begin_array();
  if (exported)
    for (const std::string& w : exported->warnings)
      j.value(w);
  for (std::size_t c = 0; c < atlas.charts.size(); ++c) {
    const auto& r = atlas.charts[c].result;
    if (!atlas.charts[c].packed) continue;
    if (r.inverted_triangles > 0)
      j.value("chart " + std::to_string(c) + ": " + std::to_string(r.inverted_triangles) +
              " inverted UV triangle(s)");
    if (r.boundary_self_intersections > 0)
      j.value("chart " + std::to_string(c) + ": the UV boundary overlaps itself (" +
              std::to_string(r.boundary_self_intersections) +
              " intersecting pair(s) of boundary edges)");
  }
  j.end_array();
  j.key("seconds").begin_object();
  j.member("load", info.seconds_load);
  j.member("validation", info.seconds_validation);
  j.member("cut", atlas.seconds_cut);
  j.member("parameterize", atlas.seconds_parameterize);
  // of which: the charts' optimization (positions + flips) and common subdivisions
  double optimize = 0, subdivision = 0;
  for (const auto& c : atlas.charts) {
    optimize += c.result.seconds_total;
    subdivision += c.result.seconds_subdivision;
  }
  j.member("optimize", optimize);
  j.member("subdivision", subdivision);
  j.member("pack", atlas.seconds_pack);
  j.member("export", info.seconds_export);
  j.member("total", info.seconds_total);
  j.end_object();
  j.end_object();
  return j.str();
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_ATLAS_H
