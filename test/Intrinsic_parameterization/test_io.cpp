// Tests of the export writers (IO/): textured OBJ + MTL + checker PNG, the
// intrinsic OBJ + edge-length file and its reader, the SVG layout picture.
// The textured OBJ is also checked against the independent evaluator
// shared/tools/uv_energy.py when python3 with numpy is available.

#define BOOST_TEST_MODULE test_io
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/IO/checker_texture.h>
#include <CGAL/Intrinsic_parameterization/IO/read_intrinsic_obj.h>
#include <CGAL/Intrinsic_parameterization/IO/read_vertex_normals.h>
#include <CGAL/Intrinsic_parameterization/IO/write_intrinsic_obj.h>
#include <CGAL/Intrinsic_parameterization/IO/write_layout_svg.h>
#include <CGAL/Intrinsic_parameterization/IO/write_textured_obj.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#ifdef CGAL_IP_HAVE_PNG
#include <png.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace IO = CGAL::Intrinsic_parameterization::IO;
namespace fs = std::filesystem;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Point_2 Point_2;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex_index;
typedef Mesh::Property_map<Vertex_index, Point_2> Vertex_uv_map;

#ifndef IP_IO_TEST_OUTPUT
#define IP_IO_TEST_OUTPUT "test_io_output"
#endif
#ifndef IP_IO_UV_ENERGY_PY
#define IP_IO_UV_ENERGY_PY ""
#endif
#ifndef IP_IO_PYTHON3
#define IP_IO_PYTHON3 ""
#endif

namespace {

// A fresh, empty directory for one test case.
std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(IP_IO_TEST_OUTPUT) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// A 10 x 10 quad grid (a disk) on a curved surface, with a smooth non-trivial UV map.
Mesh grid_mesh(int n, Vertex_uv_map& uv) {
  Mesh m;
  std::vector<Vertex_index> vs;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      vs.push_back(m.add_vertex(Point_3(x, y, 0.2 * std::sin(2 * x) * std::cos(1.5 * y))));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vertex_index a = vs[j * (n + 1) + i], b = vs[j * (n + 1) + i + 1],
                         c = vs[(j + 1) * (n + 1) + i + 1], d = vs[(j + 1) * (n + 1) + i];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  uv = m.add_property_map<Vertex_index, Point_2>("v:uv", Point_2(0, 0)).first;
  for (Vertex_index v : m.vertices()) {
    const Point_3& p = m.point(v);
    put(uv, v,
        Point_2(p.x() + 0.1 * p.y() * p.y() + 0.05 * std::sin(3 * p.y()), p.y() + 0.07 * p.x()));
  }
  return m;
}

// Harmonic energy, 1/4 sum over triangles of cot(angle) |uv edge opposite|^2,
// computed from the mesh directly (independent of the evaluator's Jacobians).
double harmonic_energy(const Mesh& m, const Vertex_uv_map& uv) {
  double e = 0;
  for (auto f : m.faces()) {
    std::array<Point_3, 3> p;
    std::array<Point_2, 3> w;
    int k = 0;
    for (Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      p[k] = m.point(v);
      w[k] = get(uv, v);
      ++k;
    }
    for (int c = 0; c < 3; ++c) {
      const Point_3 &o = p[c], &a = p[(c + 1) % 3], &b = p[(c + 2) % 3];
      const K::Vector_3 ea = a - o, eb = b - o;
      const double cot = (ea * eb) / std::sqrt(CGAL::cross_product(ea, eb).squared_length());
      const K::Vector_2 d = w[(c + 2) % 3] - w[(c + 1) % 3];
      e += 0.25 * cot * d.squared_length();
    }
  }
  return e;
}

struct Parsed_obj {
  std::vector<std::string> non_geometry; // mtllib/usemtl/... lines
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<double, 2>> vt;
  std::vector<std::array<std::size_t, 3>> f;
  bool corners_are_a_slash_a = true;
};

// A parser written for the test, independent of read_intrinsic_obj.h.
Parsed_obj parse_obj(const std::string& path) {
  Parsed_obj r;
  std::istringstream in(slurp(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "v") {
      std::array<double, 3> p;
      ls >> p[0] >> p[1] >> p[2];
      r.v.push_back(p);
    } else if (key == "vt") {
      std::array<double, 2> p;
      ls >> p[0] >> p[1];
      r.vt.push_back(p);
    } else if (key == "f") {
      std::array<std::size_t, 3> t;
      std::string c;
      for (int k = 0; k < 3; ++k) {
        ls >> c;
        const std::size_t slash = c.find('/');
        t[k] = std::stoul(c.substr(0, slash)) - 1;
        if (slash == std::string::npos || c.substr(slash + 1) != c.substr(0, slash))
          r.corners_are_a_slash_a = false;
      }
      if (ls >> c) r.corners_are_a_slash_a = false; // more than 3 corners
      r.f.push_back(t);
    } else if (!key.empty() && key[0] != '#') {
      r.non_geometry.push_back(line);
    }
  }
  return r;
}

bool python_with_numpy() {
  const std::string py = IP_IO_PYTHON3, script = IP_IO_UV_ENERGY_PY;
  if (py.empty() || script.empty() || !fs::exists(py) || !fs::exists(script)) return false;
  const std::string cmd = "'" + py + "' -c 'import numpy' > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// Value of "key": number in a one-line JSON object, NaN if absent.
double json_number(const std::string& json, const std::string& key) {
  const std::string pat = "\"" + key + "\":";
  const std::size_t at = json.find(pat);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(json.c_str() + at + pat.size(), nullptr);
}

// Checks tag nesting of an XML-ish document: every <x ...> closed by </x>,
// self-closing tags, comments and declarations skipped. Returns the number of
// elements, or -1 if unbalanced.
long balanced_elements(const std::string& s) {
  std::vector<std::string> stack;
  long count = 0;
  std::size_t k = 0;
  while ((k = s.find('<', k)) != std::string::npos) {
    if (s.compare(k, 4, "<!--") == 0) {
      k = s.find("-->", k);
      if (k == std::string::npos) return -1;
      continue;
    }
    const std::size_t end = s.find('>', k);
    if (end == std::string::npos) return -1;
    const std::string tag = s.substr(k + 1, end - k - 1);
    k = end + 1;
    if (tag.empty()) return -1;
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return -1;
      stack.pop_back();
      continue;
    }
    ++count;
    if (tag.back() == '/') continue;
    stack.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
  }
  return stack.empty() ? count : -1;
}

#ifdef CGAL_IP_HAVE_PNG
// Reads an 8-bit RGB PNG with libpng's simplified API.
bool read_png_rgb(const std::string& path, int& w, int& h, std::vector<unsigned char>& rgb,
                  bool& file_is_rgb8) {
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  file_is_rgb8 = image.format == PNG_FORMAT_RGB;
  image.format = PNG_FORMAT_RGB;
  w = int(image.width);
  h = int(image.height);
  rgb.assign(PNG_IMAGE_SIZE(image), 0);
  const bool ok = png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr) != 0;
  png_image_free(&image);
  return ok;
}
#endif

} // namespace

