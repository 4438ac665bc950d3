// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// intrinsic_parameterization._core: the Python binding of the package, over
// its public C++ API only. Arrays are copied into a CGAL::Surface_mesh with
// disk_mesh_from_soup() (the checks and messages of read_disk_mesh()), the
// run is the command-line tool's (same option mapping, same
// parameterize(Intrinsic_triangulation&, ...) call), and it runs on a worker
// thread while the calling thread, without the GIL, polls for signals and
// progress every 100 ms. Stopping (Ctrl-C, a raising progress callback,
// time_limit) goes through the library's progress callback and time limit
// (Parameterization_options::progress, time_limit_seconds): the run stops at
// its next check with the best result so far (see stop_granularity below).

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/IO/write_atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/IO/write_stats_json.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;
namespace IP = CGAL::Intrinsic_parameterization;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef IP::Intrinsic_triangulation<> Triangulation;
typedef IP::Parameterization_result<> Result;
typedef CGAL::Simple_cartesian<double>::Point_3 Soup_point;
typedef std::chrono::steady_clock Clock;
typedef std::vector<std::array<std::int64_t, 3>> Face_array;

const char* const stop_granularity =
    "Stopping (Ctrl-C, a raising progress callback, time_limit) takes effect at the "
    "library's next progress check: after each Newton (symmetric_dirichlet) or "
    "local-global (arap) iteration, each conformal refinement solve, each flip pass. "
    "A single linear solve (harmonic), a flip pass, the initial Delaunay flips and the "
    "common subdivision are not interruptible; when the run has not stopped 1 s after a "
    "Ctrl-C or a raising callback, it is abandoned on its worker thread (which finishes "
    "in the background and frees its data) and the exception is raised anyway. "
    "time_limit returns the best result so far, with status 'stopped'. Runs are "
    "deterministic only without a time limit.";

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// ---------------------------------------------------------------- arrays

std::string shape_string(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array as_array(const py::handle& obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(std::string(name) + " must be an array-like of numbers");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(std::string(name) + " must have shape (" + (name[0] == 'V' ? "n" : "m") +
                          ", 3), got " + shape_string(a));
  return a;
}

// V: any real dtype and layout, copied as doubles.
std::vector<Soup_point> points_from(const py::handle& obj) {
  py::array a = as_array(obj, "V");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error("V must have a float or integer dtype, got " +
                         std::string(py::str(a.dtype())));
  auto d = py::array_t<double, py::array::forcecast>::ensure(a);
  auto r = d.unchecked<2>();
  std::vector<Soup_point> points;
  points.reserve(static_cast<std::size_t>(r.shape(0)));
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
    points.emplace_back(r(i, 0), r(i, 1), r(i, 2));
  return points;
}

// F: any integer dtype, or a float dtype holding integers; negative indices refused here (the
// library names indices past the end).
Face_array faces_from(const py::handle& obj) {
  py::array a = as_array(obj, "F");
  const char kind = a.dtype().kind();
  Face_array faces(static_cast<std::size_t>(a.shape(0)));
  auto bad = [&](std::size_t f, const std::string& what) {
    throw py::value_error("face " + std::to_string(f) + " of F " + what);
  };
  if (kind == 'u') {
    auto r = py::array_t<std::uint64_t, py::array::forcecast>::ensure(a).unchecked<2>();
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t i = r(py::ssize_t(f), k);
        if (i > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
          bad(f, "has the index " + std::to_string(i) + ", beyond any vertex");
        faces[f][std::size_t(k)] = std::int64_t(i);
      }
  } else if (kind == 'i') {
    auto r = py::array_t<std::int64_t, py::array::forcecast>::ensure(a).unchecked<2>();
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int k = 0; k < 3; ++k)
        faces[f][std::size_t(k)] = r(py::ssize_t(f), k);
  } else if (kind == 'f') {
    auto r = py::array_t<double, py::array::forcecast>::ensure(a).unchecked<2>();
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const double x = r(py::ssize_t(f), k);
        if (!(x == std::floor(x)) || std::abs(x) > 9e15)
          bad(f, "has the non-integer index " + std::string(py::str(py::float_(x))));
        faces[f][std::size_t(k)] = std::int64_t(x);
      }
  } else {
    throw py::type_error("F must have an integer dtype, got " + std::string(py::str(a.dtype())));
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::int64_t i : faces[f])
      if (i < 0)
        bad(f, "(vertices " + std::to_string(faces[f][0]) + " " + std::to_string(faces[f][1]) +
                   " " + std::to_string(faces[f][2]) + ") has the negative index " +
                   std::to_string(i) + "; vertex indices are 0-based");
  return faces;
}

template <class T>
py::array_t<T> new_array(std::size_t rows, std::size_t cols) {
  if (cols == 0) return py::array_t<T>({py::ssize_t(rows)});
  return py::array_t<T>({py::ssize_t(rows), py::ssize_t(cols)});
}

template <class M>
py::array_t<double> vertex_array(const M& mesh) {
  auto out = new_array<double>(mesh.number_of_vertices(), 3);
  auto w = out.template mutable_unchecked<2>();
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    w(v.idx(), 0) = p.x();
    w(v.idx(), 1) = p.y();
    w(v.idx(), 2) = p.z();
  }
  return out;
}

template <class M>
py::array_t<std::int64_t> face_array(const M& mesh) {
  auto out = new_array<std::int64_t>(mesh.number_of_faces(), 3);
  auto w = out.template mutable_unchecked<2>();
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) w(f.idx(), k++) = v.idx();
  }
  return out;
}

IP::Validation_options validation_options(bool strict, bool allow_degenerate) {
  IP::Validation_options o;
  o.strict = strict;
  o.allow_degenerate_faces = allow_degenerate;
  return o;
}

// ---------------------------------------------------------------- read_mesh

py::tuple read_mesh(const std::string& path, bool return_index, bool strict, bool allow_degenerate,
                    bool require_disk) {
  Mesh mesh;
  std::vector<std::size_t> file_vertex;
  IP::Validation_result r;
  IP::Validation_options o = validation_options(strict, allow_degenerate);
  o.require_disk = require_disk;
  {
    py::gil_scoped_release release;
    r = IP::read_disk_mesh(path, mesh, o, &file_vertex);
  }
  if (!r.ok()) throw py::value_error(r.message);
  py::array_t<double> V = vertex_array(mesh);
  py::array_t<std::int64_t> F = face_array(mesh);
  if (!return_index) return py::make_tuple(V, F);
  auto index = new_array<std::int64_t>(file_vertex.size(), 0);
  auto w = index.mutable_unchecked<1>();
  for (std::size_t i = 0; i < file_vertex.size(); ++i)
    w(py::ssize_t(i)) = std::int64_t(file_vertex[i]);
  return py::make_tuple(V, F, index);
}

