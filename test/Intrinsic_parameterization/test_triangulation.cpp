// Tests of Intrinsic_triangulation (construction, flips, observers) and of the
// planar intrinsic Delaunay flipping: invariants, not golden numbers.
#define BOOST_TEST_MODULE test_triangulation
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/planar_intrinsic_Delaunay.h>
#include <CGAL/Intrinsic_parameterization/internal/float_environment.h>

#include "test_support.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/io.h>

#include <filesystem>

#include <cmath>
#include <limits>
#include <deque>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef IP::Intrinsic_triangulation<> Tr;

using ip_test::check_simple_planar;
using ip_test::load;
using ip_test::repo_mesh;

namespace {

const std::vector<std::string> kRepoMeshes = {
    "cgal_nefertiti", "instyx_cathead",        "optcuts_cat",  "instyx_hemisphere_small",
    "libigl_grid",    "cgal_alstom_test4_cc0", "cgal_patch-20"};

double mesh_area(const Mesh& m) {
  double a = 0;
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    a += std::sqrt(CGAL::to_double(CGAL::squared_area(m.point(m.source(h)), m.point(m.target(h)),
                                                      m.point(m.target(m.next(h))))));
  }
  return a;
}

// Area is ill-conditioned in the lengths for a triangle with an angle near pi:
// one ulp on a length moves it by ~ L^2 * 1e-8. A flip that creates such a
// triangle (possible only in exactly flat, nearly degenerate diamonds such as
// the collinear corners of a regular grid) cannot preserve area to 1e-12.
bool creates_needle(const Tr& tr, Tr::edge_descriptor e) {
  const Tr::Diamond d = tr.diamond(e);
  const double kl = Tr::flipped_length(d);
  const double L = std::max({d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj, kl});
  const double a1 = IP::internal::triangle_area(kl, d.l_lj, d.l_jk);
  const double a2 = IP::internal::triangle_area(kl, d.l_ki, d.l_il);
  return std::min(a1, a2) < 1e-6 * L * L;
}

struct Counting_observer : Tr::Flip_observer {
  int before = 0, after = 0;
  Tr::vertex_descriptor k, l;
  void before_flip(const Tr& t, Tr::halfedge_descriptor h) override {
    ++before;
    k = t.mesh().target(t.mesh().next(h));
    l = t.mesh().target(t.mesh().next(t.mesh().opposite(h)));
  }
  void after_flip(const Tr& t, Tr::halfedge_descriptor h) override {
    ++after;
    BOOST_TEST(t.mesh().source(h) == k);
    BOOST_TEST(t.mesh().target(h) == l);
  }
};

} // namespace

BOOST_AUTO_TEST_CASE(construction_from_three_mesh_types) {
  const std::string path = repo_mesh("cgal_nefertiti");
  const Mesh sm = load<Mesh>(path);
  const Tr t1(sm);
  BOOST_TEST_REQUIRE(t1.is_valid());
  BOOST_TEST(t1.number_of_vertices() == sm.number_of_vertices());
  BOOST_TEST(t1.number_of_faces() == sm.number_of_faces());
  for (auto e : t1.mesh().edges()) {
    auto h = t1.mesh().halfedge(e);
    const double d =
        std::sqrt(CGAL::squared_distance(sm.point(Mesh::Vertex_index(t1.mesh().source(h))),
                                         sm.point(Mesh::Vertex_index(t1.mesh().target(h)))));
    BOOST_TEST(t1.length(e) == d);
  }
  BOOST_TEST(std::abs(t1.total_area() - mesh_area(sm)) <= 1e-12 * mesh_area(sm));

  typedef CGAL::Epeck EK;
  const auto em = load<CGAL::Surface_mesh<EK::Point_3>>(path);
  const Tr t2(em);
  BOOST_TEST_REQUIRE(t2.is_valid());
  typedef CGAL::Polyhedron_3<K> Poly;
  const Poly poly = load<Poly>(path);
  const Tr t3(poly);
  BOOST_TEST_REQUIRE(t3.is_valid());
  BOOST_TEST(t2.number_of_edges() == t1.number_of_edges());
  BOOST_TEST(t3.number_of_edges() == t1.number_of_edges());
  // same vertex order => same lengths sum (lengths from exact points round once)
  double s1 = 0, s2 = 0, s3 = 0;
  for (auto e : t1.mesh().edges())
    s1 += t1.length(e);
  for (auto e : t2.mesh().edges())
    s2 += t2.length(e);
  for (auto e : t3.mesh().edges())
    s3 += t3.length(e);
  BOOST_TEST(std::abs(s1 - s2) <= 1e-12 * s1);
  BOOST_TEST(std::abs(s1 - s3) <= 1e-12 * s1);
  BOOST_TEST(std::abs(t2.total_area() - t1.total_area()) <= 1e-12 * t1.total_area());
}

