// Benchmark (not a test): CHOLMOD's simplicial and supernodal factorizations
// under each fill-reducing ordering, on the two kinds of systems the
// optimizers solve: the scalar cotan Laplacian of a mesh with its boundary
// pinned (harmonic: one analysis, one factorization, one two-column solve)
// and a 2n system of the pattern of Newton's Hessian (both UV coordinates
// per vertex: the Laplacian times the 2x2 identity plus a small coupling),
// factorized `--repeat` times with one analysis (Newton refactorizes every
// iteration). Modes: simplicial, supernodal, and CHOLMOD's automatic choice
// between them (its `supernodal_switch`). Prints one JSON line per (system, mode, ordering) with
// wall and process CPU seconds of each step, the factor's nonzeros, and whether two runs of the
// same solve gave bit-identical solutions (determinism; run it with OPENBLAS_NUM_THREADS=1 and =2
// to see a threaded BLAS's effect). What Linear_solver::Automatic chooses is in linear_solver.h;
// the figures behind it are in benchmark/README.md ("Linear solvers").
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
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

#ifdef CGAL_IP_HAVE_CHOLMOD
namespace {

struct Ordering {
  const char* name;
  int nmethods,
      ordering; // nmethods 0: CHOLMOD's default search (AMD, then METIS if AMD fills much)
};

struct Step_time {
  double wall = 0, cpu = 0;
};

template <class F>
Step_time timed(F f) {
  const double c0 = bench::cpu_now();
  const auto t0 = bench::Clock::now();
  f();
  Step_time s;
  s.wall = bench::seconds_since(t0);
  s.cpu = bench::cpu_now() - c0;
  return s;
}

// One analysis, `repeat` factorizations, one solve; the solution in X.
bool run_mode(const IP::Sparse_matrix& A, const Eigen::MatrixXd& B, int supernodal,
              const Ordering& o, int repeat, Step_time& analyze, Step_time& factor,
              Step_time& solve, double& lnz, double& flops, Eigen::MatrixXd& X) {
  IP::Cholmod_solver_traits traits;
  auto& s = traits.solver();
  cholmod_common& c = s.cholmod();
  c.nmethods = o.nmethods;
  if (o.nmethods > 0) c.method[0].ordering = o.ordering;
  c.supernodal = supernodal;
  c.print = 0;
  analyze = timed([&] { s.analyzePattern(A); });
  if (s.info() != Eigen::Success) return false;
  factor = timed([&] {
    for (int i = 0; i < repeat; ++i)
      s.factorize(A);
  });
  factor.wall /= repeat;
  factor.cpu /= repeat;
  if (s.info() != Eigen::Success) return false;
  lnz = c.lnz;
  flops = c.fl;
  solve = timed([&] { X = s.solve(B); });
  return s.info() == Eigen::Success && X.allFinite();
}

} // namespace
#endif

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_cholmod_modes MESH [--repeat N] [--system laplacian|newton|both]"
                 " [--orderings amd,metis,nesdis,default_search]\n");
    return 2;
  }
#ifndef CGAL_IP_HAVE_CHOLMOD
  (void)argv;
  std::fprintf(stderr, "built without CHOLMOD\n");
  return 1;
