#pragma once
// Per-vertex gradients on the median dual of the five primitive variables (rho, u, v, w, p)
// (docs/theory/flow-numerics.md, "Gradients and limiter fields"). Over the row of vertex i in the
// vertex graph (neighbours k, dual-face area S_ik oriented out of i's dual cell, points x, dual
// volume V_i):
//
// Green-Gauss, with the first-order boundary closure w_b = w_i on i's boundary dual faces S_b,i:
//   grad_i = (1/V_i) [ sum_k (w_i + w_k)/2 S_ik + sum_b w_i S_b,i ]
//          = (1/V_i)   sum_k (w_k - w_i)/2 S_ik,
// equal because the dual cell is closed, sum_k S_ik + sum_b S_b,i = 0. The difference form is the
// one evaluated: it does not cancel large offsets (p in Pa) and gives exactly 0 for a uniform
// field. Exact for linear fields at interior vertices whose cells are all tetrahedra. Not in
// general at boundary vertices: the closure w_b = w_i is inconsistent there (at edges and corners
// of the boundary the error is O(1) and does not shrink with h), nor on the other element types
// (measured in the theory document). Second order in the interior of structured tetrahedral
// meshes, first order on irregular ones.
//
// Least squares: minimise sum_k a_ik (w_i + g . d_ik - w_k)^2, d_ik = x_k - x_i, with weights
// a_ik = 1 / |d_ik|^2 (weighted) or 1 (unweighted):
//   R_i g = b_i,   R_i = sum_k a_ik d_ik d_ik^T,   b_i = sum_k a_ik (w_k - w_i) d_ik.
// R_i^-1 (symmetric: 6 numbers) is formed once at set-up; an evaluation gathers b_i and applies
// it. Exact for linear fields at every vertex of any mesh.
//
// compute() is a parallel loop over vertices, each gathering over its own row in the row's fixed
// order: race-free and bitwise independent of the number of threads.
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/flow/gas.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/vertex_graph.hpp"

namespace mtsflow::flow {

/// Gradients of the five variables of a State5 at one vertex.
using Gradient5 = std::array<Vec3, 5>;

enum class GradientKind { green_gauss, least_squares };
enum class LsqWeighting { inverse_distance_squared, unweighted };

/// A gradient method of the case file: its kind and, for least squares, its weighting (Green-Gauss
/// keeps the default weighting, which it does not use).
struct GradientMethod {
  GradientKind kind = GradientKind::least_squares;
  LsqWeighting weighting = LsqWeighting::inverse_distance_squared;
  friend constexpr bool operator==(const GradientMethod&, const GradientMethod&) = default;
};

inline constexpr std::array<GradientMethod, 3> all_gradient_methods = {{
    {GradientKind::least_squares, LsqWeighting::inverse_distance_squared},
    {GradientKind::least_squares, LsqWeighting::unweighted},
    {GradientKind::green_gauss, LsqWeighting::inverse_distance_squared},
}};

/// The case-file name: "least_squares", "unweighted_least_squares", "green_gauss".
std::string_view gradient_method_name(GradientMethod method);
/// The method of a case-file name; InputError naming `key`, the value and the accepted names.
GradientMethod parse_gradient_method(std::string_view name, std::string_view key = "flow.gradient");

/// A gradient operator on one grid, its method chosen once. It keeps views of the vertex graph,
/// the dual and the points, which must outlive it, and caches 1/(2 V_i) (Green-Gauss) or R_i^-1
/// (least squares): call update_geometry() after the points or the dual change (moving mesh).
class GradientOperator {
 public:
  /// Sizes must agree (graph rows = dual volumes = points). Throws InputError when the dual is
  /// not closed (Green-Gauss: build it after prepare_boundary) or when the neighbours of a vertex
  /// do not span 3D (least squares).
  GradientOperator(const mesh::VertexGraph& graph, const mesh::MedianDual& dual,
                   std::span<const Vec3> points, GradientKind kind,
                   LsqWeighting weighting = LsqWeighting::inverse_distance_squared);

  /// Recomputes the cached geometry from the views (O(edges), serial).
  void update_geometry();

  /// grad[i] for every vertex from the vertex values w (both sized vertex_count()).
  void compute(std::span<const State5> w, std::span<Gradient5> grad) const;
  /// The same operator on one scalar per vertex (the turbulence variables): grad[i] from phi,
  /// the same operations per variable as the State5 overload.
  void compute(std::span<const double> phi, std::span<Vec3> grad) const;

  GradientKind kind() const { return kind_; }
  LsqWeighting weighting() const { return weighting_; }
  mesh::Index vertex_count() const { return graph_->vertex_count(); }

 private:
  template <class Value, class Grad>
  void compute_any(std::span<const Value> w, std::span<Grad> grad) const;

  const mesh::VertexGraph* graph_;
  const mesh::MedianDual* dual_;
  std::span<const Vec3> points_;
  GradientKind kind_;
  LsqWeighting weighting_;
  std::vector<double> half_inverse_volume_;                   ///< Green-Gauss: 1 / (2 V_i)
  std::vector<std::array<double, 6>> inverse_normal_matrix_;  ///< R_i^-1: xx xy xz yy yz zz
};

}  // namespace mtsflow::flow
