// Adding a fifth distortion energy: the 2D MIPS energy of Hormann & Greiner
// (2000), D = s1/s2 + s2/s1 = ||J||_F^2 / det J, a barrier against inversion
// that is minimal (= 2) on every similarity. One traits class is enough: the
// CRTP base Isotropic_energy_base turns psi(s1, s2) and its derivatives into
// the DistortionEnergy interface (density, gradient, PSD-projected Hessian),
// and the generic triangle_energy*() functions evaluate it per triangle from
// three edge lengths and three UVs, exactly as for the built-in energies.
//
// The program evaluates MIPS on a few triangles, checks its gradient against
// finite differences, checks that the projected Hessian is PSD, and takes one
// projected-Newton step on one vertex of a small fan. No input file is needed.

#include <CGAL/Intrinsic_parameterization/energies/Isotropic_energy_base.h>
#include <CGAL/Intrinsic_parameterization/energies/Optimizer_kind.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;

// The whole new energy.
class MIPS_energy : public IP::Isotropic_energy_base<MIPS_energy> {
 public:
  static constexpr bool is_quadratic = false;
  static constexpr bool needs_fixed_boundary = false;
  static constexpr bool is_barrier = true; // +inf on det J <= 0 (enforced by the base)
  static constexpr bool report_divided_by_uv_area = false;
  static constexpr IP::Optimizer_kind default_optimizer = IP::Optimizer_kind::Newton;
  static const char* name() { return "mips"; }

  // psi = s1/s2 + s2/s1 and its derivatives (the base calls them only for s2 > 0).
  double psi(double s1, double s2) const { return s1 / s2 + s2 / s1; }
  Eigen::Vector2d psi_gradient(double s1, double s2) const {
    return Eigen::Vector2d(1 / s2 - s2 / (s1 * s1), 1 / s1 - s1 / (s2 * s2));
  }
  Eigen::Matrix2d psi_hessian(double s1, double s2) const {
    Eigen::Matrix2d H;
    const double c = -1 / (s1 * s1) - 1 / (s2 * s2);
    H << 2 * s2 / (s1 * s1 * s1), c, c, 2 * s1 / (s2 * s2 * s2);
    return H;
  }
  // twist_eigenvalue / flip_eigenvalue are not written: the base's divided
  // differences (with their limits at s1 = s2) are used.
};

