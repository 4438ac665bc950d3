// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Algorithm 1 of the paper: alternate between optimizing the UV positions on
// the current intrinsic triangulation and a pass of admissible,
// energy-decreasing intrinsic flips at fixed UVs, until a pass flips nothing
// (or, by default for the iterative optimizers, until an outer iteration
// gains almost nothing; see `Alternation_options::min_relative_flip_gain`).
// The position optimizer is a callable (see `Position_step_result`), so this
// loop is the same for every energy; `parameterize()` binds the energy's
// default optimizer.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_ALTERNATING_MINIMIZATION_H
#define CGAL_INTRINSIC_PARAMETERIZATION_ALTERNATING_MINIMIZATION_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/Optimizer_kind.h>
#include <CGAL/Intrinsic_parameterization/flips/flip_pass.h>
#include <CGAL/Intrinsic_parameterization/planar_intrinsic_Delaunay.h>

#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// Which intrinsic triangulation the alternation starts from.
enum class Initial_triangulation {
  Input,   ///< the input mesh's own triangulation (the paper's default)
  Delaunay ///< the planar intrinsic Delaunay triangulation (paper Sec. 6)
};

/// What a position step reports back to the alternation.
struct Position_step_result {
  bool ok = true; ///< false: the optimizer failed, `message` says why
  std::string message;
  double energy = 0; ///< raw energy (sum of area × density) after the step
  std::size_t iterations = 0;
  bool converged = true;   ///< false when stopped by an iteration budget or cap
  bool hit_cap = false;    ///< stopped by the optimizer's own iteration cap
  /// Asked to stop (see `Optimizer_options::iteration_callback`): the
  /// alternation ends with this step's UVs.
  bool stopped = false;
};

struct Outer_iteration_record;

/// Options of `alternating_minimization()`.
struct Alternation_options {
  bool flips = true; ///< false: positions only (the baseline)
  Initial_triangulation initial = Initial_triangulation::Input;
  Flip_pass_options flip; ///< order, seed, tau of each flip pass
  /// 0: optimize positions to convergence before each flip pass (Algorithm 1).
  /// K > 0: flip every K inner iterations of an iterative optimizer, from
  /// the first one on, until a converged position step is followed by a
  /// pass without flips. `automatic_flip_every` (default):
  /// `default_flip_every()` of the energy's optimizer.
  std::size_t flip_every = automatic_flip_every;
  /// With `flip_every == 0`: the inner-iteration budget of the position steps
  /// *after* the first one (which always runs to convergence). 0 is the
  /// paper's Algorithm 1 (every re-optimization converges before the next
  /// flip pass); K > 0 interleaves the re-optimization with flip passes every
  /// K inner iterations until a converged step is followed by a pass without
  /// flips, which reaches the same kind of fixed point with far fewer inner
  /// iterations. Ignored for direct (quadratic) solvers.
  std::size_t warm_flip_every = 0;
  /// With `flip_every` K > 0: the first position step runs (without an
  /// iteration budget) until an iteration lowers the energy by at most this
  /// fraction of it, and only then do flip passes start, every K
  /// iterations: flips made during the first large steps from the initial
  /// map are mostly undone later. 0: flips from the first K iterations on.
  /// `automatic_first_flip_decrease` (default):
  /// `default_first_flip_decrease()` of the energy's optimizer.
  double first_flip_decrease = automatic_first_flip_decrease;
  /// Stop when a whole outer iteration (flip pass + re-optimization) lowered
  /// the energy by at most this fraction of it: flips whose gains are at the
  /// level of the optimizer's own tolerance cannot change the result, and
  /// without this test a mesh whose flips each gain ~1e-14 would keep going
  /// until `max_outer`. Only applied between converged position steps.
  double relative_outer_tolerance = 1e-9;
  /// After an outer iteration (not the first) whose position step and flip
  /// pass each lowered the energy by at most this fraction of it, the
  /// positions are optimized to convergence once more (without an iteration
  /// budget) and the alternation stops there, without waiting for a pass
  /// that flips nothing. 0: never (Algorithm 1 as written). The passes of
  /// the tail each make a few flips and gain little, but each costs a new
  /// factorization and the inner iterations that re-converge on the new
  /// triangulation. Both gains are required: while the positions still move
  /// (slowly converging meshes), flip passes of small gain keep enabling
  /// larger ones.
  /// `automatic_min_relative_flip_gain` (default):
  /// `default_min_relative_flip_gain()` of the energy's optimizer.
  double min_relative_flip_gain = automatic_min_relative_flip_gain;
  /// Cap on outer iterations (reported when hit); with an inner budget the
  /// cap also bounds the total inner iterations by `max_outer` × budget.
  /// 0 (default): 100 for Algorithm 1, 100 + 1000 / K when flipping every K
  /// inner iterations (room for the optimizers' default cap of 1000
  /// iterations).
  std::size_t max_outer = 0;
  /// Called at the end of each outer iteration after which the alternation
  /// goes on, with its index and record; returning false stops the
  /// alternation there (`Alternation_result::stopped`) with the current
  /// triangulation and UVs (each flip pass lowers the energy at fixed UVs,
  /// so they are the best so far). Empty (default): never called.
  std::function<bool(std::size_t outer, const Outer_iteration_record&)> outer_callback;

