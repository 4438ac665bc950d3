// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading an input mesh from a file (OFF, OBJ, PLY, STL) into a
// CGAL::Surface_mesh, with checks that name the offending element: the file is
// first read as a polygon soup, the soup is checked (indices, coordinates,
// edge and vertex manifoldness, orientation), isolated vertices are dropped
// and polygons triangulated (each with a notice, or refused in strict mode),
// and the resulting mesh goes through validate_disk_triangle_mesh(). Vertex
// order is preserved and coincident vertices are never merged: cut seams are
// stored as duplicated positions and merging them would destroy the disk.
// disk_mesh_from_soup() applies the same checks and repairs to a soup given
// as arrays, with the same messages.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_MESH_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_MESH_H

#include <CGAL/Intrinsic_parameterization/IO/read_plain_soup.h>
#include <CGAL/Intrinsic_parameterization/internal/group_by_key.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/intersections.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

// Points are read with plain double arithmetic: a NaN read from a file must
// reach our finiteness check, not an exact predicate (the STL reader compares
// points while reading).
typedef CGAL::Simple_cartesian<double>::Point_3 Soup_point;
typedef std::vector<std::size_t> Soup_polygon;

inline std::string lower_extension(const std::string& path) {
  const std::string::size_type dot = path.rfind('.');
  const std::string::size_type slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  std::string ext = path.substr(dot + 1);
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

inline std::string polygon_to_string(std::size_t f, const Soup_polygon& polygon) {
  std::ostringstream os;
  os << "face " << f << " (vertices";
  for (std::size_t i : polygon)
    os << " " << i;
  os << ")";
  return os.str();
}

// First face that refers to a vertex index >= nv. Hand-written because
// neither CGAL's soup readers (OFF rejects the file without saying where; OBJ
// accepts index V+1 and 0) nor PMP name the face.
inline Validation_result check_face_indices(const std::vector<Soup_polygon>& polygons,
                                            std::size_t nv) {
  for (std::size_t f = 0; f < polygons.size(); ++f)
    for (std::size_t i : polygons[f])
      if (i >= nv) {
        std::ostringstream os;
        os << polygon_to_string(f, polygons[f]) << " refers to vertex " << i
           << ", but there are only " << nv << " vertices (0-based indices 0 to " << nv - 1 << ")";
        return make_failure(Validation_code::INVALID_FACE_INDEX, os.str());
      }
  return Validation_result();
}

inline Validation_result unreadable_OFF_face(const std::string& path, std::size_t f,
                                             std::size_t nf) {
  std::ostringstream os;
  os << "'" << path << "': face " << f << " (of " << nf
     << ") cannot be read (fewer vertex indices than announced, a negative index, or the "
        "file ends early)";
  return make_failure(Validation_code::FILE_UNREADABLE, os.str());
}

// CGAL's OFF reader rejected the file: re-scan it with CGAL's own
// File_scanner_OFF, vertex by vertex and face by face, to say where. The
// vertex count is lifted after the vertices are read so that out-of-range
// face indices come through and can be named.
inline Validation_result diagnose_OFF(const std::string& path) {
  std::ifstream in(path);
  CGAL::File_scanner_OFF scanner(in, false);
  if (in.fail())
    return make_failure(Validation_code::FILE_UNREADABLE,
                        "'" + path + "': the OFF header cannot be parsed");
  const std::size_t nv = scanner.size_of_vertices();
  const std::size_t nf = scanner.size_of_facets();
  for (std::size_t i = 0; i < nv; ++i) {
    double x, y, z, w;
    scanner.scan_vertex(x, y, z, w);
    if (scanner.has_normals()) {
      double nx, ny, nz;
      scanner.scan_normal(nx, ny, nz);
    }
    if (scanner.has_vcolors()) {
      unsigned char r, g, b;
      scanner.scan_color(r, g, b);
    }
    if (scanner.has_textures()) {
      double u, v;
      scanner.scan_texture(u, v);
    }
    if (!in.good()) {
      std::ostringstream os;
      os << "'" << path << "': vertex " << i << " (of " << nv
         << ") cannot be read (a missing or non-numeric coordinate, a value beyond the range of "
            "double, or the file ends early)";
      return make_failure(Validation_code::FILE_UNREADABLE, os.str());
    }
  }
  scanner.set_vertices((std::numeric_limits<std::size_t>::max)());
  std::vector<Soup_polygon> polygons; // not sized from the header: it may lie
  for (std::size_t f = 0; f < nf; ++f) {
    polygons.emplace_back();
    std::size_t n = std::size_t(-1);
    scanner.scan_facet(n, f);
    bool bad = (!in.eof() && !in.good()) || n == std::size_t(-1);
    for (std::size_t j = 0; !bad && j < n; ++j) {
      std::size_t id = 0;
      scanner.scan_facet_vertex_index(id, j + 1, f);
      bad = !in;
      polygons.back().push_back(id);
    }
    if (bad) return unreadable_OFF_face(path, f, nf);
    if (scanner.has_fcolors()) {
      unsigned char r, g, b;
      scanner.scan_color(r, g, b);
    }
  }
  Validation_result r = check_face_indices(polygons, nv);
  if (!r.ok()) return r;
  return make_failure(Validation_code::FILE_UNREADABLE,
                      "'" + path + "': CGAL::IO::read_OFF() cannot parse the file");
}

// CGAL 5.5's File_scanner_OFF, behind CGAL::IO::read_OFF() and
// diagnose_OFF(), reads the numbers of a text line by position without
// bounds checks in three places: vertex colours (COFF: reads three, or one
// colour-map index, past the coordinates and normals, and keeps doing so
// for later lines once one line had a colour), texture coordinates (STOFF:
// past the colours; without colours the position is an uninitialized
// member) and face colours (past the indices, also sticky). It also
// converts face sizes and vertex indices from double to std::size_t, and
// colour components to unsigned char, which is undefined out of range (a
// colour-map index may also be negative). fuzz_read_mesh found the first
// (a heap-buffer-overflow on a COFF file) and the colour conversion. This pre-scan splits the lines
// exactly as the scanner does (comment skipping, one line per vertex or
// face, numbers up to the first non-number) and names the first vertex or
// face on which the scanner would read past its numbers or convert an
// out-of-range number (or give a homogeneous coordinate 0, which
// read_OFF() asserts against), so that such a file never reaches it. It scans
// further than read_OFF() goes (it ignores out-of-range indices, like
// diagnose_OFF()), so a refused file was unreadable for CGAL anyway or
// would have been read out of bounds. Binary OFF is read through the
// stream, with bounds. Since read_OFF() allocates what the header and each
// face announce before reading it, counts that the file cannot hold are
// refused too (a 200-byte file announcing a face of 3.7e13 vertices, found
// by fuzz_read_mesh, asked for 300 TB).
inline Validation_result check_OFF_for_CGAL_scanner(const std::string& path) try {
  const std::uintmax_t bytes = std::filesystem::file_size(path);
  auto too_many = [&](const std::string& what) {
    return make_failure(Validation_code::FILE_UNREADABLE,
                        "'" + path + "': the header announces " + what + ", more than the file's " +
                            std::to_string(bytes) + " bytes can hold");
  };
  // File_header_OFF (the scanner's header parser) doubles the edge count and
  // converts an estimate of the halfedges to int: undefined for counts near
  // INT_MAX (found by fuzz_read_mesh). The counts are read here first, as
  // the parser reads them, and any that is negative or larger than the file
  // is refused.
  {
    std::ifstream head(path, std::ios::binary);
    // the keyword as the parser reads it: its first character, then letters
    // and digits up to the first other character, which is consumed (reading
    // a whitespace-delimited token instead took "OFF\x8dBINARY" for one word
    // and the file for a text OFF: found by fuzz_read_mesh)
    std::string keyword;
    char first = 0;
    if (head >> CGAL::skip_comment_OFF >> first) {
      keyword += first;
      for (char c = 0; head.get(c) && std::isalnum(static_cast<unsigned char>(c));)
        keyword += c;
    }
    auto ends_with = [&](const char* tail) {
      const std::size_t n = std::strlen(tail);
      return keyword.size() >= n && keyword.compare(keyword.size() - n, n, tail) == 0;
    };
    const bool skel = ends_with("SKEL");
    const bool known = skel || ends_with("OFF"); // (else the parser fails)
    const std::size_t counts =
        skel ? 2 : 3 + (keyword.find('n') != std::string::npos ? 1 : 0); // nOFF: dimension
    head >> CGAL::skip_comment_OFF;
    std::string token;
    if (known && std::isdigit(head.peek())) {
      for (std::size_t k = 0; k < counts && head >> token; ++k) {
        long long x = 0; // the leading integer of the token, as `operator>>` reads it
        const auto r = std::from_chars(token.data(), token.data() + token.size(), x);
        if (r.ptr == token.data()) break; // not a number: the parser fails
        if (r.ec != std::errc() || x < 0 || std::uintmax_t(x) > bytes)
          return too_many(token.substr(0, std::size_t(r.ptr - token.data())));
      }
    } else if (known) {
      // BINARY as the parser reads it: the letters and digits up to the first
      // other character, which is consumed; unless it ends the line the rest
      // of the line is skipped (a first guard compared the whole
      // whitespace-delimited token, and missed "BINARY\xff...": found by
      // fuzz_read_mesh)
      std::string word;
      char c = 0;
      while (head.get(c) && std::isalnum(static_cast<unsigned char>(c)))
        word += c;
      // (not BINARY: the parser fails, or the checks below see the file)
      if (word == "BINARY" && c != '\n') std::getline(head, token);
      for (std::size_t k = 0; word == "BINARY" && k < counts; ++k) {
        unsigned char b[4] = {0, 0, 0, 0};
        if (!head.read(reinterpret_cast<char*>(b), 4)) break;
        const std::int32_t x = std::int32_t(std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 |
                                            std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]));
        if (x < 0 || std::uintmax_t(x) > bytes) return too_many(std::to_string(x));
      }
    }
  }
  std::ifstream in(path);
  CGAL::File_scanner_OFF scanner(in, false);
  if (in.fail()) return Validation_result();
  const std::size_t nv = scanner.size_of_vertices(), nf = scanner.size_of_facets();
  // read_OFF() sizes its arrays from the header: a vertex or face takes at
  // least 2 bytes (text) or 12 (binary)
  if (nv > bytes / 2 || nf > bytes / 2 || nv + nf > bytes / 2)
    return too_many(std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces");
  if (scanner.binary()) {
    // read_OFF() resizes each polygon to the degree the file gives before
    // reading its indices: a 45-byte file announcing 1.7e9 indices made it
    // allocate 13.7 GB (found by fuzz_read_mesh). The file is walked here with
    // the scanner's own calls, in read_OFF()'s order, and a degree larger
    // than the bytes left (4 per index) is refused.
    std::size_t left = bytes;
    for (std::size_t i = 0; i < nv && in.good(); ++i) {
      double x, y, z, w;
      scanner.scan_vertex(x, y, z, w);
      if (scanner.has_normals()) scanner.scan_normal(x, y, z);
      unsigned char r, g, b;
      if (scanner.has_vcolors()) scanner.scan_color(r, g, b);
      if (scanner.has_textures()) scanner.scan_texture(x, y);
    }
    const std::streamoff at = in.good() ? std::streamoff(in.tellg()) : std::streamoff(-1);
    if (at < 0) return Validation_result(); // read_OFF() stops in the vertices
    left -= std::min<std::size_t>(left, std::size_t(at));
    for (std::size_t i = 0; i < nf && in.good(); ++i) {
      std::size_t degree = 0;
      scanner.scan_facet(degree, i);
      if (!in.good()) break;
      if (degree > left / 4) {
        std::ostringstream os;
        os << "'" << path << "': face " << i << " (of " << nf << ") announces " << degree
           << " vertex indices, more than the " << left
           << " bytes left in the file can hold (CGAL::IO::read_OFF() cannot read it safely; "
              "the file is refused)";
        return make_failure(Validation_code::FILE_UNREADABLE, os.str());
      }
      std::size_t id = 0;
      for (std::size_t j = 0; j < degree && in.good(); ++j)
        scanner.scan_facet_vertex_index(id, j + 1, i);
      unsigned char r, g, b;
      if (in.good() && scanner.has_fcolors()) scanner.scan_color(r, g, b);
      const std::streamoff now = in.good() ? std::streamoff(in.tellg()) : std::streamoff(-1);
      if (now < 0) break;
      left = bytes - std::min<std::size_t>(bytes, std::size_t(now));
    }
    return Validation_result();
  }
  const std::ptrdiff_t H = scanner.is_homogeneous() ? 1 : 0;
  const bool colors = scanner.has_colors(), textures = scanner.has_textures();
  const std::ptrdiff_t first_color = 3 + H + (scanner.has_normals() ? 3 + H : 0);
  std::string line;
  std::vector<double> entries;
  auto read_line = [&]() {
    in >> CGAL::skip_comment_OFF;
    line.clear();
    std::getline(in, line);
    line = line.substr(0, line.find('#'));
    std::istringstream numbers(line);
    entries.clear();
    double d;
    while (numbers >> CGAL::IO::iformat(d))
      entries.push_back(d);
    return static_cast<std::ptrdiff_t>(entries.size());
  };
  auto refuse = [&](const char* what, std::size_t i, std::size_t count, std::ptrdiff_t n,
                    const char* why) {
    std::ostringstream os;
    os << "'" << path << "': " << what << " " << i << " (of " << count << ") has " << n
       << " numbers on its line, " << why
       << " (CGAL::IO::read_OFF() cannot read it safely; the file is refused)";
    return make_failure(Validation_code::FILE_UNREADABLE, os.str());
  };
  // whether scan_color() can convert the colour at entries[k] (one colour-map
  // index, or three components) to unsigned char / a map index without an
  // out-of-range conversion or a negative index
  auto colour_in_range = [&](std::size_t k, bool indexed) {
    if (indexed) return entries[k] > -1.0 && entries[k] < 2147483648.0;
    bool integers = true;
    for (std::size_t i = k; i < k + 3; ++i)
      integers = integers && std::floor(entries[i]) == entries[i];
    for (std::size_t i = k; i < k + 3; ++i) {
      const double v = integers ? entries[i] : entries[i] * 255;
      if (!(v > -1.0 && v < 256.0)) return false;
    }
    return true;
  };
  bool vertex_colors = false;
  // (no check of the stream: read_OFF() scans a vertex and its colour even
  // past the end of the file, on an empty line)
  for (std::size_t i = 0; i < nv; ++i) {
    const std::ptrdiff_t n = read_line();
    const std::ptrdiff_t c = n - first_color - (textures ? 2 + H : 0); // colour entries
    vertex_colors = vertex_colors || (colors && c != 0);
    if (vertex_colors && n < first_color + (c == 1 ? 1 : 3))
      return refuse("vertex", i, nv, n, "too few for a colour");
    if (vertex_colors && !colour_in_range(std::size_t(first_color), c == 1))
      return refuse("vertex", i, nv, n, "with a colour out of range");
    if (textures && (!colors || c < 0 || n < first_color + c + 2))
      return refuse("vertex", i, nv, n,
                    colors ? "too few for texture coordinates"
                           : "with texture coordinates but no colours (STOFF)");
    if (n < 3 + H) return Validation_result(); // the scanner stops here
    if (H && entries[3] == 0)                  // (read_OFF() asserts w != 0, then divides by it)
      return refuse("vertex", i, nv, n, "with a homogeneous coordinate 0");
  }
  bool face_colors = false;
  auto convertible = [](double x) { return x > -1.0 && x < 18446744073709551616.0; };
  for (std::size_t f = 0; f < nf; ++f) {
    const std::ptrdiff_t n = read_line();
    // the scanner stops here, except at the end of the file, where read_OFF()
    // goes on to scan a (sticky) face colour
    if (n == 0 && face_colors) return refuse("face", f, nf, n, "too few for a colour");
    if (n == 0) return Validation_result();
    if (!convertible(entries[0])) return refuse("face", f, nf, n, "a face size out of range");
    const std::size_t size = static_cast<std::size_t>(entries[0]);
    // a missing index: the scanner stops there, but read_OFF() first sizes
    // the polygon, which a huge announced size would not survive
    if (size >= std::size_t(n)) return unreadable_OFF_face(path, f, nf);
    for (std::size_t j = 1; j <= size; ++j)
      if (!convertible(entries[j])) return refuse("face", f, nf, n, "an index out of range");
    const std::ptrdiff_t c = n - std::ptrdiff_t(size) - 1;
    face_colors = face_colors || (colors && c > 0);
    if (face_colors && c < (c == 1 ? 1 : 3))
      return refuse("face", f, nf, n, "too few for a colour");
    if (face_colors && !colour_in_range(size + 1, c == 1))
      return refuse("face", f, nf, n, "with a colour out of range");
  }
  return Validation_result();
} catch (...) {
  return make_failure(Validation_code::FILE_UNREADABLE,
                      "'" + path + "': the OFF file cannot be scanned");
}

