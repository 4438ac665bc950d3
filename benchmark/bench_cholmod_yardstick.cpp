// Benchmark (not a test): the yardstick of the scale benchmark
// (bench_scale.py). One sparse Cholesky of a mesh's cotan Laplacian, its
// boundary pinned: the symbolic analysis (ordering), the numeric
// factorization and one two-column solve, timed separately, with the
// package's own solver wrapper (Sparse_spd_solver, so the settings are the
// optimizers'), for each CHOLMOD mode it has. Prints one JSON line per mode.
#include "bench_common.h"
#include "bench_laplacian.h"
#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Sparse>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_cholmod_yardstick MESH\n");
    return 2;
  }
  Mesh mesh;
  const IP::Validation_result vr = IP::read_disk_mesh(argv[1], mesh);
  if (!vr.ok()) {
    std::fprintf(stderr, "%s\n", vr.message.c_str());
    return 1;
  }
  const std::size_t n = mesh.number_of_vertices();
  std::vector<int> dof(n, -1);
  int free = 0;
  for (auto v : mesh.vertices())
    if (!mesh.is_border(v)) dof[v.idx()] = free++;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(free, 2);
  bench::for_each_cotan_stiffness(mesh, [&](const std::size_t* c, const Eigen::Matrix3d& K) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int a = dof[c[i]], b = dof[c[j]];
        if (a >= 0 && b >= 0) t.emplace_back(a, b, K(i, j));
        if (a >= 0 && b < 0) B(a, 0) -= K(i, j); // boundary at (1, 0): any right-hand side
      }
  });
  B.col(1) = B.col(0);
  IP::Sparse_matrix A(free, free);
  A.setFromTriplets(t.begin(), t.end());
  for (IP::Linear_solver kind :
       {IP::Linear_solver::Cholmod_simplicial, IP::Linear_solver::Cholmod_supernodal,
        IP::Linear_solver::Eigen_simplicial_LDLT}) {
    IP::Sparse_spd_solver solver(kind);
    if (solver.kind() != kind) continue; // not available in this build
    auto t0 = bench::Clock::now();
    const bool analyzed = solver.analyze_pattern(A);
    const double s_analyze = bench::seconds_since(t0);
    t0 = bench::Clock::now();
    const bool factorized = analyzed && solver.factorize(A);
    const double s_factor = bench::seconds_since(t0);
    Eigen::MatrixXd X;
    t0 = bench::Clock::now();
    const bool solved = factorized && solver.solve(B, X);
    const double s_solve = bench::seconds_since(t0);
    const char* name = kind == IP::Linear_solver::Cholmod_simplicial   ? "cholmod_simplicial"
                       : kind == IP::Linear_solver::Cholmod_supernodal ? "cholmod_supernodal"
                                                                       : "eigen_simplicial_ldlt";
    std::printf("{\"solver\": \"%s\", \"faces\": %zu, \"unknowns\": %d, \"ok\": %s, "
                "\"seconds_analyze\": %.4f, \"seconds_factorize\": %.4f, \"seconds_solve\": %.4f, "
                "\"seconds_total\": %.4f}\n",
                name, std::size_t(mesh.number_of_faces()), free, solved ? "true" : "false",
                s_analyze, s_factor, s_solve, s_analyze + s_factor + s_solve);
    std::fflush(stdout);
  }
  return 0;
}
