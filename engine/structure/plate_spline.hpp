#pragma once
// Infinite-plate / thin-plate spline (Harder & Desmarais 1972) through values at scattered nodes
// of a plane, used to carry the tabulated mode shapes to arbitrary points (x, y):
//   w(x, y) = a0 + a1 x + a2 y + sum_i F_i r_i^2 ln r_i^2,   r_i^2 = (x - x_i)^2 + (y - y_i)^2,
// with w(x_j, y_j) = w_j and sum F_i = sum F_i x_i = sum F_i y_i = 0 (force and moment balance
// of the plate). The (n + 3) system is factorised once (LU with full pivoting); the coefficients
// depend linearly on the nodal values, so a point set gets an interpolation matrix H with
// w(points) = H w(nodes). Only x and y are used: z of nodes and points is ignored.
// See docs/theory/structure.md.
#include <Eigen/Dense>
#include <span>
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"

namespace mtsflow::structure {

class PlateSpline {
 public:
  /// Fits the spline to the nodes. Throws InputError(key) for fewer than 3 nodes, coincident
  /// nodes or nodes all on one line (the system is then singular).
  explicit PlateSpline(std::span<const Vec3> nodes_m, const std::string& key = "structure.modes");

  int node_count() const { return static_cast<int>(nodes_.size()); }

  /// H (points x nodes): values at the points = H * nodal values.
  Eigen::MatrixXd interpolation_matrix(std::span<const Vec3> points_m) const;

  /// Values at the points of the splines through each column of nodal_values (nodes x k).
  Eigen::MatrixXd interpolate(const Eigen::MatrixXd& nodal_values,
                              std::span<const Vec3> points_m) const;

  /// Spline coefficients [F_1..F_n, a0, a1, a2] (in the scaled coordinates of the fit) for the
  /// nodal values; for inspection and tests.
  Eigen::VectorXd coefficients(const Eigen::VectorXd& nodal_values) const;

 private:
  // Row of the evaluation operator at one point: [phi(r_1^2) .. phi(r_n^2), 1, x, y], scaled.
  void evaluation_row(const Vec3& p,
                      Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const;

  std::vector<Vec3> nodes_;  // scaled: (p - centre) / length
  Vec3 centre_m_;
  double length_m_ = 1.0;
  Eigen::MatrixXd coefficient_map_;  // (n + 3) x n: coefficients = map * nodal values
};

}  // namespace mtsflow::structure