// ---------------------------------------------------------------- progress and stop

// What the worker's run last reported through the library's progress
// callback (`Parameterization_options::progress`), for the calling thread;
// `stop` makes the callback ask the run to stop (it then ends at its next
// check with the best result so far).
class Progress_state {
 public:
  std::atomic<bool> stop{false};

  struct Snapshot {
    IP::Progress progress;
    std::size_t iterations = 0, steps = 0; // optimizer iterations, outer iterations
    std::string message;
  };
  Snapshot snapshot(bool& changed) {
    std::lock_guard<std::mutex> lock(m_mutex);
    changed = m_changed;
    m_changed = false;
    return m_snapshot;
  }
  // The callback (called on the worker thread).
  bool report(const IP::Progress& p) {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      if (p.phase == IP::Progress_phase::Optimization) ++m_snapshot.iterations;
      if (p.phase == IP::Progress_phase::Flips) ++m_snapshot.steps;
      m_snapshot.progress = p;
      m_snapshot.message = std::string(IP::progress_phase_name(p.phase)) + ", outer iteration " +
                           std::to_string(p.outer_iteration + 1) + ", energy " +
                           std::to_string(p.energy) + ", " + std::to_string(p.flips) + " flips";
      m_changed = true;
    }
    return !stop.load(std::memory_order_relaxed);
  }

 private:
  std::mutex m_mutex;
  Snapshot m_snapshot;
  bool m_changed = false;
};

// ---------------------------------------------------------------- the run

enum class Energy_kind { Harmonic, Conformal, Symmetric_Dirichlet, ARAP };

Energy_kind parse_energy(const std::string& s) {
  if (s == "harmonic" || s == "dirichlet") return Energy_kind::Harmonic;
  if (s == "conformal" || s == "lscm") return Energy_kind::Conformal;
  if (s == "symmetric_dirichlet" || s == "symmetric-dirichlet" || s == "sd")
    return Energy_kind::Symmetric_Dirichlet;
  if (s == "arap") return Energy_kind::ARAP;
  throw py::value_error("unknown energy '" + s +
                        "' (expected one of: harmonic, conformal, symmetric_dirichlet, arap)");
}

// Everything the worker thread touches; shared so that an abandoned run
// keeps it alive until it ends.
struct Run {
  std::vector<Soup_point> points;
  Face_array faces;
  Energy_kind energy = Energy_kind::Symmetric_Dirichlet;
  IP::Parameterization_options options;
  bool allow_degenerate = false;

  Progress_state progress_state;
  Result result;
  IP::IO::Run_information info;
  std::string input_error; ///< refused mesh (ValueError)
  std::string exception;   ///< a C++ exception (RuntimeError)
  double seconds_call = 0; ///< the parameterize() call alone

  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;

  template <class Energy>
  void parameterize(Triangulation& tr) {
    const auto t = Clock::now();
    result = IP::parameterize(tr, Energy(), IP::UV_map(), options);
    seconds_call = seconds_since(t);
  }

  void run() {
    try {
      const auto start = Clock::now();
      std::vector<std::vector<std::size_t>> polygons(faces.size());
      for (std::size_t f = 0; f < faces.size(); ++f)
        polygons[f].assign(faces[f].begin(), faces[f].end());
      Mesh mesh;
      info.seconds_load = seconds_since(start);
      auto t = Clock::now();
      // strict: an isolated vertex is refused (V and the UVs keep their rows)
      const IP::Validation_result v = IP::disk_mesh_from_soup(
          points, std::move(polygons), mesh, validation_options(true, allow_degenerate));
      info.seconds_validation = seconds_since(t);
      info.notices = v.notices;
      if (!v.ok()) {
        input_error = v.message;
      } else {
        t = Clock::now();
        Triangulation tr(mesh);
        info.seconds_setup = seconds_since(t);
        if (!tr.is_valid()) {
          input_error = tr.error();
        } else {
          options.set_progress([this](const IP::Progress& p) { return progress_state.report(p); });
          switch (energy) {
          case Energy_kind::Harmonic:
            parameterize<IP::Harmonic_energy>(tr);
            break;
          case Energy_kind::Conformal:
            parameterize<IP::Conformal_energy>(tr);
            break;
          case Energy_kind::Symmetric_Dirichlet:
            parameterize<IP::Symmetric_Dirichlet_energy>(tr);
            break;
          case Energy_kind::ARAP:
            parameterize<IP::ARAP_energy>(tr);
            break;
          }
          // the options as the caller gave them (no callback left behind)
          result.options.progress = nullptr;
          IP::IO::set_input_information(result, info);
        }
      }
      info.seconds_total = seconds_since(start);
    } catch (const std::exception& e) {
      exception = e.what();
    } catch (...) {
      exception = "unknown C++ exception";
    }
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    cv.notify_all();
  }

  bool wait_done(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, timeout, [this] { return done; });
  }
};

py::dict progress_info(const Progress_state::Snapshot& s, double seconds) {
  py::dict d;
  d["seconds"] = seconds;
  d["position_iterations"] = s.iterations;
  d["position_steps"] = s.steps;
  d["message"] = s.message;
  d["phase"] = IP::progress_phase_name(s.progress.phase);
  d["outer_iteration"] = s.progress.outer_iteration;
  d["inner_iteration"] = s.progress.inner_iteration;
  d["energy"] = s.progress.energy;
  d["flips"] = s.progress.flips;
  d["chart"] = s.progress.chart;
  d["charts"] = s.progress.charts;
  return d;
}

