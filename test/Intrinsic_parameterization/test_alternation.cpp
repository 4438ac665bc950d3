// Tests of the flip pass and of Algorithm 1 (alternating minimization):
// monotone energy, no inverted triangle created, simple planar triangulation,
// Delaunay characterization for the quadratic energies, determinism, and a
// real improvement over the positions-only baseline.
#define BOOST_TEST_MODULE test_alternation
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Alternating_minimization.h>
#include <CGAL/Intrinsic_parameterization/Common_subdivision.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_parameterizer_3.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/flips/flip_pass.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_workspace.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
using ip_test::Mesh;
using ip_test::Tr;

namespace {

const std::vector<std::string> kMeshes = {"cgal_nefertiti", "instyx_cathead", "optcuts_cat",
                                          "instyx_hemisphere_small", "cgal_patch-20"};

// Relative slack for "did not increase": the records are sums of ~1e3 terms.
bool not_above(double a, double b) { return a <= b + 1e-10 * std::abs(b); }

template <class Energy>
void check_records_monotone(const IP::Parameterization_result<>& r, const std::string& what) {
  const auto& it = r.alternation.iterations;
  BOOST_TEST_REQUIRE(!it.empty());
  for (std::size_t k = 0; k < it.size(); ++k) {
    BOOST_TEST(not_above(it[k].energy_after_flips, it[k].energy_after_positions),
               what << " outer " << k << ": flips raised the energy " << it[k].energy_after_positions
                    << " -> " << it[k].energy_after_flips);
    if (k > 0)
      BOOST_TEST(not_above(it[k].energy_after_positions, it[k - 1].energy_after_flips),
                 what << " outer " << k << ": positions raised the energy "
                      << it[k - 1].energy_after_flips << " -> " << it[k].energy_after_positions);
  }
}

template <class Energy>
IP::Parameterization_result<> run(const Mesh& mesh, bool flips, IP::Parameterization_options opt = {}) {
  opt.set_flips(flips);
  Mesh::Property_map<Mesh::Vertex_index, CGAL::Epick::Point_2> uvm;
  Mesh copy = mesh;
  uvm = copy.add_property_map<Mesh::Vertex_index, CGAL::Epick::Point_2>("v:uv").first;
  return IP::parameterize(copy, Energy(), uvm, opt);
}

// The reported energy, UV area and orientation counts are those of the
// returned triangulation and UVs (parameterize() takes them from its last
// position step when nothing changed after it), bit for bit.
template <class Energy>
void check_reported_values(const IP::Parameterization_result<>& r, const std::string& what) {
  const IP::Energy_value e = IP::evaluate_energy(Energy(), *r.triangulation, r.uv);
  const IP::Orientation_count oc = IP::count_inverted_triangles(*r.triangulation, r.uv);
  BOOST_TEST(r.raw_energy == e.raw, what);
  BOOST_TEST(r.uv_area == e.uv_area, what);
  BOOST_TEST(r.energy == e.reported, what);
  BOOST_TEST(r.inverted_triangles == oc.inverted, what);
  BOOST_TEST(r.degenerate_uv_triangles == oc.degenerate, what);
}

// Checks one energy on every mesh: monotone records, planar simple result,
// no inverted triangle created by flips, and energy <= baseline.
template <class Energy>
void check_energy() {
  std::size_t improved = 0;
  for (const std::string& name : kMeshes) {
    const Mesh mesh = ip_test::load(ip_test::repo_mesh(name));
    const IP::Parameterization_result<> base = run<Energy>(mesh, false);
    BOOST_TEST_REQUIRE(base.ok(), name << " baseline: " << base.message);
    const IP::Parameterization_result<> alt = run<Energy>(mesh, true);
    BOOST_TEST_REQUIRE(alt.ok(), name << ": " << alt.message);
    check_records_monotone<Energy>(alt, name);
    check_reported_values<Energy>(base, name + " baseline");
    check_reported_values<Energy>(alt, name);
    if (Energy::report_divided_by_uv_area) // UVs scaled to the surface area by default
      for (const IP::Parameterization_result<>* r : {&base, &alt}) {
        const double A = r->triangulation->total_area();
        BOOST_TEST(std::abs(r->uv_area - A) <= 1e-9 * A,
                   name << ": UV area " << r->uv_area << ", surface area " << A);
      }
    ip_test::check_simple_planar(*alt.triangulation);
    BOOST_TEST(alt.inverted_triangles <= base.inverted_triangles,
               name << ": " << alt.inverted_triangles << " inverted vs " << base.inverted_triangles);
    if (Energy::is_barrier) BOOST_TEST(alt.inverted_triangles == 0u);
    const double rel = alt.energy / base.energy;
    BOOST_TEST_MESSAGE(Energy::name() << " " << name << ": baseline " << base.energy << " flipped "
                                      << alt.energy << " relative " << rel << " flips "
                                      << alt.alternation.total_flips << " outer "
                                      << alt.alternation.iterations.size());
    // quadratic energies: global minima per triangulation, so never worse;
    // the nonlinear ones start from the same point and only descend
    BOOST_TEST(rel <= 1 + 1e-9, name << ": relative energy " << rel);
    if (rel < 1 - 1e-6) ++improved;
  }
  BOOST_TEST(improved >= kMeshes.size() / 2, Energy::name() << " improved on " << improved);
}

} // namespace

