// Tests of the position optimizers (optimizers/*.h) on intrinsic
// triangulations of the repository meshes: exact reproduction of a flat mesh,
// first- and second-order optimality (gradients from the energy traits vanish
// at free vertices, perturbations never lower the energy), agreement with
// CGAL's DCM (same quadratic), no worse than CGAL's LSCM and ARAP, symmetric
// Dirichlet injective and monotone, warm starts, the sparse solver layer, and
// error codes on bad input. Disabled cases sweep the shared corpus.

#define BOOST_TEST_MODULE test_optimizers
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimize_positions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseLU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace IP = CGAL::Intrinsic_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace fs = std::filesystem;
typedef CGAL::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef IP::Intrinsic_triangulation<> Tr;
using Eigen::Vector2d;

namespace {

const std::vector<std::string> kRepoMeshes = {
    "cgal_alstom_test4_cc0",   "cgal_nefertiti", "cgal_patch-20", "instyx_cathead",
    "instyx_hemisphere_small", "libigl_grid",    "optcuts_cat",   "trimesh_capsule"};

std::string repo_path(const std::string& name) {
  return std::string(IP_TEST_DATA) + "/meshes/" + name + ".off";
}

Mesh load(const std::string& path) {
  Mesh m;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_mesh(path, m) && !m.is_empty(),
                        "cannot read " << path);
  return m;
}

bool has_zero_area_face(const Mesh& m) {
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    if (CGAL::collinear(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))))
      return true;
  }
  return false;
}

// Free vertices: boundary fixed (harmonic) or everything but the two
// vertices with the largest gradient (conformal pins), or all.
enum class Free { Interior, All_but_two, All };

// max_v |grad_v| over free vertices, times the UV diameter, over max(E, floor):
// a dimensionless first-order optimality measure.
template <class Energy>
double relative_gradient(const Energy& energy, const Tr& tr, const IP::UV_map& uv, Free free) {
  const Eigen::VectorXd g = IP::energy_gradient(energy, tr, uv);
  std::vector<double> norms;
  for (std::size_t v = 0; v < uv.size(); ++v) {
    if (free == Free::Interior && tr.is_border(tr.vertex(v))) continue;
    norms.push_back(g.segment<2>(2 * v).norm());
  }
  std::sort(norms.begin(), norms.end());
  if (free == Free::All_but_two) norms.resize(norms.size() - 2);
  Eigen::AlignedBox2d box;
  for (const Vector2d& p : uv)
    box.extend(p);
  const double E = IP::evaluate_energy(energy, tr, uv).raw;
  const double floor = 1e-6 * tr.total_area(); // for energies that vanish (flat mesh)
  return (norms.empty() ? 0.0 : norms.back()) * box.diagonal().norm() / std::max(E, floor);
}

// Raw energy change when every free vertex moves by a random offset of size
// `amp` (relative to the UV diameter); minimum over `trials` trials. For a
// barrier energy, perturbations that make a UV triangle non-positive are
// outside the feasible set and skipped.
template <class Energy>
double min_perturbed_increase(const Energy& energy, const Tr& tr, const IP::UV_map& uv, Free free,
                              double amp, int trials, unsigned seed) {
  const double E0 = IP::evaluate_energy(energy, tr, uv).raw;
  Eigen::AlignedBox2d box;
  for (const Vector2d& p : uv)
    box.extend(p);
  const double a = amp * box.diagonal().norm();
  // the two pins of the conformal map: the two largest gradients
  std::vector<bool> pinned(uv.size(), false);
  if (free == Free::All_but_two) {
    const Eigen::VectorXd g = IP::energy_gradient(energy, tr, uv);
    std::vector<std::pair<double, std::size_t>> n;
    for (std::size_t v = 0; v < uv.size(); ++v)
      n.emplace_back(g.segment<2>(2 * v).norm(), v);
    std::sort(n.rbegin(), n.rend());
    pinned[n[0].second] = pinned[n[1].second] = true;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = std::numeric_limits<double>::infinity();
  for (int t = 0; t < trials; ++t) {
    IP::UV_map p = uv;
    for (std::size_t v = 0; v < uv.size(); ++v) {
      if (pinned[v] || (free == Free::Interior && tr.is_border(tr.vertex(v)))) continue;
      p[v] += a * Vector2d(U(rng), U(rng));
    }
    if (Energy::is_barrier && IP::count_inverted_triangles(tr, p).not_positive() > 0) continue;
    worst = std::min(worst, IP::evaluate_energy(energy, tr, p).raw - E0);
  }
  return worst;
}

Mesh::Halfedge_index border_halfedge_from_smallest_vertex(const Mesh& m) {
  Mesh::Halfedge_index best;
  bool found = false;
  for (auto h : m.halfedges())
    if (m.is_border(h) && (!found || m.source(h) < m.source(best))) {
      best = h;
      found = true;
    }
  return best;
}

// CGAL's result copied into a UV_map by vertex index.
IP::UV_map to_uv_map(const Mesh& m, Mesh::Property_map<Mesh::Vertex_index, K::Point_2> uvpm) {
  IP::UV_map uv(m.number_of_vertices());
  for (auto v : m.vertices())
    uv[v.idx()] = Vector2d(uvpm[v].x(), uvpm[v].y());
  return uv;
}

bool all_finite(const IP::UV_map& uv) {
  for (const Vector2d& p : uv)
    if (!p.allFinite()) return false;
  return true;
}

bool is_monotone(const std::vector<double>& h) {
  for (std::size_t i = 1; i < h.size(); ++i)
    if (!(h[i] <= h[i - 1])) return false;
  return true;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

// ---------------------------------------------------------------------------
// (1) a planar mesh is reproduced up to similarity / rigid motion

BOOST_AUTO_TEST_CASE(flat_grid_reaches_identity) {
  const Mesh m = load(repo_path("libigl_grid"));
  for (auto v : m.vertices())
    BOOST_REQUIRE_EQUAL(m.point(v).z(), 0.0); // planar
  const Tr tr(m);
  const double area = tr.total_area();

  // conformal: a similarity of the input, energy ~ 0
  IP::UV_map uv;
  IP::Optimizer_result r = IP::conformal_map(tr, uv);
  BOOST_REQUIRE(r.ok());
  BOOST_TEST(r.reported_energy < 1e-12);
  BOOST_TEST(std::abs(r.uv_area - area) < 1e-9 * area); // normalized to the surface area
  // it is a similarity: all edge lengths scaled by one factor (1 after normalization)
  double max_dev = 0;
  for (auto e : tr.mesh().edges()) {
    const auto h = tr.mesh().halfedge(e);
    const double l_uv = (uv[tr.mesh().source(h).idx()] - uv[tr.mesh().target(h).idx()]).norm();
    max_dev = std::max(max_dev, std::abs(l_uv / tr.length(e) - 1));
  }
  BOOST_TEST(max_dev < 1e-8);

  // ARAP: from the conformal start, an isometry, energy ~ 0
  uv.clear();
  r = IP::arap_local_global(tr, uv);
  BOOST_REQUIRE(r.ok());
  BOOST_TEST(r.converged);
  BOOST_TEST(r.energy < 1e-12 * area);

  // symmetric Dirichlet from Tutte: the isometry, energy 2 · area
  uv.clear();
  r = IP::minimize_symmetric_dirichlet(tr, uv);
  BOOST_REQUIRE(r.ok());
  BOOST_TEST(r.converged);
  BOOST_TEST(std::abs(r.energy - 2 * area) <= 1e-6 * 2 * area);
  BOOST_TEST(r.inverted_triangles == 0u);

  // harmonic with the circle boundary: the interior gradient vanishes
  r = IP::harmonic_map(tr, uv);
  BOOST_REQUIRE(r.ok());
  BOOST_TEST(relative_gradient(IP::Harmonic_energy(), tr, uv, Free::Interior) < 1e-10);
  // and its boundary is on CGAL's circle (centre (0.5, 0.5), radius 0.5)
  for (std::size_t v = 0; v < uv.size(); ++v)
    if (tr.is_border(tr.vertex(v)))
      BOOST_TEST(std::abs((uv[v] - Vector2d(0.5, 0.5)).norm() - 0.5) < 1e-15);
}

// ---------------------------------------------------------------------------
// (1b) the default conformal map reaches the minimum of E_C / A: the smallest
// positive eigenvalue of the pencil H u = lambda M u (H, M the Hessians of
// E_C and of the UV area), computed densely here from the per-face Hessians
// of the energy traits (not from the optimizer's split assembly), with one
// vertex pinned for translation. Its result is no higher than the pinned
// minimizer for any pair of pins, and does not depend on the linear solver.

BOOST_AUTO_TEST_CASE(conformal_reaches_the_smallest_eigenvalue) {
  for (const char* name : {"cgal_nefertiti", "cgal_patch-20", "instyx_cathead", "optcuts_cat"}) {
    BOOST_TEST_CONTEXT(name) {
      const Tr tr(load(repo_path(name)));
      const std::vector<IP::internal::Face_data> faces = IP::internal::face_data(tr);
      const int n = static_cast<int>(tr.number_of_vertices());
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2 * n, 2 * n), M = H;
      const Vector2d z = Vector2d::Zero();
      for (const IP::internal::Face_data& f : faces) {
        if (f.rest.is_degenerate()) continue;
        const Eigen::Matrix<double, 6, 6> Hf =
            IP::triangle_energy_hessian(IP::Conformal_energy(), f.rest, z, z, z, false);
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b)
            H(2 * f.v[a / 2] + a % 2, 2 * f.v[b / 2] + b % 2) += Hf(a, b);
        // signed area 1/2 sum_k (x_k y_{k+1} - x_{k+1} y_k) = 1/2 uᵀ M u
        for (int k = 0; k < 3; ++k) {
          const int i = f.v[k], j = f.v[(k + 1) % 3];
          M(2 * i, 2 * j + 1) += 0.5;
          M(2 * j + 1, 2 * i) += 0.5;
          M(2 * j, 2 * i + 1) -= 0.5;
          M(2 * i + 1, 2 * j) -= 0.5;
        }
      }
      // pin vertex 0 (translation): H is then positive definite on a curved mesh
      const Eigen::MatrixXd Hp = H.bottomRightCorner(2 * n - 2, 2 * n - 2);
      const Eigen::MatrixXd Mp = M.bottomRightCorner(2 * n - 2, 2 * n - 2);
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Mp, Hp);
      BOOST_REQUIRE(es.info() == Eigen::Success);
      const double lambda_min = 1.0 / es.eigenvalues().maxCoeff();
      IP::UV_map uv;
      const IP::Optimizer_result r = IP::conformal_map(tr, uv);
      BOOST_REQUIRE(r.ok());
      BOOST_TEST(r.reported_energy >= lambda_min * (1 - 1e-9));
      BOOST_TEST(r.reported_energy <= lambda_min * (1 + 1e-6),
                 name << ": " << r.reported_energy << " vs the minimum " << lambda_min);
      BOOST_TEST(r.iterations <= 15);
      // no pinned minimizer is better (boundary pairs and an interior one)
      std::vector<std::size_t> loop; // the boundary vertices, in any order
      for (auto h : tr.mesh().halfedges())
        if (tr.mesh().is_border(h)) loop.push_back(tr.mesh().target(h).idx());
      const std::size_t nb = loop.size(), other = loop[0] == 0 ? 1 : 0;
      typedef std::pair<std::size_t, std::size_t> Pins;
      for (const Pins& pins : {Pins(loop[0], loop[nb / 2]), Pins(loop[nb / 3], loop[(2 * nb) / 3]),
                               Pins(loop[1], loop[2]), Pins(loop[0], other)}) {
        IP::UV_map pinned;
        const IP::Optimizer_result p =
            IP::conformal_map(tr, pinned,
                              IP::Optimizer_options().set_conformal_pins(
                                  static_cast<long>(pins.first), static_cast<long>(pins.second)));
        BOOST_REQUIRE(p.ok());
        BOOST_TEST(p.iterations == 1);
        BOOST_TEST(r.reported_energy <= p.reported_energy * (1 + 1e-12));
      }
      // the same minimum with Eigen's LDLT as with CHOLMOD
      IP::UV_map by_ldlt;
      IP::Optimizer_options o;
      o.linear_solver = IP::Linear_solver::Eigen_simplicial_LDLT;
      const IP::Optimizer_result e = IP::conformal_map(tr, by_ldlt, o);
      BOOST_REQUIRE(e.ok());
      BOOST_TEST(std::abs(e.reported_energy - r.reported_energy) <= 1e-8 * r.reported_energy);
    }
  }
}