// CGAL 5.5's PLY_reader::init() adds each "property" line of the header to
// m_elements.back(), also when no "element" line came before it (undefined:
// back() of an empty vector; found by fuzz_read_mesh). The PLY format puts
// properties after their element, so such a header is refused here, naming
// the line, before CGAL reads it. Lines are split as init() splits them.
inline Validation_result check_PLY_header_for_CGAL_reader(const std::string& path) try {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream iss(line);
    std::string keyword;
    if (number <= 2 || !(iss >> keyword)) continue; // signature, format: checked by CGAL
    if (keyword == "element" || keyword == "end_header") break;
    if (keyword == "property")
      return make_failure(Validation_code::FILE_UNREADABLE, "'" + path + "': PLY header line " +
                                                                std::to_string(number) +
                                                                ": a property before any element");
  }
  return Validation_result();
} catch (...) {
  return make_failure(Validation_code::FILE_UNREADABLE,
                      "'" + path + "': the PLY header cannot be scanned");
}

// Files on which CGAL's own readers would read out of bounds, refused
// before they reach them (see the two checks above).
inline Validation_result check_for_CGAL_reader(const std::string& path, const std::string& ext) {
  if (ext == "off") return check_OFF_for_CGAL_scanner(path);
  if (ext == "ply") return check_PLY_header_for_CGAL_reader(path);
  return Validation_result();
}

