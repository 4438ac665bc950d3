// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// ARAP parameterization (paper Eq. 6, Liu et al. 2008) of an intrinsic
// triangulation by local/global iterations with a free boundary. Local step:
// per triangle the rotation closest to its Jacobian, from the same signed SVD
// as ARAP_energy (so an inverted triangle is measured against a rotation, and
// the local step's minimum is exactly the traits' density). Global step: the
// UVs minimizing sum area·1/2|J - R|² for fixed rotations, a Poisson problem
// with the intrinsic cotan Laplacian, whose matrix does not change: it is
// factorized once per call (one vertex pinned for translation) and every
// iteration costs two back-substitutions. Both steps can only lower the
// energy, so it is monotone; Anderson acceleration of the fixed-point map
// (kept only when it lowers the energy further) cuts the number of
// iterations on meshes where local/global converges slowly. Start: the given UV map (warm start),
// or the conformal map, or Tutte's embedding where the conformal map has inverted triangles.
// Injective mode (`Optimizer_options::injective`): the start is checked to be
// positively oriented everywhere (exact predicate), and each iteration
// moves from the current map towards the global step's solution only as far
// as every triangle stays positively oriented (injective_line_search.h).
// Any step in [0, 1] of that segment keeps the energy monotone: for the
// fixed rotations R the global step minimizes a convex quadratic Q_R with
// Q_R(current) = E(current) and E <= Q_R everywhere (E = min over R of Q_R),
// so E(u + t (G - u)) <= Q_R(u + t (G - u)) <= E(u) for t in [0, 1]. An
// accelerated iterate is kept only when it is also positively oriented.
// Bounded steps stall where the unconstrained iteration would invert
// triangles (ARAP has no barrier: the constrained infimum is degenerate), so
// a call that had to bound a step continues with projected Newton on ARAP
// plus a barrier active only below 10% of a triangle's area
// (ARAP_barrier_energy.h), and keeps that result when its ARAP energy is
// lower. Measured on gpparam_camel_head: bounded local/global alone stalls
// at 1.35x the unconstrained energy, with the barrier Newton 1.0004x.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_barrier_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/internal/group_by_key.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Conformal_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_workspace.h>
#include <CGAL/Intrinsic_parameterization/optimizers/injective_line_search.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/optimizer_common.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

namespace internal {

// arap_local_global() in named steps: the start map, the system (pin, free
// rows, per-face gradient operators and cotan stiffness), the Laplacian's
// factorization on the first global step, one local/global step, the
// Anderson-accelerated candidate, and the iteration with its stopping rule.
template <class GT>
class ARAP_local_global {
 public:
  ARAP_local_global(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                    const Optimizer_options& options)
      : m_tr(tr), m_uv(uv), m_options(options), m_log(log_stream(options)),
        m_ws(options.workspace ? *options.workspace : m_local_workspace) {}

  Optimizer_result run() {
    if (check_triangulation(m_tr, m_options, m_r) && start() && set_up_system()) {
      iterate();
      if (m_options.injective && m_r.ok() && m_bounded > 0) refine_with_barrier();
    }
    m_r.seconds = m_timer.seconds();
    if (m_options.verbose && m_started)
      m_log << "arap: " << (m_r.ok() ? "ok" : m_r.message) << ", " << m_r.iterations
            << " iterations, " << (m_r.converged ? "converged" : "not converged")
            << (m_r.hit_iteration_cap ? " (cap)" : "") << " (" << m_accelerated << " accelerated"
            << (m_options.injective ? ", " : "")
            << (m_options.injective
                    ? std::to_string(m_bounded) + " bounded steps, " +
                          std::to_string(m_frozen_steps) + " with frozen vertices, " +
                          std::to_string(m_newton_iterations) + " barrier Newton"
                    : "")
            << "), energy " << m_r.energy << ", " << m_r.inverted_triangles
            << " non-positive triangles, " << m_r.seconds << " s\n";
    return m_r;
  }

