// Injective ARAP (Optimizer_options::injective): the start map is
// inversion-free by the exact predicate, no position step and no flip pass
// ever leaves a non-positively oriented UV triangle, the energy never rises
// above the start, flips never raise it above the positions-only result,
// an inverted warm start is refused naming the face; the bounded line search
// and the barrier energy on their own.
#define BOOST_TEST_MODULE injective
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Alternating_minimization.h>
#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_barrier_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/ARAP_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/injective_line_search.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
using ip_test::Mesh;
using ip_test::Tr;

namespace {

// The repository meshes that read_disk_mesh() accepts, by name.
std::vector<std::pair<std::string, Mesh>> repository_meshes() {
  std::vector<std::pair<std::string, Mesh>> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(IP_TEST_DATA) + "/meshes")) {
    if (e.path().extension() != ".off") continue;
    Mesh m;
    const IP::Validation_result v = IP::read_disk_mesh(e.path().string(), m);
    if (!v.ok()) {
      BOOST_TEST_MESSAGE(e.path().filename() << " skipped: " << v.message);
      continue;
    }
    out.emplace_back(e.path().stem().string(), std::move(m));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  BOOST_TEST_REQUIRE(out.size() >= 6u);
  return out;
}

IP::Optimizer_options injective() {
  return IP::Optimizer_options().set_injective(true);
}

std::size_t not_positive(const Tr& tr, const IP::UV_map& uv) {
  return IP::count_inverted_triangles(tr, uv).not_positive();
}

} // namespace

// The start (conformal map, or Tutte's where it has inverted triangles) is
// positively oriented everywhere, by the exact predicate.
BOOST_AUTO_TEST_CASE(start_map_is_inversion_free) {
  for (const auto& [name, mesh] : repository_meshes()) {
    const Tr tr(mesh);
    IP::UV_map uv;
    IP::Optimizer_options o = injective();
    o.max_iterations = 0; // the start itself
    const IP::Optimizer_result r = IP::arap_local_global(tr, uv, o);
    BOOST_TEST_REQUIRE(r.ok(), name << ": " << r.message);
    BOOST_TEST(not_positive(tr, uv) == 0u, name);
  }
}

// Positions only: no inverted triangle where the unconstrained iteration has
// some, the energy not above the start, and the constraint actually active on
// some meshes (else this tests nothing).
BOOST_AUTO_TEST_CASE(positions_only_never_inverted) {
  std::size_t constrained = 0;
  for (const auto& [name, mesh] : repository_meshes()) {
    const Tr tr(mesh);
    IP::UV_map free_uv, uv;
    const IP::Optimizer_result r0 = IP::arap_local_global(tr, free_uv);
    const IP::Optimizer_result r = IP::arap_local_global(tr, uv, injective());
    BOOST_TEST_REQUIRE(r0.ok(), name << ": " << r0.message);
    BOOST_TEST_REQUIRE(r.ok(), name << ": " << r.message);
    BOOST_TEST(r.inverted_triangles == 0u, name);
    BOOST_TEST(not_positive(tr, uv) == 0u, name);
    BOOST_TEST_REQUIRE(!r.energy_history.empty());
    BOOST_TEST(r.energy <= r.energy_history.front(), name);
    BOOST_TEST(r.energy ==
                   IP::internal::raw_energy(IP::ARAP_energy(), IP::internal::face_data(tr), uv),
               name);
    if (r0.inverted_triangles > 0) ++constrained;
    BOOST_TEST_MESSAGE(name << ": unconstrained " << r0.energy << " (" << r0.inverted_triangles
                            << " inverted), injective " << r.energy);
  }
  BOOST_TEST(constrained >= 2u);
}

