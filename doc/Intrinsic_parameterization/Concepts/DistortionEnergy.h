/*!
\ingroup PkgIntrinsicParameterizationConcepts
\cgalConcept

The concept `DistortionEnergy` describes a per-triangle distortion density
D(J) of the 2x2 Jacobian J of the map from a (possibly intrinsic) surface
triangle to its image in the plane, together with the static properties the
optimizers and the flip pass need to treat it correctly.

The energy of a parameterization is the sum over triangles of
(surface area) · D(J) (paper Eq. 2), where, for a triangle (i, j, k) with
edge lengths (l_ij, l_jk, l_ki) laid out in the plane as x_i, x_j, x_k and
UVs u_i, u_j, u_k,

    J = [u_j - u_i, u_k - u_i] · [x_j - x_i, x_k - x_i]^-1

(surface to plane; the paper's J_t^-1). Densities are isotropic in all the
models below: functions of the signed singular values s1 >= |s2| of J, with
s2 < 0 iff det J < 0. `CGAL::Intrinsic_parameterization::triangle_energy()`
and its companions evaluate any model per triangle from lengths and UVs;
`CGAL::Intrinsic_parameterization::Isotropic_energy_base` implements the
three member functions below from psi(s1, s2) and its derivatives, so a new
energy (see the example `custom_energy_MIPS.cpp`) is one small class.

Degenerate input: `density()` never returns NaN for a finite J. A barrier
energy (`is_barrier`) returns +infinity for det J <= 0, and then its gradient
and Hessian are zero (undefined there; a descent method must not step onto
such a J). Non-barrier energies are finite for every finite J.

\cgalHasModel `CGAL::Intrinsic_parameterization::Harmonic_energy`
\cgalHasModel `CGAL::Intrinsic_parameterization::Conformal_energy`
\cgalHasModel `CGAL::Intrinsic_parameterization::Symmetric_Dirichlet_energy`
\cgalHasModel `CGAL::Intrinsic_parameterization::ARAP_energy`

The member functions are called concurrently from several threads on one
object (the per-face loops run in parallel with TBB, see
`Optimizer_options::threads`): they must not modify shared state.

\sa `CGAL::Intrinsic_parameterization::Isotropic_energy_base`
\sa `CGAL::Intrinsic_parameterization::Rest_triangle`
*/
class DistortionEnergy {
public:
  /// \name Static properties
  /// @{

  /// `true` if D is a quadratic form in J (then the energy is quadratic in
  /// the UVs and one linear solve minimizes it).
  static constexpr bool is_quadratic;

  /// `true` if minimizing requires the boundary to be fixed (otherwise the
  /// minimizer degenerates, e.g. to a point for the harmonic energy).
  static constexpr bool needs_fixed_boundary;

  /// `true` if D is +infinity on inverted and degenerate UV triangles
  /// (det J <= 0); optimizers must then start from, and keep, an
  /// inversion-free map.
  static constexpr bool is_barrier;

  /// `true` if the total energy is reported divided by the total signed UV
  /// area sum(area · det J) (conformal energy), making it scale invariant.
  static constexpr bool report_divided_by_uv_area;

  /// The position optimizer suited to this energy.
  static constexpr CGAL::Intrinsic_parameterization::Optimizer_kind default_optimizer;

  /// A short lowercase identifier: "harmonic", "conformal",
  /// "symmetric_dirichlet", "arap" for the models of this package.
  static const char* name();

  /// @}

  /// \name Density and derivatives
  /// @{

  /// D(J).
  double density(const Eigen::Matrix2d& J) const;

  /// dD/dJ, the 2x2 matrix of partial derivatives dD/dJ(r, c).
  Eigen::Matrix2d density_gradient(const Eigen::Matrix2d& J) const;

  /// The Hessian d²D/dvec(J)², with vec column-major, vec(J) = (J(0,0),
  /// J(1,0), J(0,1), J(1,1)). If `project_to_psd`, its projection onto the
  /// cone of positive semi-definite matrices (nearest in the Frobenius norm:
  /// negative eigenvalues replaced by 0), as used by projected Newton.
  Eigen::Matrix4d density_hessian(const Eigen::Matrix2d& J, bool project_to_psd) const;

  /// @}

  /// \name Optional
  /// @{

  /// The closed form of D that a specialized optimizer relies on (optional;
  /// `Energy_structure::General` when absent): `Dirichlet` (½‖J‖², solved
  /// by `harmonic_map()`), `Conformal` (½‖J‖² − det J, `conformal_map()`),
  /// `Rotation_fitting` (½‖J − R‖², `arap_local_global()`). Declare it only
  /// when `density()` is that form; a class derived from a built-in energy
  /// inherits it and must redeclare `General` if it changes the density.
  /// `default_optimizer` must fit it (`Energy_traits::supported`):
  /// `Free_boundary_linear` needs `Conformal`, `Local_global` needs
  /// `Rotation_fitting`, `Fixed_boundary_linear` needs `is_quadratic`;
  /// otherwise `parameterize()` and `optimize_positions()` do not compile.
  static constexpr CGAL::Intrinsic_parameterization::Energy_structure structure;

  /// `true` if every flip that lowers the energy at fixed UVs is an
  /// intrinsic Delaunay flip (optional; `false` when absent): true for the
  /// Dirichlet energy and for LSCM, whose area term does not change under a
  /// flip. The flip pass then only examines non-Delaunay edges, and a
  /// quadratic energy starts from the planar intrinsic Delaunay
  /// triangulation (`Quadratic_shortcut::Automatic`).
  static constexpr bool decreasing_flips_are_Delaunay;

  /// The rounding scale of `density(J)` (optional; when absent, |D(J)|):
  /// the flip pass accepts a flip only when it lowers the energy by more
  /// than `Flip_pass_options::tau` times the sum of area × this over the
  /// four triangles. Give it when D cancels large terms near its minimum,
  /// e.g. ½‖J‖² + |det J| for the conformal energy and
  /// D + 2·sqrt(2D)·‖J‖_F for ARAP, so that energy changes at the level of
  /// rounding noise are not taken for decreases.
  double density_magnitude(const Eigen::Matrix2d& J) const;

  /// @}
};
