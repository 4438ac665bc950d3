// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// intrinsic_parameterize: the command-line front end of the package.
// Reads a disk-topology triangle mesh, parameterizes it for one distortion
// energy with Algorithm 1 (alternating UV optimization and intrinsic flips)
// or positions only, and writes DIR/uv.obj (+ MTL, checker texture),
// DIR/intrinsic.obj + intrinsic_lengths.txt (when edges were flipped),
// DIR/layout.svg and DIR/stats.json (energies in the reporting convention of
// uv_energy.py, iterations, flips, per-phase timings, per-outer-iteration
// records and, with --compare-baseline, the positions-only baseline).
//
// Exit status: 0 success; 1 bad input mesh (the message names the element),
// optimizer failure, a result violating the energy's guarantee, or an output
// that cannot be written; 2 bad usage; 3 an atlas of which some charts
// failed (the others were written); 4 stopped by --time-limit or by SIGINT /
// SIGTERM (Ctrl-C): the best result so far was written and stats.json says
// "stopped" with its reason (a second signal aborts at once, writing
// nothing more).
//
// Batch guarantees: outputs of an earlier run in DIR are removed first;
// stats.json is written with status "running" before the optimization and
// with the outcome last; every file is written under a temporary name and
// renamed when complete (IO/file_utils.h). Runs longer than about a second
// report their progress on stderr (one updating line on a terminal, at most
// a line a second otherwise; --quiet silences it).

#include "keep_freed_memory.h"

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/write_atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/IO/write_stats_json.h>

#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>
#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/IO/read_vertex_normals.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/program_options.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace po = boost::program_options;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef IP::Intrinsic_triangulation<> Triangulation;
typedef IP::Parameterization_result<> Result;
typedef std::chrono::steady_clock Clock;

const int EXIT_BAD_INPUT = 1;
const int EXIT_USAGE = 2;
const int EXIT_PARTIAL = 3; ///< an atlas with some charts failed: the others were written
const int EXIT_STOPPED = 4; ///< --time-limit or SIGINT/SIGTERM: the best result so far was written

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// ---------------------------------------------------------------- options

enum class Energy_kind { Harmonic, Conformal, Symmetric_Dirichlet, ARAP };

struct Cli_options {
  std::string mesh_path, output_dir;
  Energy_kind energy = Energy_kind::Symmetric_Dirichlet;
  bool flips = true;
  bool init_given = false;
  IP::Initial_triangulation init = IP::Initial_triangulation::Input;
  IP::Flip_order order = IP::Flip_order::Queue;
  unsigned seed = 0;
  std::size_t flip_every = IP::Alternation_options::automatic_flip_every;
  long warm_flip_every = -1; // -1: the library's default
  double first_flip_decrease = IP::Alternation_options::automatic_first_flip_decrease;
  std::size_t max_outer = IP::Alternation_options().max_outer;
  double min_flip_gain = IP::Alternation_options::automatic_min_relative_flip_gain;
  bool compare_baseline = false;
  int injective = -1; ///< --injective (1), --no-injective (0), neither (-1: by energy)
  int max_iterations = IP::Optimizer_options().max_iterations;
  double tolerance = IP::Optimizer_options().relative_energy_tolerance;
  bool allow_degenerate = false, strict = false, repair = false, quiet = false;
  bool mollify = true;                        ///< --no-mollify turns intrinsic mollification off
  bool cut = true;                            ///< --cut auto (default) or none
  std::string seams_path;                     ///< --seams FILE
  bool fit_unit_square = true;                ///< --uv-scale fit (default) or raw
  double time_limit = 0;                      ///< --time-limit SECONDS (0: none)
  int threads = 0;                            ///< --threads N (0: all cores)
  int blas_threads = 1;                       ///< --blas-threads N (0: as --threads)
  std::vector<std::string> ignored;           ///< flip options given with --no-flips
  std::vector<std::string> ignored_by_energy; ///< options that only apply to other energies
};

struct Usage_error {
  std::string message;
};

// Strict unsigned parsing: digits only (no sign, no blanks), no overflow.
unsigned long long parse_unsigned(const std::string& option, const std::string& text,
                                  unsigned long long min_value, unsigned long long max_value) {
  bool ok = !text.empty() && text.size() <= 20;
  unsigned long long v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') {
      ok = false;
      break;
    }
    const unsigned long long d = static_cast<unsigned long long>(c - '0');
    if (v > (std::numeric_limits<unsigned long long>::max() - d) / 10) {
      ok = false;
      break;
    }
    v = 10 * v + d;
  }
  if (!ok || v < min_value || v > max_value)
    throw Usage_error{"--" + option + " expects an integer in [" + std::to_string(min_value) +
                      ", " + std::to_string(max_value) + "], got '" + text + "'"};
  return v;
}

double parse_nonnegative(const std::string& option, const std::string& text) {
  std::istringstream is(text);
  is.imbue(std::locale::classic());
  double v = 0;
  is >> v;
  if (text.empty() || !is || !is.eof() || !std::isfinite(v) || v < 0)
    throw Usage_error{"--" + option + " expects a finite number >= 0, got '" + text + "'"};
  return v;
}

const char* energy_option_names = "harmonic, conformal, symmetric-dirichlet, arap";

Energy_kind parse_energy(const std::string& s) {
  if (s == "harmonic" || s == "dirichlet") return Energy_kind::Harmonic;
  if (s == "conformal" || s == "lscm") return Energy_kind::Conformal;
  if (s == "symmetric-dirichlet" || s == "symmetric_dirichlet" || s == "sd")
    return Energy_kind::Symmetric_Dirichlet;
  if (s == "arap") return Energy_kind::ARAP;
  throw Usage_error{"unknown energy '" + s + "' (expected one of: " + energy_option_names + ")"};
}

