// Tests of the distortion energies (energies/*.h) and of their per-triangle
// evaluation from edge lengths (triangle_energy.h): agreement with the 3D
// pseudo-inverse formula of paper Eq. 1 and with uv_energy.py's arithmetic,
// derivatives against finite differences, PSD projection, invariants
// (isometry, inversion, scaling) and degenerate input.

#define BOOST_TEST_MODULE test_energies
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
using Eigen::Matrix2d;
using Eigen::Matrix4d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// --- the same SD and ARAP, but through the CRTP defaults only (divided
// differences with their limits), to check the base against closed forms ---
struct Default_SD : IP::Isotropic_energy_base<Default_SD> {
  static constexpr bool is_barrier = true;
  double psi(double s1, double s2) const { return IP::Symmetric_Dirichlet_energy().psi(s1, s2); }
  Vector2d psi_gradient(double s1, double s2) const {
    return IP::Symmetric_Dirichlet_energy().psi_gradient(s1, s2);
  }
  Matrix2d psi_hessian(double s1, double s2) const {
    return IP::Symmetric_Dirichlet_energy().psi_hessian(s1, s2);
  }
};
struct Default_ARAP : IP::Isotropic_energy_base<Default_ARAP> {
  static constexpr bool is_barrier = false;
  double psi(double s1, double s2) const { return IP::ARAP_energy().psi(s1, s2); }
  Vector2d psi_gradient(double s1, double s2) const {
    return IP::ARAP_energy().psi_gradient(s1, s2);
  }
  Matrix2d psi_hessian(double, double) const { return Matrix2d::Identity(); }
};

// An energy with a cross term (psi_12 != 0), through the defaults only:
// D = 1/2 ||J||^2 + (det J - 1)^2, psi = 1/2 (s1^2 + s2^2) + (s1 s2 - 1)^2;
// symmetric under (s1, s2) -> (s2, s1) and (s1, s2) -> (-s2, -s1), so both
// limits (flip near s1 = s2, twist near s1 = -s2) apply.
struct Cross_term_energy : IP::Isotropic_energy_base<Cross_term_energy> {
  static constexpr bool is_barrier = false;
  double psi(double s1, double s2) const {
    return 0.5 * (s1 * s1 + s2 * s2) + (s1 * s2 - 1) * (s1 * s2 - 1);
  }
  Vector2d psi_gradient(double s1, double s2) const {
    const double p = s1 * s2 - 1;
    return Vector2d(s1 + 2 * p * s2, s2 + 2 * p * s1);
  }
  Matrix2d psi_hessian(double s1, double s2) const {
    Matrix2d H;
    H << 1 + 2 * s2 * s2, 2 * (2 * s1 * s2 - 1), 2 * (2 * s1 * s2 - 1), 1 + 2 * s1 * s1;
    return H;
  }
};
// The same density written directly in J, for the finite differences.
struct Cross_term_direct {
  double density(const Matrix2d& J) const {
    return 0.5 * J.squaredNorm() + (J.determinant() - 1) * (J.determinant() - 1);
  }
};

struct Rng {
  std::mt19937_64 gen{20260501};
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  Vector3d p3() { return Vector3d(uni(-1, 1), uni(-1, 1), uni(-1, 1)); }
  Vector2d p2() { return Vector2d(uni(-1, 1), uni(-1, 1)); }
};

