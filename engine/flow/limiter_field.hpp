#pragma once
// Per-vertex limiter factors of the MUSCL reconstruction on the median dual, and the limited
// reconstruction itself (docs/theory/flow-numerics.md, "Gradients and limiter fields"). For vertex
// i, variable q, its gradient g_i and its vertex-graph row (neighbours k):
//   delta_max = max(q_i, max_k q_k) - q_i,   delta_min = min(q_i, min_k q_k) - q_i,
//   delta_face,k = g_i . (x_mid,ik - x_i),   x_mid,ik = (x_i + x_k) / 2  (the edge midpoint),
//   phi_i = min_k limiter(delta_max, delta_min, delta_face,k, eps2_i)   in [0, 1]
// with the limiter functions of limiter.hpp. Venkatakrishnan's smoothing is
//   eps2_i = max((K h_i)^3, (f R)^2, DBL_MIN),   h_i = V_i^(1/3),   R = max_j q_j - min_j q_j,
// R the range of q over the whole grid. The guard (f R)^2 (f small, default 1e-3) leaves
// variations far below the global range unlimited where (K h)^3 is negligible (fine cells,
// dimensional variables); DBL_MIN keeps the denominator positive when delta_face^2 underflows.
// A uniform field has zero gradient, hence delta_face = 0 and phi = 1 for every limiter.
// The limited reconstruction at x_i + dx is  w = w_i + phi_i (g_i . dx)  per variable.
//
// compute() is a parallel loop over vertices, each gathering over its own row in a fixed order:
// bitwise independent of the number of threads.
#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "engine/flow/gas.hpp"
#include "engine/flow/gradient.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/vertex_graph.hpp"

namespace mtsflow::flow {

enum class LimiterKind { none, barth_jespersen, venkatakrishnan };

inline constexpr std::array<LimiterKind, 3> all_limiter_kinds = {
    LimiterKind::venkatakrishnan, LimiterKind::barth_jespersen, LimiterKind::none};

/// The case-file name: "venkatakrishnan", "barth_jespersen", "none".
std::string_view limiter_kind_name(LimiterKind kind);
/// The limiter of a case-file name; InputError naming `key`, the value and the accepted names.
LimiterKind parse_limiter_kind(std::string_view name, std::string_view key = "flow.limiter");

struct LimiterParameters {
  LimiterKind kind = LimiterKind::venkatakrishnan;
  double venkat_k = 5.0;                ///< K of eps^2 = (K h)^3
  double venkat_range_fraction = 1e-3;  ///< f of the guard (f R)^2
};

/// The limited reconstruction w_i + phi_i * (grad_i . dx), per variable.
constexpr State5 reconstruct(const State5& w, const Gradient5& grad, const State5& phi,
                             const Vec3& dx) {
  State5 r{};
  for (std::size_t v = 0; v < 5; ++v) r[v] = w[v] + phi[v] * dot(grad[v], dx);
  return r;
}

/// The limited kappa-blended reconstruction (Burg's U-MUSCL) from vertex i towards the edge
/// midpoint, half = (x_j - x_i) / 2:
///   w_i + phi_i * ((1 - kappa) grad_i . half + kappa (w_j - w_i) / 2),
/// which is reconstruct() at kappa = 0 and exact for linear fields at any kappa.
constexpr State5 reconstruct_kappa(const State5& w, const Gradient5& grad, const State5& phi,
                                   const Vec3& half, const State5& w_other, double kappa) {
  State5 r{};
  for (std::size_t v = 0; v < 5; ++v)
    r[v] = w[v] + phi[v] * ((1.0 - kappa) * dot(grad[v], half) + 0.5 * kappa * (w_other[v] - w[v]));
  return r;
}

/// Limiter factors on one grid, the limiter chosen once. It keeps views of the vertex graph, the
/// dual and the points, which must outlive it, and caches (K h_i)^3: call update_geometry() after
/// the points or the dual change (moving mesh).
class LimiterField {
 public:
  /// Throws InputError on inconsistent sizes or a negative or non-finite K or f.
  LimiterField(const mesh::VertexGraph& graph, const mesh::MedianDual& dual,
               std::span<const Vec3> points, const LimiterParameters& parameters);

  /// Recomputes the cached (K h_i)^3 from the dual's volumes.
  void update_geometry();

  /// phi[i] in [0, 1] per variable from the vertex values w and their gradients grad.
  void compute(std::span<const State5> w, std::span<const Gradient5> grad,
               std::span<State5> phi) const;

  const LimiterParameters& parameters() const { return parameters_; }
  mesh::Index vertex_count() const { return graph_->vertex_count(); }

 private:
  const mesh::VertexGraph* graph_;
  const mesh::MedianDual* dual_;
  std::span<const Vec3> points_;
  LimiterParameters parameters_;
  std::vector<double> eps2_mesh_;  ///< (K h_i)^3, Venkatakrishnan only
};

}  // namespace mtsflow::flow
