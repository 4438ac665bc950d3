// The public API as a CGAL user meets it: the texture-ready result of
// parameterize() and its export, CGAL named parameters, Polyhedron_3 and
// exact-constructions input, energies defined by the user and run through
// Algorithm 1, and the Parameterizer_3 contract of Intrinsic_parameterizer_3
// (OK only when no face of the user's mesh is inverted) on Surface_mesh,
// Polyhedron_3 and Seam_mesh, through CGAL's own
// Surface_mesh_parameterization::parameterize().
#define BOOST_TEST_MODULE test_api
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/IO/write_stats_json.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_parameterizer_3.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Isotropic_energy_base.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/property_map/property_map.hpp>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
using ip_test::Mesh;
typedef CGAL::Epick::Point_2 Point_2;
typedef CGAL::Polyhedron_3<CGAL::Epick> Polyhedron;

namespace {

const char* const repository_meshes[] = {"optcuts_cat", "cgal_nefertiti", "instyx_cathead",
                                         "cgal_patch-20", "libigl_grid"};

template <class M>
M load_mesh(const std::string& name) {
  return ip_test::load<M>(ip_test::repo_mesh(name));
}

// The UVs of a result as a vertex property map of `mesh`.
Mesh::Property_map<Mesh::Vertex_index, Point_2> uv_property(Mesh& mesh) {
  return mesh.add_property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
}

bool same_uvs(const IP::UV_map& a, const IP::UV_map& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x() != b[i].x() || a[i].y() != b[i].y()) return false;
  return true;
}

// The faces of `tm` that the UV map `uv` (vertex -> Point_2) leaves not
// counter-clockwise, by CGAL's exact orientation predicate: the test's own
// count, independent of the package's.
template <class TM, class UVMap>
std::size_t not_ccw_faces(const TM& tm, const UVMap& uv) {
  std::size_t n = 0;
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const Point_2 a = get(uv, target(h, tm)), b = get(uv, target(next(h, tm), tm)),
                  c = get(uv, target(next(next(h, tm), tm), tm));
    if (CGAL::orientation(a, b, c) != CGAL::LEFT_TURN) ++n;
  }
  return n;
}

// A user energy with an area-preserving term: MIPS (conformal distortion)
// plus (det J + 1/det J) / 2 (area distortion), a barrier minimal (= 2) on
// rotations only. Written from psi(s1, s2) with Isotropic_energy_base.
class Area_preserving_energy : public IP::Isotropic_energy_base<Area_preserving_energy> {
 public:
  static constexpr bool is_quadratic = false;
  static constexpr bool needs_fixed_boundary = false;
  static constexpr bool is_barrier = true;
  static constexpr bool report_divided_by_uv_area = false;
  static constexpr IP::Optimizer_kind default_optimizer = IP::Optimizer_kind::Newton;
  static const char* name() { return "mips_area"; }
  double psi(double s1, double s2) const {
    return 0.5 * (s1 / s2 + s2 / s1) + 0.5 * (s1 * s2 + 1 / (s1 * s2));
  }
  Eigen::Vector2d psi_gradient(double s1, double s2) const {
    return Eigen::Vector2d(0.5 * (1 / s2 - s2 / (s1 * s1)) + 0.5 * (s2 - 1 / (s1 * s1 * s2)),
                           0.5 * (1 / s1 - s1 / (s2 * s2)) + 0.5 * (s1 - 1 / (s1 * s2 * s2)));
  }
  Eigen::Matrix2d psi_hessian(double s1, double s2) const {
    Eigen::Matrix2d H;
    const double c = 0.5 * (-1 / (s1 * s1) - 1 / (s2 * s2)) + 0.5 * (1 + 1 / (s1 * s1 * s2 * s2));
    H << s2 / (s1 * s1 * s1) + 1 / (s1 * s1 * s1 * s2), c, c,
        s1 / (s2 * s2 * s2) + 1 / (s1 * s2 * s2 * s2);
    return H;
  }
};

} // namespace

// ---------------------------------------------------------------------------
// the texture-ready result