double cross2(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// A 3D triangle with a reasonable shape (2·area / longest² > 0.1).
struct Tri3 {
  Vector3d xi, xj, xk;
  double lij() const { return (xj - xi).norm(); }
  double ljk() const { return (xk - xj).norm(); }
  double lki() const { return (xi - xk).norm(); }
  double area() const { return 0.5 * (xj - xi).cross(xk - xi).norm(); }
};
Tri3 random_tri3(Rng& rng) {
  for (;;) {
    Tri3 t{rng.p3(), rng.p3(), rng.p3()};
    const double m = std::max({t.lij(), t.ljk(), t.lki()});
    if (m > 0.2 && 2 * t.area() / (m * m) > 0.1) return t;
  }
}
// Three UVs, not too flat; positively oriented if `orientation` > 0, negatively if < 0, either if
// 0.
std::array<Vector2d, 3> random_uv(Rng& rng, int orientation) {
  for (;;) {
    std::array<Vector2d, 3> u{rng.p2(), rng.p2(), rng.p2()};
    const double c = cross2(u[1] - u[0], u[2] - u[0]);
    const double m = std::max(
        {(u[1] - u[0]).squaredNorm(), (u[2] - u[1]).squaredNorm(), (u[0] - u[2]).squaredNorm()});
    if (m < 0.04 || std::abs(c) / m < 0.1) continue;
    if (orientation * c < 0) std::swap(u[1], u[2]);
    return u;
  }
}

// Total of each of the four energies on one triangle, by a given route.
struct Four {
  double harmonic, conformal, sd, arap;
};

// Route of paper Eq. 1: J = U X^+ with the 3x2 frame's pseudo-inverse, a 2x3
// map; singular values from the eigenvalues of J J^T, sign from the UV
// orientation (the 3D triangle is counterclockwise about its own normal).
Four energies_from_pseudo_inverse(const Tri3& t, const std::array<Vector2d, 3>& u) {
  Eigen::Matrix<double, 3, 2> X;
  X.col(0) = t.xj - t.xi;
  X.col(1) = t.xk - t.xi;
  const Eigen::Matrix<double, 2, 3> Xp = (X.transpose() * X).inverse() * X.transpose();
  Matrix2d U;
  U.col(0) = u[1] - u[0];
  U.col(1) = u[2] - u[0];
  const Eigen::Matrix<double, 2, 3> J = U * Xp;
  const Matrix2d M = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<Matrix2d> es(M);
  const double sign = cross2(u[1] - u[0], u[2] - u[0]) > 0 ? 1.0 : -1.0;
  const double s1 = std::sqrt(es.eigenvalues()[1]);
  const double s2 = sign * std::sqrt(std::max(es.eigenvalues()[0], 0.0));
  const double A = t.area();
  const double fro2 = J.squaredNorm();
  Four r;
  r.harmonic = A * 0.5 * fro2;
  r.conformal = A * (0.5 * fro2 - s1 * s2);
  const Eigen::Matrix<double, 3, 2> Jp = J.transpose() * M.inverse(); // pseudo-inverse of J
  r.sd = sign > 0 ? A * 0.5 * (fro2 + Jp.squaredNorm()) : inf;
  r.arap = A * 0.5 * ((s1 - 1) * (s1 - 1) + (s2 - 1) * (s2 - 1));
  return r;
}

// uv_energy.py's arithmetic (singular_values + energies), one triangle; also
// returns the triangle's a·detJ in `uv_area`.
Four energies_uv_energy_py(const Tri3& t, const std::array<Vector2d, 3>& u, double& uv_area) {
  const Vector3d e1 = t.xj - t.xi, e2 = t.xk - t.xi;
  const double l1 = e1.norm();
  const double area = 0.5 * e1.cross(e2).norm();
  const Vector3d b1 = e1 / l1;
  const Vector3d n = e1.cross(e2).normalized();
  const Vector3d b2 = n.cross(b1);
  Matrix2d X;
  X << e1.dot(b1), e2.dot(b1), e1.dot(b2), e2.dot(b2);
  Matrix2d U;
  U.col(0) = u[1] - u[0];
  U.col(1) = u[2] - u[0];
  const double detX = X(0, 0) * X(1, 1) - X(0, 1) * X(1, 0);
  Matrix2d Xinv;
  Xinv << X(1, 1) / detX, -X(0, 1) / detX, -X(1, 0) / detX, X(0, 0) / detX;
  const Matrix2d J = U * Xinv;
  const double detJ = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
  const double fro2 = J.squaredNorm();
  const double disc = std::sqrt(std::max(fro2 * fro2 - 4 * detJ * detJ, 0.0));
  const double s1 = std::sqrt((fro2 + disc) / 2);
  const double s2 =
      std::sqrt(std::max((fro2 - disc) / 2, 0.0)) * (detJ > 0 ? 1 : (detJ < 0 ? -1 : 0));
  Four r;
  r.harmonic = area * 0.5 * fro2;
  r.conformal = area * (0.5 * fro2 - detJ);
  r.sd = detJ <= 0 ? inf : area * 0.5 * (fro2 + 1 / (s1 * s1) + 1 / (s2 * s2));
  r.arap = area * 0.5 * ((s1 - 1) * (s1 - 1) + (s2 - 1) * (s2 - 1));
  uv_area = area * detJ;
  return r;
}

template <class E>
double tri_E(const E& e, const Tri3& t, const std::array<Vector2d, 3>& u) {
  return IP::triangle_energy(e, t.lij(), t.ljk(), t.lki(), u[0], u[1], u[2]);
}

Four energies_from_lengths(const Tri3& t, const std::array<Vector2d, 3>& u) {
  return Four{tri_E(IP::Harmonic_energy(), t, u), tri_E(IP::Conformal_energy(), t, u),
              tri_E(IP::Symmetric_Dirichlet_energy(), t, u), tri_E(IP::ARAP_energy(), t, u)};
}

// |a - b| <= tol · max(|b|, scale), with a == b == inf accepted.
bool close(double a, double b, double tol, double scale) {
  if (std::isinf(b)) return a == b;
  return std::abs(a - b) <= tol * std::max(std::abs(b), scale);
}

void check_four(const Four& got, const Four& ref, double scale, double tol) {
  BOOST_CHECK_MESSAGE(close(got.harmonic, ref.harmonic, tol, scale),
                      "harmonic " << got.harmonic << " vs " << ref.harmonic);
  BOOST_CHECK_MESSAGE(close(got.conformal, ref.conformal, tol, scale),
                      "conformal " << got.conformal << " vs " << ref.conformal);
  BOOST_CHECK_MESSAGE(close(got.sd, ref.sd, tol, scale), "sd " << got.sd << " vs " << ref.sd);
  BOOST_CHECK_MESSAGE(close(got.arap, ref.arap, tol, scale),
                      "arap " << got.arap << " vs " << ref.arap);
}

std::array<Vector2d, 3> flatten(const Vector6d& x) {
  return {Vector2d(x[0], x[1]), Vector2d(x[2], x[3]), Vector2d(x[4], x[5])};
}
Vector6d stack(const std::array<Vector2d, 3>& u) {
  Vector6d x;
  x << u[0], u[1], u[2];
  return x;
}

// Central finite differences of the triangle energy (gradient) and of the
// analytic gradient (Hessian); compares with the analytic ones.
template <class E>
void check_triangle_derivatives(const E& e, const IP::Rest_triangle& t,
                                const std::array<Vector2d, 3>& u, double tol) {
  const Vector6d x = stack(u);
  const double h = 1e-6;
  Vector6d g_fd;
  Matrix6d H_fd;
  for (int a = 0; a < 6; ++a) {
    Vector6d xp = x, xm = x;
    xp[a] += h;
    xm[a] -= h;
    const auto up = flatten(xp), um = flatten(xm);
    g_fd[a] = (IP::triangle_energy(e, t, up[0], up[1], up[2]) -
               IP::triangle_energy(e, t, um[0], um[1], um[2])) /
              (2 * h);
    H_fd.col(a) = (IP::triangle_energy_gradient(e, t, up[0], up[1], up[2]) -
                   IP::triangle_energy_gradient(e, t, um[0], um[1], um[2])) /
                  (2 * h);
  }
  const Vector6d g = IP::triangle_energy_gradient(e, t, u[0], u[1], u[2]);
  const Matrix6d H = IP::triangle_energy_hessian(e, t, u[0], u[1], u[2], false);
  BOOST_CHECK_MESSAGE((g - g_fd).norm() <= tol * (g_fd.norm() + t.area),
                      E::name() << " gradient: |g - g_fd| = " << (g - g_fd).norm()
                                << ", |g_fd| = " << g_fd.norm());
  BOOST_CHECK_MESSAGE((H - H_fd).norm() <= tol * (H_fd.norm() + t.area),
                      E::name() << " Hessian: |H - H_fd| = " << (H - H_fd).norm()
                                << ", |H_fd| = " << H_fd.norm());
}

// J-level finite differences (density, density_gradient, density_hessian).
template <class E>
void check_density_derivatives(const E& e, const Matrix2d& J, double tol, const char* what) {
  const double h = 1e-6 * std::max(1.0, J.norm());
  Matrix2d G_fd;
  Matrix4d H_fd;
  for (int a = 0; a < 4; ++a) {
    Matrix2d Jp = J, Jm = J;
    Jp.data()[a] += h;
    Jm.data()[a] -= h;
    G_fd.data()[a] = (e.density(Jp) - e.density(Jm)) / (2 * h);
    const Matrix2d dG = (e.density_gradient(Jp) - e.density_gradient(Jm)) / (2 * h);
    H_fd.col(a) = Eigen::Map<const Eigen::Vector4d>(dG.data());
  }
  const Matrix2d G = e.density_gradient(J);
  const Matrix4d H = e.density_hessian(J, false);
  BOOST_CHECK_MESSAGE((G - G_fd).norm() <= tol * (G_fd.norm() + 1),
                      what << " dD/dJ: err " << (G - G_fd).norm() << " at J =\n"
                           << J);
  BOOST_CHECK_MESSAGE((H - H_fd).norm() <= tol * (H_fd.norm() + 1),
                      what << " d2D/dJ2: err " << (H - H_fd).norm() << " |H| " << H_fd.norm()
                           << " at J =\n"
                           << J);
}

Matrix2d rot(double a) {
  Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

// Random J = Rot(a) diag(s1, s2) Rot(b)^T with given sign of det.
Matrix2d random_J(Rng& rng, int sign) {
  const double s1 = rng.uni(0.2, 3.0), s2 = rng.uni(0.2, 3.0);
  return rot(rng.uni(0, 6.3)) * Vector2d(s1, sign * s2).asDiagonal() *
         rot(rng.uni(0, 6.3)).transpose();
}

Matrix4d psd_clamp(const Matrix4d& H) {
  Eigen::SelfAdjointEigenSolver<Matrix4d> es(H);
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() *
         es.eigenvectors().transpose();
}

} // namespace

BOOST_AUTO_TEST_CASE(static_properties) {
  BOOST_CHECK_EQUAL(std::string(IP::Harmonic_energy::name()), "harmonic");
  BOOST_CHECK_EQUAL(std::string(IP::Conformal_energy::name()), "conformal");
  BOOST_CHECK_EQUAL(std::string(IP::Symmetric_Dirichlet_energy::name()), "symmetric_dirichlet");
  BOOST_CHECK_EQUAL(std::string(IP::ARAP_energy::name()), "arap");
  static_assert(IP::Harmonic_energy::is_quadratic && IP::Harmonic_energy::needs_fixed_boundary);
  static_assert(IP::Conformal_energy::is_quadratic &&
                IP::Conformal_energy::report_divided_by_uv_area);
  static_assert(IP::Symmetric_Dirichlet_energy::is_barrier && !IP::ARAP_energy::is_barrier);
  static_assert(IP::Symmetric_Dirichlet_energy::default_optimizer == IP::Optimizer_kind::Newton);
  static_assert(IP::ARAP_energy::default_optimizer == IP::Optimizer_kind::Local_global);
}

// (0) the signed SVD reconstructs J, with s1 >= |s2| and sign(s2) = sign(det).
BOOST_AUTO_TEST_CASE(signed_svd) {
  Rng rng;
  for (int n = 0; n < 500; ++n) {
    Matrix2d J = Matrix2d::Random() * 2;
    if (n % 50 == 0) J.setZero();
    if (n % 50 == 1) J = rot(0.3) * 1.7; // r = 0
    if (n % 50 == 2) J << 1, 2, 2, -1;   // pure reflection-like: q = 0
    const auto s = IP::internal::signed_svd_2(J);
    const double a = std::atan2(s.s_rot, s.c_rot), b = std::atan2(s.s_ref, s.c_ref);
    const double phi = 0.5 * (a + b), th = 0.5 * (b - a);
    const Matrix2d R = rot(phi) * Vector2d(s.s1, s.s2).asDiagonal() * rot(th).transpose();
    BOOST_CHECK_SMALL((R - J).norm(), 1e-13 * (1 + J.norm()));
    BOOST_CHECK(s.s1 >= std::abs(s.s2) * (1 - 1e-15));
    BOOST_CHECK(s.s2 * s.det >= 0);
  }
}

// (1) from lengths == from 3D positions through the pseudo-inverse (Eq. 1).
BOOST_AUTO_TEST_CASE(lengths_match_pseudo_inverse_3d) {
  Rng rng;
  for (int n = 0; n < 2000; ++n) {
    const Tri3 t = random_tri3(rng);
    const auto u = random_uv(rng, n % 3 == 0 ? -1 : 1);
    const Four ref = energies_from_pseudo_inverse(t, u);
    const Four got = energies_from_lengths(t, u);
    check_four(got, ref, ref.harmonic + t.area(), 1e-12);
    BOOST_CHECK(close(IP::Rest_triangle(t.lij(), t.ljk(), t.lki()).area, t.area(), 1e-13, 0));
  }
}

// (2) == uv_energy.py's formulas, per triangle and for totals (conformal / UV area).
BOOST_AUTO_TEST_CASE(matches_uv_energy_py) {
  Rng rng;
  Four tot_ref{0, 0, 0, 0}, tot{0, 0, 0, 0};
  double uv_ref = 0, uv = 0, area = 0;
  for (int n = 0; n < 2000; ++n) {
    const Tri3 t = random_tri3(rng);
    const auto u = random_uv(rng, n % 4 == 0 ? -1 : 1);
    double uva = 0;
    const Four ref = energies_uv_energy_py(t, u, uva);
    const Four got = energies_from_lengths(t, u);
    check_four(got, ref, ref.harmonic + t.area(), 1e-12);
    if (n % 4 != 0) { // totals over positively oriented triangles only (SD finite)
      tot_ref.harmonic += ref.harmonic, tot_ref.conformal += ref.conformal, tot_ref.sd += ref.sd;
      tot_ref.arap += ref.arap, uv_ref += uva;
      tot.harmonic += got.harmonic, tot.conformal += got.conformal, tot.sd += got.sd;
      tot.arap += got.arap;
      const IP::Rest_triangle rt(t.lij(), t.ljk(), t.lki());
      uv += IP::triangle_uv_area(rt, u[0], u[1], u[2]);
      area += rt.area;
    }
  }
  BOOST_CHECK(uv_ref > 0);
  BOOST_CHECK(close(uv, uv_ref, 1e-12, area));
  BOOST_CHECK(close(tot.conformal / uv, tot_ref.conformal / uv_ref, 1e-12, 0));
  check_four(tot, tot_ref, tot_ref.harmonic + area, 1e-12);
}

// (3) gradients and Hessians against central finite differences.
BOOST_AUTO_TEST_CASE(derivatives_match_finite_differences) {
  Rng rng;
  for (int n = 0; n < 200; ++n) {
    const Tri3 t3 = random_tri3(rng);
    const IP::Rest_triangle t(t3.lij(), t3.ljk(), t3.lki());
    const auto u = random_uv(rng, 1);
    check_triangle_derivatives(IP::Harmonic_energy(), t, u, 1e-6);
    check_triangle_derivatives(IP::Conformal_energy(), t, u, 1e-6);
    check_triangle_derivatives(IP::Symmetric_Dirichlet_energy(), t, u, 1e-6);
    check_triangle_derivatives(IP::ARAP_energy(), t, u, 1e-6);
    // non-barrier energies also on inverted configurations
    const auto v = random_uv(rng, -1);
    check_triangle_derivatives(IP::Conformal_energy(), t, v, 1e-6);
    check_triangle_derivatives(IP::ARAP_energy(), t, v, 1e-6);
  }
  // J level, including near-similarities (s1 ~ s2: the flip-mode limit) and
  // exact similarities, where the divided differences are replaced.
  for (int n = 0; n < 300; ++n) {
    Matrix2d J = random_J(rng, 1);
    if (n % 3 == 1)
      J = rot(rng.uni(0, 6)) * rng.uni(0.5, 2) * (Matrix2d::Identity() + 1e-7 * Matrix2d::Random());
    if (n % 3 == 2) J = rot(rng.uni(0, 6)) * rng.uni(0.5, 2);
    check_density_derivatives(IP::Harmonic_energy(), J, 1e-6, "harmonic");
    check_density_derivatives(IP::Conformal_energy(), J, 1e-6, "conformal");
    check_density_derivatives(IP::Symmetric_Dirichlet_energy(), J, 1e-6, "sd");
    check_density_derivatives(IP::ARAP_energy(), J, 1e-6, "arap");
    check_density_derivatives(Default_SD(), J, 1e-6, "default sd");
    check_density_derivatives(Default_ARAP(), J, 1e-6, "default arap");
    const Matrix2d Jm = random_J(rng, -1);
    check_density_derivatives(IP::ARAP_energy(), Jm, 1e-6, "arap inverted");
    check_density_derivatives(IP::Conformal_energy(), Jm, 1e-6, "conformal inverted");
  }
}

// The CRTP defaults on an energy with a cross term, near and at the
// similarities (flip limit) and anti-similarities (twist limit).
BOOST_AUTO_TEST_CASE(crtp_defaults_limits) {
  Rng rng;
  Matrix2d Z;
  Z << 1, 0, 0, -1;
  for (int n = 0; n < 400; ++n) {
    const double sc = rng.uni(0.3, 2.0);
    const Matrix2d P = Matrix2d::Identity() + (n % 2 ? 1e-7 : 0.0) * Matrix2d::Random();
    Matrix2d J = rot(rng.uni(0, 6.3)) * sc * P;
    if (n % 4 >= 2) J = rot(rng.uni(0, 6.3)) * Z * sc * P; // s1 ~ -s2
    check_density_derivatives(Cross_term_energy(), J, 1e-6, "cross term");
    BOOST_CHECK(close(Cross_term_energy().density(J), Cross_term_direct().density(J), 1e-12, 1));
    const Matrix4d H = Cross_term_energy().density_hessian(J, false);
    BOOST_CHECK_SMALL((Cross_term_energy().density_hessian(J, true) - psd_clamp(H)).norm(),
                      1e-9 * H.norm());
  }
}

// The CRTP defaults (divided differences + limits) agree with the closed forms.
BOOST_AUTO_TEST_CASE(crtp_defaults_match_closed_forms) {
  Rng rng;
  for (int n = 0; n < 300; ++n) {
    Matrix2d J = random_J(rng, 1);
    if (n % 3 == 1)
      J = rot(rng.uni(0, 6)) * rng.uni(0.5, 2) * (Matrix2d::Identity() + 1e-7 * Matrix2d::Random());
    if (n % 3 == 2) J = rot(rng.uni(0, 6)) * rng.uni(0.5, 2);
    for (bool p : {false, true}) {
      const Matrix4d A = IP::Symmetric_Dirichlet_energy().density_hessian(J, p);
      const Matrix4d B = Default_SD().density_hessian(J, p);
      BOOST_CHECK_SMALL((A - B).norm(), 1e-9 * A.norm());
      const Matrix4d C = IP::ARAP_energy().density_hessian(J, p);
      const Matrix4d D = Default_ARAP().density_hessian(J, p);
      BOOST_CHECK_SMALL((C - D).norm(), 1e-9 * C.norm());
    }
    BOOST_CHECK(
        close(IP::Symmetric_Dirichlet_energy().density(J), Default_SD().density(J), 1e-13, 0));
    BOOST_CHECK(close(IP::ARAP_energy().density(J), Default_ARAP().density(J), 1e-12, 1e-3));
  }
}

// (4) projected Hessian: PSD, equal to the eigen-clamp of the true Hessian,
// equal to the true Hessian where that one is PSD.
BOOST_AUTO_TEST_CASE(projected_hessian_is_psd_projection) {
  Rng rng;
  int indefinite_sd = 0, indefinite_arap = 0, definite = 0;
  auto check = [&](const auto& e, const Matrix2d& J, int& indefinite) {
    const Matrix4d H = e.density_hessian(J, false);
    const Matrix4d P = e.density_hessian(J, true);
    Eigen::SelfAdjointEigenSolver<Matrix4d> eh(H), ep(P);
    const double scale = eh.eigenvalues().cwiseAbs().maxCoeff();
    BOOST_CHECK(ep.eigenvalues().minCoeff() >= -1e-9 * scale);
    BOOST_CHECK_SMALL((P - psd_clamp(H)).norm(), 1e-9 * scale);
    if (eh.eigenvalues().minCoeff() >= 0) {
      ++definite;
      BOOST_CHECK_SMALL((P - H).norm(), 1e-9 * scale);
    } else if (eh.eigenvalues().minCoeff() < -1e-6 * scale) {
      ++indefinite;
      BOOST_CHECK((P - H).norm() > 1e-6 * scale);
    }
  };
  for (int n = 0; n < 1000; ++n) {
    Matrix2d J = random_J(rng, 1);
    if (n % 4 == 1) J *= 0.3; // shrunk: SD and ARAP twist modes go negative
    check(IP::Symmetric_Dirichlet_energy(), J, indefinite_sd);
    check(IP::ARAP_energy(), J, indefinite_arap);
    int dummy = 0;
    check(IP::ARAP_energy(), random_J(rng, -1), indefinite_arap);
    check(IP::Harmonic_energy(), J, dummy);
    check(IP::Conformal_energy(), J, dummy);
    BOOST_CHECK_EQUAL(dummy, 0);
  }
  BOOST_CHECK(indefinite_sd > 50);
  BOOST_CHECK(indefinite_arap > 50);
  BOOST_CHECK(definite > 50);
  // triangle level (6x6): PSD
  for (int n = 0; n < 300; ++n) {
    const Tri3 t3 = random_tri3(rng);
    const IP::Rest_triangle t(t3.lij(), t3.ljk(), t3.lki());
    const auto u = random_uv(rng, 1);
    for (const Matrix6d& K :
         {IP::triangle_energy_hessian(IP::Symmetric_Dirichlet_energy(), t, u[0], u[1], u[2]),
          IP::triangle_energy_hessian(IP::ARAP_energy(), t, u[0], u[1], u[2]),
          IP::triangle_energy_hessian(IP::Conformal_energy(), t, u[0], u[1], u[2]),
          IP::triangle_energy_hessian(IP::Harmonic_energy(), t, u[0], u[1], u[2])}) {
      Eigen::SelfAdjointEigenSolver<Matrix6d> es(K);
      BOOST_CHECK(es.eigenvalues().minCoeff() >= -1e-9 * es.eigenvalues().cwiseAbs().maxCoeff());
    }
  }
}

// (5) an isometric UV map: the layout itself, rotated and translated.
BOOST_AUTO_TEST_CASE(isometry) {
  Rng rng;
  for (int n = 0; n < 200; ++n) {
    const Tri3 t3 = random_tri3(rng);
    const IP::Rest_triangle t(t3.lij(), t3.ljk(), t3.lki());
    const auto L = IP::internal::layout_triangle(t3.lij(), t3.ljk(), t3.lki());
    const Matrix2d R = rot(rng.uni(0, 6.3));
    const Vector2d c = rng.p2() * 10;
    const Vector2d ui = c, uj = R * Vector2d(L.xj, 0) + c, uk = R * Vector2d(L.xk, L.yk) + c;
    const double A = t.area;
    BOOST_CHECK(close(IP::triangle_energy(IP::Harmonic_energy(), t, ui, uj, uk), A, 1e-12, 0));
    BOOST_CHECK_SMALL(IP::triangle_energy(IP::Conformal_energy(), t, ui, uj, uk), 1e-12 * A);
    BOOST_CHECK(close(IP::triangle_energy(IP::Symmetric_Dirichlet_energy(), t, ui, uj, uk), 2 * A,
                      1e-12, 0));
    BOOST_CHECK_SMALL(IP::triangle_energy(IP::ARAP_energy(), t, ui, uj, uk), 1e-12 * A);
    const double gs = 1e-10 * std::sqrt(A);
    BOOST_CHECK_SMALL(IP::triangle_energy_gradient(IP::Conformal_energy(), t, ui, uj, uk).norm(),
                      gs);
    BOOST_CHECK_SMALL(IP::triangle_energy_gradient(IP::ARAP_energy(), t, ui, uj, uk).norm(), gs);
    BOOST_CHECK_SMALL(
        IP::triangle_energy_gradient(IP::Symmetric_Dirichlet_energy(), t, ui, uj, uk).norm(), gs);
    BOOST_CHECK(IP::triangle_energy_gradient(IP::Harmonic_energy(), t, ui, uj, uk).norm() >
                0.1 * std::sqrt(A));
    // the Jacobian is the rotation
    BOOST_CHECK_SMALL((IP::triangle_jacobian(t, ui, uj, uk) - R).norm(), 1e-12);
  }
}

// (5b) density_magnitude() bounds the change of the density under a
// relative perturbation of J's entries (size eps): |D(J + dJ) - D(J)| <=
// eps·m(J) + 2·eps²·||J||² for ARAP (dD = 2(q - 1)dq + 2r dr), 4·eps·m(J) +
// 2·eps²·||J||² for the conformal density (|<J - cof J, dJ>| <= 2 eps ||J||²),
// from isometries (D ~ 1e-30) to strong distortion. Near an isometry m(J) is
// far above D, which is the point of it.
BOOST_AUTO_TEST_CASE(density_magnitude_bounds_rounding_sensitivity) {
  Rng rng;
  const IP::ARAP_energy arap;
  const IP::Conformal_energy conformal;
  std::size_t near_isometry = 0;
  for (int n = 0; n < 100000; ++n) {
    // J = R (I + s·N), s from 1e-15 to 1
    const double s = std::pow(10.0, rng.uni(-15, 0));
    Matrix2d N;
    N << rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1), rng.uni(-1, 1);
    const Matrix2d J = rot(rng.uni(0, 6.3)) * (Matrix2d::Identity() + s * N);
    const double eps = std::pow(10.0, rng.uni(-12, -6));
    Matrix2d dJ;
    for (int i = 0; i < 4; ++i)
      dJ(i % 2, i / 2) = eps * rng.uni(-1, 1) * J(i % 2, i / 2);
    const double slack = 2 * eps * eps * J.squaredNorm() + 1e-15 * arap.density_magnitude(J);
    const double d = std::abs(arap.density(J + dJ) - arap.density(J));
    BOOST_CHECK_LE(d, eps * arap.density_magnitude(J) + slack);
    BOOST_CHECK_GE(arap.density_magnitude(J), arap.density(J));
    const double dc = std::abs(conformal.density(J + dJ) - conformal.density(J));
    BOOST_CHECK_LE(dc, 4 * eps * conformal.density_magnitude(J) + 2 * eps * eps * J.squaredNorm() +
                           1e-15 * conformal.density_magnitude(J));
    near_isometry += arap.density(J) < 1e-12 && arap.density_magnitude(J) > 1e5 * arap.density(J);
  }
  BOOST_TEST(near_isometry > 1000u); // the regime the member is for was sampled
}

