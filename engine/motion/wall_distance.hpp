#pragma once
// Exact distance from points to the nearest of a set of wall triangles (the wall surfaces of
// every component grid together), for the turbulence models. Embree 3 holds a bounding-volume
// hierarchy over the triangles (single precision, every box rounded outward from the
// double-precision triangle); rtcPointQuery walks it for each point with a callback that
// computes the exact double-precision closest point of each candidate triangle
// (closest_point.hpp) and shrinks the query sphere as nearer triangles are found. The answer for
// a point is the minimum over all triangles of the squared distance, ties going to the lowest
// triangle index: the same bits as a brute-force loop with closest_point_on_triangle, on any
// number of threads and whatever the hierarchy looks like. docs/theory/wall-distance.md.
//
// compute() may run on several threads at once (one query set each); update() must not overlap
// with anything else on the same object.
//
// Errors: InputError for bad input (no triangles, an index out of range, a point that is not
// finite or beyond single-precision range, mismatched sizes), RunError for an Embree failure.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::motion {

/// Vertex indices of one wall triangle into the wall's points.
using WallTriangle = std::array<mesh::Index, 3>;

/// Wall triangles with their own points.
struct WallSurface {
  std::vector<Vec3> points_m;
  std::vector<WallTriangle> triangles;
};

/// Appends the boundary faces of `marker` to `wall` (quads split along their 0-2 diagonal, the
/// mesh points they use appended once each, in order of first use). Returns the mesh vertex of
/// each appended point, so that a moving grid's wall points can be gathered again for
/// WallDistance::update(). InputError if the mesh has no such marker.
std::vector<mesh::Index> append_wall(const mesh::Mesh& mesh, std::string_view marker,
                                     WallSurface& wall);

/// How the hierarchy follows moving wall points.
enum class BvhUpdate {
  refit,   ///< keep the tree, recompute its boxes (fast; the tree degrades under large motion)
  rebuild  ///< build a new tree (SAH) from the moved triangles
};

struct WallDistanceOptions {
  BvhUpdate update = BvhUpdate::refit;
  /// Embree device configuration string (e.g. "verbose=1"); empty for the defaults.
  std::string embree_config;
};

/// Counters of one compute() call. Each task starts a point with the previous point's nearest
/// triangle, so these counts (unlike the answers) depend on how the points fell into tasks.
struct WallQueryStats {
  std::uint64_t triangle_tests = 0;  ///< exact closest-point evaluations
  std::uint64_t box_rejections = 0;  ///< candidates dismissed by their own box
};

class WallDistance {
 public:
  /// Builds the hierarchy over `triangles` (indices into `points_m`).
  WallDistance(std::span<const Vec3> points_m, std::span<const WallTriangle> triangles,
               const WallDistanceOptions& options = {});
  explicit WallDistance(const WallSurface& wall, const WallDistanceOptions& options = {})
      : WallDistance(wall.points_m, wall.triangles, options) {}
  ~WallDistance();
  WallDistance(WallDistance&&) noexcept;
  WallDistance& operator=(WallDistance&&) noexcept;
  WallDistance(const WallDistance&) = delete;
  WallDistance& operator=(const WallDistance&) = delete;

  /// New positions of the wall points (same count, same triangles): refits or rebuilds the
  /// hierarchy as the options say.
  void update(std::span<const Vec3> points_m);

  /// Distance from each query point to the nearest wall triangle, in parallel; `nearest`, when
  /// not empty, receives that triangle's index (the lowest of equally near ones).
  WallQueryStats compute(std::span<const Vec3> queries_m, std::span<double> distance_m,
                         std::span<mesh::Index> nearest = {}) const;
  /// The distance of one point.
  double distance(const Vec3& query_m) const;

  std::span<const Vec3> points() const;
  std::span<const WallTriangle> triangles() const;
  BvhUpdate update_mode() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mtsflow::motion
