// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's entry point, in CGAL style: `parameterize(mesh, energy,
// uv_map, options, np)` builds the intrinsic triangulation of a disk-topology
// triangle mesh, runs Algorithm 1 (or, with flips off, the positions-only
// baseline) with the energy's default optimizer, writes the UVs into the
// user's vertex property map and returns a result with an error code, the
// energy in the reporting convention, per-iteration records and timings, the
// final intrinsic triangulation and, by default, its common subdivision with
// the input mesh: what renders the map exactly with per-vertex UVs
// (IO/write_parameterization.h writes it as a textured OBJ).

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_PARAMETERIZE_H
#define CGAL_INTRINSIC_PARAMETERIZATION_PARAMETERIZE_H

#include <CGAL/Intrinsic_parameterization/Alternating_minimization.h>
#include <CGAL/Intrinsic_parameterization/Common_subdivision.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>
#include <CGAL/Intrinsic_parameterization/energies/energy_traits.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/float_environment.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_workspace.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimize_positions.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <locale>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// Error codes of `parameterize()`; `error_code_message()` matches the enum.
enum class Error_code {
  OK = 0,           ///< success
  INVALID_INPUT,    ///< the mesh is not a valid disk-topology triangle mesh (message says where)
  OPTIMIZER_FAILED, ///< a position optimizer failed (message says why)
  INVERTED_RESULT,  ///< finished, but the result has inverted UV triangles where the energy forbids
                    ///< them
  INVALID_OPTION,   ///< an option is out of range (message names it); nothing was done
  /// stopped by `Parameterization_options::time_limit_seconds` or by the
  /// progress callback (`Parameterization_result::stop_reason` says which):
  /// the result holds the best UVs and triangulation reached so far
  STOPPED
};

inline const char* error_code_message(Error_code c) {
  static const char* const msg[] = {"success",
                                    "invalid input mesh",
                                    "position optimizer failed",
                                    "the result has inverted UV triangles",
                                    "an option is out of range",
                                    "stopped before convergence (time limit or request)"};
  return msg[static_cast<int>(c)];
}

/// What `parameterize()` is doing when it calls the progress callback.
enum class Progress_phase {
  Initialization,     ///< before the first position step (start map, set-up)
  Optimization,       ///< after an iteration of an iterative position optimizer
  Flips,              ///< after a flip pass (the end of an outer iteration)
  Common_subdivision, ///< before extracting the common subdivision
  Baseline,           ///< inside the positions-only baseline (`compare_baseline`)
  Packing             ///< `parameterize_atlas()`: before packing the charts
};

inline const char* progress_phase_name(Progress_phase p) {
  switch (p) {
  case Progress_phase::Initialization:
    return "initialization";
  case Progress_phase::Optimization:
    return "optimization";
  case Progress_phase::Flips:
    return "flips";
  case Progress_phase::Common_subdivision:
    return "common subdivision";
  case Progress_phase::Baseline:
    return "baseline";
  case Progress_phase::Packing:
    return "packing";
  }
  return "unknown";
}

inline std::ostream& operator<<(std::ostream& os, Progress_phase p) {
  return os << progress_phase_name(p);
}

/// What the progress callback (`Parameterization_options::progress`) is told.
struct Progress {
  Progress_phase phase = Progress_phase::Initialization;
  std::size_t chart = 0;           ///< index of the chart (`parameterize_atlas()`), 0 for one disk
  std::size_t charts = 1;          ///< number of charts
  std::size_t outer_iteration = 0; ///< index of the current outer iteration of Algorithm 1
  int inner_iteration = 0;         ///< iterations of the current position step so far
  /// Raw energy of the current UVs (conformal, during its refinement: the
  /// energy divided by the UV area); NaN when there is none yet.
  double energy = std::numeric_limits<double>::quiet_NaN();
  std::size_t flips = 0; ///< intrinsic flips made so far (this chart)
  double seconds = 0;    ///< since the call of `parameterize()` (`parameterize_atlas()`)
};

/// The progress callback: returns false to ask the run to stop.
typedef std::function<bool(const Progress&)> Progress_callback;

/// Why a run stopped before its own stopping rules (`Error_code::STOPPED`).
enum class Stop_reason {
  None,       ///< it did not
  Time_limit, ///< `Parameterization_options::time_limit_seconds` was reached
  Requested   ///< the progress callback returned false
};

inline std::ostream& operator<<(std::ostream& os, Error_code c) {
  return os << error_code_message(c);
}