// Runs `run` on a worker thread; the calling thread waits without the GIL,
// checking for signals and reporting progress every 100 ms.
void run_on_worker(const std::shared_ptr<Run>& run, const py::object& progress) {
  std::thread worker([run] { run->run(); });
  const auto start = Clock::now();
  std::unique_ptr<py::error_already_set> error;
  for (;;) {
    bool finished;
    {
      py::gil_scoped_release release;
      finished = run->wait_done(std::chrono::milliseconds(100));
    }
    if (finished) break;
    if (PyErr_CheckSignals() != 0) {
      error = std::make_unique<py::error_already_set>();
      break;
    }
    bool changed = false;
    const Progress_state::Snapshot s = run->progress_state.snapshot(changed);
    if (!progress.is_none() && changed) {
      try {
        progress(progress_info(s, seconds_since(start)));
      } catch (py::error_already_set& e) {
        error = std::make_unique<py::error_already_set>(std::move(e));
        break;
      }
    }
  }
  if (!error) {
    worker.join();
    return;
  }
  run->progress_state.stop = true;
  bool finished;
  {
    py::gil_scoped_release release;
    finished = run->wait_done(std::chrono::milliseconds(1000));
  }
  if (finished)
    worker.join();
  else
    worker.detach(); // it owns `run` and ends at its next progress check or when done
  throw std::move(*error);
}

// ---------------------------------------------------------------- options

// A Python int in [lo, hi], or `fallback` for None.
std::size_t size_option(const py::object& o, const char* name, std::size_t lo, std::size_t hi,
                        std::size_t fallback) {
  if (o.is_none()) return fallback;
  if (!py::isinstance<py::int_>(o) || py::isinstance<py::bool_>(o))
    throw py::type_error(std::string(name) + " must be an int or None");
  const py::int_ v = o;
  if (v < py::int_(lo) || v > py::int_(hi))
    throw py::value_error(std::string(name) + " expects an integer in [" + std::to_string(lo) +
                          ", " + std::to_string(hi) + "], got " + std::string(py::str(o)));
  return v.cast<std::size_t>();
}

double real_option(const py::object& o, double fallback) {
  return o.is_none() ? fallback : o.cast<double>();
}

// The command-line tool's make_options() for the same option values.
IP::Parameterization_options
make_options(bool flips, const py::object& init, const std::string& order, const py::object& seed,
             const py::object& flip_every, const py::object& first_flip_decrease,
             const py::object& warm_flip_every, const py::object& max_outer,
             const py::object& min_flip_gain, bool compare_baseline,
             const py::object& max_iterations, const py::object& tolerance, bool allow_degenerate,
             bool common_subdivision) {
  typedef IP::Alternation_options A;
  IP::Parameterization_options o;
  o.set_flips(flips);
  if (!init.is_none()) {
    const std::string s = init.cast<std::string>();
    if (s == "input")
      o.set_initial_triangulation(IP::Initial_triangulation::Input);
    else if (s == "delaunay")
      o.set_initial_triangulation(IP::Initial_triangulation::Delaunay);
    else
      throw py::value_error("init expects 'input', 'delaunay' or None, got '" + s + "'");
  }
  if (order == "queue")
    o.set_flip_order(IP::Flip_order::Queue);
  else if (order == "greedy")
    o.set_flip_order(IP::Flip_order::Greedy);
  else if (order == "random")
    o.set_flip_order(IP::Flip_order::Random);
  else
    throw py::value_error("order expects 'queue', 'greedy' or 'random', got '" + order + "'");
  const std::size_t big = 1000000000;
  o.set_seed(unsigned(size_option(seed, "seed", 0, std::numeric_limits<unsigned>::max(), 0)));
  o.set_flip_every(size_option(flip_every, "flip_every", 0, big, A::automatic_flip_every));
  if (!warm_flip_every.is_none())
    o.set_warm_flip_every(size_option(warm_flip_every, "warm_flip_every", 0, big, 0));
  o.set_first_flip_decrease(real_option(first_flip_decrease, A::automatic_first_flip_decrease));
  o.set_max_outer_iterations(size_option(max_outer, "max_outer", 1, big, A().max_outer));
  o.set_min_relative_flip_gain(real_option(min_flip_gain, A::automatic_min_relative_flip_gain));
  o.optimizer.max_iterations = int(
      size_option(max_iterations, "max_iterations", 1, std::size_t(std::numeric_limits<int>::max()),
                  std::size_t(IP::Optimizer_options().max_iterations)));
  o.optimizer.relative_energy_tolerance =
      real_option(tolerance, IP::Optimizer_options().relative_energy_tolerance);
  o.validation.allow_degenerate_faces = allow_degenerate;
  o.validation.strict = true;
  o.validate_input = false; // validated while the mesh is built, timed separately
  o.set_common_subdivision(common_subdivision).set_compare_baseline(compare_baseline);
  return o;
}

// The command-line tool's --injective / --no-injective: None is its
// default, injective for ARAP (the only energy with the mode).
bool injective_option(const py::object& o, Energy_kind energy) {
  if (energy != Energy_kind::ARAP) return false;
  return o.is_none() ? true : o.cast<bool>();
}

// ---------------------------------------------------------------- the result

// A finished run as Python sees it: the C++ result and the input faces as given.
struct Py_result {
  std::shared_ptr<Run> run;
  const Result& res() const { return run->result; }
};

py::array_t<double> uv_array(const IP::UV_map& uv) {
  auto out = new_array<double>(uv.size(), 2);
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < uv.size(); ++i) {
    w(py::ssize_t(i), 0) = uv[i].x();
    w(py::ssize_t(i), 1) = uv[i].y();
  }
  return out;
}

py::object optional_double(bool have, double x) {
  return have ? py::object(py::float_(x)) : py::object(py::none());
}

py::dict triangulation_dict(const Triangulation& tr) {
  const auto& m = tr.mesh();
  py::dict d;
  d["faces"] = face_array(m);
  auto edges = new_array<std::int64_t>(m.number_of_edges(), 2);
  auto lengths = new_array<double>(m.number_of_edges(), 0);
  auto we = edges.mutable_unchecked<2>();
  auto wl = lengths.mutable_unchecked<1>();
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    we(e.idx(), 0) = m.source(h).idx();
    we(e.idx(), 1) = m.target(h).idx();
    wl(e.idx()) = tr.length(e);
  }
  d["edges"] = edges;
  d["edge_lengths"] = lengths;
  return d;
}