BOOST_AUTO_TEST_CASE(non_triangle_input_is_reported) {
  Mesh quad;
  auto a = quad.add_vertex({0, 0, 0}), b = quad.add_vertex({1, 0, 0}),
       c = quad.add_vertex({1, 1, 0}), d = quad.add_vertex({0, 1, 0});
  quad.add_face(a, b, c, d);
  const Tr t(quad);
  BOOST_TEST(!t.is_valid());
  BOOST_TEST(t.error().find("face 0") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(flip_and_flip_back_restore_everything) {
  for (const std::string& name : kRepoMeshes) {
    const Mesh sm = load<Mesh>(repo_mesh(name));
    Tr tr(sm);
    Counting_observer obs;
    tr.add_observer(&obs);
    const double area0 = tr.total_area();
    std::size_t flipped = 0, not_back = 0, needles = 0;
    double max_ulps = 0;
    for (auto e : sm.edges()) {
      const Tr::edge_descriptor te(e.idx());
      if (tr.check_flip(te) != IP::Flip_status::OK) continue;
      if (creates_needle(tr, te)) {
        ++needles;
        continue;
      }
      const auto h = tr.mesh().halfedge(te);
      const auto i = tr.mesh().source(h), j = tr.mesh().target(h);
      const double len = tr.length(te);
      const double a_before =
          tr.area(tr.mesh().face(h)) + tr.area(tr.mesh().face(tr.mesh().opposite(h)));
      tr.flip(te);
      const double a_after =
          tr.area(tr.mesh().face(h)) + tr.area(tr.mesh().face(tr.mesh().opposite(h)));
      BOOST_TEST(std::abs(a_after - a_before) <= 1e-12 * area0);
      if (tr.check_flip(te) != IP::Flip_status::OK) {
        // the same quad, but its angle at k or l was within rounding of pi
        ++not_back;
        continue;
      }
      // sensitivity of the flipped-back length to the one rounding of |kl|
      const Tr::Diamond d1 = tr.diamond(te);
      const double step = 1e-7 * d1.l_ij;
      auto back = [&](double kl) {
        return IP::internal::flipped_diagonal_length(kl, d1.l_jk, d1.l_ki, d1.l_il, d1.l_lj);
      };
      const double sens = std::abs(back(d1.l_ij + step) - back(d1.l_ij - step)) / (2 * step);
      tr.flip(te);
      BOOST_TEST(tr.mesh().source(h) == j); // h is now j->i
      BOOST_TEST(tr.mesh().target(h) == i);
      // allowed: a few ulps of our own plus the inherent amplification of the
      // half-ulp rounding of the new diagonal (measured by `sens`)
      auto ulp = [](double x) { return std::nextafter(x, 2 * x) - x; };
      const double err = std::abs(tr.length(te) - len);
      const double inherent = sens * 0.5 * ulp(d1.l_ij);
      const double ulps = (err - inherent) / ulp(len);
      max_ulps = std::max(max_ulps, ulps);
      // the CAD part has triangles of aspect ratio ~2e4: there the evaluation
      // itself loses digits, and only a relative bound is meaningful
      const bool ill_conditioned = inherent > 100 * ulp(len) || name == "cgal_alstom_test4_cc0";
      if (ill_conditioned)
        BOOST_TEST(err <= 1e-9 * len);
      else
        BOOST_TEST(ulps <= 4.0, name << ": flip back changed the length by " << err / ulp(len)
                                     << " ulps (inherent: " << inherent / ulp(len) << ")");
      ++flipped;
    }
    BOOST_TEST(flipped > 0u);
    BOOST_TEST(not_back <= flipped / 100, name << ": " << not_back << " flips could not be undone");
    BOOST_TEST_MESSAGE(name << ": " << flipped
                            << " flip/flip-back pairs, max error beyond conditioning " << max_ulps
                            << " ulps, " << not_back << " not undoable, " << needles
                            << " skipped (would create a needle)");
    BOOST_TEST(obs.before == int(2 * flipped + not_back));
    BOOST_TEST(obs.after == int(2 * flipped + not_back));
    BOOST_TEST(std::abs(tr.total_area() - area0) <= 1e-12 * area0);
    check_simple_planar(tr);
  }
}

BOOST_AUTO_TEST_CASE(random_flip_sequences_keep_the_triangulation_simple) {
  std::mt19937 rng(12345);
  for (const std::string& name : kRepoMeshes) {
    const Mesh sm = load<Mesh>(repo_mesh(name));
    Tr tr(sm);
    const double area0 = tr.total_area();
    std::uniform_int_distribution<std::size_t> pick(0, tr.number_of_edges() - 1);
    std::size_t done = 0, needles = 0;
    std::size_t refused[7] = {0, 0, 0, 0, 0, 0, 0};
    for (int it = 0; it < 20000; ++it) {
      const Tr::edge_descriptor e(pick(rng));
      if (!tr.is_border(e) && tr.check_flip(e) == IP::Flip_status::OK && creates_needle(tr, e)) {
        ++needles;
        continue;
      }
      const double a_before = tr.total_area();
      const IP::Flip_status s = tr.flip_if_possible(e);
      ++refused[int(s)];
      if (s == IP::Flip_status::OK) {
        ++done;
        BOOST_TEST_REQUIRE(std::abs(tr.total_area() - a_before) <= 1e-12 * a_before);
      }
    }
    BOOST_TEST(done > 100u);
    BOOST_TEST_MESSAGE(name << ": " << done << " random flips; refused boundary " << refused[1]
                            << ", not convex " << refused[2] << ", edge exists " << refused[4]
                            << ", degree " << refused[5] << ", degenerate " << refused[6]
                            << "; skipped " << needles << " that would create a needle");
    check_simple_planar(tr);
    BOOST_TEST(std::abs(tr.total_area() - area0) <= 1e-10 * area0);
  }
}

BOOST_AUTO_TEST_CASE(triangulation_is_a_face_graph) {
  const Mesh sm = load<Mesh>(repo_mesh("optcuts_cat"));
  Tr tr(sm);
  IP::make_planar_intrinsic_Delaunay(tr);
  // Generic CGAL/BGL code runs on the intrinsic connectivity.
  Tr::Triangle_mesh m = tr.mesh();
  auto fcc = m.add_property_map<Tr::face_descriptor, std::size_t>("f:cc").first;
  BOOST_TEST(CGAL::Polygon_mesh_processing::connected_components(m, fcc) == 1u);
  std::size_t borders = 0;
  for (auto h : halfedges(tr.mesh()))
    if (is_border(h, tr.mesh())) ++borders;
  BOOST_TEST(borders > 0u);
}

namespace {
// The FIFO Lawson flipping that make_planar_intrinsic_Delaunay() documents,
// written plainly (every interior edge queued in index order, then the four
// outer edges of each flip, blocked edges swept back in): the library's
// version must make the same flips in the same order.
IP::Delaunay_flip_statistics reference_delaunay(Tr& tr) {
  const auto& m = tr.mesh();
  IP::Delaunay_flip_statistics st;
  std::deque<Tr::edge_descriptor> q;
  std::vector<char> in_q(m.number_of_edges(), 0);
  auto push = [&](Tr::edge_descriptor e) {
    if (!in_q[e.idx()] && !m.is_border(e)) {
      in_q[e.idx()] = 1;
      q.push_back(e);
    }
  };
  for (auto e : m.edges())
    push(e);
  for (;;) {
    std::vector<Tr::edge_descriptor> blocked;
    while (!q.empty()) {
      const Tr::edge_descriptor e = q.front();
      q.pop_front();
      in_q[e.idx()] = 0;
      ++st.candidates;
      if (tr.delaunay_sign(e) != CGAL::NEGATIVE) continue;
      if (tr.check_flip(e) != IP::Flip_status::OK) {
        blocked.push_back(e);
        continue;
      }
      const Tr::Diamond d = tr.diamond(e);
      const Tr::Diamond f = Tr::flipped_diamond(d, Tr::flipped_length(d));
      if (IP::delaunay_sign(f.l_ij, f.l_jk, f.l_ki, f.l_il, f.l_lj) == CGAL::NEGATIVE) continue;
      const Tr::halfedge_descriptor h = tr.flip(e);
      ++st.flips;
      for (auto g : {m.next(h), m.prev(h), m.next(m.opposite(h)), m.prev(m.opposite(h))})
        push(m.edge(g));
    }
    bool again = false;
    for (auto e : blocked)
      if (tr.delaunay_sign(e) == CGAL::NEGATIVE && tr.check_flip(e) == IP::Flip_status::OK) {
        push(e);
        again = true;
      }
    if (!again) return st;
  }
}

void check_delaunay_result(const Mesh& sm, const std::string& name) {
  Tr tr(sm);
  BOOST_TEST_REQUIRE(tr.is_valid(), name << ": " << tr.error());
  const double area0 = tr.total_area();
  {
    Tr ref(sm), lib(sm);
    const IP::Delaunay_flip_statistics r = reference_delaunay(ref);
    const IP::Delaunay_flip_statistics l = IP::make_planar_intrinsic_Delaunay(lib);
    BOOST_TEST(l.flips == r.flips, name);
    BOOST_TEST(l.candidates == r.candidates, name);
    std::size_t differ = 0;
    for (auto h : ref.mesh().halfedges())
      differ += ref.mesh().target(h) != lib.mesh().target(h) || ref.length(h) != lib.length(h);
    BOOST_TEST(differ == 0u, name << ": the same flips as the reference, in the same order");
  }
  const IP::Delaunay_flip_statistics st = IP::make_planar_intrinsic_Delaunay(tr);
  BOOST_TEST(!st.hit_flip_limit);
  std::size_t non_delaunay = 0, ties = 0;
  for (auto e : tr.mesh().edges()) {
    if (tr.is_locally_delaunay(e)) continue;
    const IP::Flip_status s = tr.check_flip(e);
    if (s == IP::Flip_status::OK) {
      // allowed only for a quad that is cocircular up to the rounding of the
      // lengths: the flipped edge fails the exact Delaunay test as well
      const Tr::Diamond d = tr.diamond(e);
      const Tr::Diamond f = Tr::flipped_diamond(d, Tr::flipped_length(d));
      BOOST_TEST_REQUIRE(!IP::is_locally_delaunay(f.l_ij, f.l_jk, f.l_ki, f.l_il, f.l_lj),
                         name << ": flippable non-Delaunay edge " << e.idx() << " left");
      ++ties;
      continue;
    }
    ++non_delaunay;
    // a remaining non-Delaunay edge must be one whose flip breaks simplicity
    BOOST_TEST_REQUIRE((s == IP::Flip_status::EDGE_EXISTS || s == IP::Flip_status::DEGREE_TOO_LOW),
                       name << ": non-Delaunay edge left with status " << s);
  }
  BOOST_TEST(non_delaunay == st.blocked);
  BOOST_TEST(ties == st.rounding_ties);
  // the signs cached by the flipping (computed without the validity tests
  // when every face is valid) are those of the free predicate
  std::size_t sign_mismatches = 0;
  for (auto e : tr.mesh().edges()) {
    if (tr.is_border(e)) continue;
    const Tr::Diamond d = tr.diamond(e);
    if (tr.cached_delaunay_sign(e) != IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj))
      ++sign_mismatches;
  }
  BOOST_TEST(sign_mismatches == 0u, name);
  check_simple_planar(tr);
  BOOST_TEST(std::abs(tr.total_area() - area0) <= 1e-11 * area0);
  BOOST_TEST_MESSAGE(name << ": F=" << sm.number_of_faces() << " flips=" << st.flips
                          << " blocked=" << st.blocked << " rounding ties=" << st.rounding_ties);
}
} // namespace

// A zero-area face (collinear corners): the Delaunay signs of its edges are
// zero (treated as Delaunay, never flipped), also through the cache, which
// skips the validity tests only when every face is valid.
BOOST_AUTO_TEST_CASE(delaunay_signs_next_to_a_degenerate_face) {
  const Mesh sm = load<Mesh>(std::string(IP_TEST_DATA) + "/bad/degenerate_face.off");
  Tr tr(sm);
  BOOST_TEST_REQUIRE(tr.is_valid(), tr.error());
  BOOST_TEST(!tr.has_valid_triangles());
  std::size_t interior = 0;
  for (auto e : tr.mesh().edges()) {
    if (tr.is_border(e)) continue;
    ++interior;
    const Tr::Diamond d = tr.diamond(e);
    const bool valid = IP::is_valid_triangle(d.l_ij, d.l_jk, d.l_ki) &&
                       IP::is_valid_triangle(d.l_ij, d.l_lj, d.l_il);
    BOOST_TEST(tr.cached_delaunay_sign(e) ==
               IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
    if (!valid) BOOST_TEST(tr.cached_delaunay_sign(e) == CGAL::ZERO);
  }
  BOOST_TEST(interior == 3u);
  const IP::Delaunay_flip_statistics st = IP::make_planar_intrinsic_Delaunay(tr);
  BOOST_TEST(st.flips == 0u);
}

namespace {
// has_non_Delaunay_edge() (from the cached signs, computing the missing ones)
// against the free predicate on every diamond, and number_of_border_edges()
// against a count; `name` for messages
void check_non_Delaunay_scan(Tr& tr, const std::string& name) {
  std::size_t negative = 0, border = 0;
  for (auto e : tr.mesh().edges()) {
    if (tr.is_border(e)) {
      ++border;
      continue;
    }
    const Tr::Diamond d = tr.diamond(e);
    negative += IP::delaunay_sign(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj) == CGAL::NEGATIVE;
  }
  BOOST_TEST(tr.has_non_Delaunay_edge() == (negative > 0), name << ": " << negative);
  BOOST_TEST(border == tr.number_of_border_edges(), name);
}
} // namespace

// The verification pass's scan: on fresh triangulations (no sign cached),
// after Delaunay flipping (every interior sign cached; non-Delaunay edges
// left only where blocked or a rounding tie) and after a few more flips
// (which forget the signs of their diamonds); on the repository meshes, a
// mesh with a zero-area face (signs zero) and tiny and huge scales.
BOOST_AUTO_TEST_CASE(non_Delaunay_scan_matches_the_predicate) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  for (const std::string& name : kRepoMeshes)
    meshes.emplace_back(name, load<Mesh>(repo_mesh(name)));
  meshes.emplace_back("degenerate_face",
                      load<Mesh>(std::string(IP_TEST_DATA) + "/bad/degenerate_face.off"));
  for (const double scale : {0x1p-210, 0x1p+210}) {
    Mesh m = load<Mesh>(repo_mesh("optcuts_cat"));
    for (auto v : m.vertices())
      m.point(v) = CGAL::ORIGIN + scale * (m.point(v) - CGAL::ORIGIN);
    meshes.emplace_back("optcuts_cat scaled", m);
  }
  std::size_t with_non_delaunay = 0;
  for (auto& nm : meshes) {
    Tr tr(nm.second);
    BOOST_TEST_REQUIRE(tr.is_valid(), nm.first << ": " << tr.error());
    with_non_delaunay += tr.has_non_Delaunay_edge();
    {
      Tr fresh(nm.second);
      check_non_Delaunay_scan(fresh, nm.first);
    }
    const IP::Delaunay_flip_statistics st = IP::make_planar_intrinsic_Delaunay(tr);
    BOOST_TEST(tr.has_non_Delaunay_edge() == (st.blocked + st.rounding_ties > 0), nm.first);
    check_non_Delaunay_scan(tr, nm.first + " after Delaunay flipping");
    std::size_t flips = 0;
    for (auto e : tr.mesh().edges())
      if (flips < 5 && !tr.is_border(e) && tr.check_flip(e) == IP::Flip_status::OK) {
        tr.flip(e);
        ++flips;
      }
    check_non_Delaunay_scan(tr, nm.first + " after flips");
  }
  BOOST_TEST(with_non_delaunay > 3u); // (the input meshes are mostly not Delaunay)
}

BOOST_AUTO_TEST_CASE(planar_delaunay_on_repository_meshes) {
  for (const std::string& name : kRepoMeshes)
    check_delaunay_result(load<Mesh>(repo_mesh(name)), name);
}

// Full sweep over the shared corpus (meshes under 5k faces); skipped in the
// default run, executed by the CTest entry labelled "corpus".
BOOST_AUTO_TEST_CASE(planar_delaunay_corpus_sweep, *boost::unit_test::disabled()) {
  namespace fs = std::filesystem;
  const std::vector<fs::path> files = ip_test::corpus_files("planar_delaunay_corpus_sweep");
  if (files.empty()) return;
  std::size_t tested = 0;
  for (const fs::path& p : files) {
    Mesh sm;
    if (!CGAL::IO::read_polygon_mesh(p.string(), sm)) continue;
    if (sm.number_of_faces() >= 5000) continue;
    check_delaunay_result(sm, p.stem().string());
    ++tested;
  }
  BOOST_TEST(tested > 10u);
}

// The defined answers at the limits of double (see flipped_length()): a
// flipped diagonal above the largest double is +inf and refused as a
// degenerate result; a huge but representable one is finite and accepted.
BOOST_AUTO_TEST_CASE(flipped_length_at_the_limits_of_double) {
  Tr::Diamond d{};
  d.l_ij = 1e300; // the short diagonal of a rhombus of side 1.5e308
  d.l_jk = d.l_ki = d.l_il = d.l_lj = 1.5e308;
  BOOST_TEST_REQUIRE(IP::is_strictly_convex_diamond(d.l_ij, d.l_jk, d.l_ki, d.l_il, d.l_lj));
  const double n = Tr::flipped_length(d); // about 3e308
  BOOST_TEST(std::isinf(n));
  BOOST_TEST(!Tr::flipped_triangles_are_valid(d, n));
  d.l_jk = d.l_ki = d.l_il = d.l_lj = 1e300; // a square of side 1e300
  d.l_ij = std::sqrt(2.0) * 1e300;
  const double m = Tr::flipped_length(d);
  BOOST_TEST(std::isfinite(m));
  BOOST_TEST(std::abs(m / (std::sqrt(2.0) * 1e300) - 1) < 1e-15);
  BOOST_TEST(Tr::flipped_triangles_are_valid(d, m));
}

#if defined(__SSE2__)
// With flush-to-zero and denormals-are-zero set by the caller, the entry
// points still see subnormal lengths as positive (the guard of
// internal/float_environment.h), and the caller's setting comes back.
BOOST_AUTO_TEST_CASE(entry_points_see_subnormals_under_ftz_daz) {
  typedef IP::internal::Default_subnormals_guard Guard;
  const unsigned saved = _mm_getcsr();
  volatile double tiny = std::numeric_limits<double>::denorm_min() * 3; // (before FTZ)
  _mm_setcsr(saved | Guard::flush_to_zero | Guard::denormals_are_zero);
  const bool positive_under_daz = tiny > 0;
  BOOST_TEST(!positive_under_daz); // DAZ: the subnormal compares as 0
  {
    const Guard guard;
    const double t = tiny;
    const bool positive = t > 0;
    BOOST_TEST(positive);
    BOOST_TEST(IP::is_valid_triangle(t, t, t));
  }
  BOOST_TEST((_mm_getcsr() & (Guard::flush_to_zero | Guard::denormals_are_zero)) ==
             (Guard::flush_to_zero | Guard::denormals_are_zero));
  // a smoke test of a guarded construction under the caller's FTZ/DAZ (this mesh has
  // no subnormal length): the same lengths
  const Mesh m = load(repo_mesh("optcuts_cat"));
  const Tr plain_tr = [&] {
    _mm_setcsr(saved);
    return Tr(m);
  }();
  _mm_setcsr(saved | Guard::flush_to_zero | Guard::denormals_are_zero);
  const Tr ftz_tr(m);
  _mm_setcsr(saved);
  BOOST_TEST_REQUIRE(ftz_tr.is_valid());
  bool same = true;
  for (auto e : plain_tr.mesh().edges())
    same = same && plain_tr.length(e) == ftz_tr.length(e);
  BOOST_TEST(same);
}
#endif

// ---------------------------------------------------------------------------
// (formerly test_mollification.cpp, merged into this executable to save a CGAL compilation)
// zero-length edge, a zero-area (collinear) face and a needle, and on the
// corpus mesh with 200 zero-area faces. Invariants, computed here from the
// input coordinates: the mollified lengths are the input lengths + delta,
// every face has the margin; for every energy with flips the result is OK,
// lengths finite and triangles strictly valid, UVs finite, no inverted
// triangle, and the common subdivision's 3D area equals the input area with
// every vertex on the boundary of the input face its piece belongs to. Off
// by default: the same meshes are then refused, naming the element (also
// through Intrinsic_parameterizer_3 and CGAL's parameterize()).
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Common_subdivision.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_parameterizer_3.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/bounding_box.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "test_support.h"

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef IP::Intrinsic_triangulation<> Tr;

namespace {

std::string data(const std::string& name) {
  return std::string(IP_TEST_DATA) + "/" + name;
}

// the small meshes: a zero-length edge, a collinear face, a needle (legal)
const char* const small_meshes[] = {
    "degenerate/zero_length_edge_grid.off", "degenerate/collinear_face_grid.off",
    "degenerate/needle_grid.off", "bad/zero_length_edge.off", "bad/degenerate_face.off"};

double length3(const Point_3& a, const Point_3& b) {
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
}

double area3(const Point_3& a, const Point_3& b, const Point_3& c) {
  return 0.5 * std::sqrt(CGAL::to_double(CGAL::cross_product(b - a, c - a).squared_length()));
}

double input_area(const Mesh& m) {
  double A = 0;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    A += area3(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
  }
  return A;
}

double bbox_diagonal(const Mesh& m) {
  const auto b = CGAL::bounding_box(m.points().begin(), m.points().end());
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// every length finite and positive, every triangle strictly valid (exactly)
void check_lengths(const Tr& tr, const std::string& label) {
  for (auto e : tr.mesh().edges())
    BOOST_TEST((std::isfinite(tr.length(e)) && tr.length(e) > 0),
               label << ": edge " << e.idx() << " length " << tr.length(e));
  Tr::face_descriptor bad;
  BOOST_TEST(tr.has_valid_triangles(&bad), label << ": face " << bad.idx() << " is not valid");
}

// The subdivision's vertices lie on the boundary of their piece's input face
// (an input vertex of it, or a crossing on one of its edges at the point
// interpolated along that edge), and the pieces' 3D areas add up to the
// input area.
void check_subdivision(const Mesh& in, const IP::Common_subdivision& cs, const std::string& label) {
  BOOST_TEST_REQUIRE(cs.is_valid(), label << ": " << cs.error());
  const auto& sm = cs.mesh();
  const auto in_face = cs.input_face_map();
  const double tol = 1e-12 * bbox_diagonal(in);
  double A = 0;
  std::size_t off_face = 0, non_finite_uv = 0;
  for (auto f : sm.faces()) {
    const auto h = sm.halfedge(f);
    const auto a = sm.source(h), b = sm.target(h), c = sm.target(sm.next(h));
    A += area3(sm.point(a), sm.point(b), sm.point(c));
    const Mesh::Face_index F(static_cast<Mesh::size_type>(in_face[f]));
    std::vector<std::size_t> corners;
    for (auto v : CGAL::vertices_around_face(in.halfedge(F), in))
      corners.push_back(v.idx());
    auto is_corner = [&](std::size_t i) {
      return std::find(corners.begin(), corners.end(), i) != corners.end();
    };
    for (auto v : {a, b, c}) {
      const IP::Subdivision_vertex_location loc = cs.location(v);
      bool on = false;
      if (loc.is_input_vertex()) {
        on = is_corner(loc.input_vertex) &&
             length3(sm.point(v), in.point(Mesh::Vertex_index(
                                      static_cast<Mesh::size_type>(loc.input_vertex)))) <= tol;
      } else if (is_corner(loc.edge_source) && is_corner(loc.edge_target) &&
                 loc.edge_parameter >= 0 && loc.edge_parameter <= 1) {
        const Point_3 p =
            in.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(loc.edge_source)));
        const Point_3 q =
            in.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(loc.edge_target)));
        const double t = loc.edge_parameter;
        const Point_3 x(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()),
                        p.z() + t * (q.z() - p.z()));
        on = length3(sm.point(v), x) <= tol;
      }
      off_face += on ? 0 : 1;
      if (cs.has_uv()) {
        const auto uv = get(cs.uv_map(), v);
        non_finite_uv += std::isfinite(uv.x()) && std::isfinite(uv.y()) ? 0 : 1;
      }
    }
  }
  const double A_in = input_area(in);
  BOOST_TEST(std::abs(A - A_in) <= 1e-12 * A_in,
             label << ": subdivision area " << A << " vs input area " << A_in);
  BOOST_TEST(off_face == 0u, label << ": " << off_face << " corners off their input face");
  BOOST_TEST(non_finite_uv == 0u, label);
}