// One use of an undirected edge {a, b} (a < b) by the corner `corner` of
// polygon `face`, traversed from a to b iff `forward`.
struct Soup_edge_use {
  std::size_t a, b, face, corner;
  bool forward;
};

// Checks of a polygon soup whose indices are in range: polygons with fewer
// than 3 or repeated vertices, non-finite points, non-manifold edges,
// inconsistent orientation, non-manifold vertices. Hand-written because
// PMP::is_polygon_soup_a_polygon_mesh() answers yes/no without naming the
// element. When several elements fail, the one met first in face order is
// named.
template <class Point>
Validation_result check_polygon_soup(const std::vector<Point>& points,
                                     const std::vector<Soup_polygon>& polygons) {
  const std::size_t nv = points.size();
  const std::size_t nf = polygons.size();

  Soup_polygon sorted;
  for (std::size_t f = 0; f < nf; ++f) {
    const Soup_polygon& p = polygons[f];
    if (p.size() < 3) {
      std::ostringstream os;
      os << polygon_to_string(f, p) << " has " << p.size() << " vertices; a face needs at least 3";
      return make_failure(Validation_code::DEGENERATE_FACE, os.str());
    }
    sorted.assign(p.begin(), p.end());
    std::sort(sorted.begin(), sorted.end());
    auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    if (dup != sorted.end()) {
      std::ostringstream os;
      os << polygon_to_string(f, p) << " uses vertex " << *dup << " more than once";
      return make_failure(Validation_code::DEGENERATE_FACE, os.str());
    }
  }

  for (std::size_t i = 0; i < nv; ++i)
    if (!is_finite_point(points[i])) {
      std::ostringstream os;
      os << "vertex " << i << " has a non-finite coordinate " << point_to_string(points[i]);
      return make_failure(Validation_code::NON_FINITE_COORDINATE, os.str());
    }

  // All edge uses, grouped by undirected edge: sorted by (a, b, face,
  // corner), made by a counting sort on a (`first_use[a]` starts the uses
  // of lower endpoint a) followed by a sort of each small group on b. Faster
  // and more predictable than a hash map, and than one sort of everything.
  std::vector<Soup_edge_use> uses;
  const std::vector<std::size_t> first_use = group_by_key(
      nv,
      [&](auto&& emit) {
        for (std::size_t f = 0; f < nf; ++f) {
          const Soup_polygon& p = polygons[f];
          for (std::size_t k = 0; k < p.size(); ++k) {
            const std::size_t i = p[k], j = p[(k + 1) % p.size()];
            emit((std::min)(i, j), Soup_edge_use{(std::min)(i, j), (std::max)(i, j), f, k, i < j});
          }
        }
      },
      uses);
  // (each group is filled in face and corner order, so a stable sort on the
  // upper endpoint alone gives the order of (a, b, face, corner))
  auto by_upper = [](const Soup_edge_use& x, const Soup_edge_use& y) { return x.b < y.b; };
  for (std::size_t a = 0; a < nv; ++a) {
    Soup_edge_use* const first = uses.data() + first_use[a];
    Soup_edge_use* const last = uses.data() + first_use[a + 1];
    if (last - first > 16) {
      std::stable_sort(first, last, by_upper);
      continue;
    }
    // (insertion sort: std::stable_sort would allocate a buffer per group)
    for (Soup_edge_use* x = first + (first != last ? 1 : 0); x < last; ++x)
      for (Soup_edge_use* y = x; y != first && by_upper(*y, *(y - 1)); --y)
        std::swap(*y, *(y - 1));
  }
  auto group_end = [&](std::size_t g) {
    std::size_t e = g + 1;
    while (e < uses.size() && uses[e].a == uses[g].a && uses[e].b == uses[g].b)
      ++e;
    return e;
  };
  // the group of `uses` first met in face order among those failing `bad`
  auto first_bad_group = [&](auto bad) {
    std::size_t best = uses.size();
    for (std::size_t g = 0, e; g < uses.size(); g = e) {
      e = group_end(g);
      if (!bad(g, e)) continue;
      if (best == uses.size() ||
          std::tie(uses[g].face, uses[g].corner) < std::tie(uses[best].face, uses[best].corner))
        best = g;
    }
    return best;
  };

  const std::size_t nm = first_bad_group([](std::size_t g, std::size_t e) { return e - g > 2; });
  if (nm != uses.size()) {
    const std::size_t e = group_end(nm);
    std::ostringstream os;
    os << "edge (" << uses[nm].a << "," << uses[nm].b << ") is shared by " << e - nm << " faces (";
    for (std::size_t u = nm; u < e && u < nm + 10; ++u)
      os << (u > nm ? " " : "") << uses[u].face;
    os << (e - nm > 10 ? " ..." : "") << "); an edge may have at most 2";
    return make_failure(Validation_code::NON_MANIFOLD_EDGE, os.str());
  }

  const std::size_t io = first_bad_group([&](std::size_t g, std::size_t e) {
    return e - g == 2 && uses[g].forward == uses[g + 1].forward;
  });
  if (io != uses.size()) {
    const Soup_edge_use& u = uses[io];
    std::ostringstream os;
    os << "edge (" << u.a << "," << u.b << ") is traversed in the same direction ("
       << (u.forward ? u.a : u.b) << " to " << (u.forward ? u.b : u.a) << ") by faces " << u.face
       << " and " << uses[io + 1].face
       << ": the faces are not consistently oriented (Polygon_mesh_processing::"
          "orient_polygon_soup() can reorient an orientable soup)";
    return make_failure(Validation_code::INCONSISTENT_ORIENTATION, os.str());
  }

  // the other face on the edge {i, j}, or nf if it is a border edge
  auto other_face = [&](std::size_t i, std::size_t j, std::size_t f) {
    const std::size_t a = (std::min)(i, j);
    const Soup_edge_use key{a, (std::max)(i, j), 0, 0, false};
    const std::size_t g = static_cast<std::size_t>(
        std::lower_bound(uses.begin() + std::ptrdiff_t(first_use[a]),
                         uses.begin() + std::ptrdiff_t(first_use[a + 1]), key, by_upper) -
        uses.begin());
    if (group_end(g) - g != 2) return nf;
    return uses[g].face == f ? uses[g + 1].face : uses[g].face;
  };

  // Vertex manifoldness: the faces around each vertex, joined across the
  // edges they share at that vertex, must form one fan.
  std::vector<std::size_t> incident; // sorted by face index around each vertex
  const std::vector<std::size_t> offset = group_by_key(
      nv,
      [&](auto&& emit) {
        for (std::size_t f = 0; f < nf; ++f)
          for (std::size_t i : polygons[f])
            emit(i, f);
      },
      incident);
  std::vector<std::size_t> parent;
  for (std::size_t v = 0; v < nv; ++v) {
    const std::size_t* first = incident.data() + offset[v];
    const std::size_t n = offset[v + 1] - offset[v];
    if (n < 2) continue;
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    std::size_t fans = n;
    for (std::size_t a = 0; a < n; ++a) {
      const Soup_polygon& p = polygons[first[a]];
      const std::size_t k = static_cast<std::size_t>(std::find(p.begin(), p.end(), v) - p.begin());
      const std::size_t g = other_face(v, p[(k + 1) % p.size()], first[a]);
      if (g == nf) continue;
      const std::size_t b = static_cast<std::size_t>(std::lower_bound(first, first + n, g) - first);
      const std::size_t ra = find(a), rb = find(b);
      if (ra != rb) {
        parent[ra] = rb;
        --fans;
      }
    }
    if (fans > 1) {
      std::map<std::size_t, std::vector<std::size_t>> by_root;
      for (std::size_t a = 0; a < n; ++a)
        by_root[find(a)].push_back(first[a]);
      std::ostringstream os;
      os << "vertex " << v << " is non-manifold: its " << n << " incident faces form " << fans
         << " separate fans (";
      std::size_t shown = 0;
      for (const auto& fan : by_root) {
        if (shown++ == 3) {
          os << " | ...";
          break;
        }
        os << (shown > 1 ? " | faces" : "faces");
        for (std::size_t i = 0; i < fan.second.size() && i < 6; ++i)
          os << " " << fan.second[i];
        if (fan.second.size() > 6) os << " ...";
      }
      os << ")";
      return make_failure(Validation_code::NON_MANIFOLD_VERTEX, os.str());
    }
  }
  return Validation_result();
}

