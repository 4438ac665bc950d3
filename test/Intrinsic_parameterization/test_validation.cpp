// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Tests of input loading and validation: the message table matches the enum;
// every hand-made bad file in data/bad/ gives its code and a message naming
// the offending element; good files load with the expected notices and vertex
// order; strict mode turns repairs into errors; the generic validator agrees
// on Surface_mesh (Epick, Epeck) and Polyhedron_3; the corpus in
// IP_SHARED_MESHES (when present) loads as its MANIFEST says. Nothing may be
// printed by the library.

#define BOOST_TEST_MODULE test_validation
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include "fuzz_read_mesh.h" // fuzz/: the checks of the fuzz target, for its findings

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
typedef CGAL::Surface_mesh<Epeck::Point_3> Exact_mesh;
typedef CGAL::Polyhedron_3<Epick> Polyhedron;

namespace {

const std::string bad_dir = std::string(IP_TEST_DATA) + "/bad/";
const std::string good_dir = std::string(IP_TEST_DATA) + "/good/";

// Redirects std::cout and std::cerr while alive; the library must not print.
struct Output_capture {
  std::ostringstream out, err;
  std::streambuf* old_out;
  std::streambuf* old_err;
  Output_capture() : old_out(std::cout.rdbuf(out.rdbuf())), old_err(std::cerr.rdbuf(err.rdbuf())) {}
  ~Output_capture() { restore(); }
  void restore() {
    if (old_out) std::cout.rdbuf(old_out);
    if (old_err) std::cerr.rdbuf(old_err);
    old_out = old_err = nullptr;
  }
  std::string printed() const { return out.str() + err.str(); }
};

template <class Point>
IP::Validation_result load(const std::string& path, CGAL::Surface_mesh<Point>& mesh,
                           const IP::Validation_options& options = {}) {
  Output_capture capture;
  IP::Validation_result r = IP::read_disk_mesh(path, mesh, options);
  capture.restore();
  BOOST_CHECK_MESSAGE(capture.printed().empty(),
                      path << ": the library printed: " << capture.printed());
  return r;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string describe(const IP::Validation_result& r) {
  std::string s = std::string(IP::validation_code_name(r.code)) + ": " + r.message;
  for (const std::string& n : r.notices)
    s += " [notice: " + n + "]";
  return s;
}

// ---- small soups built in code ----------------------------------------------

struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

// 3x3 grid of vertices on [0,2]^2, as 4 quads or 8 triangles.
Soup grid_disk(bool quads) {
  Soup s;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      s.points.push_back({double(x), double(y), 0.});
  for (std::size_t y = 0; y < 2; ++y)
    for (std::size_t x = 0; x < 2; ++x) {
      const std::size_t a = 3 * y + x, b = a + 1, c = a + 4, d = a + 3;
      if (quads)
        s.faces.push_back({a, b, c, d});
      else {
        s.faces.push_back({a, b, c});
        s.faces.push_back({a, c, d});
      }
    }
  return s;
}

Soup tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
}

// Ring of 4 sectors between radii 1 and 2; with `cut`, the ring is cut open
// along the first sector boundary (vertices 8, 9 duplicate 0, 1 in position).
Soup ring(bool cut) {
  Soup s;
  const int c[5] = {1, 0, -1, 0, 1}, sn[5] = {0, 1, 0, -1, 0};
  for (int k = 0; k < (cut ? 5 : 4); ++k) {
    s.points.push_back({double(c[k]), double(sn[k]), 0.});
    s.points.push_back({2. * c[k], 2. * sn[k], 0.});
  }
  const std::size_t n = s.points.size();
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t i0 = 2 * k, o0 = 2 * k + 1, i1 = (2 * k + 2) % n, o1 = (2 * k + 3) % n;
    s.faces.push_back({i0, o0, o1});
    s.faces.push_back({i0, o1, i1});
  }
  return s;
}

Soup two_triangles() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}},
          {{0, 1, 2}, {3, 4, 5}}};
}

// 4x4 torus with one triangle removed: one boundary loop, genus 1.
Soup torus_with_hole() {
  Soup s;
  const std::size_t n = 4;
  const double pi = std::acos(-1.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double u = 2 * pi * double(i) / n, w = 2 * pi * double(j) / n;
      s.points.push_back(
          {(3 + std::cos(w)) * std::cos(u), (3 + std::cos(w)) * std::sin(u), std::sin(w)});
    }
  auto t = [&](std::size_t i, std::size_t j) { return (i % n) * n + (j % n); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      s.faces.push_back({t(i, j), t(i + 1, j), t(i + 1, j + 1)});
      s.faces.push_back({t(i, j), t(i + 1, j + 1), t(i, j + 1)});
    }
  s.faces.erase(s.faces.begin());
  return s;
}

// Face 2 (vertices 0 2 1) has collinear corners; with `tiny`, vertex 2 is
// lifted by 1e-300, so the face is not exactly degenerate.
Soup collinear_face(bool tiny) {
  return {{{0, 0, 0}, {1, 0, 0}, {2, tiny ? 1e-300 : 0., 0}, {1, 1, 0}},
          {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}}};
}

// Vertices 2 and 4 coincide and are joined by the edge (2,4).
Soup zero_length_edge() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 1, 0}},
          {{0, 1, 2}, {0, 2, 3}, {1, 4, 2}}};
}

template <class TM>
TM to_mesh(const Soup& s) {
  typedef typename boost::property_traits<
      typename boost::property_map<TM, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> points;
  for (const auto& p : s.points)
    points.push_back(Point(p[0], p[1], p[2]));
  TM tm;
  PMP::polygon_soup_to_polygon_mesh(points, s.faces, tm);
  return tm;
}