template <class Energy>
void run_energy(const Mesh& mesh, const std::string& label) {
  const std::string l = label + " " + Energy::name();
  auto uv =
      const_cast<Mesh&>(mesh).add_property_map<Mesh::Vertex_index, K::Point_2>("v:test_uv").first;
  const auto res =
      IP::parameterize(mesh, Energy(), uv, IP::Parameterization_options().set_mollify(true));
  BOOST_TEST_REQUIRE(res.ok(), l << ": " << res.code << ": " << res.message);
  BOOST_TEST(res.mollified);
  BOOST_TEST((std::isfinite(res.mollification_delta) && res.mollification_delta >= 0));
  BOOST_TEST(std::isfinite(res.energy), l);
  BOOST_TEST(res.inverted_triangles == 0u, l);
  BOOST_TEST(res.degenerate_uv_triangles == 0u, l);
  for (const Eigen::Vector2d& p : res.uv)
    BOOST_TEST_REQUIRE(p.allFinite(), l << ": a UV is not finite");
  check_lengths(*res.triangulation, l);
  BOOST_TEST(res.triangulation->is_mollified());
  if (res.triangulation_changed) {
    BOOST_TEST_REQUIRE(res.subdivision != nullptr, l << ": " << res.subdivision_error);
    check_subdivision(mesh, *res.subdivision, l);
    BOOST_TEST(std::isfinite(res.textured_mesh_energy.reported), l);
  }
  const_cast<Mesh&>(mesh).remove_property_map(uv);
}

} // namespace