po::options_description visible_options() {
  po::options_description d("Options");
  // clang-format off
  d.add_options()
    ("help,h", "print this help and exit")
    ("energy,e", po::value<std::string>()->value_name("NAME"),
     "harmonic | conformal | symmetric-dirichlet | arap (default: symmetric-dirichlet)")
    ("output,o", po::value<std::string>()->value_name("DIR"),
     "output directory, created if missing (required)")
    ("flips", "alternate UV optimization with intrinsic flips (Algorithm 1; default)")
    ("no-flips", "optimize the UV positions only, on the input triangulation")
    ("init", po::value<std::string>()->value_name("input|delaunay"),
     "initial intrinsic triangulation (default: input; with flips, harmonic and conformal "
     "start from the planar intrinsic Delaunay triangulation unless --init is given)")
    ("order", po::value<std::string>()->value_name("queue|greedy|random"),
     "order of each flip pass (default: queue)")
    ("seed", po::value<std::string>()->value_name("N"), "seed of --order random (default: 0)")
    ("flip-every", po::value<std::string>()->value_name("K"),
     "flip after every K optimizer iterations instead of at convergence (0 = at convergence, "
     "the paper's Algorithm 1; default: 3 for symmetric-dirichlet, 10 for arap, 0 for "
     "harmonic and conformal)")
    ("first-flip-decrease", po::value<std::string>()->value_name("D"),
     "with --flip-every K > 0, start flipping once an optimizer iteration lowers the energy "
     "by at most the fraction D of it (0 = from the first iteration; default: 0 for "
     "symmetric-dirichlet, 1e-4 for arap)")
    ("warm-flip-every", po::value<std::string>()->value_name("K"),
     "after the first converged position step, re-optimize K iterations between flip passes "
     "(0 = to convergence, the paper's Algorithm 1)")
    ("max-outer", po::value<std::string>()->value_name("N"),
     "cap on outer iterations (default: 100, or 100 + 1000/K with --flip-every K)")
    ("min-flip-gain", po::value<std::string>()->value_name("G"),
     "after a flip pass that lowers the energy by at most the fraction G of it, optimize the "
     "positions to convergence once more and stop (0 = flip until a pass flips nothing, the "
     "paper's Algorithm 1; default: 1e-5 for symmetric-dirichlet and arap, 0 for harmonic and "
     "conformal)")
    ("injective",
     "arap: keep every UV triangle positively oriented (start from an inversion-free map, "
     "steps bounded by the first inversion; flips are inversion-free anyway)")
    ("no-injective", "arap: the unconstrained local/global iteration (the paper's ARAP)")
    ("compare-baseline",
     "also run the positions-only baseline on the input triangulation and report relative "
     "energy and time (the baseline runs before and after, and its faster run is compared)")
    ("max-iterations", po::value<std::string>()->value_name("N"),
     "iteration cap of the iterative position optimizers (default: 1000)")
    ("tolerance", po::value<std::string>()->value_name("T"),
     "relative energy decrease at which the iterative optimizers stop (default: 1e-9)")
    ("cut", po::value<std::string>()->value_name("auto|none"),
     "auto (default): a mesh that is not a disk (closed, holes, handles, several components) "
     "is cut into disk charts along a cut graph, each chart is parameterized and the charts "
     "are packed into [0,1]^2; none: only disks are accepted")
    ("seams", po::value<std::string>()->value_name("FILE"),
     "cut along these edges instead: a CGAL selection file (3 lines, the edges as vertex index "
     "pairs on the third) or one 'i j' vertex index pair per line (indices of the mesh as read)")
    ("uv-scale", po::value<std::string>()->value_name("fit|raw"),
     "fit (default): the UVs of uv.obj and intrinsic.obj are the layout (a disk's, or the "
     "packed atlas) scaled into [0,1]^2, longest side 1; raw: the optimizers' scale, whose "
     "energies uv_energy.py measures directly. stats.json reports energies in the optimizers' "
     "scale and the factor (uv_obj_scale)")
    ("no-mollify", "refuse zero-length edges and zero-area faces (ZERO_LENGTH_EDGE, "
                   "DEGENERATE_FACE) instead of parameterizing them on the intrinsically "
                   "mollified metric (default: every edge length + the smallest delta that "
                   "gives every triangle a margin of 1e-6 x the mean edge length; delta is "
                   "reported on stderr and in stats.json, energies are of that metric)")
    ("allow-degenerate", "with --no-mollify: accept exactly degenerate input triangles (they "
                         "contribute 0; no common subdivision through them)")
    ("strict", "do not clean up the input (no triangulation of polygons, no dropping of "
               "isolated vertices)")
    ("repair", "also apply CGAL's polygon soup repairs and report them: merge duplicate "
               "points, remove degenerate and duplicate faces, reorient faces, split "
               "non-manifold vertices and edges (a non-orientable surface stays refused; "
               "vertex indices, e.g. of --seams, then refer to the repaired mesh)")
    ("time-limit", po::value<std::string>()->value_name("SECONDS"),
     "stop after about SECONDS (0 = no limit, the default) and write the best result so far "
     "(exit status 4, stats.json status \"stopped\"); SIGINT (Ctrl-C) and SIGTERM stop the "
     "same way. Results are deterministic only without a time limit")
    ("threads", po::value<std::string>()->value_name("N"),
     "threads of the parallel parts (energy, gradient and Hessian assembly, ARAP's local "
     "step, the line searches): 0 = all cores (default), 1 = sequential. The results are "
     "bit-identical for every N")
    ("blas-threads", po::value<std::string>()->value_name("N"),
     "threads of OpenBLAS in CHOLMOD's supernodal solver (the default solver, CHOLMOD "
     "simplicial, calls no BLAS): 1 (default) keeps the results bit-identical for every "
     "--threads; 0 = as many as --threads; threaded OpenBLAS changes the last bits")
    ("quiet,q", "print nothing on success, no progress (errors still go to stderr)");
  // clang-format on
  return d;
}