template <class TM>
void check_generic_validator(const std::string& mesh_type) {
  typedef IP::Validation_code C;
  struct Case {
    std::string name;
    Soup soup;
    C expected;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases = {
      {"triangle disk", grid_disk(false), C::OK, {"9 vertices"}},
      {"cut ring with coincident vertices", ring(true), C::OK, {"10 vertices"}},
      {"quad disk",
       grid_disk(true),
       C::NON_TRIANGLE_FACE,
       {"face 0 (vertices 0 1 4 3)", "4 vertices"}},
      {"tetrahedron", tetrahedron(), C::NO_BOUNDARY, {"closed"}},
      {"annulus", ring(false), C::MULTIPLE_BOUNDARIES, {"2 boundary loops", "through vertex"}},
      {"two triangles",
       two_triangles(),
       C::MULTIPLE_COMPONENTS,
       {"2 connected components", "first: face 1)"}},
      {"torus with a hole", torus_with_hole(), C::NONZERO_GENUS, {"genus 1"}},
      {"collinear face", collinear_face(false), C::DEGENERATE_FACE, {"face 2 (vertices 0 2 1)"}},
      {"nearly collinear face", collinear_face(true), C::OK, {}},
      {"zero-length edge", zero_length_edge(), C::ZERO_LENGTH_EDGE, {"edge (2,4)"}},
  };
  for (const Case& c : cases) {
    const TM tm = to_mesh<TM>(c.soup);
    Output_capture capture;
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(tm);
    capture.restore();
    BOOST_CHECK(capture.printed().empty());
    BOOST_CHECK_MESSAGE(r.code == c.expected, mesh_type << ", " << c.name << ": expected "
                                                        << IP::validation_code_name(c.expected)
                                                        << ", got " << describe(r));
    BOOST_CHECK_EQUAL(r.ok(), c.expected == C::OK);
    for (const std::string& part : c.parts)
      BOOST_CHECK_MESSAGE(contains(r.message, part), mesh_type << ", " << c.name << ": message '"
                                                               << r.message << "' lacks '" << part
                                                               << "'");
  }

  // allow_degenerate_faces accepts both kinds of exact degeneracy, with a notice
  IP::Validation_options allow;
  allow.allow_degenerate_faces = true;
  for (const Soup& s : {collinear_face(false), zero_length_edge()}) {
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(to_mesh<TM>(s), allow);
    BOOST_CHECK_MESSAGE(r.ok(), mesh_type << ": " << describe(r));
    BOOST_CHECK_MESSAGE(!r.notices.empty() && contains(r.notices.front(), "allow_degenerate_faces"),
                        mesh_type << ": " << describe(r));
  }

  // an added isolated vertex (index 9)
  {
    TM tm = to_mesh<TM>(grid_disk(false));
    add_vertex(tm);
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(tm);
    BOOST_CHECK_MESSAGE(r.code == C::ISOLATED_VERTEX && contains(r.message, "vertex 9"),
                        mesh_type << ": " << describe(r));
  }
  // empty mesh
  {
    const TM tm;
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(tm);
    BOOST_CHECK_MESSAGE(r.code == C::EMPTY_MESH, mesh_type << ": " << describe(r));
  }
}

} // namespace

// ---- the message table ------------------------------------------------------

BOOST_AUTO_TEST_CASE(message_table_matches_enum) {
  typedef IP::Validation_code C;
  std::set<std::string> messages, names;
  for (std::size_t i = 0; i < IP::number_of_validation_codes; ++i) {
    const C c = static_cast<C>(i);
    const std::string m = IP::validation_code_message(c), n = IP::validation_code_name(c);
    BOOST_CHECK(!m.empty());
    BOOST_CHECK(!n.empty());
    BOOST_CHECK_MESSAGE(m != "unknown validation code", "code " << i << " has no message");
    BOOST_CHECK_MESSAGE(n != "UNKNOWN", "code " << i << " has no name");
    BOOST_CHECK_MESSAGE(messages.insert(m).second, "duplicate message: " << m);
    BOOST_CHECK_MESSAGE(names.insert(n).second, "duplicate name: " << n);
  }
  BOOST_CHECK_EQUAL(messages.size(), IP::number_of_validation_codes);
  // first and last enumerators are where an off-by-one table shows
  BOOST_CHECK_EQUAL(std::string(IP::validation_code_name(C::OK)), "OK");
  BOOST_CHECK_EQUAL(std::string(IP::validation_code_name(C::ISOLATED_VERTEX)), "ISOLATED_VERTEX");
  BOOST_CHECK_EQUAL(static_cast<std::size_t>(C::ISOLATED_VERTEX) + 1,
                    IP::number_of_validation_codes);
  BOOST_CHECK_EQUAL(
      std::string(IP::validation_code_name(static_cast<C>(IP::number_of_validation_codes))),
      "UNKNOWN");
  // each message is about its own enumerator
  const std::vector<std::pair<C, std::string>> keywords = {
      {C::OK, "valid"},
      {C::FILE_UNREADABLE, "file"},
      {C::EMPTY_MESH, "no vertex"},
      {C::INVALID_FACE_INDEX, "index"},
      {C::NON_FINITE_COORDINATE, "non-finite"},
      {C::NON_MANIFOLD_EDGE, "more than two faces"},
      {C::NON_MANIFOLD_VERTEX, "around a vertex"},
      {C::INCONSISTENT_ORIENTATION, "orientation"},
      {C::MULTIPLE_COMPONENTS, "component"},
      {C::NO_BOUNDARY, "closed"},
      {C::MULTIPLE_BOUNDARIES, "more than one boundary"},
      {C::NONZERO_GENUS, "handles"},
      {C::ZERO_LENGTH_EDGE, "zero length"},
      {C::DEGENERATE_FACE, "degenerate"},
      {C::NON_TRIANGLE_FACE, "not a triangle"},
      {C::ISOLATED_VERTEX, "not used by any face"}};
  BOOST_CHECK_EQUAL(keywords.size(), IP::number_of_validation_codes);
  for (const auto& k : keywords)
    BOOST_CHECK_MESSAGE(contains(IP::validation_code_message(k.first), k.second),
                        IP::validation_code_name(k.first)
                            << ": '" << IP::validation_code_message(k.first) << "' lacks '"
                            << k.second << "'");
}

