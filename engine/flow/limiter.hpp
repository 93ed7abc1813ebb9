#pragma once
// Slope limiters of the piecewise-linear reconstruction (docs/theory/flow-numerics.md section 5).
// For a cell i, a face (or edge midpoint) at r_f and one variable q with gradient g:
//   delta_face = g . (r_f - r_i)                  the unlimited reconstruction increment,
//   delta_max  = max_j q_j - q_i >= 0,  delta_min = min_j q_j - q_i <= 0  over i and its
//   neighbours,
// each limiter returns the factor phi in [0, 1] of that face; the cell's factor is the minimum
// over its faces. Barth & Jespersen (1989):
//   phi = min(1, delta_max / delta_face)   (delta_face > 0),  min(1, delta_min / delta_face)  (<
//   0);
// Venkatakrishnan (1995), with D = delta_max (delta_face > 0) or delta_min (delta_face < 0):
//   phi = (D^2 + eps^2 + 2 D delta_face) / (D^2 + 2 delta_face^2 + D delta_face + eps^2),
// clipped to 1 (the function itself peaks at 1.094 for D / delta_face = 2 + 2 sqrt 2),
// eps^2 = (K h)^3 with h a cell length and K a user constant.
// All three share one signature so they can be passed as a policy.
#include <algorithm>

namespace mtsflow::flow {

/// No limiting: phi = 1.
constexpr double limiter_none(double /*delta_max*/, double /*delta_min*/, double /*delta_face*/,
                              double /*eps2*/ = 0.0) {
  return 1.0;
}

/// Barth-Jespersen; eps2 is ignored.
constexpr double limiter_barth_jespersen(double delta_max, double delta_min, double delta_face,
                                         double /*eps2*/ = 0.0) {
  if (delta_face > 0.0) return std::clamp(delta_max / delta_face, 0.0, 1.0);
  if (delta_face < 0.0) return std::clamp(delta_min / delta_face, 0.0, 1.0);
  return 1.0;
}

/// Venkatakrishnan with the smoothing eps2 = venkat_epsilon2(K, h).
constexpr double limiter_venkatakrishnan(double delta_max, double delta_min, double delta_face,
                                         double eps2) {
  if (delta_face == 0.0) return 1.0;
  const double d = delta_face > 0.0 ? delta_max : delta_min;
  const double num = d * d + eps2 + 2.0 * d * delta_face;
  const double den = d * d + 2.0 * delta_face * delta_face + d * delta_face + eps2;
  return std::clamp(num / den, 0.0, 1.0);
}

/// Venkatakrishnan's eps^2 = (K h)^3 for a cell length h and constant K (a few, typically 0.3-5).
constexpr double venkat_epsilon2(double k, double h) {
  const double kh = k * h;
  return kh * kh * kh;
}

}  // namespace mtsflow::flow