// The first non-triangle polygon that is not simple in the plane through
// its Newell normal (two of its non-adjacent edges meet there, exactly, or
// the normal is zero), as DEGENERATE_FACE: triangulate_faces() triangulates
// in that plane, and on a self-intersecting polygon it ran for more than a
// minute (found by fuzz_read_mesh). O(k^2) tests for a k-gon.
template <class Point>
Validation_result check_polygon_simple(const std::vector<Point>& points,
                                       const std::vector<Soup_polygon>& polygons) {
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_2> q;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const Soup_polygon& poly = polygons[f];
    const std::size_t k = poly.size();
    if (k <= 3) continue;
    double n[3] = {0, 0, 0}; // Newell's normal
    for (std::size_t i = 0; i < k; ++i) {
      const Point& a = points[poly[i]];
      const Point& b = points[poly[(i + 1) % k]];
      n[0] += (a.y() - b.y()) * (a.z() + b.z());
      n[1] += (a.z() - b.z()) * (a.x() + b.x());
      n[2] += (a.x() - b.x()) * (a.y() + b.y());
    }
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    auto refuse = [&](const std::string& why) {
      return make_failure(Validation_code::DEGENERATE_FACE,
                          polygon_to_string(f, poly) + " " + why + "; it cannot be triangulated");
    };
    if (!(len > 0) || !std::isfinite(len)) return refuse("has no plane (zero Newell normal)");
    // an orthonormal basis (u, v) of the plane orthogonal to n
    const double w[3] = {n[0] / len, n[1] / len, n[2] / len};
    const int a = std::abs(w[0]) < 0.6 ? 0 : (std::abs(w[1]) < 0.6 ? 1 : 2);
    double u[3] = {0, 0, 0};
    u[a] = 1;
    const double d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
    for (int c = 0; c < 3; ++c)
      u[c] -= d * w[c];
    const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u)
      c /= ul;
    const double v[3] = {w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2],
                         w[0] * u[1] - w[1] * u[0]};
    q.clear();
    for (std::size_t i : poly) {
      const Point& p = points[i];
      q.emplace_back(p.x() * u[0] + p.y() * u[1] + p.z() * u[2],
                     p.x() * v[0] + p.y() * v[1] + p.z() * v[2]);
    }
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = i + 2; j < k; ++j) {
        if (i == 0 && j == k - 1) continue; // adjacent through the last edge
        if (CGAL::do_intersect(K::Segment_2(q[i], q[(i + 1) % k]),
                               K::Segment_2(q[j], q[(j + 1) % k])))
          return refuse("is a self-intersecting polygon (its edges (" + std::to_string(poly[i]) +
                        ", " + std::to_string(poly[(i + 1) % k]) + ") and (" +
                        std::to_string(poly[j]) + ", " + std::to_string(poly[(j + 1) % k]) +
                        ") meet in its plane)");
      }
  }
  return Validation_result();
}