  static constexpr std::size_t automatic_flip_every = static_cast<std::size_t>(-1);
  static constexpr double automatic_first_flip_decrease = -1;
  static constexpr double automatic_min_relative_flip_gain = -1;
};

/// What the `automatic_...` values of `Alternation_options` stand for, by
/// the optimizer of the energy (see `schedule_defaults()`). The
/// measurements behind them: `benchmark/README.md`, section "Alternation:
/// flip schedule defaults".
struct Schedule_defaults {
  /// `flip_every`: every 3 projected Newton iterations and every 10 ARAP
  /// local/global iterations, Algorithm 1 as written (flips after
  /// convergence) for the direct solvers. Flipping during the optimization
  /// lets it converge once to a triangulation at least as good as the one
  /// Algorithm 1 reaches after several re-convergences; ARAP iterations are
  /// cheap next to a flip pass, hence the larger K.
  std::size_t flip_every;
  /// `first_flip_decrease`: 1e-4 for ARAP, which starts from the conformal
  /// map, already close; 0 for projected Newton, whose flips during the
  /// first large steps from Tutte's embedding lead to better minima.
  double first_flip_decrease;
  /// `min_relative_flip_gain`: 1e-5 for the iterative optimizers, 0
  /// (Algorithm 1 as written) for the direct solvers, whose re-optimization
  /// is one solve: the last passes of an iterative alternation each gain
  /// little and cost a re-convergence.
  double min_relative_flip_gain;
};

/// The defaults of the flip schedule for an energy whose optimizer is `kind`.
inline Schedule_defaults schedule_defaults(Optimizer_kind kind) {
  switch (kind) {
  case Optimizer_kind::Newton:
    return {3, 0, 1e-5};
  case Optimizer_kind::Local_global:
    return {10, 1e-4, 1e-5};
  default:
    return {0, 0, 0};
  }
}

/// `schedule_defaults(kind)`'s members, one by one.
inline std::size_t default_flip_every(Optimizer_kind kind) {
  return schedule_defaults(kind).flip_every;
}
inline double default_first_flip_decrease(Optimizer_kind kind) {
  return schedule_defaults(kind).first_flip_decrease;
}
inline double default_min_relative_flip_gain(Optimizer_kind kind) {
  return schedule_defaults(kind).min_relative_flip_gain;
}

/// `options.flip_every`, with `automatic_flip_every` resolved for `kind`.
inline std::size_t resolved_flip_every(const Alternation_options& options, Optimizer_kind kind) {
  return options.flip_every == Alternation_options::automatic_flip_every ? default_flip_every(kind)
                                                                         : options.flip_every;
}
/// `options.first_flip_decrease`, with `automatic_first_flip_decrease`
/// (any negative value) resolved for `kind`.
inline double resolved_first_flip_decrease(const Alternation_options& options,
                                           Optimizer_kind kind) {
  return options.first_flip_decrease < 0 ? default_first_flip_decrease(kind)
                                         : options.first_flip_decrease;
}
/// `options.min_relative_flip_gain`, with `automatic_min_relative_flip_gain`
/// (any negative value) resolved for `kind`.
inline double resolved_min_relative_flip_gain(const Alternation_options& options,
                                              Optimizer_kind kind) {
  return options.min_relative_flip_gain < 0 ? default_min_relative_flip_gain(kind)
                                            : options.min_relative_flip_gain;
}