 private:
  // The given UVs (warm start), else the conformal map, else Tutte's; in
  // injective mode, verified to be positively oriented (exactly).
  bool start() {
    m_faces = face_data(m_tr);
    m_warm = !m_uv.empty();
    if (m_warm)
      return check_uv(m_tr, m_uv, m_r) &&
             (!m_options.injective ||
              check_positive_orientation(m_tr, m_uv, m_r, Optimizer_status::INITIAL_UV_INVERTED));
    Optimizer_options quiet = m_options;
    quiet.verbose = false;
    quiet.iteration_callback = nullptr; // (its iterations are not ARAP's)
    const Optimizer_result c = conformal_map(m_tr, m_uv, quiet);
    if (c.ok() && c.inverted_triangles == 0) return true;
    if (m_options.verbose)
      m_log << "arap: conformal start " << (c.ok() ? "has inverted triangles" : c.message)
            << ", starting from Tutte\n";
    // (Tutte's map is checked exactly; its scaling to the surface area could
    // in principle round a sliver to zero area)
    return tutte_start(m_tr, m_faces, quiet, m_uv, m_r) &&
           (!m_options.injective ||
            check_positive_orientation(m_tr, m_uv, m_r, Optimizer_status::NOT_INJECTIVE));
  }

  // The first vertex that touches a nondegenerate triangle is pinned; the
  // others are the free rows of the global step.
  bool set_up_system() {
    const std::size_t n = m_uv.size();
    std::size_t pin = n;
    for (const Face_data& f : m_faces)
      if (!f.rest.is_degenerate())
        for (int k = 0; k < 3; ++k)
          pin = std::min(pin, static_cast<std::size_t>(f.v[k]));
    if (pin == n)
      return fail(m_r, Optimizer_status::UNCONSTRAINED_VERTEX,
                  "every triangle is degenerate (zero area)");
    m_free_index.assign(n, -1);
    for (std::size_t v = 0; v < n; ++v)
      if (v != pin) {
        m_free_index[v] = static_cast<int>(m_free_vertex.size());
        m_free_vertex.push_back(v);
      }
    m_nf = static_cast<int>(m_free_vertex.size());
    m_B.resize(m_faces.size());
    m_K.resize(m_faces.size()); // cotan stiffness, also for the factorization
    m_rhs_pin = Eigen::MatrixXd::Zero(m_nf, 2);
    std::vector<double> diagonal(m_nf, 0.0); // of the Laplacian, to find unconstrained rows
    for (std::size_t fi = 0; fi < m_faces.size(); ++fi) {
      const Face_data& f = m_faces[fi];
      m_B[fi] = f.rest.is_degenerate() ? Eigen::Matrix<double, 3, 2>::Zero()
                                       : scalar_gradient_operator(f.rest);
      m_K[fi] = cotan_stiffness(f.rest);
      for (int a = 0; a < 3; ++a) {
        const int ra = m_free_index[f.v[a]];
        if (ra < 0) continue;
        diagonal[ra] += m_K[fi](a, a);
        for (int b = 0; b < 3; ++b)
          if (m_free_index[f.v[b]] < 0)
            m_rhs_pin.row(ra) -= m_K[fi](a, b) * m_uv[f.v[b]].transpose();
      }
    }
    for (int i = 0; i < m_nf; ++i)
      if (!(diagonal[i] > 0))
        return fail(m_r, Optimizer_status::UNCONSTRAINED_VERTEX,
                    "vertex " + std::to_string(m_free_vertex[i]));
    // the corners (3 · face + k) around each vertex in face order, for the
    // local step's sums
    m_corner_start = group_by_key(
        n,
        [&](auto&& emit) {
          for (std::size_t fi = 0; fi < m_faces.size(); ++fi)
            for (int k = 0; k < 3; ++k)
              emit(m_faces[fi].v[k], static_cast<int>(3 * fi + k));
        },
        m_corners);
    m_C.resize(m_faces.size());
    return true;
  }

  // The factorized Laplacian, made on the first global step: a call that
  // stops before any (a start at the energy floor, e.g. a developable
  // surface, in every outer iteration of its alternation) skips the
  // analysis and factorization. False with the result failed if they fail.
  bool factorize_laplacian() {
    if (!m_ws.laplacian.prepare(m_faces, m_free_index, m_nf, m_options.linear_solver, false,
                                m_ws.mutable_statistics()))
      return fail(m_r, Optimizer_status::SOLVER_FAILED,
                  "symbolic analysis of the cotan Laplacian failed");
    m_solver = &m_ws.laplacian.solver();
    // same faces as the last factorization in this workspace: it holds
    if (m_ws.laplacian.same_values() && m_solver->is_factorized()) {
      ++m_ws.mutable_statistics().reused_factorizations;
      return true;
    }
    Face_matrix_assembler<1>& L = m_ws.laplacian.matrix();
    L.set_zero();
    for (std::size_t fi = 0; fi < m_faces.size(); ++fi)
      L.add(fi, m_K[fi]);
    if (!m_solver->factorize(L.matrix())) {
      m_ws.laplacian.invalidate_values();
      return fail(m_r, Optimizer_status::SOLVER_FAILED,
                  std::string(linear_solver_name(m_solver->kind())) +
                      " factorization of the cotan Laplacian failed");
    }
    return true;
  }