// For every energy: the result carries the common subdivision once an edge
// flipped; its area is the input area, its energy (from its own positions
// and UVs) the result's, and its UVs at the input vertices the result's.
// Tracking the input edges changes nothing in the optimization.
template <class Energy>
void check_texture_ready(const std::string& name) {
  BOOST_TEST_CONTEXT(name << ", " << Energy::name()) {
    Mesh mesh = load_mesh<Mesh>(name);
    auto uv = uv_property(mesh);
    const auto res = IP::parameterize(mesh, Energy(), uv);
    BOOST_TEST_REQUIRE(res.ok(), res.message);
    BOOST_TEST_REQUIRE(res.has_texture_data());
    BOOST_TEST(res.triangulation_changed ==
               (res.alternation.total_flips > 0 || res.alternation.initial_delaunay.flips > 0));
    const double area = CGAL::Polygon_mesh_processing::area(mesh);
    if (res.triangulation_changed) {
      BOOST_TEST_REQUIRE(res.subdivision != nullptr, res.subdivision_error);
      const IP::Common_subdivision& sub = *res.subdivision;
      BOOST_TEST(std::abs(CGAL::Polygon_mesh_processing::area(sub.mesh()) - area) <= 1e-12 * area);
      for (std::size_t i = 0; i < res.uv.size(); ++i) {
        const Point_2 p = get(sub.uv_map(), IP::Common_subdivision::vertex_descriptor(i));
        BOOST_TEST((p.x() == res.uv[i].x() && p.y() == res.uv[i].y()));
      }
    } else {
      BOOST_TEST(res.subdivision == nullptr);
    }
    const double scale = std::max(std::abs(res.energy), 1e-6);
    BOOST_TEST(std::abs(res.textured_mesh_energy.reported - res.energy) <= 1e-9 * scale);
    BOOST_TEST(res.face_density.size() == res.triangulation->number_of_faces());

    const auto bare = IP::parameterize(
        mesh, Energy(), uv, IP::Parameterization_options().set_common_subdivision(false));
    BOOST_TEST_REQUIRE(bare.ok(), bare.message);
    BOOST_TEST(!bare.has_texture_data());
    BOOST_TEST(bare.subdivision == nullptr);
    BOOST_TEST(bare.energy == res.energy);
    BOOST_TEST(same_uvs(bare.uv, res.uv));
  }
}

BOOST_AUTO_TEST_CASE(texture_ready_result_for_every_energy) {
  for (const char* name : {"optcuts_cat", "cgal_nefertiti"}) {
    check_texture_ready<IP::Harmonic_energy>(name);
    check_texture_ready<IP::Conformal_energy>(name);
    check_texture_ready<IP::Symmetric_Dirichlet_energy>(name);
    check_texture_ready<IP::ARAP_energy>(name);
  }
}

// write_parameterization() writes the files it reports, uv.obj holds the
// common subdivision after flips, and it refuses a result without texture
// data with a message saying what to do.
BOOST_AUTO_TEST_CASE(write_parameterization_writes_what_it_reports) {
  Mesh mesh = load_mesh<Mesh>("optcuts_cat");
  auto uv = uv_property(mesh);
  const auto res = IP::parameterize(mesh, IP::Symmetric_Dirichlet_energy(), uv);
  BOOST_TEST_REQUIRE(res.ok(), res.message);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "ip_test_api_write_parameterization";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const IP::IO::Export_report rep = IP::IO::write_parameterization(dir.string(), res);
  BOOST_TEST_REQUIRE(rep.ok, rep.message);
  BOOST_TEST(rep.uv_obj_is_common_subdivision == res.triangulation_changed);
  for (const std::string& f : rep.files)
    BOOST_TEST(std::filesystem::file_size(dir / f) > 0u, f);
  BOOST_TEST(rep.subdivision.vertices == res.subdivision->mesh().number_of_vertices());
  // stats.json names the files and the energy, bit-exact (shortest round trip)
  IP::IO::Run_information info;
  IP::IO::set_input_information(res, info);
  BOOST_TEST(info.vertices == mesh.number_of_vertices());
  const std::string json = IP::IO::stats_json(res, info, &rep);
  BOOST_TEST(json.find("\"uv_obj_is_common_subdivision\": true") != std::string::npos);
  std::string status_message;
  BOOST_TEST(IP::IO::stats_status(res, &rep, status_message) == "ok");

  const auto bare = IP::parameterize(mesh, IP::Symmetric_Dirichlet_energy(), uv,
                                     IP::Parameterization_options().set_common_subdivision(false));
  const IP::IO::Export_report refused = IP::IO::write_parameterization(dir.string(), bare);
  BOOST_TEST(!refused.ok);
  BOOST_TEST(refused.message.find("common_subdivision") != std::string::npos, refused.message);
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------
// CGAL signatures

// vertex_point_map: a Surface_mesh whose positions live in a property of its
// own (its internal points are all at the origin, which alone would be
// refused) gives the result of a mesh with those positions;
// vertex_index_map: a custom index map (reversed) changes nothing, vertex i
// of the result is still the i-th vertex.
BOOST_AUTO_TEST_CASE(named_parameters_point_and_index_maps) {
  const Mesh reference = load_mesh<Mesh>("optcuts_cat");
  Mesh mesh = reference;
  auto moved = mesh.add_property_map<Mesh::Vertex_index, CGAL::Epick::Point_3>("v:moved").first;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    moved[v] = mesh.point(v);
    mesh.point(v) = CGAL::ORIGIN;
  }
  Mesh ref_copy = reference;
  auto uv_ref = uv_property(ref_copy);
  auto uv = uv_property(mesh);
  const IP::Symmetric_Dirichlet_energy energy;
  const auto expected = IP::parameterize(ref_copy, energy, uv_ref);
  BOOST_TEST_REQUIRE(expected.ok(), expected.message);
  const auto refused = IP::parameterize(mesh, energy, uv);
  BOOST_TEST(refused.code == IP::Error_code::INVALID_INPUT);
  const auto res = IP::parameterize(mesh, energy, uv, IP::Parameterization_options(),
                                    CGAL::parameters::vertex_point_map(moved));
  BOOST_TEST_REQUIRE(res.ok(), res.message);
  BOOST_TEST(res.energy == expected.energy);
  BOOST_TEST(same_uvs(res.uv, expected.uv));

  auto reversed = mesh.add_property_map<Mesh::Vertex_index, std::size_t>("v:reversed").first;
  for (Mesh::Vertex_index v : mesh.vertices())
    reversed[v] = mesh.number_of_vertices() - 1 - std::size_t(v);
  const auto with_index =
      IP::parameterize(mesh, energy, uv, IP::Parameterization_options(),
                       CGAL::parameters::vertex_point_map(moved).vertex_index_map(reversed));
  BOOST_TEST_REQUIRE(with_index.ok(), with_index.message);
  BOOST_TEST(with_index.energy == expected.energy);
  BOOST_TEST(same_uvs(with_index.uv, expected.uv));
  std::size_t i = 0, equal = 0;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    equal += uv[v] == Point_2(expected.uv[i].x(), expected.uv[i].y());
    ++i;
  }
  BOOST_TEST(equal == mesh.number_of_vertices());
}

