// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Assembly of per-face (3D x 3D) matrices into one sparse matrix over the
// free degrees of freedom (D = 1: one scalar per vertex, e.g. a Laplacian;
// D = 2: both UV coordinates, e.g. a Hessian from the energy traits). The
// pattern and, for every face, the position of each of its entries in the
// compressed value array are computed once; re-assembly is then a zero fill
// plus a scatter, with no search and no allocation, so that Newton can
// refactorize with a reused symbolic analysis. Not documented API.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_SPARSE_ASSEMBLY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_SPARSE_ASSEMBLY_H

#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

template <int D>
class Face_matrix_assembler {
 public:
  static constexpr int N = 3 * D;
  typedef Eigen::Matrix<double, N, N> Local_matrix;

  /// `free_index[D * v + c]` is the row of coordinate c of vertex v, or -1
  /// if that coordinate is fixed; `n_free` rows in all. The free rows must
  /// be numbered in increasing (v, c) order.
  void initialize(const std::vector<Face_data>& faces, const std::vector<int>& free_index,
                  int n_free) {
    m_free = free_index;
    const std::size_t nv = free_index.size() / D;
    // vertex adjacency (self included) in compressed rows, sorted, unique
    std::vector<int> start(nv + 1, 0);
    for (const Face_data& f : faces)
      for (int a = 0; a < 3; ++a)
        start[f.v[a] + 1] += 2;
    for (std::size_t v = 0; v < nv; ++v)
      start[v + 1] += start[v] + 1;
    std::vector<int> adj(start[nv]), fill(start.begin(), start.end() - 1);
    for (std::size_t v = 0; v < nv; ++v)
      adj[fill[v]++] = static_cast<int>(v);
    for (const Face_data& f : faces)
      for (int a = 0; a < 3; ++a) {
        adj[fill[f.v[a]]++] = f.v[(a + 1) % 3];
        adj[fill[f.v[a]]++] = f.v[(a + 2) % 3];
      }
    std::vector<int> nb_start(nv + 1, 0);
    std::size_t out = 0;
    for (std::size_t v = 0; v < nv; ++v) {
      std::sort(adj.begin() + start[v], adj.begin() + start[v + 1]);
      const auto e = std::unique(adj.begin() + start[v], adj.begin() + start[v + 1]);
      const std::size_t len = static_cast<std::size_t>(e - (adj.begin() + start[v]));
      if (out != static_cast<std::size_t>(start[v])) // compact in place (out < start[v])
        std::copy(adj.begin() + start[v], e, adj.begin() + out);
      nb_start[v] = static_cast<int>(out);
      out += len;
    }
    nb_start[nv] = static_cast<int>(out);
    // column c of vertex w: rows of the free coordinates of w's neighbours
    std::vector<int> outer(1, 0), inner;
    inner.reserve(out * D * D);
    for (std::size_t w = 0; w < nv; ++w)
      for (int c = 0; c < D; ++c) {
        if (free_index[D * w + c] < 0) continue;
        CGAL_precondition(free_index[D * w + c] == static_cast<int>(outer.size()) - 1);
        for (int k = nb_start[w]; k < nb_start[w + 1]; ++k)
          for (int c2 = 0; c2 < D; ++c2) {
            const int r = free_index[D * adj[k] + c2];
            if (r >= 0) inner.push_back(r);
          }
        outer.push_back(static_cast<int>(inner.size()));
      }
    CGAL_precondition(static_cast<int>(outer.size()) == n_free + 1);
    m_matrix = Sparse_matrix(n_free, n_free);
    m_matrix.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), m_matrix.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), m_matrix.innerIndexPtr());
    std::fill(m_matrix.valuePtr(), m_matrix.valuePtr() + inner.size(), 0.0);
    const int* po = m_matrix.outerIndexPtr();
    const int* pi = m_matrix.innerIndexPtr();
    auto position = [po, pi](int r, int c) {
      const int* p = std::lower_bound(pi + po[c], pi + po[c + 1], r);
      return static_cast<int>(p - pi);
    };
    m_scatter.assign(faces.size() * N * N, -1);
    for (std::size_t fi = 0; fi < faces.size(); ++fi)
      for (int b = 0; b < N; ++b) {
        const int cb = dof(faces[fi], b);
        if (cb < 0) continue;
        for (int a = 0; a < N; ++a) {
          const int ra = dof(faces[fi], a);
          if (ra >= 0) m_scatter[fi * N * N + b * N + a] = position(ra, cb);
        }
      }
    m_diagonal.resize(n_free);
    for (int i = 0; i < n_free; ++i)
      m_diagonal[i] = position(i, i);
  }

  void set_zero() { std::fill(values(), values() + m_matrix.nonZeros(), 0.0); }

  /// Adds the local matrix of face `fi` (rows/columns in the order of
  /// its corners, D coordinates each).
  void add(std::size_t fi, const Local_matrix& K) {
    const int* s = &m_scatter[fi * N * N];
    double* v = values();
    for (int b = 0; b < N; ++b)
      for (int a = 0; a < N; ++a) {
        const int p = s[b * N + a];
        if (p >= 0) v[p] += K(a, b);
      }
  }

  double diagonal(int i) const { return m_matrix.valuePtr()[m_diagonal[i]]; }
  void add_to_diagonal(double mu) {
    double* v = values();
    for (int p : m_diagonal)
      v[p] += mu;
  }
  /// Copies the diagonal into `d`.
  void get_diagonal(std::vector<double>& d) const {
    d.resize(m_diagonal.size());
    for (std::size_t i = 0; i < m_diagonal.size(); ++i)
      d[i] = m_matrix.valuePtr()[m_diagonal[i]];
  }
  /// Sets the diagonal to d_i + mu · max(d_i, floor).
  void set_regularized_diagonal(const std::vector<double>& d, double mu, double floor) {
    double* v = values();
    for (std::size_t i = 0; i < m_diagonal.size(); ++i)
      v[m_diagonal[i]] = d[i] + mu * std::max(d[i], floor);
  }
  double trace() const {
    double t = 0;
    for (int p : m_diagonal)
      t += m_matrix.valuePtr()[p];
    return t;
  }

  /// Row of local coordinate `a` of face `f` (-1 if fixed).
  int dof(const Face_data& f, int a) const { return m_free[D * f.v[a / D] + a % D]; }

  const Sparse_matrix& matrix() const { return m_matrix; }
  int size() const { return static_cast<int>(m_matrix.rows()); }

 private:
  double* values() { return m_matrix.valuePtr(); }

  std::vector<int> m_free;
  Sparse_matrix m_matrix;
  std::vector<int> m_scatter;
  std::vector<int> m_diagonal;
};

