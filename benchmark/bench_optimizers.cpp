// Benchmark (not a test): the position optimizers alone, on the input
// triangulation of every mesh of a directory (default: the shared corpus),
// against CGAL 5.5's Surface_mesh_parameterization with default settings:
//   harmonic_map()          vs Discrete_conformal_map_parameterizer_3 (circular arc-length border)
//   conformal_map()         vs LSCM_parameterizer_3
//   arap_local_global()     vs ARAP_parameterizer_3
//   projected Newton on the symmetric Dirichlet energy (no CGAL counterpart).
// Every result, ours and CGAL's, is evaluated with OUR `evaluate_energy()` on
// the input triangulation (reporting convention: conformal divided by the UV
// area) and checked with the exact `count_inverted_triangles()`. Times are
// medians over --runs runs, the methods interleaved within each run so that
// the load of the (shared) machine hits both sides of a ratio alike.
// With --flips, each energy also runs through parameterize() with its
// default options (Algorithm 1: positions and intrinsic flips), so a table
// sets our time with flips beside our positions-only time and CGAL's.
#include "bench_common.h"
#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimize_positions.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace po = boost::program_options;
typedef CGAL::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef Mesh::Property_map<vertex_descriptor, K::Point_2> UV_pmap;
typedef IP::Intrinsic_triangulation<> Tr;

namespace {

using namespace bench;

// One method on one mesh.
struct Run {
  bool attempted = false;
  bool ok = false;
  std::string error;
  std::vector<double> seconds; // wall clock, one per run
  std::vector<double> cpu;     // process CPU seconds, one per run
  double energy = NaN;         // OUR evaluation, reporting convention
  double raw = NaN;
  std::size_t inverted = 0; // inverted + degenerate UV triangles (exact)
  int iterations = 0;
  bool converged = true;
  double time() const { return median(seconds); }
  double cpu_time() const { return median(cpu); }
};

template <class Energy>
void evaluate(const Energy& energy, const Tr& tr, const IP::UV_map& uv, Run& r) {
  if (uv.size() != tr.number_of_vertices() || !IP::internal::all_finite(uv)) {
    r.ok = false;
    r.error = "non-finite or missing UVs";
    return;
  }
  const IP::Energy_value e = IP::evaluate_energy(energy, tr, uv);
  r.energy = e.reported;
  r.raw = e.raw;
  r.inverted = IP::count_inverted_triangles(tr, uv).not_positive();
}

// Runs `work()` once for `r`, timed (wall clock and process CPU); false,
// with the message in `r.error`, if it throws.
template <class Work>
bool timed(Run& r, Work work) {
  r.attempted = true;
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  try {
    work();
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = std::string("exception: ") + e.what();
    return false;
  }
  r.seconds.push_back(seconds_since(t0));
  r.cpu.push_back(cpu_now() - c0);
  return true;
}

// Ours: build the intrinsic triangulation of the mesh and optimize the
// positions from scratch (the build is timed too: CGAL's time includes its
// own set-up). The result is evaluated on `tr_eval` (the same input triangulation).
template <class Energy>
void run_ours(const Energy& energy, const Mesh& mesh, const Tr& tr_eval, Run& r,
              bool injective = false) {
  IP::UV_map uv;
  IP::Optimizer_result res;
  IP::Optimizer_options opt;
  opt.injective = injective;
  if (!timed(r, [&] {
        const Tr tr(mesh);
        res = IP::optimize_positions(energy, tr, uv, opt);
      }))
    return;
  if (!res.ok()) {
    r.ok = false;
    r.error = std::string(IP::optimizer_status_message(res.status)) + ": " + res.message;
    return;
  }
  r.ok = true;
  r.iterations = res.iterations;
  r.converged = res.converged;
  evaluate(energy, tr_eval, uv, r);
}

// Ours with flips: parameterize() on a triangulation built inside the
// timing, default options but `injective` for ARAP when asked; the energy
// is the result's (on the final intrinsic triangulation).
template <class Energy>
void run_flips(const Energy& energy, const Mesh& mesh, bool injective, Run& r) {
  IP::Parameterization_result<> res;
  IP::Parameterization_options opt;
  opt.optimizer.injective = injective;
  if (!timed(r, [&] {
        Tr tr(mesh);
        res = IP::parameterize(tr, energy, IP::UV_map(), opt);
      }))
    return;
  r.ok = res.ok() && std::isfinite(res.energy);
  if (!r.ok) {
    r.error = res.ok() ? "non-finite energy"
                       : std::string(IP::error_code_message(res.code)) + ": " + res.message;
    return;
  }
  r.energy = res.energy;
  r.raw = res.raw_energy;
  r.inverted = res.inverted_triangles + res.degenerate_uv_triangles;
  r.iterations = static_cast<int>(res.position_iterations);
  r.converged = !res.alternation.hit_max_outer;
}

// CGAL: parameterize() from the longest border (found inside the timing),
// then copy the uv property map into a UV_map by vertex index and evaluate.
template <class Parameterizer, class Energy>
void run_cgal(const Energy& energy, Mesh& mesh, UV_pmap uvpm, const Tr& tr_eval, Run& r) {
  for (vertex_descriptor v : vertices(mesh))
    put(uvpm, v, K::Point_2(NaN, NaN));
  SMP::Error_code err = SMP::ERROR_WRONG_PARAMETER;
  if (!timed(r, [&] {
        const halfedge_descriptor bhd = PMP::longest_border(mesh).first;
        Parameterizer parameterizer;
        err = SMP::parameterize(mesh, parameterizer, bhd, uvpm);
      }))
    return;
  if (err != SMP::OK) {
    r.ok = false;
    r.error =
        "error " + std::to_string(static_cast<int>(err)) + " (" + SMP::get_error_message(err) + ")";
    return;
  }
  r.ok = true;
  r.iterations = 1;
  IP::UV_map uv;
  uv.reserve(num_vertices(mesh));
  for (vertex_descriptor v : vertices(mesh)) {
    const K::Point_2 p = get(uvpm, v);
    uv.emplace_back(p.x(), p.y());
  }
  evaluate(energy, tr_eval, uv, r);
}

enum Method {
  H_OURS,
  H_DCM,
  C_OURS,
  C_LSCM,
  A_OURS,
  A_CGAL,
  SD_OURS,
  H_FLIPS,
  C_FLIPS,
  A_FLIPS,
  SD_FLIPS,
  N_METHODS
};
const char* const method_name[N_METHODS] = {"harmonic",
                                            "cgal_dcm",
                                            "conformal",
                                            "cgal_lscm",
                                            "arap",
                                            "cgal_arap",
                                            "symmetric_dirichlet",
                                            "harmonic_flips",
                                            "conformal_flips",
                                            "arap_flips",
                                            "symmetric_dirichlet_flips"};

struct Mesh_result {
  Mesh_file file;
  std::size_t faces = 0;
  double area = 0;
  std::string load_error;
  Run run[N_METHODS];
};

std::string fmt(double x, int prec = 6) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, x);
  return buf;
}
std::string fmt_ms(double s) {
  if (!std::isfinite(s)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, s < 0.1 ? "%.2f" : (s < 10 ? "%.1f" : "%.0f"), s * 1e3);
  return buf;
}

