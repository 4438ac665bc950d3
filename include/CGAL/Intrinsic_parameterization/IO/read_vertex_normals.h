// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The per-vertex normals a mesh file carries, so that the exported uv.obj
// shades like the input (its crease and smoothing choices kept) instead of
// with recomputed normals: OBJ `vn` referenced by the faces' `v/vt/vn` or
// `v//vn` corners (the corner normals of a vertex averaged), OFF files whose
// header has `N` (NOFF, CNOFF, ...: `x y z nx ny nz ...`), and PLY vertex
// properties nx ny nz (through CGAL's PLY reader, which stores them in the
// "v:normal" map). CGAL's soup readers, which read_disk_mesh() uses, drop
// the normals, hence this second, normals-only pass.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_VERTEX_NORMALS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_VERTEX_NORMALS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {

namespace internal {

inline std::array<double, 3> no_normal() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{nan, nan, nan}};
}

// Unit length, or no_normal() when zero or not finite.
inline std::array<double, 3> unit_or_none(const std::array<double, 3>& n) {
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0) || !std::isfinite(len)) return no_normal();
  return {{n[0] / len, n[1] / len, n[2] / len}};
}

inline std::vector<std::array<double, 3>> read_OBJ_normals(std::istream& in) {
  std::vector<std::array<double, 3>> vn, sum;
  std::size_t nv = 0;
  std::vector<char> has;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    is.imbue(std::locale::classic());
    std::string tag;
    if (!(is >> tag)) continue;
    if (tag == "v") {
      ++nv;
    } else if (tag == "vn") {
      std::array<double, 3> n = no_normal();
      is >> n[0] >> n[1] >> n[2];
      vn.push_back(n);
    } else if (tag == "f") {
      std::string corner;
      while (is >> corner) {
        const std::size_t s1 = corner.find('/');
        if (s1 == std::string::npos) continue;
        const std::size_t s2 = corner.find('/', s1 + 1);
        if (s2 == std::string::npos || s2 + 1 >= corner.size()) continue;
        long long v = 0, n = 0;
        try {
          v = std::stoll(corner.substr(0, s1));
          n = std::stoll(corner.substr(s2 + 1));
        } catch (...) {
          continue;
        }
        // 1-based, or negative: relative to the elements read so far
        const long long vi = v > 0 ? v - 1 : static_cast<long long>(nv) + v;
        const long long ni = n > 0 ? n - 1 : static_cast<long long>(vn.size()) + n;
        if (vi < 0 || ni < 0 || ni >= static_cast<long long>(vn.size())) continue;
        if (static_cast<std::size_t>(vi) >= sum.size()) {
          sum.resize(static_cast<std::size_t>(vi) + 1, {{0, 0, 0}});
          has.resize(sum.size(), 0);
        }
        const std::array<double, 3> u = unit_or_none(vn[std::size_t(ni)]);
        if (!std::isfinite(u[0])) continue;
        for (int c = 0; c < 3; ++c)
          sum[std::size_t(vi)][c] += u[c];
        has[std::size_t(vi)] = 1;
      }
    }
  }
  std::vector<std::array<double, 3>> out(nv, no_normal());
  for (std::size_t i = 0; i < sum.size() && i < nv; ++i)
    if (has[i]) out[i] = unit_or_none(sum[i]);
  return out;
}

inline std::vector<std::array<double, 3>> read_OFF_normals(std::istream& in) {
  // the next non-empty, non-comment line
  auto next_line = [&](std::string& line) {
    while (std::getline(in, line)) {
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  std::string line;
  if (!next_line(line)) return {};
  std::istringstream head(line);
  std::string magic;
  head >> magic;
  const std::size_t off = magic.rfind("OFF");
  if (off == std::string::npos || off + 3 != magic.size() ||
      magic.substr(0, off).find('N') == std::string::npos ||
      magic.substr(0, off).find('4') != std::string::npos ||
      magic.substr(0, off).find('n') != std::string::npos)
    return {}; // no normals (or a dimension this reader does not handle)
  long long nv = -1, nf = -1;
  if (!(head >> nv)) {
    if (!next_line(line)) return {};
    std::istringstream counts(line);
    counts >> nv >> nf;
  }
  if (nv <= 0 || nv > 100000000) return {};
  std::vector<std::array<double, 3>> out(std::size_t(nv), no_normal());
  for (long long i = 0; i < nv; ++i) {
    if (!next_line(line)) return {};
    std::istringstream is(line);
    is.imbue(std::locale::classic());
    double x = 0, y = 0, z = 0;
    std::array<double, 3> n = no_normal();
    if (is >> x >> y >> z >> n[0] >> n[1] >> n[2]) out[std::size_t(i)] = unit_or_none(n);
  }
  return out;
}

inline std::vector<std::array<double, 3>> read_PLY_normals(const std::string& path) {
  typedef CGAL::Epick::Point_3 P;
  CGAL::Surface_mesh<P> sm;
  try {
    // (the istream overload is Surface_mesh's own reader, which keeps nx ny
    // nz in "v:normal"; the file-name overload is the generic one, which drops them)
    std::ifstream in(path, std::ios::binary);
    std::string comments;
    if (!in || !CGAL::IO::read_PLY(in, sm, comments)) return {};
  } catch (...) {
    return {};
  }
  auto normals =
      sm.template property_map<typename CGAL::Surface_mesh<P>::Vertex_index, CGAL::Epick::Vector_3>(
          "v:normal");
  if (!normals.second) return {};
  std::vector<std::array<double, 3>> out(sm.number_of_vertices(), no_normal());
  for (auto v : sm.vertices()) {
    const auto& n = normals.first[v];
    out[v.idx()] = unit_or_none({{n.x(), n.y(), n.z()}});
  }
  return out;
}

} // namespace internal

/// The unit normals the mesh file `path` gives its vertices, by file vertex
/// index (what `read_disk_mesh()`'s `file_vertex` refers to), NaN for a
/// vertex without one; empty when the file has no normals or its format
/// carries none (STL). Never throws; an unreadable file gives an empty vector.
inline std::vector<std::array<double, 3>> read_vertex_normals(const std::string& path) {
  std::string ext;
  const std::size_t dot = path.rfind('.');
  if (dot != std::string::npos) ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  try {
    std::vector<std::array<double, 3>> out;
    if (ext == "ply") {
      out = internal::read_PLY_normals(path);
    } else if (ext == "obj" || ext == "off") {
      std::ifstream in(path);
      if (!in) return {};
      out = ext == "obj" ? internal::read_OBJ_normals(in) : internal::read_OFF_normals(in);
    }
    const bool any = std::any_of(
        out.begin(), out.end(), [](const std::array<double, 3>& n) { return std::isfinite(n[0]); });
    return any ? out : std::vector<std::array<double, 3>>();
  } catch (...) {
    return {};
  }
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_VERTEX_NORMALS_H