// The split assembly of the conformal system: 1/2 uᵀ M_A u is the UV area
// and 1/2 uᵀ (diag(L, L) - M_A) u the conformal energy for any UVs, with
// M_A carried by the boundary edges only.
BOOST_AUTO_TEST_CASE(conformal_system_is_the_energy_and_the_area) {
  for (const std::string& name : kRepoMeshes) {
    BOOST_TEST_CONTEXT(name) {
      const Mesh m = load(repo_path(name));
      const Tr tr(m);
      const std::vector<IP::internal::Face_data> faces = IP::internal::face_data(tr);
      const IP::internal::Conformal_system system(faces, tr.number_of_vertices());
      std::size_t boundary_edges = 0;
      for (auto h : tr.mesh().halfedges())
        boundary_edges += tr.mesh().is_border(h);
      if (!has_zero_area_face(m)) BOOST_TEST(system.area_edges.size() == boundary_edges);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      IP::UV_map uv(tr.number_of_vertices());
      Eigen::VectorXd u(2 * uv.size());
      for (std::size_t v = 0; v < uv.size(); ++v) {
        uv[v] = Vector2d(U(rng), U(rng));
        u.segment<2>(2 * v) = uv[v];
      }
      const IP::Energy_value e = IP::internal::evaluate_energy(IP::Conformal_energy(), faces, uv);
      const double A = 0.5 * u.dot(system.area_times(u));
      const double E = 0.5 * u.dot(system.hessian_times(u));
      double scale = 0; // of the area terms, for the rounding
      for (const IP::internal::Face_data& f : faces)
        scale += std::abs(IP::triangle_uv_area(f.rest, uv[f.v[0]], uv[f.v[1]], uv[f.v[2]]));
      BOOST_TEST(std::abs(A - e.uv_area) <= 1e-12 * scale);
      // (zero-area triangles add their weak spring to the matrix only)
      BOOST_TEST(std::abs(E - e.raw) <= 1e-12 * scale + 1e-8 * e.raw);
    }
  }
}

// ---------------------------------------------------------------------------
// (2) optimality at the result for every energy

