// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// One entry point for "optimize the UV positions on this triangulation for
// this energy", choosing the optimizer from the energy's `default_optimizer`
// and `structure` at compile time, so that the alternation (Algorithm 1) and user code need
// no per-energy switch and a user-defined energy is picked up by its traits.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZE_POSITIONS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZE_POSITIONS_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/energy_traits.h>
#include <CGAL/Intrinsic_parameterization/internal/parallel.h>
#include <CGAL/Intrinsic_parameterization/optimizers/ARAP_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Conformal_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Harmonic_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Optimizes the UVs of `tr` for `energy` with the optimizer named by
/// `DistortionEnergy::default_optimizer`, specialized by the energy's
/// declared `structure` (`Energy_traits`):
/// - `Fixed_boundary_linear`: `harmonic_map()` for the `Dirichlet`
///   structure, otherwise `minimize_quadratic_fixed_boundary()`;
/// - `Free_boundary_linear`: `conformal_map()` (`Conformal` structure);
/// - `Newton`: `minimize_projected_newton()`;
/// - `Local_global`: `arap_local_global()` (`Rotation_fitting` structure).
/// An energy that asks for an optimizer it cannot use does not compile
/// (`check_energy_is_supported()`).
///
/// `uv` is the start of the iterative optimizers when it is not empty
/// (warm start) and is ignored by the direct solves; it receives the result.
template <class DistortionEnergy, class GT>
Optimizer_result optimize_positions(const DistortionEnergy& energy,
                                    const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                    const Optimizer_options& options = Optimizer_options()) {
  check_energy_is_supported<DistortionEnergy>();
  const internal::Thread_scope threads(
      options.threads, options.blas_threads); // (every optimizer, the direct solves too)
  typedef Energy_traits<DistortionEnergy> Traits;
  if constexpr (Traits::optimizer == Optimizer_kind::Fixed_boundary_linear) {
    if constexpr (Traits::structure == Energy_structure::Dirichlet)
      return harmonic_map(tr, uv, options);
    else
      return minimize_quadratic_fixed_boundary(energy, tr, uv, options);
  } else if constexpr (Traits::optimizer == Optimizer_kind::Free_boundary_linear) {
    return conformal_map(tr, uv, options);
  } else if constexpr (Traits::optimizer == Optimizer_kind::Newton) {
    return minimize_projected_newton(energy, tr, uv, options);
  } else {
    return arap_local_global(tr, uv, options);
  }
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZE_POSITIONS_H