void print_help(std::ostream& os) {
  os << "Usage: intrinsic_parameterize MESH --output DIR [options]\n\n"
        "Parameterizes the disk-topology triangle mesh MESH (OFF, OBJ, PLY or STL) by\n"
        "alternating UV optimization with intrinsic edge flips, and writes into DIR:\n"
        "  uv.obj, uv.mtl, checker.png  the mesh with per-vertex UVs (textured OBJ)\n"
        "  intrinsic.obj, intrinsic_lengths.txt  the intrinsic triangulation (if flipped)\n"
        "  layout.svg                   the UV layout shaded by distortion\n"
        "  stats.json                   energies, iterations, flips, timings\n\n"
     << visible_options()
     << "\nRuns longer than about a second report their progress on stderr.\n"
        "Exit status: 0 success, 1 bad input or failed optimization, 2 bad usage,\n"
        "3 partial atlas (some charts failed, the others were written), 4 stopped by\n"
        "--time-limit or SIGINT/SIGTERM (the best result so far was written).\n";
}

Cli_options parse_command_line(int argc, char** argv, bool& help) {
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::vector<std::string>>(), "input mesh");
  po::options_description all;
  all.add(visible_options()).add(hidden);
  po::positional_options_description positional;
  positional.add("mesh", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw Usage_error{e.what()};
  }
  Cli_options o;
  help = vm.count("help") > 0;
  if (help) return o;

  if (!vm.count("mesh")) throw Usage_error{"missing the input mesh (MESH)"};
  const std::vector<std::string>& meshes = vm["mesh"].as<std::vector<std::string>>();
  if (meshes.size() != 1)
    throw Usage_error{"expected one input mesh, got " + std::to_string(meshes.size()) + " ('" +
                      meshes[0] + "', '" + meshes[1] + "', ...)"};
  o.mesh_path = meshes[0];
  if (!vm.count("output")) throw Usage_error{"missing --output DIR"};
  o.output_dir = vm["output"].as<std::string>();
  if (o.output_dir.empty()) throw Usage_error{"--output DIR must not be empty"};
  if (vm.count("energy")) o.energy = parse_energy(vm["energy"].as<std::string>());
  if (vm.count("flips") && vm.count("no-flips"))
    throw Usage_error{"--flips and --no-flips exclude each other"};
  o.flips = !vm.count("no-flips");
  if (vm.count("init")) {
    const std::string s = vm["init"].as<std::string>();
    o.init_given = true;
    if (s == "input")
      o.init = IP::Initial_triangulation::Input;
    else if (s == "delaunay")
      o.init = IP::Initial_triangulation::Delaunay;
    else
      throw Usage_error{"--init expects 'input' or 'delaunay', got '" + s + "'"};
  }
  if (vm.count("order")) {
    const std::string s = vm["order"].as<std::string>();
    if (s == "queue")
      o.order = IP::Flip_order::Queue;
    else if (s == "greedy")
      o.order = IP::Flip_order::Greedy;
    else if (s == "random")
      o.order = IP::Flip_order::Random;
    else
      throw Usage_error{"--order expects 'queue', 'greedy' or 'random', got '" + s + "'"};
  }
  if (vm.count("seed"))
    o.seed = static_cast<unsigned>(parse_unsigned("seed", vm["seed"].as<std::string>(), 0,
                                                  std::numeric_limits<unsigned>::max()));
  if (vm.count("warm-flip-every"))
    o.warm_flip_every = static_cast<long>(parse_unsigned(
        "warm-flip-every", vm["warm-flip-every"].as<std::string>(), 0, 1000000000ull));
  if (vm.count("flip-every"))
    o.flip_every = static_cast<std::size_t>(
        parse_unsigned("flip-every", vm["flip-every"].as<std::string>(), 0, 1000000000ull));
  if (vm.count("first-flip-decrease"))
    o.first_flip_decrease =
        parse_nonnegative("first-flip-decrease", vm["first-flip-decrease"].as<std::string>());
  if (vm.count("max-outer"))
    o.max_outer = static_cast<std::size_t>(
        parse_unsigned("max-outer", vm["max-outer"].as<std::string>(), 1, 1000000000ull));
  if (vm.count("min-flip-gain"))
    o.min_flip_gain = parse_nonnegative("min-flip-gain", vm["min-flip-gain"].as<std::string>());
  if (vm.count("max-iterations"))
    o.max_iterations = static_cast<int>(
        parse_unsigned("max-iterations", vm["max-iterations"].as<std::string>(), 1,
                       static_cast<unsigned long long>(std::numeric_limits<int>::max())));
  if (vm.count("tolerance"))
    o.tolerance = parse_nonnegative("tolerance", vm["tolerance"].as<std::string>());
  if (!o.flips)
    for (const char* name :
         {"order", "seed", "flip-every", "first-flip-decrease", "max-outer", "min-flip-gain"})
      if (vm.count(name)) o.ignored.push_back(std::string("--") + name);
  o.compare_baseline = vm.count("compare-baseline") > 0;
  if (vm.count("injective") && vm.count("no-injective"))
    throw Usage_error{"--injective and --no-injective exclude each other"};
  if (vm.count("injective") || vm.count("no-injective")) {
    o.injective = vm.count("injective") ? 1 : 0;
    if (o.energy != Energy_kind::ARAP)
      o.ignored_by_energy.push_back(vm.count("injective") ? "--injective" : "--no-injective");
  }
  if (vm.count("cut")) {
    const std::string c = vm["cut"].as<std::string>();
    if (c != "auto" && c != "none")
      throw Usage_error{"--cut expects 'auto' or 'none', got '" + c + "'"};
    o.cut = c == "auto";
  }
  if (vm.count("seams")) o.seams_path = vm["seams"].as<std::string>();
  if (vm.count("uv-scale")) {
    const std::string u = vm["uv-scale"].as<std::string>();
    if (u != "fit" && u != "raw")
      throw Usage_error{"--uv-scale expects 'fit' or 'raw', got '" + u + "'"};
    o.fit_unit_square = u == "fit";
  }
  if (!o.cut && !o.seams_path.empty())
    throw Usage_error{"--seams and --cut none exclude each other"};
  o.allow_degenerate = vm.count("allow-degenerate") > 0;
  o.mollify = vm.count("no-mollify") == 0;
  o.strict = vm.count("strict") > 0;
  o.repair = vm.count("repair") > 0;
  if (o.strict && o.repair) throw Usage_error{"--strict and --repair exclude each other"};
  o.quiet = vm.count("quiet") > 0;
  if (vm.count("time-limit"))
    o.time_limit = parse_nonnegative("time-limit", vm["time-limit"].as<std::string>());
  if (vm.count("threads"))
    o.threads =
        static_cast<int>(parse_unsigned("threads", vm["threads"].as<std::string>(), 0, 65536));
  if (vm.count("blas-threads"))
    o.blas_threads = static_cast<int>(
        parse_unsigned("blas-threads", vm["blas-threads"].as<std::string>(), 0, 65536));
  return o;
}

