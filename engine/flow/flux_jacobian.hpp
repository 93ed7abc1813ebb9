#pragma once
// Jacobians of the physical ALE flux F(U; n, s) = F_c(U) . n - s U (docs/theory/flow-numerics.md
// section 4). With V = u . n, phi = (gamma - 1) |u|^2 / 2 and H the total enthalpy,
//   A = dF/dU = [ -s          n^T                                     0            ]
//               [ phi n - u V  u n^T - (gamma-1) n u^T + (V - s) I    (gamma-1) n  ]
//               [ (phi - H) V  H n^T - (gamma-1) V u^T                gamma V - s  ],
// its product with an increment dU (dp = (gamma-1)(dE - u . dm) + phi drho, theta = n . dm - V
// drho)
//   A dU = (theta + (V - s) drho,  u theta + n dp + (V - s) dm,  H theta + V dp + (V - s) dE),
// and the approximate upwind split used by SGS / LU-SGS (Jameson & Yoon 1987)
//   A+- = (A +- omega rho_A I) / 2,  rho_A = |V - s| + c |n|,  omega >= 1,
// whose eigenvalues (lambda +- omega rho_A) / 2 are >= 0 for A+ and <= 0 for A-.
#include <array>
#include <cstddef>

#include "engine/flow/gas.hpp"

namespace mtsflow::flow {

/// A 5x5 matrix, row-major: entry (i, j) at [5 i + j].
using Matrix5 = std::array<double, 25>;

constexpr State5 multiply(const Matrix5& a, const State5& x) {
  State5 y{};
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t j = 0; j < 5; ++j) y[i] += a[5 * i + j] * x[j];
  return y;
}

/// The exact Jacobian dF/dU of the physical ALE flux at the state w.
constexpr Matrix5 flux_jacobian(const Gas& gas, const Prim& w, const Vec3& area_normal,
                                double face_speed) {
  const double gm1 = gas.gamma - 1.0;
  const double v = dot(w.u, area_normal);
  const double phi = 0.5 * gm1 * dot(w.u, w.u);
  const double h = total_enthalpy(gas, w);
  const std::array<double, 3> n = {area_normal.x, area_normal.y, area_normal.z};
  const std::array<double, 3> u = {w.u.x, w.u.y, w.u.z};
  Matrix5 a{};
  a[0] = -face_speed;
  for (std::size_t j = 0; j < 3; ++j) a[1 + j] = n[j];
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t row = 5 * (i + 1);
    a[row] = phi * n[i] - u[i] * v;
    for (std::size_t j = 0; j < 3; ++j)
      a[row + 1 + j] = u[i] * n[j] - gm1 * n[i] * u[j] + (i == j ? v - face_speed : 0.0);
    a[row + 4] = gm1 * n[i];
  }
  a[20] = (phi - h) * v;
  for (std::size_t j = 0; j < 3; ++j) a[21 + j] = h * n[j] - gm1 * v * u[j];
  a[24] = gas.gamma * v - face_speed;
  return a;
}

/// A dU without forming A, with the total enthalpy h = H(w) given.
constexpr State5 flux_jacobian_times(const Gas& gas, const Prim& w, double h,
                                     const Vec3& area_normal, double face_speed, const State5& du) {
  const double gm1 = gas.gamma - 1.0;
  const double v = dot(w.u, area_normal);
  const double vr = v - face_speed;
  const Vec3 dm{du[1], du[2], du[3]};
  const double dp = gm1 * (du[4] - dot(w.u, dm)) + 0.5 * gm1 * dot(w.u, w.u) * du[0];
  const double theta = dot(area_normal, dm) - v * du[0];
  const Vec3 mom = theta * w.u + dp * area_normal + vr * dm;
  return {theta + vr * du[0], mom.x, mom.y, mom.z, h * theta + v * dp + vr * du[4]};
}

/// A dU without forming A.
constexpr State5 flux_jacobian_times(const Gas& gas, const Prim& w, const Vec3& area_normal,
                                     double face_speed, const State5& du) {
  return flux_jacobian_times(gas, w, total_enthalpy(gas, w), area_normal, face_speed, du);
}

/// A+ (sign > 0) or A- (sign < 0) = (A +- omega rho_A I) / 2.
inline Matrix5 flux_jacobian_split(const Gas& gas, const Prim& w, const Vec3& area_normal,
                                   double face_speed, double sign, double omega = 1.0) {
  Matrix5 a = flux_jacobian(gas, w, area_normal, face_speed);
  const double r = omega * spectral_radius(gas, w, area_normal, face_speed);
  for (double& x : a) x *= 0.5;
  for (std::size_t i = 0; i < 5; ++i) a[6 * i] += 0.5 * (sign > 0.0 ? r : -r);
  return a;
}

/// The same with the sound speed c = c(w) and total enthalpy h = H(w) given (computed once per
/// vertex instead of once per neighbour in the sweeps); the same bits as the version below.
inline State5 split_flux_increment(const Gas& gas, const Prim& w, double c, double h,
                                   const Vec3& area_normal, double face_speed, const State5& du,
                                   double sign, double omega) {
  State5 y = flux_jacobian_times(gas, w, h, area_normal, face_speed, du);
  const double rho = std::abs(dot(w.u, area_normal) - face_speed) + c * norm(area_normal);
  const double r = (sign > 0.0 ? 1.0 : -1.0) * omega * rho;
  for (std::size_t i = 0; i < 5; ++i) y[i] = 0.5 * (y[i] + r * du[i]);
  return y;
}

/// A+- dU = (A dU +- omega rho_A dU) / 2 without forming A (the LU-SGS sweep increment).
inline State5 split_flux_increment(const Gas& gas, const Prim& w, const Vec3& area_normal,
                                   double face_speed, const State5& du, double sign,
                                   double omega = 1.0) {
  State5 y = flux_jacobian_times(gas, w, area_normal, face_speed, du);
  const double r =
      (sign > 0.0 ? 1.0 : -1.0) * omega * spectral_radius(gas, w, area_normal, face_speed);
  for (std::size_t i = 0; i < 5; ++i) y[i] = 0.5 * (y[i] + r * du[i]);
  return y;
}

}  // namespace mtsflow::flow
