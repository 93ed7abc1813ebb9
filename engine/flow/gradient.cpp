#include "engine/flow/gradient.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <sstream>
#include <string>

#include "engine/core/error.hpp"
#include "engine/core/named_enum.hpp"

namespace mtsflow::flow {

std::string_view gradient_method_name(GradientMethod method) {
  if (method.kind == GradientKind::green_gauss) return "green_gauss";
  return method.weighting == LsqWeighting::unweighted ? "unweighted_least_squares"
                                                      : "least_squares";
}

GradientMethod parse_gradient_method(std::string_view name, std::string_view key) {
  return parse_named(name, all_gradient_methods, gradient_method_name, key, "gradient method");
}

namespace {

using mesh::Index;

constexpr Index vertex_grain = 1024;
/// Largest accepted |closure residual| / sum |S| at a vertex (the median dual gives ~1e-15).
constexpr double closure_tolerance = 1e-10;
/// Smallest accepted det(R) / trace(R)^3 of the least-squares matrix (a cube stencil: 1/27).
constexpr double degenerate_stencil = 1e-14;

std::size_t at(std::int64_t k) {
  return static_cast<std::size_t>(k);
}

/// Green-Gauss needs a closed dual: sum_k S_ik + sum_b S_b,i = 0 at every vertex.
void check_closure(const mesh::VertexGraph& g, const mesh::MedianDual& dual) {
  const auto n = at(g.vertex_count());
  std::vector<Vec3> residual(n);
  std::vector<double> scale(n, 0.0);
  for (const mesh::BoundaryMetrics& b : dual.boundary)
    for (std::size_t k = 0; k < b.vertices.size(); ++k) {
      residual[at(b.vertices[k])] += b.area[k];
      scale[at(b.vertices[k])] += norm(b.area[k]);
    }
  for (Index i = 0; i < g.vertex_count(); ++i) {
    for (auto k = g.begin(i); k < g.end(i); ++k) {
      const Vec3& s = dual.edge_area[at(g.edge[at(k)])];
      residual[at(i)] += g.sign[at(k)] > 0 ? s : -s;
      scale[at(i)] += norm(s);
    }
    if (!(norm(residual[at(i)]) <= closure_tolerance * scale[at(i)]) || !(dual.volume[at(i)] > 0))
      throw InputError("gradient operator (Green-Gauss): the dual cell of vertex " +
                       std::to_string(i) +
                       " is not closed or has no volume; build the median dual after "
                       "prepare_boundary");
  }
}

/// R^-1 of R = sum_k a_k d_k d_k^T by the adjugate, as (xx, xy, xz, yy, yz, zz).
std::array<double, 6> inverse_normal_matrix(const mesh::VertexGraph& g, std::span<const Vec3> x,
                                            Index i, bool weighted) {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (auto k = g.begin(i); k < g.end(i); ++k) {
    const Vec3 d = x[at(g.neighbour[at(k)])] - x[at(i)];
    const double a = weighted ? 1.0 / dot(d, d) : 1.0;
    xx += a * d.x * d.x;
    xy += a * d.x * d.y;
    xz += a * d.x * d.z;
    yy += a * d.y * d.y;
    yz += a * d.y * d.z;
    zz += a * d.z * d.z;
  }
  const double c_xx = yy * zz - yz * yz, c_xy = xz * yz - xy * zz, c_xz = xy * yz - xz * yy;
  const double det = xx * c_xx + xy * c_xy + xz * c_xz;
  const double trace3 = (xx + yy + zz) * (xx + yy + zz) * (xx + yy + zz);
  if (!(det > degenerate_stencil * trace3) || !std::isfinite(det)) {
    std::ostringstream s;
    s << "gradient operator (least squares): the neighbours of vertex " << i
      << " do not span 3D (det R / trace(R)^3 = " << det / trace3 << ")";
    throw InputError(s.str());
  }
  const double r = 1.0 / det;
  return {r * c_xx,
          r * c_xy,
          r * c_xz,
          r * (xx * zz - xz * xz),
          r * (xy * xz - xx * yz),
          r * (xx * yy - xy * xy)};
}

Vec3 symmetric_times(const std::array<double, 6>& m, const Vec3& b) {
  return {m[0] * b.x + m[1] * b.y + m[2] * b.z, m[1] * b.x + m[3] * b.y + m[4] * b.z,
          m[2] * b.x + m[4] * b.y + m[5] * b.z};
}

/// sum += (w_k - w_i) c per variable: five of a State5, or one scalar.
inline void accumulate(Gradient5& sum, const State5& wk, const State5& wi, const Vec3& c) {
  for (std::size_t v = 0; v < 5; ++v) sum[v] += (wk[v] - wi[v]) * c;
}
inline void accumulate(Vec3& sum, double wk, double wi, const Vec3& c) {
  sum += (wk - wi) * c;
}
template <class Finish>
void finish_into(Gradient5& out, const Gradient5& sum, Index i, const Finish& finish) {
  for (std::size_t v = 0; v < 5; ++v) out[v] = finish(i, sum[v]);
}
template <class Finish>
void finish_into(Vec3& out, const Vec3& sum, Index i, const Finish& finish) {
  out = finish(i, sum);
}

/// grad_i = finish(i, sum_k (w_k - w_i) coefficient(i, k)) per variable, one task per block of
/// vertices, each row summed in its fixed order.
template <class Value, class Grad, class Coefficient, class Finish>
void gather(const mesh::VertexGraph& g, std::span<const Value> w, std::span<Grad> grad,
            const Coefficient& coefficient, const Finish& finish) {
  tbb::parallel_for(tbb::blocked_range<Index>(0, g.vertex_count(), vertex_grain),
                    [&](const auto& r) {
                      for (Index i = r.begin(); i != r.end(); ++i) {
                        const Value& wi = w[at(i)];
                        Grad sum{};
                        for (auto k = g.begin(i); k < g.end(i); ++k)
                          accumulate(sum, w[at(g.neighbour[at(k)])], wi, coefficient(i, k));
                        finish_into(grad[at(i)], sum, i, finish);
                      }
                    });
}

}  // namespace

GradientOperator::GradientOperator(const mesh::VertexGraph& graph, const mesh::MedianDual& dual,
                                   std::span<const Vec3> points, GradientKind kind,
                                   LsqWeighting weighting)
    : graph_(&graph), dual_(&dual), points_(points), kind_(kind), weighting_(weighting) {
  update_geometry();
}

void GradientOperator::update_geometry() {
  const mesh::VertexGraph& g = *graph_;
  const Index n = g.vertex_count();
  if (at(n) != points_.size() || dual_->volume.size() != points_.size() ||
      dual_->edge_area.size() != dual_->edges.i.size())
    throw InputError("gradient operator: inconsistent sizes: " + std::to_string(points_.size()) +
                     " points, " + std::to_string(dual_->volume.size()) + " dual volumes, " +
                     std::to_string(n) + " vertex-graph rows");
  half_inverse_volume_.clear();
  inverse_normal_matrix_.clear();
  if (kind_ == GradientKind::green_gauss) {
    check_closure(g, *dual_);
    half_inverse_volume_.resize(at(n));
    for (Index i = 0; i < n; ++i) half_inverse_volume_[at(i)] = 0.5 / dual_->volume[at(i)];
  } else {
    inverse_normal_matrix_.resize(at(n));
    const bool weighted = weighting_ == LsqWeighting::inverse_distance_squared;
    for (Index i = 0; i < n; ++i)
      inverse_normal_matrix_[at(i)] = inverse_normal_matrix(g, points_, i, weighted);
  }
}

template <class Value, class Grad>
void GradientOperator::compute_any(std::span<const Value> w, std::span<Grad> grad) const {
  const mesh::VertexGraph& g = *graph_;
  const auto n = at(g.vertex_count());
  if (w.size() != n || grad.size() != n)
    throw InputError("gradient operator: expected " + std::to_string(n) + " vertex values, got " +
                     std::to_string(w.size()) + " and " + std::to_string(grad.size()));
  // The method was chosen at set-up; each branch instantiates its own loop body.
  if (kind_ == GradientKind::green_gauss) {
    const std::vector<Vec3>& area = dual_->edge_area;
    gather(
        g, w, grad,
        [&](Index, std::int64_t k) {
          const Vec3& s = area[at(g.edge[at(k)])];
          return g.sign[at(k)] > 0 ? s : -s;
        },
        [&](Index i, const Vec3& s) { return half_inverse_volume_[at(i)] * s; });
    return;
  }
  const auto apply_inverse = [&](Index i, const Vec3& b) {
    return symmetric_times(inverse_normal_matrix_[at(i)], b);
  };
  const auto offset = [&](Index i, std::int64_t k) {
    return points_[at(g.neighbour[at(k)])] - points_[at(i)];
  };
  if (weighting_ == LsqWeighting::inverse_distance_squared)
    gather(
        g, w, grad,
        [&](Index i, std::int64_t k) {
          const Vec3 d = offset(i, k);
          return (1.0 / dot(d, d)) * d;
        },
        apply_inverse);
  else
    gather(g, w, grad, offset, apply_inverse);
}

void GradientOperator::compute(std::span<const State5> w, std::span<Gradient5> grad) const {
  compute_any(w, grad);
}

void GradientOperator::compute(std::span<const double> phi, std::span<Vec3> grad) const {
  compute_any(phi, grad);
}

}  // namespace mtsflow::flow