/// How harmonic and conformal energies use the fact that every
/// energy-decreasing flip is an intrinsic Delaunay flip (paper Sec. 6).
enum class Quadratic_shortcut {
  Automatic, ///< quadratic energies whose decreasing flips are Delaunay flips
             ///< (`Energy_traits::decreasing_flips_are_Delaunay`) start from
             ///< the planar intrinsic Delaunay triangulation; Algorithm 1 then
             ///< only verifies (its first flip pass finds nothing to flip, or
             ///< continues as usual if it does)
  Off        ///< use `Alternation_options::initial` as given
};

/// Options of `parameterize()`, with fluent setters.
struct Parameterization_options {
  Alternation_options alternation;
  Optimizer_options optimizer;
  Quadratic_shortcut shortcut = Quadratic_shortcut::Automatic;
  Validation_options validation; ///< e.g. allow_degenerate_faces
  bool validate_input = true;    ///< run `validate_disk_triangle_mesh()` first
  /// Follow the input edges through every flip (`Normal_coordinates`) and
  /// extract the common subdivision of the input mesh and the final
  /// intrinsic triangulation into the result (`Parameterization_result::
  /// subdivision`), with what `IO::write_parameterization()` needs: the
  /// texture-ready result. `false` saves that work (~5-10% of a harmonic
  /// solve, less for the iterative energies) when only the intrinsic result
  /// is wanted.
  bool common_subdivision = true;
  /// Also run the positions-only baseline (input triangulation, no flips)
  /// into `Parameterization_result::baseline`. It runs before and after the
  /// main run and the faster of its two times is kept: the first run of a
  /// process pays the page faults of touching its memory, which would bias
  /// the time ratio.
  bool compare_baseline = false;
  /// Intrinsic mollification of degenerate input (off by default): before
  /// anything runs, `Intrinsic_triangulation::mollify(mollification_margin)`
  /// adds the smallest δ to every edge length that gives every face a strict
  /// triangle inequality with margin `mollification_margin` × the mean edge
  /// length, so that meshes with zero-length edges or zero-area faces are
  /// parameterized instead of refused (the validation then accepts them, as
  /// with `Validation_options::allow_degenerate_faces`). Every energy of the
  /// result is measured on the mollified metric; δ is in
  /// `Parameterization_result::mollification_delta` (0 for a mesh whose faces
  /// all have the margin: nothing changes). The common subdivision's 3D
  /// points still lie on the input faces.
  bool mollify = false;
  /// The relative margin of `mollify` (Sharp & Crane's 1e-6; in (0, 1)).
  double mollification_margin = 1e-6;

  Parameterization_options& set_mollify(bool b) {
    mollify = b;
    return *this;
  }
  Parameterization_options& set_mollification_margin(double m) {
    mollification_margin = m;
    return *this;
  }
  /// The validation options as `parameterize()` applies them: with
  /// `mollify`, degenerate faces are accepted (mollification repairs them).
  Validation_options effective_validation() const {
    Validation_options v = validation;
    if (mollify) v.allow_degenerate_faces = true;
    return v;
  }
  /// Called at least once per outer iteration of Algorithm 1 and once per
  /// iteration of the iterative position optimizers (projected Newton, ARAP
  /// local/global, the conformal refinement), at the start and before the
  /// common subdivision. Returning false asks to stop: the run ends after
  /// the current iteration or flip pass with `Error_code::STOPPED` and the
  /// best result so far (the last accepted UVs and triangulation: the
  /// energy never increases along a run), its common subdivision extracted
  /// when enabled. Once stopped, the callback is still called for the
  /// remaining phases; its answer then no longer matters. Empty: none.
  Progress_callback progress;
  /// Stop (as the callback would, `Stop_reason::Time_limit`) once this many
  /// seconds have passed since `parameterize()` was called; checked where
  /// the callback is called, so a single long iteration or flip pass may
  /// overrun it. 0 (default): no limit. Runs are deterministic (same input
  /// and options, same result) only without a time limit and without a
  /// callback that stops them.
  double time_limit_seconds = 0;

  Parameterization_options& set_progress(Progress_callback f) {
    progress = std::move(f);
    return *this;
  }
  Parameterization_options& set_time_limit(double seconds) {
    time_limit_seconds = seconds;
    return *this;
  }
  Parameterization_options& set_flips(bool b) {
    alternation.flips = b;
    return *this;
  }
  Parameterization_options& set_initial_triangulation(Initial_triangulation t) {
    alternation.initial = t;
    shortcut = Quadratic_shortcut::Off;
    return *this;
  }
  Parameterization_options& set_flip_order(Flip_order o) {
    alternation.flip.order = o;
    return *this;
  }
  Parameterization_options& set_seed(unsigned s) {
    alternation.flip.seed = s;
    return *this;
  }
  Parameterization_options& set_flip_every(std::size_t k) {
    alternation.flip_every = k;
    return *this;
  }
  Parameterization_options& set_first_flip_decrease(double d) {
    alternation.first_flip_decrease = d;
    return *this;
  }
  Parameterization_options& set_warm_flip_every(std::size_t k) {
    alternation.warm_flip_every = k;
    return *this;
  }
  Parameterization_options& set_max_outer_iterations(std::size_t n) {
    alternation.max_outer = n;
    return *this;
  }
  Parameterization_options& set_min_relative_flip_gain(double g) {
    alternation.min_relative_flip_gain = g;
    return *this;
  }
  Parameterization_options& set_shortcut(Quadratic_shortcut s) {
    shortcut = s;
    return *this;
  }
  Parameterization_options& set_common_subdivision(bool b) {
    common_subdivision = b;
    return *this;
  }
  Parameterization_options& set_compare_baseline(bool b) {
    compare_baseline = b;
    return *this;
  }
};