/// The first field of `o` (or of `o.flip`) out of range, named with its
/// value, or an empty string. NaN is refused everywhere (a NaN threshold
/// would silently disable its stopping rule); the `automatic_...` values and
/// any negative value of the fields that take them stay valid.
inline std::string alternation_options_error(const Alternation_options& o) {
  using internal::option_error;
  const std::string flip = flip_pass_options_error(o.flip);
  if (!flip.empty()) return "Alternation_options::flip: " + flip;
  if (std::isnan(o.first_flip_decrease))
    return option_error("Alternation_options::first_flip_decrease", "a number",
                        o.first_flip_decrease);
  if (!(o.relative_outer_tolerance >= 0))
    return option_error("Alternation_options::relative_outer_tolerance", ">= 0",
                        o.relative_outer_tolerance);
  if (std::isnan(o.min_relative_flip_gain))
    return option_error("Alternation_options::min_relative_flip_gain", "a number",
                        o.min_relative_flip_gain);
  return std::string();
}

/// `options.max_outer`, with 0 resolved for the flip schedule `flip_every`.
inline std::size_t resolved_max_outer(const Alternation_options& options, std::size_t flip_every) {
  if (options.max_outer > 0) return options.max_outer;
  return flip_every > 0 ? 100 + 1000 / flip_every : 100;
}

/// One outer iteration: a position step followed by a flip pass. The last
/// record of a run stopped by `Alternation_options::max_outer` or
/// `Alternation_options::min_relative_flip_gain` is a position step alone,
/// without an iteration budget (its `flip_pass` is empty).
struct Outer_iteration_record {
  double energy_after_positions = 0; ///< raw energy
  double energy_after_flips = 0;     ///< raw energy
  std::size_t position_iterations = 0;
  bool positions_converged = true;
  Flip_pass_statistics flip_pass; ///< flips made and rejected, by reason
  double seconds_positions = 0;
  double seconds_flips = 0;
};

/// Result of `alternating_minimization()`.
struct Alternation_result {
  bool ok = true;
  std::string message;
  Delaunay_flip_statistics initial_delaunay; ///< when starting from the Delaunay triangulation
  double seconds_initial_delaunay = 0;
  std::vector<Outer_iteration_record> iterations;
  double energy = 0; ///< final raw energy
  std::size_t total_flips = 0;
  bool hit_max_outer = false;
  bool stopped_by_outer_tolerance = false; ///< see `Alternation_options::relative_outer_tolerance`
  bool stopped_by_flip_gain = false;       ///< see `Alternation_options::min_relative_flip_gain`
  /// Asked to stop, by a position step (`Position_step_result::stopped`) or
  /// `Alternation_options::outer_callback`: the triangulation and UVs are the
  /// last accepted ones, not necessarily a fixed point.
  bool stopped = false;
  double seconds = 0;
};

