// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The package's entry points run in IEEE 754's default handling of
// subnormal numbers, whatever the caller set. With flush-to-zero (FTZ) or
// denormals-are-zero (DAZ) on — common in game engines and audio code, and
// set by -ffast-math's startup code — a subnormal length compares equal to
// 0, so a valid triangle looks degenerate, and the exact predicates'
// interval filters (CGAL::Interval_nt) lose their guarantee. The guard
// clears both bits of the SSE control register (MXCSR, x86-64) for its
// lifetime and restores the caller's register afterwards; elsewhere it does
// nothing and the default environment is a documented precondition.
// Rounding modes are CGAL::Protect_FPU_rounding's business, not this one's.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_FLOAT_ENVIRONMENT_H
#define CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_FLOAT_ENVIRONMENT_H

#if defined(__SSE2__) || defined(_M_X64)
#include <xmmintrin.h>
#define CGAL_IP_HAVE_MXCSR 1
#endif

namespace CGAL {
namespace Intrinsic_parameterization {
namespace internal {

class Default_subnormals_guard {
 public:
#ifdef CGAL_IP_HAVE_MXCSR
  static constexpr unsigned flush_to_zero = 0x8000, denormals_are_zero = 0x0040;
  Default_subnormals_guard() : m_saved(_mm_getcsr()) {
    if (m_saved & (flush_to_zero | denormals_are_zero))
      _mm_setcsr(m_saved & ~(flush_to_zero | denormals_are_zero));
  }
  ~Default_subnormals_guard() {
    if (_mm_getcsr() != m_saved) _mm_setcsr(m_saved);
  }

 private:
  unsigned m_saved;
#endif

 public:
  Default_subnormals_guard(const Default_subnormals_guard&) = delete;
  Default_subnormals_guard& operator=(const Default_subnormals_guard&) = delete;
#ifndef CGAL_IP_HAVE_MXCSR
  Default_subnormals_guard() = default;
#endif
};

} // namespace internal
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_INTERNAL_FLOAT_ENVIRONMENT_H
