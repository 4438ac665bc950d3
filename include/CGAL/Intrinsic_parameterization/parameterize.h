// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's entry point, in CGAL style: `parameterize(mesh, energy,
// uv_map, options)` builds the intrinsic triangulation of a disk-topology
// triangle mesh, runs Algorithm 1 (or, with flips off, the positions-only
// baseline) with the energy's default optimizer, writes the UVs into the
// user's vertex property map and returns a result with an error code, the
// energy in the reporting convention, per-iteration records and timings, and
// the final intrinsic triangulation.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_PARAMETERIZE_H
#define CGAL_INTRINSIC_PARAMETERIZATION_PARAMETERIZE_H

#include <CGAL/Intrinsic_parameterization/Alternating_minimization.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_workspace.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimize_positions.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/boost/graph/properties.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Intrinsic_parameterization {

/// Error codes of `parameterize()`; `error_code_message()` matches the enum.
enum class Error_code {
  OK = 0,           ///< success
  INVALID_INPUT,    ///< the mesh is not a valid disk-topology triangle mesh (message says where)
  OPTIMIZER_FAILED, ///< a position optimizer failed (message says why)
  INVERTED_RESULT,  ///< finished, but the result has inverted UV triangles where the energy forbids
                    ///< them
  INVALID_OPTION    ///< an option is out of range (message names it); nothing was done
};

inline const char* error_code_message(Error_code c) {
  static const char* const msg[] = {"success", "invalid input mesh", "position optimizer failed",
                                    "the result has inverted UV triangles",
                                    "an option is out of range"};
  return msg[static_cast<int>(c)];
}

inline std::ostream& operator<<(std::ostream& os, Error_code c) {
  return os << error_code_message(c);
}

/// How harmonic and conformal energies use the fact that every
/// energy-decreasing flip is an intrinsic Delaunay flip (paper Sec. 6).
enum class Quadratic_shortcut {
  Automatic, ///< quadratic energies start from the planar intrinsic Delaunay
             ///< triangulation; Algorithm 1 then only verifies (its first flip
             ///< pass finds nothing to flip, or continues as usual if it does)
  Off        ///< use `Alternation_options::initial` as given
};

/// Options of `parameterize()`, with fluent setters.
struct Parameterization_options {
  Alternation_options alternation;
  Optimizer_options optimizer;
  Quadratic_shortcut shortcut = Quadratic_shortcut::Automatic;
  Validation_options validation; ///< e.g. allow_degenerate_faces
  bool validate_input = true;    ///< run `validate_disk_triangle_mesh()` first

  Parameterization_options& set_flips(bool b) { alternation.flips = b; return *this; }
  Parameterization_options& set_initial_triangulation(Initial_triangulation t) {
    alternation.initial = t;
    shortcut = Quadratic_shortcut::Off;
    return *this;
  }
  Parameterization_options& set_flip_order(Flip_order o) { alternation.flip.order = o; return *this; }
  Parameterization_options& set_seed(unsigned s) { alternation.flip.seed = s; return *this; }
  Parameterization_options& set_flip_every(std::size_t k) { alternation.flip_every = k; return *this; }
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
  Parameterization_options& set_shortcut(Quadratic_shortcut s) { shortcut = s; return *this; }
};

/// The result of `parameterize()`.
template <class GeomTraits = CGAL::Epick>
struct Parameterization_result {
  Error_code code = Error_code::OK;
  std::string message;
  const char* energy_name = "";
  double energy = 0;     ///< in the reporting convention (conformal: divided by the UV area)
  double raw_energy = 0; ///< Σ area × density
  double uv_area = 0;
  std::size_t inverted_triangles = 0;  ///< exact orientation on the intrinsic triangles
  std::size_t degenerate_uv_triangles = 0;
  Alternation_result alternation;      ///< per-outer-iteration records
  std::size_t position_iterations = 0; ///< summed over outer iterations
  double seconds_positions = 0, seconds_flips = 0, seconds_total = 0;
  /// What the position steps could reuse from one another (see `Optimizer_workspace`).
  Workspace_statistics workspace;
  /// The final intrinsic triangulation (connectivity + lengths; vertex i <-> input vertex i).
  std::shared_ptr<Intrinsic_triangulation<GeomTraits>> triangulation;
  UV_map uv; ///< the final UVs, indexed by vertex index
  bool ok() const { return code == Error_code::OK; }
};

/// The first option of `options` out of range, named with its value
/// (`alternation_options_error()`, `optimizer_options_error()`), or an empty
/// string; `parameterize()` refuses such options (`Error_code::INVALID_OPTION`)
/// before anything runs.
inline std::string parameterization_options_error(const Parameterization_options& options) {
  const std::string a = alternation_options_error(options.alternation);
  return a.empty() ? optimizer_options_error(options.optimizer) : a;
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
  for (Eigen::Vector2d& p : uv) p = c + s * (p - c);
}
} // namespace internal

