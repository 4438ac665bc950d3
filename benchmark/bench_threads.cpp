// Parallel speedup of parameterize() (with flips, common subdivision
// included) per energy and thread count (Optimizer_options::threads), and
// the scaling of the package's parallel loops (internal/parallel.h, whose
// wall time the package accumulates): per configuration the median wall
// time, process CPU time and time inside the parallel loops over --runs
// runs, then per mesh and energy the speedup of each thread count over the
// first, the parallel fraction p (loop time / total at the first thread
// count), the loops' own speedup and Amdahl's extrapolation to 16 cores,
// 1 / ((1 - p) + p / 16). Every run's UVs and energy are hashed: the column
// `same` says whether they are bit-identical to the first thread count's.
// Pin the process to the cores you mean (taskset -c 0,1) and state the
// machine's load (uptime): the numbers are wall-clock.
//
//   bench_threads [--meshes a.off,b.off] [--energies harmonic,conformal,sd,arap]
//                 [--threads 1,2] [--runs 5] [--solver automatic|supernodal|simplicial]
//                 [--blas-threads 1|0]

#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <boost/program_options.hpp>

#include "bench_common.h"

#include <cstdint>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace po = boost::program_options;
typedef CGAL::Epick::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

namespace {

struct Sample {
  double wall = 0, cpu = 0, loops = 0, energy = 0;
  std::uint64_t hash = 0;
  bool ok = false;
  std::string message;
};

std::uint64_t fnv(std::uint64_t h, double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  for (int k = 0; k < 8; ++k, b >>= 8)
    h = (h ^ (b & 0xff)) * 1099511628211ull;
  return h;
}

int g_blas_threads = 1; // --blas-threads

template <class Energy>
Sample run_once(const Mesh& mesh, int threads, IP::Linear_solver solver) {
  IP::Parameterization_options o;
  o.optimizer.threads = threads;
  o.optimizer.blas_threads = g_blas_threads;
  o.optimizer.linear_solver = solver;
  Mesh m = mesh;
  auto uv = m.add_property_map<Mesh::Vertex_index, CGAL::Epick::Point_2>("v:uv").first;
  IP::internal::Parallel_loop_statistics::instance().reset();
  const double c0 = bench::cpu_now();
  const auto t0 = bench::Clock::now();
  const IP::Parameterization_result<> r = IP::parameterize(m, Energy(), uv, o);
  Sample s;
  s.wall = bench::seconds_since(t0);
  s.cpu = bench::cpu_now() - c0;
  s.loops = IP::internal::Parallel_loop_statistics::instance().seconds();
  s.ok = r.ok();
  s.message = r.message;
  s.energy = r.energy;
  std::uint64_t h = 14695981039346656037ull;
  h = fnv(h, r.energy);
  for (const Eigen::Vector2d& p : r.uv)
    h = fnv(fnv(h, p.x()), p.y());
  s.hash = h;
  return s;
}

Sample run_energy(const std::string& e, const Mesh& mesh, int threads, IP::Linear_solver solver) {
  if (e == "harmonic") return run_once<IP::Harmonic_energy>(mesh, threads, solver);
  if (e == "conformal") return run_once<IP::Conformal_energy>(mesh, threads, solver);
  if (e == "sd") return run_once<IP::Symmetric_Dirichlet_energy>(mesh, threads, solver);
  return run_once<IP::ARAP_energy>(mesh, threads, solver);
}

} // namespace