// delta is the smallest that gives every face the margin: the lengths are the
// input lengths + delta, every corner has l_ij + l_jk - l_ki >= eps, and for
// an exactly degenerate face (excess 0) delta equals eps.
BOOST_AUTO_TEST_CASE(mollify_adds_the_smallest_delta) {
  for (const char* name : small_meshes) {
    const Mesh mesh = ip_test::load(data(name));
    Tr tr(mesh);
    BOOST_TEST_REQUIRE(tr.is_valid(), name);
    const Tr before = tr;
    const double delta = tr.mollify();
    BOOST_TEST_REQUIRE(tr.is_valid(), name << ": " << tr.error());
    BOOST_TEST(tr.is_mollified());
    BOOST_TEST(tr.mollification_delta() == delta);
    double mean = 0;
    for (auto e : mesh.edges())
      mean += length3(mesh.point(mesh.source(mesh.halfedge(e))),
                      mesh.point(mesh.target(mesh.halfedge(e))));
    mean /= double(mesh.number_of_edges());
    const double eps = 1e-6 * mean;
    BOOST_TEST(std::abs(tr.mollification_margin() - eps) <= 1e-12 * eps, name);
    BOOST_TEST(delta > 0, name); // each has a face below the margin
    // an excess of 3D points is >= 0 but for rounding (eps: the library's, summed in its order)
    BOOST_TEST(delta <= tr.mollification_margin() * (1 + 1e-9), name << ": " << delta);
    double min_excess = HUGE_VAL, min_excess_before = HUGE_VAL;
    for (auto f : tr.mesh().faces()) {
      const auto L = tr.face_lengths(tr.mesh().halfedge(f));
      const auto B = before.face_lengths(before.mesh().halfedge(f));
      for (int c = 0; c < 3; ++c) {
        BOOST_TEST(L[c] == B[c] + delta, name);
        min_excess = (std::min)(min_excess, L[c] + L[(c + 1) % 3] - L[(c + 2) % 3]);
        min_excess_before = (std::min)(min_excess_before, B[c] + B[(c + 1) % 3] - B[(c + 2) % 3]);
      }
    }
    BOOST_TEST(min_excess >= eps * (1 - 1e-9), name << ": min excess " << min_excess);
    BOOST_TEST(std::abs(delta - (eps - min_excess_before)) <= 1e-9 * eps, name);
    check_lengths(tr, name);
    // a second call changes nothing
    BOOST_TEST(tr.mollify() == delta);
    BOOST_TEST(tr.length(*tr.mesh().edges().begin()) ==
               before.length(*before.mesh().edges().begin()) + delta);
  }
  // exactly degenerate: delta == eps
  Tr z(ip_test::load(data("degenerate/zero_length_edge_grid.off")));
  const double dz = z.mollify();
  BOOST_TEST(dz == z.mollification_margin());
}

