// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// One entry point for "optimize the UV positions on this triangulation for
// this energy", choosing the optimizer from the energy's `default_optimizer`
// at compile time, so that the alternation (Algorithm 1) and user code need
// no per-energy switch and a user-defined energy is picked up by its traits.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZE_POSITIONS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZE_POSITIONS_H

#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Optimizer_kind.h>
#include <CGAL/Intrinsic_parameterization/optimizers/ARAP_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Conformal_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Harmonic_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Optimizer_options.h>
#include <CGAL/Intrinsic_parameterization/optimizers/uv_map.h>

#include <string>
#include <type_traits>

namespace CGAL {
namespace Intrinsic_parameterization {

/// \ingroup PkgIntrinsicParameterizationOptimizers
/// Optimizes the UVs of `tr` for `energy` with the optimizer named by
/// `DistortionEnergy::default_optimizer`:
/// - `Fixed_boundary_linear`: `harmonic_map()` for `Harmonic_energy`,
///   otherwise `minimize_quadratic_fixed_boundary()`;
/// - `Free_boundary_linear`: `conformal_map()` (`Conformal_energy` only,
///   else UNSUPPORTED_ENERGY);
/// - `Newton`: `minimize_projected_newton()`;
/// - `Local_global`: `arap_local_global()` (`ARAP_energy` only, else
///   UNSUPPORTED_ENERGY).
///
/// `uv` is the start of the iterative optimizers when it is not empty
/// (warm start) and is ignored by the direct solves; it receives the result.
template <class DistortionEnergy, class GT>
Optimizer_result optimize_positions(const DistortionEnergy& energy,
                                    const Intrinsic_triangulation<GT>& tr, UV_map& uv,
                                    const Optimizer_options& options = Optimizer_options()) {
  constexpr Optimizer_kind kind = DistortionEnergy::default_optimizer;
  if constexpr (kind == Optimizer_kind::Fixed_boundary_linear) {
    if constexpr (std::is_same<DistortionEnergy, Harmonic_energy>::value)
      return harmonic_map(tr, uv, options);
    else
      return minimize_quadratic_fixed_boundary(energy, tr, uv, options);
  } else if constexpr (kind == Optimizer_kind::Free_boundary_linear &&
                       std::is_same<DistortionEnergy, Conformal_energy>::value) {
    return conformal_map(tr, uv, options);
  } else if constexpr (kind == Optimizer_kind::Newton) {
    return minimize_projected_newton(energy, tr, uv, options);
  } else if constexpr (kind == Optimizer_kind::Local_global &&
                       std::is_same<DistortionEnergy, ARAP_energy>::value) {
    return arap_local_global(tr, uv, options);
  } else {
    Optimizer_result r;
    internal::fail(r, Optimizer_status::UNSUPPORTED_ENERGY,
                   std::string(DistortionEnergy::name()) + " asks for " +
                       optimizer_kind_name(kind));
    return r;
  }
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_OPTIMIZERS_OPTIMIZE_POSITIONS_H