BOOST_AUTO_TEST_CASE(harmonic_alternation) { check_energy<IP::Harmonic_energy>(); }
BOOST_AUTO_TEST_CASE(conformal_alternation) { check_energy<IP::Conformal_energy>(); }
BOOST_AUTO_TEST_CASE(arap_alternation) { check_energy<IP::ARAP_energy>(); }
BOOST_AUTO_TEST_CASE(symmetric_dirichlet_alternation) {
  check_energy<IP::Symmetric_Dirichlet_energy>();
}

// Every accepted flip lowers the energy by at least tau relative, keeps the
// UV orientation count, and for harmonic/conformal is an intrinsic Delaunay flip.
template <class Energy>
void check_flip_pass_properties() {
  for (const std::string& name : kMeshes) {
    const Mesh mesh = ip_test::load(ip_test::repo_mesh(name));
    Tr tr(mesh);
    IP::UV_map uv;
    const IP::Optimizer_result o = IP::optimize_positions(Energy(), tr, uv);
    BOOST_TEST_REQUIRE(o.ok(), o.message);
    const IP::Orientation_count before = IP::count_inverted_triangles(tr, uv);
    const double e0 = IP::evaluate_energy(Energy(), tr, uv).raw;
    IP::Flip_pass_options fo;
    fo.record_flips = true;
    const IP::Flip_pass_statistics st = IP::flip_pass(tr, uv, Energy(), fo);
    const double e1 = IP::evaluate_energy(Energy(), tr, uv).raw;
    const IP::Orientation_count after = IP::count_inverted_triangles(tr, uv);
    BOOST_TEST(after.inverted == before.inverted);
    BOOST_TEST(after.degenerate == before.degenerate);
    BOOST_TEST(st.records.size() == st.flips);
    for (const IP::Flip_record& f : st.records) {
      BOOST_TEST(f.delta_energy < 0);
      if (Energy::is_quadratic)
        BOOST_TEST(!f.old_edge_was_delaunay, name << ": energy-decreasing flip of Delaunay edge "
                                                  << f.edge << " (dE=" << f.delta_energy << ")");
    }
    // the pass's bookkeeping matches a fresh evaluation
    BOOST_TEST(std::abs((e1 - e0) - st.energy_change) <= 1e-9 * std::abs(e0));
    BOOST_TEST(not_above(e1, e0));
    ip_test::check_simple_planar(tr);
  }
}

BOOST_AUTO_TEST_CASE(flip_pass_harmonic) { check_flip_pass_properties<IP::Harmonic_energy>(); }
BOOST_AUTO_TEST_CASE(flip_pass_conformal) { check_flip_pass_properties<IP::Conformal_energy>(); }
BOOST_AUTO_TEST_CASE(flip_pass_arap) { check_flip_pass_properties<IP::ARAP_energy>(); }
BOOST_AUTO_TEST_CASE(flip_pass_symmetric_dirichlet) {
  check_flip_pass_properties<IP::Symmetric_Dirichlet_energy>();
}

// The Delaunay prefilter of the quadratic energies changes nothing but the
// work: same flips, same energy.
template <class Energy>
void check_prefilter_is_exact() {
  std::size_t verified = 0;
  for (const std::string& name : kMeshes) {
    const Mesh mesh = ip_test::load(ip_test::repo_mesh(name));
    Tr a(mesh), b(mesh);
    IP::UV_map uv;
    BOOST_TEST_REQUIRE(IP::optimize_positions(Energy(), a, uv).ok());
    IP::Flip_pass_options fo;
    const IP::Flip_pass_statistics sa = IP::flip_pass(a, uv, Energy(), fo);
    fo.delaunay_prefilter = true;
    const IP::Flip_pass_statistics sb = IP::flip_pass(b, uv, Energy(), fo);
    BOOST_TEST(sa.flips == sb.flips, name);
    BOOST_TEST(sa.energy_change == sb.energy_change, name);
    BOOST_TEST(sb.skipped_delaunay > 0u);
    // the verification pass after Delaunay flipping: one scan of the cached
    // signs, with the statistics of visiting every interior edge once
    Tr c(mesh);
    const IP::Delaunay_flip_statistics ds = IP::make_planar_intrinsic_Delaunay(c);
    BOOST_TEST_REQUIRE(IP::optimize_positions(Energy(), c, uv).ok());
    const IP::Flip_pass_statistics sc = IP::flip_pass(c, uv, Energy(), fo);
    std::size_t interior = 0;
    for (auto e : c.mesh().edges())
      interior += c.is_border(e) ? 0 : 1;
    if (ds.blocked + ds.rounding_ties == 0) {
      BOOST_TEST(sc.flips == 0u, name);
      BOOST_TEST(sc.candidates == interior, name);
      BOOST_TEST(sc.skipped_delaunay == interior, name);
      ++verified;
    }
  }
  BOOST_TEST(verified > 0u);
}
BOOST_AUTO_TEST_CASE(delaunay_prefilter_harmonic) { check_prefilter_is_exact<IP::Harmonic_energy>(); }
BOOST_AUTO_TEST_CASE(delaunay_prefilter_conformal) {
  check_prefilter_is_exact<IP::Conformal_energy>();
}

