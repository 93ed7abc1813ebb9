#include <cmath>
#include <numbers>

#include "io/geometry/shapes.hpp"

#include "engine/structure/agard445.hpp"

namespace mtsflow::geometry {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// The wing's planform (root leading edge at the origin) in the engine's one definition of a
/// straight-tapered planform.
structure::TrapezoidalPlanform planform_of(const WingSpec& wing) {
  return {0.0, wing.root_chord_m, wing.tip_leading_edge_x_m, wing.tip_chord_m, wing.semi_span_m};
}

}  // namespace

double wing_leading_edge_x_m(const WingSpec& wing, double y_m) {
  return planform_of(wing).leading_edge_x_m(y_m);
}

double wing_chord_m(const WingSpec& wing, double y_m) {
  return planform_of(wing).chord_m(y_m);
}

double wing_planform_area_m2(const WingSpec& wing) {
  return 0.5 * (wing.root_chord_m + wing.tip_chord_m) * wing.semi_span_m;
}

double wing_leading_edge_sweep_deg(const WingSpec& wing) {
  return std::atan2(wing.tip_leading_edge_x_m, wing.semi_span_m) / deg;
}

double wing_quarter_chord_sweep_deg(const WingSpec& wing) {
  const double dx = wing.tip_leading_edge_x_m + 0.25 * (wing.tip_chord_m - wing.root_chord_m);
  return std::atan2(dx, wing.semi_span_m) / deg;
}

Rotation store_rotation(const StoreSpec& store) {
  const double cr = std::cos(store.roll_deg * deg), sr = std::sin(store.roll_deg * deg);
  const double cp = std::cos(store.pitch_deg * deg), sp = std::sin(store.pitch_deg * deg);
  const double cy = std::cos(store.yaw_deg * deg), sy = std::sin(store.yaw_deg * deg);
  // Rz(yaw) * Ry(pitch) * Rx(roll), row by row.
  return {Vec3{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
          Vec3{sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
          Vec3{-sp, cp * sr, cp * cr}};
}

Vec3 rotate(const Rotation& r, const Vec3& v) {
  return {dot(r[0], v), dot(r[1], v), dot(r[2], v)};
}

Vec3 rotate_back(const Rotation& r, const Vec3& v) {
  return r[0] * v.x + r[1] * v.y + r[2] * v.z;
}

StorePlacement store_placement(const StoreSpec& store) {
  StorePlacement p;
  p.rotation = store_rotation(store);
  p.nose_m = store.nose_position_m;
  p.axis = rotate(p.rotation, Vec3{1.0, 0.0, 0.0});
  p.centre_of_mass_m = store_to_cfd(p, Vec3{store.centre_of_mass_from_nose_m, 0.0, 0.0});
  return p;
}

Vec3 store_to_cfd(const StorePlacement& p, const Vec3& body_m) {
  return p.nose_m + rotate(p.rotation, body_m);
}

double store_radius_m(const StoreSpec& store, double x_m) {
  const double r = 0.5 * store.diameter_m, ln = store.nose_length_m;
  const double tail_start = store.length_m - store.tail_length_m;
  if (x_m <= 0.0) return 0.0;
  if (x_m < ln) {
    const double rho = (r * r + ln * ln) / (2.0 * r);  // tangent-ogive radius
    const double d = ln - x_m;
    return std::sqrt(rho * rho - d * d) + r - rho;
  }
  if (x_m <= tail_start) return r;
  const double rb = 0.5 * store.tail_base_diameter_m;
  const double s = std::min(1.0, (x_m - tail_start) / store.tail_length_m);
  return r + s * (rb - r);
}

double store_wing_apex_x_m(const StoreSpec& store) {
  return store.length_m - 0.5 * store.wing_span_m * std::tan(store.wing_sweep_deg * deg);
}

double store_wing_half_span_m(const StoreSpec& store, double x_m) {
  const double xa = store_wing_apex_x_m(store);
  if (x_m <= xa) return 0.0;
  return (std::min(x_m, store.length_m) - xa) / std::tan(store.wing_sweep_deg * deg);
}

std::vector<Vec3> store_sample_points(const StoreSpec& store) {
  std::vector<Vec3> points;
  constexpr int stations = 80, angles = 36;
  for (int i = 0; i <= stations; ++i) {
    const double x = store.length_m * i / stations;
    const double r = store_radius_m(store, x);
    for (int k = 0; k < angles; ++k) {
      const double a = 2.0 * std::numbers::pi * k / angles;
      points.push_back({x, r * std::cos(a), r * std::sin(a)});
    }
  }
  const double xa = store_wing_apex_x_m(store), b = 0.5 * store.wing_span_m;
  const double h = 0.5 * store.wing_thickness_m;
  for (int i = 0; i <= stations; ++i) {
    const double x = xa + (store.length_m - xa) * i / stations;
    const double w = store_wing_half_span_m(store, x);
    for (double side : {-1.0, 1.0}) {
      for (double z : {-h, h}) points.push_back({x, side * w, z});
    }
  }
  for (int i = 0; i <= stations; ++i) {
    const double y = -b + 2.0 * b * i / stations;
    for (double z : {-h, h}) points.push_back({store.length_m, y, z});
  }
  return points;
}

}  // namespace mtsflow::geometry