BOOST_AUTO_TEST_CASE(gradient_vanishes_and_perturbations_do_not_help) {
  for (const std::string& name : kRepoMeshes) {
    BOOST_TEST_CONTEXT(name) {
      const Mesh m = load(repo_path(name));
      const Tr tr(m);
      IP::UV_map uv;
      // harmonic: minimizer of a convex quadratic over the interior
      IP::Optimizer_result r = IP::harmonic_map(tr, uv);
      BOOST_REQUIRE(r.ok());
      const double gh = relative_gradient(IP::Harmonic_energy(), tr, uv, Free::Interior);
      BOOST_TEST(gh < 1e-8);
      BOOST_TEST(min_perturbed_increase(IP::Harmonic_energy(), tr, uv, Free::Interior, 1e-4, 5,
                                        1) >= -1e-14 * r.energy);
      // conformal: the free-boundary minimizer of E_C / A_uv. Interior
      // vertices do not change A_uv, so E_C is stationary there; and no
      // perturbation of any vertex lowers the reported ratio.
      r = IP::conformal_map(tr, uv);
      BOOST_REQUIRE(r.ok());
      const double gc = relative_gradient(IP::Conformal_energy(), tr, uv, Free::Interior);
      // (zero-area triangles carry no energy but keep a weak spring, see
      // Conformal_optimizer.h: their vertices are not stationary for E_C alone)
      if (!has_zero_area_face(m)) BOOST_TEST(gc < 1e-6, name << ": conformal interior gradient " << gc);
      BOOST_TEST(min_perturbed_increase(IP::Conformal_energy(), tr, uv, Free::Interior, 1e-4, 5,
                                        2) >= -1e-12 * r.energy);
      {
        const double q0 = IP::evaluate_energy(IP::Conformal_energy(), tr, uv).reported;
        Eigen::AlignedBox2d box;
        for (const Vector2d& p : uv) box.extend(p);
        std::mt19937 rng(3);
        std::normal_distribution<double> N(0.0, 1e-5 * box.diagonal().norm());
        double worst = std::numeric_limits<double>::infinity();
        for (int t = 0; t < 5; ++t) {
          IP::UV_map pu = uv;
          for (Vector2d& p : pu) p += Vector2d(N(rng), N(rng));
          worst = std::min(worst, IP::evaluate_energy(IP::Conformal_energy(), tr, pu).reported - q0);
        }
        BOOST_TEST(worst >= -1e-9 * q0 - 1e-15, name << ": perturbation lowered E_C/A by " << -worst);
      }
      // symmetric Dirichlet: free boundary, all vertices. Zero-area triangles
      // carry no energy but are kept positively oriented: there the result
      // is a constrained minimum, with a gradient at their vertices.
      uv.clear();
      r = IP::minimize_symmetric_dirichlet(tr, uv);
      BOOST_REQUIRE(r.ok());
      BOOST_TEST(r.converged);
      const double gs = relative_gradient(IP::Symmetric_Dirichlet_energy(), tr, uv, Free::All);
      if (!has_zero_area_face(m)) BOOST_TEST(gs < 1e-3);
      BOOST_TEST(min_perturbed_increase(IP::Symmetric_Dirichlet_energy(), tr, uv, Free::All, 1e-6,
                                        5, 3) >= -1e-12 * r.energy);
      // ARAP: free boundary, all vertices
      uv.clear();
      r = IP::arap_local_global(tr, uv);
      BOOST_REQUIRE(r.ok());
      const double ga = relative_gradient(IP::ARAP_energy(), tr, uv, Free::All);
      BOOST_TEST(ga < (r.converged ? 1e-2 : 1.0));
      BOOST_TEST(is_monotone(r.energy_history));
      BOOST_TEST(min_perturbed_increase(IP::ARAP_energy(), tr, uv, Free::All, 1e-5, 5, 4) >=
                 -1e-9 * r.energy);
      BOOST_TEST_MESSAGE(name << ": relative gradients harmonic " << gh << ", conformal " << gc
                              << ", SD " << gs << ", ARAP " << ga << " (" << r.iterations
                              << " ARAP iterations" << (r.converged ? "" : ", cap") << ")");
    }
  }
}

// ---------------------------------------------------------------------------
// (3) harmonic = CGAL's discrete conformal map with the same circle

BOOST_AUTO_TEST_CASE(harmonic_equals_cgal_dcm) {
  typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Border;
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType>>
      LU;
  typedef SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border, LU> DCM;
  int compared = 0;
  for (const std::string& name : kRepoMeshes) {
    BOOST_TEST_CONTEXT(name) {
      Mesh m = load(repo_path(name));
      if (has_zero_area_face(m)) continue; // CGAL's cotangents are undefined there
      const Tr tr(m);
      IP::UV_map uv;
      const IP::Optimizer_result r = IP::harmonic_map(tr, uv);
      BOOST_REQUIRE(r.ok());
      auto uvpm = m.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
      const SMP::Error_code err =
          SMP::parameterize(m, DCM(), border_halfedge_from_smallest_vertex(m), uvpm);
      BOOST_REQUIRE(err == SMP::OK);
      const IP::UV_map cgal = to_uv_map(m, uvpm);
      double d = 0;
      for (std::size_t v = 0; v < uv.size(); ++v)
        d = std::max(d, (uv[v] - cgal[v]).norm());
      BOOST_TEST(d < 1e-8);
      BOOST_TEST_MESSAGE(name << ": max |harmonic - CGAL DCM| = " << d);
      ++compared;
    }
  }
  BOOST_TEST(compared >= 6);
}

// ---------------------------------------------------------------------------
// (4) no worse than CGAL's LSCM (conformal energy) and ARAP (ARAP energy)

BOOST_AUTO_TEST_CASE(not_worse_than_cgal_lscm_and_arap) {
  int compared_lscm = 0, compared_arap = 0;
  for (const std::string& name : kRepoMeshes) {
    BOOST_TEST_CONTEXT(name) {
      Mesh m = load(repo_path(name));
      if (has_zero_area_face(m)) continue;
      const Tr tr(m);
      auto uvpm = m.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
      const auto bhd = border_halfedge_from_smallest_vertex(m);
      {
        IP::UV_map uv;
        const IP::Optimizer_result r = IP::conformal_map(tr, uv);
        BOOST_REQUIRE(r.ok());
        const SMP::Error_code err =
            SMP::parameterize(m, SMP::LSCM_parameterizer_3<Mesh>(), bhd, uvpm);
        const IP::UV_map cgal = to_uv_map(m, uvpm);
        if (err == SMP::OK && all_finite(cgal) &&
            IP::count_inverted_triangles(tr, cgal).not_positive() == 0) {
          const double ec = IP::evaluate_energy(IP::Conformal_energy(), tr, cgal).reported;
          BOOST_TEST(r.reported_energy <= ec * (1 + 1e-9));
          BOOST_TEST_MESSAGE(name << ": conformal (reported) ours " << r.reported_energy
                                  << ", CGAL LSCM " << ec);
          ++compared_lscm;
        }
      }
      if (m.number_of_faces() <= 2000) { // CGAL's ARAP refactorizes every iteration: slow
        IP::UV_map uv;
        const IP::Optimizer_result r = IP::arap_local_global(tr, uv);
        BOOST_REQUIRE(r.ok());
        const SMP::Error_code err =
            SMP::parameterize(m, SMP::ARAP_parameterizer_3<Mesh>(), bhd, uvpm);
        const IP::UV_map cgal = to_uv_map(m, uvpm);
        if (err == SMP::OK && all_finite(cgal) &&
            IP::count_inverted_triangles(tr, cgal).not_positive() == 0) {
          const double ea = IP::evaluate_energy(IP::ARAP_energy(), tr, cgal).raw;
          BOOST_TEST(r.energy <= ea * (1 + 1e-9));
          BOOST_TEST_MESSAGE(name << ": ARAP ours " << r.energy << " (" << r.iterations
                                  << " iterations), CGAL ARAP " << ea);
          ++compared_arap;
        }
      }
    }
  }
  BOOST_TEST(compared_lscm >= 4);
  BOOST_TEST(compared_arap >= 3);
}

// The same conformal comparison on every corpus mesh where CGAL's LSCM result
// has no inverted triangle. Both energies are evaluated with our reported
// convention; an absolute 1e-12 absorbs round-off on flat meshes (both ~0).
BOOST_AUTO_TEST_CASE(corpus_conformal_not_worse_than_cgal_lscm, *boost::unit_test::disabled()) {
  const std::vector<fs::path> files = ip_test::corpus_files("corpus_conformal_not_worse_than_cgal_lscm");
  if (files.empty()) return;
  int compared = 0, passed = 0;
  for (const fs::path& p : files) {
    BOOST_TEST_CONTEXT(p.filename().string()) {
      Mesh m;
      if (!CGAL::IO::read_polygon_mesh(p.string(), m) || m.is_empty()) continue;
      const Tr tr(m);
      if (!tr.is_valid()) continue;
      IP::UV_map uv;
      const IP::Optimizer_result r = IP::conformal_map(tr, uv);
      BOOST_TEST(r.ok());
      if (!r.ok()) continue;
      auto uvpm = m.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
      const SMP::Error_code err = SMP::parameterize(m, SMP::LSCM_parameterizer_3<Mesh>(),
                                                    border_halfedge_from_smallest_vertex(m), uvpm);
      const IP::UV_map cgal = to_uv_map(m, uvpm);
      if (err != SMP::OK || !all_finite(cgal) ||
          IP::count_inverted_triangles(tr, cgal).not_positive() != 0)
        continue;
      const double ec = IP::evaluate_energy(IP::Conformal_energy(), tr, cgal).reported;
      const bool ok = r.reported_energy <= ec * (1 + 1e-9) + 1e-12;
      BOOST_TEST(ok);
      ++compared;
      passed += ok ? 1 : 0;
      BOOST_TEST_MESSAGE(p.filename().string()
                         << ": conformal (reported) ours " << r.reported_energy << " ("
                         << r.iterations << " solves), CGAL LSCM " << ec << ", ratio "
                         << r.reported_energy / ec);
    }
  }
  BOOST_TEST(compared > 0);
  BOOST_TEST_MESSAGE("corpus: " << passed << "/" << compared
                                << " meshes no worse than CGAL's LSCM (of " << files.size() << ")");
}