// Same options, same result, bit for bit, for every order.
BOOST_AUTO_TEST_CASE(determinism_of_each_order) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
  for (IP::Flip_order order : {IP::Flip_order::Queue, IP::Flip_order::Greedy, IP::Flip_order::Random}) {
    IP::Parameterization_options opt;
    opt.set_flip_order(order).set_seed(7);
    const auto a = run<IP::ARAP_energy>(mesh, true, opt);
    const auto b = run<IP::ARAP_energy>(mesh, true, opt);
    BOOST_TEST_REQUIRE(a.ok());
    BOOST_TEST_REQUIRE(b.ok());
    BOOST_TEST(a.alternation.total_flips == b.alternation.total_flips);
    BOOST_TEST(a.energy == b.energy);
    BOOST_TEST_REQUIRE(a.uv.size() == b.uv.size());
    bool same = true;
    for (std::size_t i = 0; i < a.uv.size(); ++i) same = same && a.uv[i] == b.uv[i];
    BOOST_TEST(same);
    BOOST_TEST_MESSAGE("order " << int(order) << ": energy " << a.energy << " flips "
                                << a.alternation.total_flips);
  }
}

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
bool same_bits(double a, double b) {
  return bits(a) == bits(b);
}

// parameterize() runs in one process, same input and options, with 1, 2
// and 4 threads (Optimizer_options::threads): UVs, energies, records and the
// final triangulation equal bit for bit (as bit patterns, so that even a
// sign of zero would count). The parallel loops (internal/parallel.h) split
// work into blocks of 1024 faces, so the meshes include a 9k-face Loop
// refinement of cgal_nefertiti, on which each loop has several blocks; the
// reductions use a partition fixed by the size, so the thread count must
// not show. (cli_determinism_<energy> checks the same across processes and
// thread counts; sequential_build_same_flip_decisions, the build without
// TBB.)
template <class Energy>
void check_determinism(const std::string& name, const Mesh& mesh) {
  const int threads[3] = {1, 2, 4};
  IP::Parameterization_result<> r[3];
  for (int k = 0; k < 3; ++k) {
    Tr tr(mesh);
    IP::Parameterization_options o;
    o.optimizer.threads = threads[k];
    r[k] = IP::parameterize(tr, Energy(), IP::UV_map(), o);
    BOOST_TEST_REQUIRE(r[k].ok(), name << ": " << r[k].message);
  }
  for (int k = 1; k < 3; ++k) {
    const auto &a = r[0], &b = r[k];
    const std::string what = name + " (1 vs " + std::to_string(threads[k]) + " threads)";
    BOOST_TEST(same_bits(a.energy, b.energy), what << ": " << a.energy << " vs " << b.energy);
    BOOST_TEST(same_bits(a.raw_energy, b.raw_energy), what);
    BOOST_TEST(same_bits(a.uv_area, b.uv_area), what);
    BOOST_TEST(same_bits(a.textured_mesh_energy.raw, b.textured_mesh_energy.raw), what);
    BOOST_TEST(a.alternation.total_flips == b.alternation.total_flips, what);
    BOOST_TEST(a.position_iterations == b.position_iterations, what);
    BOOST_TEST_REQUIRE(a.alternation.iterations.size() == b.alternation.iterations.size());
    for (std::size_t i = 0; i < a.alternation.iterations.size(); ++i) {
      const auto &x = a.alternation.iterations[i], &y = b.alternation.iterations[i];
      BOOST_TEST(same_bits(x.energy_after_positions, y.energy_after_positions), what << " " << i);
      BOOST_TEST(same_bits(x.energy_after_flips, y.energy_after_flips), what << " " << i);
    }
    BOOST_TEST_REQUIRE(a.uv.size() == b.uv.size());
    std::size_t uv_differ = 0;
    for (std::size_t i = 0; i < a.uv.size(); ++i)
      uv_differ +=
          same_bits(a.uv[i].x(), b.uv[i].x()) && same_bits(a.uv[i].y(), b.uv[i].y()) ? 0 : 1;
    BOOST_TEST(uv_differ == 0u, what << ": " << uv_differ << " UVs differ");
    const auto &ma = a.triangulation->mesh(), &mb = b.triangulation->mesh();
    BOOST_TEST_REQUIRE(ma.number_of_halfedges() == mb.number_of_halfedges());
    std::size_t tr_differ = 0;
    for (auto h : ma.halfedges())
      tr_differ += ma.target(h) == mb.target(h) &&
                           same_bits(a.triangulation->length(h), b.triangulation->length(h))
                       ? 0
                       : 1;
    BOOST_TEST(tr_differ == 0u, what << ": " << tr_differ << " halfedges differ");
  }
  BOOST_TEST_MESSAGE(Energy::name()
                     << " " << name << " (" << mesh.number_of_faces() << " faces): energy "
                     << r[0].energy << ", flips " << r[0].alternation.total_flips << ", "
                     << r[0].position_iterations << " position iterations");
}

