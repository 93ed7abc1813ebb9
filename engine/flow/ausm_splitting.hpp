#pragma once
// Pieces shared by the AUSM family (Liou 1996, 2006; docs/theory/flow-numerics.md section 3.4):
// the split Mach polynomials of degree four and the split pressure polynomials of degree five,
//   M+-(M) = +-(M +- 1)^2 / 4 +- beta (M^2 - 1)^2        (|M| < 1),  (M +- |M|) / 2 otherwise,
//   P+-(M) = (M +- 1)^2 (2 -+ M) / 4 +- alpha M (M^2 - 1)^2  (|M| < 1),  (1 +- sign M) / 2
//   otherwise,
// and the interface speed of sound from the critical speeds of sound
//   c*^2 = 2 (gamma - 1) / (gamma + 1) H_n,  H_n = c^2 / (gamma - 1) + q^2 / 2,
//   c_L^ = c*_L^2 / max(c*_L, q_L),  c_R^ = c*_R^2 / max(c*_R, -q_R),  c_1/2 = min(c_L^, c_R^),
// with q the normal velocity relative to the face (H_n uses it instead of |u|, see the theory
// page).
#include <algorithm>
#include <cmath>

#include "engine/flow/gas.hpp"

namespace mtsflow::flow::ausm {

inline constexpr double beta = 1.0 / 8.0;

/// M+ (sign > 0) or M- (sign < 0) of degree four.
constexpr double mach_split(double m, double sign) {
  if (m >= 1.0 || m <= -1.0) return 0.5 * (m + sign * (m < 0.0 ? -m : m));
  const double a = m + sign, b = m * m - 1.0;
  return sign * (0.25 * a * a + beta * b * b);
}

/// P+ (sign > 0) or P- (sign < 0) of degree five with parameter alpha (3/16 in AUSM+).
constexpr double pressure_split(double m, double sign, double alpha) {
  if (m >= 1.0 || m <= -1.0) return 0.5 * (1.0 + sign * (m < 0.0 ? -1.0 : 1.0));
  const double a = m + sign, b = m * m - 1.0;
  return 0.25 * a * a * (2.0 - sign * m) + sign * alpha * m * b * b;
}

/// Interface speed of sound c_1/2 from the relative normal velocities q_L, q_R (per unit area).
inline double interface_sound_speed(const Gas& gas, const Prim& left, const Prim& right,
                                    double q_left, double q_right) {
  const double g = gas.gamma;
  auto critical2 = [&](const Prim& w, double q) {
    return 2.0 / (g + 1.0) * (g * w.p / w.rho) + (g - 1.0) / (g + 1.0) * q * q;
  };
  const double cl2 = critical2(left, q_left), cr2 = critical2(right, q_right);
  const double cl = cl2 / std::max(std::sqrt(cl2), q_left);
  const double cr = cr2 / std::max(std::sqrt(cr2), -q_right);
  return std::min(cl, cr);
}

}  // namespace mtsflow::flow::ausm
