// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Export of a mesh with per-vertex UVs as a textured Wavefront OBJ that
// MeshLab and Blender display with a checker: DIR/uv.obj + DIR/uv.mtl +
// DIR/checker.png (see checker_texture.h).
//
// The UVs: the distortion energies (harmonic, ARAP, symmetric Dirichlet)
// depend on the UV scale, and the exported file is what the independent
// evaluator (shared/tools/uv_energy.py) measures. So `vt` are the UVs
// through one explicit similarity, `UV_transform` (one scale, one
// translation: angles and relative areas are kept), recorded in the OBJ
// header; the identity writes the UVs themselves so that they read back
// bit-exactly. The exporters of this package fit the layout into [0,1]²
// (what texturing tools expect) and report the factor. The texture is a
// seamless tile that repeats once per UV unit (GL_REPEAT is the default
// wrap mode of both viewers); the MTL uses no `map_Kd -s ...` option to
// rescale instead, because MeshLab reads everything after `map_Kd ` as the
// file name.
// The MTL has Ka 0 0 0 (Blender's OBJ importer has read Ka as metalness),
// Kd 1 1 1, Ks 0 0 0 and illum 1: a matte, unlit-looking checker.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H

#include <CGAL/Intrinsic_parameterization/IO/checker_texture.h>
#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {

/// A similarity of the UV plane applied on export: `vt = scale · (uv − origin)`.
struct UV_transform {
  double scale = 1;
  std::array<double, 2> origin = {{0, 0}};

  bool is_identity() const { return scale == 1 && origin[0] == 0 && origin[1] == 0; }
  std::array<double, 2> operator()(double u, double v) const {
    return {{scale * (u - origin[0]), scale * (v - origin[1])}};
  }
  /// The transform taking the box [lo, hi] into [0,1]²: its lower corner to
  /// 0 and its longest side to length 1 (aspect kept). Rounding is monotone,
  /// so every point of the box lands in [0,1]². The identity for an empty,
  /// flat or non-finite box.
  static UV_transform fit_unit_square(const std::array<double, 2>& lo,
                                      const std::array<double, 2>& hi) {
    UV_transform t;
    const double extent = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
    if (!(extent > 0) || !std::isfinite(extent) || !std::isfinite(lo[0]) || !std::isfinite(lo[1]))
      return t;
    t.scale = 1.0 / extent;
    while (t.scale * extent > 1.0)
      t.scale = std::nextafter(t.scale, 0.0);
    t.origin = lo;
    return t;
  }
};

/// The checker squares per texture tile that suit a layout of `faces`
/// triangles covering the fraction `coverage` of its square, which spans
/// `tiles` texture tiles across (1 when fitted into [0,1]²): a square about
/// four mean triangle edges wide, so that both the distortion and the
/// triangles stay visible. Even (the tile repeats seamlessly), at least 2,
/// and at least 16 texels wide at `texture_size_px`; a layout of many tiles
/// (raw UVs of a large model) gets 2.
inline int automatic_checker_squares(std::size_t faces, double coverage, double tiles,
                                     int texture_size_px = 1024) {
  if (faces == 0 || !(coverage > 0) || !(tiles > 0) || !std::isfinite(tiles)) return 16;
  // equilateral triangles of area coverage / faces have edges 1.52 sqrt(area)
  const double edge = 1.52 * std::sqrt((std::min)(coverage, 1.0) / double(faces));
  const double across_layout = 1.0 / (4.0 * edge);
  const int max_squares = (std::max)(2, texture_size_px / 16);
  const double per_tile = across_layout / tiles;
  int k = 2 * int(std::lround(per_tile / 2));
  return (std::min)(max_squares - max_squares % 2, (std::max)(2, k));
}