// ---------------------------------------------------------------------------
// (5) symmetric Dirichlet: injective, finite, monotone on every repository mesh

BOOST_AUTO_TEST_CASE(symmetric_dirichlet_injective_and_monotone) {
  for (const std::string& name : kRepoMeshes) {
    BOOST_TEST_CONTEXT(name) {
      const Tr tr(load(repo_path(name)));
      IP::UV_map uv;
      const IP::Optimizer_result t = IP::tutte_embedding(tr, uv);
      BOOST_REQUIRE(t.ok());
      BOOST_TEST(IP::count_inverted_triangles(tr, uv).not_positive() == 0u);
      uv.clear();
      const IP::Optimizer_result r = IP::minimize_symmetric_dirichlet(tr, uv);
      BOOST_REQUIRE_MESSAGE(r.ok(), r.message);
      BOOST_TEST(r.converged);
      BOOST_TEST(!r.hit_iteration_cap);
      BOOST_TEST(r.inverted_triangles == 0u);
      BOOST_TEST(IP::count_inverted_triangles(tr, uv).not_positive() == 0u);
      BOOST_TEST(std::isfinite(r.energy));
      BOOST_TEST(r.energy >= 2 * tr.total_area() * (1 - 1e-12)); // D >= 2
      BOOST_TEST(is_monotone(r.energy_history));
      BOOST_TEST(r.energy_history.size() == static_cast<std::size_t>(r.iterations) + 1);
      BOOST_TEST(r.energy == r.energy_history.back());
      BOOST_TEST_MESSAGE(name << ": SD " << r.energy << " (" << r.energy / tr.total_area()
                              << " x area), " << r.iterations << " iterations, " << r.seconds
                              << " s");
    }
  }
}

// ---------------------------------------------------------------------------
// (6) warm start from a converged result

BOOST_AUTO_TEST_CASE(warm_start_from_converged_result) {
  for (const char* name : {"cgal_nefertiti", "optcuts_cat", "cgal_patch-20"}) {
    BOOST_TEST_CONTEXT(name) {
      const Tr tr(load(repo_path(name)));
      IP::UV_map uv;
      IP::Optimizer_result a = IP::minimize_symmetric_dirichlet(tr, uv);
      BOOST_REQUIRE(a.ok() && a.converged);
      IP::Optimizer_result b = IP::minimize_symmetric_dirichlet(tr, uv);
      BOOST_REQUIRE(b.ok());
      BOOST_TEST(b.converged);
      BOOST_TEST(b.iterations <= 2);
      BOOST_TEST(std::abs(b.energy - a.energy) <= 1e-9 * a.energy);

      uv.clear();
      a = IP::arap_local_global(tr, uv);
      BOOST_REQUIRE(a.ok() && a.converged);
      b = IP::arap_local_global(tr, uv);
      BOOST_REQUIRE(b.ok());
      BOOST_TEST(b.converged);
      BOOST_TEST(b.iterations <= 2);
      BOOST_TEST(b.energy <= a.energy * (1 + 1e-12));
      BOOST_TEST(std::abs(b.energy - a.energy) <= 1e-8 * a.energy);

      // the quadratic ones re-solve: same result whatever the input UVs
      a = IP::conformal_map(tr, uv);
      const IP::UV_map first = uv;
      for (Vector2d& p : uv)
        p = Vector2d(3, -1);
      b = IP::conformal_map(tr, uv);
      BOOST_TEST(b.reported_energy == a.reported_energy);
      BOOST_TEST(uv == first);
    }
  }
}

// ---------------------------------------------------------------------------
// options: plain local/global vs Anderson acceleration, solver choice in Newton

BOOST_AUTO_TEST_CASE(arap_acceleration_and_newton_solvers) {
  const Tr tr(load(repo_path("optcuts_cat")));
  IP::UV_map a, b;
  const IP::Optimizer_result plain =
      IP::arap_local_global(tr, a, IP::Optimizer_options().set_arap_anderson_depth(0));
  const IP::Optimizer_result fast = IP::arap_local_global(tr, b);
  BOOST_REQUIRE(plain.ok() && fast.ok());
  BOOST_TEST(is_monotone(plain.energy_history));
  BOOST_TEST(is_monotone(fast.energy_history));
  BOOST_TEST(plain.converged);
  BOOST_TEST(fast.converged);
  BOOST_TEST(fast.iterations < plain.iterations);
  BOOST_TEST(std::abs(fast.energy - plain.energy) <= 1e-5 * plain.energy);
  BOOST_TEST_MESSAGE("optcuts_cat ARAP: plain " << plain.energy << " in " << plain.iterations
                                                << " iterations, accelerated " << fast.energy
                                                << " in " << fast.iterations);

  a.clear();
  b.clear();
  const IP::Optimizer_result ldlt = IP::minimize_symmetric_dirichlet(
      tr, a, IP::Optimizer_options().set_linear_solver(IP::Linear_solver::Eigen_simplicial_LDLT));
  const IP::Optimizer_result dflt = IP::minimize_symmetric_dirichlet(tr, b);
  BOOST_REQUIRE(ldlt.ok() && dflt.ok());
  BOOST_TEST(std::abs(ldlt.energy - dflt.energy) <= 1e-8 * dflt.energy);
  // without the exact Hessian and the extrapolation: same minimum, more iterations
  a.clear();
  const IP::Optimizer_result basic =
      IP::minimize_symmetric_dirichlet(tr, a,
                                       IP::Optimizer_options()
                                           .set_newton_exact_hessian_near_convergence(false)
                                           .set_newton_extrapolation(false));
  BOOST_REQUIRE(basic.ok());
  BOOST_TEST(basic.converged);
  BOOST_TEST(basic.inverted_triangles == 0u);
  BOOST_TEST(std::abs(basic.energy - dflt.energy) <= 1e-6 * dflt.energy);
  BOOST_TEST_MESSAGE("optcuts_cat SD: " << dflt.iterations << " iterations, " << basic.iterations
                                        << " without exact Hessian and extrapolation");
  // conjugate gradients on the last factorization (inexact directions): same minimum
  a.clear();
  const IP::Optimizer_result reuse = IP::minimize_symmetric_dirichlet(
      tr, a, IP::Optimizer_options().set_newton_reuse_factorization(true));
  BOOST_REQUIRE_MESSAGE(reuse.ok(), reuse.message);
  BOOST_TEST(reuse.converged);
  BOOST_TEST(reuse.inverted_triangles == 0u);
  BOOST_TEST(IP::count_inverted_triangles(tr, a).not_positive() == 0u);
  BOOST_TEST(is_monotone(reuse.energy_history));
  BOOST_TEST(std::abs(reuse.energy - dflt.energy) <= 1e-6 * dflt.energy);
  BOOST_TEST_MESSAGE("optcuts_cat SD: " << reuse.iterations
                                        << " iterations with factorization reuse");
}

// ---------------------------------------------------------------------------
// dispatch on Energy::default_optimizer, user energies

namespace {
// A user energy without an optimizer of its kind (the local/global solver
// fits rotations: ARAP only).
struct Local_global_user_energy : IP::Harmonic_energy {
  static constexpr IP::Optimizer_kind default_optimizer = IP::Optimizer_kind::Local_global;
  static constexpr IP::Energy_structure structure = IP::Energy_structure::General;
  static const char* name() { return "user_local_global"; }
};
// A user energy asking for the LSCM solver without being the LSCM energy.
struct Free_boundary_user_energy : IP::Harmonic_energy {
  static constexpr IP::Optimizer_kind default_optimizer = IP::Optimizer_kind::Free_boundary_linear;
  static constexpr IP::Energy_structure structure = IP::Energy_structure::General;
  static const char* name() { return "user_free_boundary"; }
};
// A user quadratic energy on a fixed boundary (twice the harmonic energy).
// Derived from Harmonic_energy, it must redeclare its structure: it is not
// the Dirichlet energy that harmonic_map() solves for.
struct Double_harmonic_energy : IP::Harmonic_energy {
  static constexpr IP::Energy_structure structure = IP::Energy_structure::General;
  static const char* name() { return "double_harmonic"; }
  double density(const Eigen::Matrix2d& J) const { return J.squaredNorm(); }
  Eigen::Matrix2d density_gradient(const Eigen::Matrix2d& J) const { return 2 * J; }
  Eigen::Matrix4d density_hessian(const Eigen::Matrix2d&, bool) const {
    return 2 * Eigen::Matrix4d::Identity();
  }
};
} // namespace

