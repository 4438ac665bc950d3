// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Saving an intrinsic triangulation so that it can be reloaded
// (read_intrinsic_obj.h): an OBJ with the original vertex positions, the UVs
// as `vt` and the *intrinsic* faces, plus a side file with the intrinsic edge
// lengths, which the OBJ cannot carry. The straight 3D triangles of that OBJ
// are not the intrinsic triangles (those lie curved on the input surface), so
// it is a storage format, not a rendering one: render the common subdivision.
//
// Edge-length file format (text, UTF-8/ASCII, '\n' or "\r\n" line ends):
//   - lines starting with '#' are comments, blank lines are ignored;
//   - every other line is one edge: `i j length`, where i and j are the
//     0-based indices of its end vertices (the order of the OBJ's `v` lines),
//     i != j, and length is its intrinsic length (finite, > 0), written
//     in the shortest form that reads back bit-exactly.
//   - Every edge of every face is listed exactly once (as unordered pair) and
//     no other edge: the triangulation is simple, an edge is identified by its
//     two end vertices.
// The writer puts the edges in the order given, and the reader returns them
// in file order.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_INTRINSIC_OBJ_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_INTRINSIC_OBJ_H

#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>
#include <CGAL/Intrinsic_parameterization/internal/group_by_key.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {
namespace internal {

// A violation found by check_intrinsic_edges(); `item` is a face index for
// Face_edge_without_length, an index into the edge list otherwise, and
// `other` the earlier edge-list index for Duplicate_edge.
struct Intrinsic_edge_issue {
  enum Kind { None, Face_edge_without_length, Edge_not_in_faces, Duplicate_edge };
  Kind kind = None;
  std::size_t item = 0, other = 0, i = 0, j = 0;
};

// Checks that the edge list holds every edge of `faces` exactly once and no
// other edge. Indices and lengths are assumed to be valid already.
inline Intrinsic_edge_issue
check_intrinsic_edges(const std::vector<std::array<std::size_t, 3>>& faces,
                      const std::vector<std::tuple<std::size_t, std::size_t, double>>& edges) {
  // The listed edges grouped by lower endpoint (a counting sort; `first[a]`
  // starts the group of a), each group sorted by (upper endpoint, position
  // in the list): the order of sorting all (edge, position) pairs, made
  // faster than one sort of everything, and looked up in the small group.
  typedef std::pair<std::size_t, std::size_t> Entry; // (upper endpoint, position)
  std::size_t nv = 0;
  for (const auto& e : edges)
    nv = (std::max)(nv, (std::max)(std::get<0>(e), std::get<1>(e)) + 1);
  std::vector<Entry> listed;
  const std::vector<std::size_t> first = CGAL::Intrinsic_parameterization::internal::group_by_key(
      nv,
      [&](auto&& emit) {
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const std::size_t a = std::get<0>(edges[e]), b = std::get<1>(edges[e]);
          emit((std::min)(a, b), Entry((std::max)(a, b), e));
        }
      },
      listed);
  Intrinsic_edge_issue issue;
  for (std::size_t a = 0; a < nv; ++a) {
    const auto begin = listed.begin() + std::ptrdiff_t(first[a]);
    const auto end = listed.begin() + std::ptrdiff_t(first[a + 1]);
    std::sort(begin, end);
    for (auto it = begin; it != end && it + 1 != end; ++it)
      if (it->first == (it + 1)->first) {
        issue.kind = Intrinsic_edge_issue::Duplicate_edge;
        issue.item = (it + 1)->second;
        issue.other = it->second;
        issue.i = a;
        issue.j = it->first;
        return issue;
      }
  }
  std::vector<char> used(edges.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::size_t i = faces[f][c], j = faces[f][(c + 1) % 3];
      const std::size_t a = (std::min)(i, j), b = (std::max)(i, j);
      std::size_t position = edges.size();
      if (a < nv) {
        const auto end = listed.begin() + std::ptrdiff_t(first[a + 1]);
        const auto it =
            std::lower_bound(listed.begin() + std::ptrdiff_t(first[a]), end, Entry(b, 0));
        if (it != end && it->first == b) position = it->second;
      }
      if (position == edges.size()) {
        issue.kind = Intrinsic_edge_issue::Face_edge_without_length;
        issue.item = f;
        issue.i = i;
        issue.j = j;
        return issue;
      }
      used[position] = 1;
    }
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!used[e]) {
      issue.kind = Intrinsic_edge_issue::Edge_not_in_faces;
      issue.item = e;
      issue.i = std::get<0>(edges[e]);
      issue.j = std::get<1>(edges[e]);
      return issue;
    }
  return issue;
}

inline std::string file_name_part(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

} // namespace internal

