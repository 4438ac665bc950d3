// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_batch_memory: the batch use of the package in one process, to show
// that it does not grow: N times over the repository's small meshes, read
// the mesh, parameterize it with flips and the common subdivision, write
// every output (IO::write_parameterization() + stats.json) into a scratch
// folder, and print the resident set size (/proc/self/statm) and the peak
// (getrusage) at intervals. Built with the ASan configuration of
// scripts/run_sanitizers.sh, a run of 100 iterations is a LeakSanitizer
// check of the same loop (it reports any leak at exit).
//
// Usage: bench_batch_memory [--iterations N] [--every K] [--energy NAME] [--dir MESHES]

#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/IO/write_stats_json.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace fs = std::filesystem;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

// Resident set size in MB, from /proc/self/statm (pages).
double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  in >> size >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0; // (kB on Linux)
}

// One pipeline run; false (with a message) on any failure.
template <class Energy>
bool run_one(const fs::path& mesh_path, const fs::path& out, std::string& error) {
  Mesh mesh;
  const IP::Validation_result v = IP::read_disk_mesh(mesh_path.string(), mesh);
  if (!v.ok()) {
    error = v.message;
    return false;
  }
  std::string stale;
  if (!IP::IO::remove_outputs(out.string(), stale)) {
    error = stale;
    return false;
  }
  IP::Parameterization_options o;
  o.set_flips(true).set_common_subdivision(true);
  IP::Intrinsic_triangulation<> tr(mesh);
  const auto res = IP::parameterize(tr, Energy(), IP::UV_map(), o);
  if (!res.has_texture_data()) {
    error = res.message;
    return false;
  }
  const IP::IO::Export_report rep = IP::IO::write_parameterization(out.string(), res);
  if (!rep.ok) {
    error = rep.message;
    return false;
  }
  IP::IO::Run_information info;
  info.input_path = mesh_path.string();
  info.status = IP::IO::stats_status(res, &rep, info.message);
  IP::IO::set_input_information(res, info);
  return IP::IO::write_text_file((out / "stats.json").string(), IP::IO::stats_json(res, info, &rep),
                                 error);
}

template <class Energy>
int loop(const std::vector<fs::path>& meshes, int iterations, int every, const fs::path& out) {
  std::printf("%-10s %8s %10s %10s\n", "iteration", "runs", "RSS MB", "peak MB");
  std::size_t runs = 0;
  double first = 0;
  for (int it = 1; it <= iterations; ++it) {
    for (const fs::path& m : meshes) {
      std::string error;
      if (!run_one<Energy>(m, out, error)) {
        std::fprintf(stderr, "error: %s: %s\n", m.string().c_str(), error.c_str());
        return 1;
      }
      ++runs;
    }
    if (it == 1) first = rss_mb();
    if (it == 1 || it % every == 0 || it == iterations)
      std::printf("%-10d %8zu %10.1f %10.1f\n", it, runs, rss_mb(), peak_mb());
    std::fflush(stdout);
  }
  std::printf("RSS after the first iteration %.1f MB, after the last %.1f MB (%+.1f MB)\n", first,
              rss_mb(), rss_mb() - first);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  int iterations = 1000, every = 100;
  std::string energy = "symmetric-dirichlet";
  fs::path dir = IP_REPO_MESHES;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--iterations")
      iterations = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--every")
      every = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--energy")
      energy = argv[i + 1];
    else if (a == "--dir")
      dir = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  // the small meshes (< 30 kB: a few hundred to a few thousand faces)
  std::vector<fs::path> meshes;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".off" && fs::file_size(e.path()) < 30000)
      meshes.push_back(e.path());
  std::sort(meshes.begin(), meshes.end());
  if (meshes.empty()) {
    std::fprintf(stderr, "no small .off mesh in %s\n", dir.string().c_str());
    return 1;
  }
  const fs::path out = fs::temp_directory_path() / ("ip_bench_batch_" + std::to_string(getpid()));
  fs::create_directories(out);
  std::printf("%zu meshes from %s, %d iterations, energy %s, outputs in %s\n", meshes.size(),
              dir.string().c_str(), iterations, energy.c_str(), out.string().c_str());
  int code = 2;
  if (energy == "symmetric-dirichlet")
    code = loop<IP::Symmetric_Dirichlet_energy>(meshes, iterations, every, out);
  else if (energy == "arap")
    code = loop<IP::ARAP_energy>(meshes, iterations, every, out);
  else if (energy == "conformal")
    code = loop<IP::Conformal_energy>(meshes, iterations, every, out);
  else if (energy == "harmonic")
    code = loop<IP::Harmonic_energy>(meshes, iterations, every, out);
  else
    std::fprintf(stderr, "unknown energy %s\n", energy.c_str());
  std::error_code ec;
  fs::remove_all(out, ec);
  return code;
}