/// \ingroup PkgIntrinsicParameterizationRef
/// Parameterizes the intrinsic triangulation `tr` (modified in place: it
/// receives the flips) for `energy`, starting from `uv` when it is not empty
/// (warm start), and returns the result (its `uv` and `triangulation` are
/// filled; `triangulation` is a copy of the final `tr`).
template <class DistortionEnergy, class GeomTraits>
Parameterization_result<GeomTraits>
parameterize(Intrinsic_triangulation<GeomTraits>& tr, const DistortionEnergy& energy, UV_map uv,
             const Parameterization_options& options = Parameterization_options()) {
  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  Parameterization_result<GeomTraits> res;
  res.energy_name = DistortionEnergy::name();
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
  Alternation_options alt = options.alternation;
  if (DistortionEnergy::is_quadratic && options.shortcut == Quadratic_shortcut::Automatic &&
      alt.flips)
    alt.initial = Initial_triangulation::Delaunay;

  // harmonic and conformal: only non-Delaunay edges can lower the energy
  if (std::is_same<DistortionEnergy, Harmonic_energy>::value ||
      std::is_same<DistortionEnergy, Conformal_energy>::value)
    alt.flip.delaunay_prefilter = true;

  Optimizer_options opt = options.optimizer;
  // the position steps share their symbolic analyses, orderings and factorizations
  if (!opt.workspace) opt.workspace = std::make_shared<Optimizer_workspace>();
  // Conformal: keep the pins where the solver puts them during the
  // alternation, so that the raw energy is comparable (monotone) across
  // outer iterations; the reported energy is scale invariant anyway.
  const bool normalize_at_end = DistortionEnergy::report_divided_by_uv_area &&
                                opt.normalize_conformal_area;
  if (DistortionEnergy::report_divided_by_uv_area) opt.normalize_conformal_area = false;

  Optimizer_result last;
  auto position_step = [&](Intrinsic_triangulation<GeomTraits>& t, UV_map& u, std::size_t budget,
                           double pause_decrease) {
    Optimizer_options o = opt;
    if (budget > 0) o.max_iterations = static_cast<int>(budget);
    o.pause_relative_decrease = pause_decrease;
    last = optimize_positions(energy, t, u, o);
    Position_step_result p;
    p.ok = last.ok();
    p.message = last.message;
    p.energy = last.energy;
    p.iterations = static_cast<std::size_t>(last.iterations);
    p.converged = last.converged || DistortionEnergy::is_quadratic;
    p.hit_cap = last.hit_iteration_cap && budget == 0;
    return p;
  };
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
    res.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
    return res;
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
      internal::normalize_uv_area(
          tr, uv,
          unchanged_since_last_step ? last.uv_area : evaluate_energy(energy, tr, uv).uv_area);
    ev = evaluate_energy(energy, tr, uv);
    oc = count_inverted_triangles(tr, uv);
  }
  res.raw_energy = ev.raw;
  res.uv_area = ev.uv_area;
  res.energy = ev.reported;
  res.inverted_triangles = oc.inverted;
  res.degenerate_uv_triangles = oc.degenerate;
  if (DistortionEnergy::is_barrier && (oc.inverted > 0 || oc.degenerate > 0)) {
    res.code = Error_code::INVERTED_RESULT;
    res.message = std::to_string(oc.inverted) + " inverted and " + std::to_string(oc.degenerate) +
                  " degenerate UV triangles";
  }
  res.triangulation = std::make_shared<Intrinsic_triangulation<GeomTraits>>(tr);
  res.uv = std::move(uv);
  res.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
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
/// common subdivision (Common_subdivision.h) renders them exactly.
template <class TriangleMesh, class DistortionEnergy, class VertexUVMap>
Parameterization_result<> parameterize(const TriangleMesh& tm, const DistortionEnergy& energy,
                                       VertexUVMap uv_map,
                                       const Parameterization_options& options =
                                           Parameterization_options()) {
  typedef typename boost::property_traits<VertexUVMap>::value_type Point_2;
  auto refuse = [](Error_code code, const std::string& message) {
    Parameterization_result<> res;
    res.energy_name = DistortionEnergy::name();
    res.code = code;
    res.message = message;
    return res;
  };
  // a bad option first: it costs less to report than validating the mesh
  const std::string bad_option = parameterization_options_error(options);
  if (!bad_option.empty()) return refuse(Error_code::INVALID_OPTION, bad_option);
  if (options.validate_input) {
    const Validation_result v = validate_disk_triangle_mesh(tm, options.validation);
    if (!v.ok()) return refuse(Error_code::INVALID_INPUT, v.message);
  }
  Intrinsic_triangulation<> tr(tm);
  Parameterization_result<> res = parameterize(tr, energy, UV_map(), options);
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