// The meshes of the determinism test: two repository meshes as they are,
// and cgal_nefertiti refined twice by Loop subdivision (562 -> 8992 faces).
const std::vector<std::pair<std::string, Mesh>>& determinism_meshes() {
  static const std::vector<std::pair<std::string, Mesh>> meshes = [] {
    std::vector<std::pair<std::string, Mesh>> m;
    for (const std::string name : {"cgal_nefertiti", "optcuts_cat"})
      m.emplace_back(name, ip_test::load(ip_test::repo_mesh(name)));
    Mesh fine = m.front().second;
    CGAL::Subdivision_method_3::Loop_subdivision(fine, CGAL::parameters::number_of_iterations(2));
    m.emplace_back("cgal_nefertiti_loop2", fine);
    return m;
  }();
  return meshes;
}

} // namespace

typedef std::tuple<IP::Harmonic_energy, IP::Conformal_energy, IP::Symmetric_Dirichlet_energy,
                   IP::ARAP_energy>
    All_energies;

BOOST_AUTO_TEST_CASE_TEMPLATE(determinism_of_each_energy, Energy, All_energies) {
  BOOST_TEST_MESSAGE("parallel loops: " << (IP::internal::have_parallel_loops() ? "TBB" : "none")
                                        << ", OpenBLAS threads " << IP::internal::blas_threads());
  for (const auto& m : determinism_meshes())
    check_determinism<Energy>(m.first, m.second);
}

#ifdef IP_FINGERPRINT_FILE
namespace {

// 64-bit FNV-1a, to summarize a final triangulation in the fingerprint
struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void add(std::uint64_t x) {
    for (int k = 0; k < 8; ++k, x >>= 8)
      h = (h ^ (x & 0xff)) * 1099511628211ull;
  }
};

// One line per decision-bearing quantity of a run: flips and rejections of
// every pass, the initial Delaunay flips, the final connectivity, lengths
// and UVs (hashed) and the energy bits. Equal lines mean equal decisions.
template <class Energy>
void fingerprint(const std::string& name, const Mesh& mesh, std::ostream& out) {
  Tr tr(mesh);
  const IP::Normal_coordinates<> nc(tr);
  const IP::Parameterization_result<> r = IP::parameterize(tr, Energy(), IP::UV_map());
  out << name << " " << Energy::name() << ": code " << int(r.code) << ", Delaunay flips "
      << r.alternation.initial_delaunay.flips << " blocked "
      << r.alternation.initial_delaunay.blocked << ", passes";
  for (const auto& it : r.alternation.iterations)
    out << " [" << it.flip_pass.flips << " " << it.flip_pass.rejected_not_convex << " "
        << it.flip_pass.rejected_uv_not_convex << " " << it.flip_pass.rejected_no_decrease << " "
        << it.flip_pass.skipped_delaunay << " " << it.position_iterations << "]";
  Fnv connectivity, values;
  for (auto h : tr.mesh().halfedges()) {
    connectivity.add(tr.mesh().target(h).idx());
    values.add(bits(tr.length(h)));
  }
  for (const auto& p : r.uv) {
    values.add(bits(p.x()));
    values.add(bits(p.y()));
  }
  out << ", crossings " << nc.total_crossings() << ", connectivity " << std::hex << connectivity.h
      << ", values " << values.h << ", energy " << bits(r.energy) << std::dec << "\n";
}

} // namespace

// The flip decisions of the whole pipeline on the repository meshes, written to
// IP_FINGERPRINT_FILE. Built twice: test_alternation (filtered predicates)
// and test_alternation_exact (CGAL_IP_FORCE_EXACT_PREDICATES: every
// predicate decided in exact arithmetic); the CTest test
// exact_predicates_same_flip_decisions compares the two files.
BOOST_AUTO_TEST_CASE(flip_decisions_fingerprint) {
  BOOST_TEST_MESSAGE(
      "predicates: " << (IP::internal::force_exact_predicates ? "exact" : "filtered"));
  std::ofstream out(IP_FINGERPRINT_FILE);
  BOOST_TEST_REQUIRE(out.good(), IP_FINGERPRINT_FILE);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(IP_TEST_DATA) + "/meshes"))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  BOOST_TEST_REQUIRE(files.size() >= 8u);
  for (const std::filesystem::path& file : files) {
    const std::string name = file.stem().string();
    const Mesh mesh = ip_test::load(file.string());
    fingerprint<IP::Harmonic_energy>(name, mesh, out);
    fingerprint<IP::Conformal_energy>(name, mesh, out);
    fingerprint<IP::Symmetric_Dirichlet_energy>(name, mesh, out);
    fingerprint<IP::ARAP_energy>(name, mesh, out);
  }
  BOOST_TEST(out.good());
}
#endif