// ---- files -------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(bad_files_give_their_code_and_name_the_element) {
  typedef IP::Validation_code C;
  struct Case {
    std::string file;
    C expected;
    std::vector<std::string> parts;
    bool mesh_built; // failure after the mesh was built (final validation)
  };
  const std::vector<Case> cases = {
      {"does_not_exist.off", C::FILE_UNREADABLE, {"cannot open"}, false},
      {"../SOURCES.md", C::FILE_UNREADABLE, {"unsupported file extension 'md'"}, false},
      {"unreadable.off", C::FILE_UNREADABLE, {"unreadable.off", "header"}, false},
      {"unreadable_vertex.off", C::FILE_UNREADABLE, {"vertex 2 "}, false},
      {"empty.off", C::EMPTY_MESH, {"0 vertices"}, false},
      {"empty_file.obj", C::EMPTY_MESH, {"empty"}, false},
      {"invalid_face_index.off",
       C::INVALID_FACE_INDEX,
       {"face 1 (vertices 0 2 7)", "vertex 7"},
       false},
      {"invalid_face_index.obj",
       C::INVALID_FACE_INDEX,
       {"face 1 (vertices 0 2 4)", "vertex 4"},
       false},
      // CGAL's ASCII readers reject 1e999 (std::num_get overflow): only binary
      // files can carry non-finite values
      {"overflowing_coordinate.off", C::FILE_UNREADABLE, {"vertex 2 ", "range of double"}, false},
      {"non_finite_coordinate.ply", C::NON_FINITE_COORDINATE, {"vertex 3 ", "nan"}, false},
      {"repeated_vertex.off", C::DEGENERATE_FACE, {"face 1 (vertices 0 2 2)", "vertex 2"}, false},
      {"non_manifold_edge.off", C::NON_MANIFOLD_EDGE, {"edge (4,5)", "3 faces (3 6 8)"}, false},
      {"non_manifold_vertex.off", C::NON_MANIFOLD_VERTEX, {"vertex 4 ", "2 separate fans"}, false},
      {"inconsistent_orientation.off",
       C::INCONSISTENT_ORIENTATION,
       {"edge (3,7)", "faces 4 and 5"},
       false},
      {"multiple_components.off",
       C::MULTIPLE_COMPONENTS,
       {"2 connected components", "first: face 1)"},
       true},
      {"no_boundary.off", C::NO_BOUNDARY, {"closed"}, true},
      {"multiple_boundaries.off",
       C::MULTIPLE_BOUNDARIES,
       {"2 boundary loops", "through vertex"},
       true},
      {"nonzero_genus.off", C::NONZERO_GENUS, {"genus 1", "= -1"}, true},
      // a disk and a closed torus: one boundary loop and V - E + F = 1, as a disk
      {"disk_and_torus.off", C::MULTIPLE_COMPONENTS, {"2 connected components"}, true},
      {"zero_length_edge.off", C::ZERO_LENGTH_EDGE, {"edge (2,4)", "vertices 2 and 4"}, true},
      {"degenerate_face.off", C::DEGENERATE_FACE, {"face 2 (vertices 0 2 1)", "zero area"}, true},
  };
  std::set<C> covered;
  for (const Case& c : cases) {
    Mesh mesh;
    const IP::Validation_result r = load(bad_dir + c.file, mesh);
    BOOST_CHECK_MESSAGE(r.code == c.expected, c.file << ": expected "
                                                     << IP::validation_code_name(c.expected)
                                                     << ", got " << describe(r));
    BOOST_CHECK(!r.ok());
    for (const std::string& part : c.parts)
      BOOST_CHECK_MESSAGE(contains(r.message, part),
                          c.file << ": message '" << r.message << "' lacks '" << part << "'");
    BOOST_CHECK_MESSAGE(c.mesh_built || num_vertices(mesh) == 0,
                        c.file << ": the mesh should be left empty");
    BOOST_CHECK_MESSAGE(!c.mesh_built || num_faces(mesh) > 0,
                        c.file << ": the built mesh should be kept for inspection");
    covered.insert(c.expected);
  }
  // every failure kind except the two repairs (tested with strict mode) has a file
  BOOST_CHECK_EQUAL(covered.size(), IP::number_of_validation_codes - 3);
}

