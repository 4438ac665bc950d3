// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading back what write_intrinsic_obj.h writes: the OBJ (positions, one UV
// per vertex, triangles) and the edge-length side file (format documented in
// write_intrinsic_obj.h). Numbers are parsed locale-independently and
// exactly (std::from_chars), so a written file reads back bit-exactly.
// Malformed input is reported as `false` plus a message "path:line: what".
// The OBJ reader accepts the usual corner forms (a, a/t, a/t/n, a//n,
// negative indices) but requires triangles and t == a when a UV index is
// given (one UV per vertex); it also reads the textured OBJ of
// write_textured_obj.h.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_INTRINSIC_OBJ_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_INTRINSIC_OBJ_H

#include <CGAL/Intrinsic_parameterization/IO/write_intrinsic_obj.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {
namespace internal {

inline bool read_whole_file(const std::string& path, std::string& content, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open '" + path + "' for reading";
    return false;
  }
  content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    error = "error while reading '" + path + "'";
    return false;
  }
  return true;
}

// Splits `line` at blanks (space, tab, CR) into at most `max_tokens` tokens;
// returns the number of tokens found (possibly more than max_tokens).
inline std::size_t split_blanks(std::string_view line, std::string_view* tokens,
                                std::size_t max_tokens) {
  std::size_t count = 0, k = 0;
  const std::size_t n = line.size();
  while (k < n) {
    while (k < n && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r'))
      ++k;
    if (k == n) break;
    const std::size_t start = k;
    while (k < n && line[k] != ' ' && line[k] != '\t' && line[k] != '\r')
      ++k;
    if (count < max_tokens) tokens[count] = line.substr(start, k - start);
    ++count;
  }
  return count;
}

inline bool parse_double(std::string_view s, double& x) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, x);
  return r.ec == std::errc() && r.ptr == end;
}

inline bool parse_size(std::string_view s, std::size_t& x) {
  if (s.empty() || s[0] < '0' || s[0] > '9') return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, x);
  return r.ec == std::errc() && r.ptr == end;
}

inline bool parse_long(std::string_view s, long long& x) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, x);
  return r.ec == std::errc() && r.ptr == end;
}

// Calls f(line_number, line) for every line of `content` (1-based numbers).
template <class F>
bool for_each_line(const std::string& content, F f) {
  std::size_t start = 0, number = 0;
  while (start < content.size()) {
    std::size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    ++number;
    if (!f(number, std::string_view(content.data() + start, end - start))) return false;
    start = end + 1;
  }
  return true;
}