// ---------------------------------------------------------------- progress and signals

// Set by SIGINT / SIGTERM, read by the progress callback: the run then stops
// as with a time limit. A second signal exits at once.
std::atomic<int> g_stop_signal(0);
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler needs a lock-free atomic");

extern "C" void on_stop_signal(int sig) {
  if (g_stop_signal.exchange(sig) != 0) _exit(128 + sig); // (async-signal-safe)
}

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// The progress callback of the tool: prints nothing during the first second
// of the run, then the phase, chart, outer iteration, energy, flips and
// time, as one line rewritten in place (carriage return) when stderr is a
// terminal, else as plain lines at most once a second. Returns false
// (stop) once a signal arrived.
class Progress_printer {
 public:
  Progress_printer(bool quiet, Clock::time_point start)
      : m_quiet(quiet), m_tty(isatty(STDERR_FILENO) != 0), m_start(start) {}
  ~Progress_printer() { end_line(); }

  bool operator()(const IP::Progress& p) {
    if (!m_quiet) print(p);
    return g_stop_signal.load() == 0;
  }
  // Ends the updating line, before other output to stderr or stdout.
  void end_line() {
    if (m_open) std::fputc('\n', stderr);
    m_open = false;
  }

 private:
  void print(const IP::Progress& p) {
    const double t = seconds_since(m_start);
    if (t < 1.0 || t - m_last < (m_tty ? 0.1 : 1.0)) return;
    m_last = t;
    char line[256];
    int n = std::snprintf(line, sizeof line, "progress: %s", IP::progress_phase_name(p.phase));
    auto add = [&](const char* fmt, auto... x) {
      if (n >= 0 && n < int(sizeof line)) n += std::snprintf(line + n, sizeof line - n, fmt, x...);
    };
    if (p.charts > 1) add(", chart %zu of %zu", p.chart + 1, p.charts);
    add(", outer iteration %zu", p.outer_iteration + 1);
    if (p.phase == IP::Progress_phase::Optimization) add(" (inner %d)", p.inner_iteration);
    if (std::isfinite(p.energy)) add(", energy %.10g", p.energy);
    add(", %zu flips, %.1f s", p.flips, t);
    if (m_tty) {
      std::fprintf(stderr, "\r%s\033[K", line);
      m_open = true;
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
  }

  bool m_quiet, m_tty;
  Clock::time_point m_start;
  double m_last = -1e300;
  bool m_open = false;
};

// The stop reason of stats.json: a signal shows as "interrupted".
std::string stop_reason_word(IP::Stop_reason r) {
  if (r == IP::Stop_reason::Time_limit) return "time limit";
  return g_stop_signal.load() != 0 ? "interrupted" : IP::stop_reason_name(r);
}

// Removes what an earlier run left in DIR (nothing if DIR does not exist).
bool remove_stale_outputs(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return true;
  std::string error;
  if (IP::IO::remove_outputs(dir, error)) return true;
  std::cerr << "error: " << error << "\n";
  return false;
}

// ---------------------------------------------------------------- running

struct Phase_seconds {
  double load = 0, validation = 0, setup = 0;
};

struct Run_context {
  const Cli_options& cli;
  const Mesh& mesh;
  const std::vector<std::array<double, 3>>& normals; ///< the file's, by vertex (or empty)
  const Triangulation& input;
  const IP::Validation_result& validation;
  Phase_seconds seconds;
  Clock::time_point start;
};

std::string file_name_of(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

// --injective / --no-injective, else the default: injective for ARAP (its
// energy is within 1% of the unconstrained one on most of the corpus, see
// benchmark/README.md, "Injective ARAP"). The other energies have no
// injective mode: symmetric Dirichlet is injective by its barrier.
bool injective_mode(const Cli_options& cli) {
  if (cli.energy != Energy_kind::ARAP) return false;
  return cli.injective != 0;
}

IP::Parameterization_options make_options(const Cli_options& cli) {
  IP::Parameterization_options o;
  o.set_flips(cli.flips);
  if (cli.init_given) o.set_initial_triangulation(cli.init); // also turns the shortcut off
  o.set_flip_order(cli.order).set_seed(cli.seed).set_flip_every(cli.flip_every);
  if (cli.warm_flip_every >= 0)
    o.set_warm_flip_every(static_cast<std::size_t>(cli.warm_flip_every));
  o.set_first_flip_decrease(cli.first_flip_decrease);
  o.set_max_outer_iterations(cli.max_outer);
  o.set_min_relative_flip_gain(cli.min_flip_gain);
  o.optimizer.max_iterations = cli.max_iterations;
  o.optimizer.injective = injective_mode(cli);
  o.optimizer.relative_energy_tolerance = cli.tolerance;
  o.optimizer.threads = cli.threads;
  o.optimizer.blas_threads = cli.blas_threads;
  o.validation.allow_degenerate_faces = cli.allow_degenerate;
  o.validation.strict = cli.strict;
  o.set_mollify(cli.mollify);
  o.validate_input = false; // validated once by the tool, timed separately
  o.set_common_subdivision(true).set_compare_baseline(cli.compare_baseline);
  return o;
}

std::string format_number(double x) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(10);
  os << x;
  return os.str();
}

IP::IO::Run_information run_information(const Run_context& ctx) {
  IP::IO::Run_information info;
  info.input_path = ctx.cli.mesh_path;
  info.notices = ctx.validation.notices;
  info.vertices = ctx.input.number_of_vertices();
  info.edges = ctx.input.number_of_edges();
  info.faces = ctx.input.number_of_faces();
  info.surface_area = ctx.input.total_area();
  info.seconds_load = ctx.seconds.load;
  info.seconds_validation = ctx.seconds.validation;
  info.seconds_setup = ctx.seconds.setup;
  return info;
}

// One line of what was done, for a person.
void print_summary(const Cli_options& cli, const Result& res, const IP::IO::Export_report& rep,
                   double seconds_total) {
  std::ostringstream os;
  os << file_name_of(cli.mesh_path) << " (" << res.input_triangulation->number_of_vertices()
     << " vertices, " << res.input_triangulation->number_of_faces()
     << " faces): " << res.energy_name << " energy " << format_number(res.energy);
  if (res.energy_divided_by_uv_area)
    os << " (raw " << format_number(res.raw_energy) << ", divided by the UV area "
       << format_number(res.uv_area) << ")";
  if (res.options.alternation.flips)
    os << " after " << res.alternation.iterations.size() << " outer iteration(s) with "
       << res.alternation.total_flips << " flip(s)"
       << (res.alternation.hit_max_outer ? " (stopped by --max-outer)" : "")
       << (res.alternation.stopped_by_flip_gain
               ? " (the last pass gained less than --min-flip-gain)"
               : "");
  else
    os << " with positions only";
  if (res.alternation.initial_delaunay.flips > 0)
    os << ", starting from the planar intrinsic Delaunay triangulation ("
       << res.alternation.initial_delaunay.flips << " flip(s))";
  os << ", " << res.position_iterations << " position iteration(s); " << res.inverted_triangles
     << " inverted UV triangle(s); " << format_number(res.seconds_total) << " s (positions "
     << format_number(res.seconds_positions) << " s, flips " << format_number(res.seconds_flips)
     << " s), " << format_number(seconds_total) << " s in all.";
  if (res.baseline && res.baseline->ok())
    os << " Positions-only baseline: " << format_number(res.baseline->energy) << " in "
       << format_number(res.baseline->seconds_total) << " s, so relative energy "
       << format_number(res.energy / res.baseline->energy) << " and relative time "
       << format_number(res.baseline->seconds_total > 0
                            ? res.seconds_total / res.baseline->seconds_total
                            : std::numeric_limits<double>::quiet_NaN())
       << ".";
  os << " Wrote " << cli.output_dir << "/{";
  for (std::size_t i = 0; i < rep.files.size(); ++i)
    os << (i ? "," : "") << rep.files[i];
  os << (rep.files.empty() ? "" : ",") << "stats.json}";
  if (rep.triangulation_changed && !rep.uv_obj_is_common_subdivision) {
    os << "; uv.obj is the input triangulation with the intrinsic UVs (energy "
       << format_number(rep.uv_obj_energy.reported) << "), not the common subdivision";
    // (intrinsic.obj is not written when a length cannot be stored: say so, not the opposite)
    if (std::find(rep.files.begin(), rep.files.end(), "intrinsic.obj") != rep.files.end())
      os << ": intrinsic.obj holds the result";
    else
      os << ", and no file holds the exact result";
  }
  os << ".";
  std::cout << os.str() << std::endl;
}

// The progress callback and the time limit (counted from the start of the
// run: what is left of it) of the tool's options.
void set_progress_and_time_limit(const Cli_options& cli, Clock::time_point start,
                                 Progress_printer& printer, IP::Parameterization_options& o) {
  o.set_progress([&printer](const IP::Progress& p) { return printer(p); });
  if (cli.time_limit > 0) o.set_time_limit((std::max)(cli.time_limit - seconds_since(start), 1e-9));
}

// stats.json with status "running", before the optimization.
bool write_running_stats(const Cli_options& cli) {
  IP::IO::Run_information info;
  info.input_path = cli.mesh_path;
  std::string error;
  if (IP::IO::write_text_file((std::filesystem::path(cli.output_dir) / "stats.json").string(),
                              IP::IO::running_stats_json(info), error))
    return true;
  std::cerr << "error: " << error << "\n";
  return false;
}

template <class Energy>
int run(Run_context& ctx) {
  const Cli_options& cli = ctx.cli;
  IP::Parameterization_options opt = make_options(cli);
  Progress_printer printer(cli.quiet, ctx.start);
  set_progress_and_time_limit(cli, ctx.start, printer, opt);
  if (!write_running_stats(cli)) return EXIT_BAD_INPUT;
  Triangulation tr = ctx.input;
  const Result res = IP::parameterize(tr, Energy(), IP::UV_map(), opt);
  printer.end_line();
  IP::IO::Run_information info = run_information(ctx);
  if (res.mollified && res.mollification_delta > 0 && !cli.quiet)
    std::cerr << "note: intrinsic mollification: added delta = "
              << format_number(res.mollification_delta) << " to every edge length (margin "
              << format_number(res.mollification_margin) << " = "
              << format_number(opt.mollification_margin)
              << " x the mean edge length); energies are of the mollified metric (--no-mollify "
                 "refuses degenerate input instead)\n";
  const std::string stats_path = (std::filesystem::path(cli.output_dir) / "stats.json").string();
  std::string error;
  if (res.code == IP::Error_code::OPTIMIZER_FAILED || !res.triangulation) {
    // (an option the library refuses is a usage error; the argument parser
    // checks the same ranges, so this is a safety net)
    const bool bad_option = res.code == IP::Error_code::INVALID_OPTION;
    if (bad_option)
      std::cerr << "error: invalid option: " << res.message << "\n";
    else
      std::cerr << "error: " << Energy::name() << " optimization failed: " << res.message << "\n";
    info.seconds_total = seconds_since(ctx.start);
    info.status = IP::IO::stats_status(res, nullptr, info.message);
    if (!IP::IO::write_text_file(stats_path, IP::IO::stats_json(res, info), error))
      std::cerr << "error: " << error << "\n";
    return bad_option ? EXIT_USAGE : EXIT_BAD_INPUT;
  }

  const auto t_export = Clock::now();
  IP::IO::Export_options export_options;
  export_options.fit_unit_square = cli.fit_unit_square;
  export_options.input_normals = ctx.normals;
  const IP::IO::Export_report rep =
      IP::IO::write_parameterization(cli.output_dir, res, export_options);
  info.seconds_export = seconds_since(t_export);
  info.seconds_total = seconds_since(ctx.start);
  info.status = IP::IO::stats_status(res, &rep, info.message);
  if (res.stopped()) {
    info.stop_reason = stop_reason_word(res.stop_reason);
    std::cerr << "stopped (" << info.stop_reason << ") after " << res.alternation.iterations.size()
              << " outer iteration(s) and " << res.position_iterations
              << " position iteration(s): the best result so far is written, not converged\n";
  }

  if (res.code == IP::Error_code::INVERTED_RESULT)
    std::cerr << "error: the " << Energy::name() << " result has " << res.message
              << " (the energy is a barrier against inversion)\n";
  if (cli.compare_baseline && (!res.baseline || !res.baseline->ok()))
    std::cerr << "error: the positions-only baseline failed: "
              << (res.baseline ? res.baseline->message : std::string()) << "\n";
  if (!cli.quiet)
    for (const std::string& w : rep.warnings)
      std::cerr << "warning: " << w << "\n";
  if (!rep.ok) std::cerr << "error: " << rep.message << "\n";
  if (!IP::IO::write_text_file(stats_path, IP::IO::stats_json(res, info, &rep), error)) {
    std::cerr << "error: " << error << "\n";
    return EXIT_BAD_INPUT;
  }
  if (!cli.quiet) print_summary(cli, res, rep, info.seconds_total);
  if (info.status == "stopped") return EXIT_STOPPED;
  return info.status == "ok" ? EXIT_SUCCESS : EXIT_BAD_INPUT;
}

// ---------------------------------------------------------------- atlas mode

void print_input_error(const std::string& path, const char* code, const std::string& message);

bool is_topology_failure(IP::Validation_code c) {
  return c == IP::Validation_code::MULTIPLE_COMPONENTS || c == IP::Validation_code::NO_BOUNDARY ||
         c == IP::Validation_code::MULTIPLE_BOUNDARIES || c == IP::Validation_code::NONZERO_GENUS;
}

struct Atlas_context {
  const Cli_options& cli;
  const Mesh& mesh;
  const std::vector<std::array<double, 3>>& normals; ///< the file's, by vertex (or empty)
  const IP::Validation_result& validation;
  Clock::time_point start;
  double seconds_load, seconds_validation;
};

// The seam edges of FILE: a CGAL selection file (its third line holds the
// edges as vertex index pairs) or one "i j" pair per line; false with a
// message naming the line or the pair that is not an edge of `mesh`.
bool read_seams(const std::string& path, const Mesh& mesh, std::vector<bool>& seams,
                std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open the seams file '" + path + "'";
    return false;
  }
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  auto numbers = [](const std::string& line, std::vector<long long>& out) {
    std::istringstream is(line);
    out.clear();
    long long x = 0;
    while (is >> x)
      out.push_back(x);
    return is.eof();
  };
  std::vector<long long> values, all;
  // CGAL's selection format: vertices, faces, then edges (several numbers a line)
  bool selection = lines.size() >= 3;
  for (std::size_t i = 0; i < lines.size() && selection; ++i)
    if (!numbers(lines[i], values) || (i >= 3 && !values.empty())) selection = false;
  if (selection && (!numbers(lines[2], values) || values.size() % 2 != 0)) selection = false;
  if (selection && !(values.size() > 2 || lines[0].find_first_not_of(" \t\r") == std::string::npos))
    selection = false;
  seams.assign(mesh.number_of_edges(), false);
  auto add = [&](long long a, long long b, const std::string& where) {
    std::string why;
    if (IP::add_seam(mesh, a, b, seams, why)) return true;
    error = path + ": " + where + ": " + why;
    return false;
  };
  if (selection) {
    numbers(lines[2], values);
    for (std::size_t i = 0; i + 1 < values.size(); i += 2)
      if (!add(values[i], values[i + 1], "line 3, pair " + std::to_string(i / 2 + 1))) return false;
    return true;
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!numbers(lines[i], values)) {
      error = path + ": line " + std::to_string(i + 1) + ": expected two vertex indices";
      return false;
    }
    if (values.empty()) continue;
    if (values.size() != 2) {
      error = path + ": line " + std::to_string(i + 1) + ": expected two vertex indices, got " +
              std::to_string(values.size()) + " numbers";
      return false;
    }
    if (!add(values[0], values[1], "line " + std::to_string(i + 1))) return false;
  }
  return true;
}

