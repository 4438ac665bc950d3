// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Sparse symmetric positive definite solves for the position optimizers,
// through CGAL's solver traits (CGAL::Eigen_solver_traits) so that a user can
// plug another Eigen-compatible factorization. Unlike the traits' own
// `linear_solver()`, which recomputes everything per call, the symbolic
// analysis (ordering, elimination tree) and the numeric factorization are
// separate steps: Newton refactorizes a matrix of fixed pattern every
// iteration, ARAP factorizes once and solves many times, and a flip pass
// that keeps the pattern can reuse the analysis. Eigen's SimplicialLDLT is
// always available; CHOLMOD's Cholesky when CGAL_IP_HAVE_CHOLMOD is defined
// (the CMake target ip_internal_flags does so when it finds it); CHOLMOD's
// supernodal factorization needs an optimized BLAS to pay off
// (measurements: benchmark/README.md, section "Linear solvers").

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_LINEAR_SOLVER_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_LINEAR_SOLVER_H

#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_IP_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#endif

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The sparse matrix type of the optimizers (column-major, `double`), the
/// Eigen type behind `CGAL::Eigen_sparse_matrix<double>`.
typedef CGAL::Eigen_sparse_matrix<double>::EigenType Sparse_matrix;

/// Solver traits of Eigen's simplicial LDLT (always available).
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Sparse_matrix>> Eigen_LDLT_solver_traits;
#ifdef CGAL_IP_HAVE_CHOLMOD
namespace internal {
/// Eigen's CHOLMOD Cholesky factorization that can also hand out the
/// fill-reducing permutation of its symbolic analysis and analyse another
/// pattern of the same size with a given permutation. A few intrinsic flips
/// change a few entries of the pattern, so the old ordering stays a good
/// one, and reusing it skips the ordering step, which dominates the
/// analysis (nested dissection costs several numeric factorizations).
class Cholmod_reordering_decomposition : public Eigen::CholmodDecomposition<Sparse_matrix> {
 public:
  /// The permutation of the last analysis (empty if there is none).
  std::vector<int> permutation() const {
    if (!m_cholmodFactor || !m_cholmodFactor->Perm) return {};
    const int* p = static_cast<const int*>(m_cholmodFactor->Perm);
    return std::vector<int>(p, p + m_cholmodFactor->n);
  }
  /// The last analysis chose a supernodal factor.
  bool is_supernodal() const { return m_cholmodFactor && m_cholmodFactor->is_super; }
  /// `analyzePattern(A)` with the ordering `perm` (a permutation of the
  /// rows of `A`) instead of a computed one.
  void analyze_with_permutation(const Sparse_matrix& A, std::vector<int>& perm) {
    cholmod_common& c = cholmod();
    if (m_cholmodFactor) {
      cholmod_free_factor(&m_cholmodFactor, &c);
      m_cholmodFactor = nullptr;
    }
    const int nmethods = c.nmethods, ordering = c.method[0].ordering;
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_GIVEN;
    cholmod_sparse a = Eigen::viewAsCholmod(A.selfadjointView<Eigen::Lower>());
    m_cholmodFactor = cholmod_analyze_p(&a, perm.data(), nullptr, 0, &c);
    c.nmethods = nmethods;
    c.method[0].ordering = ordering;
    m_isInitialized = true;
    m_info = m_cholmodFactor ? Eigen::Success : Eigen::NumericalIssue;
    m_analysisIsOk = m_cholmodFactor != nullptr;
    m_factorizationIsOk = false;
  }
};
} // namespace internal

/// Solver traits of CHOLMOD's Cholesky factorization (with
/// `CGAL_IP_HAVE_CHOLMOD`); simplicial or supernodal, and the ordering, are
/// set on `solver().cholmod()`.
typedef CGAL::Eigen_solver_traits<internal::Cholmod_reordering_decomposition>
    Cholmod_solver_traits;
#endif

/// Whether the solver `s` is compiled in (`Automatic` always is).
inline bool is_linear_solver_available(Linear_solver s) {
#ifdef CGAL_IP_HAVE_CHOLMOD
  (void)s;
  return true;
#else
  return s == Linear_solver::Automatic || s == Linear_solver::Eigen_simplicial_LDLT;
#endif
}