// Inputs found by fuzz/fuzz_read_mesh (data/fuzz/read_mesh/, raw fuzzer
// inputs: the first byte picks the format and options) pass the fuzz
// target's checks: read or refused with a message, never a crash (the
// sanitizer build, scripts/run_sanitizers.sh, would report the overflow).
BOOST_AUTO_TEST_CASE(fuzz_read_mesh_findings) {
  const fs::path dir = fs::path(IP_TEST_DATA) / "fuzz" / "read_mesh";
  std::size_t replayed = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string failure =
        ip_fuzz::check_read_mesh(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    BOOST_TEST(failure.empty(), e.path().filename() << ": " << failure);
    ++replayed;
  }
  BOOST_TEST(replayed > 0u);
  // each finding is refused before it reaches the CGAL code it broke, naming where
  typedef IP::Validation_code C;
  struct Finding {
    std::string file, ext;
    C code;
    std::string part;
  };
  const std::vector<Finding> findings = {
      // a heap-buffer-overflow in CGAL's OFF scanner: a COFF file whose vertex
      // 1 line has two numbers, after a line with a colour
      {"coff_vertex_line_without_colour", "off", C::FILE_UNREADABLE,
       "vertex 1 (of 5) has 2 numbers"},
      // PLY_reader::init(): back() of an empty vector (UBSan)
      {"ply_property_before_element", "ply", C::FILE_UNREADABLE,
       "line 4: a property before any element"},
      // CGAL's read_OFF() sizes a polygon before reading it: 3.7e13 indices
      {"off_face_size_too_large", "off", C::FILE_UNREADABLE, "face 2 (of 3) cannot be read"},
      // File_scanner_OFF::scan_color(): 25520 converted to unsigned char (UBSan)
      {"coff_colour_out_of_range", "off", C::FILE_UNREADABLE,
       "vertex 1 (of 4) has 6 numbers on its line, with a colour"},
      // File_header_OFF: 2 * 2077777777 in int (UBSan); 402 vertices come first
      {"coff_header_count_near_int_max", "off", C::FILE_UNREADABLE, "the header announces 402,"},
      // read_OFF() resized a binary face to its announced degree, 1.7e9
      // indices (13.7 GB), before reading them
      {"off_binary_face_size_oom", "off", C::FILE_UNREADABLE, "vertex indices, more than the"},
      // scan_color() on an empty line: the first guard compared the whole
      // first token ("COFF\x06") with "OFF", not its letters as CGAL does
      {"coff_keyword_followed_by_control_char", "off", C::FILE_UNREADABLE, "'"},
      // scan_color() past the end of the file (the first guard stopped there)
      {"coff_vertex_past_end_of_file", "off", C::FILE_UNREADABLE, "vertex 0 (of 1) has 0 numbers"},
      // File_header_OFF: 2 * 1946825760 in int (UBSan) in a binary header whose
      // BINARY keyword runs into non-alphanumeric bytes
      {"off_binary_keyword_then_garbage", "off", C::FILE_UNREADABLE, "the header announces"},
      // scan_color() on an empty vertex line: a word after the keyword that is
      // not BINARY (here of a comment behind a control character) must not
      // skip the line checks (a regression of the BINARY guard above)
      {"coff_keyword_then_comment_word", "off", C::FILE_UNREADABLE, "vertex 0 (of 4)"},
      // File_header_OFF: a negative binary vertex count converted to int
      // (UBSan); the keyword "OFF" is glued to "BINARY" by a control byte
      {"off_keyword_glued_to_binary", "off", C::FILE_UNREADABLE, "the header announces"},
      // triangulate_faces(): a precondition of Constrained_triangulation_2
      {"obj_polygon_with_coincident_corners", "obj", C::DEGENERATE_FACE,
       "face 0 (vertices 0 1 2 5 4) has vertices 1 and 4 at the same position"},
      // triangulate_faces() ran for more than a minute on a self-intersecting pentagon
      {"obj_self_intersecting_polygon", "obj", C::DEGENERATE_FACE, "self-intersecting polygon"}};
  for (const Finding& f : findings) {
    std::ifstream in(dir / f.file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const fs::path file = fs::temp_directory_path() / ("ip_test_validation_finding." + f.ext);
    std::ofstream(file, std::ios::binary) << bytes.substr(1);
    Mesh mesh;
    const IP::Validation_result r = load(file.string(), mesh);
    BOOST_TEST((r.code == f.code), f.file << ": " << describe(r));
    BOOST_TEST(contains(r.message, f.part), f.file << ": " << r.message);
    fs::remove(file);
  }
}

// Text OFF files on which CGAL 5.5's File_scanner_OFF would read past the
// numbers of a line (colours, texture coordinates) or convert a negative
// size or index to std::size_t are refused before CGAL sees them, naming the
// element; the same layouts with complete lines load.
BOOST_AUTO_TEST_CASE(off_files_unsafe_for_cgal_scanner_are_refused) {
  const fs::path dir = fs::temp_directory_path() / "ip_test_validation_off_scanner";
  fs::create_directories(dir);
  const std::string quad_faces = "3 0 1 2\n3 0 2 3\n";
  struct Case {
    std::string name, text, part; // part empty: must load
  };
  // binary OFF as CGAL 5.5's read_OFF() reads it: big-endian int32 counts,
  // float32 coordinates, int32 face degree and indices (it reads no colour
  // count after a face)
  auto binary_off = [](std::int32_t second_degree) {
    std::string b = "OFF BINARY\n";
    auto i32 = [&b](std::int32_t x) {
      for (int s = 24; s >= 0; s -= 8)
        b += char((std::uint32_t(x) >> s) & 0xff);
    };
    auto f32 = [&](float x) {
      std::uint32_t u;
      std::memcpy(&u, &x, 4);
      i32(std::int32_t(u));
    };
    for (std::int32_t x : {4, 2, 0})
      i32(x);
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f})
      f32(x);
    for (std::int32_t x : {3, 0, 1, 2, second_degree, 0, 2, 3})
      i32(x);
    return b;
  };
  const std::vector<Case> cases = {
      {"binary_off_ok", binary_off(3), ""},
      // read_OFF() would resize face 1 to 2^30 indices (8 GB) before reading it
      {"binary_off_face_degree_beyond_the_file", binary_off(1 << 30),
       "face 1 (of 2) announces 1073741824 vertex indices"},
      {"coff_ok",
       "COFF\n4 2 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9 255\n" + quad_faces,
       ""},
      {"coff_indexed_ok", "COFF\n4 2 0\n0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n" + quad_faces, ""},
      {"coff_face_colours_ok",
       "COFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 1 2 3\n3 0 2 3 7\n", ""},
      {"coff_two_colour_numbers", "COFF\n4 2 0\n0 0 0\n1 0 0 5 5\n1 1 0\n0 1 0\n" + quad_faces,
       "vertex 1 (of 4) has 5 numbers"},
      {"coff_colour_then_none", "COFF\n4 2 0\n0 0 0 255 0 0\n1 0 0\n1 1 0\n0 1 0\n" + quad_faces,
       "vertex 1 (of 4) has 3 numbers"},
      {"coff_short_vertex_line", "COFF\n4 2 0\n0 0 0\n1 0\n1 1 0\n0 1 0\n" + quad_faces,
       "vertex 1 (of 4) has 2 numbers"},
      {"stoff_without_colours",
       "STOFF\n4 2 0\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n" + quad_faces,
       "vertex 0 (of 4)"},
      {"coff_face_colour_then_none",
       "COFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3\n",
       "face 1 (of 2) has 4 numbers"},
      {"off_negative_face_size", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n-3 0 1 2\n3 0 2 3\n",
       "face 0 (of 2)"},
      {"off_negative_index", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 -2 3\n",
       "face 1 (of 2)"},
      {"off_counts_beyond_the_file", "OFF\n40 20 0\n0 0 0\n1 0 0\n1 1 0\n",
       "the header announces 40,"},
      {"coff_negative_colour_index",
       "COFF\n4 2 0\n0 0 0 1\n1 0 0 -5\n1 1 0 3\n0 1 0 4\n" + quad_faces,
       "vertex 1 (of 4) has 4 numbers on its line, with a colour out of range"},
      {"off_binary_negative_count",
       std::string("OFF BINARY\n") + std::string("\xff\xff\xff\xfc", 4) + std::string(8, '\0'),
       "the header announces -4"},
      {"4off_zero_w", "4OFF\n4 2 0\n0 0 0 1\n1 0 0 0\n1 1 0 1\n0 1 0 1\n" + quad_faces,
       "vertex 1 (of 4)"},
  };
  for (const Case& c : cases) {
    const std::string path = (dir / (c.name + ".off")).string();
    std::ofstream(path) << c.text;
    Mesh mesh;
    const IP::Validation_result r = load(path, mesh);
    if (c.part.empty()) {
      BOOST_TEST(r.ok(), c.name << ": " << describe(r));
      BOOST_TEST(num_faces(mesh) == 2u, c.name);
    } else {
      BOOST_TEST((r.code == IP::Validation_code::FILE_UNREADABLE), c.name << ": " << describe(r));
      BOOST_TEST(contains(r.message, c.part),
                 c.name << ": '" << r.message << "' lacks '" << c.part << "'");
      BOOST_TEST(num_vertices(mesh) == 0u, c.name);
    }
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(good_files_load_preserving_vertex_order) {
  // the 3x3 grid that all ok_* files store
  auto grid_point = [](std::size_t i) { return Epick::Point_3(double(i % 3), double(i / 3), 0.); };
  auto check_grid = [&](const Mesh& mesh, const std::string& file) {
    BOOST_CHECK_EQUAL(num_vertices(mesh), 9u);
    BOOST_CHECK_EQUAL(num_faces(mesh), 8u);
    std::size_t i = 0;
    for (Mesh::Vertex_index v : vertices(mesh)) {
      BOOST_CHECK_MESSAGE(mesh.point(v) == grid_point(i), file << ": vertex " << i << " moved");
      ++i;
    }
  };

  {
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_quad_disk.off", mesh);
    BOOST_CHECK_MESSAGE(r.ok(), describe(r));
    BOOST_CHECK_MESSAGE(r.notices.size() == 1 && contains(r.notices[0], "triangulated 4") &&
                            contains(r.notices[0], "4 with 4 vertices"),
                        describe(r));
    check_grid(mesh, "ok_quad_disk.off");
  }
  {
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_isolated_vertex.obj", mesh);
    BOOST_CHECK_MESSAGE(r.ok(), describe(r));
    BOOST_CHECK_MESSAGE(r.notices.size() == 1 && contains(r.notices[0], "dropped 1 isolated") &&
                            contains(r.notices[0], "index(es) 4 "),
                        describe(r));
    check_grid(mesh, "ok_isolated_vertex.obj"); // file vertex 5 is now vertex 4, etc.
  }
  for (const std::string file : {"ok_disk.ply", "ok_disk.stl"}) {
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + file, mesh);
    BOOST_CHECK_MESSAGE(r.ok(), file << ": " << describe(r));
    BOOST_CHECK_MESSAGE(r.notices.empty(), file << ": " << describe(r));
    BOOST_CHECK_EQUAL(num_vertices(mesh), 9u); // STL: corners joined by CGAL's reader
    BOOST_CHECK_EQUAL(num_faces(mesh), 8u);
    if (std::string(file) == "ok_disk.ply") check_grid(mesh, file);
  }
  {
    // coincident vertices on a cut seam are not merged (merging gives an annulus)
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_seam_duplicates.off", mesh);
    BOOST_CHECK_MESSAGE(r.ok(), describe(r));
    BOOST_CHECK_EQUAL(num_vertices(mesh), 10u);
    BOOST_CHECK(mesh.point(Mesh::Vertex_index(0)) == mesh.point(Mesh::Vertex_index(8)));
    BOOST_CHECK(mesh.point(Mesh::Vertex_index(1)) == mesh.point(Mesh::Vertex_index(9)));
  }
  {
    // another point type
    Exact_mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_quad_disk.off", mesh);
    BOOST_CHECK_MESSAGE(r.ok(), describe(r));
    BOOST_CHECK_EQUAL(num_faces(mesh), 8u);
    const IP::Validation_result d = load(bad_dir + "degenerate_face.off", mesh);
    BOOST_CHECK_MESSAGE(d.code == IP::Validation_code::DEGENERATE_FACE, describe(d));
  }
}