/// Options of `write_textured_obj()`.
struct Textured_obj_options {
  /// The files are `<basename>.obj` and `<basename>.mtl`.
  std::string basename = "uv";
  /// Write the checker PNG (needs libpng, see `checker_png_supported()`). When
  /// `false` the MTL still references `texture_filename`.
  bool write_texture = true;
  /// Texture file name, relative to the output directory.
  std::string texture_filename = "checker.png";
  /// Material name in the MTL (`newmtl`) and the OBJ (`usemtl`).
  std::string material_name = "checker";
  /// Texture side in pixels.
  int texture_size_px = 1024;
  /// Checker squares per texture tile side (even, so that the checker
  /// alternates across tile seams); with raw UVs, squares per UV unit.
  int checker_squares = 16;
  /// `vt = uv_transform(uv)`; the identity (default) writes the UVs themselves.
  UV_transform uv_transform;
  /// `true`: ignore `uv_transform` and use
  /// `UV_transform::fit_unit_square()` of this mesh's UV bounding box, so the
  /// UVs fill [0,1]² and the tile appears once, isotropically.
  bool uv_scale_for_texture = false;
  /// Write one `vn` per vertex (faces `f a/a/a`), for smooth shading: the
  /// angle-weighted average of the normals of the faces around the vertex
  /// and around every vertex at the same position (so that a seam, whose
  /// vertices have one copy per side, shades smoothly).
  bool write_normals = false;
  /// With `write_normals`: given normals by vertex index (e.g. the input
  /// file's own), used where finite; the angle-weighted normal elsewhere.
  std::vector<std::array<double, 3>> vertex_normals;
  /// When not empty: a group index per face (by face index), written as
  /// `g <group_prefix><index>` lines before each run of faces of one group
  /// (e.g. the charts of an atlas; viewers import the mesh as one object).
  std::vector<std::size_t> face_groups;
  std::string group_prefix = "chart_";
};

namespace internal {

// Angle-weighted vertex normals of the triangles `faces` over the points
// `xyz`, shared by the vertices at exactly the same position; a vertex
// without a nondegenerate face gets (0, 0, 1).
inline std::vector<std::array<double, 3>>
angle_weighted_normals(const std::vector<std::array<double, 3>>& xyz,
                       const std::vector<std::array<std::size_t, 3>>& faces) {
  // one slot per distinct position
  std::vector<std::size_t> order(xyz.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return xyz[a] < xyz[b]; });
  std::vector<std::size_t> slot(xyz.size(), 0);
  std::size_t slots = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && xyz[order[k]] != xyz[order[k - 1]]) ++slots;
    slot[order[k]] = slots;
  }
  std::vector<std::array<double, 3>> sum(xyz.empty() ? 0 : slots + 1, {{0, 0, 0}});
  auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
  };
  for (const auto& f : faces) {
    const auto& p = xyz[f[0]];
    const auto& q = xyz[f[1]];
    const auto& r = xyz[f[2]];
    const std::array<double, 3> u = sub(q, p), v = sub(r, p);
    std::array<double, 3> n = {
        {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0) || !std::isfinite(len)) continue;
    for (double& c : n)
      c /= len;
    for (int k = 0; k < 3; ++k) {
      const std::array<double, 3> a = sub(xyz[f[(k + 1) % 3]], xyz[f[k]]),
                                  b = sub(xyz[f[(k + 2) % 3]], xyz[f[k]]);
      const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]),
                   nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      if (!(na > 0 && nb > 0)) continue;
      const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb);
      const double angle = std::acos((std::max)(-1.0, (std::min)(1.0, c)));
      for (int d = 0; d < 3; ++d)
        sum[slot[f[k]]][d] += angle * n[d];
    }
  }
  std::vector<std::array<double, 3>> normal(xyz.size());
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const auto& n = sum[slot[i]];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    normal[i] = len > 0 ? std::array<double, 3>{{n[0] / len, n[1] / len, n[2] / len}}
                        : std::array<double, 3>{{0, 0, 1}};
  }
  return normal;
}

} // namespace internal

/// What `write_textured_obj()` wrote, counted on the `vt` as written (they
/// read back bit-exactly), by exact orientation.
struct Textured_obj_summary {
  std::size_t vertices = 0, faces = 0;
  std::size_t inverted_uv_faces = 0;   ///< triangles with negative UV orientation
  std::size_t degenerate_uv_faces = 0; ///< triangles with collinear UVs
};