namespace internal {

/// Whether the BLAS in this process is an optimized one (OpenBLAS, Intel
/// MKL or BLIS), which CHOLMOD's supernodal factorization needs to pay off:
/// the library that defines `dgemm_` (or one of its dependencies) defines
/// one of their identifying functions. Decided once per process (the same
/// input then gets the same factorization, run to run). Written by hand:
/// neither CHOLMOD nor Eigen says which BLAS they call. POSIX `dlsym` /
/// `dladdr` (glibc >= 2.34 has them in libc, older ones need `-ldl`);
/// elsewhere false.
inline bool optimized_blas_is_loaded() {
#if defined(__unix__) || defined(__APPLE__)
  static const bool optimized = [] {
    void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
    Dl_info info;
    if (!dgemm || !dladdr(dgemm, &info) || !info.dli_fname) return false;
    void* blas = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    if (!blas) return false;
    bool found = false;
    for (const char* name : {"openblas_get_config", "mkl_get_version", "bli_info_get_version_str"})
      found = found || dlsym(blas, name) != nullptr;
    dlclose(blas);
    return found;
  }();
  return optimized;
#else
  return false;
#endif
}

} // namespace internal

/// The solver `Automatic` (or an unavailable choice) stands for: with
/// CHOLMOD, its supernodal factorization when the BLAS is an optimized one
/// (`internal::optimized_blas_is_loaded()`), else its simplicial one. A
/// `Sparse_spd_solver` built with `Automatic` then still factorizes
/// systems of fewer than 100k rows simplicially (faster there). On the
/// 640k-vertex cotan Laplacian of the scale benchmark, supernodal with
/// OpenBLAS (one thread) factorizes 4.3 times faster than simplicial
/// (benchmark/README.md, section "Linear solvers").
inline Linear_solver resolve_linear_solver(Linear_solver s) {
#ifdef CGAL_IP_HAVE_CHOLMOD
  if (s != Linear_solver::Automatic) return s;
  return internal::optimized_blas_is_loaded() ? Linear_solver::Cholmod_supernodal
                                              : Linear_solver::Cholmod_simplicial;
#else
  (void)s;
  return Linear_solver::Eigen_simplicial_LDLT;
#endif
}

inline const char* linear_solver_name(Linear_solver s) {
  switch (s) {
  case Linear_solver::Automatic:
    return "automatic";
  case Linear_solver::Eigen_simplicial_LDLT:
    return "eigen_simplicial_ldlt";
  case Linear_solver::Cholmod_simplicial:
    return "cholmod_simplicial";
  case Linear_solver::Cholmod_supernodal:
    return "cholmod_supernodal";
  }
  return "unknown";
}

inline std::ostream& operator<<(std::ostream& os, Linear_solver s) {
  return os << linear_solver_name(s);
}

namespace internal {

// A factorization succeeded *and* the matrix is positive definite: an LDLT
// accepts indefinite matrices, so its pivots are checked.
template <class EigenSolver>
bool factorization_is_spd(const EigenSolver& s) {
  return s.info() == Eigen::Success;
}
inline bool factorization_is_spd(const Eigen::SimplicialLDLT<Sparse_matrix>& s) {
  return s.info() == Eigen::Success && s.vectorD().size() > 0 && s.vectorD().minCoeff() > 0;
}
#ifdef CGAL_IP_HAVE_CHOLMOD
// CHOLMOD's simplicial LDLᵀ accepts negative pivots; the log-determinant
// (a sum of log D_ii, or of 2 log L_ii) is finite only for positive ones.
inline bool factorization_is_spd(const Eigen::CholmodDecomposition<Sparse_matrix>& s) {
  return s.info() == Eigen::Success && std::isfinite(s.logDeterminant());
}
#endif

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// A sparse SPD factorization with separate symbolic analysis and numeric
/// factorization, wrapping a CGAL solver traits class whose `solver()` is
/// an Eigen sparse direct solver (with `analyzePattern()`, `factorize()`,
/// `solve()`, `info()`), e.g. `Eigen_LDLT_solver_traits`.
///
/// \tparam SolverTraits e.g. `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Sparse_matrix>>`.
template <class SolverTraits>
class Sparse_spd_factorization {
 public:
  typedef SolverTraits Solver_traits;

  /// The wrapped traits (e.g. to tune the Eigen solver).
  Solver_traits& solver_traits() { return m_traits; }

