#include "engine/motion/wall_distance.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/motion/closest_point.hpp"

namespace mtsflow::motion {
namespace {

// Points must stay well inside single precision: the hierarchy's boxes and the query centre
// are floats.
constexpr double max_coordinate_m = 1e30;

std::string describe(const Vec3& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

bool usable(const Vec3& p) {
  return std::abs(p.x) <= max_coordinate_m && std::abs(p.y) <= max_coordinate_m &&
         std::abs(p.z) <= max_coordinate_m;  // false for NaN and infinities too
}

void check_points(std::span<const Vec3> points, const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!usable(points[i]))
      throw InputError(std::string("wall distance: ") + what + " " + std::to_string(i) + " is " +
                       describe(points[i]) + ": expected finite coordinates within +-1e30 m");
}

double max_abs_coordinate(std::span<const Vec3> points) {
  double m = 0.0;
  for (const Vec3& p : points) m = std::max({m, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return m;
}

// The float nearest to x, moved one step down if it lies above x, or up if below.
float float_below(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity())
                                    : f;
}
float float_above(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

const char* error_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "none";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error code";
}

// First Embree error reported through the device's error function (any thread).
struct ErrorSink {
  std::mutex mutex;
  std::string message;

  static void report(void* user, RTCError code, const char* text) {
    auto& sink = *static_cast<ErrorSink*>(user);
    const std::lock_guard lock(sink.mutex);
    if (sink.message.empty())
      sink.message = std::string(error_name(code)) + (text ? std::string(": ") + text : "");
  }
  /// RunError naming `stage` if an error was reported since the last call.
  void check(const char* stage) {
    std::string m;
    {
      const std::lock_guard lock(mutex);
      m.swap(message);
    }
    if (!m.empty()) throw RunError(std::string("wall distance: Embree failed ") + stage + ": " + m);
  }
};

// What the Embree callbacks read: the exact triangles and the committed scene.
struct WallData {
  std::vector<Vec3> points;
  std::vector<WallTriangle> triangles;
  double scale_m = 0.0;  ///< largest |coordinate| of the wall points
  RTCScene scene = nullptr;
};

}  // namespace

struct WallDistance::Impl {
  WallData wall;
  WallDistanceOptions options;
  ErrorSink errors;
  RTCDevice device = nullptr;
  RTCGeometry geometry = nullptr;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (wall.scene) rtcReleaseScene(wall.scene);
    if (geometry) rtcReleaseGeometry(geometry);
    if (device) rtcReleaseDevice(device);
  }

  void build();
  void commit(const char* stage);
};

namespace {

// Bounds of triangle primID: the double-precision box rounded outward to floats, so that the
// box contains the exact triangle that the callback measures.
void triangle_bounds(const RTCBoundsFunctionArguments* args) {
  const auto& wall = *static_cast<const WallData*>(args->geometryUserPtr);
  const WallTriangle& t = wall.triangles[args->primID];
  const Vec3& a = wall.points[t[0]];
  const Vec3& b = wall.points[t[1]];
  const Vec3& c = wall.points[t[2]];
  RTCBounds& box = *args->bounds_o;
  box.lower_x = float_below(std::min({a.x, b.x, c.x}));
  box.lower_y = float_below(std::min({a.y, b.y, c.y}));
  box.lower_z = float_below(std::min({a.z, b.z, c.z}));
  box.upper_x = float_above(std::max({a.x, b.x, c.x}));
  box.upper_y = float_above(std::max({a.y, b.y, c.y}));
  box.upper_z = float_above(std::max({a.z, b.z, c.z}));
}

// One point's search: the exact query point, the best triangle so far (lowest squared distance,
// then lowest index) and the margins that keep the float query sphere conservative.
struct Search {
  const WallData* wall = nullptr;
  Vec3 p;
  double best_d2 = std::numeric_limits<double>::infinity();
  mesh::Index best = -1;
  double centre_error_m = 0.0;  ///< |p - float(p)|
  double absolute_margin_m = 0.0;
  /// Triangles whose box is farther than this (squared) cannot win: (best + margin)^2, padded.
  double reject_d2 = std::numeric_limits<double>::infinity();
  WallQueryStats stats;

  void improve(double d2, mesh::Index id);