// Polyhedron_3 (no internal vertex index: a dynamic one is made) with a UV
// map from vertex handles: the Surface_mesh result, every energy.
template <class Energy>
void check_polyhedron(const Polyhedron& poly, const Mesh& mesh) {
  BOOST_TEST_CONTEXT(Energy::name()) {
    typedef boost::graph_traits<Polyhedron>::vertex_descriptor P_vertex;
    std::map<P_vertex, Point_2> uv_store;
    boost::associative_property_map<std::map<P_vertex, Point_2>> uv(uv_store);
    const auto res = IP::parameterize(poly, Energy(), uv);
    BOOST_TEST_REQUIRE(res.ok(), res.message);
    Mesh m = mesh;
    const auto expected = IP::parameterize(m, Energy(), uv_property(m));
    BOOST_TEST(res.energy == expected.energy);
    BOOST_TEST(same_uvs(res.uv, expected.uv));
    BOOST_TEST(uv_store.size() == poly.size_of_vertices());
  }
}

BOOST_AUTO_TEST_CASE(polyhedron_3_input) {
  // read from the file, as the Surface_mesh (copy_face_graph() may reorder)
  const Mesh mesh = load_mesh<Mesh>("optcuts_cat");
  const Polyhedron poly = load_mesh<Polyhedron>("optcuts_cat");
  BOOST_TEST_REQUIRE(poly.size_of_facets() == mesh.number_of_faces());
  check_polyhedron<IP::Harmonic_energy>(poly, mesh);
  check_polyhedron<IP::Conformal_energy>(poly, mesh);
  check_polyhedron<IP::Symmetric_Dirichlet_energy>(poly, mesh);
  check_polyhedron<IP::ARAP_energy>(poly, mesh);
}

// Exact-constructions input points: the result is templated on that kernel
// (its triangulation stores the exact points), the lengths are the rounded
// exact lengths, so the energy equals the inexact run to rounding; with the
// geom_traits named parameter the result uses the kernel given.
BOOST_AUTO_TEST_CASE(exact_constructions_input) {
  typedef CGAL::Epeck::Point_3 Exact_point;
  typedef CGAL::Surface_mesh<Exact_point> Exact_mesh;
  const Mesh mesh = load_mesh<Mesh>("optcuts_cat");
  Exact_mesh exact = load_mesh<Exact_mesh>("optcuts_cat");
  auto uv = exact.add_property_map<Exact_mesh::Vertex_index, CGAL::Epeck::Point_2>("v:uv").first;
  const auto res = IP::parameterize(exact, IP::Symmetric_Dirichlet_energy(), uv);
  static_assert(std::is_same<decltype(res), const IP::Parameterization_result<CGAL::Epeck>>::value);
  BOOST_TEST_REQUIRE(res.ok(), res.message);
  Mesh m = mesh;
  const auto expected = IP::parameterize(m, IP::Symmetric_Dirichlet_energy(), uv_property(m));
  BOOST_TEST(std::abs(res.energy - expected.energy) <= 1e-9 * expected.energy);
  BOOST_TEST_REQUIRE(res.subdivision != nullptr);
  BOOST_TEST(std::abs(CGAL::Polygon_mesh_processing::area(res.subdivision->mesh()) -
                      CGAL::Polygon_mesh_processing::area(mesh)) <=
             1e-12 * CGAL::Polygon_mesh_processing::area(mesh));
  BOOST_TEST(CGAL::to_double(uv[*exact.vertices().begin()].x()) == res.uv[0].x());

  const auto inexact =
      IP::parameterize(exact, IP::Symmetric_Dirichlet_energy(), uv, IP::Parameterization_options(),
                       CGAL::parameters::geom_traits(CGAL::Epick()));
  static_assert(
      std::is_same<decltype(inexact), const IP::Parameterization_result<CGAL::Epick>>::value);
  BOOST_TEST_REQUIRE(inexact.ok(), inexact.message);
  BOOST_TEST(std::abs(inexact.energy - expected.energy) <= 1e-9 * expected.energy);
}