// A margin below the rounding of the lengths: l + delta rounds back to l on
// the collinear face, so delta is doubled until every triangle is strictly
// valid (exactly).
BOOST_AUTO_TEST_CASE(mollify_with_a_margin_below_rounding) {
  Tr tr(ip_test::load(data("degenerate/collinear_face_grid.off")));
  const double delta = tr.mollify(1e-18);
  BOOST_TEST_REQUIRE(tr.is_valid(), tr.error());
  BOOST_TEST(delta > tr.mollification_margin()); // doubled at least once
  BOOST_TEST(delta < 1e-9);
  check_lengths(tr, "margin 1e-18");
}

// A mesh whose faces all have the margin is not changed.
BOOST_AUTO_TEST_CASE(mollify_leaves_good_meshes_alone) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("instyx_hemisphere_small"));
  Tr tr(mesh);
  const Tr before = tr;
  BOOST_TEST(tr.mollify() == 0.0);
  BOOST_TEST(tr.is_mollified());
  for (auto e : tr.mesh().edges())
    BOOST_TEST(tr.length(e) == before.length(e));
}

BOOST_AUTO_TEST_CASE(mollify_refuses_what_it_cannot_repair) {
  Mesh m; // every edge of zero length
  const auto a = m.add_vertex({1, 1, 1}), b = m.add_vertex({1, 1, 1}), c = m.add_vertex({1, 1, 1});
  m.add_face(a, b, c);
  Tr tr(m);
  BOOST_TEST_REQUIRE(tr.is_valid());
  tr.mollify();
  BOOST_TEST(!tr.is_valid());
  BOOST_TEST(tr.error().find("zero length") != std::string::npos, tr.error());

  Tr t2(ip_test::load(data("degenerate/needle_grid.off")));
  t2.mollify(-1);
  BOOST_TEST(!t2.is_valid());
  BOOST_TEST(t2.error().find("margin") != std::string::npos, t2.error());

  const Mesh mesh = ip_test::load(data("degenerate/needle_grid.off"));
  auto uv = const_cast<Mesh&>(mesh).add_property_map<Mesh::Vertex_index, K::Point_2>("v:u").first;
  const auto res = IP::parameterize(
      mesh, IP::Harmonic_energy(), uv,
      IP::Parameterization_options().set_mollify(true).set_mollification_margin(2));
  BOOST_TEST(res.code == IP::Error_code::INVALID_OPTION);
  BOOST_TEST(res.message.find("mollification_margin") != std::string::npos, res.message);
}