  // One local/global step from `from`: m_G = the global solution (free
  // rows). The local step runs in parallel over the faces, then each free
  // row sums its faces' terms in face order (bit-identical for every
  // thread count, see internal/parallel.h).
  bool local_global(const UV_map& from) {
    parallel_for_each_index(m_faces.size(), [&](std::size_t fi) {
      const Face_data& f = m_faces[fi];
      if (f.rest.is_degenerate()) return;
      const Eigen::Matrix2d J = triangle_jacobian(f.rest, from[f.v[0]], from[f.v[1]], from[f.v[2]]);
      const Eigen::Matrix2d R = ARAP_energy::closest_rotation(J);
      // d/dw_c of area·1/2|Bᵀw_c - R_c|² contributes area·B R_cᵀ to the rhs
      m_C[fi] = f.rest.area * (m_B[fi] * R.transpose());
    });
    parallel_for_each_index(static_cast<std::size_t>(m_nf), [&](std::size_t i) {
      const std::size_t v = m_free_vertex[i];
      Eigen::Matrix<double, 1, 2> row = m_rhs_pin.row(static_cast<Eigen::Index>(i));
      for (std::size_t cc = m_corner_start[v]; cc < m_corner_start[v + 1]; ++cc) {
        const std::size_t fi = static_cast<std::size_t>(m_corners[cc] / 3);
        if (!m_faces[fi].rest.is_degenerate()) row += m_C[fi].row(m_corners[cc] % 3);
      }
      m_rhs.row(static_cast<Eigen::Index>(i)) = row;
    });
    return (m_solver || factorize_laplacian()) && m_solver->solve(m_rhs, m_G);
  }

  void write(const Eigen::MatrixXd& X, UV_map& out) const {
    for (int i = 0; i < m_nf; ++i)
      out[m_free_vertex[i]] = X.row(i).transpose();
  }

  // Anderson acceleration of the fixed-point map u -> G(u) (Peng et al.
  // 2018, "Anderson acceleration for geometry optimization and physics
  // simulation"): the accelerated iterate is written to m_uv and kept only
  // when its energy is below `E_plain`, that of the plain local/global step,
  // so the energy stays monotone. True when it is kept (then `E_plain` is
  // its energy).
  bool accelerate(double& E_plain) {
    const Eigen::Map<const Eigen::VectorXd> g(m_G.data(), m_dim), u(m_U.data(), m_dim);
    m_f = g - u;
    if (m_f_prev.size() > 0) { // columns 0, 1, ... then a ring buffer
      m_dF.col(m_next_column) = m_f - m_f_prev;
      m_dG.col(m_next_column) = g - m_g_prev;
      m_stored = std::min(m_stored + 1, m_depth);
      m_next_column = (m_next_column + 1) % m_depth;
    }
    m_f_prev = m_f;
    m_g_prev = g;
    if (m_stored == 0) return false;
    m_qr.compute(m_dF.leftCols(m_stored));
    m_theta = m_qr.solve(m_f);
    Eigen::Map<Eigen::VectorXd>(m_A.data(), m_dim) = g;
    Eigen::Map<Eigen::VectorXd>(m_A.data(), m_dim).noalias() -= m_dG.leftCols(m_stored) * m_theta;
    if (!m_theta.allFinite() || !m_A.allFinite()) return false;
    write(m_A, m_uv);
    if (m_options.injective && !all_positively_oriented(m_faces, m_uv)) return false;
    const double E_aa = raw_energy(m_energy, m_faces, m_uv);
    if (!(E_aa < E_plain)) return false;
    E_plain = E_aa;
    m_U = m_A;
    ++m_accelerated;
    return true;
  }

  // Injective mode: replaces `step` (the global step's solution) by the
  // largest step from m_uv towards it that keeps every triangle positively
  // oriented and the energy at most `E` (see the file comment), and returns
  // its energy (`E` and m_uv itself when no step is found).
  double bounded_step(double E, UV_map& step) {
    m_target = step;
    const Injective_step s = injective_line_search(
        m_faces, m_uv, m_target, m_options.max_step_fraction, E,
        [this](const UV_map& u) { return raw_energy(m_energy, m_faces, u); }, step);
    if (s.bounded) ++m_bounded;
    if (s.frozen) ++m_frozen_steps;
    return s.energy;
  }

