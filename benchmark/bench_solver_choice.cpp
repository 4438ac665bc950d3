// Benchmark (not a test): parameterize() (flips, the defaults) on the given
// meshes with each linear solver choice, in process: CPU seconds of the
// whole call (robust against the load of a shared machine), position
// iterations, final energy and inverted triangles, and whether a second run
// gave bit-identical UVs. What Linear_solver::Automatic chooses is measured
// against the explicit choices (benchmark/README.md, "Linear solvers").
//   bench_solver_choice --energy symmetric-dirichlet [--solvers automatic,cholmod_simplicial]
//                       [--verbose] [--no-reuse] MESH...
// (Optimizer_options::newton_reuse_factorization is on here unless
// --no-reuse is given; the library's default is off)
#include "bench_common.h"
#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

IP::Linear_solver solver_by_name(const std::string& s) {
  for (IP::Linear_solver k :
       {IP::Linear_solver::Automatic, IP::Linear_solver::Eigen_simplicial_LDLT,
        IP::Linear_solver::Cholmod_simplicial, IP::Linear_solver::Cholmod_supernodal})
    if (s == IP::linear_solver_name(k)) return k;
  std::fprintf(stderr, "unknown solver %s\n", s.c_str());
  std::exit(2);
}

template <class Energy>
void run(const Mesh& mesh, const std::string& name, const Energy& energy, IP::Linear_solver kind,
         bool verbose, bool reuse) {
  IP::Parameterization_options o;
  o.optimizer.newton_reuse_factorization = reuse;
  o.optimizer.linear_solver = kind;
  o.optimizer.verbose = verbose;
  o.optimizer.log = &std::cerr;
  o.common_subdivision = false;
  std::vector<Eigen::Vector2d> first;
  for (int rep = 0; rep < 2; ++rep) {
    Mesh m = mesh;
    auto uv = m.add_property_map<Mesh::Vertex_index, CGAL::Epick::Point_2>("v:uv").first;
    const double c0 = bench::cpu_now();
    const auto t0 = bench::Clock::now();
    const auto res = IP::parameterize(m, energy, uv, o);
    const double cpu = bench::cpu_now() - c0, wall = bench::seconds_since(t0);
    if (rep == 0) {
      first = res.uv;
      continue;
    }
    const bool identical =
        first.size() == res.uv.size() &&
        std::memcmp(first.data(), res.uv.data(), sizeof(Eigen::Vector2d) * first.size()) == 0;
    std::printf("| %s | %zu | %s | %s%s | %.3f | %.3f | %zu | %.10g | %zu | %s |\n", name.c_str(),
                std::size_t(mesh.number_of_faces()), Energy::name(), IP::linear_solver_name(kind),
                reuse ? "" : " (no reuse)", cpu, wall, res.position_iterations, res.energy,
                res.inverted_triangles,
                res.ok() ? (identical ? "yes" : "NO") : res.message.c_str());
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv) {
  std::string energy = "symmetric-dirichlet", solvers = "automatic,cholmod_simplicial";
  bool verbose = false, reuse = true;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--energy" && i + 1 < argc)
      energy = argv[++i];
    else if (a == "--solvers" && i + 1 < argc)
      solvers = argv[++i];
    else if (a == "--verbose")
      verbose = true;
    else if (a == "--no-reuse")
      reuse = false;
    else
      meshes.push_back(a);
  }
  std::vector<IP::Linear_solver> kinds;
  std::stringstream ss(solvers);
  for (std::string s; std::getline(ss, s, ',');)
    kinds.push_back(solver_by_name(s));
  std::printf(
      "| mesh | faces | energy | solver | CPU s | wall s | position its | energy | inverted "
      "| bit-identical |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : meshes) {
    Mesh mesh;
    const IP::Validation_result vr = IP::read_disk_mesh(path, mesh);
    if (!vr.ok()) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), vr.message.c_str());
      continue;
    }
    std::string name = path.substr(path.find_last_of('/') + 1);
    for (IP::Linear_solver k : kinds) {
      if (energy == "harmonic")
        run(mesh, name, IP::Harmonic_energy(), k, verbose, reuse);
      else if (energy == "conformal")
        run(mesh, name, IP::Conformal_energy(), k, verbose, reuse);
      else if (energy == "arap")
        run(mesh, name, IP::ARAP_energy(), k, verbose, reuse);
      else
        run(mesh, name, IP::Symmetric_Dirichlet_energy(), k, verbose, reuse);
    }
  }
  return 0;
}
