// Exact wetted area and volume of the store; the formulas are derived in docs/geometry.md.
#include <cmath>
#include <functional>
#include <numbers>

#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry {
namespace {

constexpr double pi = std::numbers::pi;

// Composite Simpson rule with `panels` (even) panels.
double simpson(const std::function<double(double)>& f, double a, double b, int panels) {
  if (!(b > a)) return 0.0;
  const double h = (b - a) / panels;
  double sum = f(a) + f(b);
  for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

// dr/dx of the body profile (one-sided inside each segment).
double radius_slope(const StoreSpec& s, double x) {
  const double r = 0.5 * s.diameter_m, ln = s.nose_length_m;
  if (x < ln) {
    const double rho = (r * r + ln * ln) / (2.0 * r);
    const double d = ln - x;
    return d / std::sqrt(rho * rho - d * d);
  }
  if (x <= s.length_m - s.tail_length_m) return 0.0;
  return (0.5 * s.tail_base_diameter_m - r) / s.tail_length_m;
}

// Integral of sqrt(r^2 - z^2) from 0 to z.
double circle_primitive(double r, double z) {
  return 0.5 *
         (z * std::sqrt(std::max(0.0, r * r - z * z)) + r * r * std::asin(std::min(1.0, z / r)));
}

// Integrates f over [a, b] split at the body's segment ends.
double over_body(const StoreSpec& s, const std::function<double(double)>& f, double a, double b) {
  constexpr int panels = 20000;
  const double breaks[] = {0.0, s.nose_length_m, s.length_m - s.tail_length_m, s.length_m};
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = std::max(a, breaks[k]), hi = std::min(b, breaks[k + 1]);
    sum += simpson(f, lo, hi, panels);
  }
  return sum;
}

}  // namespace

StoreMeasures store_measures(const StoreSpec& s) {
  const double length = s.length_m, h = 0.5 * s.wing_thickness_m, b = 0.5 * s.wing_span_m;
  const double rb = 0.5 * s.tail_base_diameter_m, xa = store_wing_apex_x_m(s);
  const double dwdx = 1.0 / std::tan(s.wing_sweep_deg * pi / 180.0);
  auto r = [&](double x) { return store_radius_m(s, x); };
  auto w = [&](double x) { return store_wing_half_span_m(s, x); };
  auto ds = [&](double x) { return std::sqrt(1.0 + std::pow(radius_slope(s, x), 2)); };

  StoreMeasures m;
  // Body of revolution: lateral surface, flat base, volume.
  m.wetted_area_m2 = over_body(
      s, [&](double x) { return 2.0 * pi * r(x) * ds(x); }, 0.0, length);
  m.wetted_area_m2 += pi * rb * rb;
  m.volume_m3 = over_body(
      s, [&](double x) { return pi * r(x) * r(x); }, 0.0, length);

  // Body surface covered by the plate (|z| <= h, |y| <= w), both sides.
  m.wetted_area_m2 -= over_body(
      s,
      [&](double x) {
        const double alpha = std::asin(std::min(1.0, h / r(x)));
        const double beta = std::acos(std::min(1.0, w(x) / r(x)));
        return 4.0 * r(x) * ds(x) * std::max(0.0, alpha - beta);
      },
      xa, length);
  // Upper and lower plate faces outside the body, both sides.
  m.wetted_area_m2 += over_body(
      s, [&](double x) { return 4.0 * std::max(0.0, w(x) - std::sqrt(r(x) * r(x) - h * h)); }, xa,
      length);
  // Leading-edge faces (height 2h) outside the body, both sides.
  m.wetted_area_m2 += over_body(
      s,
      [&](double x) {
        const double gap2 = r(x) * r(x) - w(x) * w(x);
        const double outside =
            gap2 <= 0.0 ? 2.0 * h : std::max(0.0, 2.0 * h - 2.0 * std::sqrt(gap2));
        return 2.0 * std::sqrt(1.0 + dwdx * dwdx) * outside;
      },
      xa, length);
  // Trailing-edge face in the base plane, outside the base disk.
  m.wetted_area_m2 += 2.0 * b * 2.0 * h - 4.0 * circle_primitive(rb, h);
  // Plate volume outside the body: cross-section |z| <= h, r^2 - z^2 < w^2, both sides.
  m.volume_m3 += over_body(
      s,
      [&](double x) {
        const double rx = r(x), wx = w(x);
        const double z0 = std::sqrt(std::max(0.0, rx * rx - wx * wx));
        if (z0 >= h) return 0.0;
        return 4.0 * (wx * (h - z0) - (circle_primitive(rx, h) - circle_primitive(rx, z0)));
      },
      xa, length);
  return m;
}

}  // namespace mtsflow::geometry
