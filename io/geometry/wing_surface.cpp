// The structured wing surface of the grids with prism layers: the four ruled faces between the
// root and tip sections meshed transfinite (docs/geometry.md, "Wing surface for prism layers").
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "io/geometry/grid_detail.hpp"
#include "io/geometry/grids.hpp"
#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry::detail {
namespace {

namespace occ = gmsh::model::occ;

// Base spacings (level factor 1; the coarse level is 0.88 of them).
constexpr double leading_edge_over_c = 0.00045, trailing_edge_over_c = 0.0057;
constexpr double max_thickness_m = 0.025, spanwise_m = 0.04, fan_m = 0.00625;

struct CurveEnds {
  Vec3 start, end;
};

CurveEnds curve_ends(int curve) {
  std::vector<double> lo, hi, xs, xe;
  gmsh::model::getParametrizationBounds(1, curve, lo, hi);
  gmsh::model::getValue(1, curve, lo, xs);
  gmsh::model::getValue(1, curve, hi, xe);
  return {{xs[0], xs[1], xs[2]}, {xe[0], xe[1], xe[2]}};
}

bool in_section_plane(int curve, double span) {
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  occ::getBoundingBox(1, curve, x0, y0, z0, x1, y1, z1);
  return y1 - y0 < 1e-3 * span;
}

// Chordwise station x/c of a section point.
double chord_station(const WingSpec& wing, const Vec3& p) {
  return (p.x - wing_leading_edge_x_m(wing, p.y)) / wing_chord_m(wing, p.y);
}

}  // namespace

Progression progression(double length, double h_start, double h_end) {
  if (!(length > 0.0) || !(h_start > 0.0) || !(h_end > 0.0) || h_start >= length || h_end >= length)
    throw RunError("wing surface: spacings " + std::to_string(h_start) + " and " +
                   std::to_string(h_end) + " m do not fit a curve of " + std::to_string(length) +
                   " m");
  const double ratio = (length - h_start) / (length - h_end);
  if (std::abs(ratio - 1.0) < 1e-9) {
    return {std::max(1, static_cast<int>(std::lround(length / h_start))), 1.0};
  }
  const double n = 1.0 + std::log(h_end / h_start) / std::log(ratio);
  const int intervals = std::max(1, static_cast<int>(std::lround(n)));
  // Gmsh scales the progression to the curve's length; keep the ratio that makes the first
  // spacing h_start for this count.
  double q = ratio;
  for (int it = 0; it < 100; ++it) {  // h_start (q^n - 1) / (q - 1) = length, by fixed point
    const double next = std::pow(1.0 + length * (q - 1.0) / h_start, 1.0 / intervals);
    if (std::abs(next - q) < 1e-14) break;
    q = next;
  }
  return {intervals, q};
}

WingSurfaceSpacing wing_surface_spacing(MeshLevel level) {
  const double k = level_size_factor(level);
  return {k * leading_edge_over_c, k * max_thickness_m, k * trailing_edge_over_c, k * spanwise_m,
          k * fan_m};
}

void set_structured_wing_surface(const std::vector<int>& wing_faces, const WingSpec& wing,
                                 const WingSurfaceSpacing& spacing) {
  const double span = wing.semi_span_m, c_root = wing.root_chord_m;
  std::set<int> section_curves, span_curves;
  std::vector<int> ruled;
  for (int face : wing_faces) {
    gmsh::vectorpair curves;
    gmsh::model::getBoundary({{2, face}}, curves, false, false, false);
    std::vector<int> in_plane, across;
    for (const auto& [dim, tag] : curves)
      (in_section_plane(std::abs(tag), span) ? in_plane : across).push_back(std::abs(tag));
    if (across.empty()) continue;  // the flat tip face: unstructured
    if (curves.size() != 4 || in_plane.size() != 2 || across.size() != 2)
      throw RunError("wing surface: a ruled face of the wing has " + std::to_string(curves.size()) +
                     " curves, expected 4 (2 sections, 2 spanwise)");
    ruled.push_back(face);
    section_curves.insert(in_plane.begin(), in_plane.end());
    span_curves.insert(across.begin(), across.end());
  }
  if (ruled.size() != 4)
    throw RunError("wing surface: found " + std::to_string(ruled.size()) +
                   " ruled faces, expected 4");
  // Spanwise: uniform, the same count on every line so that the four faces are transfinite.
  const int span_intervals = std::max(2, static_cast<int>(std::ceil(span / spacing.spanwise_m)));
  for (int c : span_curves) gmsh::model::mesh::setTransfiniteCurve(c, span_intervals + 1);
  // Chordwise: counts and ratios from the root section, so that the tip section (an affine image
  // scaled by c_tip / c_root) gets the same nodes at the same relative spacing.
  for (int c : section_curves) {
    const CurveEnds ends = curve_ends(c);
    const double chord = wing_chord_m(wing, ends.start.y);
    const double ts = chord_station(wing, ends.start), te = chord_station(wing, ends.end);
    double length = 0.0;
    occ::getMass(1, c, length);
    length *= c_root / chord;
    const bool front = std::min(ts, te) < 0.01;  // leading edge to the max-thickness line
    const double fine =
        front ? spacing.leading_edge_over_c * c_root : spacing.trailing_edge_over_c * c_root;
    const Progression p = progression(length, fine, spacing.max_thickness_m);
    // p grows from the fine end; Gmsh's progression runs from the curve's start.
    const bool starts_fine = front ? ts < te : ts > te;
    gmsh::model::mesh::setTransfiniteCurve(c, p.intervals + 1, "Progression",
                                           starts_fine ? p.ratio : 1.0 / p.ratio);
  }
  for (int f : ruled) gmsh::model::mesh::setTransfiniteSurface(f, "Alternate");
}

}  // namespace mtsflow::geometry::detail