// read_obj_with_uvs() that also returns the line number of every face
inline bool read_obj(const std::string& obj_path, std::vector<std::array<double, 3>>& points,
                     std::vector<std::array<double, 2>>& uvs,
                     std::vector<std::array<std::size_t, 3>>& faces,
                     std::vector<std::size_t>& face_lines, std::string& error) {
  points.clear();
  uvs.clear();
  faces.clear();
  face_lines.clear();
  error.clear();
  std::string content;
  if (!internal::read_whole_file(obj_path, content, error)) return false;
  bool corners_with_uv = false, corners_without_uv = false;
  std::size_t first_uv_corner_line = 0, first_plain_corner_line = 0;
  auto fail_at = [&](std::size_t line, const std::string& message) {
    error = obj_path + ":" + std::to_string(line) + ": " + message;
    return false;
  };
  // resolve a 1-based or negative OBJ index against `count` elements read so far
  auto resolve = [](long long index, std::size_t count, std::size_t& out) {
    if (index > 0) {
      out = std::size_t(index - 1);
      return true;
    }
    if (index < 0 && std::size_t(-index) <= count) {
      out = count - std::size_t(-index);
      return true;
    }
    return false;
  };
  const bool ok = internal::for_each_line(content, [&](std::size_t number, std::string_view line) {
    std::string_view tok[8];
    const std::size_t n = internal::split_blanks(line, tok, 8);
    if (n == 0 || tok[0][0] == '#') return true;
    if (tok[0] == "v") {
      std::array<double, 3> p;
      if (n < 4) return fail_at(number, "'v' needs 3 coordinates");
      for (int c = 0; c < 3; ++c)
        if (!internal::parse_double(tok[c + 1], p[c]))
          return fail_at(number, "'" + std::string(tok[c + 1]) + "' is not a number");
        else if (!std::isfinite(p[c]))
          return fail_at(number,
                         "non-finite coordinate in vertex " + std::to_string(points.size()));
      points.push_back(p);
    } else if (tok[0] == "vt") {
      std::array<double, 2> w;
      if (n < 3) return fail_at(number, "'vt' needs 2 coordinates");
      for (int c = 0; c < 2; ++c)
        if (!internal::parse_double(tok[c + 1], w[c]))
          return fail_at(number, "'" + std::string(tok[c + 1]) + "' is not a number");
        else if (!std::isfinite(w[c]))
          return fail_at(number, "non-finite texture coordinate " + std::to_string(uvs.size()));
      uvs.push_back(w);
    } else if (tok[0] == "f") {
      if (n != 4)
        return fail_at(number, "face with " + std::to_string(n - 1) +
                                   " corners: only triangles are supported");
      std::array<std::size_t, 3> t;
      for (int c = 0; c < 3; ++c) {
        const std::string_view corner = tok[c + 1];
        const std::size_t s1 = corner.find('/');
        long long vi = 0, ti = 0;
        if (!internal::parse_long(corner.substr(0, s1), vi) || !resolve(vi, points.size(), t[c]))
          return fail_at(number, "bad vertex index in corner '" + std::string(corner) + "'");
        bool has_uv = false;
        if (s1 != std::string_view::npos) {
          const std::size_t s2 = corner.find('/', s1 + 1);
          const std::string_view tt = corner.substr(
              s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
          if (!tt.empty()) {
            std::size_t t_index;
            if (!internal::parse_long(tt, ti) || !resolve(ti, uvs.size(), t_index))
              return fail_at(number, "bad texture index in corner '" + std::string(corner) + "'");
            if (t_index != t[c])
              return fail_at(number, "corner '" + std::string(corner) +
                                         "' has a texture index different from its vertex "
                                         "index (only one UV per vertex is supported)");
            has_uv = true;
          }
        }
        if (has_uv) {
          if (!corners_with_uv) first_uv_corner_line = number;
          corners_with_uv = true;
        } else {
          if (!corners_without_uv) first_plain_corner_line = number;
          corners_without_uv = true;
        }
      }
      faces.push_back(t);
      face_lines.push_back(number);
    }
    return true;
  });
  if (!ok) return false;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c)
      if (faces[f][c] >= points.size())
        return fail_at(face_lines[f], "vertex index " + std::to_string(faces[f][c] + 1) +
                                          " out of range (" + std::to_string(points.size()) +
                                          " vertices)");
  if (corners_with_uv && corners_without_uv)
    return fail_at((std::max)(first_uv_corner_line, first_plain_corner_line),
                   "some face corners have a texture index and others not");
  if (!uvs.empty() && uvs.size() != points.size()) {
    error = obj_path + ": " + std::to_string(uvs.size()) + " 'vt' lines for " +
            std::to_string(points.size()) + " 'v' lines (one UV per vertex is required)";
    return false;
  }
  return true;
}

} // namespace internal

/// Reads an OBJ with positions, optional per-vertex UVs and triangles.
/// `uvs` is filled with the `vt` lines when their number equals the number of
/// `v` lines (and left empty when there are none); faces are 0-based. Lines
/// other than `v`, `vt`, `f` (comments, `vn`, `mtllib`, `usemtl`, `o`, `g`,
/// `s`, ...) are ignored.
/// \return `false` with "path:line: message" on malformed numbers, non-finite
///         coordinates, non-triangular faces, indices out of range, a face
///         corner whose UV index differs from its vertex index, or a number of
///         `vt` lines that is neither 0 nor the number of `v` lines.
inline bool read_obj_with_uvs(const std::string& obj_path,
                              std::vector<std::array<double, 3>>& points,
                              std::vector<std::array<double, 2>>& uvs,
                              std::vector<std::array<std::size_t, 3>>& faces, std::string& error) {
  std::vector<std::size_t> face_lines;
  return internal::read_obj(obj_path, points, uvs, faces, face_lines, error);
}