  // A float radius no smaller than d plus every rounding between the exact sphere of radius d
  // about p and Embree's float test of a box against the float sphere: the centre's rounding,
  // a relative 2^-20 for the float box-distance arithmetic, and an absolute margin (2^-40 of
  // the coordinates' size) for the double round-off of d itself.
  float radius(double d) const {
    return float_above((d + centre_error_m) * (1.0 + 0x1p-20) + absolute_margin_m);
  }
};

// Squared distance from p to triangle t, exactly as the brute-force loop computes it.
double distance2(const WallData& wall, const Vec3& p, std::size_t t) {
  const WallTriangle& v = wall.triangles[t];
  const Vec3 d =
      p - closest_point_on_triangle(p, wall.points[v[0]], wall.points[v[1]], wall.points[v[2]]);
  return dot(d, d);
}

// Squared distance from p to the box of triangle t (a lower bound of distance2).
double box_distance2(const WallData& wall, const Vec3& p, std::size_t t) {
  const WallTriangle& v = wall.triangles[t];
  const Vec3& a = wall.points[v[0]];
  const Vec3& b = wall.points[v[1]];
  const Vec3& c = wall.points[v[2]];
  const auto gap = [](double x, double lo, double hi) {
    return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
  };
  const double gx = gap(p.x, std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}));
  const double gy = gap(p.y, std::min({a.y, b.y, c.y}), std::max({a.y, b.y, c.y}));
  const double gz = gap(p.z, std::min({a.z, b.z, c.z}), std::max({a.z, b.z, c.z}));
  return gx * gx + gy * gy + gz * gz;
}

void Search::improve(double d2, mesh::Index id) {
  best_d2 = d2;
  best = id;
  const double d = std::sqrt(d2) + absolute_margin_m;
  reject_d2 = d * d * (1.0 + 0x1p-40);
}

// Embree calls this for each triangle in a leaf whose box meets the query sphere. The
// triangle's own box is tried first: beyond the best distance plus the margins it cannot win
// or tie (its computed distance exceeds the best one), and the exact closest point is skipped.
bool triangle_query(RTCPointQueryFunctionArguments* args) {
  auto& s = *static_cast<Search*>(args->userPtr);
  const auto id = static_cast<mesh::Index>(args->primID);
  if (box_distance2(*s.wall, s.p, args->primID) > s.reject_d2) {
    ++s.stats.box_rejections;
    return false;
  }
  const double d2 = distance2(*s.wall, s.p, args->primID);
  ++s.stats.triangle_tests;
  if (d2 < s.best_d2 || (d2 == s.best_d2 && id < s.best)) {
    s.improve(d2, id);
    const float r = s.radius(std::sqrt(d2));
    if (r < args->query->radius) {
      args->query->radius = r;
      return true;
    }
  }
  return false;
}

// The search for s.p. `hint` (a triangle index, or -1) starts it with that triangle's distance
// as the query radius: any triangle gives an upper bound, and every triangle at or below it is
// still visited, so the answer does not depend on the hint, only the work does.
void search(const WallData& wall, Search& s, mesh::Index hint) {
  RTCPointQuery query;
  query.x = static_cast<float>(s.p.x);
  query.y = static_cast<float>(s.p.y);
  query.z = static_cast<float>(s.p.z);
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  s.wall = &wall;
  s.centre_error_m = norm(s.p - Vec3{query.x, query.y, query.z});
  s.absolute_margin_m =
      0x1p-40 * std::max({wall.scale_m, std::abs(s.p.x), std::abs(s.p.y), std::abs(s.p.z),
                          static_cast<double>(std::numeric_limits<float>::min())});
  if (hint >= 0) {
    s.improve(distance2(wall, s.p, static_cast<std::size_t>(hint)), hint);
    ++s.stats.triangle_tests;
    query.radius = s.radius(std::sqrt(s.best_d2));
  }
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(wall.scene, &query, &context, triangle_query, &s);
}

}  // namespace

void WallDistance::Impl::commit(const char* stage) {
  rtcCommitGeometry(geometry);
  rtcCommitScene(wall.scene);
  errors.check(stage);
}

void WallDistance::Impl::build() {
  device = rtcNewDevice(options.embree_config.empty() ? nullptr : options.embree_config.c_str());
  if (!device)
    throw RunError(std::string("wall distance: cannot create the Embree device (config '") +
                   options.embree_config + "'): " + error_name(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(device, &ErrorSink::report, &errors);
  RTCScene scene = wall.scene = rtcNewScene(device);
  geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  errors.check("creating the scene");
  // Refit: Embree's two-level builder (scene quality low, dynamic) refits a geometry of build
  // quality refit; rebuild: the static SAH builder, which builds anew on every commit.
  if (options.update == BvhUpdate::refit) {
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_LOW);
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_REFIT);
  } else {
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_MEDIUM);
  }
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned int>(wall.triangles.size()));
  rtcSetGeometryUserData(geometry, &wall);
  rtcSetGeometryBoundsFunction(geometry, triangle_bounds, nullptr);
  rtcAttachGeometry(scene, geometry);
  commit("building the wall hierarchy");
}