#if defined(IP_REFINED_FINGERPRINT_FILE) && defined(IP_FINGERPRINT_FILE)
// The fingerprint of every energy on the 9k-face refinement of the
// determinism test, written to IP_REFINED_FINGERPRINT_FILE by the TBB build
// (all cores) and by test_alternation_sequential (built without TBB); the
// CTest test sequential_build_same_refined_fingerprint compares the two.
BOOST_AUTO_TEST_CASE(refined_mesh_fingerprint) {
  BOOST_TEST_MESSAGE("parallel loops: " << (IP::internal::have_parallel_loops() ? "TBB" : "none"));
  std::ofstream out(IP_REFINED_FINGERPRINT_FILE);
  BOOST_TEST_REQUIRE(out.good(), IP_REFINED_FINGERPRINT_FILE);
  const auto& m = determinism_meshes().back();
  fingerprint<IP::Harmonic_energy>(m.first, m.second, out);
  fingerprint<IP::Conformal_energy>(m.first, m.second, out);
  fingerprint<IP::Symmetric_Dirichlet_energy>(m.first, m.second, out);
  fingerprint<IP::ARAP_energy>(m.first, m.second, out);
  BOOST_TEST(out.good());
}
#endif

// The Delaunay shortcut for the quadratic energies reaches the same energy
// as the full alternation from the input triangulation (or lower).
BOOST_AUTO_TEST_CASE(quadratic_shortcut_matches_full_alternation) {
  for (const std::string& name : kMeshes) {
    const Mesh mesh = ip_test::load(ip_test::repo_mesh(name));
    IP::Parameterization_options full;
    full.set_initial_triangulation(IP::Initial_triangulation::Input);
    const auto a = run<IP::Harmonic_energy>(mesh, true, full);
    const auto b = run<IP::Harmonic_energy>(mesh, true); // shortcut (default)
    BOOST_TEST_REQUIRE(a.ok());
    BOOST_TEST_REQUIRE(b.ok());
    BOOST_TEST_MESSAGE(name << ": harmonic full " << a.energy << " (" << a.alternation.iterations.size()
                            << " outer) shortcut " << b.energy << " ("
                            << b.alternation.iterations.size() << " outer)");
    BOOST_TEST(b.energy <= a.energy * (1 + 1e-6));
  }
}

// flip_every: flipping every K inner iterations still ends converged and monotone.
BOOST_AUTO_TEST_CASE(flip_every_k_iterations) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("instyx_cathead"));
  IP::Parameterization_options opt;
  opt.set_flip_every(5);
  const auto r = run<IP::Symmetric_Dirichlet_energy>(mesh, true, opt);
  BOOST_TEST_REQUIRE(r.ok(), r.message);
  check_records_monotone<IP::Symmetric_Dirichlet_energy>(r, "flip_every=5");
  BOOST_TEST(r.inverted_triangles == 0u);
  BOOST_TEST(r.alternation.iterations.back().positions_converged);
}

// first_flip_decrease: flips start once an iteration lowers the energy by
// at most that fraction (the first step runs several iterations from
// Tutte's embedding), then come every K; with 0 (symmetric Dirichlet's
// default) they start after the first K iterations.
BOOST_AUTO_TEST_CASE(first_flip_decrease_delays_the_first_flips) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
  IP::Parameterization_options later;
  later.set_first_flip_decrease(0.1);
  const auto delayed = run<IP::Symmetric_Dirichlet_energy>(mesh, true, later);
  const auto early = run<IP::Symmetric_Dirichlet_energy>(mesh, true);
  for (const auto* r : {&delayed, &early}) {
    BOOST_TEST_REQUIRE(r->ok(), r->message);
    check_records_monotone<IP::Symmetric_Dirichlet_energy>(*r, "first_flip_decrease");
    BOOST_TEST(r->inverted_triangles == 0u);
    BOOST_TEST(r->alternation.iterations.back().positions_converged);
    BOOST_TEST(r->alternation.total_flips > 0u);
  }
  const auto& first = delayed.alternation.iterations.front();
  BOOST_TEST(first.position_iterations > 1u);
  BOOST_TEST(!first.positions_converged);
  BOOST_TEST(early.alternation.iterations.front().position_iterations ==
             IP::default_flip_every(IP::Optimizer_kind::Newton));
  // both reach a comparable fixed point
  BOOST_TEST(std::abs(delayed.energy / early.energy - 1) < 1e-2);
}

// min_relative_flip_gain: the alternation flips until an outer iteration
// whose position step and flip pass each gain at most that fraction of the
// energy, then converges the positions once more and stops; no earlier outer
// iteration met both conditions, and the records stay monotone.
template <class Energy>
void check_min_flip_gain(const std::string& name, double gain) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh(name));
  IP::Parameterization_options opt;
  opt.set_min_relative_flip_gain(gain);
  const auto r = run<Energy>(mesh, true, opt);
  BOOST_TEST_REQUIRE(r.ok(), r.message);
  check_records_monotone<Energy>(r, name + " min_relative_flip_gain");
  ip_test::check_simple_planar(*r.triangulation);
  if (Energy::is_barrier) BOOST_TEST(r.inverted_triangles == 0u);
  const auto& it = r.alternation.iterations;
  BOOST_TEST_REQUIRE(r.alternation.stopped_by_flip_gain, name << ": did not stop by the gain");
  BOOST_TEST_REQUIRE(it.size() >= 3u);
  // the last record is the converged re-optimization, without a flip pass
  BOOST_TEST(it.back().positions_converged);
  BOOST_TEST(it.back().flip_pass.candidates == 0u);
  BOOST_TEST(r.alternation.energy == it.back().energy_after_positions);
  for (std::size_t k = 1; k + 1 < it.size(); ++k) {
    const double limit = gain * std::abs(it[k].energy_after_positions);
    const bool small = it[k].flip_pass.flips > 0 &&
                       it[k - 1].energy_after_flips - it[k].energy_after_positions <= limit &&
                       -it[k].flip_pass.energy_change <= limit;
    BOOST_TEST(small == (k + 2 == it.size()), name << " outer " << k << " of " << it.size());
  }
  // 0 turns the test off: the alternation runs to a pass without flips
  opt.set_min_relative_flip_gain(0);
  const auto full = run<Energy>(mesh, true, opt);
  BOOST_TEST_REQUIRE(full.ok(), full.message);
  BOOST_TEST(!full.alternation.stopped_by_flip_gain);
  BOOST_TEST(full.alternation.iterations.back().flip_pass.flips == 0u);
}

