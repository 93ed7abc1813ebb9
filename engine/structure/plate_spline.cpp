#include "engine/structure/plate_spline.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/error.hpp"

namespace mtsflow::structure {
namespace {

// Radial kernel of the plate: r^2 ln r^2 (zero at r = 0, its limit).
double plate_kernel(double r2) {
  return r2 > 0.0 ? r2 * std::log(r2) : 0.0;
}

}  // namespace

PlateSpline::PlateSpline(std::span<const Vec3> nodes_m, const std::string& key) {
  const auto n = static_cast<Eigen::Index>(nodes_m.size());
  if (n < 3) {
    throw InputError(key + ": the plate spline needs at least 3 nodes, found " + std::to_string(n));
  }
  // Centre and scale the coordinates for conditioning. The interpolant does not change: a
  // translation is absorbed by a0, and a scaling s adds s^2 ln s^2 sum F_i r_i^2, a linear
  // function by the balance conditions, absorbed by a0, a1, a2.
  Vec3 lo = nodes_m[0], hi = nodes_m[0];
  for (const Vec3& p : nodes_m) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), 0.0};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), 0.0};
  }
  centre_m_ = 0.5 * (lo + hi);
  length_m_ = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(length_m_ > 0.0)) {
    throw InputError(key + ": the plate spline's nodes all coincide");
  }
  nodes_.reserve(nodes_m.size());
  for (const Vec3& p : nodes_m) {
    nodes_.push_back({(p.x - centre_m_.x) / length_m_, (p.y - centre_m_.y) / length_m_, 0.0});
  }
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 3, n + 3);
  for (Eigen::Index j = 0; j < n; ++j) {
    evaluation_row(nodes_m[j], system.row(j));
    system(n, j) = 1.0;
    system(n + 1, j) = nodes_[j].x;
    system(n + 2, j) = nodes_[j].y;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  if (lu.rank() < n + 3) {
    throw InputError(key + ": the plate spline system is singular (rank " +
                     std::to_string(lu.rank()) + " of " + std::to_string(n + 3) +
                     "): two nodes coincide or all nodes lie on one line");
  }
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 3, n);
  rhs.topRows(n).setIdentity();
  coefficient_map_ = lu.solve(rhs);
}

void PlateSpline::evaluation_row(
    const Vec3& p, Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const {
  const double x = (p.x - centre_m_.x) / length_m_;
  const double y = (p.y - centre_m_.y) / length_m_;
  const auto n = static_cast<Eigen::Index>(nodes_.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double dx = x - nodes_[i].x;
    const double dy = y - nodes_[i].y;
    row(i) = plate_kernel(dx * dx + dy * dy);
  }
  row(n) = 1.0;
  row(n + 1) = x;
  row(n + 2) = y;
}

Eigen::MatrixXd PlateSpline::interpolation_matrix(std::span<const Vec3> points_m) const {
  const auto m = static_cast<Eigen::Index>(points_m.size());
  const Eigen::Index n = node_count();
  Eigen::MatrixXd evaluation(m, n + 3);
  for (Eigen::Index k = 0; k < m; ++k) evaluation_row(points_m[k], evaluation.row(k));
  return evaluation * coefficient_map_;
}

Eigen::MatrixXd PlateSpline::interpolate(const Eigen::MatrixXd& nodal_values,
                                         std::span<const Vec3> points_m) const {
  if (nodal_values.rows() != node_count()) {
    throw RunError("PlateSpline: " + std::to_string(nodal_values.rows()) + " nodal values for " +
                   std::to_string(node_count()) + " nodes");
  }
  // Coefficients first, then one evaluation row per point: O(points x nodes x columns) work and
  // no points x nodes matrix in memory (CFD surfaces have many points).
  const Eigen::MatrixXd coefficients = coefficient_map_ * nodal_values;
  const auto m = static_cast<Eigen::Index>(points_m.size());
  Eigen::MatrixXd values(m, nodal_values.cols());
  Eigen::RowVectorXd row(node_count() + 3);
  for (Eigen::Index k = 0; k < m; ++k) {
    evaluation_row(points_m[k], row);
    values.row(k).noalias() = row * coefficients;
  }
  return values;
}

Eigen::VectorXd PlateSpline::coefficients(const Eigen::VectorXd& nodal_values) const {
  return coefficient_map_ * nodal_values;
}

}  // namespace mtsflow::structure
