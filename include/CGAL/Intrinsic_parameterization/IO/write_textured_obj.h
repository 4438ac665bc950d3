// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Export of a mesh with per-vertex UVs as a textured Wavefront OBJ that
// MeshLab and Blender display with a checker: DIR/uv.obj + DIR/uv.mtl +
// DIR/checker.png (see checker_texture.h).
//
// Why the UVs are written raw: the distortion energies (harmonic, ARAP,
// symmetric Dirichlet) depend on the UV scale, and the exported file is what
// the independent evaluator (shared/tools/uv_energy.py) measures. So by
// default `vt` are the UVs themselves, written so that they read back
// bit-exactly, and the texture is a seamless tile that repeats once per UV
// unit: GL_REPEAT is the default wrap mode of both viewers. The MTL uses no `map_Kd -s ...`
// option to rescale instead, because MeshLab reads everything after `map_Kd `
// as the file name. For meshes far from unit size, the option
// `uv_scale_for_texture` maps the UVs into [0,1]² by a similarity (one
// scale, one translation: angles and relative areas are kept, the energies
// of the file then change with the scale); the OBJ header records it.
// The MTL has Ka 0 0 0 (Blender's OBJ importer has read Ka as metalness),
// Kd 1 1 1, Ks 0 0 0 and illum 1: a matte, unlit-looking checker.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_TEXTURED_OBJ_H

#include <CGAL/Intrinsic_parameterization/IO/checker_texture.h>
#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>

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
  /// `false` (default): `vt` are the raw UVs. `true`: `vt` = s·(uv − min)
  /// with one scale s = 1 / (largest side of the UV bounding box), so the
  /// UVs fill [0,1]² and the tile appears once, isotropically.
  bool uv_scale_for_texture = false;
  /// Write one `vn` per vertex (faces `f a/a/a`), for smooth shading: the
  /// angle-weighted average of the normals of the faces around the vertex
  /// and around every vertex at the same position (so that a seam, whose
  /// vertices have one copy per side, shades smoothly).
  bool write_normals = false;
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
                        std::string& error, const Textured_obj_options& options) {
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

  // Optional similarity into [0,1]^2.
  double scale = 1, tu = 0, tv = 0;
  if (options.uv_scale_for_texture && !tex.empty()) {
    double lo[2] = {tex[0][0], tex[0][1]}, hi[2] = {tex[0][0], tex[0][1]};
    for (const auto& w : tex)
      for (int c = 0; c < 2; ++c) {
        lo[c] = (std::min)(lo[c], w[c]);
        hi[c] = (std::max)(hi[c], w[c]);
      }
    const double extent = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
    scale = extent > 0 ? 1.0 / extent : 1.0;
    tu = lo[0];
    tv = lo[1];
  }

  const std::string obj_name = options.basename + ".obj";
  const std::string mtl_name = options.basename + ".mtl";
  const std::string obj_path = internal::join_path(dir, obj_name);
  internal::Text_buffer obj(obj_path);
  if (!obj.is_open()) return fail(obj.open_error());
  obj << "# Intrinsic_parameterization: mesh with per-vertex UVs\n";
  obj << "# vertices " << nv << " faces " << mesh.number_of_faces() << "\n";
  if (options.uv_scale_for_texture)
    obj << "# vt = s * (uv - (tu, tv)) with s = " << scale << ", tu = " << tu << ", tv = " << tv
        << " (uv_scale_for_texture): energies of this file are those of the scaled UVs\n";
  else
    obj << "# vt are the raw UVs; the texture tile (" << options.checker_squares
        << " squares) repeats once per UV unit\n";
  obj << "mtllib " << mtl_name << "\n";
  for (const auto& q : xyz)
    obj << "v " << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
  for (const auto& w : tex) {
    if (options.uv_scale_for_texture)
      obj << "vt " << scale * (w[0] - tu) << ' ' << scale * (w[1] - tv) << '\n';
    else
      obj << "vt " << w[0] << ' ' << w[1] << '\n';
  }
  if (options.write_normals) {
    std::vector<std::array<std::size_t, 3>> triangles;
    for (auto f : mesh.faces()) {
      std::array<std::size_t, 3> t = {{0, 0, 0}};
      int k = 0;
      for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if (k < 3) t[std::size_t(k++)] = index[std::size_t(v)];
      if (k == 3) triangles.push_back(t);
    }
    for (const auto& n : internal::angle_weighted_normals(xyz, triangles))
      obj << "vn " << n[0] << ' ' << n[1] << ' ' << n[2] << '\n';
  }
  obj << "usemtl " << options.material_name << "\n";
  for (auto f : mesh.faces()) {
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