/// The options of the positions-only baseline of a run with `o`: the input
/// triangulation, no flips, no shortcut, nothing exported.
inline Parameterization_options baseline_options(Parameterization_options o) {
  o.set_flips(false);
  o.set_initial_triangulation(Initial_triangulation::Input);
  o.set_shortcut(Quadratic_shortcut::Off);
  o.common_subdivision = false;
  o.compare_baseline = false;
  return o;
}

/// "time limit", "requested", or "" for `Stop_reason::None`.
inline const char* stop_reason_name(Stop_reason r) {
  switch (r) {
  case Stop_reason::None:
    return "";
  case Stop_reason::Time_limit:
    return "time limit";
  case Stop_reason::Requested:
    return "requested";
  }
  return "";
}

inline std::ostream& operator<<(std::ostream& os, Stop_reason r) {
  return os << (r == Stop_reason::None ? "none" : stop_reason_name(r));
}

/// The result of `parameterize()`.
template <class GeomTraits = CGAL::Epick>
struct Parameterization_result {
  typedef Intrinsic_triangulation<GeomTraits> Triangulation;

  Error_code code = Error_code::OK;
  std::string message;
  /// With `Error_code::STOPPED`: by the time limit or by the callback.
  Stop_reason stop_reason = Stop_reason::None;
  const char* energy_name = "";
  bool energy_divided_by_uv_area = false; ///< the energy's `report_divided_by_uv_area`
  double energy = 0;     ///< in the reporting convention (conformal: divided by the UV area)
  double raw_energy = 0; ///< Σ area × density
  /// Raw energy of the start map of the first position step (the Tutte
  /// embedding or the given UVs) for the iterative optimizers, NaN for the
  /// direct solvers: a stopped run's `raw_energy` is at most this.
  double start_raw_energy = std::numeric_limits<double>::quiet_NaN();
  double uv_area = 0;
  std::size_t inverted_triangles = 0; ///< exact orientation on the intrinsic triangles
  std::size_t degenerate_uv_triangles = 0;
  /// Pairs of boundary edges whose UV images intersect
  /// (`count_boundary_self_intersections()`): a free boundary that overlaps
  /// itself. With no inverted triangle, 0 means the map is injective.
  std::size_t boundary_self_intersections = 0;
  /// With `Parameterization_options::mollify`: the δ added to every edge
  /// length and the absolute margin ε (`Intrinsic_triangulation::mollify()`);
  /// the energies above are those of the mollified metric.
  bool mollified = false;
  double mollification_delta = 0, mollification_margin = 0;
  Alternation_result alternation;      ///< per-outer-iteration records
  std::size_t position_iterations = 0; ///< summed over outer iterations
  /// Optimization only (positions, flips and their set-up; not the
  /// subdivision nor the baseline).
  double seconds_positions = 0, seconds_flips = 0, seconds_total = 0;
  /// What the position steps could reuse from one another (see `Optimizer_workspace`).
  Workspace_statistics workspace;

  /// The options as run; `alternation_options` has the `automatic_...`
  /// values resolved for the energy's optimizer and the initial
  /// triangulation the quadratic shortcut chose.
  Parameterization_options options;
  Alternation_options alternation_options;

  /// The final intrinsic triangulation (connectivity + lengths; vertex i <-> input vertex i).
  std::shared_ptr<const Triangulation> triangulation;
  /// The final UVs, indexed by vertex index: a map that is affine on the
  /// triangles of `triangulation` (not on the input faces once flipped).
  UV_map uv;