#else
  int repeat = 3;
  std::string which = "both", only = "amd,metis,nesdis,default_search";
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--system")) which = argv[i + 1];
    if (!std::strcmp(argv[i], "--orderings")) only = argv[i + 1];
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
  std::vector<Eigen::Triplet<double>> t1, t2;
  Eigen::MatrixXd B1 = Eigen::MatrixXd::Zero(free, 2);
  bench::for_each_cotan_stiffness(mesh, [&](const std::size_t* c, const Eigen::Matrix3d& K) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int a = dof[c[i]], b = dof[c[j]];
        if (a >= 0 && b >= 0) t1.emplace_back(a, b, K(i, j));
        if (a >= 0 && b < 0) B1(a, 0) -= K(i, j);
        // the 2n system over all vertices: K for each coordinate, a small
        // symmetric coupling of x and y (the pattern of a 2D Hessian)
        const int A = static_cast<int>(c[i]), Bv = static_cast<int>(c[j]);
        for (int p = 0; p < 2; ++p)
          for (int q = 0; q < 2; ++q)
            t2.emplace_back(2 * A + p, 2 * Bv + q, (p == q ? 1.0 : 0.1) * K(i, j));
      }
  });
  B1.col(1) = B1.col(0);
  IP::Sparse_matrix L(free, free);
  L.setFromTriplets(t1.begin(), t1.end());
  IP::Sparse_matrix H(2 * n, 2 * n);
  H.setFromTriplets(t2.begin(), t2.end());
  for (int i = 0; i < H.rows(); ++i)
    H.coeffRef(i, i) +=
        1e-3 * std::abs(H.coeff(i, i)) + 1e-12; // definite (Newton's regularization)
  Eigen::MatrixXd B2 = Eigen::MatrixXd::Ones(2 * n, 1);
  const Ordering orderings[] = {{"amd", 1, CHOLMOD_AMD},
                                {"metis", 1, CHOLMOD_METIS},
                                {"nesdis", 1, CHOLMOD_NESDIS},
                                {"default_search", 0, 0}};
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  for (int sys = 0; sys < 2; ++sys) {
    if (sys == 0 && which == "newton") continue;
    if (sys == 1 && which == "laplacian") continue;
    const IP::Sparse_matrix& A = sys == 0 ? L : H;
    const Eigen::MatrixXd& B = sys == 0 ? B1 : B2;
    const int rep = sys == 0 ? 1 : repeat;
    for (int supernodal : {CHOLMOD_SIMPLICIAL, CHOLMOD_AUTO, CHOLMOD_SUPERNODAL})
      for (const Ordering& o : orderings) {
        if (("," + only + ",").find("," + std::string(o.name) + ",") == std::string::npos) continue;
        Step_time an, fa, so;
        double lnz = 0, flops = 0, flops2 = 0;
        Eigen::MatrixXd X, X2;
        bool ok = run_mode(A, B, supernodal, o, rep, an, fa, so, lnz, flops, X);
        Step_time an2, fa2, so2;
        double lnz2 = 0;
        ok = ok && run_mode(A, B, supernodal, o, 1, an2, fa2, so2, lnz2, flops2, X2);
        const bool identical = ok && X.size() == X2.size() &&
                               std::memcmp(X.data(), X2.data(), sizeof(double) * X.size()) == 0;
        std::printf("{\"system\": \"%s\", \"faces\": %zu, \"unknowns\": %d, \"mode\": \"%s\", "
                    "\"ordering\": \"%s\", \"blas_threads\": \"%s\", \"ok\": %s, \"lnz\": %.0f, "
                    "\"flops_per_lnz\": %.1f, "
                    "\"analyze_wall\": %.3f, \"analyze_cpu\": %.3f, \"factorize_wall\": %.3f, "
                    "\"factorize_cpu\": %.3f, \"solve_wall\": %.3f, \"solve_cpu\": %.3f, "
                    "\"repeat\": %d, \"bit_identical\": %s}\n",
                    sys == 0 ? "laplacian" : "newton_2n", std::size_t(mesh.number_of_faces()),
                    static_cast<int>(A.rows()),
                    supernodal == CHOLMOD_SIMPLICIAL ? "simplicial"
                    : supernodal == CHOLMOD_AUTO     ? "auto"
                                                     : "supernodal",
                    o.name, threads ? threads : "unset", ok ? "true" : "false", lnz,
                    lnz > 0 ? flops / lnz : 0.0, an.wall, an.cpu, fa.wall, fa.cpu, so.wall, so.cpu,
                    rep, identical ? "true" : "false");
        std::fflush(stdout);
      }
  }
  return 0;
#endif
}
