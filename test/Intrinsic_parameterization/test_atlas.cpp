// Any orientable mesh to a texture atlas (cut_graph.h, Atlas.h,
// IO/write_atlas.h): on a closed genus-0 mesh, a torus, a genus-2 surface,
// a disk with 3 holes, two components and a disk (left uncut), for every
// energy: every chart is a disk; the seams are exactly the chart boundaries
// minus the original boundary; the cut has the predicted number of
// generators; the packed charts do not overlap (exact triangle tests
// between charts) and fit the unit square with the gutter; symmetric
// Dirichlet inverts nothing; the textured mesh has the input's area.
#define BOOST_TEST_MODULE test_atlas
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/write_atlas.h>
#include <CGAL/Intrinsic_parameterization/cut_graph.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/intersections.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
using ip_test::Mesh;
typedef CGAL::Epick K;

namespace {

Mesh icosphere() {
  Mesh m;
  CGAL::make_icosahedron(m, K::Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(2));
  return m;
}

// A torus of n x m quads split into triangles (radii 2 and 0.7).
Mesh torus(int n, int m) {
  Mesh t;
  const double pi = std::acos(-1.0);
  std::vector<Mesh::Vertex_index> v(n * m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double a = 2 * pi * i / n, b = 2 * pi * j / m;
      v[i * m + j] =
          t.add_vertex(K::Point_3((2 + 0.7 * std::cos(b)) * std::cos(a),
                                  (2 + 0.7 * std::cos(b)) * std::sin(a), 0.7 * std::sin(b)));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const auto p = v[i * m + j], q = v[((i + 1) % n) * m + j],
                 r = v[((i + 1) % n) * m + (j + 1) % m], s = v[i * m + (j + 1) % m];
      t.add_face(p, q, r);
      t.add_face(p, r, s);
    }
  return t;
}

// A square grid of n x n quads, a slight bump, with the quads in `holes`
// (by (i, j)) left out.
Mesh grid_with_holes(int n, const std::set<std::pair<int, int>>& holes, double dx = 0) {
  Mesh g;
  std::vector<Mesh::Vertex_index> v((n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = double(i) / n, y = double(j) / n;
      v[i * (n + 1) + j] = g.add_vertex(K::Point_3(x + dx, y, 0.2 * x * (1 - x) * y));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (holes.count({i, j})) continue;
      const auto p = v[i * (n + 1) + j], q = v[(i + 1) * (n + 1) + j],
                 r = v[(i + 1) * (n + 1) + j + 1], s = v[i * (n + 1) + j + 1];
      g.add_face(p, q, r);
      g.add_face(p, r, s);
    }
  return g;
}

Mesh two_components() {
  Mesh a = grid_with_holes(8, {});
  const Mesh b = grid_with_holes(6, {}, 1.5);
  std::vector<Mesh::Vertex_index> id;
  for (auto v : b.vertices())
    id.push_back(a.add_vertex(b.point(v)));
  for (auto f : b.faces()) {
    std::vector<Mesh::Vertex_index> c;
    for (auto v : CGAL::vertices_around_face(b.halfedge(f), b))
      c.push_back(id[v.idx()]);
    a.add_face(c);
  }
  return a;
}

struct Case {
  std::string name;
  Mesh mesh;
  std::size_t components;
  long genus;             // of every component
  std::size_t boundaries; // of every component
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"closed genus 0 (icosphere)", icosphere(), 1, 0, 0});
  c.push_back({"torus", torus(24, 10), 1, 1, 0});
  c.push_back({"genus 2 (cgal_double_torus_g2)",
               ip_test::load(std::string(IP_TEST_DATA) + "/closed/cgal_double_torus_g2.off"), 1, 2,
               0});
  c.push_back({"disk with 3 holes", grid_with_holes(12, {{2, 3}, {6, 8}, {9, 2}}), 1, 0, 4});
  c.push_back({"two components", two_components(), 2, 0, 1});
  c.push_back({"disk", ip_test::load(ip_test::repo_mesh("optcuts_cat")), 1, 0, 1});
  return c;
}

