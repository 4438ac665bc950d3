// Tests of intrinsic mollification (Intrinsic_triangulation::mollify(),
// Parameterization_options::mollify) on small committed meshes with a
// zero-length edge, a zero-area (collinear) face and a needle, and on the
// corpus mesh with 200 zero-area faces. Invariants, computed here from the
// input coordinates: the mollified lengths are the input lengths + delta,
// every face has the margin; for every energy with flips the result is OK,
// lengths finite and triangles strictly valid, UVs finite, no inverted
// triangle, and the common subdivision's 3D area equals the input area with
// every vertex on the boundary of the input face its piece belongs to. Off
// by default: the same meshes are then refused, naming the element (also
// through Intrinsic_parameterizer_3 and CGAL's parameterize()).
#define BOOST_TEST_MODULE test_mollification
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