BOOST_AUTO_TEST_CASE(textured_obj_round_trip) {
  Vertex_uv_map uv;
  const Mesh m = grid_mesh(10, uv);
  const std::string dir = fresh_dir("textured");
  std::string error;
  BOOST_REQUIRE_MESSAGE(
      IO::write_textured_obj(dir, m, uv, error) ||
          (!IO::checker_png_supported() && error.find("built without libpng") != std::string::npos),
      error);
  const Parsed_obj obj = parse_obj(dir + "/uv.obj");
  BOOST_CHECK_EQUAL(obj.v.size(), m.number_of_vertices());
  BOOST_CHECK_EQUAL(obj.vt.size(), m.number_of_vertices());
  BOOST_CHECK_EQUAL(obj.f.size(), m.number_of_faces());
  BOOST_CHECK(obj.corners_are_a_slash_a);
  BOOST_REQUIRE_GE(obj.non_geometry.size(), 2u);
  BOOST_CHECK_EQUAL(obj.non_geometry[0], "mtllib uv.mtl");
  BOOST_CHECK_EQUAL(obj.non_geometry[1], "usemtl checker");
  std::size_t k = 0, mismatches = 0;
  for (Vertex_index v : m.vertices()) {
    const Point_3& p = m.point(v);
    const Point_2 w = get(uv, v);
    if (!same_bits(obj.v[k][0], p.x()) || !same_bits(obj.v[k][1], p.y()) ||
        !same_bits(obj.v[k][2], p.z()) || !same_bits(obj.vt[k][0], w.x()) ||
        !same_bits(obj.vt[k][1], w.y()))
      ++mismatches;
    ++k;
  }
  BOOST_CHECK_EQUAL(mismatches, 0u);
  k = 0;
  mismatches = 0;
  for (auto f : m.faces()) {
    int c = 0;
    for (Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
      if (obj.f[k][c++] != std::size_t(v)) ++mismatches; // no removed vertices: index = order
    ++k;
  }
  BOOST_CHECK_EQUAL(mismatches, 0u);

  // the library's own reader agrees
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<std::size_t, 3>> faces;
  BOOST_REQUIRE_MESSAGE(IO::read_obj_with_uvs(dir + "/uv.obj", points, uvs, faces, error), error);
  BOOST_CHECK(points == obj.v);
  BOOST_CHECK(uvs == obj.vt);
  BOOST_CHECK(faces == obj.f);
}

BOOST_AUTO_TEST_CASE(textured_obj_with_removed_vertex) {
  // garbage in the Surface_mesh: indices must be renumbered densely
  Vertex_uv_map uv;
  Mesh m = grid_mesh(3, uv);
  Mesh::Vertex_index extra = m.add_vertex(Point_3(5, 5, 5));
  put(uv, extra, Point_2(std::nan(""), 0)); // would fail if written
  m.remove_vertex(extra);
  m.remove_face(*m.faces().begin());
  const std::string dir = fresh_dir("textured_garbage");
  std::string error;
  BOOST_REQUIRE_MESSAGE(IO::write_textured_obj(dir, m, uv, error, "g", false), error);
  const Parsed_obj obj = parse_obj(dir + "/g.obj");
  BOOST_CHECK_EQUAL(obj.v.size(), m.number_of_vertices());
  BOOST_CHECK_EQUAL(obj.f.size(), m.number_of_faces());
  for (const auto& t : obj.f)
    for (std::size_t i : t)
      BOOST_CHECK_LT(i, obj.v.size());
  BOOST_CHECK(!fs::exists(dir + "/checker.png"));
  BOOST_CHECK(slurp(dir + "/g.mtl").find("map_Kd checker.png") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(textured_obj_against_uv_energy_py) {
  Vertex_uv_map uv;
  const Mesh m = grid_mesh(10, uv);
  const std::string dir = fresh_dir("evaluator");
  std::string error;
  BOOST_REQUIRE_MESSAGE(IO::write_textured_obj(dir, m, uv, error, "uv", false), error);
  if (!python_with_numpy()) {
    BOOST_TEST_MESSAGE("skipped: python3 with numpy or uv_energy.py not available ('"
                       << IP_IO_PYTHON3 << "', '" << IP_IO_UV_ENERGY_PY << "')");
    return;
  }
  const std::string out = dir + "/energy.json";
  const std::string cmd = "'" + std::string(IP_IO_PYTHON3) + "' '" + IP_IO_UV_ENERGY_PY + "' '" +
                          dir + "/uv.obj' > '" + out + "'";
  BOOST_REQUIRE_EQUAL(std::system(cmd.c_str()), 0);
  const std::string json = slurp(out);
  const double h_py = json_number(json, "harmonic");
  const double h_cpp = harmonic_energy(m, uv);
  BOOST_TEST_MESSAGE("harmonic: uv_energy.py " << h_py << ", C++ " << h_cpp);
  BOOST_REQUIRE(std::isfinite(h_py));
  BOOST_CHECK_LE(std::abs(h_py - h_cpp), 1e-9 * std::abs(h_cpp));
  BOOST_CHECK_EQUAL(json_number(json, "faces"), double(m.number_of_faces()));
  BOOST_CHECK_EQUAL(json_number(json, "inverted"), 0.0);
}

BOOST_AUTO_TEST_CASE(textured_obj_mtl_and_png) {
  Vertex_uv_map uv;
  const Mesh m = grid_mesh(4, uv);
  const std::string dir = fresh_dir("mtl_png");
  std::string error;
  const bool ok = IO::write_textured_obj(dir, m, uv, error);
  const std::string mtl = slurp(dir + "/uv.mtl");
  BOOST_CHECK(mtl.find("newmtl checker\n") != std::string::npos);
  BOOST_CHECK(mtl.find("\nKd 1 1 1\n") != std::string::npos);
  BOOST_CHECK(mtl.find("\nmap_Kd checker.png\n") != std::string::npos);
  if (!IO::checker_png_supported()) {
    BOOST_CHECK(!ok);
    BOOST_CHECK(error.find("built without libpng") != std::string::npos);
    BOOST_TEST_MESSAGE("built without libpng: PNG checks skipped");
    return;
  }
  BOOST_REQUIRE_MESSAGE(ok, error);
  BOOST_REQUIRE(fs::exists(dir + "/checker.png"));
  const std::string png = slurp(dir + "/checker.png");
  BOOST_REQUIRE_GE(png.size(), 8u);
  BOOST_CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0);
#ifdef CGAL_IP_HAVE_PNG
  int w = 0, h = 0;
  bool rgb8 = false;
  std::vector<unsigned char> rgb;
  BOOST_REQUIRE(read_png_rgb(dir + "/checker.png", w, h, rgb, rgb8));
  BOOST_CHECK_EQUAL(w, 1024);
  BOOST_CHECK_EQUAL(h, 1024);
  BOOST_CHECK(rgb8);
#endif
}

BOOST_AUTO_TEST_CASE(checker_png_content) {
  const std::string dir = fresh_dir("checker");
  std::string error;
  // bad arguments are errors, not crashes
  BOOST_CHECK(!IO::write_checker_png(dir + "/a.png", 4, 2, &error));
  BOOST_CHECK(error.find("size_px") != std::string::npos);
  BOOST_CHECK(!IO::write_checker_png(dir + "/a.png", 64, 0, &error));
  BOOST_CHECK(!IO::write_checker_png(dir + "/no/such/dir/a.png", 64, 4, &error));
  BOOST_CHECK(!IO::write_checker_png(dir + "/a.png", 4, 4)); // null error pointer
  if (!IO::checker_png_supported()) {
    BOOST_CHECK(error.find("built without libpng") != std::string::npos);
    return;
  }
  BOOST_CHECK(error.find("cannot open") != std::string::npos);
  const std::string path = dir + "/checker_256.png";
  BOOST_REQUIRE_MESSAGE(IO::write_checker_png(path, 256, 8, &error), error);
#ifdef CGAL_IP_HAVE_PNG
  int w = 0, h = 0;
  bool rgb8 = false;
  std::vector<unsigned char> rgb;
  BOOST_REQUIRE(read_png_rgb(path, w, h, rgb, rgb8));
  BOOST_CHECK_EQUAL(w, 256);
  BOOST_CHECK_EQUAL(h, 256);
  BOOST_CHECK(rgb8);
  BOOST_CHECK(rgb == IO::internal::checker_texture_rgb(256, 8));
  // orientation: square (u, v) = (0, 0) is at the bottom left and blue, (1, 1) at the
  // top right and yellow; (1, 0) red
  auto pixel = [&](int row, int col) {
    const unsigned char* p = &rgb[(std::size_t(row) * 256 + col) * 3];
    return std::array<int, 3>{{p[0], p[1], p[2]}};
  };
  BOOST_CHECK((pixel(256 - 16, 16) == std::array<int, 3>{{52, 101, 164}}));
  BOOST_CHECK((pixel(16, 256 - 16) == std::array<int, 3>{{220, 170, 0}}));
  BOOST_CHECK((pixel(256 - 16, 256 - 16) == std::array<int, 3>{{242, 242, 242}})); // (7, 0) light
  const auto red_ish = pixel(256 - 16, 256 - 16 - 32);                             // (6, 0) tinted
  BOOST_CHECK(red_ish[0] > 150 && red_ish[1] < 40 && red_ish[2] < 60);
  // the light square (1, 0) has its notch at its low-u, low-v corner only
  BOOST_CHECK((pixel(256 - 4, 32 + 4) != std::array<int, 3>{{242, 242, 242}}));
  BOOST_CHECK((pixel(256 - 28, 32 + 28) == std::array<int, 3>{{242, 242, 242}}));
  BOOST_CHECK((pixel(256 - 4, 64 - 4) == std::array<int, 3>{{242, 242, 242}}));
  // grid lines at the square boundaries
  BOOST_CHECK((pixel(256 - 16, 31) == std::array<int, 3>{{40, 40, 40}}));
  BOOST_CHECK((pixel(256 - 16, 32) == std::array<int, 3>{{40, 40, 40}}));
  BOOST_CHECK((pixel(256 - 16, 33) != std::array<int, 3>{{40, 40, 40}}));
#endif
}

BOOST_AUTO_TEST_CASE(textured_obj_uv_scale_for_texture) {
  Vertex_uv_map uv;
  const Mesh m = grid_mesh(6, uv);
  const std::string dir = fresh_dir("scaled");
  IO::Textured_obj_options options;
  options.write_texture = false;
  options.uv_scale_for_texture = true;
  std::string error;
  BOOST_REQUIRE_MESSAGE(IO::write_textured_obj(dir, m, uv, error, options), error);
  const Parsed_obj obj = parse_obj(dir + "/uv.obj");
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& t : obj.vt)
    for (int c = 0; c < 2; ++c) {
      lo[c] = std::min(lo[c], t[c]);
      hi[c] = std::max(hi[c], t[c]);
    }
  BOOST_CHECK_EQUAL(lo[0], 0.0);
  BOOST_CHECK_EQUAL(lo[1], 0.0);
  BOOST_CHECK_CLOSE(std::max(hi[0], hi[1]), 1.0, 1e-12);
  BOOST_CHECK_LE(std::min(hi[0], hi[1]), 1.0);
  // a similarity: one scale for u and v
  std::vector<Point_2> raw;
  for (Vertex_index v : m.vertices())
    raw.push_back(get(uv, v));
  const double s = (obj.vt.back()[0] - obj.vt.front()[0]) / (raw.back().x() - raw.front().x());
  for (std::size_t k = 1; k < raw.size(); ++k) {
    BOOST_CHECK_SMALL((obj.vt[k][0] - obj.vt[0][0]) - s * (raw[k].x() - raw[0].x()), 1e-12);
    BOOST_CHECK_SMALL((obj.vt[k][1] - obj.vt[0][1]) - s * (raw[k].y() - raw[0].y()), 1e-12);
  }
  BOOST_CHECK(slurp(dir + "/uv.obj").find("uv_scale_for_texture") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(textured_obj_errors) {
  Vertex_uv_map uv;
  Mesh m = grid_mesh(3, uv);
  std::string error;
  // missing directory: an error naming the file, no crash
  BOOST_CHECK(!IO::write_textured_obj("/nonexistent_ip_io_dir/sub", m, uv, error));
  BOOST_CHECK(error.find("/nonexistent_ip_io_dir/sub/uv.obj") != std::string::npos);
  BOOST_TEST_MESSAGE(error);
  // NaN UV: an error naming the vertex, and no file written
  const std::string dir = fresh_dir("nan_uv");
  put(uv, Vertex_index(7), Point_2(0.5, std::numeric_limits<double>::quiet_NaN()));
  BOOST_CHECK(!IO::write_textured_obj(dir, m, uv, error));
  BOOST_CHECK(error.find("vertex 7") != std::string::npos);
  BOOST_CHECK(error.find("UV") != std::string::npos);
  BOOST_TEST_MESSAGE(error);
  BOOST_CHECK(!fs::exists(dir + "/uv.obj"));
  // bad texture options are rejected before anything is written
  IO::Textured_obj_options bad_texture;
  bad_texture.checker_squares = 0;
  BOOST_CHECK(!IO::write_textured_obj(dir, m, uv, error, bad_texture));
  BOOST_CHECK(error.find("checker_squares") != std::string::npos);
  BOOST_CHECK(!fs::exists(dir + "/uv.obj"));
  // NaN / infinite position
  put(uv, Vertex_index(7), Point_2(0.5, 0.5));
  m.point(Vertex_index(2)) = Point_3(0, std::numeric_limits<double>::infinity(), 0);
  BOOST_CHECK(!IO::write_textured_obj(dir, m, uv, error));
  BOOST_CHECK(error.find("vertex 2") != std::string::npos);
  BOOST_CHECK(error.find("position") != std::string::npos);
}

namespace {

struct Intrinsic_data {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<std::tuple<std::size_t, std::size_t, double>> lengths;
};

// Grid connectivity with some diagonals flipped, hard doubles everywhere
// (wide exponents, subnormals, negative zero), edges in random order/orientation.
Intrinsic_data random_intrinsic(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> expo(-60, 60);
  auto hard = [&]() { return std::ldexp(unit(rng), expo(rng)); };
  Intrinsic_data d;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      d.points.push_back({{i + 0.1 * unit(rng), j + 0.1 * unit(rng), hard()}});
      d.uvs.push_back({{hard(), hard()}});
    }
  d.points[0][2] = -0.0;
  d.points[1][2] = 5e-324;
  d.uvs[2][0] = -0.0;
  d.uvs[3][1] = std::numeric_limits<double>::denorm_min() * 12345;
  d.uvs[4][0] = std::numeric_limits<double>::max();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, e = a + n + 1;
      if ((i * 7 + j * 3) % 4 == 0) {
        d.faces.push_back({{a, b, e}});
        d.faces.push_back({{b, c, e}});
      } else {
        d.faces.push_back({{a, b, c}});
        d.faces.push_back({{a, c, e}});
      }
    }
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const auto& t : d.faces)
    for (int c = 0; c < 3; ++c)
      edges.emplace_back(std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::shuffle(edges.begin(), edges.end(), rng);
  std::lognormal_distribution<double> len(0.0, 1.0);
  for (const auto& e : edges) {
    const bool swap = (rng() & 1) != 0;
    d.lengths.emplace_back(swap ? e.second : e.first, swap ? e.first : e.second, len(rng));
  }
  std::get<2>(d.lengths[0]) = 1e-300;
  std::get<2>(d.lengths[1]) = 0.1;
  return d;
}

bool same_bits(const Intrinsic_data& a, const Intrinsic_data& b) {
  if (a.points.size() != b.points.size() || a.uvs.size() != b.uvs.size() || a.faces != b.faces ||
      a.lengths.size() != b.lengths.size())
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (!same_bits(a.points[i][c], b.points[i][c])) return false;
  for (std::size_t i = 0; i < a.uvs.size(); ++i)
    for (int c = 0; c < 2; ++c)
      if (!same_bits(a.uvs[i][c], b.uvs[i][c])) return false;
  for (std::size_t i = 0; i < a.lengths.size(); ++i)
    if (std::get<0>(a.lengths[i]) != std::get<0>(b.lengths[i]) ||
        std::get<1>(a.lengths[i]) != std::get<1>(b.lengths[i]) ||
        !same_bits(std::get<2>(a.lengths[i]), std::get<2>(b.lengths[i])))
      return false;
  return true;
}

bool write(const Intrinsic_data& d, const std::string& obj, const std::string& len,
           std::string& error) {
  return IO::write_intrinsic_obj(obj, len, d.points, d.uvs, d.faces, d.lengths, error);
}

bool read(Intrinsic_data& d, const std::string& obj, const std::string& len, std::string& error) {
  return IO::read_intrinsic_obj(obj, len, d.points, d.uvs, d.faces, d.lengths, error);
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> r;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line))
    r.push_back(line);
  return r;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::binary);
  for (const auto& l : lines)
    out << l << '\n';
}

} // namespace