/// Runs Algorithm 1 on `tr` (modified in place) and `uv` (indexed by vertex
/// index; the starting UVs, updated in place). Options out of range
/// (`alternation_options_error()`) give `ok == false` with that message,
/// and nothing is done.
///
/// `position_step(tr, uv, max_iterations, pause_decrease)` must optimize
/// `uv` on the current `tr` (warm-started from `uv`), running at most
/// `max_iterations` inner iterations when that is nonzero and returning
/// after an iteration that lowers the energy by at most `pause_decrease`
/// times the energy when that is nonzero (see
/// `Optimizer_options::pause_relative_decrease`), and return a
/// `Position_step_result`.
/// Energy is non-increasing along the records when the position step never
/// increases it. When `max_outer` stops the loop right after a flip pass,
/// one last position step (recorded) makes the UVs optimal for the returned
/// triangulation.
template <class GeomTraits, class Energy, class PositionStep>
Alternation_result alternating_minimization(Intrinsic_triangulation<GeomTraits>& tr,
                                            std::vector<Eigen::Vector2d>& uv, const Energy& energy,
                                            PositionStep&& position_step,
                                            const Alternation_options& options = {}) {
  typedef std::chrono::steady_clock Clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const auto t_start = Clock::now();
  Alternation_result res;
  res.message = alternation_options_error(options);
  if (!res.message.empty()) {
    res.ok = false;
    return res;
  }
  // without flips there is nothing to interleave: positions to convergence
  const std::size_t flip_every =
      options.flips ? resolved_flip_every(options, Energy::default_optimizer) : 0;
  const std::size_t max_outer = resolved_max_outer(options, flip_every);
  const double first_flip_decrease =
      resolved_first_flip_decrease(options, Energy::default_optimizer);
  const double min_flip_gain = resolved_min_relative_flip_gain(options, Energy::default_optimizer);
  if (options.initial == Initial_triangulation::Delaunay) {
    const auto t = Clock::now();
    res.initial_delaunay = make_planar_intrinsic_Delaunay(tr);
    res.seconds_initial_delaunay = seconds_since(t);
  }
  // set by `max_outer` after a pass with flips, or after an outer iteration
  // gaining at most `min_relative_flip_gain`: the next position step runs
  // without a budget and ends the alternation
  bool last_step = false;
  for (std::size_t outer = 0;; ++outer) {
    // with flips every K iterations, the first step runs until its
    // iterations' decreases fall to `first_flip_decrease`
    const bool first_paused = outer == 0 && flip_every > 0 && first_flip_decrease > 0 && !last_step;
    const std::size_t budget =
        first_paused || last_step
            ? 0
            : (flip_every > 0 ? flip_every : (outer == 0 ? 0 : options.warm_flip_every));
    Outer_iteration_record rec;
    auto t = Clock::now();
    const Position_step_result p =
        position_step(tr, uv, budget, first_paused ? first_flip_decrease : 0.0);
    rec.seconds_positions = seconds_since(t);
    if (!p.ok) {
      res.ok = false;
      res.message = p.message;
      res.iterations.push_back(rec);
      break;
    }
    rec.energy_after_positions = p.energy;
    rec.position_iterations = p.iterations;
    rec.positions_converged = p.converged;
    rec.energy_after_flips = p.energy;
    if (p.stopped) {
      res.energy = p.energy;
      res.iterations.push_back(rec);
      res.stopped = true;
      break;
    }
    const double position_gain = outer == 0 ? std::numeric_limits<double>::infinity()
                                            : res.iterations.back().energy_after_flips - p.energy;
    if (last_step) {
      res.energy = p.energy;
      res.iterations.push_back(rec);
      res.stopped_by_flip_gain = !res.hit_max_outer;
      break;
    }
    if (outer > 0 && p.converged && res.iterations.back().positions_converged &&
        res.iterations.back().energy_after_positions - p.energy <=
            options.relative_outer_tolerance * std::abs(p.energy)) {
      // the last outer iteration gained nothing worth another one
      res.energy = p.energy;
      res.iterations.push_back(rec);
      res.stopped_by_outer_tolerance = true;
      break;
    }
    if (options.flips) {
      t = Clock::now();
      rec.flip_pass = flip_pass(tr, uv, energy, options.flip);
      rec.seconds_flips = seconds_since(t);
      if (!rec.flip_pass.error.empty()) { // (a position step that left `uv` the wrong size)
        res.ok = false;
        res.message = rec.flip_pass.error;
        res.iterations.push_back(rec);
        break;
      }
      rec.energy_after_flips = p.energy + rec.flip_pass.energy_change;
      res.total_flips += rec.flip_pass.flips;
    }
    res.energy = rec.energy_after_flips;
    res.iterations.push_back(rec);
    const bool flipped = options.flips && rec.flip_pass.flips > 0;
    // Done when positions converged and no flip was made (with a budget, an
    // unconverged position step continues even without flips).
    if (!flipped && (p.converged || p.hit_cap || (budget == 0 && !first_paused))) break;
    if (options.outer_callback && !options.outer_callback(outer, rec)) {
      res.stopped = true;
      break;
    }
    if (outer + 1 >= max_outer) {
      res.hit_max_outer = true;
      if (!flipped) break;
      last_step = true; // the UVs become optimal for the returned triangulation
      continue;
    }
    last_step = flipped && min_flip_gain > 0 &&
                position_gain <= min_flip_gain * std::abs(p.energy) &&
                -rec.flip_pass.energy_change <= min_flip_gain * std::abs(p.energy);
  }
  res.seconds = seconds_since(t_start);
  return res;
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_ALTERNATING_MINIMIZATION_H