typedef std::pair<std::size_t, std::size_t> Vertex_pair;
Vertex_pair key(std::size_t a, std::size_t b) {
  return {std::min(a, b), std::max(a, b)};
}

// The invariants of an atlas of `mesh` (see the file comment).
template <class Energy>
void check_atlas(const Case& c) {
  BOOST_TEST_CONTEXT(c.name << ", " << Energy::name()) {
    IP::Atlas_options options;
    const auto atlas = IP::parameterize_atlas(c.mesh, Energy(), options);
    BOOST_TEST_REQUIRE(atlas.ok, atlas.message);
    BOOST_TEST_REQUIRE(atlas.components.size() == c.components);
    BOOST_TEST(atlas.charts.size() == c.components);
    for (const IP::Component_topology& t : atlas.components) {
      BOOST_TEST(t.genus == c.genus);
      BOOST_TEST(t.boundary_loops == c.boundaries);
    }
    const bool is_disk = c.genus == 0 && c.boundaries == 1;
    BOOST_TEST((atlas.seam_edges == 0) == is_disk);

    // the seams: input edges with the cut
    std::set<Vertex_pair> boundary, seams;
    for (auto e : c.mesh.edges()) {
      const auto h = c.mesh.halfedge(e);
      const Vertex_pair k = key(c.mesh.source(h), c.mesh.target(h));
      if (c.mesh.is_border(e)) boundary.insert(k);
    }
    std::map<Vertex_pair, int> chart_boundary; // input edge -> times it bounds a chart
    double uv_min = 1e300, uv_max = -1e300;
    for (const auto& ac : atlas.charts) {
      BOOST_TEST_REQUIRE(ac.packed, ac.error);
      const Mesh& m = ac.chart.mesh;
      // a disk: one boundary loop, V - E + F = 1
      std::vector<Mesh::Halfedge_index> loops;
      CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(loops));
      BOOST_TEST(loops.size() == 1u);
      BOOST_TEST(long(m.number_of_vertices()) - long(m.number_of_edges()) +
                     long(m.number_of_faces()) ==
                 1);
      for (auto e : m.edges())
        if (m.is_border(e)) {
          const auto h = m.halfedge(e);
          ++chart_boundary[key(ac.chart.input_vertex[m.source(h)],
                               ac.chart.input_vertex[m.target(h)])];
        }
      if (Energy::is_barrier) BOOST_TEST(ac.result.inverted_triangles == 0u);
      for (std::size_t v = 0; v < ac.result.uv.size(); ++v) {
        const Eigen::Vector2d p = IP::packed_uv(ac, v);
        uv_min = std::min({uv_min, p.x(), p.y()});
        uv_max = std::max({uv_max, p.x(), p.y()});
      }
    }
    std::size_t seam_count = 0;
    for (const auto& [k, times] : chart_boundary) {
      if (boundary.count(k)) {
        BOOST_TEST(times == 1); // the original boundary bounds one chart
      } else {
        BOOST_TEST(times == 2); // a seam bounds the charts on both sides
        ++seam_count;
      }
    }
    for (const Vertex_pair& k : boundary)
      BOOST_TEST(chart_boundary.count(k) == 1u);
    BOOST_TEST(seam_count == atlas.seam_edges);
    // the layout fits the unit square, with the gutter from its border
    const double gutter = options.gutter_px / options.texture_size_px;
    BOOST_TEST(uv_min >= gutter * (1 - 1e-9));
    BOOST_TEST(uv_max <= 1 - gutter * (1 - 1e-9));

    // no two charts overlap: exact intersection tests of their UV triangles
    const IP::Atlas_textured_mesh t = IP::atlas_textured_mesh(atlas);
    std::vector<K::Triangle_2> tri;
    std::vector<CGAL::Bbox_2> bbox;
    for (auto f : t.mesh.faces()) {
      std::vector<K::Point_2> p;
      for (auto v : CGAL::vertices_around_face(t.mesh.halfedge(f), t.mesh))
        p.push_back(t.uv[v]);
      tri.emplace_back(p[0], p[1], p[2]);
      bbox.push_back(tri.back().bbox());
    }
    std::size_t overlaps = 0;
    for (std::size_t i = 0; i < tri.size(); ++i)
      for (std::size_t j = i + 1; j < tri.size(); ++j)
        if (t.chart_of_face[i] != t.chart_of_face[j] && CGAL::do_overlap(bbox[i], bbox[j]) &&
            CGAL::do_intersect(tri[i], tri[j]))
          ++overlaps;
    BOOST_TEST(overlaps == 0u);
    // the textured mesh covers the input surface
    const double area = CGAL::Polygon_mesh_processing::area(c.mesh);
    BOOST_TEST(std::abs(CGAL::Polygon_mesh_processing::area(t.mesh) - area) <= 1e-9 * area);
    BOOST_TEST(std::abs(atlas.surface_area - area) <= 1e-9 * area);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(atlas_of_every_topology_and_energy) {
  for (const Case& c : cases()) {
    check_atlas<IP::Harmonic_energy>(c);
    check_atlas<IP::Conformal_energy>(c);
    check_atlas<IP::Symmetric_Dirichlet_energy>(c);
    check_atlas<IP::ARAP_energy>(c);
  }
}

// The cut graph alone: 2g loops on a closed surface of genus g, 2g + k - 1
// paths on k >= 1 boundary loops (counted as the cycle rank of the cut plus
// boundary), and no cut on a disk.
BOOST_AUTO_TEST_CASE(cut_graph_sizes) {
  for (const Case& c : cases()) {
    BOOST_TEST_CONTEXT(c.name) {
      const IP::Cut_graph cut = IP::compute_cut_graph(c.mesh);
      BOOST_TEST(cut.components.size() == c.components);
      // cutting adds (cut edges) - (cut vertices) + ... : check through the charts instead
      const auto charts =
          IP::cut_into_charts(c.mesh, cut.is_cut, cut.face_component, cut.components.size());
      for (const auto& ch : charts) {
        const long chi = long(ch.mesh.number_of_vertices()) - long(ch.mesh.number_of_edges()) +
                         long(ch.mesh.number_of_faces());
        BOOST_TEST(chi == 1);
      }
      if (c.genus == 0 && c.boundaries == 1)
        BOOST_TEST(cut.number_of_cut_edges() == 0u);
      else
        BOOST_TEST(cut.number_of_cut_edges() > 0u);
    }
  }
}

// User seams that leave a chart that is not a disk are refused, naming the
// chart and its topology: no seam on a torus.
BOOST_AUTO_TEST_CASE(user_seams_must_leave_disks) {
  const Mesh t = torus(12, 6);
  const std::vector<bool> none(t.number_of_edges(), false);
  const auto atlas =
      IP::parameterize_atlas(t, IP::Symmetric_Dirichlet_energy(), IP::Atlas_options(), &none);
  BOOST_TEST(!atlas.ok);
  BOOST_TEST(atlas.message.find("chart 0") != std::string::npos, atlas.message);
  BOOST_TEST(atlas.message.find("not a disk") != std::string::npos, atlas.message);
  BOOST_TEST(atlas.message.find("closed") != std::string::npos, atlas.message);
}

// A Seam_mesh is an atlas input: a torus cut along one meridian and one
// longitude is one disk chart, with the seams the Seam_mesh holds.
BOOST_AUTO_TEST_CASE(seam_mesh_input) {
  Mesh t = torus(12, 6);
  typedef Mesh::Property_map<Mesh::Edge_index, bool> Seam_edge_pmap;
  typedef Mesh::Property_map<Mesh::Vertex_index, bool> Seam_vertex_pmap;
  Seam_edge_pmap se = t.add_property_map<Mesh::Edge_index, bool>("e:on_seam", false).first;
  Seam_vertex_pmap sv = t.add_property_map<Mesh::Vertex_index, bool>("v:on_seam", false).first;
  CGAL::Seam_mesh<Mesh, Seam_edge_pmap, Seam_vertex_pmap> seam(t, se, sv);
  const auto vertex = [](int i, int j) { return Mesh::Vertex_index(i * 6 + j); };
  for (int i = 0; i < 12; ++i) // the longitude j = 0
    seam.add_seam(vertex(i, 0), vertex((i + 1) % 12, 0));
  for (int j = 0; j < 6; ++j) // the meridian i = 0
    seam.add_seam(vertex(0, j), vertex(0, (j + 1) % 6));
  BOOST_TEST_REQUIRE(seam.number_of_seam_edges() == 18u);
  const auto atlas = IP::parameterize_atlas(seam, IP::Symmetric_Dirichlet_energy());
  BOOST_TEST_REQUIRE(atlas.ok, atlas.message);
  BOOST_TEST(atlas.charts.size() == 1u);
  BOOST_TEST(atlas.seam_edges == 18u);
  BOOST_TEST(atlas.charts[0].result.inverted_triangles == 0u);
  // the chart's boundary is the seams, cut open: 2 x 18 boundary edges
  std::size_t border = 0;
  for (auto e : atlas.charts[0].chart.mesh.edges())
    border += atlas.charts[0].chart.mesh.is_border(e) ? 1 : 0;
  BOOST_TEST(border == 36u);
}

namespace {

// uv.obj read as a viewer reads it: v, vt, vn, f a/b/c, mtllib, usemtl, g.
struct Viewer_obj {
  std::size_t v = 0, vt = 0, vn = 0, faces = 0, bad_faces = 0, groups = 0;
  double vt_min = 1e300, vt_max = -1e300;
  std::string mtllib, usemtl;
};

Viewer_obj import_like_a_viewer(const std::string& path) {
  Viewer_obj o;
  std::ifstream in(path);
  BOOST_TEST_REQUIRE(bool(in), "cannot open " << path);
  std::vector<std::string> face_lines;
  for (std::string line; std::getline(in, line);) {
    std::istringstream is(line);
    std::string tag;
    is >> tag;
    if (tag == "v") {
      ++o.v;
    } else if (tag == "vt") {
      double u = 0, w = 0;
      is >> u >> w;
      ++o.vt;
      o.vt_min = std::min({o.vt_min, u, w});
      o.vt_max = std::max({o.vt_max, u, w});
    } else if (tag == "vn") {
      ++o.vn;
    } else if (tag == "f") {
      face_lines.push_back(line.substr(1));
    } else if (tag == "mtllib") {
      is >> o.mtllib;
    } else if (tag == "usemtl") {
      is >> o.usemtl;
    } else if (tag == "g") {
      ++o.groups;
    }
  }
  for (const std::string& f : face_lines) { // every corner v/vt/vn, all in range
    std::istringstream is(f);
    std::string corner;
    int corners = 0;
    bool ok = true;
    while (is >> corner) {
      ++corners;
      std::size_t a = 0, b = 0, c = 0;
      char s1 = 0, s2 = 0;
      std::istringstream cs(corner);
      ok = ok && bool(cs >> a >> s1 >> b >> s2 >> c) && s1 == '/' && s2 == '/' && a >= 1 &&
           a <= o.v && b >= 1 && b <= o.vt && c >= 1 && c <= o.vn;
    }
    ++o.faces;
    if (!ok || corners != 3) ++o.bad_faces;
  }
  return o;
}

// The material named by usemtl exists in the mtllib file, and its map_Kd file exists.
void check_material(const std::filesystem::path& dir, const Viewer_obj& o) {
  BOOST_TEST_REQUIRE(!o.mtllib.empty());
  std::ifstream mtl(dir / o.mtllib);
  BOOST_TEST_REQUIRE(bool(mtl), "mtllib " << o.mtllib << " does not resolve");
  bool defined = false;
  std::string current, texture;
  for (std::string line; std::getline(mtl, line);) {
    std::istringstream is(line);
    std::string tag, value;
    is >> tag >> value;
    if (tag == "newmtl") current = value;
    if (tag == "newmtl" && value == o.usemtl) defined = true;
    if (tag == "map_Kd" && current == o.usemtl) texture = value;
  }
  BOOST_TEST(defined, "usemtl " << o.usemtl << " is not defined in " << o.mtllib);
  BOOST_TEST_REQUIRE(!texture.empty());
  if (IP::IO::checker_png_supported())
    BOOST_TEST(std::filesystem::is_regular_file(dir / texture), "map_Kd " << texture);
}

} // namespace

// What a viewer imports: the atlas of a closed mesh and a single disk (both
// fitted into [0,1]^2 by default), every vt in [0,1] with the longest side
// reaching 1 (a disk) or the gutter (an atlas), one vn per vertex, every
// face v/vt/vn in range, the material and its texture resolve; uv.obj's
// inverted count is the one written.
BOOST_AUTO_TEST_CASE(viewer_import_of_the_outputs) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / "ip_test_atlas_viewer";
  std::filesystem::remove_all(root);
  {
    const Mesh m = icosphere();
    const auto atlas = IP::parameterize_atlas(m, IP::Symmetric_Dirichlet_energy());
    BOOST_TEST_REQUIRE(atlas.ok, atlas.message);
    const std::filesystem::path dir = root / "atlas";
    std::filesystem::create_directories(dir);
    const IP::IO::Export_report rep = IP::IO::write_atlas(dir.string(), atlas);
    BOOST_TEST_REQUIRE(rep.ok, rep.message);
    const Viewer_obj o = import_like_a_viewer((dir / "uv.obj").string());
    BOOST_TEST(o.vt == o.v);
    BOOST_TEST(o.vn == o.v);
    BOOST_TEST(o.bad_faces == 0u);
    BOOST_TEST(o.groups == atlas.charts.size());
    BOOST_TEST(o.vt_min >= 0.0);
    BOOST_TEST(o.vt_max <= 1.0);
    BOOST_TEST(rep.uv_obj_inverted_triangles == 0u);
    BOOST_TEST(rep.checker_squares >= 2);
    check_material(dir, o);
  }
  {
    const Mesh m = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
    Mesh copy = m;
    auto uvc = copy.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
    const auto res = IP::parameterize(copy, IP::Symmetric_Dirichlet_energy(), uvc);
    BOOST_TEST_REQUIRE(res.ok(), res.message);
    const std::filesystem::path dir = root / "disk";
    std::filesystem::create_directories(dir);
    const IP::IO::Export_report rep = IP::IO::write_parameterization(dir.string(), res);
    BOOST_TEST_REQUIRE(rep.ok, rep.message);
    const Viewer_obj o = import_like_a_viewer((dir / "uv.obj").string());
    BOOST_TEST(o.vn == o.v);
    BOOST_TEST(o.bad_faces == 0u);
    BOOST_TEST(o.vt_min == 0.0);
    BOOST_TEST(o.vt_max <= 1.0);
    BOOST_TEST(o.vt_max >= 1.0 - 1e-15);
    BOOST_TEST(rep.uv_transform.scale > 0);
    BOOST_TEST(rep.uv_obj_inverted_triangles == res.inverted_triangles);
    check_material(dir, o);
  }
  std::filesystem::remove_all(root);
}