// The first non-triangle polygon with two corners at the same position
// (distinct vertex indices, identical coordinates), as DEGENERATE_FACE.
template <class Point>
Validation_result check_polygon_corner_positions(const std::vector<Point>& points,
                                                 const std::vector<Soup_polygon>& polygons) {
  std::vector<std::size_t> corners;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() <= 3) continue;
    corners.assign(polygons[f].begin(), polygons[f].end());
    auto position = [&](std::size_t i) {
      return std::make_tuple(points[i].x(), points[i].y(), points[i].z());
    };
    std::sort(corners.begin(), corners.end(),
              [&](std::size_t a, std::size_t b) { return position(a) < position(b); });
    for (std::size_t k = 0; k + 1 < corners.size(); ++k)
      if (position(corners[k]) == position(corners[k + 1])) {
        std::ostringstream os;
        os << polygon_to_string(f, polygons[f]) << " has vertices "
           << (std::min)(corners[k], corners[k + 1]) << " and "
           << (std::max)(corners[k], corners[k + 1]) << " at the same position "
           << point_to_string(points[corners[k]]) << "; it cannot be triangulated";
        return make_failure(Validation_code::DEGENERATE_FACE, os.str());
      }
  }
  return Validation_result();
}

} // namespace internal

namespace internal {

// Validation_options::repair: CGAL's soup repairs, each reported in a
// notice: PMP::repair_polygon_soup() (merges duplicate points, removes
// degenerate and duplicate polygons and unused points) and
// PMP::orient_polygon_soup() (reorients faces consistently and duplicates
// the points of non-manifold vertices and edges). orient_polygon_soup()
// would also cut a non-orientable surface open, so orientability is checked
// first and a non-orientable surface stays refused: hand-written (CGAL has
// no test that tells it from a non-manifold soup), faces joined across the
// edges used by exactly two faces, with a parity per face.
template <class Point>
Validation_result repair_soup(std::vector<Point>& points, std::vector<Soup_polygon>& polygons,
                              std::vector<std::string>& notices) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) ||
        !std::isfinite(points[i].z()))
      return make_failure(Validation_code::NON_FINITE_COORDINATE,
                          "vertex " + std::to_string(i) + " has a non-finite coordinate");
  const std::size_t np = points.size(), nf = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  if (points.size() != np || polygons.size() != nf)
    notices.push_back("repair: Polygon_mesh_processing::repair_polygon_soup() merged duplicate "
                      "points and removed degenerate, duplicate or unused elements: " +
                      std::to_string(np) + " -> " + std::to_string(points.size()) + " vertices, " +
                      std::to_string(nf) + " -> " + std::to_string(polygons.size()) +
                      " faces; vertex indices in later "
                      "messages refer to the repaired mesh");
  // orientability: parity of each face relative to its neighbours
  struct Use {
    std::size_t a, b, face;
    bool forward;
  };
  std::vector<Use> uses;
  for (std::size_t f = 0; f < polygons.size(); ++f)
    for (std::size_t k = 0; k < polygons[f].size(); ++k) {
      const std::size_t i = polygons[f][k], j = polygons[f][(k + 1) % polygons[f].size()];
      uses.push_back({(std::min)(i, j), (std::max)(i, j), f, i < j});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
    return std::tie(x.a, x.b, x.face) < std::tie(y.a, y.b, y.face);
  });
  std::vector<std::vector<std::pair<std::size_t, bool>>> next(polygons.size()); // (face, same dir)
  for (std::size_t g = 0, e; g < uses.size(); g = e) {
    e = g + 1;
    while (e < uses.size() && uses[e].a == uses[g].a && uses[e].b == uses[g].b)
      ++e;
    if (e - g != 2) continue; // a boundary or non-manifold edge joins nothing
    const bool same = uses[g].forward == uses[g + 1].forward;
    next[uses[g].face].push_back({uses[g + 1].face, same});
    next[uses[g + 1].face].push_back({uses[g].face, same});
  }
  std::vector<signed char> flip(polygons.size(), -1);
  for (std::size_t s = 0; s < polygons.size(); ++s) {
    if (flip[s] >= 0) continue;
    flip[s] = 0;
    std::vector<std::size_t> stack(1, s);
    while (!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      for (const auto& [g, same] : next[f]) {
        const signed char want = static_cast<signed char>(flip[f] ^ (same ? 1 : 0));
        if (flip[g] < 0) {
          flip[g] = want;
          stack.push_back(g);
        } else if (flip[g] != want) {
          return make_failure(Validation_code::INCONSISTENT_ORIENTATION,
                              "the surface is not orientable (no orientation of its faces "
                              "agrees across every edge; a contradiction closes at face " +
                                  std::to_string(g) + "), which --repair does not change");
        }
      }
    }
  }
  const std::vector<Soup_polygon> before = polygons;
  const std::size_t np2 = points.size();
  PMP::orient_polygon_soup(points, polygons);
  std::size_t changed = 0;
  for (std::size_t f = 0; f < polygons.size(); ++f)
    changed += polygons[f] != before[f] ? 1 : 0;
  if (changed > 0 || points.size() != np2)
    notices.push_back("repair: Polygon_mesh_processing::orient_polygon_soup() reoriented or "
                      "re-indexed " +
                      std::to_string(changed) + " face(s) and duplicated " +
                      std::to_string(points.size() - np2) +
                      " point(s) of non-manifold vertices or edges");
  if (notices.empty()) notices.push_back("repair: nothing to repair");
  return Validation_result();
}