int main(int argc, char** argv) {
  std::string meshes_arg = std::string(IP_SHARED_MESHES) + "/libigl_face.off";
  std::string energies_arg = "harmonic,conformal,sd,arap", threads_arg = "1,2", solver_arg;
  int runs = 5;
  po::options_description desc("bench_threads options");
  desc.add_options()("help,h", "this help")("meshes", po::value(&meshes_arg),
                                            "comma-separated OFF disks (default: libigl_face)")(
      "energies", po::value(&energies_arg), "harmonic,conformal,sd,arap")(
      "threads", po::value(&threads_arg), "comma-separated thread counts (default 1,2)")(
      "runs", po::value(&runs), "runs per configuration (median; default 5)")(
      "solver", po::value(&solver_arg), "automatic (default), simplicial or supernodal (CHOLMOD)")(
      "blas-threads", po::value(&g_blas_threads),
      "Optimizer_options::blas_threads: 1 (default), 0 = as many as each --threads count");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << desc << "\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << desc << "\n";
    return 0;
  }
  bench::keep_freed_memory();
  IP::Linear_solver solver = IP::Linear_solver::Automatic;
  if (solver_arg == "supernodal")
    solver = IP::Linear_solver::Cholmod_supernodal;
  else if (solver_arg == "simplicial")
    solver = IP::Linear_solver::Cholmod_simplicial;
  std::vector<int> threads;
  for (const std::string& t : bench::split_list(threads_arg))
    threads.push_back(std::stoi(t));
  runs = std::max(1, runs);
  std::cout << "bench_threads: TBB " << (IP::internal::have_parallel_loops() ? "on" : "off") << ", "
            << IP::internal::max_threads() << " threads available, OpenBLAS threads "
            << IP::internal::blas_threads() << " (run with --blas-threads " << g_blas_threads
            << "), solver " << IP::linear_solver_name(IP::resolve_linear_solver(solver)) << ", "
            << runs << " runs (median)\n";
  std::cout << std::fixed << std::setprecision(3);
  for (const std::string& path : bench::split_list(meshes_arg)) {
    Mesh mesh;
    const IP::Validation_result v = IP::read_disk_mesh(path, mesh);
    if (!v.ok()) {
      std::cout << "skip " << path << ": " << v.message << "\n";
      continue;
    }
    const std::string name = std::filesystem::path(path).stem().string();
    for (const std::string& e : bench::split_list(energies_arg)) {
      std::vector<Sample> median(threads.size());
      for (std::size_t k = 0; k < threads.size(); ++k) {
        std::vector<double> wall, cpu, loops;
        Sample last;
        bool same = true;
        for (int r = 0; r < runs; ++r) {
          last = run_energy(e, mesh, threads[k], solver);
          if (!last.ok) break;
          wall.push_back(last.wall);
          cpu.push_back(last.cpu);
          loops.push_back(last.loops);
          if (r > 0 && last.hash != median[k].hash) same = false;
          median[k].hash = last.hash;
        }
        if (!last.ok) {
          std::cout << name << " " << e << " threads " << threads[k] << ": " << last.message
                    << "\n";
          break;
        }
        median[k].wall = bench::median(wall);
        median[k].cpu = bench::median(cpu);
        median[k].loops = bench::median(loops);
        median[k].energy = last.energy;
        median[k].ok = true;
        std::cout << name << " (" << mesh.number_of_faces() << " faces) " << e << " threads "
                  << threads[k] << ": wall " << median[k].wall << " s, cpu " << median[k].cpu
                  << " s, parallel loops " << median[k].loops << " s, energy "
                  << std::setprecision(10) << median[k].energy << std::setprecision(3)
                  << (same ? "" : " (RUNS DIFFER)")
                  << (median[k].hash == median[0].hash ? ", same bits as threads "
                                                       : ", DIFFERS from threads ")
                  << threads[0] << std::endl;
      }
      if (threads.size() < 2 || !median.back().ok) continue;
      const Sample& a = median[0];
      const double p = a.loops / a.wall;
      for (std::size_t k = 1; k < threads.size(); ++k) {
        const Sample& b = median[k];
        std::cout << "  " << name << " " << e << ": speedup " << threads[0] << " -> " << threads[k]
                  << " threads " << a.wall / b.wall << "x, parallel fraction p = " << p
                  << ", loops' speedup " << a.loops / b.loops << "x, Amdahl at 16 cores "
                  << 1.0 / ((1 - p) + p / 16) << "x\n";
      }
    }
  }
  return 0;
}