BOOST_AUTO_TEST_CASE(intrinsic_obj_round_trip) {
  const std::string dir = fresh_dir("intrinsic");
  const std::string obj = dir + "/intrinsic.obj", len = dir + "/intrinsic.lengths";
  const Intrinsic_data d = random_intrinsic(12, 42);
  std::string error;
  BOOST_REQUIRE_MESSAGE(write(d, obj, len, error), error);
  const std::string text = slurp(obj);
  BOOST_CHECK(text.find("# intrinsic triangulation: faces are intrinsic, their 3D edge lengths "
                        "are in intrinsic.lengths\n") == 0);
  Intrinsic_data r;
  BOOST_REQUIRE_MESSAGE(read(r, obj, len, error), error);
  BOOST_CHECK(same_bits(d, r));
  // without UVs
  Intrinsic_data d2 = d;
  d2.uvs.clear();
  BOOST_REQUIRE_MESSAGE(write(d2, obj, len, error), error);
  BOOST_REQUIRE_MESSAGE(read(r, obj, len, error), error);
  BOOST_CHECK(r.uvs.empty());
  BOOST_CHECK(same_bits(d2, r));
  // CRLF line ends are accepted
  {
    std::string crlf;
    for (const auto& l : lines_of(slurp(len)))
      crlf += l + "\r\n";
    std::ofstream(len, std::ios::binary) << crlf;
    BOOST_REQUIRE_MESSAGE(read(r, obj, len, error), error);
    BOOST_CHECK(same_bits(d2, r));
  }
}