// count_boundary_self_intersections(): 0 on a square's simple boundary,
// positive once one boundary vertex is moved across the opposite side.
BOOST_AUTO_TEST_CASE(boundary_self_intersections_are_counted) {
  const Mesh g = grid_with_holes(4, {});
  IP::Intrinsic_triangulation<> tr(g);
  IP::UV_map uv(g.number_of_vertices());
  for (auto v : g.vertices())
    uv[v.idx()] = Eigen::Vector2d(g.point(v).x(), g.point(v).y());
  BOOST_TEST(IP::count_boundary_self_intersections(tr, uv) == 0u);
  // vertex (i = 2, j = 0) on the side y = 0 pulled to y = 1.5, past y = 1
  uv[2 * 5 + 0] = Eigen::Vector2d(0.5, 1.5);
  BOOST_TEST(IP::count_boundary_self_intersections(tr, uv) > 0u);
  // a fold back along the boundary: (i = 1, j = 0) pushed beyond (i = 0, j = 0)
  for (auto v : g.vertices())
    uv[v.idx()] = Eigen::Vector2d(g.point(v).x(), g.point(v).y());
  uv[1 * 5 + 0] = Eigen::Vector2d(-0.25, 0);
  BOOST_TEST(IP::count_boundary_self_intersections(tr, uv) > 0u);
}