// (6) inverted UV triangles, and degenerate input: no NaN, documented values.
BOOST_AUTO_TEST_CASE(inverted_and_degenerate) {
  Rng rng;
  for (int n = 0; n < 500; ++n) {
    const Tri3 t3 = random_tri3(rng);
    const IP::Rest_triangle t(t3.lij(), t3.ljk(), t3.lki());
    const auto u = random_uv(rng, -1);
    BOOST_CHECK_EQUAL(IP::triangle_energy(IP::Symmetric_Dirichlet_energy(), t, u[0], u[1], u[2]),
                      inf);
    BOOST_CHECK(std::isfinite(IP::triangle_energy(IP::Harmonic_energy(), t, u[0], u[1], u[2])));
    BOOST_CHECK(std::isfinite(IP::triangle_energy(IP::Conformal_energy(), t, u[0], u[1], u[2])));
    const double arap = IP::triangle_energy(IP::ARAP_energy(), t, u[0], u[1], u[2]);
    // independent signed singular values: eigenvalues of J^T J, sign of det
    const Matrix2d J = IP::triangle_jacobian(t, u[0], u[1], u[2]);
    BOOST_REQUIRE(J.determinant() < 0);
    Eigen::SelfAdjointEigenSolver<Matrix2d> es(J.transpose() * J);
    const double s1 = std::sqrt(es.eigenvalues()[1]), s2 = -std::sqrt(es.eigenvalues()[0]);
    const double signed_ref = t.area * 0.5 * ((s1 - 1) * (s1 - 1) + (s2 - 1) * (s2 - 1));
    const double unsigned_ref = t.area * 0.5 * ((s1 - 1) * (s1 - 1) + (-s2 - 1) * (-s2 - 1));
    BOOST_CHECK(close(arap, signed_ref, 1e-12, t.area));
    BOOST_CHECK(signed_ref - unsigned_ref > 1e-3 * t.area); // the test distinguishes the two
    // SD derivatives are zero (not NaN) where SD is infinite
    BOOST_CHECK(IP::triangle_energy_gradient(IP::Symmetric_Dirichlet_energy(), t, u[0], u[1], u[2])
                    .isZero(0));
    BOOST_CHECK(IP::triangle_energy_hessian(IP::Symmetric_Dirichlet_energy(), t, u[0], u[1], u[2])
                    .isZero(0));
    BOOST_CHECK(IP::triangle_energy_hessian(IP::ARAP_energy(), t, u[0], u[1], u[2]).allFinite());
  }

  // degenerate surface triangles: contribute 0, zero derivatives, no NaN
  const Vector2d a(0, 0), b(1, 0), c(0, 1);
  for (const auto& l : std::vector<std::array<double, 3>>{
           {1, 1, 2}, {0, 1, 1}, {1, 2, 5}, {0, 0, 0}, {std::nan(""), 1, 1}, {inf, 1, 1}}) {
    const IP::Rest_triangle t(l[0], l[1], l[2]);
    BOOST_CHECK(t.is_degenerate());
    BOOST_CHECK_EQUAL(IP::triangle_energy(IP::Harmonic_energy(), l[0], l[1], l[2], a, b, c), 0.0);
    BOOST_CHECK_EQUAL(IP::triangle_energy(IP::Conformal_energy(), l[0], l[1], l[2], a, b, c), 0.0);
    BOOST_CHECK_EQUAL(
        IP::triangle_energy(IP::Symmetric_Dirichlet_energy(), l[0], l[1], l[2], a, c, b), 0.0);
    BOOST_CHECK_EQUAL(IP::triangle_energy(IP::ARAP_energy(), l[0], l[1], l[2], a, b, c), 0.0);
    BOOST_CHECK(IP::triangle_energy_gradient(IP::ARAP_energy(), t, a, b, c).isZero(0));
    BOOST_CHECK(
        IP::triangle_energy_hessian(IP::Symmetric_Dirichlet_energy(), t, a, b, c).isZero(0));
    BOOST_CHECK_EQUAL(IP::triangle_uv_area(t, a, b, c), 0.0);
  }

  // degenerate UV triangles on a valid surface triangle
  const IP::Rest_triangle t(1, 1, 1);
  for (const auto& u :
       std::vector<std::array<Vector2d, 3>>{{a, a, a}, {a, b, Vector2d(2, 0)}, {a, b, b}}) {
    BOOST_CHECK_EQUAL(IP::triangle_energy(IP::Symmetric_Dirichlet_energy(), t, u[0], u[1], u[2]),
                      inf);
    const double h = IP::triangle_energy(IP::Harmonic_energy(), t, u[0], u[1], u[2]);
    const double r = IP::triangle_energy(IP::ARAP_energy(), t, u[0], u[1], u[2]);
    BOOST_CHECK(std::isfinite(h) && std::isfinite(r));
    BOOST_CHECK(IP::triangle_energy_gradient(IP::ARAP_energy(), t, u[0], u[1], u[2]).allFinite());
    const Matrix6d K = IP::triangle_energy_hessian(IP::ARAP_energy(), t, u[0], u[1], u[2]);
    BOOST_CHECK(K.allFinite());
    Eigen::SelfAdjointEigenSolver<Matrix6d> es(K);
    BOOST_CHECK(es.eigenvalues().minCoeff() >= -1e-9 * es.eigenvalues().cwiseAbs().maxCoeff());
    BOOST_CHECK(
        IP::triangle_energy_hessian(IP::ARAP_energy(), t, u[0], u[1], u[2], false).allFinite());
  }
  // collapsed UV: J = 0, ARAP = area (1/2 (1 + 1)), harmonic = 0
  BOOST_CHECK(close(IP::triangle_energy(IP::ARAP_energy(), t, a, a, a), t.area, 1e-15, 0));
  BOOST_CHECK_EQUAL(IP::triangle_energy(IP::Harmonic_energy(), t, a, a, a), 0.0);
  // J a pure reflection-like map (s1 + s2 = 0): ARAP Hessian stays finite
  Matrix2d Jr;
  Jr << 1, 0, 0, -1;
  BOOST_CHECK(IP::ARAP_energy().density_hessian(Jr, false).allFinite());
  BOOST_CHECK(IP::ARAP_energy().density_hessian(Jr, true).allFinite());
  BOOST_CHECK(IP::ARAP_energy().density_gradient(Jr).allFinite());
  // SD at a nearly collapsed but positive J: finite or +inf, never NaN
  for (double eps : {1e-20, 1e-80, 1e-160, 1e-300}) {
    Matrix2d Jt;
    Jt << 1, 0, 0, eps;
    const double d = IP::Symmetric_Dirichlet_energy().density(Jt);
    BOOST_CHECK(!std::isnan(d) && d > 0);
    BOOST_CHECK(IP::Symmetric_Dirichlet_energy().density_gradient(Jt).allFinite());
    BOOST_CHECK(IP::Symmetric_Dirichlet_energy().density_hessian(Jt, true).allFinite());
    BOOST_CHECK(IP::Symmetric_Dirichlet_energy().density_hessian(Jt, false).allFinite());
  }
}