BOOST_AUTO_TEST_CASE(intrinsic_obj_writer_errors) {
  const std::string dir = fresh_dir("intrinsic_writer_errors");
  const std::string obj = dir + "/i.obj", len = dir + "/i.lengths";
  const Intrinsic_data good = random_intrinsic(3, 1);
  std::string error;
  auto expect = [&](const Intrinsic_data& d, const std::string& what) {
    BOOST_CHECK(!write(d, obj, len, error));
    BOOST_CHECK_MESSAGE(error.find(what) != std::string::npos, error + " (expected: " + what + ")");
  };
  Intrinsic_data d = good;
  d.uvs[5][1] = std::nan("");
  expect(d, "vertex 5 has a non-finite UV");
  d = good;
  d.points[6][0] = -std::numeric_limits<double>::infinity();
  expect(d, "vertex 6 has a non-finite position");
  d = good;
  d.faces[2][1] = 1000;
  expect(d, "face 2");
  d = good;
  std::get<2>(d.lengths[3]) = 0;
  expect(d, "edge 3");
  d = good;
  d.lengths.pop_back();
  expect(d, "has no length");
  d = good;
  d.lengths.push_back(d.lengths[0]);
  expect(d, "both join");
  d = good;
  d.uvs.pop_back();
  expect(d, "UVs for");
  BOOST_CHECK(!fs::exists(obj));
  BOOST_CHECK(!write(good, dir + "/missing/i.obj", len, error));
  BOOST_CHECK(error.find("missing/i.obj") != std::string::npos);
}

