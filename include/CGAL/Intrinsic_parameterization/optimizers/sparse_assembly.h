// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Assembly of per-face (3D x 3D) matrices into one sparse matrix over the
// free degrees of freedom (D = 1: one scalar per vertex, e.g. a Laplacian;
// D = 2: both UV coordinates, e.g. a Hessian from the energy traits). The
// pattern and, for every face, the position of each of its entries in the
// compressed value array are computed once, in time linear in their number;
// re-assembly is then a zero fill plus a scatter, with no search and no
// allocation, so that Newton can refactorize with a reused symbolic
// analysis. Not documented API.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_SPARSE_ASSEMBLY_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_SPARSE_ASSEMBLY_H

#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/linear_solver.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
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
  /// be numbered in increasing (v, c) order. O(number of entries): the
  /// corners around each vertex give its column(s) and, through a dense
  /// row-to-position table filled per column, every face entry's position
  /// without a search (all buffers are kept for the next call).
  void initialize(const std::vector<Face_data>& faces, const std::vector<int>& free_index,
                  int n_free) {
    m_free = free_index;
    const std::size_t nv = free_index.size() / D;
    const std::size_t nf = faces.size();
    // The corners of the faces, read in the random order of the vertex rings
    // below: a compact copy (12 instead of 56 bytes a face) stays in cache.
    m_face_vertices.resize(nf);
    for (std::size_t fi = 0; fi < nf; ++fi)
      m_face_vertices[fi] = faces[fi].v;
    // the corners (3 * face + k) around each vertex, in compressed rows
    m_corner_start.assign(nv + 1, 0);
    for (const std::array<int, 3>& f : m_face_vertices)
      for (int k = 0; k < 3; ++k)
        ++m_corner_start[f[k] + 1];
    for (std::size_t v = 0; v < nv; ++v)
      m_corner_start[v + 1] += m_corner_start[v];
    m_corners.resize(3 * nf);
    m_cursor.assign(m_corner_start.begin(), m_corner_start.end() - 1);
    for (std::size_t fi = 0; fi < nf; ++fi)
      for (int k = 0; k < 3; ++k)
        m_corners[m_cursor[m_face_vertices[fi][k]]++] = static_cast<int>(3 * fi + k);
    // the neighbours of each vertex, itself included: collected around it
    // without a branch (a corner's vertices are all written, and kept by
    // counting those not seen yet; a corner adds at most its two others),
    // then sorted by a transposition: the relation is symmetric, so appending
    // w to its neighbours' lists in increasing order of w sorts every list
    // (half the time of a small sort per vertex)
    m_mark.assign(nv, -1);
    m_unsorted.resize(nv + 6 * nf + 1);
    m_neighbour_start.resize(nv + 1);
    m_neighbour_start[0] = 0;
    int* list = m_unsorted.data();
    int listed = 0;
    for (std::size_t w = 0; w < nv; ++w) {
      const int wi = static_cast<int>(w);
      m_mark[w] = wi;
      list[listed++] = wi;
      for (int c = m_corner_start[w]; c < m_corner_start[w + 1]; ++c)
        for (int u : m_face_vertices[m_corners[c] / 3]) {
          list[listed] = u;
          listed += m_mark[u] != wi;
          m_mark[u] = wi;
        }
      m_neighbour_start[w + 1] = listed;
    }
    m_neighbours.resize(static_cast<std::size_t>(listed));
    m_cursor.assign(m_neighbour_start.begin(), m_neighbour_start.end() - 1);
    for (std::size_t w = 0; w < nv; ++w)
      for (int k = m_neighbour_start[w]; k < m_neighbour_start[w + 1]; ++k)
        m_neighbours[m_cursor[m_unsorted[k]]++] = static_cast<int>(w);
    std::size_t nnz = 0;
    for (std::size_t w = 0; w < nv; ++w) {
      std::size_t free_rows = 0;
      for (int k = m_neighbour_start[w]; k < m_neighbour_start[w + 1]; ++k)
        for (int c2 = 0; c2 < D; ++c2)
          free_rows += free_index[D * m_neighbours[k] + c2] >= 0;
      for (int c = 0; c < D; ++c)
        nnz += free_index[D * w + c] >= 0 ? free_rows : 0;
    }
    m_matrix = Sparse_matrix(n_free, n_free);
    m_matrix.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    int* outer = m_matrix.outerIndexPtr();
    int* inner = m_matrix.innerIndexPtr();
    std::fill(m_matrix.valuePtr(), m_matrix.valuePtr() + nnz, 0.0);
    m_scatter.assign(nf * N * N, -1);
    m_diagonal.resize(n_free);
    m_position.resize(D * nv); // row dof -> position in the current column
    int col = 0, p = 0;
    for (std::size_t w = 0; w < nv; ++w)
      for (int c = 0; c < D; ++c) {
        if (free_index[D * w + c] < 0) continue;
        CGAL_precondition(free_index[D * w + c] == col);
        outer[col] = p;
        for (int k = m_neighbour_start[w]; k < m_neighbour_start[w + 1]; ++k)
          for (int c2 = 0; c2 < D; ++c2) {
            const int dof = D * m_neighbours[k] + c2;
            if (free_index[dof] < 0) continue;
            inner[p] = free_index[dof];
            m_position[dof] = p++;
          }
        for (int cc = m_corner_start[w]; cc < m_corner_start[w + 1]; ++cc) {
          const std::size_t fi = static_cast<std::size_t>(m_corners[cc] / 3);
          const int b = D * (m_corners[cc] % 3) + c;
          int* s = &m_scatter[fi * N * N + b * N];
          for (int a = 0; a < N; ++a) {
            const int dof = D * m_face_vertices[fi][a / D] + a % D;
            if (free_index[dof] >= 0) s[a] = m_position[dof];
          }
        }
        m_diagonal[col] = m_position[D * w + c];
        ++col;
      }
    CGAL_precondition(col == n_free);
    outer[n_free] = p;
  }

  void set_zero() { std::fill(values(), values() + m_matrix.nonZeros(), 0.0); }

  /// Sets the matrix to the sum of the local matrices of faces [0, `nf`),
  /// where `local(fi, K)` writes face fi's into K and returns true, or
  /// returns false for a face that adds nothing. The local matrices are
  /// computed in parallel (internal/parallel.h), kept per face, then
  /// gathered column by column in parallel, each entry summing its terms in
  /// increasing face order: the same operations, in the same order, as
  /// `set_zero()` followed by `add()` for every face in index order, so the
  /// values are bit-identical to that and for every thread count. (The
  /// per-face buffer costs N² doubles a face; a scatter from several
  /// threads would need atomics on doubles, whose order is not fixed.)
  template <class Local>
  void assemble(std::size_t nf, const Local& local) {
    CGAL_precondition(nf == m_face_vertices.size());
    m_local.resize(nf);
    m_has_local.resize(nf);
    parallel_for_each_index(nf, [&](std::size_t fi) { m_has_local[fi] = local(fi, m_local[fi]); });
    const int* outer = m_matrix.outerIndexPtr();
    double* v = values();
    const std::size_t nv = m_free.size() / D;
    parallel_for_ranges(nv, [&](std::size_t begin, std::size_t end) {
      for (std::size_t w = begin; w < end; ++w)
        for (int c = 0; c < D; ++c) {
          const int col = m_free[D * w + c];
          if (col < 0) continue;
          std::fill(v + outer[col], v + outer[col + 1], 0.0);
          for (int cc = m_corner_start[w]; cc < m_corner_start[w + 1]; ++cc) {
            const std::size_t fi = static_cast<std::size_t>(m_corners[cc] / 3);
            if (!m_has_local[fi]) continue;
            const int b = D * (m_corners[cc] % 3) + c;
            const int* s = &m_scatter[fi * N * N + b * N];
            const Local_matrix& K = m_local[fi];
            for (int a = 0; a < N; ++a)
              if (s[a] >= 0) v[s[a]] += K(a, b);
          }
        }
    });
  }

  /// The corners (3 · face + corner) around vertex `w`, in increasing face
  /// order: [corners() + corner_start()[w], corners() + corner_start()[w + 1]).
  const std::vector<int>& corner_start() const { return m_corner_start; }
  const std::vector<int>& corners() const { return m_corners; }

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
  // assemble()'s local matrices and whether each face has one
  std::vector<Local_matrix> m_local;
  std::vector<char> m_has_local;
  std::vector<int> m_scatter;
  std::vector<int> m_diagonal;
  // initialize()'s buffers
  std::vector<std::array<int, 3>> m_face_vertices;
  std::vector<int> m_corner_start, m_corners, m_cursor, m_mark, m_neighbour_start, m_unsorted,
      m_neighbours, m_position;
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