// With flips: every position step starts and ends inversion-free (so no
// flip pass created an inverted triangle), the records are monotone, and the
// result is not above the injective positions-only baseline.
BOOST_AUTO_TEST_CASE(alternation_never_inverted) {
  for (const auto& [name, mesh] : repository_meshes()) {
    Tr tr(mesh);
    IP::UV_map uv;
    std::size_t steps = 0, bad_entries = 0, bad_exits = 0;
    auto step = [&](Tr& t, IP::UV_map& u, std::size_t budget, double pause) {
      if (!u.empty() && not_positive(t, u) > 0) ++bad_entries;
      IP::Optimizer_options o = injective();
      if (budget > 0) o.max_iterations = static_cast<int>(budget);
      o.pause_relative_decrease = pause;
      const IP::Optimizer_result r = IP::arap_local_global(t, u, o);
      if (not_positive(t, u) > 0) ++bad_exits;
      ++steps;
      IP::Position_step_result p;
      p.ok = r.ok();
      p.message = r.message;
      p.energy = r.energy;
      p.iterations = static_cast<std::size_t>(r.iterations);
      p.converged = r.converged;
      p.hit_cap = r.hit_iteration_cap && budget == 0;
      return p;
    };
    const IP::Alternation_result a =
        IP::alternating_minimization(tr, uv, IP::ARAP_energy(), step, IP::Alternation_options());
    BOOST_TEST_REQUIRE(a.ok, name << ": " << a.message);
    BOOST_TEST(steps >= 1u);
    BOOST_TEST(bad_entries == 0u, name);
    BOOST_TEST(bad_exits == 0u, name);
    BOOST_TEST(not_positive(tr, uv) == 0u, name);
    ip_test::check_simple_planar(tr);
    for (std::size_t k = 0; k < a.iterations.size(); ++k) {
      const auto& it = a.iterations[k];
      BOOST_TEST(it.energy_after_flips <= it.energy_after_positions * (1 + 1e-10),
                 name << " " << k);
      if (k > 0)
        BOOST_TEST(it.energy_after_positions <=
                       a.iterations[k - 1].energy_after_flips * (1 + 1e-10),
                   name << " " << k);
    }
  }
}

// parameterize() with the option: zero inverted triangles with and without
// flips, and flips do not end above the positions-only baseline.
BOOST_AUTO_TEST_CASE(parameterize_injective_with_and_without_flips) {
  for (const auto& [name, mesh] : repository_meshes()) {
    IP::Parameterization_result<> res[2];
    for (int flips = 0; flips < 2; ++flips) {
      Mesh copy = mesh;
      auto uvm = copy.add_property_map<Mesh::Vertex_index, CGAL::Epick::Point_2>("v:uv").first;
      IP::Parameterization_options opt;
      opt.set_flips(flips == 1);
      opt.optimizer.injective = true;
      res[flips] = IP::parameterize(copy, IP::ARAP_energy(), uvm, opt);
      BOOST_TEST_REQUIRE(res[flips].ok(), name << ": " << res[flips].message);
      BOOST_TEST(res[flips].inverted_triangles == 0u, name << " flips " << flips);
      BOOST_TEST(res[flips].degenerate_uv_triangles == 0u, name << " flips " << flips);
      BOOST_TEST(not_positive(*res[flips].triangulation, res[flips].uv) == 0u, name);
    }
    BOOST_TEST(res[1].energy <= res[0].energy * (1 + 1e-9),
               name << ": flips " << res[1].energy << ", positions only " << res[0].energy);
    BOOST_TEST_MESSAGE(name << ": injective positions only " << res[0].energy << ", with flips "
                            << res[1].energy << " (" << res[1].alternation.total_flips
                            << " flips)");
  }
}

// A warm start with an inverted triangle is refused, naming a face.
BOOST_AUTO_TEST_CASE(inverted_warm_start_is_refused) {
  const Mesh mesh = ip_test::load(ip_test::repo_mesh("instyx_cathead"));
  const Tr tr(mesh);
  IP::UV_map uv;
  BOOST_TEST_REQUIRE(IP::arap_local_global(tr, uv, injective()).ok());
  uv[0].x() = -uv[0].x() + 10.0; // far away: its triangles turn over
  const IP::Optimizer_result r = IP::arap_local_global(tr, uv, injective());
  BOOST_TEST(r.status == IP::Optimizer_status::INITIAL_UV_INVERTED);
  BOOST_TEST(r.message.find("face") != std::string::npos, r.message);
  // without the mode the same start is accepted
  BOOST_TEST(IP::arap_local_global(tr, uv).ok());
}