// check_intrinsic_edges() names the issue a plain reference finds first:
// the first duplicate in (edge, position) order, else the first face edge
// without a length in face order, else the first listed edge in no face.
BOOST_AUTO_TEST_CASE(intrinsic_edge_check_against_a_reference) {
  typedef std::tuple<std::size_t, std::size_t, double> Edge;
  typedef IO::internal::Intrinsic_edge_issue Issue;
  auto reference = [](const std::vector<std::array<std::size_t, 3>>& faces,
                      const std::vector<Edge>& edges) {
    typedef std::pair<std::size_t, std::size_t> Key;
    auto key = [](std::size_t a, std::size_t b) { return a < b ? Key(a, b) : Key(b, a); };
    std::map<Key, std::vector<std::size_t>> at;
    for (std::size_t e = 0; e < edges.size(); ++e)
      at[key(std::get<0>(edges[e]), std::get<1>(edges[e]))].push_back(e);
    Issue r;
    for (const auto& kv : at)
      if (kv.second.size() > 1) {
        r.kind = Issue::Duplicate_edge;
        r.item = kv.second[1];
        r.other = kv.second[0];
        r.i = kv.first.first;
        r.j = kv.first.second;
        return r;
      }
    std::vector<char> used(edges.size(), 0);
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int c = 0; c < 3; ++c) {
        const auto it = at.find(key(faces[f][c], faces[f][(c + 1) % 3]));
        if (it == at.end()) {
          r.kind = Issue::Face_edge_without_length;
          r.item = f;
          r.i = faces[f][c];
          r.j = faces[f][(c + 1) % 3];
          return r;
        }
        used[it->second[0]] = 1;
      }
    for (std::size_t e = 0; e < edges.size(); ++e)
      if (!used[e]) {
        r.kind = Issue::Edge_not_in_faces;
        r.item = e;
        r.i = std::get<0>(edges[e]);
        r.j = std::get<1>(edges[e]);
        return r;
      }
    return r;
  };
  std::mt19937 rng(11);
  std::size_t kinds[4] = {0, 0, 0, 0};
  for (int round = 0; round < 2000; ++round) {
    // a strip of triangles over n vertices, its edges shuffled, then damaged
    const std::size_t n = 4 + rng() % 30;
    std::vector<std::array<std::size_t, 3>> faces;
    std::vector<Edge> edges;
    for (std::size_t v = 0; v + 2 < n; ++v)
      faces.push_back({v, v + 1, v + 2});
    for (std::size_t v = 0; v + 1 < n; ++v)
      edges.emplace_back(v, v + 1, 1.0);
    for (std::size_t v = 0; v + 2 < n; ++v)
      edges.emplace_back(v + 2, v, 1.0); // (either direction)
    std::shuffle(edges.begin(), edges.end(), rng);
    switch (rng() % 4) {
    case 1: // a duplicate, possibly reversed
      edges.push_back(edges[rng() % edges.size()]);
      if (rng() % 2) std::swap(std::get<0>(edges.back()), std::get<1>(edges.back()));
      std::swap(edges.back(), edges[rng() % edges.size()]);
      break;
    case 2: // a missing edge
      edges.erase(edges.begin() + std::ptrdiff_t(rng() % edges.size()));
      break;
    case 3: // an extra edge
      edges.emplace_back(0, n - 1, 2.0);
      std::swap(edges.back(), edges[rng() % edges.size()]);
      break;
    }
    const Issue a = IO::internal::check_intrinsic_edges(faces, edges);
    const Issue b = reference(faces, edges);
    ++kinds[a.kind];
    BOOST_TEST_REQUIRE((a.kind == b.kind && a.item == b.item && a.i == b.i && a.j == b.j &&
                        (a.kind != Issue::Duplicate_edge || a.other == b.other)),
                       "round " << round);
  }
  for (std::size_t k : kinds)
    BOOST_TEST(k > 100u); // every outcome occurs
}