  /// Symbolic analysis of the pattern of `A` (lower triangle used; the
  /// matrix may store both triangles). Valid for every later `factorize()`
  /// of a matrix with the same pattern.
  bool analyze_pattern(const Sparse_matrix& A) {
    return analyze_pattern_by(A, [&A](auto& solver) { solver.analyzePattern(A); });
  }
  /// Symbolic analysis of the pattern of `A` done by `analyze(solver())`,
  /// e.g. with a given ordering.
  template <class Analyze>
  bool analyze_pattern_by(const Sparse_matrix& A, Analyze analyze) {
    analyze(m_traits.solver());
    m_analyzed = m_traits.solver().info() == Eigen::Success;
    m_factorized = false;
    m_n = A.rows();
    return m_analyzed;
  }
  /// Numeric factorization of `A` (same pattern as the analysed one).
  /// False if it fails or `A` is not positive definite.
  bool factorize(const Sparse_matrix& A) {
    if (!m_analyzed || A.rows() != m_n) return false;
    m_traits.solver().factorize(A);
    m_factorized = internal::factorization_is_spd(m_traits.solver());
    return m_factorized;
  }
  /// `analyze_pattern(A) && factorize(A)`.
  bool compute(const Sparse_matrix& A) { return analyze_pattern(A) && factorize(A); }
  /// X = A⁻¹ B for the factorized A (any number of columns). False on
  /// failure or a non-finite result.
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) {
    if (!m_factorized || B.rows() != m_n) return false;
    X = m_traits.solver().solve(B);
    return m_traits.solver().info() == Eigen::Success && X.allFinite();
  }
  bool is_analyzed() const { return m_analyzed; }
  bool is_factorized() const { return m_factorized; }

 private:
  Solver_traits m_traits;
  bool m_analyzed = false, m_factorized = false;
  Eigen::Index m_n = -1;
};

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// The run-time choice between the built-in SPD factorizations
/// (`Linear_solver`); the API of `Sparse_spd_factorization`. A choice that
/// is not compiled in falls back to Eigen's simplicial LDLT (see `kind()`).
/// With `many_factorizations`, `analyze_pattern(A)` orders by nested
/// dissection (`CHOLMOD_NESDIS`: METIS and constrained AMD), whose analysis
/// is slower but whose factor is sparser; otherwise (one factorization, e.g.
/// a harmonic map) by AMD. `analyze_pattern(A, nested_dissection)` chooses
/// per call (the optimizers' `Optimizer_workspace` does, by size). Eigen's
/// LDLT always orders by AMD.
class Sparse_spd_solver {
 public:
  explicit Sparse_spd_solver(Linear_solver s = Linear_solver::Automatic,
                             bool many_factorizations = false)
      : m_kind(resolve_linear_solver(s)) {
#ifdef CGAL_IP_HAVE_CHOLMOD
    cholmod_common& c = m_cholmod.solver_traits().solver().cholmod();
    c.nmethods = 1;
    c.method[0].ordering = many_factorizations ? CHOLMOD_NESDIS : CHOLMOD_AMD;
    m_automatic = s == Linear_solver::Automatic && m_kind == Linear_solver::Cholmod_supernodal;
    c.supernodal =
        m_kind == Linear_solver::Cholmod_supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
    c.print = 0; // a matrix that is not positive definite is reported by the return value
#else
    (void)many_factorizations;
#endif
  }

  /// The solver actually used (for `Automatic` with an optimized BLAS:
  /// supernodal, or simplicial when the last analysis was of fewer than
  /// 100k rows).
  Linear_solver kind() const {
    return m_automatic && m_simplicial_factor ? Linear_solver::Cholmod_simplicial : m_kind;
  }

  bool analyze_pattern(const Sparse_matrix& A) {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod()) {
      choose_factor(A);
      return analyzed(m_cholmod.analyze_pattern(A));
    }
#endif
    return m_ldlt.analyze_pattern(A);
  }
  /// `analyze_pattern(A)` ordered by AMD (`nested_dissection` false) or by
  /// nested dissection, whatever the constructor chose (CHOLMOD; Eigen's
  /// LDLT always orders by AMD).
  bool analyze_pattern(const Sparse_matrix& A, bool nested_dissection) {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod()) {
      cholmod_common& c = m_cholmod.solver_traits().solver().cholmod();
      const int kept = c.method[0].ordering;
      c.method[0].ordering = nested_dissection ? CHOLMOD_NESDIS : CHOLMOD_AMD;
      choose_factor(A);
      const bool ok = m_cholmod.analyze_pattern(A);
      c.method[0].ordering = kept;
      return analyzed(ok);
    }