// (7) scaling the UVs by s: harmonic scales by s², conformal / UV area is invariant.
BOOST_AUTO_TEST_CASE(uv_scaling) {
  Rng rng;
  std::vector<IP::Rest_triangle> tris;
  std::vector<std::array<Vector2d, 3>> uvs;
  for (int n = 0; n < 50; ++n) {
    const Tri3 t3 = random_tri3(rng);
    tris.emplace_back(t3.lij(), t3.ljk(), t3.lki());
    uvs.push_back(random_uv(rng, 1));
  }
  auto totals = [&](double s, double& harm, double& conf_normalized) {
    harm = 0;
    double conf = 0, uv = 0;
    for (std::size_t f = 0; f < tris.size(); ++f) {
      const Vector2d ui = s * uvs[f][0], uj = s * uvs[f][1], uk = s * uvs[f][2];
      harm += IP::triangle_energy(IP::Harmonic_energy(), tris[f], ui, uj, uk);
      conf += IP::triangle_energy(IP::Conformal_energy(), tris[f], ui, uj, uk);
      uv += IP::triangle_uv_area(tris[f], ui, uj, uk);
    }
    conf_normalized = conf / uv;
  };
  double h1, c1;
  totals(1.0, h1, c1);
  BOOST_CHECK(c1 > 1e-3); // not trivially zero
  for (double s : {0.01, 0.37, 2.5, 1000.0}) {
    double hs, cs;
    totals(s, hs, cs);
    BOOST_CHECK(close(hs, s * s * h1, 1e-12, 0));
    BOOST_CHECK(close(cs, c1, 1e-12, 0));
  }
}