/// Writes an intrinsic triangulation for reloading with `read_intrinsic_obj()`.
///
/// \param obj_path     OBJ to create: a comment header, `v` = `points`,
///                     `vt` = `uvs` (one per vertex, same order), `f` = `faces`
///                     (`f a/a b/b c/c`, or `f a b c` if `uvs` is empty)
/// \param lengths_path edge-length side file, format at the top of this header
/// \param points       original 3D vertex positions
/// \param uvs          per-vertex UVs: empty, or as many as `points`
/// \param faces        intrinsic faces, 0-based indices into `points`
/// \param edge_lengths `(i, j, length)` for every edge of `faces`, once each
/// \param error        receives a message on failure
/// \return `false` with a message (naming the vertex, face or edge) if a
///         coordinate or length is not finite, a length is not positive, an
///         index is out of range, a face repeats a vertex, the edge list does
///         not match the faces' edges, or a file cannot be written.
inline bool
write_intrinsic_obj(const std::string& obj_path, const std::string& lengths_path,
                    const std::vector<std::array<double, 3>>& points,
                    const std::vector<std::array<double, 2>>& uvs,
                    const std::vector<std::array<std::size_t, 3>>& faces,
                    const std::vector<std::tuple<std::size_t, std::size_t, double>>& edge_lengths,
                    std::string& error) {
  error.clear();
  std::ostringstream msg;
  msg.imbue(std::locale::classic());
  msg << std::setprecision(17);
  auto fail = [&]() {
    error = "write_intrinsic_obj: " + msg.str();
    return false;
  };
  const std::size_t n = points.size();
  for (std::size_t v = 0; v < n; ++v)
    if (!std::isfinite(points[v][0]) || !std::isfinite(points[v][1]) ||
        !std::isfinite(points[v][2])) {
      msg << "vertex " << v << " has a non-finite position (" << points[v][0] << ", "
          << points[v][1] << ", " << points[v][2] << ")";
      return fail();
    }
  if (!uvs.empty() && uvs.size() != n) {
    msg << uvs.size() << " UVs for " << n << " vertices";
    return fail();
  }
  for (std::size_t v = 0; v < uvs.size(); ++v)
    if (!std::isfinite(uvs[v][0]) || !std::isfinite(uvs[v][1])) {
      msg << "vertex " << v << " has a non-finite UV (" << uvs[v][0] << ", " << uvs[v][1] << ")";
      return fail();
    }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    if (t[0] >= n || t[1] >= n || t[2] >= n) {
      msg << "face " << f << " (" << t[0] << ", " << t[1] << ", " << t[2]
          << ") has a vertex index out of range (" << n << " vertices)";
      return fail();
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      msg << "face " << f << " (" << t[0] << ", " << t[1] << ", " << t[2] << ") repeats a vertex";
      return fail();
    }
  }
  for (std::size_t e = 0; e < edge_lengths.size(); ++e) {
    const std::size_t i = std::get<0>(edge_lengths[e]), j = std::get<1>(edge_lengths[e]);
    const double l = std::get<2>(edge_lengths[e]);
    if (i >= n || j >= n || i == j) {
      msg << "edge " << e << " (" << i << ", " << j << ") has invalid vertex indices (" << n
          << " vertices)";
      return fail();
    }
    if (!std::isfinite(l) || !(l > 0)) {
      msg << "edge " << e << " (" << i << ", " << j << ") has length " << l
          << " (must be finite and positive)";
      return fail();
    }
  }
  const internal::Intrinsic_edge_issue issue = internal::check_intrinsic_edges(faces, edge_lengths);
  switch (issue.kind) {
  case internal::Intrinsic_edge_issue::None:
    break;
  case internal::Intrinsic_edge_issue::Face_edge_without_length:
    msg << "edge (" << issue.i << ", " << issue.j << ") of face " << issue.item
        << " has no length in the edge list";
    return fail();
  case internal::Intrinsic_edge_issue::Edge_not_in_faces:
    msg << "edge " << issue.item << " (" << issue.i << ", " << issue.j
        << ") is not an edge of any face";
    return fail();
  case internal::Intrinsic_edge_issue::Duplicate_edge:
    msg << "edges " << issue.other << " and " << issue.item << " both join vertices " << issue.i
        << " and " << issue.j;
    return fail();
  }

  const std::string lengths_name = internal::file_name_part(lengths_path);
  std::string message;
  internal::Text_buffer obj(obj_path);
  if (!obj.is_open()) {
    error = "write_intrinsic_obj: " + obj.open_error();
    return false;
  }
  obj << "# intrinsic triangulation: faces are intrinsic, their 3D edge lengths are in "
      << lengths_name << "\n"
      << "# (the straight 3D triangles below are not the intrinsic ones; written by "
         "Intrinsic_parameterization, read back with read_intrinsic_obj)\n"
      << "# vertices " << n << " faces " << faces.size() << " edges " << edge_lengths.size()
      << "\n";
  for (const auto& p : points)
    obj << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const auto& w : uvs)
    obj << "vt " << w[0] << ' ' << w[1] << '\n';
  for (const auto& t : faces) {
    if (uvs.empty())
      obj << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    else
      obj << "f " << t[0] + 1 << '/' << t[0] + 1 << ' ' << t[1] + 1 << '/' << t[1] + 1 << ' '
          << t[2] + 1 << '/' << t[2] + 1 << '\n';
  }

  if (!obj.finish(message)) {
    error = "write_intrinsic_obj: " + message;
    return false;
  }

  internal::Text_buffer len(lengths_path);
  len << "# intrinsic edge lengths of the triangulation in " << internal::file_name_part(obj_path)
      << "\n"
      << "# format: one edge per line 'i j length'; i, j = 0-based vertex indices (order of the "
         "OBJ's v lines);\n"
      << "# length = intrinsic (3D, on the surface) length, written so that it reads back "
         "exactly; '#' starts a comment line\n"
      << "# vertices " << n << " edges " << edge_lengths.size() << "\n";
  for (const auto& e : edge_lengths)
    len << std::get<0>(e) << ' ' << std::get<1>(e) << ' ' << std::get<2>(e) << '\n';

  if (!len.finish(message)) {
    error = "write_intrinsic_obj: " + message;
    return false;
  }
  return true;
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_INTRINSIC_OBJ_H