// Off by default: the degenerate meshes are refused, naming the element.
BOOST_AUTO_TEST_CASE(off_by_default_refuses) {
  struct Case {
    const char* file;
    const char* element;
  };
  for (const Case& c : {Case{"degenerate/zero_length_edge_grid.off", "edge (14,15)"},
                        Case{"degenerate/collinear_face_grid.off", "face 12"}}) {
    Mesh mesh = ip_test::load(data(c.file));
    auto uv = mesh.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
    const auto res = IP::parameterize(mesh, IP::Symmetric_Dirichlet_energy(), uv);
    BOOST_TEST(res.code == IP::Error_code::INVALID_INPUT, c.file);
    BOOST_TEST(res.message.find(c.element) != std::string::npos, c.file << ": " << res.message);
    BOOST_TEST(!res.mollified);
  }
}

// Every energy with flips on the small meshes: see the file comment.
BOOST_AUTO_TEST_CASE(every_energy_with_flips) {
  for (const char* name : small_meshes) {
    const Mesh mesh = ip_test::load(data(name));
    run_energy<IP::Harmonic_energy>(mesh, name);
    run_energy<IP::Conformal_energy>(mesh, name);
    run_energy<IP::Symmetric_Dirichlet_energy>(mesh, name);
    run_energy<IP::ARAP_energy>(mesh, name);
  }
}