int main() {
  const MIPS_energy mips;
  bool ok = true;

  // 1. A few triangles given by lengths (l_ij, l_jk, l_ki) and UVs.
  struct Sample {
    double l_ij, l_jk, l_ki;
    Eigen::Vector2d ui, uj, uk;
    const char* what;
  };
  const double h = std::sqrt(3.0) / 2;
  const std::vector<Sample> samples = {
      {1, 1, 1, {0, 0}, {1, 0}, {0.5, h}, "equilateral, isometric UV"},
      {1, 1, 1, {0, 0}, {2, 0}, {1, 2 * h}, "equilateral, UV scaled by 2 (conformal)"},
      {1, 1, 1, {0, 0}, {1, 0}, {0.5, 0.2}, "equilateral, UV squashed"},
      {3, 4, 5, {0, 0}, {3, 0}, {3, 4}, "3-4-5, isometric UV"},
      {3, 4, 5, {0, 0}, {3, 0}, {3, -4}, "3-4-5, inverted UV"},
      {1, 1, 2, {0, 0}, {1, 0}, {0, 1}, "degenerate surface triangle"},
  };
  std::printf("%-42s %12s %12s\n", "triangle", "area", "MIPS energy");
  for (const Sample& s : samples) {
    const IP::Rest_triangle t(s.l_ij, s.l_jk, s.l_ki);
    const double E = IP::triangle_energy(mips, t, s.ui, s.uj, s.uk);
    std::printf("%-42s %12.6f %12.6f\n", s.what, t.area, E);
  }
  // expected: 2·area on similarities, +inf when inverted, 0 for the degenerate one
  ok = ok && std::abs(IP::triangle_energy(mips, 1, 1, 1, {0, 0}, {2, 0}, {1, 2 * h}) -
                      2 * std::sqrt(3.0) / 4) < 1e-12;
  ok = ok && IP::triangle_energy(mips, 3, 4, 5, {0, 0}, {3, 0}, {3, -4}) ==
                 std::numeric_limits<double>::infinity();
  ok = ok && IP::triangle_energy(mips, 1, 1, 2, {0, 0}, {1, 0}, {0, 1}) == 0.0;

  // 2. Gradient against central finite differences, projected Hessian PSD.
  const IP::Rest_triangle t(1.0, 1.3, 0.8);
  std::array<Eigen::Vector2d, 3> u = {Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(1.2, 0.3),
                                      Eigen::Vector2d(0.2, 0.9)};
  const Eigen::Matrix<double, 6, 1> g = IP::triangle_energy_gradient(mips, t, u[0], u[1], u[2]);
  double max_err = 0;
  for (int a = 0; a < 6; ++a) {
    std::array<Eigen::Vector2d, 3> up = u, um = u;
    const double eps = 1e-6;
    up[a / 2][a % 2] += eps;
    um[a / 2][a % 2] -= eps;
    const double fd = (IP::triangle_energy(mips, t, up[0], up[1], up[2]) -
                       IP::triangle_energy(mips, t, um[0], um[1], um[2])) /
                      (2 * eps);
    max_err = std::max(max_err, std::abs(fd - g[a]));
  }
  const Eigen::Matrix<double, 6, 6> K = IP::triangle_energy_hessian(mips, t, u[0], u[1], u[2]);
  const double min_eig =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(K).eigenvalues().minCoeff();
  std::printf("gradient vs finite differences: max error %.2e (|g| = %.3f)\n", max_err, g.norm());
  std::printf("projected Hessian: min eigenvalue %.2e\n", min_eig);
  ok = ok && max_err < 1e-6 * (1 + g.norm()) && min_eig > -1e-9 * K.norm();

  // 3. One projected-Newton step on the centre vertex of a fan of six
  //    equilateral triangles whose UV centre is off-centre: the step moves it
  //    back towards the centre and decreases the energy.
  const double pi = std::acos(-1.0);
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 6; ++k)
    ring.emplace_back(std::cos(k * pi / 3), std::sin(k * pi / 3));
  const IP::Rest_triangle eq(1, 1, 1);
  auto fan_energy = [&](const Eigen::Vector2d& c, Eigen::Vector2d* grad, Eigen::Matrix2d* hess) {
    double E = 0;
    if (grad) grad->setZero();
    if (hess) hess->setZero();
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector2d &a = ring[k], &b = ring[(k + 1) % 6];
      E += IP::triangle_energy(mips, eq, c, a, b);
      if (grad) *grad += IP::triangle_energy_gradient(mips, eq, c, a, b).head<2>();
      if (hess) *hess += IP::triangle_energy_hessian(mips, eq, c, a, b).topLeftCorner<2, 2>();
    }
    return E;
  };
  Eigen::Vector2d c(0.3, -0.2), grad;
  Eigen::Matrix2d hess;
  const double E0 = fan_energy(c, &grad, &hess);
  Eigen::Vector2d step = -hess.ldlt().solve(grad);
  double E1 = fan_energy(c + step, nullptr, nullptr);
  while (!(E1 < E0) && step.norm() > 1e-12) { // backtracking; +inf (inversion) is rejected too
    step *= 0.5;
    E1 = fan_energy(c + step, nullptr, nullptr);
  }
  std::printf("fan: energy %.6f -> %.6f (minimum %.6f), centre (%.3f, %.3f) -> (%.3f, %.3f)\n", E0,
              E1, 6 * 2 * std::sqrt(3.0) / 4, c.x(), c.y(), (c + step).x(), (c + step).y());
  ok = ok && E1 < E0 && (c + step).norm() < c.norm();

  std::printf("%s\n", ok ? "OK" : "FAILED");
  return ok ? 0 : 1;
}
