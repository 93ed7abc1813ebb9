#include "engine/flow/limiter_field.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "engine/core/error.hpp"
#include "engine/core/named_enum.hpp"
#include "engine/flow/limiter.hpp"

namespace mtsflow::flow {

std::string_view limiter_kind_name(LimiterKind kind) {
  switch (kind) {
    case LimiterKind::none:
      return "none";
    case LimiterKind::barth_jespersen:
      return "barth_jespersen";
    case LimiterKind::venkatakrishnan:
      return "venkatakrishnan";
  }
  return "unknown";
}

LimiterKind parse_limiter_kind(std::string_view name, std::string_view key) {
  return parse_named(name, all_limiter_kinds, limiter_kind_name, key, "limiter");
}

namespace {

using mesh::Index;

constexpr Index vertex_grain = 1024;

std::size_t at(std::int64_t k) {
  return static_cast<std::size_t>(k);
}
struct Range5 {
  State5 lo, hi;
};

/// Per-variable min and max over all vertices; a fixed partition, so the same on any threads.
Range5 global_range(std::span<const State5> w) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Range5 empty;
  empty.lo.fill(inf);
  empty.hi.fill(-inf);
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, w.size(), 4096), empty,
      [&](const auto& r, Range5 acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i)
          for (std::size_t v = 0; v < 5; ++v) {
            acc.lo[v] = std::min(acc.lo[v], w[i][v]);
            acc.hi[v] = std::max(acc.hi[v], w[i][v]);
          }
        return acc;
      },
      [](Range5 a, const Range5& b) {
        for (std::size_t v = 0; v < 5; ++v) {
          a.lo[v] = std::min(a.lo[v], b.lo[v]);
          a.hi[v] = std::max(a.hi[v], b.hi[v]);
        }
        return a;
      });
}

}  // namespace

LimiterField::LimiterField(const mesh::VertexGraph& graph, const mesh::MedianDual& dual,
                           std::span<const Vec3> points, const LimiterParameters& parameters)
    : graph_(&graph), dual_(&dual), points_(points), parameters_(parameters) {
  if (!(parameters_.venkat_k >= 0.0) || !std::isfinite(parameters_.venkat_k) ||
      !(parameters_.venkat_range_fraction >= 0.0) ||
      !std::isfinite(parameters_.venkat_range_fraction))
    throw InputError("limiter field: expected finite K >= 0 and range fraction f >= 0, got K = " +
                     std::to_string(parameters_.venkat_k) +
                     ", f = " + std::to_string(parameters_.venkat_range_fraction));
  update_geometry();
}

void LimiterField::update_geometry() {
  const mesh::MedianDual& dual = *dual_;
  const Index n = graph_->vertex_count();
  if (at(n) != points_.size() || dual.volume.size() != points_.size())
    throw InputError("limiter field: inconsistent sizes: " + std::to_string(points_.size()) +
                     " points, " + std::to_string(dual.volume.size()) + " dual volumes, " +
                     std::to_string(n) + " vertex-graph rows");
  eps2_mesh_.clear();
  if (parameters_.kind != LimiterKind::venkatakrishnan) return;
  eps2_mesh_.resize(at(n));
  for (Index i = 0; i < n; ++i)
    eps2_mesh_[at(i)] = venkat_epsilon2(parameters_.venkat_k, std::cbrt(dual.volume[at(i)]));
}

void LimiterField::compute(std::span<const State5> w, std::span<const Gradient5> grad,
                           std::span<State5> phi) const {
  const mesh::VertexGraph& a = *graph_;
  const Index n = a.vertex_count();
  if (w.size() != at(n) || grad.size() != at(n) || phi.size() != at(n))
    throw InputError("limiter field: expected " + std::to_string(n) + " vertex values, got " +
                     std::to_string(w.size()) + ", " + std::to_string(grad.size()) + " and " +
                     std::to_string(phi.size()));
  if (parameters_.kind == LimiterKind::none) {
    std::fill(phi.begin(), phi.end(), State5{1.0, 1.0, 1.0, 1.0, 1.0});
    return;
  }

  // One body per limiter, chosen here once: limit(i, v, dmax, dmin, dface) -> phi.
  const auto gather = [&](auto limit) {
    tbb::parallel_for(tbb::blocked_range<Index>(0, n, vertex_grain), [&](const auto& r) {
      for (Index i = r.begin(); i != r.end(); ++i) {
        const State5& wi = w[at(i)];
        const auto row_begin = a.begin(i), row_end = a.end(i);
        State5 hi = wi, lo = wi;
        for (auto k = row_begin; k < row_end; ++k) {
          const State5& wk = w[at(a.neighbour[at(k)])];
          for (std::size_t v = 0; v < 5; ++v) {
            hi[v] = std::max(hi[v], wk[v]);
            lo[v] = std::min(lo[v], wk[v]);
          }
        }
        State5 f{1.0, 1.0, 1.0, 1.0, 1.0};
        for (auto k = row_begin; k < row_end; ++k) {
          const Vec3 dx = 0.5 * (points_[at(a.neighbour[at(k)])] - points_[at(i)]);
          for (std::size_t v = 0; v < 5; ++v)
            f[v] =
                std::min(f[v], limit(i, v, hi[v] - wi[v], lo[v] - wi[v], dot(grad[at(i)][v], dx)));
        }
        phi[at(i)] = f;
      }
    });
  };

  if (parameters_.kind == LimiterKind::barth_jespersen) {
    gather([](Index, std::size_t, double dmax, double dmin, double dface) {
      return limiter_barth_jespersen(dmax, dmin, dface);
    });
    return;
  }
  State5 guard{};
  const Range5 range = global_range(w);
  for (std::size_t v = 0; v < 5; ++v) {
    const double fr = parameters_.venkat_range_fraction * (range.hi[v] - range.lo[v]);
    guard[v] = std::max(fr * fr, std::numeric_limits<double>::min());
  }
  gather([&](Index i, std::size_t v, double dmax, double dmin, double dface) {
    return limiter_venkatakrishnan(dmax, dmin, dface, std::max(eps2_mesh_[at(i)], guard[v]));
  });
}

}  // namespace mtsflow::flow