namespace {

// read_plain_OFF() (read_plain_OBJ() for a .obj) either declines `path`
// (false, nothing read) or gives exactly the soup of
// CGAL::IO::read_polygon_soup(): the same polygons and bit-identical
// coordinates (signs of zeros included). Returns whether the fast path took
// the file.
bool check_plain_reader_against_CGAL(const std::string& path) {
  std::vector<IP::internal::Soup_point> fast_points, cgal_points;
  std::vector<IP::internal::Soup_polygon> fast_polygons, cgal_polygons;
  const bool obj = fs::path(path).extension() == ".obj";
  const bool fast = obj ? IP::internal::read_plain_OBJ(path, fast_points, fast_polygons)
                        : IP::internal::read_plain_OFF(path, fast_points, fast_polygons);
  if (!fast) {
    BOOST_CHECK_MESSAGE(fast_points.empty() && fast_polygons.empty(),
                        path << ": declined, but left data behind");
    return false;
  }
  Output_capture capture;
  const bool cgal = CGAL::IO::read_polygon_soup(path, cgal_points, cgal_polygons,
                                                CGAL::parameters::verbose(false));
  capture.restore();
  BOOST_CHECK_MESSAGE(cgal, path << ": read by the fast path, rejected by CGAL");
  BOOST_CHECK_MESSAGE(fast_polygons == cgal_polygons, path << ": different polygons");
  bool same = fast_points.size() == cgal_points.size();
  for (std::size_t i = 0; same && i < fast_points.size(); ++i)
    for (int c = 0; c < 3; ++c)
      same = same && fast_points[i][c] == cgal_points[i][c] &&
             std::signbit(fast_points[i][c]) == std::signbit(cgal_points[i][c]);
  BOOST_CHECK_MESSAGE(same, path << ": different points");
  return true;
}

std::string write_test_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ip_test_plain_off";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

} // namespace