#else
    (void)nested_dissection;
#endif
    return analyze_pattern(A);
  }
  bool factorize(const Sparse_matrix& A) {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod()) return m_cholmod.factorize(A);
#endif
    return m_ldlt.factorize(A);
  }
  bool compute(const Sparse_matrix& A) {
    return analyze_pattern(A) && factorize(A);
  }
  bool solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod()) return m_cholmod.solve(B, X);
#endif
    return m_ldlt.solve(B, X);
  }
  bool is_analyzed() const {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod()) return m_cholmod.is_analyzed();
#endif
    return m_ldlt.is_analyzed();
  }
  bool is_factorized() const {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod()) return m_cholmod.is_factorized();
#endif
    return m_ldlt.is_factorized();
  }

  /// The fill-reducing ordering of the last analysis, for
  /// `analyze_pattern(A, ordering)`; empty for Eigen's LDLT, which always
  /// computes its own.
  std::vector<int> ordering() {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod() && m_cholmod.is_analyzed())
      return m_cholmod.solver_traits().solver().permutation();
#endif
    return {};
  }
  /// The number of nonzeros of the factor predicted by the last analysis
  /// (CHOLMOD; 0 for Eigen's LDLT).
  double predicted_fill() {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod() && m_cholmod.is_analyzed())
      return m_cholmod.solver_traits().solver().cholmod().lnz;
#endif
    return 0;
  }
  /// Symbolic analysis of `A` with the fill-reducing `ordering` of an
  /// earlier analysis of a matrix of the same size (CHOLMOD); without one
  /// (empty, another size, or Eigen's LDLT) `analyze_pattern(A)`.
  bool analyze_pattern(const Sparse_matrix& A, std::vector<int> ordering) {
#ifdef CGAL_IP_HAVE_CHOLMOD
    if (is_cholmod() && static_cast<Eigen::Index>(ordering.size()) == A.rows()) {
      choose_factor(A);
      return analyzed(m_cholmod.analyze_pattern_by(
          A, [&](auto& solver) { solver.analyze_with_permutation(A, ordering); }));
    }
#endif
    return analyze_pattern(A);
  }

 private:
  bool is_cholmod() const {
    return m_kind != Linear_solver::Eigen_simplicial_LDLT;
  }
#ifdef CGAL_IP_HAVE_CHOLMOD
  // `Automatic` with an optimized BLAS: supernodal from
  // `automatic_supernodal_rows` rows on, simplicial below. Measured with
  // bench_cholmod_modes (CPU seconds, OpenBLAS on one thread): supernodal
  // factorizes the 640k-row cotan Laplacian 4.3x faster, 20-25% faster the
  // 52k- and 80k-row Newton matrices (nested dissection) and 2.3x slower a
  // 10k-row Laplacian; parameterize() with flips for symmetric Dirichlet took
  // 1.5-3.5x the CPU time with supernodal on 6k-10k-face meshes, and the
  // 52k-68k-row ones were faster on one mesh and slower on another
  // (benchmark/README.md, section "Linear solvers"). CHOLMOD's own switch
  // (`CHOLMOD_AUTO`: 40 flops per factor entry) picked supernodal on all.
  static constexpr Eigen::Index automatic_supernodal_rows = 100000;
  void choose_factor(const Sparse_matrix& A) {
    if (!m_automatic) return;
    m_cholmod.solver_traits().solver().cholmod().supernodal =
        A.rows() >= automatic_supernodal_rows ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  }
  // records which factor CHOLMOD chose (`kind()`); returns `ok`
  bool analyzed(bool ok) {
    m_simplicial_factor = !m_cholmod.solver_traits().solver().is_supernodal();
    return ok;
  }
#endif

  Linear_solver m_kind;
  bool m_automatic = false;         // CHOLMOD chooses supernodal or simplicial per analysis
  bool m_simplicial_factor = false; // ... and the last one chose simplicial
  Sparse_spd_factorization<Eigen_LDLT_solver_traits> m_ldlt;
#ifdef CGAL_IP_HAVE_CHOLMOD
  Sparse_spd_factorization<Cholmod_solver_traits> m_cholmod;
#endif
};

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_LINEAR_SOLVER_H
