// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Pieces shared by the position optimizers: input checks that turn bad
// triangulations and UV maps into error codes naming the element, the
// wall-clock timer, the final bookkeeping of an Optimizer_result, and the
// two direct solves: a scalar Dirichlet problem (harmonic, Tutte: one matrix,
// two right-hand sides) and one exact Newton step of a quadratic energy with
// some coordinates fixed (conformal, other quadratic energies). Not
// documented API.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZER_COMMON_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZER_COMMON_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

class Wall_timer {
 public:
  Wall_timer() : m_start(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }

 private:
  std::chrono::steady_clock::time_point m_start;
};

inline std::ostream& log_stream(const Optimizer_options& opt) {
  return opt.log ? *opt.log : std::cout;
}

inline bool fail(Optimizer_result& r, Optimizer_status s, const std::string& detail) {
  r.status = s;
  r.message = detail.empty() ? std::string(optimizer_status_message(s)) : detail;
  r.converged = false;
  return false;
}

/// Why a triangulation with several connected components cannot be
/// parameterized, naming the first vertex outside the component of vertex 0
/// (a depth-first search, on this failure path only).
template <class GT>
std::string components_message(const Intrinsic_triangulation<GT>& tr) {
  const auto& m = tr.mesh();
  std::vector<char> reached(tr.number_of_vertices(), 0);
  std::vector<typename Intrinsic_triangulation<GT>::vertex_descriptor> stack(1, tr.vertex(0));
  reached[0] = 1;
  while (!stack.empty()) {
    const auto v = stack.back();
    stack.pop_back();
    for (auto w : CGAL::vertices_around_target(m.halfedge(v), m))
      if (!reached[w.idx()]) {
        reached[w.idx()] = 1;
        stack.push_back(w);
      }
  }
  const std::size_t outside =
      static_cast<std::size_t>(std::find(reached.begin(), reached.end(), 0) - reached.begin());
  return "the triangulation has " + std::to_string(tr.number_of_connected_components()) +
         " connected components (vertex " + std::to_string(outside) +
         " is not connected to vertex 0); parameterize one at a time (e.g. after "
         "Polygon_mesh_processing::keep_largest_connected_components())";
}

/// The options are in range (`optimizer_options_error()`) and the
/// triangulation is usable: valid, nonempty, no removed elements, every
/// vertex in a face, one connected component.
template <class GT>
bool check_triangulation(const Intrinsic_triangulation<GT>& tr, const Optimizer_options& options,
                         Optimizer_result& r) {
  const std::string bad_option = optimizer_options_error(options);
  if (!bad_option.empty()) return fail(r, Optimizer_status::INVALID_OPTION, bad_option);
  if (!tr.is_valid()) return fail(r, Optimizer_status::INVALID_TRIANGULATION, tr.error());
  if (tr.number_of_faces() == 0 || tr.number_of_vertices() < 3)
    return fail(r, Optimizer_status::INVALID_TRIANGULATION, "empty triangulation");
  if (tr.mesh().has_garbage())
    return fail(r, Optimizer_status::INVALID_TRIANGULATION,
                "the connectivity has removed elements (call collect_garbage())");
  for (auto v : tr.mesh().vertices())
    if (tr.mesh().halfedge(v) == tr.mesh().null_halfedge() || tr.degree(v) == 0)
      return fail(r, Optimizer_status::INVALID_TRIANGULATION,
                  "vertex " + std::to_string(v.idx()) + " is used by no face");
  if (tr.number_of_connected_components() != 1)
    return fail(r, Optimizer_status::INVALID_TRIANGULATION, components_message(tr));
  return true;
}

/// The boundary loop, with at least three vertices, of a topological disk,
/// or an error.
template <class GT>
bool checked_boundary_loop(const Intrinsic_triangulation<GT>& tr, std::vector<std::size_t>& loop,
                           Optimizer_result& r) {
  Optimizer_status s;
  loop = boundary_loop(tr, &s);
  if (s != Optimizer_status::OK) return fail(r, s, "");
  // one boundary loop: V - E + F = 1 - 2 genus (a disk: 1), e.g. a torus
  // with a hole, whose maps to the plane must fold
  const long chi = static_cast<long>(tr.number_of_vertices()) -
                   static_cast<long>(tr.number_of_edges()) +
                   static_cast<long>(tr.number_of_faces());
  if (chi != 1)
    return fail(r, Optimizer_status::INVALID_TRIANGULATION,
                "not a topological disk: one boundary loop but V - E + F = " + std::to_string(chi) +
                    " (genus " + std::to_string((1 - chi) / 2) + ")");
  if (loop.size() < 3)
    return fail(r, Optimizer_status::BORDER_TOO_SHORT,
                std::to_string(loop.size()) + " boundary vertices");
  return true;
}