// The mesh that renders the map on the input surface: the common
// subdivision, or the input mesh with the UVs when nothing was flipped; for
// each vertex an input face containing it and its barycentric coordinates
// there (with respect to the corners F[input_face] as given).
py::dict subdivision_dict(const Py_result& r) {
  const Result& res = r.res();
  const Face_array& F = r.run->faces;
  py::dict d;
  const bool sub = bool(res.subdivision);
  const auto& input = res.input_triangulation->mesh();
  const std::size_t nv =
      sub ? res.subdivision->mesh().number_of_vertices() : input.number_of_vertices();
  auto input_face = new_array<std::int64_t>(nv, 0);
  auto bary = new_array<double>(nv, 3);
  auto wf = input_face.mutable_unchecked<1>();
  auto wb = bary.mutable_unchecked<2>();
  auto fill = [&](std::size_t v, std::size_t f, std::size_t a, double wa, std::size_t b,
                  double wb_) {
    wf(py::ssize_t(v)) = std::int64_t(f);
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = std::size_t(F[f][std::size_t(k)]);
      wb(py::ssize_t(v), k) = (c == a ? wa : 0.0) + (c == b ? wb_ : 0.0);
    }
  };
  auto first_face = [](const auto& m, auto v) {
    for (auto h : CGAL::halfedges_around_target(v, m))
      if (!m.is_border(h)) return m.face(h);
    return decltype(m.face(m.halfedge(v)))();
  };
  if (sub) {
    const IP::Common_subdivision& s = *res.subdivision;
    const auto& m = s.mesh();
    const auto face_map = s.input_face_map();
    d["V"] = vertex_array(m);
    d["F"] = face_array(m);
    auto uv = new_array<double>(nv, 2);
    auto wu = uv.mutable_unchecked<2>();
    const auto uv_map = s.uv_map();
    for (auto v : m.vertices()) {
      const auto p = get(uv_map, v);
      wu(v.idx(), 0) = p.x();
      wu(v.idx(), 1) = p.y();
      const std::size_t f = face_map[first_face(m, v)];
      const IP::Subdivision_vertex_location loc = s.location(v);
      if (loc.is_input_vertex())
        fill(v.idx(), f, loc.input_vertex, 1.0, loc.input_vertex, 0.0);
      else
        fill(v.idx(), f, loc.edge_source, 1.0 - loc.edge_parameter, loc.edge_target,
             loc.edge_parameter);
    }
    d["UV"] = uv;
  } else {
    d["V"] = vertex_array(input);
    auto faces = new_array<std::int64_t>(F.size(), 3);
    auto w = faces.mutable_unchecked<2>();
    for (std::size_t f = 0; f < F.size(); ++f)
      for (std::size_t k = 0; k < 3; ++k)
        w(py::ssize_t(f), py::ssize_t(k)) = F[f][k];
    d["F"] = faces; // as given
    d["UV"] = uv_array(res.uv);
    for (auto v : input.vertices())
      fill(v.idx(), first_face(input, v).idx(), v.idx(), 1.0, v.idx(), 0.0);
  }
  d["input_face"] = input_face;
  d["barycentric"] = bary;
  d["is_common_subdivision"] = sub;
  return d;
}

py::list iteration_records(const Result& res) {
  py::list l;
  for (const IP::Outer_iteration_record& it : res.alternation.iterations) {
    py::dict d;
    d["energy_after_positions"] = it.energy_after_positions;
    d["energy_after_flips"] = it.energy_after_flips;
    d["position_iterations"] = it.position_iterations;
    d["positions_converged"] = it.positions_converged;
    d["flips"] = it.flip_pass.flips;
    d["flip_candidates"] = it.flip_pass.candidates;
    d["seconds_positions"] = it.seconds_positions;
    d["seconds_flips"] = it.seconds_flips;
    l.append(d);
  }
  return l;
}

py::dict timings(const Py_result& r) {
  const Result& res = r.res();
  const IP::IO::Run_information& info = r.run->info;
  py::dict d;
  d["arrays"] = info.seconds_load;
  d["validation"] = info.seconds_validation;
  d["setup"] = info.seconds_setup;
  d["call"] = r.run->seconds_call;
  d["baseline"] = res.seconds_baseline;
  d["positions"] = res.seconds_positions;
  d["flips"] = res.seconds_flips;
  d["parameterize"] = res.seconds_total;
  d["subdivision"] = res.seconds_subdivision;
  d["total"] = info.seconds_total;
  return d;
}

IP::IO::Run_information stats_information(const Py_result& r) {
  IP::IO::Run_information info = r.run->info;
  info.tool = "intrinsic_parameterization (Python)";
  info.status = IP::IO::stats_status(r.res(), nullptr, info.message);
  return info;
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

py::dict write_parameterization(const Py_result& r, const std::string& dir,
                                const std::string& uv_scale) {
  if (uv_scale != "fit" && uv_scale != "raw")
    throw py::value_error("uv_scale must be 'fit' or 'raw', got '" + uv_scale + "'");
  IP::IO::Export_options export_options;
  export_options.fit_unit_square = uv_scale == "fit";
  const Result& res = r.res();
  IP::IO::Run_information info = stats_information(r);
  IP::IO::Export_report rep;
  std::string dir_error, stats_error;
  {
    py::gil_scoped_release release;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
      dir_error = "cannot create the output directory '" + dir + "'" +
                  (ec ? ": " + ec.message() : std::string());
    } else {
      const auto t = Clock::now();
      rep = IP::IO::write_parameterization(dir, res, export_options);
      info.seconds_export = seconds_since(t);
      info.status = IP::IO::stats_status(res, &rep, info.message);
      IP::IO::write_text_file((std::filesystem::path(dir) / "stats.json").string(),
                              IP::IO::stats_json(res, info, &rep), stats_error);
    }
  }
  if (!dir_error.empty()) throw py::value_error(dir_error);
  if (!rep.ok) throw std::runtime_error(rep.message);
  if (!stats_error.empty()) throw std::runtime_error(stats_error);
  rep.files.push_back("stats.json");
  py::dict d;
  d["files"] = rep.files;
  d["warnings"] = rep.warnings;
  d["uv_obj_is_common_subdivision"] = rep.uv_obj_is_common_subdivision;
  d["uv_obj_energy"] = rep.uv_obj_energy.reported;
  d["uv_obj_scale"] = rep.uv_transform.scale;
  d["uv_obj_origin"] = py::make_tuple(rep.uv_transform.origin[0], rep.uv_transform.origin[1]);
  d["uv_obj_inverted_triangles"] = rep.uv_obj_inverted_triangles;
  return d;
}