BOOST_AUTO_TEST_CASE(optimize_positions_dispatches_on_the_energy) {
  const Tr tr(load(repo_path("instyx_cathead")));
  IP::UV_map a, b;
  IP::Optimizer_result ra = IP::optimize_positions(IP::Harmonic_energy(), tr, a);
  IP::Optimizer_result rb = IP::harmonic_map(tr, b);
  BOOST_TEST(ra.energy == rb.energy);
  // generic fixed-boundary quadratic path = harmonic map
  IP::UV_map c;
  const IP::Optimizer_result rc = IP::optimize_positions(Double_harmonic_energy(), tr, c);
  BOOST_REQUIRE(rc.ok());
  double d = 0;
  for (std::size_t v = 0; v < c.size(); ++v)
    d = std::max(d, (c[v] - b[v]).norm());
  BOOST_TEST(d < 1e-10);
  BOOST_TEST(std::abs(rc.energy - 2 * rb.energy) < 1e-10 * rb.energy);

  a.clear();
  b.clear();
  ra = IP::optimize_positions(IP::Conformal_energy(), tr, a);
  rb = IP::conformal_map(tr, b);
  BOOST_TEST(ra.reported_energy == rb.reported_energy);
  a.clear();
  b.clear();
  ra = IP::optimize_positions(IP::Symmetric_Dirichlet_energy(), tr, a);
  rb = IP::minimize_symmetric_dirichlet(tr, b);
  BOOST_TEST(ra.energy == rb.energy);
  a.clear();
  b.clear();
  ra = IP::optimize_positions(IP::ARAP_energy(), tr, a);
  rb = IP::arap_local_global(tr, b);
  BOOST_TEST(ra.energy == rb.energy);
  // an energy asking for an optimizer it cannot use does not compile
  // (optimize_positions() static_asserts Energy_traits<E>::supported)
  static_assert(!IP::Energy_traits<Local_global_user_energy>::supported);
  static_assert(IP::Energy_traits<Double_harmonic_energy>::supported);
  static_assert(IP::Energy_traits<IP::Harmonic_energy>::supported &&
                IP::Energy_traits<IP::Conformal_energy>::supported &&
                IP::Energy_traits<IP::Symmetric_Dirichlet_energy>::supported &&
                IP::Energy_traits<IP::ARAP_energy>::supported);
  static_assert(!IP::Energy_traits<Free_boundary_user_energy>::supported);
}

// ---------------------------------------------------------------------------
// the sparse SPD solver layer

BOOST_AUTO_TEST_CASE(sparse_spd_solver_analyze_once_factorize_many) {
  // 1D Laplacian + shift: SPD, tridiagonal
  const int n = 50;
  std::vector<IP::Linear_solver> kinds = {IP::Linear_solver::Eigen_simplicial_LDLT};
  if (IP::is_linear_solver_available(IP::Linear_solver::Cholmod_simplicial)) {
    kinds.push_back(IP::Linear_solver::Cholmod_simplicial);
    kinds.push_back(IP::Linear_solver::Cholmod_supernodal);
  }
  for (IP::Linear_solver kind : kinds) {
    BOOST_TEST_CONTEXT(IP::linear_solver_name(kind)) {
      IP::Sparse_spd_solver solver(kind);
      BOOST_TEST(solver.kind() == kind);
      auto matrix = [n](double shift) {
        std::vector<Eigen::Triplet<double>> t;
        for (int i = 0; i < n; ++i) {
          t.emplace_back(i, i, 2 + shift);
          if (i > 0) t.emplace_back(i, i - 1, -1);
          if (i + 1 < n) t.emplace_back(i, i + 1, -1);
        }
        IP::Sparse_matrix A(n, n);
        A.setFromTriplets(t.begin(), t.end());
        return A;
      };
      BOOST_REQUIRE(solver.analyze_pattern(matrix(0.1)));
      for (double shift : {0.1, 1.0, 10.0}) {
        const IP::Sparse_matrix A = matrix(shift);
        BOOST_REQUIRE(solver.factorize(A));
        const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 2);
        Eigen::MatrixXd X;
        BOOST_REQUIRE(solver.solve(B, X));
        BOOST_TEST((A * X - B).norm() < 1e-12 * B.norm());
      }
      // indefinite: refused
      BOOST_TEST(!solver.factorize(matrix(-3.0)));
    }
  }
  // the harmonic maps agree across solvers
  const Tr tr(load(repo_path("cgal_nefertiti")));
  IP::UV_map ref;
  IP::harmonic_map(tr, ref, IP::Optimizer_options().set_linear_solver(kinds[0]));
  for (IP::Linear_solver kind : kinds) {
    IP::UV_map uv;
    BOOST_REQUIRE(IP::harmonic_map(tr, uv, IP::Optimizer_options().set_linear_solver(kind)).ok());
    double d = 0;
    for (std::size_t v = 0; v < uv.size(); ++v)
      d = std::max(d, (uv[v] - ref[v]).norm());
    BOOST_TEST(d < 1e-12);
  }
}

// Face_matrix_assembler: the linear-time pattern and scatter give the same
// matrix as a dense sum of the local matrices, with and without fixed rows,
// and the rows of every column are sorted.
template <int D>
void check_assembler_against_dense(const Tr& tr, unsigned seed) {
  const std::vector<IP::internal::Face_data> faces = IP::internal::face_data(tr);
  const int nd = D * static_cast<int>(tr.number_of_vertices());
  std::mt19937 rng(seed);
  std::vector<int> free_index(nd, -1);
  int n_free = 0;
  for (int i = 0; i < nd; ++i)
    if (rng() % 7 != 0) free_index[i] = n_free++; // about one in seven fixed
  IP::internal::Face_matrix_assembler<D> A;
  A.initialize(faces, free_index, n_free);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n_free, n_free);
  std::uniform_real_distribution<double> value(-1, 1);
  typedef typename IP::internal::Face_matrix_assembler<D>::Local_matrix Local;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    Local K;
    for (int b = 0; b < K.cols(); ++b)
      for (int a = 0; a < K.rows(); ++a)
        K(a, b) = value(rng);
    A.add(fi, K);
    for (int b = 0; b < K.cols(); ++b)
      for (int a = 0; a < K.rows(); ++a) {
        const int r = A.dof(faces[fi], a), c = A.dof(faces[fi], b);
        if (r >= 0 && c >= 0) dense(r, c) += K(a, b);
      }
  }
  const IP::Sparse_matrix& S = A.matrix();
  BOOST_TEST(S.rows() == n_free);
  BOOST_TEST((Eigen::MatrixXd(S) - dense).cwiseAbs().maxCoeff() <= 1e-12);
  for (int c = 0; c < S.outerSize(); ++c)
    for (int p = S.outerIndexPtr()[c] + 1; p < S.outerIndexPtr()[c + 1]; ++p)
      BOOST_TEST_REQUIRE(S.innerIndexPtr()[p - 1] < S.innerIndexPtr()[p]);
  for (int i = 0; i < n_free; ++i)
    BOOST_TEST_REQUIRE(A.diagonal(i) == dense(i, i));
}
BOOST_AUTO_TEST_CASE(face_matrix_assembler_matches_dense_sum) {
  for (const char* name : {"cgal_nefertiti", "instyx_hemisphere_small"}) {
    const Tr tr(load(repo_path(name)));
    check_assembler_against_dense<1>(tr, 1);
    check_assembler_against_dense<2>(tr, 2);
  }
}