  // Injective mode, after a call that had to bound its steps: projected
  // Newton on ARAP_barrier_energy(1, 0.1) from the result (injective, so a
  // valid start of the barrier energy), with the call's iteration budget
  // and pause, and a relative tolerance of at least 1e-6 (positions only on
  // gpparam_camel_head, 1e-9 takes 57 iterations instead of 20 for a 7e-6
  // relatively lower ARAP energy). The gradient test is off: its threshold
  // is in units of the caller's energy. Kept when its ARAP energy is lower;
  // the iterations are added to the call's.
  void refine_with_barrier() {
    Optimizer_options o = m_options;
    o.relative_energy_tolerance = std::max(o.relative_energy_tolerance, 1e-6);
    o.gradient_tolerance = 0;
    UV_map uv = m_uv;
    const Optimizer_result n =
        minimize_projected_newton(ARAP_barrier_energy(1.0, 0.1), m_tr, uv, o);
    if (!n.ok()) {
      if (m_options.verbose) m_log << "arap: barrier Newton failed (" << n.message << ")\n";
      return;
    }
    const double E = raw_energy(m_energy, m_faces, uv);
    if (m_options.verbose)
      m_log << "arap: barrier Newton, " << n.iterations << " iterations, ARAP energy " << E
            << (E < m_r.energy ? "" : " (not lower: discarded)") << "\n";
    if (!(E < m_r.energy)) return;
    m_uv.swap(uv);
    m_r.iterations += n.iterations;
    m_r.converged = n.converged;
    m_r.hit_iteration_cap = n.hit_iteration_cap;
    m_r.energy_history.push_back(E);
    m_newton_iterations = n.iterations;
    finish_result(m_energy, m_tr, m_faces, m_uv, m_timer, m_r);
  }

  // Local/global steps (accelerated when it pays) until the relative
  // decrease of an iteration is at most the tolerance, the energy floor, a
  // pause or the iteration cap.
  void iterate() {
    m_started = true;
    double E = raw_energy(m_energy, m_faces, m_uv);
    const double floor = 1e-12 * surface_area(m_faces);
    m_r.energy_history.push_back(E);
    if (m_options.verbose)
      m_log << "arap (" << linear_solver_name(resolve_linear_solver(m_options.linear_solver))
            << "): start energy " << E << (m_warm ? " (given UVs)" : "") << "\n";
    m_rhs.resize(m_nf, 2);
    // (buffers allocated once: an iteration allocates nothing)
    m_depth = std::max(0, m_options.arap_anderson_depth);
    m_dim = 2 * static_cast<Eigen::Index>(m_nf);
    m_dF.resize(m_dim, m_depth);
    m_dG.resize(m_dim, m_depth);
    m_A.resize(m_nf, 2);
    m_f.resize(m_depth > 0 ? m_dim : 0);
    m_U.resize(m_nf, 2);
    for (int i = 0; i < m_nf; ++i)
      m_U.row(i) = m_uv[m_free_vertex[i]].transpose();
    UV_map uv_plain = m_uv;
    bool stopped = E <= floor;
    if (stopped) m_r.converged = true;
    for (int it = 0; it < m_options.max_iterations && !stopped; ++it) {
      if (!local_global(m_uv)) {
        if (m_r.ok())
          fail(m_r, Optimizer_status::SOLVER_FAILED,
               "non-finite solution at iteration " + std::to_string(it));
        break;
      }
      write(m_G, uv_plain);
      double E_new =
          m_options.injective ? bounded_step(E, uv_plain) : raw_energy(m_energy, m_faces, uv_plain);
      const bool used_aa = m_depth > 0 && accelerate(E_new);
      if (!used_aa) {
        m_uv.swap(uv_plain);
        if (m_options.injective) // the iterate is the bounded step, not m_G
          for (int i = 0; i < m_nf; ++i)
            m_U.row(i) = m_uv[m_free_vertex[i]].transpose();
        else
          m_U = m_G;
      }
      const double decrease = E - E_new;
      E = E_new;
      m_r.energy_history.push_back(E);
      ++m_r.iterations;
      if (m_options.verbose)
        m_log << "  iteration " << m_r.iterations << ": energy " << E
              << (used_aa ? " (accelerated)" : "") << ", " << m_timer.seconds() << " s\n";
      if (decrease <= m_options.relative_energy_tolerance * std::max(std::abs(E), floor) ||
          E <= floor)
        m_r.converged = stopped = true;
      else if (decrease <= m_options.pause_relative_decrease * std::max(std::abs(E), floor))
        stopped = true; // paused
      else if (!continue_after_iteration(m_options, m_r.iterations, E, m_r))
        stopped = true; // asked to stop
    }
    if (m_r.ok() && !stopped) m_r.hit_iteration_cap = true;
    if (m_r.ok()) finish_result(m_energy, m_tr, m_faces, m_uv, m_timer, m_r);
  }