/// Scalar gradient operator of a rest triangle: the row vector grad(w) =
/// (w_i, w_j, w_k) · B for a linear function with corner values w (B is 3x2).
inline Eigen::Matrix<double, 3, 2> scalar_gradient_operator(const Rest_triangle& t) {
  Eigen::Matrix<double, 3, 2> B;
  B.row(0) = -(t.X_inv.row(0) + t.X_inv.row(1));
  B.row(1) = t.X_inv.row(0);
  B.row(2) = t.X_inv.row(1);
  return B;
}

/// Uniform (Tutte) stiffness of a face: half the graph Laplacian of the
/// triangle, so that an edge with two faces gets weight 1.
inline Eigen::Matrix3d uniform_stiffness() {
  Eigen::Matrix3d K;
  K << 1, -0.5, -0.5, -0.5, 1, -0.5, -0.5, -0.5, 1;
  return K;
}

/// The stiffness given to a zero-area triangle in the linear systems of the
/// quadratic energies and of ARAP's global step, times `uniform_stiffness()`.
/// Such a triangle carries no energy, so a vertex that touches only such
/// triangles is not constrained by the energy at all and would make the
/// matrix singular; this spring (dimensionless, like cotan weights, and 10^10
/// times weaker than a well-shaped triangle) decides where such vertices go
/// (near their neighbours) and moves the others by a relative O(1e-10).
constexpr double degenerate_triangle_stiffness = 1e-10;

/// Cotan stiffness matrix of a face, area · B Bᵀ (the Hessian of the
/// harmonic energy for one UV coordinate); for a zero-area triangle
/// `degenerate_triangle_stiffness · uniform_stiffness()`.
inline Eigen::Matrix3d cotan_stiffness(const Rest_triangle& t) {
  if (t.is_degenerate()) return degenerate_triangle_stiffness * uniform_stiffness();
  const Eigen::Matrix<double, 3, 2> B = scalar_gradient_operator(t);
  return t.area * (B * B.transpose());
}

/// The same for both UV coordinates (6x6, order (x_i, y_i, x_j, ...)).
inline Eigen::Matrix<double, 6, 6> degenerate_triangle_stiffness_2() {
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Matrix3d U = degenerate_triangle_stiffness * uniform_stiffness();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      K(2 * a, 2 * b) = K(2 * a + 1, 2 * b + 1) = U(a, b);
  return K;
}

/// The first free row whose diagonal is not positive (its vertex touches
/// only degenerate triangles), or -1.
template <int D>
int first_unconstrained_row(const Face_matrix_assembler<D>& A) {
  for (int i = 0; i < A.size(); ++i)
    if (!(A.diagonal(i) > 0)) return i;
  return -1;
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_SPARSE_ASSEMBLY_H