BOOST_AUTO_TEST_CASE(min_flip_gain_arap) {
  check_min_flip_gain<IP::ARAP_energy>("optcuts_cat", 1e-5);
}
BOOST_AUTO_TEST_CASE(min_flip_gain_symmetric_dirichlet) {
  check_min_flip_gain<IP::Symmetric_Dirichlet_energy>("optcuts_cat", 1e-4);
}

// max_outer: the cap stops the flipping, and one last recorded position step
// (no pass) converges on the returned triangulation; the iteration count of
// the result covers every record.
BOOST_AUTO_TEST_CASE(max_outer_ends_with_a_recorded_position_step) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
  for (std::size_t cap : {1u, 2u}) {
    IP::Parameterization_options opt;
    opt.set_max_outer_iterations(cap).set_min_relative_flip_gain(0);
    const auto r = run<IP::ARAP_energy>(mesh, true, opt);
    BOOST_TEST_REQUIRE(r.ok(), r.message);
    check_records_monotone<IP::ARAP_energy>(r, "max_outer");
    const auto& it = r.alternation.iterations;
    BOOST_TEST(r.alternation.hit_max_outer);
    BOOST_TEST(!r.alternation.stopped_by_flip_gain);
    BOOST_TEST_REQUIRE(it.size() == cap + 1);
    BOOST_TEST(it[cap - 1].flip_pass.flips > 0u);
    BOOST_TEST(it.back().flip_pass.candidates == 0u);
    BOOST_TEST(it.back().positions_converged);
    BOOST_TEST(r.alternation.energy == it.back().energy_after_positions);
    std::size_t iterations = 0;
    for (const auto& rec : it)
      iterations += rec.position_iterations;
    BOOST_TEST(r.position_iterations == iterations);
  }
}

// Options out of range are refused before anything runs: parameterize()
// (both overloads) with Error_code::INVALID_OPTION naming the field, the
// alternation with ok == false, a flip pass with its error and no flip.
// Without the check a negative tau accepted energy-increasing flips and NaN
// thresholds silently disabled their stopping rules.
BOOST_AUTO_TEST_CASE(out_of_range_alternation_options_are_refused) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(IP::parameterization_options_error(IP::Parameterization_options()).empty());
  typedef std::function<void(IP::Parameterization_options&)> Change;
  const std::vector<std::pair<std::string, Change>> bad = {
      {"Alternation_options::flip: Flip_pass_options::tau",
       [](IP::Parameterization_options& o) { o.alternation.flip.tau = -1e-12; }},
      {"Alternation_options::flip: Flip_pass_options::tau",
       [&](IP::Parameterization_options& o) { o.alternation.flip.tau = nan; }},
      {"Alternation_options::first_flip_decrease",
       [&](IP::Parameterization_options& o) { o.alternation.first_flip_decrease = nan; }},
      {"Alternation_options::relative_outer_tolerance",
       [&](IP::Parameterization_options& o) { o.alternation.relative_outer_tolerance = nan; }},
      {"Alternation_options::relative_outer_tolerance",
       [](IP::Parameterization_options& o) { o.alternation.relative_outer_tolerance = -1; }},
      {"Alternation_options::min_relative_flip_gain",
       [&](IP::Parameterization_options& o) { o.alternation.min_relative_flip_gain = nan; }},
      {"Optimizer_options::circle_radius",
       [](IP::Parameterization_options& o) { o.optimizer.circle_radius = 0; }}};
  for (const auto& [field, change] : bad) {
    IP::Parameterization_options opt;
    change(opt);
    BOOST_TEST_CONTEXT(field) {
      const std::string message = IP::parameterization_options_error(opt);
      BOOST_TEST(message.find(field + " must be") == 0u, message);
      const auto r = run<IP::ARAP_energy>(mesh, true, opt);
      BOOST_TEST(r.code == IP::Error_code::INVALID_OPTION);
      BOOST_TEST(r.message == message);
      Tr tr(mesh);
      const auto r2 = IP::parameterize(tr, IP::Harmonic_energy(), IP::UV_map(), opt);
      BOOST_TEST(r2.code == IP::Error_code::INVALID_OPTION);
      BOOST_TEST(r2.alternation.iterations.empty());
      BOOST_TEST(r2.uv.empty());
    }
  }
  // the alternation and the flip pass on their own
  Tr tr(mesh);
  IP::UV_map uv;
  BOOST_TEST_REQUIRE(IP::optimize_positions(IP::ARAP_energy(), tr, uv).ok());
  IP::Alternation_options alt;
  alt.flip.tau = -1;
  int steps = 0;
  const IP::Alternation_result a = IP::alternating_minimization(
      tr, uv, IP::ARAP_energy(),
      [&](Tr&, IP::UV_map&, std::size_t, double) {
        ++steps;
        return IP::Position_step_result();
      },
      alt);
  BOOST_TEST(!a.ok);
  BOOST_TEST(a.message.find("Flip_pass_options::tau must be finite and >= 0 (got -1)") !=
                 std::string::npos,
             a.message);
  BOOST_TEST(steps == 0);
  const IP::Flip_pass_statistics st = IP::flip_pass(tr, uv, IP::ARAP_energy(), alt.flip);
  BOOST_TEST(!st.error.empty());
  BOOST_TEST(st.flips == 0u);
  BOOST_TEST(st.candidates == 0u);
  alt.flip.tau = 0; // the end of the range is valid
  BOOST_TEST(IP::alternation_options_error(alt).empty());
  BOOST_TEST(IP::flip_pass(tr, uv, IP::ARAP_energy(), alt.flip).error.empty());

  // UVs of the wrong size: refused by the flip pass, reported by the alternation
  IP::UV_map short_uv(uv.begin(), uv.end() - 1);
  const IP::Flip_pass_statistics s2 = IP::flip_pass(tr, short_uv, IP::ARAP_energy());
  BOOST_TEST(s2.error.find(std::to_string(uv.size() - 1) + " UVs for " + std::to_string(uv.size()) +
                           " vertices") != std::string::npos,
             s2.error);
  BOOST_TEST(s2.candidates == 0u);
  const IP::Alternation_result a2 = IP::alternating_minimization(
      tr, uv, IP::ARAP_energy(),
      [&](Tr&, IP::UV_map& u, std::size_t, double) {
        u.pop_back(); // a faulty position step
        return IP::Position_step_result();
      },
      IP::Alternation_options());
  BOOST_TEST(!a2.ok);
  BOOST_TEST(a2.message == s2.error);
}