  /// \name Texture-ready result (with `Parameterization_options::common_subdivision`)
  /// @{
  /// The triangulation before any flip (the input mesh, vertex and face
  /// order kept).
  std::shared_ptr<const Triangulation> input_triangulation;
  /// Some edge of the input triangulation was flipped away.
  bool triangulation_changed = false;
  /// The common subdivision of the input mesh and `triangulation`, with
  /// per-vertex UVs that reproduce the intrinsic map exactly; null when
  /// nothing changed (the input mesh with `uv` is then the map) or when the
  /// extraction failed (`subdivision_error` says why).
  std::shared_ptr<const Common_subdivision> subdivision;
  std::string subdivision_error;
  /// The energy of the textured mesh (the subdivision, else the input mesh
  /// with `uv`) from its own 3D positions and UVs: what an independent
  /// evaluator of the exported OBJ measures.
  Energy_value textured_mesh_energy;
  /// The energy density of each face of `triangulation` (face index order;
  /// NaN for a degenerate rest triangle), for the distortion layout.
  std::vector<double> face_density;
  double seconds_subdivision = 0;
  /// @}

  /// \name Baseline (with `Parameterization_options::compare_baseline`)
  /// @{
  std::shared_ptr<const Parameterization_result> baseline;
  double seconds_baseline = 0; ///< both baseline runs together
  /// @}

  bool ok() const { return code == Error_code::OK; }
  bool stopped() const { return code == Error_code::STOPPED; }
  /// A ready texture: an optimization result (`ok()`, `INVERTED_RESULT` or `STOPPED`)
  /// with the data `IO::write_parameterization()` needs.
  bool has_texture_data() const {
    return triangulation && input_triangulation && uv.size() == triangulation->number_of_vertices();
  }
};

/// The first option of `options` out of range, named with its value
/// (`alternation_options_error()`, `optimizer_options_error()`), or an empty
/// string; `parameterize()` refuses such options (`Error_code::INVALID_OPTION`)
/// before anything runs.
inline std::string parameterization_options_error(const Parameterization_options& options) {
  if (!internal::finite_at_least(options.time_limit_seconds, 0))
    return internal::option_error("Parameterization_options::time_limit_seconds", "finite and >= 0",
                                  options.time_limit_seconds);
  const std::string a = alternation_options_error(options.alternation);
  if (!a.empty()) return a;
  if (options.mollify && !(options.mollification_margin > 0 && options.mollification_margin < 1))
    return "mollification_margin must be in (0, 1), got " +
           std::to_string(options.mollification_margin);
  return optimizer_options_error(options.optimizer);
}

namespace internal {
// Scales `uv` about its first vertex so that the UV area equals the surface
// area (a similarity: the reported conformal energy does not change).
// `uv_area` is the signed UV area of `uv` (`Energy_value::uv_area`).
template <class GeomTraits>
void normalize_uv_area(const Intrinsic_triangulation<GeomTraits>& tr, UV_map& uv, double uv_area) {
  const double A = tr.total_area();
  if (!(uv_area > 0) || !(A > 0) || uv.empty()) return;
  const double s = std::sqrt(A / uv_area);
  const Eigen::Vector2d c = uv[0];
  for (Eigen::Vector2d& p : uv)
    p = c + s * (p - c);
}
} // namespace internal

namespace internal {

typedef std::chrono::steady_clock Parameterization_clock;

template <class T>
struct Is_intrinsic_triangulation : std::false_type {};
template <class GT>
struct Is_intrinsic_triangulation<Intrinsic_triangulation<GT>> : std::true_type {};

inline double seconds_since(Parameterization_clock::time_point t) {
  return std::chrono::duration<double>(Parameterization_clock::now() - t).count();
}

// The progress callback and the time limit of one `parameterize()` call:
// `report()` fills in the chart and the time, calls the callback and says
// whether to go on. A stop is sticky: every later report says stop, so the
// baseline, the main run and their position steps all end at their next
// check.
struct Run_monitor {
  Progress_callback callback;
  double time_limit = 0;
  Parameterization_clock::time_point start = Parameterization_clock::now();
  Stop_reason reason = Stop_reason::None;
  bool baseline = false; // (inside the baseline: phase `Baseline`)
  std::size_t outer = 0; // the current outer iteration
  std::size_t flips = 0; // flips so far
  double energy = std::numeric_limits<double>::quiet_NaN();

  explicit Run_monitor(const Parameterization_options& o)
      : callback(o.progress), time_limit(o.time_limit_seconds) {}