// ---------------------------------------------------------------------------
// energies that plug in

// A user energy (the example custom_energy_MIPS.cpp, run by ctest, does the
// same for MIPS) runs through parameterize() with flips exactly like the
// built-in ones: Algorithm 1 lowers them below the positions-only optimum
// (the alternation never increases the energy), with no inverted triangle
// (both are barriers), and the flipped result textures exactly.
template <class Energy>
void check_user_energy(const std::string& name) {
  BOOST_TEST_CONTEXT(name << ", " << Energy::name()) {
    Mesh mesh = load_mesh<Mesh>(name);
    auto uv = uv_property(mesh);
    const auto positions_only =
        IP::parameterize(mesh, Energy(), uv, IP::Parameterization_options().set_flips(false));
    BOOST_TEST_REQUIRE(positions_only.ok(), positions_only.message);
    const auto flipped = IP::parameterize(mesh, Energy(), uv);
    BOOST_TEST_REQUIRE(flipped.ok(), flipped.message);
    BOOST_TEST(flipped.alternation.total_flips > 0u);
    BOOST_TEST(flipped.energy < positions_only.energy);
    BOOST_TEST(flipped.inverted_triangles == 0u);
    for (const IP::Outer_iteration_record& r : flipped.alternation.iterations)
      BOOST_TEST(r.energy_after_flips <= r.energy_after_positions);
    BOOST_TEST_REQUIRE(flipped.subdivision != nullptr);
    BOOST_TEST(std::abs(flipped.textured_mesh_energy.reported - flipped.energy) <=
               1e-9 * flipped.energy);
  }
}

BOOST_AUTO_TEST_CASE(user_energies_through_algorithm_1) {
  static_assert(IP::Energy_traits<Area_preserving_energy>::supported);
  static_assert(IP::Energy_traits<Area_preserving_energy>::structure ==
                IP::Energy_structure::General);
  static_assert(!IP::Energy_traits<Area_preserving_energy>::decreasing_flips_are_Delaunay);
  for (const char* name : {"optcuts_cat", "cgal_nefertiti"}) {
    check_user_energy<Area_preserving_energy>(name);
  }
}

// ---------------------------------------------------------------------------
// Intrinsic_parameterizer_3 keeps the Parameterizer_3 contract

// Through CGAL's parameterize(), for every energy with and without flips:
// OK exactly when no face of the user's mesh (counted here with CGAL's exact
// orientation on the written UVs) and no intrinsic triangle is inverted or
// degenerate; positions-only (the default) writes parameterize()'s
// optimum; the energy on the mesh's faces is reported.
template <class Energy, class TM>
void check_adapter_contract(TM& tm, const std::string& what, std::size_t& not_ok) {
  typedef typename boost::graph_traits<TM>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  for (bool flips : {false, true}) {
    BOOST_TEST_CONTEXT(what << ", " << Energy::name() << (flips ? ", flips" : ", positions only")) {
      std::unordered_map<vertex_descriptor, Point_2> uv_store;
      boost::associative_property_map<std::unordered_map<vertex_descriptor, Point_2>> uv(uv_store);
      const halfedge_descriptor bhd = CGAL::Polygon_mesh_processing::longest_border(tm).first;
      typedef IP::Intrinsic_parameterizer_3<TM, Energy> Parameterizer;
      Parameterizer p(Parameterizer::default_options().set_flips(flips));
      const SMP::Error_code code = SMP::parameterize(tm, p, bhd, uv);
      BOOST_TEST_REQUIRE(p.has_result(), p.error_message());
      const std::size_t bad_faces = not_ccw_faces(tm, uv);
      const IP::Orientation_count& reported = p.inverted_input_faces();
      BOOST_TEST(reported.not_positive() == bad_faces);
      const bool intrinsic_ok =
          p.result().inverted_triangles == 0 && p.result().degenerate_uv_triangles == 0;
      BOOST_TEST((code == SMP::OK) == (bad_faces == 0 && intrinsic_ok), p.error_message());
      if (code != SMP::OK) {
        ++not_ok;
        BOOST_TEST(code == SMP::ERROR_NO_1_TO_1_MAPPING);
        BOOST_TEST(p.error_message().find("inverted") != std::string::npos, p.error_message());
      }
      if (!flips) {
        // the map on the mesh's faces is the result itself
        BOOST_TEST(p.result().alternation.total_flips == 0u);
        BOOST_TEST(std::abs(p.input_faces_energy() - p.result().energy) <=
                   1e-12 * std::max(1.0, std::abs(p.result().energy)));
      }
      if (Energy::is_barrier && !flips) BOOST_TEST(code == SMP::OK);
    }
  }
}