// Prints a pair table (ours vs CGAL) and its summary lines.
void print_pair(std::ostream& os, const std::vector<Mesh_result>& results, Method ours, Method cgal,
                const char* title, double energy_tol) {
  char line[512];
  os << "\n== " << title << " ==\n";
  std::snprintf(line, sizeof line, "%-38s %7s %14s %14s %9s %7s %7s %10s %10s %7s\n", "mesh",
                "faces", "E ours", "E cgal", "E o/c", "inv o", "inv c", "ms ours", "ms cgal",
                "t o/c");
  os << line;
  std::vector<double> time_ratio, cpu_ratio, energy_ratio;
  std::size_t compared = 0, ours_le = 0, cgal_inverted_meshes = 0, ours_inverted_meshes = 0,
              cgal_failed = 0, ours_failed = 0;
  for (const Mesh_result& m : results) {
    if (!m.load_error.empty()) continue;
    const Run &a = m.run[ours], &b = m.run[cgal];
    if (!a.attempted && !b.attempted) continue;
    std::snprintf(line, sizeof line, "%-38s %7zu ", m.file.name.c_str(), m.faces);
    os << line;
    if (!a.ok) ++ours_failed;
    if (!b.ok) ++cgal_failed;
    const double er = (a.ok && b.ok) ? a.energy / b.energy : NaN;
    const double tr = (a.ok && b.ok) ? a.time() / b.time() : NaN;
    std::snprintf(line, sizeof line, "%14s %14s %9s %7s %7s %10s %10s %7s",
                  a.ok ? fmt(a.energy, 8).c_str() : "FAIL",
                  b.ok ? fmt(b.energy, 8).c_str() : "FAIL", fmt(er, 6).c_str(),
                  a.ok ? std::to_string(a.inverted).c_str() : "-",
                  b.ok ? std::to_string(b.inverted).c_str() : "-", fmt_ms(a.time()).c_str(),
                  fmt_ms(b.time()).c_str(), fmt(tr, 3).c_str());
    os << line;
    if (ours == A_OURS && a.ok)
      os << "  (" << a.iterations << " it" << (a.converged ? "" : ", cap") << ")";
    if (!a.ok) os << "  ours: " << a.error;
    if (!b.ok) os << "  cgal: " << b.error;
    os << "\n";
    if (a.ok && b.ok) {
      time_ratio.push_back(tr);
      cpu_ratio.push_back(a.cpu_time() / b.cpu_time());
      if (a.inverted > 0) ++ours_inverted_meshes;
      if (b.inverted > 0) {
        ++cgal_inverted_meshes;
      } else if (std::isfinite(er)) {
        ++compared;
        energy_ratio.push_back(er);
        // absolute floor: energies that are zero up to rounding (planar meshes) count as equal;
        // the reported conformal energy is dimensionless, the others scale with the area
        const double floor = 1e-12 * (ours == C_OURS ? 1.0 : m.area);
        if (a.energy <= b.energy + energy_tol * std::abs(b.energy) + floor) ++ours_le;
      }
    }
  }
  os << "summary " << title << ": time ours/cgal median " << fmt(median(time_ratio), 3)
     << ", 95th pct " << fmt(quantile(time_ratio, 0.95), 3) << ", min "
     << fmt(quantile(time_ratio, 0), 3) << ", max " << fmt(quantile(time_ratio, 1), 3) << " over "
     << time_ratio.size() << " meshes (wall clock); CPU time ratio median "
     << fmt(median(cpu_ratio), 3) << ", 95th pct " << fmt(quantile(cpu_ratio, 0.95), 3) << "\n";
  os << "summary " << title << ": energy ours <= cgal (rel. tol " << energy_tol
     << ", abs. 1e-12 x area) on " << ours_le << "/" << compared
     << " meshes where cgal has no inverted triangle"
     << "; energy ratio ours/cgal median " << fmt(median(energy_ratio), 6) << ", max "
     << fmt(quantile(energy_ratio, 1), 6) << "\n";
  os << "summary " << title << ": meshes with inverted triangles: ours " << ours_inverted_meshes
     << ", cgal " << cgal_inverted_meshes << "; failures: ours " << ours_failed << ", cgal "
     << cgal_failed << "\n";
}