  bool report(Progress_phase phase, int inner = 0) {
    Progress p;
    p.phase = baseline ? Progress_phase::Baseline : phase;
    p.outer_iteration = outer;
    p.inner_iteration = inner;
    p.energy = energy;
    p.flips = flips;
    p.seconds = seconds_since(start);
    const bool go_on = !callback || callback(p);
    if (reason == Stop_reason::None) {
      if (!go_on)
        reason = Stop_reason::Requested;
      else if (time_limit > 0 && p.seconds >= time_limit)
        reason = Stop_reason::Time_limit;
    }
    return reason == Stop_reason::None;
  }
};

// The alternation options `parameterize()` runs with for `options`: the
// automatic values resolved for the energy's optimizer, the initial
// triangulation of the quadratic shortcut, the Delaunay prefilter of the
// energies whose decreasing flips are Delaunay flips.
template <class DistortionEnergy>
Alternation_options effective_alternation_options(const Parameterization_options& options) {
  typedef Energy_traits<DistortionEnergy> Traits;
  Alternation_options alt = options.alternation;
  if (DistortionEnergy::is_quadratic && Traits::decreasing_flips_are_Delaunay &&
      options.shortcut == Quadratic_shortcut::Automatic && alt.flips)
    alt.initial = Initial_triangulation::Delaunay;
  alt.flip.delaunay_prefilter =
      alt.flip.delaunay_prefilter || Traits::decreasing_flips_are_Delaunay;
  // (as the statistics report them, also with flips off)
  alt.flip_every = resolved_flip_every(alt, Traits::optimizer);
  alt.first_flip_decrease =
      alt.flip_every > 0 ? resolved_first_flip_decrease(alt, Traits::optimizer) : 0.0;
  alt.min_relative_flip_gain = resolved_min_relative_flip_gain(alt, Traits::optimizer);
  alt.max_outer = resolved_max_outer(alt, alt.flip_every);
  return alt;
}

// Runs Algorithm 1 (or the positions-only baseline) on `tr` from `uv` and
// fills `res` with the outcome: code, energies, orientation counts, records,
// the final triangulation and UVs.
// `monitor` receives the progress and may stop the run (`Error_code::STOPPED`).
template <class DistortionEnergy, class GeomTraits>
void run_alternation(Intrinsic_triangulation<GeomTraits>& tr, const DistortionEnergy& energy,
                     UV_map uv, const Parameterization_options& options,
                     Parameterization_result<GeomTraits>& res, Run_monitor& monitor) {
  const auto t0 = Parameterization_clock::now();
  res.alternation_options = effective_alternation_options<DistortionEnergy>(options);
  Optimizer_options opt = options.optimizer;
  // the position steps share their symbolic analyses, orderings and factorizations
  if (!opt.workspace) opt.workspace = std::make_shared<Optimizer_workspace>();
  // Conformal: keep the pins where the solver puts them during the
  // alternation, so that the raw energy is comparable (monotone) across
  // outer iterations; the reported energy is scale invariant anyway.
  const bool normalize_at_end =
      DistortionEnergy::report_divided_by_uv_area && opt.normalize_conformal_area;
  if (DistortionEnergy::report_divided_by_uv_area) opt.normalize_conformal_area = false;
  monitor.outer = 0;
  monitor.flips = 0;
  monitor.energy = std::numeric_limits<double>::quiet_NaN();
  opt.iteration_callback = [&](int iteration, double e) {
    monitor.energy = e;
    return monitor.report(Progress_phase::Optimization, iteration);
  };

  Optimizer_result last;
  bool first_step = true;
  auto position_step = [&](Intrinsic_triangulation<GeomTraits>& t, UV_map& u, std::size_t budget,
                           double pause_decrease) {
    const bool first = first_step;
    if (!first_step) ++monitor.outer;
    first_step = false;
    Optimizer_options o = opt;
    if (budget > 0) o.max_iterations = static_cast<int>(budget);
    o.pause_relative_decrease = pause_decrease;
    last = optimize_positions(energy, t, u, o);
    if (first && !last.energy_history.empty()) res.start_raw_energy = last.energy_history.front();
    Position_step_result p;
    p.ok = last.ok();
    p.message = last.message;
    p.energy = last.energy;
    p.iterations = static_cast<std::size_t>(last.iterations);
    p.converged = last.converged || DistortionEnergy::is_quadratic;
    p.hit_cap = last.hit_iteration_cap && budget == 0;
    // (a direct solve, or an optimizer that stopped early: the stop shows at its end)
    p.stopped = last.stopped || (last.ok() && monitor.reason != Stop_reason::None);
    return p;
  };
  Alternation_options alt = options.alternation;
  alt.initial = res.alternation_options.initial;
  alt.flip.delaunay_prefilter = res.alternation_options.flip.delaunay_prefilter;
  alt.outer_callback = [&](std::size_t, const Outer_iteration_record& rec) {
    monitor.flips += rec.flip_pass.flips;
    monitor.energy = rec.energy_after_flips;
    return monitor.report(Progress_phase::Flips);
  };
  monitor.report(Progress_phase::Initialization);
  res.alternation = alternating_minimization(tr, uv, energy, position_step, alt);
  for (const Outer_iteration_record& r : res.alternation.iterations) {
    res.seconds_positions += r.seconds_positions;
    res.seconds_flips += r.seconds_flips;
    res.position_iterations += r.position_iterations;
  }
  res.seconds_flips += res.alternation.seconds_initial_delaunay;
  res.workspace = opt.workspace->statistics();
  if (!res.alternation.ok) {
    res.code = Error_code::OPTIMIZER_FAILED;
    res.message = res.alternation.message;
    res.seconds_total = seconds_since(t0);
    return;
  }
  // The last position step measured energy and orientations of the final
  // UVs on the final triangulation (nothing flips after it, see
  // alternating_minimization()), with the same terms in the same order as
  // evaluate_energy(): those values are taken, or for a rescaling the UV
  // area.
  const bool unchanged_since_last_step = last.ok() && !res.alternation.iterations.empty() &&
                                         res.alternation.iterations.back().flip_pass.flips == 0;
  Energy_value ev;
  Orientation_count oc;
  if (unchanged_since_last_step && !normalize_at_end) {
    ev.raw = last.energy;
    ev.uv_area = last.uv_area;
    ev.reported = last.reported_energy;
    oc.degenerate = last.degenerate_triangles;
    oc.inverted = last.inverted_triangles - last.degenerate_triangles;
  } else {
    if (normalize_at_end)
      normalize_uv_area(tr, uv,
                        unchanged_since_last_step ? last.uv_area
                                                  : evaluate_energy(energy, tr, uv).uv_area);
    ev = evaluate_energy(energy, tr, uv);
    oc = count_inverted_triangles(tr, uv);
  }
  res.raw_energy = ev.raw;
  res.uv_area = ev.uv_area;
  res.energy = ev.reported;
  res.inverted_triangles = oc.inverted;
  res.degenerate_uv_triangles = oc.degenerate;
  res.boundary_self_intersections = count_boundary_self_intersections(tr, uv);
  if (DistortionEnergy::is_barrier && (oc.inverted > 0 || oc.degenerate > 0)) {
    res.code = Error_code::INVERTED_RESULT;
    res.message = std::to_string(oc.inverted) + " inverted and " + std::to_string(oc.degenerate) +
                  " degenerate UV triangles";
  }
  if (res.alternation.stopped) {
    res.stop_reason = monitor.reason == Stop_reason::None ? Stop_reason::Requested : monitor.reason;
    const std::string inverted = res.code == Error_code::INVERTED_RESULT ? res.message : "";
    res.code = Error_code::STOPPED;
    std::ostringstream m;
    m.imbue(std::locale::classic());
    m << "stopped (";
    if (res.stop_reason == Stop_reason::Time_limit)
      m << "time limit of " << options.time_limit_seconds << " s";
    else
      m << "requested by the progress callback";
    m << ") after " << res.alternation.iterations.size() << " outer iteration(s) and "
      << res.position_iterations << " position iteration(s); the result is the best so far, "
      << "not converged";
    if (!inverted.empty()) m << "; it has " << inverted;
    res.message = m.str();
  }
  res.triangulation = std::make_shared<Intrinsic_triangulation<GeomTraits>>(tr);
  res.uv = std::move(uv);
  res.seconds_total = seconds_since(t0);
}

// Whether `tr` has exactly the edges of `input` (same vertex pairs).
template <class GT>
bool same_edges(const Intrinsic_triangulation<GT>& input, const Intrinsic_triangulation<GT>& tr) {
  if (input.number_of_edges() != tr.number_of_edges()) return false;
  const auto& m = tr.mesh();
  for (auto e : m.edges()) {
    const auto h = m.halfedge(e);
    if (!input.are_adjacent(input.vertex(m.source(h).idx()), input.vertex(m.target(h).idx())))
      return false;
  }
  return true;
}

// The texture-ready part of `res` (see Parameterization_result): the common
// subdivision of the input and the final triangulation `tr`, followed by
// `nc`, when they differ, its energy, and the per-face densities.
template <class DistortionEnergy, class GeomTraits>
void extract_texture_data(const Intrinsic_triangulation<GeomTraits>& input,
                          const Intrinsic_triangulation<GeomTraits>& tr,
                          const Normal_coordinates<GeomTraits>& nc, const DistortionEnergy& energy,
                          Parameterization_result<GeomTraits>& res) {
  const auto t0 = Parameterization_clock::now();
  res.triangulation_changed = !same_edges(input, tr);
  bool have_subdivision = false;
  if (res.triangulation_changed) {
    auto sub =
        std::make_shared<Common_subdivision>(make_common_subdivision(input.mesh(), tr, nc, res.uv));
    if (sub->is_valid()) {
      // its energy from its own 3D positions and UVs (independent of the intrinsic lengths)
      const Intrinsic_triangulation<GeomTraits> sub_tr(sub->mesh());
      UV_map sub_uv(sub->mesh().number_of_vertices());
      for (auto v : sub->mesh().vertices()) {
        const auto p = get(sub->uv_map(), v);
        sub_uv[v.idx()] = Eigen::Vector2d(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
      }
      res.textured_mesh_energy = evaluate_energy(energy, sub_tr, sub_uv);
      res.subdivision = std::move(sub);
      have_subdivision = true;
    } else {
      res.subdivision_error = sub->error();
    }
  }
  if (!have_subdivision) res.textured_mesh_energy = evaluate_energy(energy, input, res.uv);

  // (one value per face, in parallel: internal/parallel.h)
  const auto& m = tr.mesh();
  typedef typename Intrinsic_triangulation<GeomTraits>::Triangle_mesh::Face_index Face_index;
  res.face_density.assign(m.number_of_faces(), std::numeric_limits<double>::quiet_NaN());
  parallel_for_each_index(m.number_of_faces(), [&](std::size_t i) {
    const Face_index f(static_cast<typename Face_index::size_type>(i));
    if (m.is_removed(f)) return;
    const auto h = m.halfedge(f);
    const std::array<double, 3> L = tr.face_lengths(h);
    const Rest_triangle rest(L[0], L[1], L[2]);
    if (rest.is_degenerate()) return;
    const std::size_t a = m.source(h).idx(), b = m.target(h).idx(), c = m.target(m.next(h)).idx();
    res.face_density[i] = energy.density(triangle_jacobian(rest, res.uv[a], res.uv[b], res.uv[c]));
  });
  res.seconds_subdivision = seconds_since(t0);
}

// Runs the positions-only baseline of `options` on a copy of `input` and
// keeps the faster time of `runs` runs.
template <class DistortionEnergy, class GeomTraits>
void run_baseline(const Intrinsic_triangulation<GeomTraits>& input, const DistortionEnergy& energy,
                  const Parameterization_options& options, Parameterization_result<GeomTraits>& res,
                  Run_monitor& monitor) {
  const auto t0 = Parameterization_clock::now();
  Intrinsic_triangulation<GeomTraits> tb = input;
  auto b = std::make_shared<Parameterization_result<GeomTraits>>();
  b->energy_name = DistortionEnergy::name();
  b->energy_divided_by_uv_area = DistortionEnergy::report_divided_by_uv_area;
  b->options = baseline_options(options);
  monitor.baseline = true;
  run_alternation(tb, energy, UV_map(), b->options, *b, monitor);
  monitor.baseline = false;
  if (b->stopped() && res.baseline && res.baseline->ok()) { // (keep the complete first run)
    res.seconds_baseline += seconds_since(t0);
    return;
  }
  if (res.baseline && res.baseline->ok() && b->ok())
    b->seconds_total = (std::min)(b->seconds_total, res.baseline->seconds_total);
  res.baseline = std::move(b);
  res.seconds_baseline += seconds_since(t0);
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationRef
/// Parameterizes the intrinsic triangulation `tr` (modified in place: it
/// receives the flips) for `energy`, starting from `uv` when it is not empty
/// (warm start), and returns the result (its `uv` and `triangulation` are
/// filled; `triangulation` is a copy of the final `tr`). With
/// `options.common_subdivision` (default), `tr` as given is the input whose
/// common subdivision with the result is extracted; `tr` must then not carry
/// flips the caller wants undone.
///
/// A `DistortionEnergy` whose `default_optimizer` no optimizer of the package
/// implements for it does not compile (see `Energy_traits`).
template <class DistortionEnergy, class GeomTraits>
Parameterization_result<GeomTraits>
parameterize(Intrinsic_triangulation<GeomTraits>& tr, const DistortionEnergy& energy, UV_map uv,
             const Parameterization_options& options = Parameterization_options()) {
  check_energy_is_supported<DistortionEnergy>();
  const internal::Default_subnormals_guard ieee_subnormals; // (internal/float_environment.h)
  const internal::Thread_scope threads(options.optimizer.threads,
                                       options.optimizer.blas_threads); // (internal/parallel.h)
  Parameterization_result<GeomTraits> res;
  res.energy_name = DistortionEnergy::name();
  res.energy_divided_by_uv_area = DistortionEnergy::report_divided_by_uv_area;
  res.options = options;
  if (!tr.is_valid()) {
    res.code = Error_code::INVALID_INPUT;
    res.message = tr.error();
    return res;
  }
  res.message = parameterization_options_error(options);
  if (!res.message.empty()) {
    res.code = Error_code::INVALID_OPTION;
    return res;
  }
  if (options.mollify) {
    tr.mollify(options.mollification_margin); // (nothing if `tr` is mollified already)
    if (!tr.is_valid()) {
      res.code = Error_code::INVALID_INPUT;
      res.message = tr.error();
      return res;
    }
  }
  res.mollified = tr.is_mollified();
  res.mollification_delta = tr.mollification_delta();
  res.mollification_margin = tr.mollification_margin();
  std::shared_ptr<const Intrinsic_triangulation<GeomTraits>> input;
  if (options.common_subdivision || options.compare_baseline)
    input = std::make_shared<const Intrinsic_triangulation<GeomTraits>>(tr);
  if (options.common_subdivision) res.input_triangulation = input;
  internal::Run_monitor monitor(options);
  if (options.compare_baseline) internal::run_baseline(*input, energy, options, res, monitor);
  {
    // normal coordinates follow every flip, for the common subdivision
    std::unique_ptr<Normal_coordinates<GeomTraits>> nc;
    if (options.common_subdivision) nc = std::make_unique<Normal_coordinates<GeomTraits>>(tr);
    internal::run_alternation(tr, energy, std::move(uv), options, res, monitor);
    if (nc && res.triangulation) {
      monitor.report(Progress_phase::Common_subdivision); // (built even when stopped)
      internal::extract_texture_data(*input, tr, *nc, energy, res);
    }
  }
  // (the second baseline run only evens out the page faults: not when stopped)
  if (options.compare_baseline && monitor.reason == Stop_reason::None)
    internal::run_baseline(*input, energy, options, res, monitor);
  return res;
}

/// \ingroup PkgIntrinsicParameterizationRef
/// Parameterizes the disk-topology triangle mesh `tm` for `energy` (one of
/// `Harmonic_energy`, `Conformal_energy`, `Symmetric_Dirichlet_energy`,
/// `ARAP_energy`, or a user model of `DistortionEnergy`) and writes the UV of
/// each vertex into `uv_map` (a writable property map from the vertex
/// descriptors of `tm` to a 2D point type constructible from two doubles,
/// e.g. `Epick::Point_2`). With `options.alternation.flips` (default) the
/// intrinsic triangulation is optimized too (Algorithm 1); the UVs are then
/// those of the intrinsic triangulation returned in the result, and the
/// result's common subdivision (`options.common_subdivision`, default)
/// renders them exactly: write it with `IO::write_parameterization()`.
///
/// \tparam NamedParameters a sequence of CGAL named parameters among:
/// - `vertex_point_map`: the positions (default: the internal point map of
///   `tm`), of any CGAL kernel's `Point_3` (e.g. exact constructions);
/// - `vertex_index_map`: distinct indices of the vertices, used to match
///   the corners of the faces to `vertices(tm)` (default:
///   `CGAL::get_initialized_vertex_index_map(tm)`); vertex `i` of the
///   result is the `i`-th vertex of `vertices(tm)` either way;
/// - `geom_traits`: the kernel of the intrinsic triangulation's points and
///   of the result (default: the kernel of the point map's points).
template <class TriangleMesh, class DistortionEnergy, class VertexUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!internal::Is_intrinsic_triangulation<TriangleMesh>::value>>
Parameterization_result<typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type>
parameterize(const TriangleMesh& tm, const DistortionEnergy& energy, VertexUVMap uv_map,
             const Parameterization_options& options = Parameterization_options(),
             const NamedParameters& np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef Parameterization_result<Geom_traits> Result;
  typedef typename boost::property_traits<VertexUVMap>::value_type Point_2;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto refuse = [&](Error_code code, const std::string& message) {
    Result res;
    res.energy_name = DistortionEnergy::name();
    res.energy_divided_by_uv_area = DistortionEnergy::report_divided_by_uv_area;
    res.options = options;
    res.code = code;
    res.message = message;
    return res;
  };
  // a bad option first: it costs less to report than validating the mesh
  const std::string bad_option = parameterization_options_error(options);
  if (!bad_option.empty()) return refuse(Error_code::INVALID_OPTION, bad_option);
  if (options.validate_input) {
    const Validation_result v =
        validate_disk_triangle_mesh(tm, vpm, options.effective_validation());
    if (!v.ok()) return refuse(Error_code::INVALID_INPUT, v.message);
  }
  Intrinsic_triangulation<Geom_traits> tr(tm, vpm, vim);
  Result res = parameterize(tr, energy, UV_map(), options);
  if (res.uv.size() == tr.number_of_vertices()) {
    std::size_t i = 0;
    for (auto v : vertices(tm)) {
      put(uv_map, v, Point_2(res.uv[i].x(), res.uv[i].y()));
      ++i;
    }
  }
  return res;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_PARAMETERIZE_H