// A mesh that is not a disk (or --seams): cut into disk charts, each
// parameterized, packed into [0,1]^2, written as one uv.obj with stats.json.
template <class Energy>
int run_atlas(const Atlas_context& ctx) {
  const Cli_options& cli = ctx.cli;
  IP::Atlas_options options;
  options.parameterization = make_options(cli);
  options.parameterization.set_compare_baseline(false);
  options.fit_unit_square = cli.fit_unit_square;
  Progress_printer printer(cli.quiet, ctx.start);
  set_progress_and_time_limit(cli, ctx.start, printer, options.parameterization);
  std::vector<bool> seams;
  if (!cli.seams_path.empty()) {
    std::string error;
    if (!read_seams(cli.seams_path, ctx.mesh, seams, error)) {
      std::cerr << "error: " << error << "\n";
      return EXIT_BAD_INPUT;
    }
  }
  std::error_code ec;
  const bool created = !std::filesystem::exists(cli.output_dir, ec);
  std::filesystem::create_directories(cli.output_dir, ec);
  if (ec || !std::filesystem::is_directory(cli.output_dir)) {
    std::cerr << "error: cannot create the output directory '" << cli.output_dir << "'\n";
    return EXIT_BAD_INPUT;
  }
  if (!write_running_stats(cli)) return EXIT_BAD_INPUT;
  const auto atlas = IP::parameterize_atlas(ctx.mesh, Energy(), options,
                                            cli.seams_path.empty() ? nullptr : &seams);
  printer.end_line();
  if (atlas.charts.empty() || atlas.failed_charts() == atlas.charts.size()) {
    // refused (seams that leave a non-disk) or every chart failed: nothing
    // written (the "running" stats.json removed)
    std::string ignored;
    IP::IO::remove_outputs(cli.output_dir, ignored);
    if (created) std::filesystem::remove(cli.output_dir, ec); // (only if empty)
    print_input_error(cli.mesh_path, "ATLAS", atlas.message);
    return EXIT_BAD_INPUT;
  }
  const auto t = Clock::now();
  std::string error;
  IP::IO::Export_options export_options;
  export_options.input_normals = ctx.normals;
  const IP::IO::Export_report rep = IP::IO::write_atlas(cli.output_dir, atlas, export_options);
  const bool written = rep.ok;
  if (!written) error = rep.message;
  const double seconds_export = seconds_since(t);
  if (!cli.quiet)
    for (const std::string& w : rep.warnings)
      std::cerr << "warning: " << w << "\n";
  std::string status = "ok", message;
  int code = EXIT_SUCCESS;
  if (!written) {
    status = "export_failed";
    message = error;
    code = EXIT_BAD_INPUT;
    std::cerr << "error: " << error << "\n";
  } else if (atlas.stop_reason != IP::Stop_reason::None) {
    status = "stopped";
    message = "stopped before convergence; the best result so far was written" +
              (atlas.ok ? std::string() : " (" + atlas.message + ")");
    code = EXIT_STOPPED;
    std::cerr << "stopped (" << stop_reason_word(atlas.stop_reason) << "): " << message << "\n";
  } else if (!atlas.ok) {
    status = "partial";
    message = atlas.message;
    code = EXIT_PARTIAL;
    std::cerr << "error: " << atlas.failed_charts() << " of " << atlas.charts.size()
              << " charts failed (" << atlas.message << "); the others were written\n";
  }
  std::size_t inverted = 0;
  for (const auto& c : atlas.charts)
    inverted += c.packed ? c.result.inverted_triangles : 0;
  if (inverted > 0 && !cli.quiet)
    std::cerr << "warning: " << inverted << " inverted UV triangle(s) in the atlas\n";
  IP::IO::Run_information info;
  info.input_path = cli.mesh_path;
  info.notices = ctx.validation.notices;
  info.vertices = ctx.mesh.number_of_vertices();
  info.edges = ctx.mesh.number_of_edges();
  info.faces = ctx.mesh.number_of_faces();
  info.seconds_load = ctx.seconds_load;
  info.seconds_validation = ctx.seconds_validation;
  info.seconds_export = seconds_export;
  info.seconds_total = seconds_since(ctx.start);
  info.status = status;
  info.message = message;
  if (status == "stopped") info.stop_reason = stop_reason_word(atlas.stop_reason);
  if (!IP::IO::write_text_file((std::filesystem::path(cli.output_dir) / "stats.json").string(),
                               IP::IO::atlas_stats_json(atlas, Energy::name(),
                                                        Energy::report_divided_by_uv_area, info,
                                                        cli.seams_path, &rep),
                               error)) {
    std::cerr << "error: " << error << "\n";
    return EXIT_BAD_INPUT;
  }
  if (!cli.quiet) {
    std::cout << file_name_of(cli.mesh_path) << " (" << ctx.mesh.number_of_faces() << " faces, "
              << atlas.components.size() << " component(s):";
    for (const IP::Component_topology& t : atlas.components)
      std::cout << " " << t.description() << ";";
    std::cout << " " << atlas.seam_edges << " seam edges): " << atlas.charts.size() << " chart(s), "
              << atlas.failed_charts() << " failed; " << Energy::name() << " energies";
    for (const auto& c : atlas.charts)
      std::cout << " " << format_number(c.result.energy) << " (" << c.result.alternation.total_flips
                << " flips)";
    std::cout << ". Wrote " << cli.output_dir << "/{";
    for (const std::string& f : rep.files)
      std::cout << f << ",";
    std::cout << "stats.json}." << std::endl;
  }
  return code;
}