template <class TM>
void check_adapter_contract_all_energies(TM& tm, const std::string& what, std::size_t& not_ok) {
  check_adapter_contract<IP::Harmonic_energy>(tm, what, not_ok);
  check_adapter_contract<IP::Conformal_energy>(tm, what, not_ok);
  check_adapter_contract<IP::Symmetric_Dirichlet_energy>(tm, what, not_ok);
  check_adapter_contract<IP::ARAP_energy>(tm, what, not_ok);
}

BOOST_AUTO_TEST_CASE(parameterizer_3_contract_on_surface_mesh_and_polyhedron) {
  std::size_t not_ok = 0;
  for (const char* name : repository_meshes) {
    Mesh mesh = load_mesh<Mesh>(name);
    check_adapter_contract_all_energies(mesh, std::string(name) + " (Surface_mesh)", not_ok);
  }
  Polyhedron poly = load_mesh<Polyhedron>("cgal_nefertiti");
  check_adapter_contract_all_energies(poly, "cgal_nefertiti (Polyhedron_3)", not_ok);
  BOOST_TEST_MESSAGE(not_ok << " runs answered ERROR_NO_1_TO_1_MAPPING");
}

// A closed mesh made with CGAL (an icosahedron, Loop-subdivided three times:
// 1280 faces, genus 0) cut open along a seam read from a selection file in
// the format of CGAL's Surface_mesh_parameterization examples (two lines,
// then the seam edges as vertex index pairs): a path of edges between two
// opposite vertices, which leaves a disk. Through CGAL's parameterize() on
// the Seam_mesh, the contract holds for every energy, with and without flips.
BOOST_AUTO_TEST_CASE(parameterizer_3_contract_on_a_seam_mesh) {
  typedef boost::graph_traits<Mesh>::vertex_descriptor SM_vertex;
  typedef boost::graph_traits<Mesh>::edge_descriptor SM_edge;
  Mesh sphere;
  CGAL::make_icosahedron(sphere, CGAL::Epick::Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(sphere, CGAL::parameters::number_of_iterations(3));
  BOOST_TEST_REQUIRE(CGAL::is_closed(sphere));
  // the seam: a breadth-first path from vertex 0 to the vertex farthest from it
  std::vector<SM_vertex> parent(sphere.number_of_vertices());
  std::vector<bool> seen(sphere.number_of_vertices(), false);
  std::vector<SM_vertex> queue = {SM_vertex(0)};
  seen[0] = true;
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (SM_vertex w : CGAL::vertices_around_target(sphere.halfedge(queue[q]), sphere))
      if (!seen[w]) {
        seen[w] = true;
        parent[w] = queue[q];
        queue.push_back(w);
      }
  const std::filesystem::path selection =
      std::filesystem::temp_directory_path() / "ip_test_api_sphere.selection.txt";
  std::size_t seam_edges = 0;
  {
    std::ofstream out(selection);
    out << "\n\n";
    for (SM_vertex v = queue.back(); v != SM_vertex(0); v = parent[v], ++seam_edges)
      out << std::size_t(v) << " " << std::size_t(parent[v]) << " ";
    out << "\n";
  }
  BOOST_TEST_REQUIRE(seam_edges >= 5u);

  typedef Mesh::Property_map<SM_edge, bool> Seam_edge_pmap;
  typedef Mesh::Property_map<SM_vertex, bool> Seam_vertex_pmap;
  typedef CGAL::Seam_mesh<Mesh, Seam_edge_pmap, Seam_vertex_pmap> Seam;
  Seam_edge_pmap seam_edge = sphere.add_property_map<SM_edge, bool>("e:on_seam", false).first;
  Seam_vertex_pmap seam_vertex = sphere.add_property_map<SM_vertex, bool>("v:on_seam", false).first;
  Seam seam(sphere, seam_edge, seam_vertex);
  seam.add_seams(selection.string().c_str());
  BOOST_TEST_REQUIRE(seam.number_of_seam_edges() == seam_edges);
  BOOST_TEST(num_vertices(seam) == sphere.number_of_vertices() + seam_edges - 1);
  std::size_t not_ok = 0;
  check_adapter_contract_all_energies(seam, "icosphere with a seam (Seam_mesh)", not_ok);
  BOOST_TEST_MESSAGE(not_ok << " runs answered ERROR_NO_1_TO_1_MAPPING");
  std::filesystem::remove(selection);
}

// CGAL's own closed example mesh cut along the seams CGAL's parameterization
// test uses for it (bear.off, bear.dac.selection.txt): the contract holds
// for every energy, with and without flips.
BOOST_AUTO_TEST_CASE(parameterizer_3_contract_on_cgal_bear_with_its_seams) {
  typedef boost::graph_traits<Mesh>::vertex_descriptor SM_vertex;
  typedef boost::graph_traits<Mesh>::edge_descriptor SM_edge;
  Mesh bear = ip_test::load(std::string(IP_TEST_DATA) + "/closed/cgal_bear.off");
  BOOST_TEST_REQUIRE(CGAL::is_closed(bear));
  typedef Mesh::Property_map<SM_edge, bool> Seam_edge_pmap;
  typedef Mesh::Property_map<SM_vertex, bool> Seam_vertex_pmap;
  typedef CGAL::Seam_mesh<Mesh, Seam_edge_pmap, Seam_vertex_pmap> Seam;
  Seam_edge_pmap seam_edge = bear.add_property_map<SM_edge, bool>("e:on_seam", false).first;
  Seam_vertex_pmap seam_vertex = bear.add_property_map<SM_vertex, bool>("v:on_seam", false).first;
  Seam seam(bear, seam_edge, seam_vertex);
  const std::string selection = std::string(IP_TEST_DATA) + "/closed/cgal_bear.dac.selection.txt";
  BOOST_TEST_REQUIRE(seam.add_seams(selection.c_str()) != Mesh::null_halfedge());
  BOOST_TEST_MESSAGE("bear: " << seam.number_of_seam_edges() << " seam edges");
  std::size_t not_ok = 0;
  check_adapter_contract_all_energies(seam, "cgal_bear with its seams (Seam_mesh)", not_ok);
  BOOST_TEST_MESSAGE(not_ok << " runs answered ERROR_NO_1_TO_1_MAPPING");
}

// The adapter's other answers: an interior halfedge, an option out of range,
// a mirrored warm start for the barrier energy.
BOOST_AUTO_TEST_CASE(parameterizer_3_errors) {
  Mesh mesh = load_mesh<Mesh>("optcuts_cat");
  auto uvmap = uv_property(mesh);
  const Mesh::Halfedge_index bhd = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  IP::Intrinsic_parameterizer_3<Mesh> parameterizer;
  BOOST_TEST_REQUIRE(SMP::parameterize(mesh, parameterizer, bhd, uvmap) == SMP::OK,
                     parameterizer.error_message());
  const Mesh::Halfedge_index interior = mesh.halfedge(*mesh.faces().begin());
  BOOST_TEST(SMP::parameterize(mesh, parameterizer, interior, uvmap) == SMP::ERROR_WRONG_PARAMETER);
  BOOST_TEST(parameterizer.error_message().find("not a border halfedge") != std::string::npos);
  IP::Intrinsic_parameterizer_3<Mesh> bad;
  bad.options().alternation.flip.tau = -1;
  BOOST_TEST(SMP::parameterize(mesh, bad, bhd, uvmap) == SMP::ERROR_WRONG_PARAMETER);
  BOOST_TEST(bad.error_message().find("Flip_pass_options::tau must be") != std::string::npos,
             bad.error_message());
  for (Mesh::Vertex_index v : mesh.vertices())
    uvmap[v] = Point_2(-uvmap[v].x(), uvmap[v].y());
  IP::Intrinsic_parameterizer_3<Mesh> warm;
  warm.set_initial_uv_from_uvmap(true);
  BOOST_TEST(SMP::parameterize(mesh, warm, bhd, uvmap) == SMP::ERROR_NO_1_TO_1_MAPPING);
  BOOST_TEST(warm.error_message().find("inverted") != std::string::npos, warm.error_message());
}

// ---------------------------------------------------------------------------
// (formerly test_stop.cpp, merged into this executable to save a CGAL compilation)
//
// Progress, stop and time limit (Parameterization_options::progress,
// time_limit_seconds, Optimizer_options::iteration_callback) and the
// never-half-written outputs of IO/file_utils.h: a run asked to stop at the
// k-th callback returns STOPPED with a valid result no worse than its
// start; a callback that never stops changes nothing; files exist only
// under their own name once complete.
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/ARAP_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace fs = std::filesystem;
using ip_test::Mesh;
using ip_test::Tr;

namespace {

Tr cat() {
  return Tr(ip_test::load(ip_test::repo_mesh("optcuts_cat")));
}

// A valid result: every UV finite, one per vertex, the texture data present.
template <class Result>
void check_valid(const Result& res) {
  BOOST_TEST_REQUIRE(res.has_texture_data());
  for (const Eigen::Vector2d& p : res.uv)
    BOOST_TEST_REQUIRE(p.allFinite());
  BOOST_TEST(std::isfinite(res.energy));
  BOOST_TEST(std::isfinite(res.raw_energy));
}

// Runs `Energy` on the cat with a callback that returns false at its k-th
// call; returns the result and the calls.
template <class Energy>
IP::Parameterization_result<> stopped_at(int k, std::vector<IP::Progress>& calls) {
  Tr tr = cat();
  IP::Parameterization_options o;
  o.set_progress([&calls, k](const IP::Progress& p) {
    calls.push_back(p);
    return int(calls.size()) < k;
  });
  return IP::parameterize(tr, Energy(), IP::UV_map(), o);
}

template <class Energy>
void check_stop_at_kth_call(bool iterative) {
  for (int k : {1, 2, 5, 20}) {
    std::vector<IP::Progress> calls;
    const auto res = stopped_at<Energy>(k, calls);
    BOOST_TEST_CONTEXT(Energy::name() << ", stop at call " << k) {
      if (calls.size() < std::size_t(k) || !res.stopped()) {
        // (a direct solver's run may end before its k-th call, or at it:
        // the call before the common subdivision no longer stops)
        BOOST_TEST(!iterative);
        BOOST_TEST(res.ok());
        continue;
      }
      BOOST_TEST(res.stop_reason == IP::Stop_reason::Requested);
      BOOST_TEST(res.message.find("stopped") != std::string::npos);
      BOOST_TEST(res.alternation.stopped);
      check_valid(res);
      // the energy never increases along a run
      if (std::isfinite(res.start_raw_energy))
        BOOST_TEST(res.raw_energy <= res.start_raw_energy * (1 + 1e-12));
      if (Energy::is_barrier) BOOST_TEST(res.inverted_triangles == 0u);
      // after the stop nothing more was optimized: the optimization calls
      // after call k belong to at most the one iteration that was running
      std::size_t later = 0;
      for (std::size_t i = std::size_t(k); i < calls.size(); ++i)
        later += calls[i].phase == IP::Progress_phase::Optimization;
      BOOST_TEST(later <= 1u);
      // the common subdivision is built even when stopped
      BOOST_TEST(calls.back().phase == IP::Progress_phase::Common_subdivision);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(stop_at_kth_call_symmetric_Dirichlet) {
  check_stop_at_kth_call<IP::Symmetric_Dirichlet_energy>(true);
}
BOOST_AUTO_TEST_CASE(stop_at_kth_call_ARAP) {
  check_stop_at_kth_call<IP::ARAP_energy>(true);
}
BOOST_AUTO_TEST_CASE(stop_at_kth_call_conformal) {
  check_stop_at_kth_call<IP::Conformal_energy>(false);
}
BOOST_AUTO_TEST_CASE(stop_at_kth_call_harmonic) {
  check_stop_at_kth_call<IP::Harmonic_energy>(false);
}

// A full run reports every phase, in order of time, with flips that only
// grow; a callback that never stops leaves the result bit for bit the same.
BOOST_AUTO_TEST_CASE(progress_of_a_full_run_and_determinism) {
  std::vector<IP::Progress> calls;
  Tr a = cat(), b = cat();
  IP::Parameterization_options o;
  const auto plain = IP::parameterize(a, IP::Symmetric_Dirichlet_energy(), IP::UV_map(), o);
  o.set_progress([&calls](const IP::Progress& p) {
    calls.push_back(p);
    return true;
  });
  const auto watched = IP::parameterize(b, IP::Symmetric_Dirichlet_energy(), IP::UV_map(), o);
  BOOST_TEST_REQUIRE(plain.ok());
  BOOST_TEST_REQUIRE(watched.ok());
  BOOST_TEST(watched.stop_reason == IP::Stop_reason::None);
  BOOST_TEST_REQUIRE(plain.uv.size() == watched.uv.size());
  for (std::size_t i = 0; i < plain.uv.size(); ++i)
    BOOST_TEST_REQUIRE((plain.uv[i].array() == watched.uv[i].array()).all());
  BOOST_TEST(plain.energy == watched.energy);

  std::set<IP::Progress_phase> phases;
  std::size_t optimization_calls = 0;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    phases.insert(calls[i].phase);
    optimization_calls += calls[i].phase == IP::Progress_phase::Optimization;
    BOOST_TEST(calls[i].chart == 0u);
    BOOST_TEST(calls[i].charts == 1u);
    if (i > 0) {
      BOOST_TEST(calls[i].seconds >= calls[i - 1].seconds);
      BOOST_TEST(calls[i].flips >= calls[i - 1].flips);
      BOOST_TEST(calls[i].outer_iteration >= calls[i - 1].outer_iteration);
    }
  }
  BOOST_TEST(calls.front().phase == IP::Progress_phase::Initialization);
  BOOST_TEST(phases.count(IP::Progress_phase::Optimization) == 1u);
  // at least once per optimizer iteration that did not end its step (the
  // last iteration of each converged or paused step reports nothing)
  BOOST_TEST(optimization_calls + 2 * watched.alternation.iterations.size() >=
             watched.position_iterations);
  BOOST_TEST(calls.back().flips == watched.alternation.total_flips);
  if (watched.alternation.total_flips > 0) {
    BOOST_TEST(phases.count(IP::Progress_phase::Flips) == 1u);
    BOOST_TEST(calls.back().phase == IP::Progress_phase::Common_subdivision);
  }
}

BOOST_AUTO_TEST_CASE(time_limit) {
  Tr tr = cat();
  IP::Parameterization_options o;
  o.set_time_limit(1e-9); // reached at the first check
  const auto res = IP::parameterize(tr, IP::Symmetric_Dirichlet_energy(), IP::UV_map(), o);
  BOOST_TEST_REQUIRE(res.stopped());
  BOOST_TEST(res.stop_reason == IP::Stop_reason::Time_limit);
  check_valid(res);
  BOOST_TEST(res.inverted_triangles == 0u);
  BOOST_TEST(res.raw_energy <= res.start_raw_energy);
  // one optimizer iteration, no flip pass
  BOOST_TEST(res.position_iterations == 1u);
  BOOST_TEST(res.alternation.total_flips == 0u);

  for (double bad :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Tr t2 = cat();
    IP::Parameterization_options b;
    b.set_time_limit(bad);
    const auto r = IP::parameterize(t2, IP::Harmonic_energy(), IP::UV_map(), b);
    BOOST_TEST(r.code == IP::Error_code::INVALID_OPTION);
    BOOST_TEST(r.message.find("time_limit_seconds") != std::string::npos);
  }
}

// The optimizers' own hook: stop after the 3rd iteration.
BOOST_AUTO_TEST_CASE(optimizer_iteration_callback) {
  const Tr tr = cat();
  for (int which = 0; which < 2; ++which) {
    IP::Optimizer_options o;
    int calls = 0;
    o.iteration_callback = [&calls](int iteration, double energy) {
      BOOST_TEST(iteration == calls + 1);
      BOOST_TEST(std::isfinite(energy));
      return ++calls < 3;
    };
    IP::UV_map uv;
    const IP::Optimizer_result r =
        which == 0 ? IP::minimize_projected_newton(IP::Symmetric_Dirichlet_energy(), tr, uv, o)
                   : IP::arap_local_global(tr, uv, o);
    BOOST_TEST_CONTEXT((which == 0 ? "newton" : "arap")) {
      BOOST_TEST(r.ok());
      BOOST_TEST(r.stopped);
      BOOST_TEST(!r.converged);
      BOOST_TEST(!r.hit_iteration_cap);
      BOOST_TEST(r.iterations == 3);
      BOOST_TEST(calls == 3);
      BOOST_TEST(r.energy <= r.energy_history.front());
    }
  }
}

// An atlas: chart i of n, one time line; a stop in one chart stops the
// later ones at their first check, and every chart still has a valid map.
BOOST_AUTO_TEST_CASE(atlas_progress_and_stop) {
  const Mesh m = ip_test::load(std::string(IP_TEST_DATA) + "/closed/cgal_double_torus_g2.off");
  IP::Atlas_options o;
  std::vector<IP::Progress> calls;
  o.parameterization.set_progress([&calls](const IP::Progress& p) {
    calls.push_back(p);
    return calls.size() < 4;
  });
  const auto atlas = IP::parameterize_atlas(m, IP::Symmetric_Dirichlet_energy(), o);
  BOOST_TEST_REQUIRE(!atlas.charts.empty());
  BOOST_TEST(atlas.stop_reason == IP::Stop_reason::Requested);
  BOOST_TEST(atlas.failed_charts() == 0u);
  for (const auto& c : atlas.charts) {
    BOOST_TEST(c.packed);
    BOOST_TEST(c.result.stopped());
    BOOST_TEST(c.result.inverted_triangles == 0u);
    check_valid(c.result);
  }
  for (std::size_t i = 0; i < calls.size(); ++i) {
    BOOST_TEST(calls[i].charts == atlas.charts.size());
    BOOST_TEST(calls[i].chart < calls[i].charts);
    if (i > 0) BOOST_TEST(calls[i].seconds >= calls[i - 1].seconds);
  }
  BOOST_TEST(calls.back().phase == IP::Progress_phase::Packing);
}

// Files exist under their own name only once complete; nothing is left
// under a temporary name; remove_outputs() clears an earlier run's files.
BOOST_AUTO_TEST_CASE(outputs_are_never_half_written) {
  const fs::path dir = fs::temp_directory_path() / "ip_test_stop_outputs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "uv.obj").string();
  {
    IP::IO::internal::Text_buffer b(path);
    b << "v 0 0 0\n";
    BOOST_TEST(!fs::exists(path)); // not yet complete
    // never finished: abandoned
  }
  BOOST_TEST(!fs::exists(path));
  BOOST_TEST(!fs::exists(IP::IO::internal::temporary_path(path)));
  std::string error;
  BOOST_TEST_REQUIRE(IP::IO::internal::write_text_file(path, "v 0 0 0\n", error), error);
  BOOST_TEST(fs::exists(path));
  BOOST_TEST(!fs::exists(IP::IO::internal::temporary_path(path)));

  // an earlier run's outputs, and a temporary file of a killed one
  for (const std::string& name : IP::IO::output_file_names())
    std::ofstream((dir / name).string()) << "stale\n";
  std::ofstream(IP::IO::internal::temporary_path((dir / "layout.svg").string())) << "partial";
  std::ofstream((dir / "notes.txt").string()) << "the user's own file\n";
  BOOST_TEST_REQUIRE(IP::IO::remove_outputs(dir.string(), error), error);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir))
    left.push_back(e.path().filename().string());
  BOOST_TEST(left == std::vector<std::string>{"notes.txt"}, boost::test_tools::per_element());
  fs::remove_all(dir);
}
