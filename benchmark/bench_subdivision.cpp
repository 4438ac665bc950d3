// Benchmark (not a test): cost and size of the common subdivision after the
// alternating minimization, per mesh and energy: extraction time relative to
// the optimization time, vertex ratio (subdivision / input), and seconds per
// 200k input faces. Usage: bench_subdivision [DIR|FILE] [--max-faces N].
#include "bench_common.h"

#include <CGAL/Intrinsic_parameterization/Common_subdivision.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/io.h>

#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

struct Row {
  double rel_time, ratio, per_200k;
};

template <class Energy>
bool run(const Mesh& mesh, Row& row, std::string& error) {
  IP::Intrinsic_triangulation<> tr(mesh);
  const IP::Normal_coordinates<> nc(tr);
  const auto t0 = bench::Clock::now();
  const IP::Parameterization_result<> r = IP::parameterize(tr, Energy(), IP::UV_map());
  const double t_opt = bench::seconds_since(t0);
  if (!r.ok()) {
    error = r.message;
    return false;
  }
  const auto t1 = bench::Clock::now();
  const IP::Common_subdivision sub = IP::make_common_subdivision(mesh, tr, nc, r.uv);
  const double t_sub = bench::seconds_since(t1);
  if (!sub.is_valid()) {
    error = sub.error();
    return false;
  }
  row.rel_time = t_sub / t_opt;
  row.ratio = sub.statistics().vertex_ratio;
  row.per_200k = t_sub * 200000.0 / double(mesh.number_of_faces());
  return true;
}

} // namespace

int main(int argc, char** argv) {
  std::string dir = IP_SHARED_MESHES;
  std::size_t max_faces = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-faces" && i + 1 < argc)
      max_faces = std::stoul(argv[++i]);
    else if (a == "--help" || a == "-h") {
      std::cout << "bench_subdivision [DIR|FILE] [--max-faces N]\n";
      return 0;
    } else
      dir = a;
  }
  const std::vector<bench::Mesh_file> files = bench::list_meshes(dir, max_faces, {});
  if (files.empty()) {
    std::cerr << "no .off mesh found at " << dir << "\n";
    return 1;
  }
  const char* names[] = {"harmonic", "conformal", "arap", "symmetric_dirichlet"};
  std::map<std::string, std::vector<double>> rel, ratio, per;
  std::cout << std::setw(38) << std::left << "mesh" << std::right << std::setw(8) << "faces";
  for (const char* n : names) std::cout << std::setw(22) << n;
  std::cout << "\n" << std::setw(46) << "";
  for (int k = 0; k < 4; ++k) std::cout << std::setw(22) << "t_sub/t_opt  V ratio";
  std::cout << "\n";
  for (const bench::Mesh_file& f : files) {
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(f.path, mesh)) continue;
    std::cout << std::setw(38) << std::left << f.name << std::right << std::setw(8) << f.faces;
    for (int k = 0; k < 4; ++k) {
      Row row;
      std::string error;
      const bool ok = k == 0   ? run<IP::Harmonic_energy>(mesh, row, error)
                      : k == 1 ? run<IP::Conformal_energy>(mesh, row, error)
                      : k == 2 ? run<IP::ARAP_energy>(mesh, row, error)
                               : run<IP::Symmetric_Dirichlet_energy>(mesh, row, error);
      if (!ok) {
        std::cout << std::setw(22) << "skipped";
        continue;
      }
      rel[names[k]].push_back(row.rel_time);
      ratio[names[k]].push_back(row.ratio);
      per[names[k]].push_back(row.per_200k);
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(4) << row.rel_time << "  " << std::setprecision(3)
           << row.ratio;
      std::cout << std::setw(22) << cell.str();
    }
    std::cout << std::endl;
  }
  std::cout << "\nsummary (medians over meshes; target: extraction <= 5% of optimization on the "
               "median mesh, <= 0.2 s per 200k faces)\n";
  for (const char* n : names)
    std::cout << "  " << std::setw(20) << std::left << n << std::right
              << " t_sub/t_opt median " << bench::median(rel[n]) << "  p95 "
              << bench::quantile(rel[n], 0.95) << "  vertex ratio median "
              << bench::median(ratio[n]) << " avg/95% " << bench::quantile(ratio[n], 0.95)
              << "  s per 200k faces median " << bench::median(per[n]) << " max "
              << bench::quantile(per[n], 1.0) << "  (" << rel[n].size() << " meshes)\n";
  return 0;
}