// What read_disk_mesh() does once the file is read as a soup: the soup
// checks, the repairs (or their refusal in strict mode), the mesh, its
// validation. `source` names the soup at the start of some messages (e.g.
// "'face.off'"); `soup_vertex`, when not null, receives the soup index of
// each vertex of `mesh`.
template <class SoupPoint, class Point_3>
Validation_result
soup_to_disk_mesh(const std::vector<SoupPoint>& soup_points, std::vector<Soup_polygon>& polygons,
                  CGAL::Surface_mesh<Point_3>& mesh, const Validation_options& options,
                  const std::string& source, std::vector<std::size_t>* soup_vertex) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (soup_vertex) soup_vertex->clear();
  if (soup_points.empty() || polygons.empty()) {
    std::ostringstream os;
    os << source << " has " << soup_points.size() << " vertices and " << polygons.size()
       << " faces";
    return make_failure(Validation_code::EMPTY_MESH, os.str());
  }

  Validation_result r = internal::check_face_indices(polygons, soup_points.size());
  if (!r.ok()) return r;
  if (options.repair) {
    std::vector<SoupPoint> points = soup_points;
    std::vector<std::string> repairs;
    r = internal::repair_soup(points, polygons, repairs);
    if (!r.ok()) return r;
    Validation_options rest = options;
    rest.repair = false;
    r = soup_to_disk_mesh(points, polygons, mesh, rest, source, soup_vertex);
    r.notices.insert(r.notices.begin(), repairs.begin(), repairs.end());
    return r;
  }
  r = internal::check_polygon_soup(soup_points, polygons);
  if (!r.ok()) return r;

  std::vector<std::string> notices;

  // Isolated vertices: drop them (order-preserving) or refuse.
  std::vector<bool> used(soup_points.size(), false);
  for (const Soup_polygon& p : polygons)
    for (std::size_t i : p)
      used[i] = true;
  std::vector<std::size_t> dropped;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i]) dropped.push_back(i);
  if (!dropped.empty()) {
    std::ostringstream os;
    os << dropped.size() << " isolated vertex(es) (used by no face), index(es)";
    for (std::size_t k = 0; k < dropped.size() && k < 10; ++k)
      os << " " << dropped[k];
    if (dropped.size() > 10) os << " ...";
    if (options.strict)
      return make_failure(Validation_code::ISOLATED_VERTEX,
                          "vertex " + std::to_string(dropped.front()) +
                              " is not used by any face; " + os.str());
    os << " dropped; file vertex i is now vertex i - (number of dropped indices below i)";
    notices.push_back("dropped " + os.str());
  }

  // Non-triangle faces: triangulate after building, or refuse.
  std::size_t non_triangles = 0;
  std::map<std::size_t, std::size_t> by_degree;
  std::size_t first_polygon = 0;
  for (std::size_t f = 0; f < polygons.size(); ++f)
    if (polygons[f].size() != 3) {
      if (non_triangles++ == 0) first_polygon = f;
      ++by_degree[polygons[f].size()];
    }
  if (non_triangles > 0 && options.strict) {
    std::ostringstream os;
    os << internal::polygon_to_string(first_polygon, polygons[first_polygon]) << " has "
       << polygons[first_polygon].size() << " vertices; " << non_triangles
       << " non-triangle face(s) (strict mode does not triangulate)";
    return make_failure(Validation_code::NON_TRIANGLE_FACE, os.str());
  }
  // A polygon with two corners at one position cannot be triangulated
  // (triangulate_faces() violates a precondition of its constrained
  // triangulation, or in release builds does not say; found by
  // fuzz_read_mesh). Triangles are left to the edge-length checks.
  if (non_triangles > 0) {
    Validation_result r = internal::check_polygon_corner_positions(soup_points, polygons);
    if (r.ok()) r = internal::check_polygon_simple(soup_points, polygons);
    if (!r.ok()) return r;
  }

  // Compact the soup (identity if nothing was dropped) and convert the points.
  std::vector<std::size_t> new_index(soup_points.size());
  if (soup_vertex) soup_vertex->clear();
  std::vector<Point_3> points;
  points.reserve(soup_points.size() - dropped.size());
  for (std::size_t i = 0; i < soup_points.size(); ++i) {
    new_index[i] = points.size();
    if (used[i]) {
      const SoupPoint& p = soup_points[i];
      points.push_back(Point_3(p.x(), p.y(), p.z()));
      if (soup_vertex) soup_vertex->push_back(i);
    }
  }
  if (!dropped.empty())
    for (Soup_polygon& p : polygons)
      for (std::size_t& i : p)
        i = new_index[i];

  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  // The soup checks above imply PMP::is_polygon_soup_a_polygon_mesh() (the
  // precondition of polygon_soup_to_polygon_mesh(), checked by CGAL in debug
  // builds); this cheap guard catches a disagreement in release builds.
  if (num_faces(mesh) != polygons.size() || num_vertices(mesh) != points.size()) {
    std::ostringstream os;
    os << source << ": Polygon_mesh_processing::polygon_soup_to_polygon_mesh() built "
       << num_faces(mesh) << " of " << polygons.size() << " faces";
    mesh.clear();
    return make_failure(Validation_code::NON_MANIFOLD_VERTEX, os.str(), notices);
  }

  if (non_triangles > 0) {
    const std::size_t before = static_cast<std::size_t>(num_faces(mesh));
    bool triangulated = false;
    try { // (CGAL's preconditions throw in debug builds)
      triangulated = PMP::triangulate_faces(mesh);
    } catch (const std::exception&) {
    }
    if (!triangulated) {
      std::ostringstream os;
      os << internal::polygon_to_string(first_polygon, polygons[first_polygon])
         << ": Polygon_mesh_processing::triangulate_faces() failed on a non-triangle face";
      return make_failure(Validation_code::NON_TRIANGLE_FACE, os.str(), notices);
    }
    // (the triangulation may leave removed elements behind: vertex and face
    // indices must stay contiguous; vertices are never removed, so vertex i
    // stays vertex i; found by fuzz_read_mesh)
    if (mesh.has_garbage()) mesh.collect_garbage();
    std::ostringstream os;
    os << "triangulated " << non_triangles << " non-triangle face(s) (";
    bool first = true;
    for (const auto& d : by_degree) {
      os << (first ? "" : ", ") << d.second << " with " << d.first << " vertices";
      first = false;
    }
    os << "): " << before << " faces became " << num_faces(mesh)
       << "; face indices in later messages refer to the triangulated mesh";
    notices.push_back(os.str());
  }

  Validation_result result =
      validate_disk_triangle_mesh(mesh, get(CGAL::vertex_point, mesh), options);
  result.notices.insert(result.notices.begin(), notices.begin(), notices.end());
  return result;
}

} // namespace internal