// threads= and blas_threads= (Optimizer_options::threads, blas_threads).
void set_threads(IP::Parameterization_options& o, int threads, int blas_threads) {
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: all cores)");
  if (blas_threads < 0) throw py::value_error("blas_threads must be >= 0 (0: as threads)");
  o.optimizer.threads = threads;
  o.optimizer.blas_threads = blas_threads;
}

Py_result parameterize(const py::handle& V, const py::handle& F, const std::string& energy,
                       bool flips, const py::object& init, const std::string& order,
                       const py::object& seed, const py::object& flip_every,
                       const py::object& first_flip_decrease, const py::object& warm_flip_every,
                       const py::object& max_outer, const py::object& min_flip_gain,
                       bool compare_baseline, const py::object& max_iterations,
                       const py::object& tolerance, bool allow_degenerate, bool common_subdivision,
                       const py::object& progress, const py::object& injective, double time_limit,
                       int threads, int blas_threads) {
  auto run = std::make_shared<Run>();
  run->energy = parse_energy(energy);
  run->options = make_options(flips, init, order, seed, flip_every, first_flip_decrease,
                              warm_flip_every, max_outer, min_flip_gain, compare_baseline,
                              max_iterations, tolerance, allow_degenerate, common_subdivision);
  run->options.optimizer.injective = injective_option(injective, run->energy);
  if (!(time_limit >= 0) || !std::isfinite(time_limit))
    throw py::value_error("time_limit must be finite and >= 0 (0: none)");
  run->options.set_time_limit(time_limit);
  set_threads(run->options, threads, blas_threads);
  run->allow_degenerate = allow_degenerate;
  run->points = points_from(V);
  run->faces = faces_from(F);
  run_on_worker(run, progress);
  if (!run->exception.empty()) throw std::runtime_error(run->exception);
  if (!run->input_error.empty()) throw py::value_error(run->input_error);
  const Result& res = run->result;
  if (res.code == IP::Error_code::INVALID_INPUT || res.code == IP::Error_code::INVALID_OPTION)
    throw py::value_error(res.message);
  if (res.code == IP::Error_code::OPTIMIZER_FAILED || !res.triangulation)
    throw std::runtime_error(std::string(res.energy_name) + " optimization failed: " + res.message);
  return Py_result{run};
}

// ---------------------------------------------------------------- atlas

typedef IP::Atlas_result<Kernel::Point_3> Atlas;

// A finished atlas as Python sees it.
struct Py_atlas {
  std::shared_ptr<Atlas> atlas;
  std::string energy_name;
  bool divided = false;
  std::vector<std::string> notices;
};

template <class Energy>
void atlas_of(const Mesh& mesh, const IP::Atlas_options& options, const std::vector<bool>* seams,
              Py_atlas& out) {
  *out.atlas = IP::parameterize_atlas(mesh, Energy(), options, seams);
  out.energy_name = Energy::name();
  out.divided = Energy::report_divided_by_uv_area;
}