// The fast OFF and OBJ readers on every such file of the repository, and on
// files that probe their subsets: those it takes must give CGAL's soup, the others are
// left to CGAL (whose results, errors included, the other tests check).
BOOST_AUTO_TEST_CASE(plain_readers_give_CGALs_soup) {
  std::size_t taken = 0, files = 0;
  for (const char* sub : {"/good", "/bad", "/meshes"})
    for (const fs::directory_entry& e : fs::directory_iterator(std::string(IP_TEST_DATA) + sub))
      if (e.path().extension() == ".off" || e.path().extension() == ".obj") {
        ++files;
        taken += check_plain_reader_against_CGAL(e.path().string());
      }
  BOOST_CHECK_GE(taken, 15u); // (the unreadable and empty ones are declined)
  BOOST_TEST_MESSAGE(taken << " of " << files
                           << " repository OFF and OBJ files taken by the fast paths");

  const std::string faces = "3 0 1 2\n3 0 2 3\n";
  const std::string square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  // taken: blanks, CR LF, blank lines, counts on the header line, no final
  // line break, exponents, signed zeros, a subnormal, 17 significant digits,
  // a quad
  const std::vector<std::pair<std::string, std::string>> taken_cases = {
      {"plain", "OFF\n4 2 0\n" + square + faces},
      {"crlf", "OFF\r\n4 2 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n3 0 1 2\r\n3 0 2 3\r\n"},
      {"blanks", "OFF  \n\n 4\t2  0 \n\n0 0 0\n  1 0 0\t\n1 1 0\n\n0 1 0\n3 0 1 2\n\n3  0 2 3\n\n"},
      {"counts_on_header", "OFF 4 2 0\n" + square + faces},
      {"no_final_newline", "OFF\n4 2 0\n" + square + "3 0 1 2\n3 0 2 3"},
      {"numbers", "OFF\n4 2 0\n-0 0.0 -0.0\n1e0 1E-3 .5\n4.9406564584124654e-324 "
                  "0.30000000000000004 -1.7976931348623157e308\n0.1 0.2 0.3\n" +
                      faces},
      {"quad", "OFF\n4 1 0\n" + square + "4 0 1 2 3\n"}};
  for (const auto& c : taken_cases)
    BOOST_CHECK_MESSAGE(
        check_plain_reader_against_CGAL(write_test_file(c.first + ".off", c.second)),
        c.first << ": declined by the fast path");
  // declined: anything outside the plain subset
  const std::vector<std::pair<std::string, std::string>> declined_cases = {
      {"comment", "OFF\n# a comment\n4 2 0\n" + square + faces},
      {"trailing_comment", "OFF\n4 2 0\n" + square + faces + "# end\n"},
      {"coff", "COFF\n4 2 0\n" + square + faces},
      {"noff", "NOFF\n4 2 0\n" + square + faces},
      {"offx", "OFFX\n4 2 0\n" + square + faces},
      {"binary", "OFF BINARY\n4 2 0\n" + square + faces},
      {"leading_blank", "\nOFF\n4 2 0\n" + square + faces},
      {"four_coordinates", "OFF\n4 2 0\n0 0 0 1\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"two_coordinates", "OFF\n4 2 0\n0 0\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"face_color", "OFF\n4 2 0\n" + square + "3 0 1 2 255 0 0\n3 0 2 3\n"},
      {"plus_sign", "OFF\n4 2 0\n+0 0 0\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"inf", "OFF\n4 2 0\ninf 0 0\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"nan", "OFF\n4 2 0\nnan 0 0\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"hex", "OFF\n4 2 0\n0x1p3 0 0\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"overflow", "OFF\n4 2 0\n1e400 0 0\n1 0 0\n1 1 0\n0 1 0\n" + faces},
      {"index_out_of_range", "OFF\n4 2 0\n" + square + "3 0 1 4\n3 0 2 3\n"},
      {"negative_index", "OFF\n4 2 0\n" + square + "3 0 1 -2\n3 0 2 3\n"},
      {"two_gon", "OFF\n4 2 0\n" + square + "2 0 1\n3 0 2 3\n"},
      {"missing_index", "OFF\n4 2 0\n" + square + "3 0 1\n3 0 2 3\n"},
      {"too_few_faces", "OFF\n4 3 0\n" + square + faces},
      {"too_many_faces", "OFF\n4 1 0\n" + square + faces},
      {"two_counts", "OFF\n4 2\n" + square + faces},
      {"no_vertices", "OFF\n0 0 0\n"},
      {"header_only", "OFF\n"}};
  for (const auto& c : declined_cases)
    BOOST_CHECK_MESSAGE(
        !check_plain_reader_against_CGAL(write_test_file(c.first + ".off", c.second)),
        c.first << ": taken by the fast path");
  // OBJ: taken with the lines CGAL ignores, corner forms i, i/j, i//k,
  // i/j/k, blanks, CR LF and a quad; declined otherwise
  const std::string obj_vertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  const std::vector<std::pair<std::string, std::string>> obj_taken = {
      {"plain", obj_vertices + "f 1 2 3\nf 1 3 4\n"},
      {"ignored_lines", "# c\nmtllib a.mtl\no x\n" + obj_vertices +
                            "vt 0 0\nvn 0 0 1\ng y\ns 1\nusemtl m\n#c\nf 1 2 3\nf 1 3 4\n"},
      {"corners", obj_vertices + "f 1/1 2/2 3/3\nf 1//1 3//3  4//4 \nf 1/2/3 2/3/4 3/4/1\n"},
      {"crlf_blanks", "v 0\t0 0\r\n\r\n  v 1 0 0\r\nv 1 1 0 \r\nv 0 1 0\r\nf 1 2 3\r\n"
                      "f 1/1/1 3/3/3 4/4/4\r\n"},
      {"faces_first", "f 1 2 3\n" + obj_vertices},
      {"quad", obj_vertices + "f 1 2 3 4\n"}};
  for (const auto& c : obj_taken)
    BOOST_CHECK_MESSAGE(
        check_plain_reader_against_CGAL(write_test_file(c.first + ".obj", c.second)),
        c.first << ".obj: declined by the fast path");
  const std::vector<std::pair<std::string, std::string>> obj_declined = {
      {"negative", obj_vertices + "f -4 -3 -2\n"},
      {"zero", obj_vertices + "f 0 1 2\n"},
      {"out_of_range", obj_vertices + "f 1 2 5\n"},
      {"tab_in_face", obj_vertices + "f 1\t2\t3\n"},
      {"cr_in_face", obj_vertices + "f 1\r2 3 4\n"},
      {"two_corners", obj_vertices + "f 1 2\nf 1 2 3\n"},
      {"four_coordinates", "v 0 0 0 1\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"},
      {"two_coordinates", "v 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"},
      {"trailing_comment", obj_vertices + "f 1 2 3 # c\n"},
      {"line", obj_vertices + "l 1 2\nf 1 2 3\n"},
      {"vp", obj_vertices + "vp 0.5\nf 1 2 3\n"},
      {"letters_in_corner", obj_vertices + "f 1a 2 3\n"},
      {"plus_sign", "v +0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"},
      {"no_face", obj_vertices},
      {"no_vertex", "f 1 2 3\n"}};
  for (const auto& c : obj_declined)
    BOOST_CHECK_MESSAGE(
        !check_plain_reader_against_CGAL(write_test_file(c.first + ".obj", c.second)),
        c.first << ".obj: taken by the fast path");
  // a declined file still loads (or fails) through CGAL: a comment is fine
  Mesh mesh;
  const IP::Validation_result r =
      load(write_test_file("comment_mesh.off", "OFF\n# a comment\n4 2 0\n" + square + faces), mesh);
  BOOST_CHECK_MESSAGE(r.ok() && num_faces(mesh) == 2, describe(r));
}