// A planar mesh has an exact isometry: ARAP reaches it up to rounding, and no
// flip can lower an energy that is zero; the acceptance threshold is the
// rounding scale of the density (ARAP_energy::density_magnitude()), so the
// alternation makes no flip. (Against |E| alone it made 29 flips here, on
// rounding noise of an energy ~1e-26.)
BOOST_AUTO_TEST_CASE(arap_on_a_planar_mesh_flips_nothing) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("libigl_grid"));
  const auto r = run<IP::ARAP_energy>(mesh, true);
  BOOST_TEST_REQUIRE(r.ok(), r.message);
  const double area = r.triangulation->total_area();
  BOOST_TEST(r.raw_energy <= 1e-20 * area, r.raw_energy << " for area " << area);
  BOOST_TEST(r.alternation.total_flips == 0u);
  BOOST_TEST(r.alternation.iterations.size() == 1u);
}

// A disk plus a closed torus passes the boundary-loop and Euler tests of a
// disk: parameterize() refuses it by its component count, for every energy
// and both starts, instead of returning a map of the disk with the torus
// anywhere.
BOOST_AUTO_TEST_CASE(two_components_are_refused) {
  const Mesh mesh = ip_test::load(std::string(IP_TEST_DATA) + "/bad/disk_and_torus.off");
  auto check = [&](const auto& energy) {
    for (const IP::Initial_triangulation init :
         {IP::Initial_triangulation::Input, IP::Initial_triangulation::Delaunay}) {
      Tr tr(mesh);
      IP::Parameterization_options o;
      o.alternation.initial = init;
      const auto r = IP::parameterize(tr, energy, IP::UV_map(), o);
      BOOST_TEST(!r.ok());
      BOOST_TEST(r.message.find("2 connected components (vertex 9 ") != std::string::npos,
                 r.message);
    }
  };
  check(IP::Harmonic_energy());
  check(IP::Conformal_energy());
  check(IP::ARAP_energy());
  check(IP::Symmetric_Dirichlet_energy());
}

// Without flips, the interleaved schedule of the iterative energies does not
// apply: the baseline is one position step to convergence.
BOOST_AUTO_TEST_CASE(positions_only_is_one_converged_step) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
  IP::Parameterization_options opt;
  opt.set_flips(false);
  const auto sd = run<IP::Symmetric_Dirichlet_energy>(mesh, false, opt);
  const auto arap = run<IP::ARAP_energy>(mesh, false, opt);
  for (const auto* r : {&sd, &arap}) {
    BOOST_TEST_REQUIRE(r->ok(), r->message);
    BOOST_TEST(r->alternation.iterations.size() == 1u);
    BOOST_TEST(r->alternation.iterations[0].positions_converged);
    BOOST_TEST(r->alternation.total_flips == 0u);
  }
}