// The --flips table of one energy: our time with flips (parameterize()),
// positions only and CGAL's (method `cgal`, or N_METHODS for none), their
// energies, and the summary of CGAL's time / ours with flips.
void print_flips(std::ostream& os, const std::vector<Mesh_result>& results, Method pos,
                 Method flips, Method cgal, const char* title) {
  char line[512];
  os << "\n== " << title << ": with flips, positions only" << (cgal == N_METHODS ? "" : ", CGAL")
     << " ==\n";
  std::snprintf(line, sizeof line, "%-38s %7s %14s %14s %14s %7s %9s %9s %9s %8s\n", "mesh",
                "faces", "E flips", "E positions", "E cgal", "inv fl", "ms flips", "ms pos",
                "ms cgal", "cgal/fl");
  os << line;
  std::vector<double> ratio, cpu_ratio, flips_over_pos, energy_gain;
  std::size_t failed = 0, inverted_meshes = 0;
  for (const Mesh_result& m : results) {
    if (!m.load_error.empty() || !m.run[flips].attempted) continue;
    const Run &f = m.run[flips], &p = m.run[pos];
    const bool has_cgal = cgal != N_METHODS && m.run[cgal].attempted && m.run[cgal].ok;
    const Run* c = has_cgal ? &m.run[cgal] : nullptr;
    if (!f.ok) ++failed;
    if (f.ok && f.inverted) ++inverted_meshes;
    const double r = (f.ok && c) ? c->time() / f.time() : NaN;
    std::snprintf(line, sizeof line, "%-38s %7zu %14s %14s %14s %7s %9s %9s %9s %8s",
                  m.file.name.c_str(), m.faces, f.ok ? fmt(f.energy, 8).c_str() : "FAIL",
                  p.ok ? fmt(p.energy, 8).c_str() : "-", c ? fmt(c->energy, 8).c_str() : "-",
                  f.ok ? std::to_string(f.inverted).c_str() : "-", fmt_ms(f.time()).c_str(),
                  p.ok ? fmt_ms(p.time()).c_str() : "-", c ? fmt_ms(c->time()).c_str() : "-",
                  fmt(r, 3).c_str());
    os << line;
    if (!f.ok) os << "  " << f.error;
    os << "\n";
    if (f.ok && c) {
      ratio.push_back(r);
      cpu_ratio.push_back(c->cpu_time() / f.cpu_time());
    }
    if (f.ok && p.ok) {
      flips_over_pos.push_back(f.time() / p.time());
      energy_gain.push_back(f.energy / p.energy);
    }
  }
  os << "summary " << title << " with flips: failures " << failed
     << ", meshes with inverted triangles " << inverted_meshes << "; time flips/positions median "
     << fmt(median(flips_over_pos), 3) << ", max " << fmt(quantile(flips_over_pos, 1), 3)
     << "; energy flips/positions median " << fmt(median(energy_gain), 6) << ", max "
     << fmt(quantile(energy_gain, 1), 6) << "\n";
  if (cgal != N_METHODS)
    os << "summary " << title << " with flips: CGAL time / ours median " << fmt(median(ratio), 3)
       << ", min " << fmt(quantile(ratio, 0), 3) << " over " << ratio.size()
       << " meshes (wall clock); CPU median " << fmt(median(cpu_ratio), 3) << ", min "
       << fmt(quantile(cpu_ratio, 0), 3) << "\n";
}

} // namespace