/// Reads the mesh in the file `path` into `mesh` and checks that it is a
/// valid input for intrinsic parameterization.
///
/// The format is chosen by the extension (`.off`, `.obj`, `.ply`, `.stl`,
/// case-insensitive) and the file is read with
/// `CGAL::IO::read_polygon_soup()`, except plain OFF and OBJ files (one
/// vertex of three coordinates or one face per line; see
/// IO/read_plain_soup.h), which faster readers turn into the same soup.
/// Before a mesh is built, the soup is checked and the first problem is
/// returned with a message naming the element (0-based vertex and face
/// indices in file order): `FILE_UNREADABLE` (cannot open, unsupported
/// extension, parse error; for OFF the message names the vertex or face
/// that cannot be read), `EMPTY_MESH`, `INVALID_FACE_INDEX`,
/// `DEGENERATE_FACE` (a face with fewer than three or repeated vertices),
/// `NON_FINITE_COORDINATE`, `NON_MANIFOLD_EDGE` (more than two faces on an
/// edge), `INCONSISTENT_ORIENTATION` (two faces traverse an edge in the same
/// direction), `NON_MANIFOLD_VERTEX` (the faces around a vertex form several
/// fans). Then:
/// - vertices used by no face are dropped, with a notice saying which (the
///   other vertices keep their order; the ones after a dropped index move
///   down); with `options.strict` this is an `ISOLATED_VERTEX` error instead;
/// - the soup becomes a mesh with
///   `Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`: vertex `i`
///   and face `f` of the soup are vertex `i` and face `f` of `mesh`;
/// - non-triangle faces are triangulated with
///   `Polygon_mesh_processing::triangulate_faces()`, with a notice (face
///   indices in later messages then refer to the triangulated mesh); with
///   `options.strict` this is a `NON_TRIANGLE_FACE` error instead;
/// - the mesh goes through `validate_disk_triangle_mesh()` with `options`
///   (components, boundary loops, genus, zero-length edges, degenerate faces).
///
/// Vertices at identical positions are kept distinct (cut seams). STL stores
/// no connectivity, so CGAL's STL reader joins triangle corners with identical
/// coordinates; no other format merges anything.
///
/// `mesh` is cleared first (`Surface_mesh::clear()`, which also removes
/// user property maps). On failure before the mesh is built, `mesh` is left
/// empty; if the final validation fails, `mesh` holds the built mesh so that
/// the named elements can be inspected. Nothing is printed.
///
/// When `file_vertex` is not null, it receives the file index of each vertex
/// of `mesh` (`(*file_vertex)[i]` is the file vertex that became vertex `i`;
/// the identity unless isolated vertices were dropped), also on failure once
/// the mesh is built.
///
/// \tparam Point_3 the point type of the mesh, e.g.
///         `CGAL::Exact_predicates_inexact_constructions_kernel::Point_3`;
///         coordinates are read as `double` and then converted.
template <class Point_3>
Validation_result read_disk_mesh(const std::string& path, CGAL::Surface_mesh<Point_3>& mesh,
                                 const Validation_options& options = {},
                                 std::vector<std::size_t>* file_vertex = nullptr) {
  using internal::make_failure;
  using internal::Soup_point;
  using internal::Soup_polygon;

  mesh.clear();

  const std::string ext = internal::lower_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    return make_failure(Validation_code::FILE_UNREADABLE,
                        "'" + path + "': unsupported file extension '" + ext +
                            "' (supported: off, obj, ply, stl)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return make_failure(Validation_code::FILE_UNREADABLE, "cannot open '" + path + "'");
    if (probe.peek() == std::ifstream::traits_type::eof())
      return make_failure(Validation_code::EMPTY_MESH, "'" + path + "' is empty (0 bytes)");
  }

  std::vector<Soup_point> soup_points;
  std::vector<Soup_polygon> polygons;
  bool read_ok = false;
  std::string thrown; // a reader that throws on malformed input still has a bad file
  try {
    // the common plain OFF and OBJ files by the fast readers, the rest by CGAL's
    read_ok = (ext == "off" && internal::read_plain_OFF(path, soup_points, polygons)) ||
              (ext == "obj" && internal::read_plain_OBJ(path, soup_points, polygons));
    if (!read_ok) {
      // (CGAL's readers only see files they can read within bounds)
      Validation_result unsafe = internal::check_for_CGAL_reader(path, ext);
      if (!unsafe.ok()) return unsafe;
    }
    read_ok = read_ok || CGAL::IO::read_polygon_soup(path, soup_points, polygons,
                                                     CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    thrown = std::string(" (the reader threw: ") + e.what() + ")";
  } catch (...) {
    thrown = " (the reader threw)";
  }
  if (!read_ok) {
    if (ext == "off") {
      // the diagnosis may meet what made the reader throw (e.g. std::bad_alloc)
      try {
        return internal::diagnose_OFF(path);
      } catch (...) {
        return make_failure(Validation_code::FILE_UNREADABLE,
                            "'" + path + "': CGAL::IO::read_OFF() cannot parse the file");
      }
    }
    std::ostringstream os;
    os << "'" << path << "': CGAL::IO::read_polygon_soup() cannot parse the file as "
       << (ext == "obj"   ? "OBJ"
           : ext == "ply" ? "PLY"
                          : "STL")
       << (ext == "obj" ? " (a syntax error, or no vertex or no face)" : "") << thrown;
    return make_failure(Validation_code::FILE_UNREADABLE, os.str());
  }
  return internal::soup_to_disk_mesh(soup_points, polygons, mesh, options, "'" + path + "'",
                                     file_vertex);
}

/// Builds `mesh` from the polygon soup `points`, `polygons` (0-based vertex
/// indices) with exactly the checks, repairs and messages of
/// `read_disk_mesh()` after it has read a file: for a caller whose mesh
/// comes from arrays (e.g. the Python module) and must be refused with the
/// same message as the same mesh in a file. `EMPTY_MESH` messages say "the
/// polygon soup" instead of the file name. `soup_vertex`, when not null,
/// receives the soup index of each vertex of `mesh`.
///
/// \tparam SoupPoint a point type with `x()`, `y()`, `z()` convertible to
///         `double`, e.g. `CGAL::Simple_cartesian<double>::Point_3` (a NaN
///         must reach the finiteness check: use an inexact type).
template <class SoupPoint, class Point_3>
Validation_result disk_mesh_from_soup(const std::vector<SoupPoint>& points,
                                      std::vector<std::vector<std::size_t>> polygons,
                                      CGAL::Surface_mesh<Point_3>& mesh,
                                      const Validation_options& options = {},
                                      std::vector<std::size_t>* soup_vertex = nullptr) {
  mesh.clear();
  return internal::soup_to_disk_mesh(points, polygons, mesh, options, "the polygon soup",
                                     soup_vertex);
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_READ_MESH_H