// f(energy) with the energy object of `kind`.
template <class F>
int with_energy(Energy_kind kind, F&& f) {
  switch (kind) {
  case Energy_kind::Harmonic:
    return f(IP::Harmonic_energy());
  case Energy_kind::Conformal:
    return f(IP::Conformal_energy());
  case Energy_kind::Symmetric_Dirichlet:
    return f(IP::Symmetric_Dirichlet_energy());
  case Energy_kind::ARAP:
    return f(IP::ARAP_energy());
  }
  return EXIT_USAGE;
}

// "error: PATH: CODE: message", without repeating PATH when the message names it.
void print_input_error(const std::string& path, const char* code, const std::string& message) {
  std::cerr << "error: ";
  if (message.find(path) == std::string::npos) std::cerr << path << ": ";
  std::cerr << code << ": " << message << "\n";
}

} // namespace

// One job per process: freed memory is kept for reuse. optcuts_bimba_f10000,
// task-clock of one run (3 runs each): harmonic 191-194 -> 172-174 ms, ARAP
// 367-376 -> 336-341 ms, symmetric Dirichlet 921-964 -> 871-929 ms, with
// 1500-2300 fewer page faults.
int main(int argc, char** argv) {
  ip_tools::keep_freed_memory();
  Cli_options cli;
  try {
    bool help = false;
    cli = parse_command_line(argc, argv, help);
    if (help) {
      print_help(std::cout);
      return EXIT_SUCCESS;
    }
  } catch (const Usage_error& e) {
    std::cerr << "intrinsic_parameterize: " << e.message << "\n"
              << "Try 'intrinsic_parameterize --help'.\n";
    return EXIT_USAGE;
  }
  install_stop_signals();

  try {
    const Clock::time_point start = Clock::now();
    // a failed or stopped run must not leave another run's outputs beside it
    if (!remove_stale_outputs(cli.output_dir)) return EXIT_BAD_INPUT;
    IP::Validation_options vopt;
    vopt.allow_degenerate_faces = cli.allow_degenerate || cli.mollify; // mollify repairs them
    vopt.strict = cli.strict;
    vopt.repair = cli.repair;
    // with --cut auto any orientable 2-manifold mesh is read; disks go on below
    IP::Validation_options read_options = vopt;
    read_options.require_disk = !cli.cut;

    Mesh mesh;
    auto t = Clock::now();
    std::vector<std::size_t> file_vertex;
    IP::Validation_result vr = IP::read_disk_mesh(cli.mesh_path, mesh, read_options, &file_vertex);
    // what --no-mollify refuses is parameterized without it
    // (the exact geometric tests: not a face that repeats a vertex, also DEGENERATE_FACE)
    auto mollify_hint = [&cli](const IP::Validation_result& r) {
      const bool repairable = r.code == IP::Validation_code::ZERO_LENGTH_EDGE ||
                              (r.code == IP::Validation_code::DEGENERATE_FACE &&
                               r.message.find("has zero area") != std::string::npos);
      return std::string(repairable && !cli.mollify
                             ? " (without --no-mollify it would be parameterized on the "
                               "intrinsically mollified metric)"
                             : "");
    };
    if (!vr.ok()) {
      print_input_error(cli.mesh_path, IP::validation_code_name(vr.code),
                        vr.message + mollify_hint(vr));
      return EXIT_BAD_INPUT;
    }
    // the file's own vertex normals for uv.obj (not after --repair, which
    // may merge and split vertices)
    std::vector<std::array<double, 3>> normals;
    if (!cli.repair) {
      const std::vector<std::array<double, 3>> by_file = IP::IO::read_vertex_normals(cli.mesh_path);
      std::size_t given = 0;
      if (!by_file.empty() && file_vertex.size() == mesh.number_of_vertices()) {
        normals.resize(mesh.number_of_vertices(), by_file.front());
        for (std::size_t v = 0; v < normals.size(); ++v) {
          normals[v] = file_vertex[v] < by_file.size() ? by_file[file_vertex[v]]
                                                       : IP::IO::internal::no_normal();
          given += std::isfinite(normals[v][0]) ? 1 : 0;
        }
        vr.notices.push_back("uv.obj uses the file's own normals (" + std::to_string(given) +
                             " of " + std::to_string(normals.size()) +
                             " vertices; angle-weighted normals for the others)");
      }
    }
    const double t_load = seconds_since(t);
    if (cli.mollify && !cli.allow_degenerate)
      for (std::string& n : vr.notices) { // (accepted because mollification repairs them)
        const std::string from = "accepted (allow_degenerate_faces): ";
        if (n.compare(0, from.size(), from) == 0)
          n = "accepted for intrinsic mollification: " + n.substr(from.size());
      }
    if (!cli.quiet) {
      for (const std::string& n : cli.ignored)
        std::cerr << "note: " << n << " has no effect with --no-flips\n";
      for (const std::string& n : cli.ignored_by_energy)
        std::cerr << "note: " << n << " only applies to --energy arap\n";
      for (const std::string& n : vr.notices)
        std::cerr << "note: " << n << "\n";
    }

    // The check parameterize() would run on a mesh, run once here and timed.
    t = Clock::now();
    const IP::Validation_result check = IP::validate_disk_triangle_mesh(mesh, vopt);
    const double t_validation = seconds_since(t);
    if (cli.cut && (!cli.seams_path.empty() || is_topology_failure(check.code))) {
      const Atlas_context actx{cli, mesh, normals, vr, start, t_load, t_validation};
      return with_energy(cli.energy,
                         [&](auto energy) { return run_atlas<decltype(energy)>(actx); });
    }
    if (!check.ok()) {
      print_input_error(cli.mesh_path, IP::validation_code_name(check.code),
                        check.message + mollify_hint(check));
      return EXIT_BAD_INPUT;
    }

    t = Clock::now();
    const Triangulation input(mesh);
    const double t_setup = seconds_since(t);
    if (!input.is_valid()) {
      print_input_error(cli.mesh_path, "INVALID_TRIANGULATION", input.error());
      return EXIT_BAD_INPUT;
    }

    std::error_code ec;
    std::filesystem::create_directories(cli.output_dir, ec);
    if (ec || !std::filesystem::is_directory(cli.output_dir)) {
      std::cerr << "error: cannot create the output directory '" << cli.output_dir << "'"
                << (ec ? ": " + ec.message() : std::string()) << "\n";
      return EXIT_BAD_INPUT;
    }

    Run_context ctx{cli, mesh, normals, input, vr, Phase_seconds(), start};
    ctx.seconds.load = t_load;
    ctx.seconds.validation = t_validation;
    ctx.seconds.setup = t_setup;
    return with_energy(cli.energy, [&](auto energy) { return run<decltype(energy)>(ctx); });
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return EXIT_BAD_INPUT;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return EXIT_BAD_INPUT;
  }
}