int main(int argc, char** argv) {
  std::string dir;
  std::size_t max_faces = 0;
  int runs = 3;
  std::string energies_arg, csv_path, filter_arg;
  double energy_tol = 1e-9, min_seconds = 0.2;
  po::options_description desc(
      "bench_optimizers [DIR|FILE] [options]\n"
      "Times our position optimizers against CGAL 5.5 (DCM, LSCM, ARAP) on the input\n"
      "triangulation of each mesh and evaluates every result with our energies.\nOptions");
  desc.add_options()("help,h", "this help")(
      "default-malloc", "let glibc trim freed memory between runs (default: kept, see README)")(
      "dir", po::value<std::string>(&dir),
      "directory of .off meshes, or one mesh file (default: the shared corpus)")(
      "max-faces", po::value<std::size_t>(&max_faces)->default_value(0),
      "skip meshes with more faces (0: no limit)")("runs", po::value<int>(&runs)->default_value(3),
                                                   "timed runs per method (median reported)")(
      "min-seconds", po::value<double>(&min_seconds)->default_value(0.2),
      "repeat each method (up to 50 runs) until it has run this long in total")(
      "energies",
      po::value<std::string>(&energies_arg)->default_value("harmonic,conformal,arap,sd"),
      "comma-separated subset of harmonic,conformal,arap,sd")(
      "filter", po::value<std::string>(&filter_arg),
      "comma-separated substrings: only meshes whose name contains one")(
      "energy-tol", po::value<double>(&energy_tol)->default_value(1e-9),
      "relative tolerance of the 'ours <= cgal' energy count")(
      "csv", po::value<std::string>(&csv_path), "write one row per mesh and method to this file")(
      "flips", "also run each energy with flips (parameterize(), default options)")(
      "injective", "ARAP in injective mode (the CLI's default), positions only and with flips");
  po::positional_options_description pos;
  pos.add("dir", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(desc).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << desc << "\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << desc << "\n";
    return 0;
  }
  if (!vm.count("default-malloc")) bench::keep_freed_memory();
  const bool with_flips = vm.count("flips") > 0, injective = vm.count("injective") > 0;
  if (dir.empty()) dir = IP_SHARED_MESHES;
  runs = std::max(1, runs);
  std::set<std::string> energies;
  for (std::string e : split_list(energies_arg)) {
    if (e == "symmetric_dirichlet") e = "sd";
    if (e != "harmonic" && e != "conformal" && e != "arap" && e != "sd") {
      std::cerr << "unknown energy '" << e << "' (harmonic, conformal, arap, sd)\n";
      return 2;
    }
    energies.insert(e);
  }
  const std::vector<Mesh_file> files = list_meshes(dir, max_faces, split_list(filter_arg));
  if (files.empty()) {
    std::cerr << "no .off mesh in '" << dir << "'" << (max_faces ? " within --max-faces" : "")
              << "\n";
    return 1;
  }
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "cannot write '" << csv_path << "'\n";
      return 1;
    }
    csv << "mesh,faces,area,method,ok,energy,raw_energy,inverted,seconds_median,seconds_min,"
           "cpu_seconds_median,"
           "iterations,converged,error\n";
    csv.precision(17);
  }
  std::cout << "bench_optimizers: " << files.size() << " meshes from " << dir << ", " << runs
            << " runs, energies " << energies_arg << "\n";

  std::vector<Mesh_result> results;
  for (const Mesh_file& f : files) {
    Mesh_result mr;
    mr.file = f;
    Mesh mesh;
    const IP::Validation_result v = IP::read_disk_mesh(f.path, mesh);
    if (!v.ok()) {
      mr.load_error = v.message;
      std::cerr << "skip " << f.name << ": " << v.message << "\n";
      std::cout << "skip " << f.name << ": " << v.message << "\n";
      results.push_back(mr);
      continue;
    }
    const Tr tr_eval(mesh);
    if (!tr_eval.is_valid()) {
      mr.load_error = tr_eval.error();
      std::cout << "skip " << f.name << ": " << tr_eval.error() << "\n";
      results.push_back(mr);
      continue;
    }
    mr.faces = num_faces(mesh);
    mr.area = tr_eval.total_area();
    UV_pmap uvpm = mesh.add_property_map<vertex_descriptor, K::Point_2>("v:bench_uv").first;

    typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Circle;
    typedef SMP::Discrete_conformal_map_parameterizer_3<Mesh, Circle> DCM;
    typedef SMP::LSCM_parameterizer_3<Mesh> LSCM;
    typedef SMP::ARAP_parameterizer_3<Mesh> CARAP;
    // Each method runs at least `runs` times, and more (up to 50) while it has
    // run less than min_seconds in total; a method that failed is not retried.
    for (int r = 0; r < 50; ++r) {
      bool any = false;
      auto want = [&](Method m) {
        const Run& x = mr.run[m];
        const bool w =
            r == 0 || (x.ok && (r < runs || std::accumulate(x.seconds.begin(), x.seconds.end(),
                                                            0.0) < min_seconds));
        any = any || w;
        return w;
      };
      if (energies.count("harmonic")) {
        if (want(H_OURS)) run_ours(IP::Harmonic_energy(), mesh, tr_eval, mr.run[H_OURS]);
        if (want(H_DCM)) run_cgal<DCM>(IP::Harmonic_energy(), mesh, uvpm, tr_eval, mr.run[H_DCM]);
        if (with_flips && want(H_FLIPS))
          run_flips(IP::Harmonic_energy(), mesh, false, mr.run[H_FLIPS]);
      }
      if (energies.count("conformal")) {
        if (want(C_OURS)) run_ours(IP::Conformal_energy(), mesh, tr_eval, mr.run[C_OURS]);
        if (want(C_LSCM))
          run_cgal<LSCM>(IP::Conformal_energy(), mesh, uvpm, tr_eval, mr.run[C_LSCM]);
        if (with_flips && want(C_FLIPS))
          run_flips(IP::Conformal_energy(), mesh, false, mr.run[C_FLIPS]);
      }
      if (energies.count("arap")) {
        if (want(A_OURS)) run_ours(IP::ARAP_energy(), mesh, tr_eval, mr.run[A_OURS], injective);
        if (want(A_CGAL)) run_cgal<CARAP>(IP::ARAP_energy(), mesh, uvpm, tr_eval, mr.run[A_CGAL]);
        if (with_flips && want(A_FLIPS))
          run_flips(IP::ARAP_energy(), mesh, injective, mr.run[A_FLIPS]);
      }
      if (energies.count("sd") && want(SD_OURS))
        run_ours(IP::Symmetric_Dirichlet_energy(), mesh, tr_eval, mr.run[SD_OURS]);
      if (energies.count("sd") && with_flips && want(SD_FLIPS))
        run_flips(IP::Symmetric_Dirichlet_energy(), mesh, false, mr.run[SD_FLIPS]);
      if (!any) break;
    }
    // progress line
    std::cout << "done " << f.name << " (" << mr.faces << " faces):";
    for (int m = 0; m < N_METHODS; ++m) {
      const Run& r = mr.run[m];
      if (!r.attempted) continue;
      std::cout << " " << method_name[m] << " "
                << (r.ok ? fmt(r.energy, 6) + "/" + fmt_ms(r.time()) + "ms" : "FAIL");
    }
    std::cout << std::endl;
    if (csv) {
      for (int m = 0; m < N_METHODS; ++m) {
        const Run& r = mr.run[m];
        if (!r.attempted) continue;
        csv << f.name << "," << mr.faces << "," << mr.area << "," << method_name[m] << ","
            << (r.ok ? 1 : 0) << "," << r.energy << "," << r.raw << "," << r.inverted << ","
            << r.time() << "," << quantile(r.seconds, 0) << "," << r.cpu_time() << ","
            << r.iterations << "," << (r.converged ? 1 : 0) << ",\"" << r.error << "\"\n";
      }
      csv.flush();
    }
    results.push_back(std::move(mr));
  }

  std::ostream& os = std::cout;
  os << "\nEnergies are OUR evaluation on the input triangulation (conformal: raw / UV area);"
        "\n'inv' counts inverted + degenerate UV triangles (exact); times are medians of "
     << runs << " runs; ours includes building the intrinsic triangulation.\n";
  if (energies.count("harmonic"))
    print_pair(os, results, H_OURS, H_DCM, "harmonic vs CGAL DCM", energy_tol);
  if (energies.count("conformal"))
    print_pair(os, results, C_OURS, C_LSCM, "conformal vs CGAL LSCM", energy_tol);
  if (energies.count("arap"))
    print_pair(os, results, A_OURS, A_CGAL, "ARAP vs CGAL ARAP", energy_tol);

  if (energies.count("sd")) {
    char line[512];
    os << "\n== symmetric Dirichlet (projected Newton from Tutte) ==\n";
    std::snprintf(line, sizeof line, "%-38s %7s %14s %9s %10s %10s %6s %7s\n", "mesh", "faces", "E",
                  "E/area", "ms", "cpu ms", "iter", "inv");
    os << line;
    std::size_t inverted_total = 0, inverted_meshes = 0, failed = 0, unconverged = 0, n = 0;
    double face_time = NaN, face_cpu = NaN;
    std::vector<double> per_area;
    for (const Mesh_result& m : results) {
      const Run& r = m.run[SD_OURS];
      if (!m.load_error.empty() || !r.attempted) continue;
      ++n;
      std::snprintf(line, sizeof line, "%-38s %7zu ", m.file.name.c_str(), m.faces);
      os << line;
      if (!r.ok) {
        ++failed;
        os << "FAIL " << r.error << "\n";
        continue;
      }
      std::snprintf(line, sizeof line, "%14s %9s %10s %10s %6d %7zu%s\n", fmt(r.energy, 8).c_str(),
                    fmt(r.energy / m.area, 6).c_str(), fmt_ms(r.time()).c_str(),
                    fmt_ms(r.cpu_time()).c_str(), r.iterations, r.inverted,
                    r.converged ? "" : "  (not converged)");
      os << line;
      inverted_total += r.inverted;
      if (r.inverted) ++inverted_meshes;
      if (!r.converged) ++unconverged;
      per_area.push_back(r.energy / m.area);
      if (m.file.name == "libigl_face") {
        face_time = r.time();
        face_cpu = r.cpu_time();
      }
    }
    os << "summary symmetric Dirichlet: inverted triangles over all meshes " << inverted_total
       << " (on " << inverted_meshes << " meshes); failures " << failed << "; not converged "
       << unconverged << " of " << n << "; E/area median " << fmt(median(per_area), 5) << "\n";
    os << "summary symmetric Dirichlet: libigl_face time "
       << (std::isfinite(face_time) ? fmt(face_time, 4) + " s wall, " + fmt(face_cpu, 4) + " s CPU"
                                    : std::string("(not run)"))
       << " (target <= 5 s)\n";
  }
  if (with_flips) {
    if (energies.count("harmonic")) print_flips(os, results, H_OURS, H_FLIPS, H_DCM, "harmonic");
    if (energies.count("conformal")) print_flips(os, results, C_OURS, C_FLIPS, C_LSCM, "conformal");
    if (energies.count("arap"))
      print_flips(os, results, A_OURS, A_FLIPS, A_CGAL, injective ? "ARAP (injective)" : "ARAP");
    if (energies.count("sd"))
      print_flips(os, results, SD_OURS, SD_FLIPS, N_METHODS, "symmetric Dirichlet");
  }
  std::size_t skipped = 0;
  for (const Mesh_result& m : results)
    if (!m.load_error.empty()) ++skipped;
  os << "summary: " << results.size() - skipped << " meshes benchmarked, " << skipped
     << " skipped (load/validation failure)\n";
  return 0;
}