// The corpus mesh with 200 exactly zero-area faces at its poles (refused,
// or without a subdivision, before mollification).
BOOST_AUTO_TEST_CASE(capsule_with_zero_area_faces) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("trimesh_capsule"));
  run_energy<IP::Harmonic_energy>(mesh, "trimesh_capsule");
  run_energy<IP::Symmetric_Dirichlet_energy>(mesh, "trimesh_capsule");
}

// The CGAL Parameterizer_3 model: the same option, through CGAL's parameterize().
BOOST_AUTO_TEST_CASE(cgal_parameterizer_with_mollification) {
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef IP::Intrinsic_parameterizer_3<Mesh> Parameterizer;
  Mesh mesh = ip_test::load(data("degenerate/zero_length_edge_grid.off"));
  auto uv = mesh.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
  const auto bhd = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  Parameterizer refusing; // library default: refused, naming the edge
  BOOST_TEST(SMP::parameterize(mesh, refusing, bhd, uv) == SMP::ERROR_WRONG_PARAMETER);
  BOOST_TEST(refusing.error_message().find("edge (14,15)") != std::string::npos,
             refusing.error_message());
  for (bool flips : {false, true}) {
    Parameterizer p(Parameterizer::default_options().set_mollify(true).set_flips(flips));
    const SMP::Error_code code = SMP::parameterize(mesh, p, bhd, uv);
    // with flips the UVs on the mesh's own faces may invert (documented); without, OK
    if (!flips) BOOST_TEST(code == SMP::OK, p.error_message());
    BOOST_TEST_REQUIRE(p.has_result());
    BOOST_TEST(p.result().mollification_delta == p.result().mollification_margin);
    BOOST_TEST(p.result().inverted_triangles == 0u);
    for (auto v : mesh.vertices())
      BOOST_TEST_REQUIRE((std::isfinite(uv[v].x()) && std::isfinite(uv[v].y())));
    check_lengths(*p.triangulation(), flips ? "parameterizer, flips" : "parameterizer");
  }
}