// The two computed orderings (AMD and nested dissection) both give a
// factorization that solves the system.
BOOST_AUTO_TEST_CASE(sparse_spd_solver_orderings) {
  const Tr tr(load(repo_path("cgal_nefertiti")));
  const std::vector<IP::internal::Face_data> faces = IP::internal::face_data(tr);
  const int n = static_cast<int>(tr.number_of_vertices());
  std::vector<int> free_index(n);
  for (int i = 0; i < n; ++i)
    free_index[i] = i;
  IP::internal::Face_matrix_assembler<1> A;
  A.initialize(faces, free_index, n);
  for (std::size_t fi = 0; fi < faces.size(); ++fi)
    A.add(fi, IP::internal::cotan_stiffness(faces[fi].rest));
  A.add_to_diagonal(1e-3); // SPD
  for (bool nd : {false, true}) {
    IP::Sparse_spd_solver solver(IP::Linear_solver::Automatic, true);
    BOOST_REQUIRE(solver.analyze_pattern(A.matrix(), nd));
    BOOST_REQUIRE(solver.factorize(A.matrix()));
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 1);
    Eigen::MatrixXd X;
    BOOST_REQUIRE(solver.solve(B, X));
    BOOST_TEST((A.matrix() * X - B).norm() < 1e-9 * B.norm(), "nested dissection " << nd);
  }
}

// Linear_solver::Automatic: CHOLMOD supernodal with an optimized BLAS from
// 100k rows on, simplicial below (and simplicial throughout without one);
// either way the solve is right.
BOOST_AUTO_TEST_CASE(automatic_solver_choice_by_size_and_blas) {
  if (!IP::is_linear_solver_available(IP::Linear_solver::Cholmod_simplicial)) return;
  const bool fast_blas = IP::internal::optimized_blas_is_loaded();
  BOOST_TEST_MESSAGE("optimized BLAS loaded: " << fast_blas);
  BOOST_TEST(IP::resolve_linear_solver(IP::Linear_solver::Automatic) ==
             (fast_blas ? IP::Linear_solver::Cholmod_supernodal
                        : IP::Linear_solver::Cholmod_simplicial));
  for (int n : {1000, 120000}) {
    BOOST_TEST_CONTEXT(n << " rows") {
      std::vector<Eigen::Triplet<double>> t;
      for (int i = 0; i < n; ++i) {
        t.emplace_back(i, i, 2.5);
        if (i > 0) t.emplace_back(i, i - 1, -1);
        if (i + 1 < n) t.emplace_back(i, i + 1, -1);
      }
      IP::Sparse_matrix A(n, n);
      A.setFromTriplets(t.begin(), t.end());
      IP::Sparse_spd_solver solver(IP::Linear_solver::Automatic, true);
      BOOST_REQUIRE(solver.analyze_pattern(A, false));
      BOOST_TEST(solver.kind() == (fast_blas && n >= 100000
                                       ? IP::Linear_solver::Cholmod_supernodal
                                       : IP::Linear_solver::Cholmod_simplicial));
      BOOST_REQUIRE(solver.factorize(A));
      const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(n, 1);
      Eigen::MatrixXd X;
      BOOST_REQUIRE(solver.solve(B, X));
      BOOST_TEST((A * X - B).norm() < 1e-10 * B.norm());
    }
  }
}

// pause_relative_decrease: the optimizer returns after the first iteration
// whose decrease is at most that fraction of the energy (neither converged
// nor capped), and continuing from there reaches the converged energy.
template <class Energy>
void check_pause(double pause) {
  const Tr tr(load(repo_path("optcuts_cat")));
  IP::UV_map uv;
  const IP::Optimizer_result r = IP::optimize_positions(
      Energy(), tr, uv, IP::Optimizer_options().set_pause_relative_decrease(pause));
  BOOST_TEST_REQUIRE(r.ok(), r.message);
  BOOST_TEST(!r.converged);
  BOOST_TEST(!r.hit_iteration_cap);
  const std::vector<double>& h = r.energy_history;
  BOOST_TEST_REQUIRE(h.size() >= 2u);
  for (std::size_t k = 1; k + 1 < h.size(); ++k)
    BOOST_TEST(h[k - 1] - h[k] > pause * std::abs(h[k]), Energy::name() << " iteration " << k);
  BOOST_TEST(h[h.size() - 2] - h.back() <= pause * std::abs(h.back()));
  IP::UV_map full;
  const IP::Optimizer_result f = IP::optimize_positions(Energy(), tr, full);
  const IP::Optimizer_result c = IP::optimize_positions(Energy(), tr, uv);
  BOOST_TEST_REQUIRE(f.ok());
  BOOST_TEST_REQUIRE(c.ok());
  BOOST_TEST(c.converged);
  BOOST_TEST(std::abs(c.energy - f.energy) <= 1e-5 * f.energy, c.energy << " vs " << f.energy);
}
BOOST_AUTO_TEST_CASE(pause_relative_decrease) {
  check_pause<IP::Symmetric_Dirichlet_energy>(0.1);
  check_pause<IP::ARAP_energy>(1e-3);
}

// ---------------------------------------------------------------------------
// bad or degenerate input: error codes naming the element, never NaN

BOOST_AUTO_TEST_CASE(bad_input_reports_errors) {
  const Tr tr(load(repo_path("instyx_hemisphere_small")));
  IP::UV_map uv;
  BOOST_REQUIRE(IP::minimize_symmetric_dirichlet(tr, uv).ok());
  const IP::UV_map good = uv;

  // wrong size / non-finite start
  uv.resize(5);
  IP::Optimizer_result r = IP::minimize_symmetric_dirichlet(tr, uv);
  BOOST_TEST(r.status == IP::Optimizer_status::BAD_INITIAL_UV);
  uv = good;
  uv[7].x() = std::numeric_limits<double>::quiet_NaN();
  r = IP::arap_local_global(tr, uv);
  BOOST_TEST(r.status == IP::Optimizer_status::BAD_INITIAL_UV);
  BOOST_TEST(r.message.find("vertex 7") != std::string::npos);

  // a mirrored (inverted) start for the barrier energy
  uv = good;
  for (Vector2d& p : uv)
    p.x() = -p.x();
  r = IP::minimize_symmetric_dirichlet(tr, uv);
  BOOST_TEST(r.status == IP::Optimizer_status::INITIAL_UV_INVERTED);
  BOOST_TEST(r.message.find("face 0") != std::string::npos);
  // ARAP accepts it (finite everywhere) and does not produce NaN
  r = IP::arap_local_global(tr, uv);
  BOOST_TEST(r.ok());
  BOOST_TEST(std::isfinite(r.energy));

  // one flipped triangle
  uv = good;
  {
    const auto h = tr.mesh().halfedge(*tr.mesh().faces().begin());
    std::swap(uv[tr.mesh().source(h).idx()], uv[tr.mesh().target(h).idx()]);
  }
  r = IP::minimize_symmetric_dirichlet(tr, uv);
  BOOST_TEST(r.status == IP::Optimizer_status::INITIAL_UV_INVERTED);

  // bad conformal pins
  r = IP::conformal_map(tr, uv, IP::Optimizer_options().set_conformal_pins(3, 3));
  BOOST_TEST(r.status == IP::Optimizer_status::INVALID_OPTION);
  r = IP::conformal_map(tr, uv, IP::Optimizer_options().set_conformal_pins(0, 100000));
  BOOST_TEST(r.status == IP::Optimizer_status::INVALID_OPTION);
  // explicit pins work
  r = IP::conformal_map(tr, uv, IP::Optimizer_options().set_conformal_pins(0, 1));
  BOOST_TEST(r.ok());

  // no boundary / two boundaries / not a valid triangulation
  const std::string bad = std::string(IP_TEST_DATA) + "/bad/";
  for (const auto& c :
       {std::make_pair("no_boundary.off", IP::Optimizer_status::NO_BOUNDARY),
        std::make_pair("multiple_boundaries.off", IP::Optimizer_status::MULTIPLE_BOUNDARIES)}) {
    BOOST_TEST_CONTEXT(c.first) {
      const Tr t(load(bad + c.first));
      IP::UV_map u;
      BOOST_TEST(IP::harmonic_map(t, u).status == c.second);
      BOOST_TEST(IP::conformal_map(t, u).status == c.second);
      BOOST_TEST(IP::tutte_embedding(t, u).status == c.second);
      u.clear();
      BOOST_TEST(IP::minimize_symmetric_dirichlet(t, u).status == c.second);
      u.clear();
      BOOST_TEST(IP::arap_local_global(t, u).status == c.second);
    }
  }
  {
    Mesh m = load(repo_path("instyx_hemisphere_small"));
    m.add_vertex(K::Point_3(9, 9, 9)); // used by no face
    const Tr t(m);
    IP::UV_map u;
    r = IP::harmonic_map(t, u);
    BOOST_TEST(r.status == IP::Optimizer_status::INVALID_TRIANGULATION);
    BOOST_TEST(r.message.find("vertex 58") != std::string::npos);
  }
  // each optimizer from its own start (what a refusal test needs)
  auto run_every_optimizer = [](const Tr& t) {
    std::vector<IP::Optimizer_result> results;
    IP::UV_map u;
    results.push_back(IP::harmonic_map(t, u));
    results.push_back(IP::conformal_map(t, u));
    results.push_back(IP::tutte_embedding(t, u));
    u.clear();
    results.push_back(IP::minimize_symmetric_dirichlet(t, u));
    u.clear();
    results.push_back(IP::arap_local_global(t, u));
    return results;
  };
  // one boundary loop but genus 1 (a torus with a hole): every map to the
  // plane folds, so each optimizer refuses it instead of returning one
  {
    const Tr t(load(bad + "nonzero_genus.off"));
    BOOST_TEST_REQUIRE(t.is_valid());
    for (const IP::Optimizer_result& x : run_every_optimizer(t)) {
      BOOST_TEST(x.status == IP::Optimizer_status::INVALID_TRIANGULATION);
      BOOST_TEST(x.message.find("not a topological disk") != std::string::npos, x.message);
      BOOST_TEST(x.message.find("genus 1") != std::string::npos, x.message);
    }
  }
  // a disk and a closed torus: one boundary loop and V - E + F = 1 like a
  // disk, but the torus has no boundary to pin (the direct solvers returned
  // "ok" with an arbitrary torus map before the component count was checked)
  {
    const Tr t(load(bad + "disk_and_torus.off"));
    BOOST_TEST_REQUIRE(t.is_valid());
    BOOST_TEST(t.number_of_connected_components() == 2u);
    for (const IP::Optimizer_result& x : run_every_optimizer(t)) {
      BOOST_TEST(x.status == IP::Optimizer_status::INVALID_TRIANGULATION);
      BOOST_TEST(x.message.find("2 connected components (vertex 9 ") != std::string::npos,
                 x.message);
    }
  }
  // a non-finite coordinate: the triangulation itself is invalid, naming the edge
  {
    const Tr t(load(bad + "non_finite_coordinate.ply"));
    BOOST_TEST(!t.is_valid());
    BOOST_TEST(t.error().find("non-finite length") != std::string::npos, t.error());
    IP::UV_map u;
    r = IP::conformal_map(t, u);
    BOOST_TEST(r.status == IP::Optimizer_status::INVALID_TRIANGULATION);
    BOOST_TEST(r.message == t.error());
  }
}