BOOST_AUTO_TEST_CASE(strict_mode_turns_repairs_into_errors) {
  IP::Validation_options strict;
  strict.strict = true;
  {
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_quad_disk.off", mesh, strict);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::NON_TRIANGLE_FACE, describe(r));
    BOOST_CHECK_MESSAGE(contains(r.message, "face 0 (vertices 0 1 4 3)") &&
                            contains(r.message, "4 non-triangle"),
                        describe(r));
    BOOST_CHECK_EQUAL(num_vertices(mesh), 0u);
  }
  {
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_isolated_vertex.obj", mesh, strict);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::ISOLATED_VERTEX, describe(r));
    BOOST_CHECK_MESSAGE(contains(r.message, "vertex 4 "), describe(r));
  }
  {
    // nothing to repair: strict changes nothing
    Mesh mesh;
    const IP::Validation_result r = load(good_dir + "ok_disk.ply", mesh, strict);
    BOOST_CHECK_MESSAGE(r.ok(), describe(r));
  }
}

BOOST_AUTO_TEST_CASE(allow_degenerate_faces_accepts_exact_degeneracies) {
  IP::Validation_options allow;
  allow.allow_degenerate_faces = true;
  for (const std::string file : {"degenerate_face.off", "zero_length_edge.off"}) {
    Mesh mesh;
    const IP::Validation_result r = load(bad_dir + file, mesh, allow);
    BOOST_CHECK_MESSAGE(r.ok(), file << ": " << describe(r));
    BOOST_CHECK_MESSAGE(r.notices.size() >= 1, file << ": " << describe(r));
  }
  // combinatorial degeneracy cannot be allowed
  Mesh mesh;
  const IP::Validation_result r = load(bad_dir + "repeated_vertex.off", mesh, allow);
  BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::DEGENERATE_FACE, describe(r));
}

// ---- the generic validator ------------------------------------------------------

BOOST_AUTO_TEST_CASE(generic_validator_on_three_mesh_types) {
  check_generic_validator<Mesh>("Surface_mesh<Epick>");
  check_generic_validator<Exact_mesh>("Surface_mesh<Epeck>");
  check_generic_validator<Polyhedron>("Polyhedron_3<Epick>");
}

BOOST_AUTO_TEST_CASE(generic_validator_non_finite_and_pinched_vertex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    Mesh mesh = to_mesh<Mesh>(grid_disk(false));
    mesh.point(Mesh::Vertex_index(3)) = Epick::Point_3(0, nan, 0);
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(mesh);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::NON_FINITE_COORDINATE &&
                            contains(r.message, "vertex 3 "),
                        describe(r));
  }
  {
    Polyhedron poly = to_mesh<Polyhedron>(grid_disk(false));
    auto v = std::next(vertices(poly).begin(), 5);
    put(get(CGAL::vertex_point, poly), *v,
        Epick::Point_3(std::numeric_limits<double>::infinity(), 0, 0));
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(poly);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::NON_FINITE_COORDINATE &&
                            contains(r.message, "vertex 5 "),
                        describe(r));
  }
  {
    // a bowtie pinched at vertex 4 (Surface_mesh can store it)
    Mesh mesh;
    std::vector<Mesh::Vertex_index> v;
    for (const auto& p : std::vector<std::array<double, 3>>{
             {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 3, 0}, {2, 2, 0}, {3, 2, 0}, {2, 3, 0}})
      v.push_back(mesh.add_vertex(Epick::Point_3(p[0], p[1], p[2])));
    mesh.add_face(v[0], v[1], v[4]);
    mesh.add_face(v[0], v[4], v[2]);
    mesh.add_face(v[4], v[5], v[3]);
    mesh.add_face(v[4], v[3], v[6]);
    BOOST_REQUIRE_EQUAL(num_faces(mesh), 4u);
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(mesh);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::NON_MANIFOLD_VERTEX &&
                            contains(r.message, "vertex 4 "),
                        describe(r));
  }
  {
    // the explicit vertex point map is the one that is checked
    Mesh mesh = to_mesh<Mesh>(collinear_face(true));
    auto other = mesh.add_property_map<Mesh::Vertex_index, Epick::Point_3>("v:other").first;
    for (Mesh::Vertex_index v : vertices(mesh))
      other[v] = mesh.point(v);
    BOOST_CHECK(IP::validate_disk_triangle_mesh(mesh).ok());
    other[Mesh::Vertex_index(2)] = Epick::Point_3(2, 0, 0);
    const IP::Validation_result r = IP::validate_disk_triangle_mesh(mesh, other);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::DEGENERATE_FACE, describe(r));
  }
}