Py_atlas parameterize_atlas(const py::handle& V, const py::handle& F, const std::string& energy,
                            const py::object& seams, bool flips, double gutter_px, int texture_size,
                            bool fit_unit_square, const py::object& max_iterations,
                            const py::object& tolerance, bool allow_degenerate, double time_limit,
                            int threads, int blas_threads) {
  const Energy_kind kind = parse_energy(energy);
  const std::vector<Soup_point> points = points_from(V);
  const Face_array faces = faces_from(F);
  IP::Atlas_options options;
  options.parameterization = make_options(flips, py::none(), "queue", py::none(), py::none(),
                                          py::none(), py::none(), py::none(), py::none(), false,
                                          max_iterations, tolerance, allow_degenerate, true);
  options.parameterization.optimizer.injective = injective_option(py::none(), kind);
  if (!(gutter_px >= 0) || !std::isfinite(gutter_px))
    throw py::value_error("gutter_px must be finite and >= 0");
  if (texture_size < 8) throw py::value_error("texture_size must be at least 8");
  options.gutter_px = gutter_px;
  options.texture_size_px = texture_size;
  options.fit_unit_square = fit_unit_square;
  if (!(time_limit >= 0) || !std::isfinite(time_limit))
    throw py::value_error("time_limit must be finite and >= 0 (0: none)");
  options.parameterization.set_time_limit(time_limit);
  set_threads(options.parameterization, threads, blas_threads);
  std::vector<std::vector<std::size_t>> polygons(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    polygons[f].assign(faces[f].begin(), faces[f].end());
  Py_atlas out;
  out.atlas = std::make_shared<Atlas>();
  Mesh mesh;
  IP::Validation_options vo = validation_options(true, allow_degenerate);
  vo.require_disk = false; // any orientable 2-manifold
  IP::Validation_result v;
  std::vector<bool> seam_edges;
  {
    py::gil_scoped_release release;
    v = IP::disk_mesh_from_soup(points, std::move(polygons), mesh, vo);
  }
  if (!v.ok()) throw py::value_error(v.message);
  out.notices = v.notices;
  if (!seams.is_none()) {
    py::array_t<std::int64_t, py::array::forcecast> a =
        py::array_t<std::int64_t, py::array::forcecast>::ensure(seams);
    if (!a || a.ndim() != 2 || a.shape(1) != 2)
      throw py::value_error("seams must be an integer array of shape (k, 2)");
    seam_edges.assign(mesh.number_of_edges(), false);
    auto r = a.unchecked<2>();
    std::string why;
    for (py::ssize_t i = 0; i < r.shape(0); ++i)
      if (!IP::add_seam(mesh, r(i, 0), r(i, 1), seam_edges, why))
        throw py::value_error("seam " + std::to_string(i) + ": " + why);
  }
  const std::vector<bool>* seam_ptr = seams.is_none() ? nullptr : &seam_edges;
  {
    py::gil_scoped_release release;
    switch (kind) {
    case Energy_kind::Harmonic:
      atlas_of<IP::Harmonic_energy>(mesh, options, seam_ptr, out);
      break;
    case Energy_kind::Conformal:
      atlas_of<IP::Conformal_energy>(mesh, options, seam_ptr, out);
      break;
    case Energy_kind::Symmetric_Dirichlet:
      atlas_of<IP::Symmetric_Dirichlet_energy>(mesh, options, seam_ptr, out);
      break;
    case Energy_kind::ARAP:
      atlas_of<IP::ARAP_energy>(mesh, options, seam_ptr, out);
      break;
    }
  }
  if (out.atlas->charts.empty()) throw py::value_error(out.atlas->message);
  return out;
}

py::list atlas_charts(const Py_atlas& a) {
  py::list charts;
  for (const auto& c : a.atlas->charts) {
    py::dict d;
    d["component"] = c.chart.component;
    d["packed"] = c.packed;
    d["status"] = !c.packed ? "failed" : c.result.stopped() ? "stopped" : "ok";
    d["message"] = c.packed ? c.result.message : c.error;
    d["energy"] = c.result.energy;
    d["flips"] = c.result.alternation.total_flips;
    d["inverted_triangles"] = c.result.inverted_triangles;
    d["F"] = face_array(c.chart.mesh);
    auto iv = new_array<std::int64_t>(c.chart.input_vertex.size(), 0);
    auto wv = iv.mutable_unchecked<1>();
    for (std::size_t i = 0; i < c.chart.input_vertex.size(); ++i)
      wv(py::ssize_t(i)) = std::int64_t(c.chart.input_vertex[i]);
    d["input_vertex"] = iv;
    auto jf = new_array<std::int64_t>(c.chart.input_face.size(), 0);
    auto wf = jf.mutable_unchecked<1>();
    for (std::size_t i = 0; i < c.chart.input_face.size(); ++i)
      wf(py::ssize_t(i)) = std::int64_t(c.chart.input_face[i]);
    d["input_face"] = jf;
    auto uv = new_array<double>(c.packed ? c.result.uv.size() : 0, 2);
    auto wu = uv.mutable_unchecked<2>();
    for (std::size_t i = 0; c.packed && i < c.result.uv.size(); ++i) {
      const Eigen::Vector2d p = IP::packed_uv(c, i);
      wu(py::ssize_t(i), 0) = p.x();
      wu(py::ssize_t(i), 1) = p.y();
    }
    d["uv"] = uv;
    charts.append(d);
  }
  return charts;
}

py::dict atlas_textured(const Py_atlas& a) {
  const IP::Atlas_textured_mesh t = IP::atlas_textured_mesh(*a.atlas);
  py::dict d;
  d["V"] = vertex_array(t.mesh);
  d["F"] = face_array(t.mesh);
  auto uv = new_array<double>(t.mesh.number_of_vertices(), 2);
  auto w = uv.mutable_unchecked<2>();
  for (auto v : t.mesh.vertices()) {
    w(py::ssize_t(v.idx()), 0) = t.uv[v].x();
    w(py::ssize_t(v.idx()), 1) = t.uv[v].y();
  }
  d["UV"] = uv;
  auto cf = new_array<std::int64_t>(t.chart_of_face.size(), 0);
  auto wc = cf.mutable_unchecked<1>();
  for (std::size_t i = 0; i < t.chart_of_face.size(); ++i)
    wc(py::ssize_t(i)) = std::int64_t(t.chart_of_face[i]);
  d["chart_of_face"] = cf;
  return d;
}

py::list atlas_components(const Py_atlas& a) {
  py::list l;
  for (const IP::Component_topology& t : a.atlas->components) {
    py::dict d;
    d["faces"] = t.faces;
    d["genus"] = t.genus;
    d["boundary_loops"] = t.boundary_loops;
    d["topology"] = t.description();
    d["cut_edges"] = t.cut_edges;
    l.append(d);
  }
  return l;
}

IP::IO::Run_information atlas_information(const Py_atlas& a) {
  IP::IO::Run_information info;
  info.tool = "intrinsic_parameterization (Python)";
  info.notices = a.notices;
  info.status = a.atlas->ok ? "ok" : "partial";
  info.message = a.atlas->message;
  return info;
}

py::dict write_atlas(const Py_atlas& a, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw py::value_error("cannot create the directory '" + dir + "'");
  IP::IO::Export_report rep;
  {
    py::gil_scoped_release release;
    rep = IP::IO::write_atlas(dir, *a.atlas);
  }
  if (!rep.ok) throw std::runtime_error(rep.message);
  std::string error;
  if (!IP::IO::write_text_file((std::filesystem::path(dir) / "stats.json").string(),
                               IP::IO::atlas_stats_json(*a.atlas, a.energy_name.c_str(), a.divided,
                                                        atlas_information(a), "", &rep),
                               error))
    throw std::runtime_error(error);
  py::dict d;
  py::list files;
  for (const std::string& f : rep.files)
    files.append(f);
  files.append("stats.json");
  d["files"] = files;
  d["warnings"] = rep.warnings;
  return d;
}

} // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Mesh parameterization over intrinsic triangulations (Python binding of the C++ "
            "package Intrinsic_parameterization).";
  // each docstring starts with its signature, with the Python defaults
  py::options doc_options;
  doc_options.disable_function_signatures();

  m.def(
      "read_mesh", &read_mesh, py::arg("path"), py::arg("return_index") = false,
      py::arg("strict") = false, py::arg("allow_degenerate") = false,
      py::arg("require_disk") = true,
      R"doc(read_mesh(path, return_index=False, strict=False, allow_degenerate=False, require_disk=True) -> (V, F) or (V, F, index)

Reads a disk-topology triangle mesh (OFF, OBJ, PLY or STL) with the library's
read_disk_mesh(): the checks name the offending vertex, edge or face. With
require_disk=False any orientable 2-manifold triangle mesh is accepted
(several components, holes, handles: the input of parameterize_atlas()).

Returns (V, F): V float64 (n, 3), F int64 (m, 3), 0-based. Isolated vertices
are dropped and polygons triangulated (strict=True refuses both instead).
With return_index=True returns (V, F, index), where index[i] is the file's
vertex index of vertex i.

Raises ValueError with the library's message when the file cannot be read or
the mesh is not a valid disk-topology triangle mesh. The GIL is released
while reading.)doc");

  py::class_<Py_result>(m, "Result", R"doc(The result of parameterize().

uv: (n, 2) UVs of the input vertices. With flips, the map is affine on the
  faces of the intrinsic triangulation (`triangulation`), not on the input
  faces: render `subdivision` (or write_parameterization()'s uv.obj).
energy, raw_energy, uv_area: energy in the reporting convention of
  stats.json (conformal: divided by the UV area), sum of area * density, UV area.
inverted_triangles, degenerate_uv_triangles: on the intrinsic triangles.
status, message: "ok" or "inverted_result" (a barrier energy produced
  inverted triangles; the result is kept) and why.
baseline_energy, baseline_seconds: the positions-only baseline
  (compare_baseline=True), else None.
triangulation: dict faces (k, 3), edges (e, 2), edge_lengths (e,) of the
  final intrinsic triangulation (vertex i = input vertex i).
triangulation_changed: some input edge was flipped away.
subdivision: dict V, F, UV, input_face (per vertex), barycentric (per vertex,
  w.r.t. the corners F[input_face] as given), is_common_subdivision: the
  common subdivision of input and intrinsic triangulations, whose per-vertex
  UVs reproduce the map exactly; the input mesh with uv when nothing was
  flipped. None with common_subdivision=False.
iterations: one dict per outer iteration of Algorithm 1.
timings: seconds per phase ("call" is the C++ parameterize() call).
stats: the dictionary of the command-line tool's stats.json.
Arrays are built on each access.)doc")
      .def_property_readonly("uv", [](const Py_result& r) { return uv_array(r.res().uv); })
      .def_property_readonly("energy", [](const Py_result& r) { return r.res().energy; })
      .def_property_readonly("raw_energy", [](const Py_result& r) { return r.res().raw_energy; })
      .def_property_readonly("uv_area", [](const Py_result& r) { return r.res().uv_area; })
      .def_property_readonly("energy_name",
                             [](const Py_result& r) { return std::string(r.res().energy_name); })
      .def_property_readonly("inverted_triangles",
                             [](const Py_result& r) { return r.res().inverted_triangles; })
      .def_property_readonly("degenerate_uv_triangles",
                             [](const Py_result& r) { return r.res().degenerate_uv_triangles; })
      .def_property_readonly("status",
                             [](const Py_result& r) {
                               std::string message;
                               return IP::IO::stats_status(r.res(), nullptr, message);
                             })
      .def_property_readonly("message", [](const Py_result& r) { return r.res().message; })
      .def_property_readonly("baseline_energy",
                             [](const Py_result& r) {
                               const auto& b = r.res().baseline;
                               return optional_double(b && b->ok(), b ? b->energy : 0.0);
                             })
      .def_property_readonly("baseline_seconds",
                             [](const Py_result& r) {
                               const auto& b = r.res().baseline;
                               return optional_double(b && b->ok(), b ? b->seconds_total : 0.0);
                             })
      .def_property_readonly(
          "triangulation",
          [](const Py_result& r) { return triangulation_dict(*r.res().triangulation); })
      .def_property_readonly("triangulation_changed",
                             [](const Py_result& r) { return r.res().triangulation_changed; })
      .def_property_readonly("subdivision",
                             [](const Py_result& r) -> py::object {
                               if (!r.res().has_texture_data()) return py::none();
                               return subdivision_dict(r);
                             })
      .def_property_readonly("iterations",
                             [](const Py_result& r) { return iteration_records(r.res()); })
      .def_property_readonly("timings", &timings)
      .def_property_readonly("stats",
                             [](const Py_result& r) {
                               return json_loads(IP::IO::stats_json(r.res(), stats_information(r)));
                             })
      .def("__repr__", [](const Py_result& r) {
        const Result& res = r.res();
        return "<intrinsic_parameterization.Result " + std::string(res.energy_name) + " energy " +
               std::to_string(res.energy) + ", " + std::to_string(res.alternation.total_flips) +
               " flips, " + std::to_string(res.inverted_triangles) + " inverted>";
      });

  m.def(
      "parameterize", &parameterize, py::arg("V"), py::arg("F"),
      py::arg("energy") = "symmetric_dirichlet", py::arg("flips") = true,
      py::arg("init") = py::none(), py::arg("order") = "queue", py::arg("seed") = py::none(),
      py::arg("flip_every") = py::none(), py::arg("first_flip_decrease") = py::none(),
      py::arg("warm_flip_every") = py::none(), py::arg("max_outer") = py::none(),
      py::arg("min_flip_gain") = py::none(), py::arg("compare_baseline") = false,
      py::arg("max_iterations") = py::none(), py::arg("tolerance") = py::none(),
      py::arg("allow_degenerate") = false, py::arg("common_subdivision") = true,
      py::arg("progress") = py::none(), py::arg("injective") = py::none(),
      py::arg("time_limit") = 0.0, py::arg("threads") = 0, py::arg("blas_threads") = 1,
      (std::string(
           R"doc(parameterize(V, F, energy="symmetric_dirichlet", flips=True, init=None, order="queue", seed=None, flip_every=None, first_flip_decrease=None, warm_flip_every=None, max_outer=None, min_flip_gain=None, compare_baseline=False, max_iterations=None, tolerance=None, allow_degenerate=False, common_subdivision=True, progress=None, injective=None, time_limit=0.0, threads=0, blas_threads=1) -> Result

Parameterizes the disk-topology triangle mesh (V, F) for `energy`
("harmonic", "conformal", "symmetric_dirichlet", "arap"), alternating UV
optimization and intrinsic edge flips (Algorithm 1) unless flips=False.
V: (n, 3) and F: (m, 3) array-likes of any real/integer dtype and layout
(copied). The options are the command-line tool's, same names with '_'
(None: the library's default, which may depend on the energy):
  init: "input" | "delaunay" (None: harmonic and conformal start from the
    planar intrinsic Delaunay triangulation, the others from the input);
  order: "queue" | "greedy" | "random"; seed: of order="random";
  flip_every, first_flip_decrease, warm_flip_every, max_outer,
  min_flip_gain: see `intrinsic_parameterize --help`;
  compare_baseline: also run the positions-only baseline;
  max_iterations, tolerance: of the iterative position optimizers;
  allow_degenerate: accept exactly degenerate triangles;
  injective: ARAP keeps every UV triangle positively oriented (None: True
    for "arap", as the tool's default; ignored by the other energies).
common_subdivision=False skips the texture-ready result (subdivision None,
write_parameterization() refused).

Same result, bit for bit, as the C++ parameterize() (and the command-line
tool) with these options. Raises ValueError with the library's message,
naming the element, for a mesh it refuses (wrong shape, out-of-range or
negative index, NaN coordinate, non-manifold, not a disk, isolated vertex,
...) or an option out of range; RuntimeError when the optimizer fails.

The GIL is released during the computation, which runs on a worker thread.
progress, if given, is called from the calling thread at most every 0.1 s
when the run reported something, with a dict: seconds, phase
("initialization", "optimization", "flips", "common subdivision",
"baseline"), outer_iteration, inner_iteration, energy (raw), flips, chart,
charts, position_iterations (optimizer iterations so far), position_steps
(flip passes so far), message (the same in words). Ctrl-C raises
KeyboardInterrupt, and an exception raised by progress propagates, after
stopping the run. time_limit > 0 (seconds): the run stops cleanly once it is
reached and returns the best result so far, status "stopped". threads: the
threads of the parallel parts (0: all cores, 1: sequential; the results are
bit-identical for every value); blas_threads: OpenBLAS's in CHOLMOD
supernodal (1: bit-identical results; 0: as threads), as the CLI's
--threads and --blas-threads. )doc") +
       stop_granularity)
          .c_str());

  m.def("write_parameterization", &write_parameterization, py::arg("result"), py::arg("directory"),
        py::arg("uv_scale") = "fit",
        R"doc(write_parameterization(result, directory, uv_scale="fit") -> dict

Writes the command-line tool's files for `result` into `directory` (created
if missing): uv.obj + uv.mtl (+ checker.png) with the common subdivision,
intrinsic.obj + intrinsic_lengths.txt when edges were flipped, layout.svg and
stats.json. uv_scale="fit" writes the layout fitted into [0,1]^2 (longest
side 1), "raw" the optimizer's scale. Returns a dict: files (names written),
warnings, uv_obj_is_common_subdivision, uv_obj_energy (optimizer's scale),
uv_obj_scale and uv_obj_origin (vt = scale * (uv - origin)),
uv_obj_inverted_triangles. Raises ValueError for a
directory that cannot be created, RuntimeError when a file cannot be
written; needs a result computed with common_subdivision=True.)doc");
  py::class_<Py_atlas>(m, "Atlas", R"doc(The result of parameterize_atlas().

ok, message: whether every chart succeeded, else the first failure (naming the chart).
components: one dict per connected component: faces, genus, boundary_loops, topology, cut_edges.
seam_edges, seam_length: the cut (interior edges cut open).
uv_scale: the factor from the optimizers' scale to the packed layout.
charts: one dict per chart: component, packed, status, message, energy (optimizer scale),
  flips, inverted_triangles, F (chart faces over the chart's own vertices), input_vertex,
  input_face (maps to the input), uv (packed UVs of the chart's vertices; valid on the
  intrinsic triangles after flips).
textured: dict V, F, UV, chart_of_face: the textured mesh of all packed charts (each chart's
  common subdivision once flipped), UVs discontinuous exactly along the seams.
stats: the same dictionary as the atlas's stats.json.)doc")
      .def_property_readonly("ok", [](const Py_atlas& a) { return a.atlas->ok; })
      .def_property_readonly("message", [](const Py_atlas& a) { return a.atlas->message; })
      .def_property_readonly("components", &atlas_components)
      .def_property_readonly("seam_edges", [](const Py_atlas& a) { return a.atlas->seam_edges; })
      .def_property_readonly("seam_length", [](const Py_atlas& a) { return a.atlas->seam_length; })
      .def_property_readonly("uv_scale", [](const Py_atlas& a) { return a.atlas->uv_scale; })
      .def_property_readonly("charts", &atlas_charts)
      .def_property_readonly("textured", &atlas_textured)
      .def_property_readonly("stats", [](const Py_atlas& a) {
        return json_loads(IP::IO::atlas_stats_json(*a.atlas, a.energy_name.c_str(), a.divided,
                                                   atlas_information(a)));
      });

  m.def(
      "parameterize_atlas", &parameterize_atlas, py::arg("V"), py::arg("F"),
      py::arg("energy") = "symmetric_dirichlet", py::arg("seams") = py::none(),
      py::arg("flips") = true, py::arg("gutter_px") = 2.0, py::arg("texture_size") = 1024,
      py::arg("fit_unit_square") = true, py::arg("max_iterations") = py::none(),
      py::arg("tolerance") = py::none(), py::arg("allow_degenerate") = false,
      py::arg("time_limit") = 0.0, py::arg("threads") = 0, py::arg("blas_threads") = 1,
      R"doc(parameterize_atlas(V, F, energy="symmetric_dirichlet", seams=None, flips=True, gutter_px=2.0, texture_size=1024, fit_unit_square=True, max_iterations=None, tolerance=None, allow_degenerate=False, time_limit=0.0, threads=0, blas_threads=1) -> Atlas

Parameterizes any orientable 2-manifold triangle mesh (V, F) (closed, with
holes or handles, several components) as a texture atlas: each component is
cut into one disk chart along a cut graph (or along `seams`, an integer
(k, 2) array of vertex index pairs that must be edges), every chart is
parameterized like parameterize() (flips never cross a seam), and the
charts are packed into [0,1]^2 at one texel density with a gutter of
`gutter_px` texels at `texture_size`. Raises ValueError for a mesh it
refuses, seams that are not edges, or seams that leave a chart that is not
a disk (the message names the chart and its topology); a chart whose
optimization fails is reported in `charts` and the others are packed
(Atlas.ok False). time_limit > 0 (seconds, for the whole atlas) stops the
charts cleanly once reached: every chart still gets a valid map (those after
the limit stop at their first check), status "stopped". threads and
blas_threads: as for parameterize(). The GIL is released; the run is not
interruptible by Ctrl-C.)doc");

  m.def("write_atlas", &write_atlas, py::arg("atlas"), py::arg("directory"),
        R"doc(write_atlas(atlas, directory) -> dict

Writes the command-line tool's atlas files into `directory` (created if
missing): uv.obj + uv.mtl (+ checker.png), layout.svg, intrinsic.obj +
intrinsic_lengths.txt when a chart flipped, and stats.json. Returns a dict:
files, warnings.)doc");
  m.attr("stop_granularity") = stop_granularity;
}
