// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Deterministic parallel loops and the one thread-count control of the
// package. With CGAL_LINKED_WITH_TBB (CGAL's macro, defined by its
// CGAL::TBB_support target) the loops run on TBB, what CGAL itself uses for
// `CGAL::Parallel_tag`; without it they run sequentially. Either way, and for
// every thread count, the results are bit-identical: a loop writes only its
// own indices' outputs, and a reduction combines the values of fixed blocks of
// `reduction_block` indices (a partition that depends on the input size only)
// sequentially, in block order, so the order of every floating-point
// operation is fixed. (TBB's own `parallel_reduce` splits where its scheduler
// does, and `parallel_deterministic_reduce` splits by the grain size but
// combines in a tree whose shape the block count decides, not the order we
// want to keep the same as the sequential build's: hence the two steps.)
//
// `Thread_scope` limits TBB (`tbb::global_control`, process-wide while it is
// alive) and sets the threads of OpenBLAS, which CHOLMOD's supernodal
// factorization calls (by default to 1: threaded OpenBLAS is not
// bit-deterministic across thread counts), and restores OpenBLAS's count
// when it ends. The package never calls BLAS from inside a TBB loop, so the
// two never run at the same time and never oversubscribe the cores.
// OpenBLAS's `openblas_set_num_threads` is found with `dlsym` at run time: no
// link dependency on OpenBLAS, and a no-op with the reference BLAS (or any
// other).

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_PARALLEL_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_PARALLEL_H

#include <CGAL/Intrinsic_parameterization/internal/float_environment.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <thread>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#define CGAL_IP_HAVE_DLSYM 1
#endif

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

/// Whether the package was compiled with its parallel loops (TBB).
constexpr bool have_parallel_loops() {
#ifdef CGAL_LINKED_WITH_TBB
  return true;
#else
  return false;
#endif
}

/// The number of threads the parallel loops may use now (1 without TBB).
inline int max_threads() {
#ifdef CGAL_LINKED_WITH_TBB
  // (an arena's concurrency does not show a global_control limit)
  return static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()),
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
#else
  return 1;
#endif
}

/// OpenBLAS's thread-count functions when OpenBLAS is the loaded BLAS
/// (looked up once; null otherwise).
struct OpenBLAS_threads {
  typedef void (*Set)(int);
  typedef int (*Get)();
  Set set = nullptr;
  Get get = nullptr;

  static const OpenBLAS_threads& instance() {
    static const OpenBLAS_threads f = find();
    return f;
  }
  bool found() const { return set != nullptr && get != nullptr; }

 private:
  static OpenBLAS_threads find() {
    OpenBLAS_threads f;
#ifdef CGAL_IP_HAVE_DLSYM
    // the global scope (a program linked with CHOLMOD), else a library
    // already loaded privately (e.g. by a Python extension module)
    void* handles[2] = {RTLD_DEFAULT, dlopen("libopenblas.so.0", RTLD_LAZY | RTLD_NOLOAD)};
    for (void* h : handles) {
      if (!h || f.found()) continue;
      f.set = reinterpret_cast<Set>(dlsym(h, "openblas_set_num_threads"));
      f.get = reinterpret_cast<Get>(dlsym(h, "openblas_get_num_threads"));
    }
    if (!f.found()) f = OpenBLAS_threads();
      // (the handle of dlopen stays open: the functions are used for the
      // whole process, and the library was loaded anyway)
#endif
    return f;
  }
};

/// The number of threads OpenBLAS uses now, or 0 if OpenBLAS is not loaded.
inline int blas_threads() {
  const OpenBLAS_threads& f = OpenBLAS_threads::instance();
  return f.found() ? f.get() : 0;
}

