// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Options and results shared by every position optimizer (harmonic,
// conformal, Tutte, projected Newton, ARAP local/global). One explicit,
// documented options struct with fluent setters rather than a named-parameter
// pack, because most of these knobs have no CGAL 5.5 named parameter; one
// result struct so that the alternation (Algorithm 1), the command-line tool
// and the benchmarks report the same quantities: a status code with a message
// naming the offending element, the energy in raw and reported conventions,
// iterations, convergence flags and wall-clock time.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZER_OPTIONS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZER_OPTIONS_H

#include <CGAL/Intrinsic_parameterization/internal/option_checks.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Why a position optimizer failed (or `OK`). `optimizer_status_message()`
/// is a `switch` over this enum, so the message table cannot drift from it.
enum class Optimizer_status {
  OK = 0,                ///< success (see `Optimizer_result::converged` for convergence)
  INVALID_TRIANGULATION, ///< the triangulation is invalid, empty or has removed elements
  NO_BOUNDARY,           ///< the triangulation has no boundary (not a disk)
  MULTIPLE_BOUNDARIES,   ///< more than one boundary loop (not a disk)
  BORDER_TOO_SHORT, ///< fewer than three boundary vertices, or zero or non-finite boundary length
  UNCONSTRAINED_VERTEX, ///< a free vertex has no stiffness in a linear system (all faces
                        ///< degenerate)
  BAD_INITIAL_UV,       ///< the given UV map has the wrong size or a non-finite coordinate
  INITIAL_UV_INVERTED,  ///< the given start has an inverted or degenerate UV triangle (barrier
                        ///< energy)
  SOLVER_FAILED,        ///< the sparse factorization failed or produced a non-finite solution
  NOT_INJECTIVE,        ///< the Tutte embedding has a triangle that is not positively oriented
  NON_FINITE_ENERGY,    ///< the energy is not finite at the start or at the result
  INVALID_OPTION        ///< an option is out of range (e.g. a pinned vertex that does not exist)
};

/// A message for each `Optimizer_status`.
inline const char* optimizer_status_message(Optimizer_status s) {
  switch (s) {
  case Optimizer_status::OK:
    return "success";
  case Optimizer_status::INVALID_TRIANGULATION:
    return "invalid triangulation";
  case Optimizer_status::NO_BOUNDARY:
    return "the triangulation has no boundary";
  case Optimizer_status::MULTIPLE_BOUNDARIES:
    return "the triangulation has more than one boundary loop";
  case Optimizer_status::BORDER_TOO_SHORT:
    return "the boundary is too short";
  case Optimizer_status::UNCONSTRAINED_VERTEX:
    return "a free vertex touches only degenerate triangles";
  case Optimizer_status::BAD_INITIAL_UV:
    return "invalid initial UV map";
  case Optimizer_status::INITIAL_UV_INVERTED:
    return "the initial UV map has an inverted or degenerate triangle";
  case Optimizer_status::SOLVER_FAILED:
    return "the sparse linear solver failed";
  case Optimizer_status::NOT_INJECTIVE:
    return "the embedding is not injective";
  case Optimizer_status::NON_FINITE_ENERGY:
    return "the energy is not finite";
  case Optimizer_status::INVALID_OPTION:
    return "invalid option";
  }
  return "unknown status";
}