  const Intrinsic_triangulation<GT>& m_tr;
  UV_map& m_uv;
  const Optimizer_options& m_options;
  Wall_timer m_timer;
  Optimizer_result m_r;
  const ARAP_energy m_energy = ARAP_energy();
  std::ostream& m_log;
  Optimizer_workspace m_local_workspace;
  Optimizer_workspace& m_ws;
  std::vector<Face_data> m_faces;
  bool m_warm = false, m_started = false;
  // the system
  std::vector<int> m_free_index;
  std::vector<std::size_t> m_free_vertex;
  int m_nf = 0;
  std::vector<Eigen::Matrix<double, 3, 2>> m_B;
  std::vector<Eigen::Matrix3d> m_K;
  std::vector<std::size_t> m_corner_start; // corners around each vertex: m_corners[start[v]..]
  std::vector<int> m_corners;
  std::vector<Eigen::Matrix<double, 3, 2>> m_C; // the local step's rhs terms per face
  Eigen::MatrixXd m_rhs_pin, m_rhs, m_G;
  Sparse_spd_solver* m_solver = nullptr;
  // Anderson acceleration
  int m_depth = 0, m_stored = 0, m_next_column = 0, m_accelerated = 0;
  // injective mode: the global step's solution, the steps bounded by a degeneracy
  UV_map m_target;
  int m_bounded = 0, m_frozen_steps = 0, m_newton_iterations = 0;
  Eigen::Index m_dim = 0;
  Eigen::MatrixXd m_dF, m_dG, m_A, m_U;
  Eigen::VectorXd m_f, m_f_prev, m_g_prev, m_theta;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> m_qr;
};

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Minimizes the ARAP energy (`ARAP_energy`, sum area · 1/2 |J - R|²) of
/// `tr` with a free boundary by local/global iterations.
/// - start: `uv` if it is not empty (warm start; one finite entry per
///   vertex, inverted triangles allowed, else BAD_INITIAL_UV), otherwise
///   `conformal_map()`, replaced by the area-normalized Tutte embedding if the
///   conformal map has a non-positively oriented triangle;
/// - local step: R_t = `ARAP_energy::closest_rotation(J_t)`;
/// - global step: L u = b(R) for both coordinates, L the intrinsic cotan
///   Laplacian with the smallest-index vertex that touches a nondegenerate
///   triangle pinned at its current UV; L is factorized once per call, at
///   the first global step (not at all when the start is already at the
///   energy floor), or not at all when `options.workspace` holds it for the
///   same triangulation;
/// - acceleration: with `options.arap_anderson_depth` > 0, Anderson
///   acceleration of the local/global fixed-point map, an accelerated iterate
///   being kept only if its energy is below that of the plain step;
/// - stop: relative energy decrease of an iteration at most
///   `options.relative_energy_tolerance` (`converged`, also when the energy
///   is below 1e-12 · surface area), `options.max_iterations`
///   (`hit_iteration_cap`), or a decrease at most
///   `options.pause_relative_decrease` · |E| (neither). The energy is
///   monotone non-increasing.
///
/// - injective mode (`options.injective`): the start (given, conformal or
///   Tutte) must have every triangle positively oriented (exact predicate;
///   else INITIAL_UV_INVERTED for a given map, NOT_INJECTIVE for Tutte's),
///   and each iteration takes the largest step towards the global step's
///   solution, min(1, `options.max_step_fraction` · t_flip) halved as
///   needed, that keeps every triangle positively oriented and does not
///   increase the energy; an accelerated iterate must be positively
///   oriented too. Every iterate, the result included, then has
///   `inverted_triangles == 0`. A triangle that the unconstrained iteration
///   would invert can get very thin: the energy stays above the
///   unconstrained one where the constraint is active.
///
/// Zero-area triangles contribute no energy and get the weak spring of
/// `harmonic_map()` in the Laplacian. Outside the injective mode
/// injectivity is not guaranteed: see `inverted_triangles`.
template <class GT>
Optimizer_result arap_local_global(const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                   const Optimizer_options& options = Optimizer_options()) {
  const internal::Thread_scope threads(options.threads, options.blas_threads);
  return internal::ARAP_local_global<GT>(tr, uv, options).run();
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_ARAP_OPTIMIZER_H