BOOST_AUTO_TEST_CASE(intrinsic_obj_malformed_input) {
  const std::string dir = fresh_dir("intrinsic_malformed");
  const std::string obj = dir + "/m.obj", len = dir + "/m.lengths", bad = dir + "/bad.lengths";
  const Intrinsic_data d = random_intrinsic(4, 7);
  std::string error;
  BOOST_REQUIRE_MESSAGE(write(d, obj, len, error), error);
  const std::vector<std::string> lines = lines_of(slurp(len));
  std::size_t first_data = 0; // 0-based index of the first data line
  while (lines[first_data][0] == '#')
    ++first_data;
  const std::size_t target = first_data + 3; // 1-based line number target + 1
  const std::string at = bad + ":" + std::to_string(target + 1) + ":";
  Intrinsic_data r;
  auto expect = [&](const std::string& replacement, const std::string& what) {
    std::vector<std::string> l = lines;
    l[target] = replacement;
    write_lines(bad, l);
    BOOST_CHECK(!read(r, obj, bad, error));
    BOOST_CHECK_MESSAGE(error.find(at) == 0 && error.find(what) != std::string::npos,
                        "'" + replacement + "' gave: " + error);
  };
  expect("3 x 1.0", "non-negative integers");
  expect("-3 1 1.0", "non-negative integers");
  expect("0 1", "expected 'i j length'");
  expect("0 1 2 3", "expected 'i j length'");
  expect("0 1 -2", "not finite and positive");
  expect("0 1 nan", "not finite and positive");
  expect("0 1 inf", "not finite and positive");
  expect("0 1 1.5abc", "is not a number");
  expect("0 99999 1", "out of range");
  expect("2 2 1", "to itself");
  {
    // duplicate of an earlier edge: the message names both lines
    const auto& e = d.lengths[0];
    expect(std::to_string(std::get<1>(e)) + " " + std::to_string(std::get<0>(e)) + " 1",
           "already listed on line " + std::to_string(first_data + 1));
  }
  {
    // an extra edge that no face has (vertices 0 and the last one are far apart)
    std::vector<std::string> l = lines;
    l.insert(l.begin() + long(target), "0 " + std::to_string(d.points.size() - 1) + " 1");
    write_lines(bad, l);
    BOOST_CHECK(!read(r, obj, bad, error));
    BOOST_CHECK_MESSAGE(
        error.find(at) == 0 && error.find("not an edge of any face") != std::string::npos, error);
  }
  {
    // a face edge without length
    std::vector<std::string> l = lines;
    l.erase(l.begin() + long(target));
    write_lines(bad, l);
    BOOST_CHECK(!read(r, obj, bad, error));
    BOOST_CHECK_MESSAGE(error.find("no length for edge") != std::string::npos, error);
  }
  // malformed OBJ lines
  const std::vector<std::string> obj_lines = lines_of(slurp(obj));
  std::size_t f_line = 0;
  while (obj_lines[f_line].compare(0, 2, "f ") != 0)
    ++f_line;
  auto expect_obj = [&](std::size_t line, const std::string& replacement, const std::string& what) {
    std::vector<std::string> l = obj_lines;
    l[line] = replacement;
    const std::string bad_obj = dir + "/bad.obj";
    write_lines(bad_obj, l);
    BOOST_CHECK(!read(r, bad_obj, len, error));
    const std::string where = bad_obj + ":" + std::to_string(line + 1) + ":";
    BOOST_CHECK_MESSAGE(error.find(where) == 0 && error.find(what) != std::string::npos,
                        "'" + replacement + "' gave: " + error);
  };
  expect_obj(f_line, "f 1/1 2/2 3/3 4/4", "only triangles");
  expect_obj(f_line, "f 1/2 2/2 3/3", "texture index different");
  expect_obj(f_line, "f 1/1 2/2 x/3", "bad vertex index");
  expect_obj(f_line, "f 1/1 1/1 2/2", "repeats a vertex");
  expect_obj(f_line, "f 1/1 2/2 3/-100000", "bad texture index");
  expect_obj(f_line, "f 1/1 2/2 100000/100000", "out of range");
  expect_obj(f_line, "f 1/1 2/2 3", "some face corners");
  expect_obj(f_line - 1, "vt 0.5 zz", "is not a number");
  expect_obj(3, "v 0 nan 0", "non-finite");
  BOOST_CHECK(!read(r, dir + "/none.obj", len, error));
  BOOST_CHECK(error.find("cannot open") != std::string::npos);
}