// ---- the shared corpus (skipped when absent) -------------------------------------

namespace {

struct Manifest_row {
  std::size_t V = 0, F = 0;
  std::string notes;
};

std::map<std::string, Manifest_row> read_manifest(const fs::path& file) {
  std::map<std::string, Manifest_row> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t'))
      cols.push_back(col);
    if (cols.size() < 10) continue;
    Manifest_row row;
    row.V = std::stoul(cols[3]);
    row.F = std::stoul(cols[4]);
    row.notes = cols[9];
    rows[cols[0]] = row;
  }
  return rows;
}

bool have_corpus() {
  return fs::is_directory(IP_SHARED_MESHES);
}

} // namespace

// The corpus copies shipped in data/meshes/ (always present) and, when the
// shared corpus is there, a large one with slivers.
BOOST_AUTO_TEST_CASE(corpus_examples) {
  const std::string dir = std::string(IP_TEST_DATA) + "/meshes/";
  for (const std::string name : {"cgal_nefertiti.off", "cgal_alstom_test4_cc0.off",
                                 "instyx_cathead.off", "libigl_grid.off"}) {
    Mesh mesh;
    const IP::Validation_result r = load(dir + name, mesh);
    BOOST_CHECK_MESSAGE(r.ok() && r.notices.empty(), name << ": " << describe(r));
  }
  {
    // 200 exactly zero-area pole triangles; each has one edge whose endpoints
    // coincide, so the first failure found is ZERO_LENGTH_EDGE
    Mesh mesh;
    const IP::Validation_result r = load(dir + "trimesh_capsule.off", mesh);
    BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::ZERO_LENGTH_EDGE &&
                            contains(r.message, "200 zero-length edge(s)"),
                        describe(r));
    BOOST_CHECK_EQUAL(num_vertices(mesh), 5252u); // seam duplicates kept
    IP::Validation_options allow;
    allow.allow_degenerate_faces = true;
    const IP::Validation_result a = load(dir + "trimesh_capsule.off", mesh, allow);
    BOOST_CHECK_MESSAGE(a.ok(), describe(a));
    bool counted = false;
    for (const std::string& n : a.notices)
      counted = counted || contains(n, "200 degenerate face(s)");
    BOOST_CHECK_MESSAGE(counted, describe(a));
  }
  const std::string shared = std::string(IP_SHARED_MESHES) + "/bff_face.off";
  if (fs::exists(shared)) {
    Mesh mesh;
    const IP::Validation_result r = load(shared, mesh);
    BOOST_CHECK_MESSAGE(r.ok() && r.notices.empty(), "bff_face.off: " << describe(r));
    BOOST_CHECK_EQUAL(num_vertices(mesh), 17157u);
  } else {
    BOOST_TEST_MESSAGE("bff_face.off skipped: " << IP_SHARED_MESHES << " not found");
  }
}

// Every .off of the corpus: all load, except those whose MANIFEST notes list
// zero_area_faces (which must fail with a degeneracy and load when allowed).
// Skipped (reported as such) when the shared corpus is absent; select or
// exclude it with --run_test=@corpus / --run_test='!@corpus'.
BOOST_AUTO_TEST_CASE(corpus_all_meshes,
                     *boost::unit_test::label("corpus") *
                         boost::unit_test::precondition([](boost::unit_test::test_unit_id) {
                           return boost::test_tools::assertion_result(have_corpus());
                         })) {
  const fs::path meshes(IP_SHARED_MESHES);
  const std::map<std::string, Manifest_row> manifest =
      read_manifest(meshes.parent_path() / "MANIFEST.tsv");
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(meshes))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  BOOST_CHECK(!files.empty());
  const auto start = std::chrono::steady_clock::now();
  std::size_t rejected = 0;
  for (const fs::path& file : files) {
    const std::string key = "meshes/" + file.filename().string();
    const auto row = manifest.find(key);
    BOOST_CHECK_MESSAGE(row != manifest.end(), key << " is not in MANIFEST.tsv");
    const bool zero_area = row != manifest.end() && contains(row->second.notes, "zero_area_faces");
    Mesh mesh;
    const IP::Validation_result r = load(file.string(), mesh);
    if (zero_area) {
      ++rejected;
      BOOST_CHECK_MESSAGE(r.code == IP::Validation_code::ZERO_LENGTH_EDGE ||
                              r.code == IP::Validation_code::DEGENERATE_FACE,
                          key << ": " << describe(r));
      BOOST_TEST_MESSAGE("rejected as expected: " << key << ": " << describe(r));
      IP::Validation_options allow;
      allow.allow_degenerate_faces = true;
      const IP::Validation_result a = load(file.string(), mesh, allow);
      BOOST_CHECK_MESSAGE(a.ok(), key << " with allow_degenerate_faces: " << describe(a));
    } else {
      BOOST_CHECK_MESSAGE(r.ok(), key << ": " << describe(r));
      BOOST_CHECK_MESSAGE(r.notices.empty(), key << ": " << describe(r));
    }
    if (row != manifest.end() && (r.ok() || zero_area)) {
      BOOST_CHECK_EQUAL(num_vertices(mesh), row->second.V);
      BOOST_CHECK_EQUAL(num_faces(mesh), row->second.F);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BOOST_TEST_MESSAGE("corpus: " << files.size() << " files, " << rejected
                                << " rejected as expected, " << seconds << " s");
  // the fast OFF reader against CGAL's on every corpus file
  std::size_t taken = 0;
  for (const fs::path& file : files)
    taken += check_plain_reader_against_CGAL(file.string());
  BOOST_TEST_MESSAGE(
      "corpus: " << taken << " of " << files.size()
                 << " files taken by the fast OFF reader, each equal to CGAL's soup");
}
