// Shared helpers of the test suites: loading the repository meshes and
// checking that an intrinsic triangulation is a simple planar triangulation.
#ifndef CGAL_INTRINSIC_PARAMETERIZATION_TEST_SUPPORT_H
#define CGAL_INTRINSIC_PARAMETERIZATION_TEST_SUPPORT_H

#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/io.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ip_test {

typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;
typedef CGAL::Intrinsic_parameterization::Intrinsic_triangulation<> Tr;

inline std::string repo_mesh(const std::string& name) {
  return std::string(IP_TEST_DATA) + "/meshes/" + name + ".off";
}

template <class M = Mesh>
M load(const std::string& path) {
  M m;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(path, m), "cannot read " << path);
  return m;
}

// The .off meshes of the shared corpus (IP_SHARED_MESHES), sorted by name;
// none, with a message naming the test `who`, when the corpus is absent.
inline std::vector<std::filesystem::path> corpus_files(const char* who) {
  namespace fs = std::filesystem;
  const fs::path dir(IP_SHARED_MESHES);
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) {
    BOOST_TEST_MESSAGE(who << ": " << dir << " not found, skipped");
    return files;
  }
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Simple, planar triangulation of a disk: valid halfedge structure, no
// self-loop, no duplicate edge, interior degree >= 3, boundary degree >= 2,
// every triangle strictly valid.
inline void check_simple_planar(const Tr& tr) {
  const auto& m = tr.mesh();
  BOOST_TEST_REQUIRE(CGAL::is_valid_polygon_mesh(m));
  BOOST_TEST_REQUIRE(CGAL::is_triangle_mesh(m));
  std::set<std::pair<std::size_t, std::size_t>> seen;
  for (auto e : m.edges()) {
    auto h = m.halfedge(e);
    std::size_t a = m.source(h).idx(), b = m.target(h).idx();
    BOOST_TEST_REQUIRE(a != b, "self-loop at vertex " << a);
    if (a > b) std::swap(a, b);
    BOOST_TEST_REQUIRE(seen.insert({a, b}).second, "duplicate edge " << a << "-" << b);
    BOOST_TEST_REQUIRE(tr.are_adjacent(m.source(h), m.target(h)));
    BOOST_TEST_REQUIRE(tr.are_adjacent(m.target(h), m.source(h)));
  }
  // are_adjacent() (a walk both ways around the vertex of lower degree) for
  // every pair of vertices two edges apart (the edges: above)
  for (auto v : m.vertices())
    for (auto n : CGAL::vertices_around_target(m.halfedge(v), m))
      for (auto w : CGAL::vertices_around_target(m.halfedge(n), m)) {
        if (w == v) continue;
        const std::pair<std::size_t, std::size_t> p(std::min(v.idx(), w.idx()),
                                                    std::max(v.idx(), w.idx()));
        BOOST_TEST_REQUIRE(tr.are_adjacent(v, w) == (seen.count(p) == 1),
                           "are_adjacent(" << v.idx() << ", " << w.idx() << ")");
      }
  for (auto v : m.vertices()) {
    const std::size_t deg = m.degree(v);
    BOOST_TEST_REQUIRE(deg == tr.degree(v));
    BOOST_TEST_REQUIRE(deg >= (tr.is_border(v) ? 2u : 3u),
                       "vertex " << v.idx() << " degree " << deg);
  }
  Tr::face_descriptor bad;
  BOOST_TEST_REQUIRE(tr.has_valid_triangles(&bad), "invalid triangle " << bad.idx());
}

} // namespace ip_test

#endif