WallDistance::WallDistance(std::span<const Vec3> points_m, std::span<const WallTriangle> triangles,
                           const WallDistanceOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (triangles.empty())
    throw InputError("wall distance: no wall triangles (expected the wall faces of every grid)");
  if (triangles.size() > static_cast<std::size_t>(std::numeric_limits<mesh::Index>::max()))
    throw InputError("wall distance: " + std::to_string(triangles.size()) +
                     " wall triangles, more than a mesh index can number");
  check_points(points_m, "wall point");
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (const mesh::Index v : triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= points_m.size())
        throw InputError("wall distance: wall triangle " + std::to_string(t) + " has vertex " +
                         std::to_string(v) + ", expected 0 to " + std::to_string(points_m.size()) +
                         " - 1");
  WallData& wall = impl_->wall;
  wall.points.assign(points_m.begin(), points_m.end());
  wall.triangles.assign(triangles.begin(), triangles.end());
  wall.scale_m = max_abs_coordinate(points_m);
  impl_->options = options;
  impl_->build();
}

WallDistance::~WallDistance() = default;
WallDistance::WallDistance(WallDistance&&) noexcept = default;
WallDistance& WallDistance::operator=(WallDistance&&) noexcept = default;

void WallDistance::update(std::span<const Vec3> points_m) {
  WallData& wall = impl_->wall;
  if (points_m.size() != wall.points.size())
    throw InputError("wall distance: update with " + std::to_string(points_m.size()) +
                     " wall points, expected " + std::to_string(wall.points.size()));
  check_points(points_m, "moved wall point");
  std::copy(points_m.begin(), points_m.end(), wall.points.begin());
  wall.scale_m = max_abs_coordinate(points_m);
  impl_->commit(impl_->options.update == BvhUpdate::refit ? "refitting the wall hierarchy"
                                                          : "rebuilding the wall hierarchy");
}

WallQueryStats WallDistance::compute(std::span<const Vec3> queries_m, std::span<double> distance_m,
                                     std::span<mesh::Index> nearest) const {
  if (distance_m.size() != queries_m.size() ||
      (!nearest.empty() && nearest.size() != queries_m.size()))
    throw InputError("wall distance: " + std::to_string(queries_m.size()) + " query points but " +
                     std::to_string(distance_m.size()) + " distances and " +
                     std::to_string(nearest.size()) + " nearest-triangle slots");
  check_points(queries_m, "query point");
  std::atomic<std::uint64_t> tests{0}, rejections{0};
  const WallData& wall = impl_->wall;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries_m.size(), 64), [&](const auto& r) {
    WallQueryStats local;
    mesh::Index hint = -1;  // the previous point's nearest triangle: neighbours share walls
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      Search s;
      s.p = queries_m[i];
      search(wall, s, hint);
      hint = s.best;
      distance_m[i] = std::sqrt(s.best_d2);
      if (!nearest.empty()) nearest[i] = s.best;
      local.triangle_tests += s.stats.triangle_tests;
      local.box_rejections += s.stats.box_rejections;
    }
    tests.fetch_add(local.triangle_tests, std::memory_order_relaxed);
    rejections.fetch_add(local.box_rejections, std::memory_order_relaxed);
  });
  impl_->errors.check("in a point query");
  return {tests.load(), rejections.load()};
}

double WallDistance::distance(const Vec3& query_m) const {
  double d = 0.0;
  compute({&query_m, 1}, {&d, 1});
  return d;
}

std::span<const Vec3> WallDistance::points() const {
  return impl_->wall.points;
}
std::span<const WallTriangle> WallDistance::triangles() const {
  return impl_->wall.triangles;
}
BvhUpdate WallDistance::update_mode() const {
  return impl_->options.update;
}

std::vector<mesh::Index> append_wall(const mesh::Mesh& mesh, std::string_view marker,
                                     WallSurface& wall) {
  const mesh::Index id = mesh.find_marker(marker);
  if (id < 0)
    throw InputError("wall distance: the grid has no boundary marker '" + std::string(marker) +
                     "'");
  std::vector<mesh::Index> wall_of_vertex(mesh.point_count(), -1);
  std::vector<mesh::Index> vertices;
  const auto wall_point = [&](mesh::Index v) {
    if (wall_of_vertex[v] < 0) {
      wall_of_vertex[v] = static_cast<mesh::Index>(wall.points_m.size());
      wall.points_m.push_back(mesh.point(v));
      vertices.push_back(v);
    }
    return wall_of_vertex[v];
  };
  for (mesh::Index f = 0; f < mesh.boundary_face_count(); ++f) {
    if (mesh.boundary_face_marker(f) != id) continue;
    const auto face = mesh.boundary_face(f);
    std::array<mesh::Index, 4> w{};
    for (std::size_t k = 0; k < face.size(); ++k) w[k] = wall_point(face[k]);
    wall.triangles.push_back({w[0], w[1], w[2]});
    if (face.size() == 4) wall.triangles.push_back({w[0], w[2], w[3]});
  }
  return vertices;
}

}  // namespace mtsflow::motion
