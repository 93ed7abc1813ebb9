// The TMR NACA 0012 as a quasi-2-D C-grid of prisms (docs/grids-quasi-2d.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_generate_detail.hpp"
#include "io/gmsh/gmsh_grading.hpp"
#include "io/gmsh/gmsh_quasi_2d.hpp"

namespace mtsflow::io {
namespace {

constexpr const char* generator = "gmsh_airfoil";

// The TMR's NACA 0012 half thickness y(x) = 0.594689181 (0.298222773 sqrt(x) - 0.127125232 x
// - 0.357907906 x^2 + 0.291984971 x^3 - 0.105174606 x^4), written in u = sqrt(x): x = u^2 and
// y = p(u), a polynomial, smooth at the leading edge where y(x) is not.
constexpr double scale = 0.594689181;
constexpr std::array<double, 5> coefficient{0.298222773, -0.127125232, -0.357907906, 0.291984971,
                                            -0.105174606};  // of u, u^2, u^4, u^6, u^8

double half_thickness(double u) {
  const double x = u * u;
  return scale * u *
         (coefficient[0] +
          u * (coefficient[1] + x * (coefficient[2] + x * (coefficient[3] + x * coefficient[4]))));
}

double half_thickness_slope(double u) {  // dp/du
  const double x = u * u;
  return scale *
         (coefficient[0] + 2.0 * coefficient[1] * u +
          x * u * (4.0 * coefficient[2] + x * (6.0 * coefficient[3] + 8.0 * x * coefficient[4])));
}

// |d(x, y)/du| = sqrt((2u)^2 + p'(u)^2), positive everywhere (p'(0) = 0.177).
double speed(double u) {
  return std::hypot(2.0 * u, half_thickness_slope(u));
}

// Arc length along the upper surface from the leading edge, by 5-point Gauss-Legendre on panels
// of a fixed table; exact to rounding for this smooth integrand.
class ArcLength {
 public:
  ArcLength() {
    table_.resize(panels + 1, 0.0);
    for (int m = 0; m < panels; ++m) {
      table_[m + 1] =
          table_[m] + gauss(static_cast<double>(m) / panels, static_cast<double>(m + 1) / panels);
    }
  }
  double total() const { return table_.back(); }
  double at(double u) const {
    const int m = std::clamp(static_cast<int>(u * panels), 0, panels - 1);
    return table_[m] + gauss(static_cast<double>(m) / panels, u);
  }
  /// The u in [0, 1] at arc length s (Newton from the table's linear interpolation).
  double inverse(double s) const {
    int m = 0;
    while (m + 1 < panels && table_[m + 1] < s) ++m;
    double u = (m + (s - table_[m]) / (table_[m + 1] - table_[m])) / panels;
    for (int it = 0; it < 50; ++it) {
      const double step = (at(u) - s) / speed(u);
      u -= step;
      if (std::abs(step) < 1e-16) break;
    }
    return std::clamp(u, 0.0, 1.0);
  }