namespace {

// A jittered n x n grid layout with 2 n^2 faces, per-face scalars (some
// non-finite) and a few input-edge polylines.
void random_layout(int n, unsigned seed, std::vector<std::array<double, 2>>& uvs,
                   std::vector<std::array<std::size_t, 3>>& faces, std::vector<double>& scalar,
                   std::vector<std::vector<std::array<double, 2>>>& lines) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::lognormal_distribution<double> logn(0.0, 0.5);
  uvs.clear();
  faces.clear();
  scalar.clear();
  lines.clear();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      uvs.push_back({{(i + jitter(rng)) / n, (j + jitter(rng)) / n}});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, e = a + n + 1;
      faces.push_back({{a, b, c}});
      faces.push_back({{a, c, e}});
    }
  for (std::size_t f = 0; f < faces.size(); ++f)
    scalar.push_back(f % 997 == 5 ? std::numeric_limits<double>::quiet_NaN() : 1 + logn(rng));
  scalar[1] = std::numeric_limits<double>::infinity();
  scalar[2] = 1e6; // an outlier, clamped
  for (int k = 0; k < n; k += 3) {
    std::vector<std::array<double, 2>> line;
    for (int s = 0; s <= 4 * n; ++s) {
      const double t = double(s) / (4 * n);
      line.push_back({{t, (k + 0.5 + 0.3 * std::sin(7 * t)) / n}});
    }
    lines.push_back(line);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(svg_layout_small) {
  const std::string dir = fresh_dir("svg");
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<double> scalar;
  std::vector<std::vector<std::array<double, 2>>> lines;
  random_layout(10, 3, uvs, faces, scalar, lines);
  std::string error;
  const std::string path = dir + "/layout.svg";
  IO::Svg_layout_options options;
  options.colormap_label = "symmetric Dirichlet <D>";
  BOOST_REQUIRE_MESSAGE(IO::write_layout_svg(path, uvs, faces, scalar, lines, error, options),
                        error);
  const std::string svg = slurp(path);
  BOOST_CHECK(svg.compare(0, 4, "<svg") == 0);
  BOOST_CHECK_GT(balanced_elements(svg), 10);
  BOOST_CHECK(svg.find("id=\"legend\"") != std::string::npos);
  BOOST_CHECK(svg.find("id=\"colorbar\"") != std::string::npos);
  BOOST_CHECK(svg.find("symmetric Dirichlet &lt;D&gt;") != std::string::npos);
  BOOST_CHECK(svg.find("non-finite: 2 faces") != std::string::npos); // NaN at 5, inf at 1
  BOOST_CHECK(svg.find("intrinsic edges (") != std::string::npos);
  BOOST_CHECK(svg.find("input edges (4)") != std::string::npos);
  BOOST_CHECK(svg.find("full range") != std::string::npos);
  BOOST_CHECK(svg.find("1e+06") != std::string::npos); // max in the full range
  BOOST_CHECK(svg.find("#d62728") != std::string::npos);
  BOOST_CHECK(svg.find("#1f77b4") != std::string::npos);
  // an edge shared by two faces is drawn once: count subpaths of the edge path
  const std::size_t at = svg.find("id=\"intrinsic_edges\"");
  BOOST_REQUIRE(at != std::string::npos);
  const std::size_t d0 = svg.find(" d=\"", at) + 4, d1 = svg.find('"', d0);
  const long n_moves = long(std::count(svg.begin() + long(d0), svg.begin() + long(d1), 'M'));
  BOOST_CHECK_EQUAL(n_moves, 3 * 10 * 10 + 2 * 10); // edges of a 10 x 10 triangulated grid
  // no per-face elements: one path per bin at most
  BOOST_CHECK_LE(std::count(svg.begin(), svg.end(), '\n'), 200);

  if (python_with_numpy()) {
    const std::string cmd =
        "'" + std::string(IP_IO_PYTHON3) +
        "' -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' '" + path + "'";
    BOOST_CHECK_EQUAL(std::system(cmd.c_str()), 0);
  }

  // no scalar, no input edges, degenerate (single point) layout: still valid
  std::vector<std::array<double, 2>> same(3, {{0.25, 0.25}});
  BOOST_REQUIRE_MESSAGE(
      IO::write_layout_svg(dir + "/degenerate.svg", same, {{{0, 1, 2}}}, {}, {}, error), error);
  const std::string svg2 = slurp(dir + "/degenerate.svg");
  BOOST_CHECK_GT(balanced_elements(svg2), 3);
  BOOST_CHECK(svg2.find("no per-face values") != std::string::npos);
  BOOST_REQUIRE_MESSAGE(IO::write_layout_svg(dir + "/empty.svg", {}, {}, {}, {}, error), error);
  BOOST_CHECK_GT(balanced_elements(slurp(dir + "/empty.svg")), 1);
  // constant scalar
  BOOST_REQUIRE_MESSAGE(IO::write_layout_svg(dir + "/constant.svg", uvs, faces,
                                             std::vector<double>(faces.size(), 2.5), {}, error),
                        error);
  BOOST_CHECK(slurp(dir + "/constant.svg").find("all 2.5") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(svg_layout_errors) {
  const std::string dir = fresh_dir("svg_errors");
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<double> scalar;
  std::vector<std::vector<std::array<double, 2>>> lines;
  random_layout(4, 5, uvs, faces, scalar, lines);
  std::string error;
  BOOST_CHECK(
      !IO::write_layout_svg("/nonexistent_ip_io_dir/a.svg", uvs, faces, scalar, lines, error));
  BOOST_CHECK(error.find("/nonexistent_ip_io_dir/a.svg") != std::string::npos);
  auto nan_uvs = uvs;
  nan_uvs[3][0] = std::nan("");
  BOOST_CHECK(!IO::write_layout_svg(dir + "/a.svg", nan_uvs, faces, scalar, lines, error));
  BOOST_CHECK(error.find("vertex 3") != std::string::npos);
  auto bad_faces = faces;
  bad_faces[4][2] = uvs.size();
  BOOST_CHECK(!IO::write_layout_svg(dir + "/a.svg", uvs, bad_faces, scalar, lines, error));
  BOOST_CHECK(error.find("face 4") != std::string::npos);
  BOOST_CHECK(!IO::write_layout_svg(dir + "/a.svg", uvs, faces, {1.0}, lines, error));
  BOOST_CHECK(error.find("face scalars") != std::string::npos);
  auto bad_lines = lines;
  bad_lines[1][2][1] = std::numeric_limits<double>::infinity();
  BOOST_CHECK(!IO::write_layout_svg(dir + "/a.svg", uvs, faces, scalar, bad_lines, error));
  BOOST_CHECK(error.find("polyline 1") != std::string::npos);
  IO::Svg_layout_options options;
  options.size_px = 0;
  BOOST_CHECK(!IO::write_layout_svg(dir + "/a.svg", uvs, faces, scalar, lines, error, options));
  BOOST_CHECK(!fs::exists(dir + "/a.svg"));
}

// A Text_buffer streamed to a file (in pieces of ~1 MB) writes exactly the
// text it builds in memory; an unopenable path is an error naming it.
BOOST_AUTO_TEST_CASE(streamed_text_buffer_equals_the_in_memory_one) {
  const std::string dir = fresh_dir("text_buffer");
  IO::internal::Text_buffer memory, file(dir + "/t.txt");
  BOOST_TEST_REQUIRE(file.is_open());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 150000; ++i) { // ~5 MB: several pieces
    const double x = u(rng);
    const std::size_t k = rng() % 100000;
    for (IO::internal::Text_buffer* b : {&memory, &file})
      *b << "v " << x << ' ' << k << std::string(" -") << '\n';
  }
  std::string error;
  BOOST_TEST(file.finish(error), error);
  BOOST_TEST(memory.str().size() > 3000000u);
  BOOST_TEST(slurp(dir + "/t.txt") == memory.str());
  IO::internal::Text_buffer bad("/nonexistent_ip_io_dir/t.txt");
  BOOST_TEST(!bad.is_open());
  bad << "text" << 1.5;
  BOOST_TEST(!bad.finish(error));
  BOOST_TEST(error.find("cannot open '/nonexistent_ip_io_dir/t.txt'") != std::string::npos, error);
}

// A large layout stays small on disk (binned, not one element per face).
// Its writing time is reported, not asserted: CI machines are shared and
// a wall-time bound would make the test flaky.
BOOST_AUTO_TEST_CASE(svg_layout_100k_faces) {
  const std::string dir = fresh_dir("svg_large");
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<double> scalar;
  std::vector<std::vector<std::array<double, 2>>> lines;
  random_layout(224, 11, uvs, faces, scalar, lines); // 100352 faces
  std::string error;
  const std::string path = dir + "/large.svg";
  const auto t0 = std::chrono::steady_clock::now();
  BOOST_REQUIRE_MESSAGE(IO::write_layout_svg(path, uvs, faces, scalar, lines, error), error);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto bytes = fs::file_size(path);
  BOOST_TEST_MESSAGE("SVG of " << faces.size() << " faces: " << bytes << " bytes, " << seconds
                               << " s");
  BOOST_CHECK_LT(bytes, 15u * 1000 * 1000);
  const std::string svg = slurp(path);
  BOOST_CHECK(svg.compare(0, 4, "<svg") == 0);
  const long elements = balanced_elements(svg);
  BOOST_CHECK_GT(elements, 0);
  BOOST_CHECK_LT(elements, 400); // bins + legend, not one element per face
}

// read_vertex_normals(): OBJ corner normals (1-based and negative indices,
// averaged per vertex, unit length), NOFF, PLY nx ny nz; nothing for a
// plain OFF, a missing file or an OBJ without vn.
BOOST_AUTO_TEST_CASE(vertex_normals_of_mesh_files) {
  const std::string dir = fresh_dir("normals");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  const auto obj = IO::read_vertex_normals(
      write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 2\nvn 1 0 0\n"
                     "f 1//1 2//1 3//2\nf 2/1/-2 4//-2 3//-1\n"));
  BOOST_TEST_REQUIRE(obj.size() == 4u);
  BOOST_TEST(obj[0][2] == 1.0); // 0 0 2 normalized
  BOOST_TEST(obj[1][2] == 1.0); // twice 0 0 1
  BOOST_TEST(obj[2][0] == 1.0); // vn 2 twice (2 and -1)
  BOOST_TEST(obj[3][2] == 1.0); // vn -2 = vn 1
  const auto mixed = IO::read_vertex_normals(
      write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//1\n"
                     "f 1//2 3//2 2//2\n"));
  BOOST_TEST_REQUIRE(mixed.size() == 3u);
  BOOST_TEST(std::abs(mixed[0][0] - std::sqrt(0.5)) < 1e-15); // (0 0 1 + 1 0 0) / sqrt 2
  BOOST_TEST(std::abs(mixed[0][2] - std::sqrt(0.5)) < 1e-15);
  const auto noff = IO::read_vertex_normals(
      write("b.off", "NOFF\n# comment\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 3 4\n3 0 1 2\n"));
  BOOST_TEST_REQUIRE(noff.size() == 3u);
  BOOST_TEST(noff[0][2] == 1.0);
  BOOST_TEST(std::abs(noff[2][1] - 0.6) < 1e-15);
  const auto ply = IO::read_vertex_normals(write(
      "c.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
               "property double y\nproperty double z\nproperty double nx\nproperty double "
               "ny\nproperty double nz\nelement face 1\nproperty list uchar int "
               "vertex_indices\nend_header\n0 0 0 0 0 1\n1 0 0 0 1 0\n0 1 0 1 0 0\n3 0 1 2\n"));
  BOOST_TEST_REQUIRE(ply.size() == 3u);
  BOOST_TEST(ply[1][1] == 1.0);
  BOOST_TEST(ply[2][0] == 1.0);
  BOOST_TEST(IO::read_vertex_normals(write("d.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"))
                 .empty());
  BOOST_TEST(
      IO::read_vertex_normals(write("e.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")).empty());
  BOOST_TEST(IO::read_vertex_normals(dir + "/missing.obj").empty());
}