// The line search on two triangles: a target that inverts one is cut short
// (positive result, step < 1, the energy bound respected); a harmless
// target is reached exactly.
BOOST_AUTO_TEST_CASE(line_search_bounds_the_step) {
  std::vector<IP::internal::Face_data> faces(2);
  faces[0].v = {{0, 1, 2}};
  faces[1].v = {{0, 2, 3}};
  for (auto& f : faces)
    f.rest = IP::Rest_triangle(1, 1, 1);
  const IP::UV_map from = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  IP::UV_map to = from, out;
  to[2] = Eigen::Vector2d(-1, -0.5); // across the diagonal: both triangles turn over
  const auto zero = [](const IP::UV_map&) { return 0.0; };
  IP::internal::Injective_step s =
      IP::internal::injective_line_search(faces, from, to, 0.9, 0.0, zero, out);
  BOOST_TEST(s.bounded);
  BOOST_TEST(s.step > 0);
  BOOST_TEST(s.step < 1);
  BOOST_TEST(IP::internal::all_positively_oriented(faces, out));
  // an energy that forbids any move: no step, `out` is `from`
  const auto moved = [&](const IP::UV_map& u) { return (u[2] - from[2]).norm(); };
  s = IP::internal::injective_line_search(faces, from, to, 0.9, 0.0, moved, out);
  BOOST_TEST(s.step == 0);
  BOOST_TEST((out[2] - from[2]).norm() == 0);
  // harmless target
  to = from;
  to[2] = Eigen::Vector2d(1.2, 1.1);
  s = IP::internal::injective_line_search(faces, from, to, 0.9, 0.0, zero, out);
  BOOST_TEST(!s.bounded);
  BOOST_TEST(s.step == 1);
  BOOST_TEST((out[2] - to[2]).norm() == 0);
}

// The barrier energy: equal to ARAP's density above the support, above it
// below, infinite for inverted and degenerate Jacobians, and its
// gradient matches central differences where the barrier is active.
BOOST_AUTO_TEST_CASE(barrier_energy) {
  const IP::ARAP_barrier_energy B(1.0, 0.1);
  const IP::ARAP_energy A;
  Eigen::Matrix2d J;
  J << 1.2, 0.3, -0.1, 0.9; // det 1.11
  BOOST_TEST(B.density(J) == A.density(J), boost::test_tools::tolerance(1e-14));
  J << 1.0, 0.0, 0.0, 0.05; // det 0.05 < 0.1
  BOOST_TEST(B.density(J) > A.density(J));
  J << 1.0, 0.0, 0.0, 0.0;
  BOOST_TEST(std::isinf(B.density(J)));
  J << 1.0, 0.0, 0.0, -0.1;
  BOOST_TEST(std::isinf(B.density(J)));
  // gradient and Hessian against central differences (as test_energies.cpp
  // checks the other energies), barrier active and not
  for (double s2 : {0.002, 0.03, 0.08, 0.5}) {
    J << 0.9, 0.2, -0.15, s2;
    const double h = 1e-7;
    Eigen::Matrix2d G_fd;
    Eigen::Matrix4d H_fd;
    for (int a = 0; a < 4; ++a) {
      Eigen::Matrix2d Jp = J, Jm = J;
      Jp.data()[a] += h;
      Jm.data()[a] -= h;
      G_fd.data()[a] = (B.density(Jp) - B.density(Jm)) / (2 * h);
      const Eigen::Matrix2d dG = (B.density_gradient(Jp) - B.density_gradient(Jm)) / (2 * h);
      H_fd.col(a) = Eigen::Map<const Eigen::Vector4d>(dG.data());
    }
    const Eigen::Matrix2d G = B.density_gradient(J);
    const Eigen::Matrix4d H = B.density_hessian(J, false);
    BOOST_TEST((G - G_fd).norm() <= 1e-5 * (1 + G_fd.norm()),
               "s2 " << s2 << ": " << G << " vs " << G_fd);
    BOOST_TEST((H - H_fd).norm() <= 1e-5 * (1 + H_fd.norm()),
               "s2 " << s2 << ": " << H << " vs " << H_fd);
  }
}