/// A given UV map has one finite entry per vertex.
template <class GT>
bool check_uv(const Intrinsic_triangulation<GT>& tr, const UV_map& uv, Optimizer_result& r) {
  if (uv.size() != tr.number_of_vertices())
    return fail(r, Optimizer_status::BAD_INITIAL_UV,
                "it has " + std::to_string(uv.size()) + " entries for " +
                    std::to_string(tr.number_of_vertices()) + " vertices");
  for (std::size_t i = 0; i < uv.size(); ++i)
    if (!uv[i].allFinite())
      return fail(r, Optimizer_status::BAD_INITIAL_UV,
                  "vertex " + std::to_string(i) + " has a non-finite UV");
  return true;
}

/// Every UV triangle is positively oriented (exactly).
template <class GT>
bool check_positive_orientation(const Intrinsic_triangulation<GT>& tr, const UV_map& uv,
                                Optimizer_result& r, Optimizer_status s) {
  const Orientation_count c = count_inverted_triangles(tr, uv);
  if (c.not_positive() == 0) return true;
  return fail(r, s,
              std::to_string(c.inverted) + " inverted and " + std::to_string(c.degenerate) +
                  " degenerate UV triangles, the first is face " +
                  std::to_string(c.first_bad_face));
}

/// Fills energy, UV area, reported energy, inverted count and time.
template <class DistortionEnergy, class GT>
void finish_result(const DistortionEnergy& energy, const Intrinsic_triangulation<GT>& tr,
                   const std::vector<Face_data>& faces, const UV_map& uv, const Wall_timer& timer,
                   Optimizer_result& r) {
  const Energy_value e = evaluate_energy(energy, faces, uv);
  r.energy = e.raw;
  r.uv_area = e.uv_area;
  r.reported_energy = e.reported;
  const Orientation_count oc = count_inverted_triangles(tr, uv);
  r.inverted_triangles = oc.not_positive();
  r.degenerate_triangles = oc.degenerate;
  if (r.ok() && !std::isfinite(r.reported_energy))
    fail(r, Optimizer_status::NON_FINITE_ENERGY, "at the result");
  r.seconds = timer.seconds();
}

/// Scales `uv` about `center` by `s`.
inline void scale_uv(UV_map& uv, const Eigen::Vector2d& center, double s) {
  for (Eigen::Vector2d& p : uv)
    p = center + s * (p - center);
}

/// Surface area (sum over nondegenerate faces).
inline double surface_area(const std::vector<Face_data>& faces) {
  double a = 0;
  for (const Face_data& f : faces)
    a += f.rest.area;
  return a;
}

// Factorizes the SPD matrix `A` with the solver `kind` and solves A X = rhs;
// false with an error in `r` (naming the solver) when either step fails.
template <class Matrix, class Rhs>
bool factorize_and_solve(Linear_solver kind, const Matrix& A, const Rhs& rhs, Eigen::MatrixXd& X,
                         Optimizer_result& r) {
  Sparse_spd_solver solver(kind);
  if (!solver.compute(A))
    return fail(r, Optimizer_status::SOLVER_FAILED,
                std::string(linear_solver_name(solver.kind())) +
                    " factorization failed (matrix not positive definite)");
  if (!solver.solve(rhs, X)) return fail(r, Optimizer_status::SOLVER_FAILED, "non-finite solution");
  return true;
}