/// Writes `mesh` with the per-vertex UVs `uv` as a textured OBJ in the
/// existing directory `dir`: `<basename>.obj` (`mtllib`, `v x y z`, one
/// `vt u v` per vertex in the same order, `usemtl`, `f a/a b/b c/c`, 1-based,
/// vertices numbered in the order of `vertices(mesh)`), `<basename>.mtl`
/// (material with `map_Kd <texture_filename>`) and, if
/// `options.write_texture`, the checker PNG. Coordinates are written in the
/// shortest form that reads back exactly (at most 17 significant digits).
/// Polygonal faces are written as they are (the evaluator uv_energy.py needs
/// triangles).
///
/// \tparam Point_3 the point type of the `Surface_mesh`
/// \tparam UVMap a readable property map from
///         `Surface_mesh<Point_3>::Vertex_index` to a 2D point type with `x()`
///         and `y()` (e.g. `Point_2` of a CGAL kernel)
/// \return `false` with a message in `error` if a position or UV is not
///         finite (the message names the vertex), a file cannot be written
///         (e.g. `dir` does not exist), or the texture cannot be written (then
///         the OBJ and MTL have been written and the message says so).
template <class Point_3, class UVMap>
bool write_textured_obj(const std::string& dir, const CGAL::Surface_mesh<Point_3>& mesh, UVMap uv,
                        std::string& error, const Textured_obj_options& options,
                        Textured_obj_summary& summary) {
  summary = Textured_obj_summary();
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex_index;
  error.clear();
  auto fail = [&](const std::string& message) {
    error = "write_textured_obj: " + message;
    return false;
  };
  if (options.basename.empty()) return fail("empty basename");
  if (options.write_texture &&
      (options.texture_size_px < 8 || options.texture_size_px > 16384 ||
       options.checker_squares < 1 || options.checker_squares > options.texture_size_px / 4))
    return fail("texture_size_px must be in [8, 16384] and checker_squares in [1, "
                "texture_size_px / 4]");

  // Gather and validate first, so that bad input leaves no partial files.
  const std::size_t nv = mesh.number_of_vertices();
  std::vector<std::array<double, 3>> xyz;
  std::vector<std::array<double, 2>> tex;
  xyz.reserve(nv);
  tex.reserve(nv);
  // Surface_mesh indices are dense up to removed (garbage) elements.
  std::vector<std::size_t> index(mesh.num_vertices(), 0);
  for (Vertex_index v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    const std::array<double, 3> q = {
        {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    const auto t = get(uv, v);
    const std::array<double, 2> w = {{CGAL::to_double(t.x()), CGAL::to_double(t.y())}};
    const std::size_t k = xyz.size();
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2])) {
      std::ostringstream os;
      os << "vertex " << k << " (" << v << ") has a non-finite position (" << q[0] << ", " << q[1]
         << ", " << q[2] << ")";
      return fail(os.str());
    }
    if (!std::isfinite(w[0]) || !std::isfinite(w[1])) {
      std::ostringstream os;
      os << "vertex " << k << " (" << v << ") has a non-finite UV (" << w[0] << ", " << w[1] << ")";
      return fail(os.str());
    }
    index[std::size_t(v)] = k;
    xyz.push_back(q);
    tex.push_back(w);
  }

  UV_transform transform = options.uv_transform;
  if (options.uv_scale_for_texture && !tex.empty()) {
    std::array<double, 2> lo = tex[0], hi = tex[0];
    for (const auto& w : tex)
      for (int c = 0; c < 2; ++c) {
        lo[c] = (std::min)(lo[c], w[c]);
        hi[c] = (std::max)(hi[c], w[c]);
      }
    transform = UV_transform::fit_unit_square(lo, hi);
  }

  std::vector<std::array<double, 2>> written(tex.size());
  for (std::size_t k = 0; k < tex.size(); ++k)
    written[k] = transform(tex[k][0], tex[k][1]);
  summary.vertices = nv;
  summary.faces = mesh.number_of_faces();
  for (auto f : mesh.faces()) {
    std::array<std::size_t, 3> t = {{0, 0, 0}};
    int k = 0;
    for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) t[std::size_t(k++)] = index[std::size_t(v)];
    if (k != 3 || mesh.degree(f) != 3) continue;
    typedef CGAL::Epick::Point_2 P2;
    const auto o = CGAL::orientation(P2(written[t[0]][0], written[t[0]][1]),
                                     P2(written[t[1]][0], written[t[1]][1]),
                                     P2(written[t[2]][0], written[t[2]][1]));
    if (o == CGAL::NEGATIVE) ++summary.inverted_uv_faces;
    if (o == CGAL::COLLINEAR) ++summary.degenerate_uv_faces;
  }

  const std::string obj_name = options.basename + ".obj";
  const std::string mtl_name = options.basename + ".mtl";
  const std::string obj_path = internal::join_path(dir, obj_name);
  internal::Text_buffer obj(obj_path);
  if (!obj.is_open()) return fail(obj.open_error());
  obj << "# Intrinsic_parameterization: mesh with per-vertex UVs\n";
  obj << "# vertices " << nv << " faces " << mesh.number_of_faces() << "\n";
  if (!transform.is_identity())
    obj << "# vt = s * (uv - (u0, v0)) with s = " << transform.scale
        << ", u0 = " << transform.origin[0] << ", v0 = " << transform.origin[1]
        << (options.uv_scale_for_texture ? " (uv_scale_for_texture)" : "")
        << ": energies of this file are those of the scaled UVs\n";
  else
    obj << "# vt are the raw UVs; the texture tile (" << options.checker_squares
        << " squares) repeats once per UV unit\n";
  obj << "mtllib " << mtl_name << "\n";
  for (const auto& q : xyz)
    obj << "v " << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
  for (const auto& t : written)
    obj << "vt " << t[0] << ' ' << t[1] << '\n';
  if (options.write_normals) {
    std::vector<std::array<std::size_t, 3>> triangles;
    for (auto f : mesh.faces()) {
      std::array<std::size_t, 3> t = {{0, 0, 0}};
      int k = 0;
      for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if (k < 3) t[std::size_t(k++)] = index[std::size_t(v)];
      if (k == 3) triangles.push_back(t);
    }
    std::vector<std::array<double, 3>> normals = internal::angle_weighted_normals(xyz, triangles);
    for (Vertex_index v : mesh.vertices()) {
      const std::size_t i = std::size_t(v);
      if (i < options.vertex_normals.size() && std::isfinite(options.vertex_normals[i][0]) &&
          std::isfinite(options.vertex_normals[i][1]) &&
          std::isfinite(options.vertex_normals[i][2]))
        normals[index[i]] = options.vertex_normals[i];
    }
    for (const auto& n : normals)
      obj << "vn " << n[0] << ' ' << n[1] << ' ' << n[2] << '\n';
  }
  obj << "usemtl " << options.material_name << "\n";
  std::size_t group = static_cast<std::size_t>(-1);
  for (auto f : mesh.faces()) {
    if (!options.face_groups.empty() && std::size_t(f) < options.face_groups.size() &&
        options.face_groups[std::size_t(f)] != group) {
      group = options.face_groups[std::size_t(f)];
      obj << "g " << options.group_prefix << group << '\n';
    }
    obj << 'f';
    for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const std::size_t k = index[std::size_t(v)] + 1;
      obj << ' ' << k << '/' << k;
      if (options.write_normals) obj << '/' << k;
    }
    obj << '\n';
  }

  internal::Text_buffer mtl;
  mtl << "# Intrinsic_parameterization: checker material for " << obj_name << "\n"
      << "newmtl " << options.material_name << "\n"
      << "Ka 0 0 0\n"
      << "Kd 1 1 1\n"
      << "Ks 0 0 0\n"
      << "Ns 0\n"
      << "d 1\n"
      << "illum 1\n"
      << "map_Kd " << options.texture_filename << "\n";

  // (the material first: the OBJ gets its name last, complete, see file_utils.h)
  std::string message;
  const std::string mtl_path = internal::join_path(dir, mtl_name);
  if (!internal::write_text_file(mtl_path, mtl.str(), message)) return fail(message);
  if (!obj.finish(message)) return fail(message);
  if (options.write_texture) {
    const std::string png_path = internal::join_path(dir, options.texture_filename);
    if (!write_checker_png(png_path, options.texture_size_px, options.checker_squares, &message))
      return fail("'" + obj_path + "' and '" + mtl_path +
                  "' written, but not the texture: " + message);
  }
  return true;
}

/// Same as above without the summary.
template <class Point_3, class UVMap>
bool write_textured_obj(const std::string& dir, const CGAL::Surface_mesh<Point_3>& mesh, UVMap uv,
                        std::string& error, const Textured_obj_options& options) {
  Textured_obj_summary summary;
  return write_textured_obj(dir, mesh, uv, error, options, summary);
}

/// Same as above with default options except the file base name and whether
/// the checker PNG is written.
template <class Point_3, class UVMap>
bool write_textured_obj(const std::string& dir, const CGAL::Surface_mesh<Point_3>& mesh, UVMap uv,
                        std::string& error, const std::string& basename = "uv",
                        bool write_texture = true) {
  Textured_obj_options options;
  options.basename = basename;
  options.write_texture = write_texture;
  return write_textured_obj(dir, mesh, uv, error, options);
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H