/// Limits the package's parallel loops to `threads` threads (0: leave TBB
/// as it is, i.e. all cores unless the process limited it; 1: sequential)
/// and sets OpenBLAS to `blas_threads` threads (0: as many as `threads`, or
/// the hardware's for 0) while alive; restores OpenBLAS's count at the end.
/// Nested scopes: TBB takes the smallest active limit; OpenBLAS the
/// innermost count.
class Thread_scope {
 public:
  Thread_scope(int threads, int blas_threads) {
#ifdef CGAL_LINKED_WITH_TBB
    if (threads > 0)
      m_control = std::make_unique<tbb::global_control>(
          tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
#endif
    const OpenBLAS_threads& f = OpenBLAS_threads::instance();
    if (!f.found() || threads < 0 || blas_threads < 0) return;
    int blas = blas_threads > 0 ? blas_threads : threads;
    if (blas == 0) blas = static_cast<int>((std::max)(1u, std::thread::hardware_concurrency()));
    const int before = f.get();
    if (before == blas) return;
    m_blas_before = before;
    f.set(blas);
  }
  ~Thread_scope() {
    if (m_blas_before > 0) OpenBLAS_threads::instance().set(m_blas_before);
  }
  Thread_scope(const Thread_scope&) = delete;
  Thread_scope& operator=(const Thread_scope&) = delete;

 private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> m_control;
#endif
  int m_blas_before = 0; // OpenBLAS's count to restore (0: nothing to restore)
};

/// Indices per block of the loops below: small enough to balance two to
/// sixteen threads on 5k-face meshes, large enough that scheduling costs
/// little against the per-face work (tens of nanoseconds and more).
constexpr std::size_t parallel_grain = 1024;
/// Indices per block of a reduction: fixed, so that the order of the
/// floating-point operations depends on the input size only.
constexpr std::size_t reduction_block = 1024;

/// Wall-clock nanoseconds spent in the loops below and their number, for
/// the process (benchmark/bench_threads.cpp measures the parallel fraction
/// with it; statistics only, never part of a result).
struct Parallel_loop_statistics {
  std::atomic<long long> nanoseconds{0};
  std::atomic<long long> loops{0};
  static Parallel_loop_statistics& instance() {
    static Parallel_loop_statistics s;
    return s;
  }
  double seconds() const { return 1e-9 * static_cast<double>(nanoseconds.load()); }
  void reset() {
    nanoseconds = 0;
    loops = 0;
  }
};

class Parallel_loop_timer {
 public:
  Parallel_loop_timer() : m_start(std::chrono::steady_clock::now()) {}
  ~Parallel_loop_timer() {
    Parallel_loop_statistics& s = Parallel_loop_statistics::instance();
    s.nanoseconds += std::chrono::duration_cast<std::chrono::nanoseconds>(
                         std::chrono::steady_clock::now() - m_start)
                         .count();
    ++s.loops;
  }

 private:
  std::chrono::steady_clock::time_point m_start;
};

/// Calls `body(begin, end)` on disjoint ranges covering [0, n), in parallel
/// when it pays. `body` must write only outputs of its own indices.
template <class Body>
void parallel_for_ranges(std::size_t n, const Body& body, std::size_t grain = parallel_grain) {
  const Parallel_loop_timer timer;
#ifdef CGAL_LINKED_WITH_TBB
  if (n > grain && max_threads() > 1) {
    // (a worker thread runs in the IEEE environment of the package's entry
    // points too, whatever its own: internal/float_environment.h)
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        const Default_subnormals_guard ieee_subnormals;
                        body(r.begin(), r.end());
                      });
    return;
  }
#else
  (void)grain;
#endif
  if (n > 0) body(std::size_t(0), n);
}

/// Calls `f(i)` for every i in [0, n) (see `parallel_for_ranges`).
template <class F>
void parallel_for_each_index(std::size_t n, const F& f, std::size_t grain = parallel_grain) {
  parallel_for_ranges(
      n,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
          f(i);
      },
      grain);
}

/// The reduction of `value(i)` over i in [0, n) with `combine`, in a fixed
/// order: each block of `reduction_block` indices is combined left to right
/// from `identity` (in parallel over blocks), then the block results left to
/// right from `identity`. Bit-identical for every thread count, with or
/// without TBB.
template <class T, class Value, class Combine>
T deterministic_reduce(std::size_t n, const T& identity, const Value& value,
                       const Combine& combine) {
  const std::size_t blocks = (n + reduction_block - 1) / reduction_block;
  std::vector<T> partial(blocks, identity);
  parallel_for_each_index(
      blocks,
      [&](std::size_t b) {
        T acc = identity;
        const std::size_t end = std::min(n, (b + 1) * reduction_block);
        for (std::size_t i = b * reduction_block; i < end; ++i)
          acc = combine(acc, value(i));
        partial[b] = acc;
      },
      1);
  T total = identity;
  for (const T& p : partial)
    total = combine(total, p);
  return total;
}

/// Whether `pred(i)` holds for some i in [0, n); the blocks stop early
/// once one found it (the answer does not depend on the order).
template <class Pred>
bool parallel_any_of(std::size_t n, const Pred& pred) {
  std::atomic<bool> found(false);
  parallel_for_ranges(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if ((i - b) % 256 == 0 && found.load(std::memory_order_relaxed)) return;
      if (pred(i)) {
        found.store(true, std::memory_order_relaxed);
        return;
      }
    }
  });
  return found.load();
}

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_PARALLEL_H