/// Solves the scalar problem sum_f w_fᵀ K_f w_f -> min for both UV
/// coordinates, with the vertices marked in `fixed` kept at their `uv`
/// values: one sparse SPD matrix (free vertices only), two right-hand sides.
/// `stiffness(face_index)` returns K_f (3x3, symmetric PSD). When
/// `check_constrained`, a free vertex with zero diagonal (touching only
/// degenerate triangles) is reported as UNCONSTRAINED_VERTEX.
template <class Stiffness>
bool solve_scalar_dirichlet(const std::vector<Face_data>& faces, const std::vector<bool>& fixed,
                            Stiffness stiffness, bool check_constrained, Linear_solver kind,
                            UV_map& uv, Optimizer_result& r) {
  const std::size_t n = uv.size();
  std::vector<int> free_index(n, -1);
  std::vector<std::size_t> free_vertex;
  for (std::size_t v = 0; v < n; ++v)
    if (!fixed[v]) {
      free_index[v] = static_cast<int>(free_vertex.size());
      free_vertex.push_back(v);
    }
  if (free_vertex.empty()) return true;
  const int nf = static_cast<int>(free_vertex.size());
  Face_matrix_assembler<1> A;
  A.initialize(faces, free_index, nf);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nf, 2);
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Eigen::Matrix3d K = stiffness(fi);
    A.add(fi, K);
    for (int a = 0; a < 3; ++a) {
      const int ra = free_index[faces[fi].v[a]];
      if (ra < 0) continue;
      for (int b = 0; b < 3; ++b)
        if (free_index[faces[fi].v[b]] < 0) rhs.row(ra) -= K(a, b) * uv[faces[fi].v[b]].transpose();
    }
  }
  if (check_constrained) {
    const int bad = first_unconstrained_row(A);
    if (bad >= 0)
      return fail(r, Optimizer_status::UNCONSTRAINED_VERTEX,
                  "vertex " + std::to_string(free_vertex[bad]));
  }
  Eigen::MatrixXd X;
  if (!factorize_and_solve(kind, A.matrix(), rhs, X, r)) return false;
  for (int i = 0; i < nf; ++i)
    uv[free_vertex[i]] = X.row(i).transpose();
  return true;
}

/// The exact minimizer of a quadratic energy over the coordinates not
/// marked in `fixed_dof` (size 2n, dof 2v + c), from `uv`: one Newton step,
/// H_FF δ = -g_F(uv), assembled from the traits' Hessians and gradients.
template <class DistortionEnergy>
bool quadratic_solve(const DistortionEnergy& energy, const std::vector<Face_data>& faces,
                     const std::vector<bool>& fixed_dof, Linear_solver kind, UV_map& uv,
                     Optimizer_result& r) {
  const std::size_t n2 = 2 * uv.size();
  std::vector<int> free_index(n2, -1);
  std::vector<std::size_t> free_dof;
  for (std::size_t d = 0; d < n2; ++d)
    if (!fixed_dof[d]) {
      free_index[d] = static_cast<int>(free_dof.size());
      free_dof.push_back(d);
    }
  const int nf = static_cast<int>(free_dof.size());
  if (nf == 0) return true;
  Face_matrix_assembler<2> A;
  A.initialize(faces, free_index, nf);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nf, 1);
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face_data& f = faces[fi];
    const Eigen::Vector2d &a = uv[f.v[0]], &b = uv[f.v[1]], &c = uv[f.v[2]];
    if (f.rest.is_degenerate())
      A.add(fi, degenerate_triangle_stiffness_2()); // see degenerate_triangle_stiffness
    else
      A.add(fi, triangle_energy_hessian(energy, f.rest, a, b, c, false));
    const Eigen::Matrix<double, 6, 1> g = triangle_energy_gradient(energy, f.rest, a, b, c);
    for (int k = 0; k < 6; ++k) {
      const int row = A.dof(f, k);
      if (row >= 0) rhs(row, 0) -= g[k];
    }
  }
  const int bad = first_unconstrained_row(A);
  if (bad >= 0)
    return fail(r, Optimizer_status::UNCONSTRAINED_VERTEX,
                "vertex " + std::to_string(free_dof[bad] / 2));
  Eigen::MatrixXd X;
  if (!factorize_and_solve(kind, A.matrix(), rhs, X, r)) return false;
  for (int i = 0; i < nf; ++i)
    uv[free_dof[i] / 2][free_dof[i] % 2] += X(i, 0);
  return true;
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZER_COMMON_H