inline std::ostream& operator<<(std::ostream& os, Optimizer_status s) {
  return os << optimizer_status_message(s);
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The sparse symmetric positive definite solver used by the optimizers
/// (see `Sparse_spd_solver`).
enum class Linear_solver {
  /// with `CGAL_IP_HAVE_CHOLMOD`: `Cholmod_supernodal` for systems of at
  /// least 100k rows when an optimized BLAS is loaded, else
  /// `Cholmod_simplicial` (see `resolve_linear_solver()`); without it Eigen's LDLT
  Automatic,
  Eigen_simplicial_LDLT, ///< `Eigen::SimplicialLDLT` (AMD) through `CGAL::Eigen_solver_traits`
  Cholmod_simplicial,    ///< CHOLMOD's simplicial LDLᵀ (needs `CGAL_IP_HAVE_CHOLMOD`)
  /// CHOLMOD's supernodal LLᵀ (needs it; pays off with a fast BLAS). Note the
  /// license: CHOLMOD's Supernodal module is GPL-2.0+, while the modules the
  /// other choices use (Core, Cholesky, Partition) are LGPL-2.1+.
  Cholmod_supernodal
};

class Optimizer_workspace;

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Options of the position optimizers. Every field has a documented
/// default; the fluent setters return `*this`:
/// \code
/// Optimizer_options opt = Optimizer_options().set_max_iterations(50).set_verbose(true);
/// \endcode
struct Optimizer_options {
  /// Iteration cap of the iterative optimizers (projected Newton, ARAP
  /// local/global). When reached, `Optimizer_result::hit_iteration_cap` is set.
  int max_iterations = 1000;
  /// Convergence: stop when the relative energy decrease of an iteration,
  /// (E_old - E_new) / |E_new|, is at most this, or (Newton) when the
  /// predicted decrease (half the Newton decrement) is at most this times |E|.
  double relative_energy_tolerance = 1e-9;
  /// Pause (return, neither converged nor capped) after the first iteration
  /// that lowers the energy by at most this fraction of it, e.g. to hand
  /// over to a flip pass once the large initial steps are done. 0
  /// (default): never.
  double pause_relative_decrease = 0;
  /// Convergence: stop when the largest absolute gradient entry over the
  /// free UV coordinates is at most this (in energy units per UV unit).
  /// 0 (default) disables the test.
  double gradient_tolerance = 0;
  /// The sparse SPD solver.
  Linear_solver linear_solver = Linear_solver::Automatic;
  /// Threads of the parallel parts (per-face energy, gradient and Hessian
  /// assembly, the ARAP local step, the line searches' energy and
  /// orientation tests): 0 (default) all cores, 1 sequential, n at most n.
  /// The results are bit-identical for every value (deterministic
  /// reductions, see internal/parallel.h). The parallel loops need TBB
  /// (`CGAL_LINKED_WITH_TBB`, CGAL's `CGAL::TBB_support` target); without it
  /// everything runs sequentially, with the same results. `parameterize()`
  /// and `parameterize_atlas()` apply this count to the whole run; the limit
  /// holds process-wide while a call runs (`tbb::global_control`).
  int threads = 0;
  /// Threads of OpenBLAS, which CHOLMOD's supernodal factorization
  /// (`Linear_solver::Cholmod_supernodal`) calls, while a call runs (the
  /// process's count is restored afterwards; no effect with another BLAS or
  /// solver: CHOLMOD simplicial and Eigen call no BLAS). 1 (default):
  /// sequential BLAS, which keeps the results bit-identical for every
  /// `threads`. 0: as many as `threads` (all cores for 0); n: n. Threaded
  /// OpenBLAS is *not* bit-deterministic across thread counts: the supernodal
  /// factorization's last bits change between 1 and 2 BLAS threads
  /// (benchmark/README.md, "bench_threads"). The package never calls BLAS
  /// inside its parallel loops, so the two thread pools do not oversubscribe
  /// the cores.
  int blas_threads = 1;
  /// Print one line per iteration to `log` (or `std::cout` when `log` is null).
  bool verbose = false;
  std::ostream* log = nullptr;
  /// Called after each accepted iteration of the iterative optimizers
  /// (projected Newton, ARAP local/global, the conformal free-boundary
  /// refinement) with the number of iterations so far and the energy of the
  /// current iterate (raw; conformal: divided by the UV area). Returning
  /// false stops the optimizer there: it returns that iterate, with status
  /// `OK` and `Optimizer_result::stopped` set (neither converged nor capped).
  /// Empty (default): never called. `parameterize()` uses it for its
  /// progress callback and time limit.
  std::function<bool(int iteration, double energy)> iteration_callback;

  /// Fixed-boundary methods (harmonic, Tutte): the boundary is placed on
  /// this circle by arc length, starting at the smallest-index boundary
  /// vertex and following the border halfedges at decreasing angle, which
  /// is CGAL's `Circular_border_arc_length_parameterizer_3` convention
  /// (centre (0.5, 0.5), radius 0.5): UV triangles come out counterclockwise.
  Eigen::Vector2d circle_center = Eigen::Vector2d(0.5, 0.5);
  double circle_radius = 0.5;
  /// Tutte: every boundary edge takes at least this fraction of the mean
  /// boundary edge's share of the circle, so that zero-length boundary edges
  /// (e.g. a pole cut open into a chain of coincident vertices) still give
  /// distinct points on the circle, as injectivity requires. Only edges
  /// shorter than this fraction of the mean boundary edge are affected.
  double tutte_min_boundary_spacing = 0.01;

  /// Conformal: the two pinned vertices (vertex indices; both on the
  /// boundary is customary). -1 (default): two boundary vertices far apart
  /// that touch a nondegenerate triangle, found by a double sweep of
  /// Dijkstra's algorithm over the intrinsic edge graph.
  std::array<long, 2> conformal_pins = {{-1, -1}};
  /// Conformal: after the solve, scale the map about the first pin so that
  /// its UV area equals the surface area (the reported energy, divided by
  /// the UV area, does not change; the raw one is then in surface units).
  bool normalize_conformal_area = true;

  /// Projected Newton and injective ARAP: the initial trial step is
  /// min(1, max_step_fraction · t_flip), t_flip the smallest step at which
  /// some UV triangle degenerates.
  double max_step_fraction = 0.8;
  /// Projected Newton: Armijo sufficient-decrease constant.
  double armijo_constant = 1e-4;
  /// Projected Newton: each diagonal entry H_ii of the assembled PSD Hessian
  /// gets `newton_regularization · max(H_ii, 1e-6 · trace(H) / dim)` added,
  /// which removes the translation (and, where the twist modes are clamped,
  /// the rotation) null space; the regularization is increased 100-fold, up
  /// to five times, if the factorization still fails.
  double newton_regularization = 1e-9;
  /// Projected Newton: near convergence (a full or extrapolated step predicting a relative
  /// decrease below 1e-3), try the unprojected Hessian first and keep it
  /// when it is positive definite and gives a descent direction. Clamping
  /// the per-triangle eigenvalues makes projected Newton converge only
  /// linearly where some triangles are locally non-convex (e.g. compressed
  /// symmetric Dirichlet triangles); the sum is still convex near a strict
  /// minimum, and the exact Hessian restores quadratic convergence.
  bool newton_exact_hessian_near_convergence = true;
  /// Projected Newton: after a full step accepted at once, try 2, 4 and 8
  /// times the step (below `max_step_fraction` · t_flip) while the energy
  /// keeps decreasing.
  bool newton_extrapolation = true;
  /// Projected Newton: reuse the factorization of the last iteration's
  /// Hessian (same pattern) as the preconditioner of a few conjugate-gradient
  /// steps on the current one, and refactorize only when they do not reach a
  /// relative residual of 1e-2 within 8 steps (an inexact Newton direction,
  /// still a descent direction; the line search is unchanged); at most one
  /// direction per factorization is solved that way. Off by default: over
  /// 11 corpus meshes of 6k-52k faces with flips it saved 10-30% of the CPU
  /// time on 9, but ended 1e-5 to 3e-4 (relative) higher on 5 and took 27%
  /// more iterations on optcuts_lucy_f24136 (benchmark/README.md, section
  /// "Newton: Hessian reuse").
  bool newton_reuse_factorization = false;
  /// Projected Newton / ARAP without an initial UV map: the Tutte start is
  /// scaled about the circle centre so that its UV area equals the surface
  /// area (SD and ARAP are not scale invariant).
  bool normalize_start_area = true;
  /// ARAP: injective mode. The start must be (given UVs) or is (conformal
  /// map if it has no inverted triangle, else Tutte's embedding) positively
  /// oriented on every triangle by the exact predicate, and every iteration
  /// moves towards its local/global solution only as far as every triangle
  /// stays positively oriented (`max_step_fraction` of the first
  /// degeneracy, see optimizers/injective_line_search.h). Off by default:
  /// it can end at a higher energy than the unconstrained iteration, which
  /// is the paper's ARAP.
  bool injective = false;
  /// ARAP: depth (number of previous iterates) of the Anderson acceleration
  /// of the local/global iterations; 0 gives plain local/global.
  int arap_anderson_depth = 5;
  /// Projected Newton and ARAP: work kept between calls that share this
  /// workspace (see `Optimizer_workspace`, which must be included to create
  /// one); null (default): every call starts from scratch.
  std::shared_ptr<Optimizer_workspace> workspace;

  Optimizer_options& set_max_iterations(int n) {
    max_iterations = n;
    return *this;
  }
  Optimizer_options& set_relative_energy_tolerance(double t) {
    relative_energy_tolerance = t;
    return *this;
  }
  Optimizer_options& set_pause_relative_decrease(double t) {
    pause_relative_decrease = t;
    return *this;
  }
  Optimizer_options& set_gradient_tolerance(double t) {
    gradient_tolerance = t;
    return *this;
  }
  Optimizer_options& set_linear_solver(Linear_solver s) {
    linear_solver = s;
    return *this;
  }
  Optimizer_options& set_threads(int n) {
    threads = n;
    return *this;
  }
  Optimizer_options& set_blas_threads(int n) {
    blas_threads = n;
    return *this;
  }
  Optimizer_options& set_verbose(bool v, std::ostream* os = nullptr) {
    verbose = v;
    log = os;
    return *this;
  }
  Optimizer_options& set_circle(const Eigen::Vector2d& center, double radius) {
    circle_center = center;
    circle_radius = radius;
    return *this;
  }
  Optimizer_options& set_tutte_min_boundary_spacing(double f) {
    tutte_min_boundary_spacing = f;
    return *this;
  }
  Optimizer_options& set_conformal_pins(long a, long b) {
    conformal_pins = {{a, b}};
    return *this;
  }
  Optimizer_options& set_normalize_conformal_area(bool b) {
    normalize_conformal_area = b;
    return *this;
  }
  Optimizer_options& set_max_step_fraction(double f) {
    max_step_fraction = f;
    return *this;
  }
  Optimizer_options& set_armijo_constant(double c) {
    armijo_constant = c;
    return *this;
  }
  Optimizer_options& set_newton_regularization(double r) {
    newton_regularization = r;
    return *this;
  }
  Optimizer_options& set_normalize_start_area(bool b) {
    normalize_start_area = b;
    return *this;
  }
  Optimizer_options& set_newton_extrapolation(bool b) {
    newton_extrapolation = b;
    return *this;
  }
  Optimizer_options& set_newton_reuse_factorization(bool b) {
    newton_reuse_factorization = b;
    return *this;
  }
  Optimizer_options& set_injective(bool b) {
    injective = b;
    return *this;
  }
  Optimizer_options& set_arap_anderson_depth(int m) {
    arap_anderson_depth = m;
    return *this;
  }
  Optimizer_options& set_workspace(std::shared_ptr<Optimizer_workspace> w) {
    workspace = std::move(w);
    return *this;
  }
  Optimizer_options& set_newton_exact_hessian_near_convergence(bool b) {
    newton_exact_hessian_near_convergence = b;
    return *this;
  }
};

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The first field of `o` that is out of range, named with its value, or an
/// empty string when all are valid. The optimizers refuse such options
/// (`Optimizer_status::INVALID_OPTION` with this message) rather than run
/// with them: a NaN or negative tolerance would never stop, a zero radius
/// would collapse the map to a point, a zero step fraction would never move.
/// (`conformal_pins` depend on the triangulation; the conformal optimizer
/// checks them.)
inline std::string optimizer_options_error(const Optimizer_options& o) {
  using internal::finite_at_least;
  using internal::option_error;
  if (o.max_iterations < 0)
    return option_error("Optimizer_options::max_iterations", ">= 0", o.max_iterations);
  if (!finite_at_least(o.relative_energy_tolerance, 0))
    return option_error("Optimizer_options::relative_energy_tolerance", "finite and >= 0",
                        o.relative_energy_tolerance);
  if (!finite_at_least(o.pause_relative_decrease, 0))
    return option_error("Optimizer_options::pause_relative_decrease", "finite and >= 0",
                        o.pause_relative_decrease);
  if (!finite_at_least(o.gradient_tolerance, 0))
    return option_error("Optimizer_options::gradient_tolerance", "finite and >= 0",
                        o.gradient_tolerance);
  if (!std::isfinite(o.circle_center.x()) || !std::isfinite(o.circle_center.y()))
    return option_error("Optimizer_options::circle_center", "finite", o.circle_center.transpose());
  if (!(std::isfinite(o.circle_radius) && o.circle_radius > 0))
    return option_error("Optimizer_options::circle_radius", "finite and > 0", o.circle_radius);
  if (!finite_at_least(o.tutte_min_boundary_spacing, 0))
    return option_error("Optimizer_options::tutte_min_boundary_spacing", "finite and >= 0",
                        o.tutte_min_boundary_spacing);
  if (!(o.max_step_fraction > 0 && o.max_step_fraction <= 1))
    return option_error("Optimizer_options::max_step_fraction", "in (0, 1]", o.max_step_fraction);
  if (!(o.armijo_constant >= 0 && o.armijo_constant < 1))
    return option_error("Optimizer_options::armijo_constant", "in [0, 1)", o.armijo_constant);
  if (!finite_at_least(o.newton_regularization, 0))
    return option_error("Optimizer_options::newton_regularization", "finite and >= 0",
                        o.newton_regularization);
  if (o.threads < 0)
    return option_error("Optimizer_options::threads", ">= 0 (0: all cores)", o.threads);
  if (o.blas_threads < 0)
    return option_error("Optimizer_options::blas_threads", ">= 0 (0: as many as threads)",
                        o.blas_threads);
  if (o.arap_anderson_depth < 0)
    return option_error("Optimizer_options::arap_anderson_depth", ">= 0", o.arap_anderson_depth);
  return std::string();
}

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// What a position optimizer reports.
struct Optimizer_result {
  Optimizer_status status = Optimizer_status::OK;
  /// Detail of the status (names the offending vertex or face on failure;
  /// `optimizer_status_message(status)` is the generic text), or a remark
  /// on success (e.g. why an iteration stopped).
  std::string message;
  /// Raw energy sum_t area_t · D(J_t) at the result (NaN on failure).
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// Energy in the paper's reporting convention (raw, or raw / UV area for
  /// energies with `report_divided_by_uv_area`).
  double reported_energy = std::numeric_limits<double>::quiet_NaN();
  /// Signed UV area sum_t area_t · det J_t (nondegenerate triangles).
  double uv_area = std::numeric_limits<double>::quiet_NaN();
  /// Accepted iterations (1 for a direct solve, 0 if the start was already converged).
  int iterations = 0;
  /// A convergence criterion was met (direct solves: the solve succeeded).
  bool converged = false;
  /// The iteration cap was reached before convergence.
  bool hit_iteration_cap = false;
  /// `Optimizer_options::iteration_callback` asked to stop.
  bool stopped = false;
  /// Wall-clock seconds.
  double seconds = 0;
  /// UV triangles that are not positively oriented at the result (exact test).
  std::size_t inverted_triangles = 0;
  /// Of `inverted_triangles`, those with collinear UV corners (zero area).
  std::size_t degenerate_triangles = 0;
  /// Raw energy at the start and after each iteration (iterative methods).
  std::vector<double> energy_history;

  bool ok() const { return status == Optimizer_status::OK; }
};

namespace internal {
// Calls `o.iteration_callback` (if any) after iteration `iteration` of
// energy `energy`; false (with `r.stopped` set) when it asks to stop.
inline bool continue_after_iteration(const Optimizer_options& o, int iteration, double energy,
                                     Optimizer_result& r) {
  if (!o.iteration_callback || o.iteration_callback(iteration, energy)) return true;
  r.stopped = true;
  return false;
}
} // namespace internal

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZER_OPTIONS_H