// Options out of range are refused by every optimizer, naming the field and
// its value, before anything runs; the boundary values of each range work.
BOOST_AUTO_TEST_CASE(out_of_range_options_are_refused) {
  const Tr tr(load(repo_path("instyx_hemisphere_small")));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  BOOST_TEST(IP::optimizer_options_error(IP::Optimizer_options()).empty());
  typedef std::function<void(IP::Optimizer_options&)> Change;
  const std::vector<std::pair<std::string, Change>> bad = {
      {"max_iterations", [](IP::Optimizer_options& o) { o.max_iterations = -1; }},
      {"relative_energy_tolerance",
       [&](IP::Optimizer_options& o) { o.relative_energy_tolerance = nan; }},
      {"relative_energy_tolerance",
       [](IP::Optimizer_options& o) { o.relative_energy_tolerance = -1e-9; }},
      {"pause_relative_decrease",
       [&](IP::Optimizer_options& o) { o.pause_relative_decrease = nan; }},
      {"gradient_tolerance", [&](IP::Optimizer_options& o) { o.gradient_tolerance = inf; }},
      {"circle_center", [&](IP::Optimizer_options& o) { o.circle_center.y() = nan; }},
      {"circle_radius", [](IP::Optimizer_options& o) { o.circle_radius = 0; }},
      {"circle_radius", [](IP::Optimizer_options& o) { o.circle_radius = -0.5; }},
      {"tutte_min_boundary_spacing",
       [&](IP::Optimizer_options& o) { o.tutte_min_boundary_spacing = nan; }},
      {"max_step_fraction", [](IP::Optimizer_options& o) { o.max_step_fraction = 0; }},
      {"max_step_fraction", [](IP::Optimizer_options& o) { o.max_step_fraction = 1.5; }},
      {"armijo_constant", [](IP::Optimizer_options& o) { o.armijo_constant = 1; }},
      {"armijo_constant", [&](IP::Optimizer_options& o) { o.armijo_constant = nan; }},
      {"newton_regularization", [](IP::Optimizer_options& o) { o.newton_regularization = -1; }},
      {"arap_anderson_depth", [](IP::Optimizer_options& o) { o.arap_anderson_depth = -1; }},
      {"threads", [](IP::Optimizer_options& o) { o.threads = -1; }},
      {"blas_threads", [](IP::Optimizer_options& o) { o.blas_threads = -2; }}};
  for (const auto& [field, change] : bad) {
    IP::Optimizer_options o;
    change(o);
    BOOST_TEST_CONTEXT(field) {
      const std::string message = IP::optimizer_options_error(o);
      BOOST_TEST(message.find("Optimizer_options::" + field + " must be") != std::string::npos,
                 message);
      BOOST_TEST(message.find("(got ") != std::string::npos, message);
      std::vector<IP::Optimizer_result> results;
      IP::UV_map uv;
      results.push_back(IP::harmonic_map(tr, uv, o));
      results.push_back(IP::conformal_map(tr, uv, o));
      results.push_back(IP::tutte_embedding(tr, uv, o));
      uv.clear();
      results.push_back(IP::minimize_symmetric_dirichlet(tr, uv, o));
      uv.clear();
      results.push_back(IP::arap_local_global(tr, uv, o));
      for (const IP::Optimizer_result& r : results) {
        BOOST_TEST(r.status == IP::Optimizer_status::INVALID_OPTION);
        BOOST_TEST(r.message == message);
        BOOST_TEST(r.iterations == 0);
      }
    }
  }
  // the ends of the ranges are valid
  IP::Optimizer_options edge;
  edge.max_iterations = 0;
  edge.relative_energy_tolerance = 0;
  edge.max_step_fraction = 1;
  edge.armijo_constant = 0;
  edge.newton_regularization = 0;
  edge.arap_anderson_depth = 0;
  edge.tutte_min_boundary_spacing = 0;
  edge.threads = 0;
  edge.blas_threads = 0;
  BOOST_TEST(IP::optimizer_options_error(edge).empty());
  IP::UV_map uv;
  BOOST_TEST(IP::minimize_symmetric_dirichlet(tr, uv, edge.set_max_iterations(5)).ok());
  uv.clear();
  BOOST_TEST(IP::arap_local_global(tr, uv, edge).ok());
}

