#include "engine/mesh/quality.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/error.hpp"
#include "engine/mesh/cell_dual.hpp"

namespace mtsflow::mesh {
namespace {

/// Equiangle skewness of one polygonal face: max((theta_max - theta_e) / (180 - theta_e),
/// (theta_e - theta_min) / theta_e) with theta_e = 60 deg (triangle) or 90 deg (quadrilateral).
double face_skewness(std::span<const Vec3> x, const LocalFace& f) {
  const double ideal = f.size == 3 ? std::numbers::pi / 3 : std::numbers::pi / 2;
  double lo = std::numbers::pi, hi = 0.0;
  for (int k = 0; k < f.size; ++k) {
    const Vec3& p = x[f.v[k]];
    const Vec3 a = x[f.v[(k + 1) % f.size]] - p;
    const Vec3 b = x[f.v[(k + f.size - 1) % f.size]] - p;
    const double c = dot(a, b) / (norm(a) * norm(b));
    const double angle = std::acos(std::clamp(c, -1.0, 1.0));
    lo = std::min(lo, angle);
    hi = std::max(hi, angle);
  }
  return std::max((hi - ideal) / (std::numbers::pi - ideal), (ideal - lo) / ideal);
}

}  // namespace

CellQuality compute_cell_quality(const Mesh& mesh) {
  const Index n = mesh.cell_count();
  CellQuality q;
  q.volume.resize(n);
  q.skewness.resize(n);
  q.aspect_ratio.resize(n);
  std::vector<char> bad(n, 0);
  tbb::parallel_for(tbb::blocked_range<Index>(0, n, 1024), [&](const auto& r) {
    std::array<Vec3, max_cell_vertices> x;
    for (Index c = r.begin(); c != r.end(); ++c) {
      const auto nodes = mesh.cell(c);
      const CellType type = mesh.cell_type(c);
      for (std::size_t k = 0; k < nodes.size(); ++k) x[k] = mesh.point(nodes[k]);
      const std::span<const Vec3> xs(x.data(), nodes.size());
      const CellDual d = compute_cell_dual(type, xs);
      const CellTopology& topo = topology(type);
      double vol = 0.0;
      for (int k = 0; k < topo.vertex_count; ++k) vol += d.volume[k];
      q.volume[c] = vol;
      for (int k = 0; k < d.sub_tet_count; ++k)
        if (!(d.sub_tet_volume[k] > 0.0)) bad[c] = 1;
      double skew = 0.0;
      for (const LocalFace& f : topo.faces) skew = std::max(skew, face_skewness(xs, f));
      q.skewness[c] = skew;
      double lmin = INFINITY, lmax = 0.0;
      for (const LocalEdge& e : topo.edges) {
        const double l = norm(x[e.b] - x[e.a]);
        lmin = std::min(lmin, l);
        lmax = std::max(lmax, l);
      }
      q.aspect_ratio[c] = lmax / lmin;
    }
  });
  for (Index c = 0; c < n; ++c)
    if (bad[c]) q.inverted.push_back(c);
  return q;
}

QualityReport summarize_quality(const Mesh& mesh, const CellQuality& q) {
  QualityReport r;
  r.cell_counts = mesh.cell_type_counts();
  r.point_count = mesh.point_count();
  r.inverted = q.inverted;
  const auto n = q.volume.size();
  if (n == 0) return r;
  r.min_volume = INFINITY;
  r.max_volume = -INFINITY;
  double skew_sum = 0.0, aspect_sum = 0.0;
  for (std::size_t c = 0; c < n; ++c) {  // serial: the sums do not depend on the thread count
    r.total_volume += q.volume[c];
    r.min_volume = std::min(r.min_volume, q.volume[c]);
    r.max_volume = std::max(r.max_volume, q.volume[c]);
    r.max_skewness = std::max(r.max_skewness, q.skewness[c]);
    r.max_aspect_ratio = std::max(r.max_aspect_ratio, q.aspect_ratio[c]);
    skew_sum += q.skewness[c];
    aspect_sum += q.aspect_ratio[c];
  }
  r.mean_skewness = skew_sum / static_cast<double>(n);
  r.mean_aspect_ratio = aspect_sum / static_cast<double>(n);
  return r;
}

void require_no_inverted(const QualityReport& report, const std::string& source) {
  if (report.inverted.empty()) return;
  std::string ids;
  const std::size_t shown = std::min<std::size_t>(20, report.inverted.size());
  for (std::size_t k = 0; k < shown; ++k)
    ids += (k ? ", " : "") + std::to_string(report.inverted[k]);
  if (shown < report.inverted.size()) ids += ", ...";
  throw InputError(source + ": " + std::to_string(report.inverted.size()) +
                   " inverted element(s) (non-positive volume), cell ids (0-based, in the "
                   "input's cell order): " +
                   ids);
}

}  // namespace mtsflow::mesh
