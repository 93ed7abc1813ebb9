// Flux Jacobian dF/dU of the physical ALE flux: central finite differences, the analytic
// eigenvectors, homogeneity F = A U, the matrix-free product, and the split A+- = (A +- rho I)/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/flow/flux_jacobian.hpp"
#include "flow_test_util.hpp"

namespace mtsflow::flow {
namespace {

using test::Random;

// Typical magnitude of each conservative variable (momentum: |rho u| + rho c, never zero).
State5 cons_scale(const Gas& gas, const Prim& w) {
  const Cons u = to_cons(gas, w);
  const double m = norm(u.rho_u) + w.rho * sound_speed(gas, w);
  return {u.rho, m, m, m, u.rho_E};
}

Flux flux_of_cons(const Gas& gas, const State5& u, const Vec3& n, double s) {
  return physical_flux(gas, to_prim(gas, cons_from_array(u)), n, s);
}

TEST(FluxJacobian, MatchesCentralFiniteDifferences) {
  const Gas gas;
  Random rng(11);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Prim w = test::random_prim(gas, rng);
    const Vec3 n = test::random_area_normal(rng);
    const double s = test::random_face_speed(gas, rng, w, n);
    const Matrix5 a = flux_jacobian(gas, w, n, s);
    const State5 u = to_array(to_cons(gas, w)), scale = cons_scale(gas, w);
    // Column j scaled by the magnitude of U_j turns every entry into flux units; compare each
    // row against the largest scaled entry of that row.
    Matrix5 fd{};
    for (std::size_t j = 0; j < 5; ++j) {
      const double h = 1e-5 * scale[j];
      State5 up = u, um = u;
      up[j] += h;
      um[j] -= h;
      const State5 d = to_array(flux_of_cons(gas, up, n, s) - flux_of_cons(gas, um, n, s));
      for (std::size_t i = 0; i < 5; ++i) fd[5 * i + j] = d[i] / (2.0 * h);
    }
    for (std::size_t i = 0; i < 5; ++i) {
      double row = 0.0, err = 0.0;
      for (std::size_t j = 0; j < 5; ++j) {
        row = std::max(row, std::abs(a[5 * i + j]) * scale[j]);
        err = std::max(err, std::abs(a[5 * i + j] - fd[5 * i + j]) * scale[j]);
      }
      worst = std::max(worst, err / row);
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(FluxJacobian, HomogeneousOfDegreeOneAndMatrixFreeProductAgrees) {
  const Gas gas;
  Random rng(12);
  for (int k = 0; k < 100; ++k) {
    const Prim w = test::random_prim(gas, rng);
    const Vec3 n = test::random_area_normal(rng);
    const double s = test::random_face_speed(gas, rng, w, n);
    const Matrix5 a = flux_jacobian(gas, w, n, s);
    const State5 u = to_array(to_cons(gas, w)), scale = cons_scale(gas, w);
    const State5 fscale = test::flux_scale(gas, w, w, n, s);
    // F(U) = A(U) U for the Euler flux, moving face included.
    EXPECT_LT(
        test::scaled_error(flux_from_array(multiply(a, u)), physical_flux(gas, w, n, s), fscale),
        1e-13);
    State5 du{};
    for (std::size_t j = 0; j < 5; ++j) du[j] = rng.uniform(-1.0, 1.0) * scale[j];
    EXPECT_LT(test::scaled_error(flux_from_array(flux_jacobian_times(gas, w, n, s, du)),
                                 flux_from_array(multiply(a, du)), fscale),
              1e-13);
  }
}

TEST(FluxJacobian, EigenvectorsHaveTheShiftedEigenvalues) {
  const Gas gas;
  Random rng(13);
  for (int k = 0; k < 100; ++k) {
    const Prim w = test::random_prim(gas, rng);
    const Vec3 n = test::random_area_normal(rng);
    const double s = test::random_face_speed(gas, rng, w, n);
    const double area = norm(n), c = sound_speed(gas, w), h = total_enthalpy(gas, w);
    const Vec3 nh = (1.0 / area) * n;
    const double vn = dot(w.u, nh), vr = dot(w.u, n) - s;
    Vec3 t = cross(nh, rng.unit_vector());
    t = (1.0 / norm(t)) * t;
    const Vec3 t2 = cross(nh, t);
    struct Pair {
      State5 r;
      double lambda;
    };
    auto vec = [](double a, const Vec3& v, double e) { return State5{a, v.x, v.y, v.z, e}; };
    const Pair pairs[] = {
        {vec(1.0, w.u - c * nh, h - c * vn), vr - c * area},
        {vec(1.0, w.u + c * nh, h + c * vn), vr + c * area},
        {vec(1.0, w.u, 0.5 * dot(w.u, w.u)), vr},
        {vec(0.0, t, dot(w.u, t)), vr},
        {vec(0.0, t2, dot(w.u, t2)), vr},
    };
    const Matrix5 a = flux_jacobian(gas, w, n, s);
    const double rho_a = spectral_radius(gas, w, n, s);
    const Matrix5 ap = flux_jacobian_split(gas, w, n, s, 1.0, 1.5);
    const Matrix5 am = flux_jacobian_split(gas, w, n, s, -1.0, 1.5);
    double max_lambda = 0.0;
    for (const Pair& pr : pairs) {
      max_lambda = std::max(max_lambda, std::abs(pr.lambda));
      const State5 ar = multiply(a, pr.r), apr = multiply(ap, pr.r), amr = multiply(am, pr.r);
      const double lp = 0.5 * (pr.lambda + 1.5 * rho_a), lm = 0.5 * (pr.lambda - 1.5 * rho_a);
      EXPECT_GE(lp, 0.0);
      EXPECT_LE(lm, 0.0);
      // Each row compared in its own units: 1, m/s, J/kg times the dimensionless size of r.
      const double speed = c + norm(w.u);
      const double rsize = std::abs(pr.r[0]) + std::abs(pr.r[4]) / h +
                           (std::abs(pr.r[1]) + std::abs(pr.r[2]) + std::abs(pr.r[3])) / speed;
      const State5 unit{1.0, speed, speed, speed, h};
      for (std::size_t i = 0; i < 5; ++i) {
        const double tol = 1e-12 * rho_a * rsize * unit[i];
        EXPECT_NEAR(ar[i], pr.lambda * pr.r[i], tol);
        EXPECT_NEAR(apr[i], lp * pr.r[i], tol);
        EXPECT_NEAR(amr[i], lm * pr.r[i], tol);
      }
    }
    EXPECT_NEAR(max_lambda, rho_a, 1e-12 * rho_a);
  }
}

TEST(FluxJacobian, SplitJacobiansAddUpAndMatchTheMatrixFreeIncrement) {
  const Gas gas;
  Random rng(14);
  for (int k = 0; k < 50; ++k) {
    const Prim w = test::random_prim(gas, rng);
    const Vec3 n = test::random_area_normal(rng);
    const double s = test::random_face_speed(gas, rng, w, n);
    const double omega = k % 2 == 0 ? 1.0 : 1.2;
    const Matrix5 a = flux_jacobian(gas, w, n, s);
    const Matrix5 ap = flux_jacobian_split(gas, w, n, s, 1.0, omega);
    const Matrix5 am = flux_jacobian_split(gas, w, n, s, -1.0, omega);
    const double r = omega * spectral_radius(gas, w, n, s);
    double amax = 0.0;
    for (double x : a) amax = std::max(amax, std::abs(x));
    for (std::size_t i = 0; i < 25; ++i) {
      EXPECT_NEAR(ap[i] + am[i], a[i], 1e-14 * amax);
      EXPECT_NEAR(ap[i] - am[i], i % 6 == 0 ? r : 0.0, 1e-14 * (amax + r));
    }
    const State5 scale = cons_scale(gas, w);
    State5 du{};
    for (std::size_t j = 0; j < 5; ++j) du[j] = rng.uniform(-1.0, 1.0) * scale[j];
    const State5 fscale = test::flux_scale(gas, w, w, n, s);
    for (double sign : {1.0, -1.0}) {
      const Flux matrix = flux_from_array(multiply(sign > 0 ? ap : am, du));
      const Flux free = flux_from_array(split_flux_increment(gas, w, n, s, du, sign, omega));
      EXPECT_LT(test::scaled_error(matrix, free, fscale), 1e-13);
    }
  }
}

}  // namespace
}  // namespace mtsflow::flow