// The thread control (internal/parallel.h): inside a scope the parallel
// loops see the limit and OpenBLAS (when it is the loaded BLAS) the asked
// count; both are back afterwards; an optimizer call restores OpenBLAS's
// count too. The deterministic reductions give the same bits with 1 and 2
// threads (the end-to-end check is test_alternation's determinism test).
BOOST_AUTO_TEST_CASE(thread_scope_sets_and_restores_the_counts) {
  namespace I = IP::internal;
  const int loops_before = I::max_threads(), blas_before = I::blas_threads();
  BOOST_TEST_MESSAGE("parallel loops " << (I::have_parallel_loops() ? "TBB" : "none") << ", "
                                       << loops_before << " threads; OpenBLAS threads "
                                       << blas_before << " (0: not OpenBLAS)");
  BOOST_TEST(loops_before >= 1);
  {
    const I::Thread_scope scope(1, 0);
    BOOST_TEST(I::max_threads() == 1);
    if (blas_before > 0) BOOST_TEST(I::blas_threads() == 1); // (0: as many as threads)
    {
      const I::Thread_scope inner(2, 2); // TBB: the smallest limit holds
      BOOST_TEST(I::max_threads() == 1);
      if (blas_before > 0) BOOST_TEST(I::blas_threads() == 2);
    }
    if (blas_before > 0) BOOST_TEST(I::blas_threads() == 1);
  }
  BOOST_TEST(I::max_threads() == loops_before);
  BOOST_TEST(I::blas_threads() == blas_before);
  const Tr tr(load(repo_path("instyx_hemisphere_small")));
  IP::UV_map uv;
  BOOST_TEST(IP::minimize_symmetric_dirichlet(tr, uv, IP::Optimizer_options().set_threads(1)).ok());
  BOOST_TEST(I::blas_threads() == blas_before);
  // a reduction over many blocks: the same bits for 1 and 2 threads, and
  // those of the fixed block order written out sequentially
  const std::size_t n = 10 * I::reduction_block + 17;
  auto term = [](std::size_t i) { return 1.0 / (1.0 + static_cast<double>(i) * 0.37); };
  auto plus = [](double a, double b) { return a + b; };
  double expected = 0;
  for (std::size_t b = 0; b * I::reduction_block < n; ++b) {
    double block = 0;
    for (std::size_t i = b * I::reduction_block; i < std::min(n, (b + 1) * I::reduction_block); ++i)
      block += term(i);
    expected += block;
  }
  for (int threads : {1, 2}) {
    const I::Thread_scope scope(threads, 1);
    const double s = I::deterministic_reduce(n, 0.0, term, plus);
    BOOST_TEST(std::memcmp(&s, &expected, sizeof s) == 0, threads << " threads: " << s);
  }
}

BOOST_AUTO_TEST_CASE(zero_area_triangles_are_handled) {
  // trimesh_capsule: 200 exactly zero-area triangles at the poles, chains of
  // coincident boundary vertices (zero-length boundary edges)
  const Mesh m = load(repo_path("trimesh_capsule"));
  BOOST_REQUIRE(has_zero_area_face(m));
  const Tr tr(m);
  IP::UV_map uv;
  IP::Optimizer_result r = IP::harmonic_map(tr, uv);
  BOOST_TEST(r.ok());
  BOOST_TEST(std::isfinite(r.energy));
  BOOST_TEST(all_finite(uv));
  r = IP::conformal_map(tr, uv);
  BOOST_TEST(r.ok());
  BOOST_TEST(std::isfinite(r.reported_energy));
  BOOST_TEST(all_finite(uv));
  r = IP::tutte_embedding(tr, uv);
  BOOST_TEST(r.ok()); // distinct boundary points despite zero-length boundary edges
  BOOST_TEST(IP::count_inverted_triangles(tr, uv).not_positive() == 0u);
  // without the minimum spacing, coincident boundary points: reported, not hidden
  r = IP::tutte_embedding(tr, uv, IP::Optimizer_options().set_tutte_min_boundary_spacing(0));
  BOOST_TEST(r.status == IP::Optimizer_status::NOT_INJECTIVE);
  BOOST_TEST(r.message.find("face") != std::string::npos);
  uv.clear();
  r = IP::arap_local_global(tr, uv);
  BOOST_TEST(r.ok());
  BOOST_TEST(std::isfinite(r.energy));
  BOOST_TEST(all_finite(uv));
}

// ---------------------------------------------------------------------------
// disabled by default: timing target and corpus sweep

BOOST_AUTO_TEST_CASE(libigl_face_symmetric_dirichlet_timing, *boost::unit_test::disabled()) {
  const std::string path = std::string(IP_SHARED_MESHES) + "/libigl_face.off";
  if (!fs::exists(path)) {
    BOOST_TEST_MESSAGE("skipped: " << path << " not found");
    return;
  }
  const Tr tr(load(path));
  IP::UV_map uv;
  const IP::Optimizer_result r =
      IP::minimize_symmetric_dirichlet(tr, uv, IP::Optimizer_options().set_verbose(true));
  BOOST_TEST(r.ok());
  BOOST_TEST(r.converged);
  BOOST_TEST(r.inverted_triangles == 0u);
  BOOST_TEST_MESSAGE("libigl_face (" << tr.number_of_faces() << " faces): SD " << r.energy << ", "
                                     << r.iterations << " iterations, " << r.seconds << " s");
}

BOOST_AUTO_TEST_CASE(corpus_symmetric_dirichlet, *boost::unit_test::disabled()) {
  const std::vector<fs::path> files = ip_test::corpus_files("corpus_symmetric_dirichlet");
  if (files.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  int failures = 0, not_converged = 0;
  for (const fs::path& p : files) {
    BOOST_TEST_CONTEXT(p.filename().string()) {
      const Tr tr(load(p.string()));
      IP::UV_map uv;
      const IP::Optimizer_result r = IP::minimize_symmetric_dirichlet(tr, uv);
      const std::size_t inverted = r.ok() ? IP::count_inverted_triangles(tr, uv).not_positive() : 0;
      const bool ok =
          r.ok() && inverted == 0 && std::isfinite(r.energy) && is_monotone(r.energy_history);
      BOOST_TEST(ok);
      if (!ok) ++failures;
      if (!r.converged) ++not_converged;
      BOOST_TEST_MESSAGE(p.filename().string()
                         << ": " << tr.number_of_faces() << " faces, "
                         << (r.ok() ? "ok" : r.message) << ", SD/area "
                         << r.energy / tr.total_area() << ", " << r.iterations << " iterations"
                         << (r.converged ? "" : " (not converged)") << ", " << inverted
                         << " inverted, " << r.seconds << " s");
    }
  }
  BOOST_TEST_MESSAGE("corpus: " << files.size() << " meshes, " << failures << " failures, "
                                << not_converged << " not converged, " << seconds_since(t0)
                                << " s");
}

BOOST_AUTO_TEST_CASE(corpus_all_optimizers, *boost::unit_test::disabled()) {
  const std::vector<fs::path> files = ip_test::corpus_files("corpus_all_optimizers");
  if (files.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  double t_h = 0, t_c = 0, t_a = 0;
  int arap_cap = 0;
  for (const fs::path& p : files) {
    BOOST_TEST_CONTEXT(p.filename().string()) {
      const Tr tr(load(p.string()));
      IP::UV_map uv;
      const IP::Optimizer_result h = IP::harmonic_map(tr, uv);
      BOOST_TEST(h.ok());
      BOOST_TEST(std::isfinite(h.energy));
      BOOST_TEST(all_finite(uv));
      const IP::Optimizer_result c = IP::conformal_map(tr, uv);
      BOOST_TEST(c.ok());
      BOOST_TEST(std::isfinite(c.reported_energy));
      BOOST_TEST(all_finite(uv));
      uv.clear();
      const IP::Optimizer_result a = IP::arap_local_global(tr, uv);
      BOOST_TEST(a.ok());
      BOOST_TEST(std::isfinite(a.energy));
      BOOST_TEST(all_finite(uv));
      BOOST_TEST(is_monotone(a.energy_history));
      arap_cap += a.hit_iteration_cap ? 1 : 0;
      t_h += h.seconds;
      t_c += c.seconds;
      t_a += a.seconds;
      BOOST_TEST_MESSAGE(p.filename().string()
                         << ": harmonic " << h.energy << " (" << h.inverted_triangles
                         << " inv), conformal " << c.reported_energy << " (" << c.inverted_triangles
                         << " inv), ARAP " << a.energy << " (" << a.iterations << " it"
                         << (a.hit_iteration_cap ? ", cap" : "") << ", " << a.inverted_triangles
                         << " inv, " << a.seconds << " s)");
    }
  }
  BOOST_TEST_MESSAGE("corpus: " << files.size() << " meshes, harmonic " << t_h << " s, conformal "
                                << t_c << " s, ARAP " << t_a << " s (" << arap_cap
                                << " at the cap), total " << seconds_since(t0) << " s");
}

// ---------------------------------------------------------------------------
// (formerly test_injective.cpp, merged into this executable to save a CGAL compilation)
// Injective ARAP (Optimizer_options::injective): the start map is
// inversion-free by the exact predicate, no position step and no flip pass
// ever leaves a non-positively oriented UV triangle, the energy never rises
// above the start, flips never raise it above the positions-only result,
// an inverted warm start is refused naming the face; the bounded line search
// and the barrier energy on their own.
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