// An Optimizer_workspace shared by the position steps (as parameterize()
// does) reuses the analysis on an unchanged triangulation, keeps the
// ordering (or recomputes it when the fill grows) after flips, and ARAP's
// factorization when nothing changed; the results agree with fresh calls.
template <class Energy>
void check_workspace_reuse() {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("optcuts_cat"));
  Tr tr(mesh);
  IP::UV_map uv;
  auto ws = std::make_shared<IP::Optimizer_workspace>();
  IP::Optimizer_options with_ws;
  with_ws.set_workspace(ws);
  BOOST_TEST_REQUIRE(IP::optimize_positions(Energy(), tr, uv, with_ws).ok());
  BOOST_TEST(ws->statistics().analyses == 1u);
  const IP::Flip_pass_statistics fp = IP::flip_pass(tr, uv, Energy());
  BOOST_TEST_REQUIRE(fp.flips > 0u);
  IP::Optimizer_options fresh;
  fresh.set_max_iterations(3);
  with_ws.set_max_iterations(3);
  for (int call = 0; call < 2; ++call) { // after the flips, then on the same triangulation
    IP::UV_map a = uv, b = uv;
    const IP::Optimizer_result ra = IP::optimize_positions(Energy(), tr, a, fresh);
    const IP::Optimizer_result rb = IP::optimize_positions(Energy(), tr, b, with_ws);
    BOOST_TEST_REQUIRE(ra.ok());
    BOOST_TEST_REQUIRE(rb.ok());
    BOOST_TEST(std::abs(ra.energy - rb.energy) <= 1e-9 * std::abs(ra.energy),
               Energy::name() << " call " << call << ": " << ra.energy << " vs " << rb.energy);
    BOOST_TEST(ra.iterations == rb.iterations);
  }
  const IP::Workspace_statistics& st = ws->statistics();
  BOOST_TEST(st.analyses + st.reordered_analyses == 2u);
  BOOST_TEST(st.reused_analyses == 1u);
  if (Energy::default_optimizer == IP::Optimizer_kind::Local_global)
    BOOST_TEST(st.reused_factorizations == 1u);
}
BOOST_AUTO_TEST_CASE(workspace_reuse_symmetric_dirichlet) {
  check_workspace_reuse<IP::Symmetric_Dirichlet_energy>();
}
BOOST_AUTO_TEST_CASE(workspace_reuse_arap) { check_workspace_reuse<IP::ARAP_energy>(); }

// After the alternating minimization, for each energy: the common subdivision
// (from the normal coordinates that followed every flip) reproduces the
// intrinsic result: vertex count V + sum max(n_e, 0), input area, and the
// energy computed from its own 3D positions and UVs equals the reported one.
template <class Energy>
void check_subdivision_after_alternation() {
  for (const std::string& name : kMeshes) {
    const Mesh mesh = ip_test::load(ip_test::repo_mesh(name));
    Tr tr(mesh);
    const IP::Normal_coordinates<> nc(tr);
    const double area = tr.total_area();
    const IP::Parameterization_result<> r = IP::parameterize(tr, Energy(), IP::UV_map());
    BOOST_TEST_REQUIRE(r.ok(), name << ": " << r.message);
    const IP::Common_subdivision sub = IP::make_common_subdivision(mesh, tr, nc, r.uv);
    BOOST_TEST_REQUIRE(sub.is_valid(), name << ": " << sub.error());
    BOOST_TEST(sub.mesh().number_of_vertices() ==
               mesh.number_of_vertices() + nc.total_crossings());
    const Tr sub_tr(sub.mesh());
    BOOST_TEST(std::abs(sub_tr.total_area() - area) <= 1e-12 * area);
    IP::UV_map uv(sub.mesh().number_of_vertices());
    for (auto v : sub.mesh().vertices()) {
      const auto p = get(sub.uv_map(), v);
      uv[v.idx()] = Eigen::Vector2d(p.x(), p.y());
    }
    const IP::Energy_value e = IP::evaluate_energy(Energy(), sub_tr, uv);
    BOOST_TEST(std::abs(e.reported - r.energy) <= 1e-9 * std::abs(r.energy),
               name << ": subdivision energy " << e.reported << " vs intrinsic " << r.energy);
    if (Energy::is_barrier) BOOST_TEST(IP::count_inverted_triangles(sub_tr, uv).not_positive() == 0u);
    BOOST_TEST_MESSAGE(Energy::name() << " " << name << ": subdivision " << sub.statistics().vertices
                                      << " vertices (ratio " << sub.statistics().vertex_ratio << ")");
  }
}
BOOST_AUTO_TEST_CASE(subdivision_after_alternation_harmonic) {
  check_subdivision_after_alternation<IP::Harmonic_energy>();
}
BOOST_AUTO_TEST_CASE(subdivision_after_alternation_conformal) {
  check_subdivision_after_alternation<IP::Conformal_energy>();
}
BOOST_AUTO_TEST_CASE(subdivision_after_alternation_arap) {
  check_subdivision_after_alternation<IP::ARAP_energy>();
}
BOOST_AUTO_TEST_CASE(subdivision_after_alternation_symmetric_dirichlet) {
  check_subdivision_after_alternation<IP::Symmetric_Dirichlet_energy>();
}