namespace internal {

// read_edge_lengths() that also returns the line number of every edge
inline bool
read_edge_lengths(const std::string& lengths_path, std::size_t number_of_vertices,
                  std::vector<std::tuple<std::size_t, std::size_t, double>>& edge_lengths,
                  std::vector<std::size_t>& line_numbers, std::string& error) {
  edge_lengths.clear();
  line_numbers.clear();
  error.clear();
  std::string content;
  if (!internal::read_whole_file(lengths_path, content, error)) return false;
  auto fail_at = [&](std::size_t line, const std::string& message) {
    error = lengths_path + ":" + std::to_string(line) + ": " + message;
    return false;
  };
  const bool ok = internal::for_each_line(content, [&](std::size_t number, std::string_view line) {
    std::string_view tok[4];
    const std::size_t n = internal::split_blanks(line, tok, 4);
    if (n == 0 || tok[0][0] == '#') return true;
    if (n != 3)
      return fail_at(number, "expected 'i j length', found " + std::to_string(n) + " fields");
    std::size_t i, j;
    double l;
    if (!internal::parse_size(tok[0], i) || !internal::parse_size(tok[1], j))
      return fail_at(number, "vertex indices must be non-negative integers, found '" +
                                 std::string(tok[0]) + "' '" + std::string(tok[1]) + "'");
    if (i >= number_of_vertices || j >= number_of_vertices)
      return fail_at(number, "vertex index out of range (" + std::to_string(number_of_vertices) +
                                 " vertices)");
    if (i == j) return fail_at(number, "edge joins vertex " + std::to_string(i) + " to itself");
    if (!internal::parse_double(tok[2], l))
      return fail_at(number, "length '" + std::string(tok[2]) + "' is not a number");
    if (!std::isfinite(l) || !(l > 0))
      return fail_at(number, "length '" + std::string(tok[2]) + "' is not finite and positive");
    edge_lengths.emplace_back(i, j, l);
    line_numbers.push_back(number);
    return true;
  });
  if (!ok) return false;
  // duplicates (faces are checked by the caller)
  const internal::Intrinsic_edge_issue issue =
      internal::check_intrinsic_edges(std::vector<std::array<std::size_t, 3>>(), edge_lengths);
  if (issue.kind == internal::Intrinsic_edge_issue::Duplicate_edge)
    return fail_at(line_numbers[issue.item],
                   "edge " + std::to_string(issue.i) + " " + std::to_string(issue.j) +
                       " already listed on line " + std::to_string(line_numbers[issue.other]));
  return true;
}

} // namespace internal

/// Reads an edge-length file (format in write_intrinsic_obj.h) for a
/// triangulation with `number_of_vertices` vertices; edges in file order.
/// \return `false` with "path:line: message" on a line that is not
///         `i j length`, an index out of range, i == j, a length that is not
///         finite and positive, or an edge listed twice (both lines named).
inline bool
read_edge_lengths(const std::string& lengths_path, std::size_t number_of_vertices,
                  std::vector<std::tuple<std::size_t, std::size_t, double>>& edge_lengths,
                  std::string& error) {
  std::vector<std::size_t> line_numbers;
  return internal::read_edge_lengths(lengths_path, number_of_vertices, edge_lengths, line_numbers,
                                     error);
}

/// Reads an intrinsic triangulation written by `write_intrinsic_obj()`:
/// positions, UVs (empty if the OBJ has none), intrinsic faces and edge
/// lengths, in the order of the files, so that writing then reading returns
/// the same containers bit-exactly.
/// \return `false` with a message "path:line: what" on malformed input, see
///         `read_obj_with_uvs()` and `read_edge_lengths()`; also if a face
///         repeats a vertex, a face edge has no length, or a listed edge is
///         not an edge of any face.
inline bool read_intrinsic_obj(
    const std::string& obj_path, const std::string& lengths_path,
    std::vector<std::array<double, 3>>& points, std::vector<std::array<double, 2>>& uvs,
    std::vector<std::array<std::size_t, 3>>& faces,
    std::vector<std::tuple<std::size_t, std::size_t, double>>& edge_lengths, std::string& error) {
  edge_lengths.clear();
  std::vector<std::size_t> face_lines, lines;
  if (!internal::read_obj(obj_path, points, uvs, faces, face_lines, error)) return false;
  if (!internal::read_edge_lengths(lengths_path, points.size(), edge_lengths, lines, error))
    return false;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& t = faces[f];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      error = obj_path + ":" + std::to_string(face_lines[f]) + ": face " + std::to_string(f) +
              " repeats a vertex";
      return false;
    }
  }
  const internal::Intrinsic_edge_issue issue = internal::check_intrinsic_edges(faces, edge_lengths);
  if (issue.kind == internal::Intrinsic_edge_issue::Face_edge_without_length) {
    error = lengths_path + ": no length for edge " + std::to_string(issue.i) + " " +
            std::to_string(issue.j) + " of face " + std::to_string(issue.item) + " (" + obj_path +
            ":" + std::to_string(face_lines[issue.item]) + ")";
    return false;
  }
  if (issue.kind == internal::Intrinsic_edge_issue::Edge_not_in_faces) {
    error = lengths_path + ":" + std::to_string(lines[issue.item]) + ": edge " +
            std::to_string(issue.i) + " " + std::to_string(issue.j) +
            " is not an edge of any face of " + obj_path;
    return false;
  }
  return true;
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_INTRINSIC_OBJ_H
