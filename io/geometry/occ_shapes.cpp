#include <gmsh.h>

#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.hpp"
#include "io/geometry/grid_detail.hpp"

namespace mtsflow::geometry::detail {
namespace {

namespace occ = gmsh::model::occ;

// The section at span station y as a closed wire: front spline (upper max-thickness point,
// leading edge, lower max-thickness point, smooth through the nose), then the lower and upper
// aft splines meeting at the sharp trailing edge.
int add_section_wire(const WingSpec& wing, const SectionTable& s, double y) {
  const double c = wing_chord_m(wing, y), xle = wing_leading_edge_x_m(wing, y);
  const std::size_t n = s.x_over_c.size(), m = max_thickness_row(s);
  auto point = [&](std::size_t k, double side) {
    return occ::addPoint(xle + s.x_over_c[k] * c, y, side * s.half_thickness_over_c[k] * c);
  };
  std::vector<int> upper(n), lower(n);
  upper[0] = lower[0] = point(0, 1.0);
  upper[n - 1] = lower[n - 1] = point(n - 1, 1.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    upper[k] = point(k, 1.0);
    lower[k] = point(k, -1.0);
  }
  std::vector<int> front, aft_lower, aft_upper;
  for (std::size_t k = m; k >= 1; --k) front.push_back(upper[k]);
  front.push_back(upper[0]);
  for (std::size_t k = 1; k <= m; ++k) front.push_back(lower[k]);
  for (std::size_t k = m; k < n; ++k) aft_lower.push_back(lower[k]);
  for (std::size_t k = n; k-- > m;) aft_upper.push_back(upper[k]);
  // The front spline is split at the leading edge, so that the leading-edge line is an edge of
  // the surface (mesh nodes on it) while the section stays smooth through the nose.
  const gmsh::vectorpair curves{
      {1, occ::addSpline(front)}, {1, occ::addSpline(aft_lower)}, {1, occ::addSpline(aft_upper)}};
  gmsh::vectorpair pieces;
  std::vector<gmsh::vectorpair> map;
  occ::fragment(curves, {{0, upper[0]}}, pieces, map);
  if (map.size() != 4 || map[0].size() != 2 || map[1].size() != 1 || map[2].size() != 1) {
    throw RunError("wing geometry: could not split the section's nose");
  }
  auto z_max = [](int tag) {
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
    occ::getBoundingBox(1, tag, x0, y0, z0, x1, y1, z1);
    return z1;
  };
  int front_upper = map[0][0].second, front_lower = map[0][1].second;
  if (z_max(front_upper) < z_max(front_lower)) std::swap(front_upper, front_lower);
  return occ::addWire({front_upper, front_lower, map[1][0].second, map[2][0].second}, -1, true);
}

}  // namespace

int add_wing_solid(const WingSpec& wing, const SectionTable& section) {
  const int root = add_section_wire(wing, section, 0.0);
  const int tip = add_section_wire(wing, section, wing.semi_span_m);
  gmsh::vectorpair out;
  occ::addThruSections({root, tip}, out, -1, true, true);
  for (const auto& [dim, tag] : out) {
    if (dim == 3) return tag;
  }
  throw RunError("wing geometry: the thru-sections gave no solid");
}

int add_store_solid(const StoreSpec& s) {
  const double r = 0.5 * s.diameter_m, ln = s.nose_length_m, length = s.length_m;
  const double rho = (r * r + ln * ln) / (2.0 * r);
  const double rb = 0.5 * s.tail_base_diameter_m;
  // Profile in the x-y half plane, revolved about the x axis.
  const int p_nose = occ::addPoint(0, 0, 0);
  const int p_centre = occ::addPoint(ln, r - rho, 0);
  const int p_shoulder = occ::addPoint(ln, r, 0);
  const int p_tail = occ::addPoint(length - s.tail_length_m, r, 0);
  const int p_base = occ::addPoint(length, rb, 0);
  const int p_end = occ::addPoint(length, 0, 0);
  const std::vector<int> curves{occ::addCircleArc(p_nose, p_centre, p_shoulder),
                                occ::addLine(p_shoulder, p_tail), occ::addLine(p_tail, p_base),
                                occ::addLine(p_base, p_end), occ::addLine(p_end, p_nose)};
  const int profile = occ::addPlaneSurface({occ::addCurveLoop(curves)});
  occ::remove({{0, p_centre}});
  gmsh::vectorpair revolved;
  occ::revolve({{2, profile}}, 0, 0, 0, 1, 0, 0, 2.0 * std::numbers::pi, revolved);
  int body = -1;
  for (const auto& [dim, tag] : revolved) {
    if (dim == 3) body = tag;
  }
  // Flat-plate delta wing: triangle in z = -h extruded by the thickness.
  const double h = 0.5 * s.wing_thickness_m, b = 0.5 * s.wing_span_m;
  const double xa = store_wing_apex_x_m(s);
  const int a = occ::addPoint(xa, 0, -h), t1 = occ::addPoint(length, b, -h),
            t2 = occ::addPoint(length, -b, -h);
  const int plate = occ::addPlaneSurface(
      {occ::addCurveLoop({occ::addLine(a, t1), occ::addLine(t1, t2), occ::addLine(t2, a)})});
  gmsh::vectorpair extruded;
  occ::extrude({{2, plate}}, 0, 0, 2.0 * h, extruded);
  int wing = -1;
  for (const auto& [dim, tag] : extruded) {
    if (dim == 3) wing = tag;
  }
  if (body < 0 || wing < 0) throw RunError("store geometry: revolve or extrude gave no solid");
  gmsh::vectorpair fused;
  std::vector<gmsh::vectorpair> map;
  occ::fuse({{3, body}}, {{3, wing}}, fused, map);
  if (fused.size() != 1 || fused[0].first != 3) {
    throw RunError("store geometry: fusing the body and the delta wing did not give one solid");
  }
  return fused[0].second;
}

}  // namespace mtsflow::geometry::detail