 private:
  static constexpr int panels = 256;
  static double gauss(double a, double b) {
    constexpr std::array<double, 5> node{0.0, -0.5384693101056831, 0.5384693101056831,
                                         -0.9061798459386640, 0.9061798459386640};
    constexpr std::array<double, 5> weight{0.5688888888888889, 0.4786286704993665,
                                           0.4786286704993665, 0.2369268850561891,
                                           0.2369268850561891};
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double s = 0.0;
    for (int k = 0; k < 5; ++k) s += weight[k] * speed(mid + half * node[k]);
    return half * s;
  }
  std::vector<double> table_;
};

std::string text(double value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

void validate(const GmshAirfoilSpec& s) {
  if (!(std::isfinite(s.farfield_chords) && s.farfield_chords >= 2.0)) {
    throw InputError(std::string(generator) + ": " +
                     detail::describe("farfield_chords", s.farfield_chords) +
                     " must be a finite number >= 2");
  }
  detail::require_positive(generator, "span_m", s.span_m);
  detail::require_positive(generator, "first_cell_height_m", s.first_cell_height_m);
  detail::require_positive(generator, "le_spacing_m", s.le_spacing_m);
  detail::require_positive(generator, "te_spacing_m", s.te_spacing_m);
  if (s.cells_airfoil < 8 || s.cells_airfoil % 2 != 0) {
    throw InputError(std::string(generator) + ": cells_airfoil = " +
                     std::to_string(s.cells_airfoil) + " must be an even integer >= 8");
  }
  if (s.cells_wake < 2) {
    throw InputError(std::string(generator) + ": cells_wake = " + std::to_string(s.cells_wake) +
                     " must be an integer >= 2");
  }
  if (s.cells_normal < 4) {
    throw InputError(std::string(generator) + ": cells_normal = " + std::to_string(s.cells_normal) +
                     " must be an integer >= 4");
  }
  const double prisms = 4.0 * (static_cast<double>(s.cells_wake) + 0.5 * s.cells_airfoil) *
                        static_cast<double>(s.cells_normal);
  if (prisms > gmsh_max_cells) {
    throw InputError(std::string(generator) + ": cells_airfoil, cells_wake and cells_normal give " +
                     text(prisms) + " prisms, more than the limit of " + text(gmsh_max_cells) +
                     "; decrease them");
  }
}

// Arc-length positions of the surface points from the leading edge to the trailing edge.
std::vector<double> surface_positions(const GmshAirfoilSpec& s, const ArcLength& arc) {
  const int cells = s.cells_airfoil / 2;
  const double uniform = arc.total() / cells;
  for (const auto& [key, value] :
       {std::pair{"le_spacing_m", s.le_spacing_m}, std::pair{"te_spacing_m", s.te_spacing_m}}) {
    if (value > uniform) {
      throw InputError(std::string(generator) + ": " + key + " = " + text(value) +
                       " exceeds the uniform surface spacing " + text(uniform) +
                       " of cells_airfoil / 2 = " + std::to_string(cells) +
                       " cells per surface; clustering needs at most that");
    }
  }
  std::vector<double> positions =
      clustered_positions(cells, s.le_spacing_m, s.te_spacing_m, arc.total());
  if (const double ratio = max_spacing_ratio(positions); ratio > max_growth_ratio) {
    throw InputError(
        std::string(generator) + ": cells_airfoil = " + std::to_string(s.cells_airfoil) +
        " is too few for le_spacing_m = " + text(s.le_spacing_m) + " and te_spacing_m = " +
        text(s.te_spacing_m) + ": neighbouring surface cells differ by a ratio of " + text(ratio) +
        " (limit " + text(max_growth_ratio) + "); increase cells_airfoil or the spacings");
  }
  return positions;
}

Grading grading(double first, const char* first_key, const GmshAirfoilSpec& s, int cells,
                const char* cells_key) {
  return {first,     s.growth, cells,     s.farfield_chords, generator,
          first_key, "growth", cells_key, "farfield_chords"};
}

// A grid line of the upper half: its foot on the airfoil or the wake cut, its unit direction
// there, and its end on the far field.
struct Line {
  double x, y, dx, dy;
  double far_x, far_y;
};

// The upper half's lines from the leading edge (k = 0) over the surface to the trailing edge
// (k = cells_airfoil / 2) and along the wake to the outflow. They leave the surface along the
// exact outward normal; on the wake they lean aft by an angle whose tangent falls linearly from
// the trailing-edge normal's to 0 at the outflow (so that neighbouring directions, followed
// straight, would only meet about 7 farfield_chords away). Their far-field ends are spaced evenly
// in angle over the quarter circle of radius farfield_chords about the trailing edge (surface
// lines) and evenly along the line y = farfield_chords (wake lines).
std::vector<Line> upper_lines(const GmshAirfoilSpec& s) {
  const double R = s.farfield_chords;
  const ArcLength arc;
  std::vector<Line> lines;
  const std::vector<double> surface = surface_positions(s, arc);
  const double cells = static_cast<double>(surface.size() - 1);
  for (std::size_t k = 0; k < surface.size(); ++k) {
    const double u = k + 1 == surface.size() ? 1.0 : arc.inverse(surface[k]);
    const double slope = half_thickness_slope(u), length = std::hypot(2.0 * u, slope);
    const double angle = std::numbers::pi * (1.0 - 0.5 * static_cast<double>(k) / cells);
    lines.push_back({u * u, half_thickness(u), -slope / length, 2.0 * u / length,
                     1.0 + R * std::cos(angle), R * std::sin(angle)});
  }
  lines.front() = {0.0, 0.0, -1.0, 0.0, 1.0 - R, 0.0};
  Line& te = lines.back();  // the formula closes to rounding; the trailing edge is exactly (1, 0)
  te.x = 1.0;
  te.y = 0.0;
  te.far_x = 1.0;
  te.far_y = R;
  const double tan_te = te.dx / te.dy;
  const std::vector<double> wake =
      graded_positions(grading(s.te_spacing_m, "te_spacing_m", s, s.cells_wake, "cells_wake"));
  for (std::size_t k = 1; k < wake.size(); ++k) {
    const double t = tan_te * (1.0 - wake[k] / R);
    const double length = std::hypot(t, 1.0);
    const double far = static_cast<double>(k) / static_cast<double>(s.cells_wake);
    lines.push_back({1.0 + wake[k], 0.0, t / length, 1.0 / length, 1.0 + R * far, R});
  }
  Line& outflow = lines.back();  // vertical
  outflow.dx = 0.0;
  outflow.dy = 1.0;
  outflow.far_x = 1.0 + R;
  return lines;
}

// Point at distance d (a normal position, 0 ... farfield_chords) along a line: the blend
// (1 - b) (P + d n) + b (P + (d / R) (F - P)) of the normal ray and the straight line to the
// far-field end F, with b = 3 t^2 - 2 t^3 for t = ln(1 + d / c) / ln(1 + R / c) (c = 1 m, the
// chord): the grid lines turn towards their far-field ends from about a chord away, and leave the
// wall normal to it to within 3 t^2 (1e-11 at the first point of the defaults).
std::array<double, 2> point_on(const Line& l, double d, double R) {
  const double t = std::log1p(d) / std::log1p(R), b = t * t * (3.0 - 2.0 * t);
  const double s = d / R;
  return {l.x + (1.0 - b) * d * l.dx + b * s * (l.far_x - l.x),
          l.y + (1.0 - b) * d * l.dy + b * s * (l.far_y - l.y)};
}

}  // namespace

mesh::Mesh generate_gmsh_airfoil(const GmshAirfoilSpec& spec,
                                 const std::filesystem::path& msh_out) {
  validate(spec);
  const std::vector<double> normal = graded_positions(grading(
      spec.first_cell_height_m, "first_cell_height_m", spec, spec.cells_normal, "cells_normal"));
  const std::vector<Line> lines = upper_lines(spec);
  const int half = static_cast<int>(lines.size()) - 1;  // leading edge at i = half

  detail::PlanarGrid g;
  g.ni = 2 * half + 1;
  g.nj = static_cast<int>(normal.size());
  g.x.resize(static_cast<std::size_t>(g.ni * g.nj));
  g.y.resize(g.x.size());
  for (int j = 0; j < g.nj; ++j) {
    const double d = normal[static_cast<std::size_t>(j)];
    for (int k = 0; k <= half; ++k) {
      const auto [x, y] = point_on(lines[static_cast<std::size_t>(k)], d, spec.farfield_chords);
      g.px(half + k, j) = x;  // upper half
      g.py(half + k, j) = y;
      g.px(half - k, j) = x;        // lower half: the mirror image
      g.py(half - k, j) = 0.0 - y;  // not -y: no negative zero on the wake cut
    }
  }
  g.cut_points = spec.cells_wake + 1;
  g.mirror_from_i = half;
  g.hexahedra = spec.hexahedra;
  g.markers = {"airfoil", "farfield"};
  for (int i = 0; i + 1 < g.ni; ++i) {
    const bool surface = i >= spec.cells_wake && i < g.ni - 1 - spec.cells_wake;
    g.south.push_back(surface ? 0 : -1);
  }
  g.north.assign(static_cast<std::size_t>(g.ni - 1), 1);
  g.west.assign(static_cast<std::size_t>(g.nj - 1), 1);
  g.east.assign(static_cast<std::size_t>(g.nj - 1), 1);
  return detail::extrude_planar_grid(g, spec.span_m, generator, msh_out);
}

}  // namespace mtsflow::io
