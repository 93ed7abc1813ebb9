// Plate spline: exact at the nodes, exact for linear functions, smooth between nodes, linear far
// field, clear errors for degenerate node sets.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/structure/plate_spline.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::structure {
namespace {

using test::agard_model;
using test::input_error_of;

const ModalModel& reference_model() {
  static const ModalModel model = agard_model(6);
  return model;
}

// Points of the planform at chord fractions and stations in [0, 1] x [0, semi-span].
std::vector<Vec3> planform_grid(int chordwise, int spanwise) {
  std::vector<Vec3> points;
  for (int j = 0; j < spanwise; ++j) {
    const double y = agard445::planform.semi_span_m * j / (spanwise - 1.0);
    for (int i = 0; i < chordwise; ++i) {
      points.push_back(agard445::planform.point_m(y, i / (chordwise - 1.0)));
    }
  }
  return points;
}

TEST(SplineExactness, ReproducesTheNodalValues) {
  const ModeShapes& shapes = reference_model().shapes;
  const PlateSpline spline(shapes.nodes_m);
  const Eigen::MatrixXd h = spline.interpolation_matrix(shapes.nodes_m);
  EXPECT_LT((h - Eigen::MatrixXd::Identity(121, 121)).cwiseAbs().maxCoeff(), 1e-10);
  RecordProperty("identity_error",
                 test::sci((h - Eigen::MatrixXd::Identity(121, 121)).cwiseAbs().maxCoeff()));
  const Eigen::MatrixXd at_nodes = spline.interpolate(shapes.dz, shapes.nodes_m);
  for (int mode = 0; mode < 6; ++mode) {
    const double scale = shapes.dz.col(mode).cwiseAbs().maxCoeff();
    const double error = (at_nodes.col(mode) - shapes.dz.col(mode)).cwiseAbs().maxCoeff();
    EXPECT_LT(error, 1e-10 * scale) << "mode " << mode + 1;
  }
}

TEST(SplineExactness, ReproducesLinearFunctionsEverywhere) {
  const ModeShapes& shapes = reference_model().shapes;
  const auto linear = [](const Vec3& p) { return 0.3 - 1.2 * p.x + 2.5 * p.y; };
  Eigen::VectorXd nodal(shapes.node_count());
  for (int k = 0; k < shapes.node_count(); ++k) nodal(k) = linear(shapes.nodes_m[k]);
  std::vector<Vec3> points = planform_grid(17, 23);
  for (const Vec3 far :
       {Vec3{-3.0, 0.2, 0.0}, Vec3{4.0, 5.0, 0.0}, Vec3{0.7, -2.0, 0.0}, Vec3{1.5, 1.0, 0.3}}) {
    points.push_back(far);
  }
  const Eigen::VectorXd values = PlateSpline(shapes.nodes_m).interpolate(nodal, points);
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR(values(static_cast<Eigen::Index>(k)), linear(points[k]), 1e-10)
        << "point " << points[k].x << ", " << points[k].y;
  }
}

TEST(SplineSmoothness, FineGridErrorOfASmoothFunctionIsSmall) {
  const ModeShapes& shapes = reference_model().shapes;
  const auto smooth = [](const Vec3& p) { return std::sin(2.0 * p.x) * std::cos(1.5 * p.y); };
  Eigen::VectorXd nodal(shapes.node_count());
  for (int k = 0; k < shapes.node_count(); ++k) nodal(k) = smooth(shapes.nodes_m[k]);
  const std::vector<Vec3> points = planform_grid(41, 61);
  const Eigen::VectorXd values = PlateSpline(shapes.nodes_m).interpolate(nodal, points);
  double worst = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    worst = std::max(worst, std::abs(values(static_cast<Eigen::Index>(k)) - smooth(points[k])));
  }
  RecordProperty("fine_grid_max_error", test::sci(worst));
  EXPECT_LT(worst, 3e-3);  // the function ranges over [-1, 1]; node spacing ~0.04-0.07 m
}

// Along a spanwise line through nodes, the slope (first difference) is continuous: its largest
// jump between neighbouring intervals shrinks with the spacing (a C0-only kink would not).
TEST(SplineSmoothness, SlopeIsContinuousAcrossNodes) {
  const ModeShapes& shapes = reference_model().shapes;
  const PlateSpline spline(shapes.nodes_m);
  const auto largest_slope_jump = [&](double h) {
    std::vector<Vec3> line;
    for (double y = 0.05; y <= 0.70; y += h) line.push_back(agard445::planform.point_m(y, 0.5));
    const Eigen::MatrixXd w = spline.interpolate(shapes.dz.leftCols(4), line);
    double jump = 0.0;
    for (Eigen::Index k = 1; k + 1 < w.rows(); ++k) {
      const Eigen::RowVectorXd d2 = (w.row(k + 1) - 2.0 * w.row(k) + w.row(k - 1)) / h;
      jump = std::max(jump, d2.cwiseAbs().maxCoeff());
    }
    return jump;
  };
  const double coarse = largest_slope_jump(2e-3);
  const double fine = largest_slope_jump(1e-3);
  const double finer = largest_slope_jump(5e-4);
  RecordProperty("slope_jumps", test::sci(coarse) + " " + test::sci(fine) + " " + test::sci(finer));
  EXPECT_LT(fine, 0.75 * coarse);
  EXPECT_LT(finer, 0.75 * fine);
}

// Outside the nodes the r^2 ln r^2 terms cancel to leading order (balance conditions): the
// spline tends to a linear function plus C ln r, so it grows linearly, not like r^2 ln r.
TEST(SplineExtrapolation, FarFieldGrowsLinearly) {
  const ModeShapes& shapes = reference_model().shapes;
  const PlateSpline spline(shapes.nodes_m);
  const Vec3 centre{0.6, 0.38, 0.0};
  for (const Vec3 direction : {Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{-0.6, 0.8, 0.0}}) {
    std::vector<Vec3> ray{centre};
    for (const double r : {1e3, 2e3, 1e4, 2e4, 1e5, 2e5}) ray.push_back(centre + r * direction);
    const Eigen::MatrixXd w = spline.interpolate(shapes.dz.leftCols(4), ray);
    for (int mode = 0; mode < 4; ++mode) {
      // Slope estimates over [R, 2R] for R = 1e3, 1e4, 1e5 converge (like ln R / R).
      const double s3 = (w(2, mode) - w(1, mode)) / 1e3;
      const double s4 = (w(4, mode) - w(3, mode)) / 1e4;
      const double s5 = (w(6, mode) - w(5, mode)) / 1e5;
      EXPECT_LT(std::abs(s4 - s5), 1e-3 * std::abs(s5)) << "mode " << mode + 1;
      EXPECT_LT(std::abs(s4 - s5), std::abs(s3 - s5)) << "mode " << mode + 1;
      // Doubling the distance doubles the deflection (r^2 ln r growth would give about 4.3).
      const double ratio = (w(4, mode) - w(0, mode)) / (w(3, mode) - w(0, mode));
      EXPECT_NEAR(ratio, 2.0, 0.01) << "mode " << mode + 1;
    }
  }
}

// Just beyond the tip (5 cm, 6.6 % of the span) the spline continues the last spanwise trend:
// it stays within 10 % of the mode's peak deflection of a linear extrapolation.
TEST(SplineExtrapolation, BeyondTheTipContinuesTheSpanwiseTrend) {
  const ModeShapes& shapes = reference_model().shapes;
  const PlateSpline spline(shapes.nodes_m);
  const double tip = agard445::planform.semi_span_m, inboard = 0.9 * tip, beyond = tip + 0.05;
  for (const double chord_fraction : {0.0, 0.5, 1.0}) {
    const std::vector<Vec3> points{agard445::planform.point_m(inboard, chord_fraction),
                                   agard445::planform.point_m(tip, chord_fraction),
                                   agard445::planform.point_m(beyond, chord_fraction)};
    const Eigen::MatrixXd w = spline.interpolate(shapes.dz.leftCols(4), points);
    for (int mode = 0; mode < 4; ++mode) {
      const double linear =
          w(1, mode) + (w(1, mode) - w(0, mode)) * (beyond - tip) / (tip - inboard);
      const double peak = shapes.dz.col(mode).cwiseAbs().maxCoeff();
      EXPECT_LT(std::abs(w(2, mode) - linear), 0.1 * peak)
          << "mode " << mode + 1 << " chord fraction " << chord_fraction;
    }
  }
}

TEST(SplineErrors, DegenerateNodeSetsNameKey) {
  const std::vector<Vec3> two{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  EXPECT_HAS_SUBSTR(input_error_of([&] { PlateSpline s(two, "wing.modes"); }),
                    "wing.modes: the plate spline needs at least 3 nodes, found 2");
  const std::vector<Vec3> collinear{{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {2.0, 2.0, 0.0}};
  EXPECT_HAS_SUBSTR(input_error_of([&] { PlateSpline s(collinear); }),
                    "structure.modes: the plate spline system is singular");
  const std::vector<Vec3> coincident{
      {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {1.0, 0.0, 0.0}};
  EXPECT_HAS_SUBSTR(input_error_of([&] { PlateSpline s(coincident); }), "two nodes coincide");
}

}  // namespace
}  // namespace mtsflow::structure
