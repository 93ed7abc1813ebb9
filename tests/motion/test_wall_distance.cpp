// The closest point of a triangle (every Voronoi region, against points built with a known
// answer, against a long-double reference and against dense sampling of the triangle, slivers and
// degenerate triangles), and the Embree wall distance against a brute-force loop over all
// triangles: random and near-wall points, a wall far from the origin with triangles smaller
// than the float spacing there, ties, after the wall moves (refit and rebuild), on 1 and 2
// threads, and its bad-input errors.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/motion/closest_point.hpp"
#include "engine/motion/rigid_motion.hpp"
#include "engine/motion/wall_distance.hpp"

namespace mtsflow::motion {
namespace {

using Triangle = std::array<Vec3, 3>;

Vec3 random_vec(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

Vec3 unit(const Vec3& v) {
  return (1.0 / norm(v)) * v;
}

// Height over longest edge.
double shape(const Triangle& t) {
  const double longest = std::max({norm(t[1] - t[0]), norm(t[2] - t[1]), norm(t[0] - t[2])});
  return norm(cross(t[1] - t[0], t[2] - t[0])) / (longest * longest);
}

// --- an independent reference in long double ----------------------------------------------------

struct LVec {
  long double x, y, z;
};
LVec lv(const Vec3& v) {
  return {v.x, v.y, v.z};
}
LVec operator-(const LVec& a, const LVec& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
long double ldot(const LVec& a, const LVec& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
LVec lcross(const LVec& a, const LVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
long double segment_distance2(const LVec& p, const LVec& a, const LVec& b) {
  const LVec ab = b - a, ap = p - a;
  const long double l2 = ldot(ab, ab);
  long double t = l2 > 0 ? ldot(ap, ab) / l2 : 0;
  t = std::clamp(t, 0.0L, 1.0L);
  const LVec d{ap.x - t * ab.x, ap.y - t * ab.y, ap.z - t * ab.z};
  return ldot(d, d);
}
// Squared distance from p to the triangle: the plane distance if p projects inside (all three
// edge orientations agree), else the nearest edge.
long double reference_distance2(const Vec3& pd, const Triangle& t) {
  const LVec p = lv(pd), a = lv(t[0]), b = lv(t[1]), c = lv(t[2]);
  long double best = std::min(
      {segment_distance2(p, a, b), segment_distance2(p, b, c), segment_distance2(p, c, a)});
  const LVec n = lcross(b - a, c - a);
  const long double n2 = ldot(n, n);
  if (n2 > 0) {
    const long double s1 = ldot(lcross(b - a, p - a), n);
    const long double s2 = ldot(lcross(c - b, p - b), n);
    const long double s3 = ldot(lcross(a - c, p - c), n);
    if (s1 >= 0 && s2 >= 0 && s3 >= 0) {
      const long double h = ldot(p - a, n);
      best = std::min(best, h * h / n2);
    }
  }
  return best;
}

// --- closest_point_on_triangle ------------------------------------------------------------------

// A triangle with height / longest edge above 0.05, vertices in [-2, 2]^3.
Triangle random_triangle(std::mt19937_64& rng) {
  for (;;) {
    Triangle t{random_vec(rng, -2, 2), random_vec(rng, -2, 2), random_vec(rng, -2, 2)};
    if (shape(t) > 0.05) return t;
  }
}

// Rejection-samples a unit direction d with d.u <= -margin and d.v <= -margin (u, v unit).
Vec3 direction_in_cone(std::mt19937_64& rng, const Vec3& u, const Vec3& v, double margin) {
  for (;;) {
    const Vec3 d = random_vec(rng, -1, 1);
    const double l = norm(d);
    if (l < 0.1 || l > 1.0) continue;
    const Vec3 e = (1.0 / l) * d;
    if (dot(e, u) <= -margin && dot(e, v) <= -margin) return e;
  }
}

TEST(ClosestPointOnTriangle, EveryRegionGivesTheConstructedPoint) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::array<int, 7> hits{};  // vertices a, b, c, edges ab, bc, ca, face
  double worst = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Triangle t = random_triangle(rng);
    const Vec3 n = unit(cross(t[1] - t[0], t[2] - t[0]));
    const int region = trial % 7;
    Vec3 q, p;
    const double h = 0.01 + 2.0 * u01(rng);
    if (region < 3) {  // vertex: p - q in the vertex's normal cone
      const Vec3& v = t[region];
      const Vec3 e1 = unit(t[(region + 1) % 3] - v), e2 = unit(t[(region + 2) % 3] - v);
      q = v;
      p = v + h * direction_in_cone(rng, e1, e2, 0.05);
      const Vec3 got = closest_point_on_triangle(p, t[0], t[1], t[2]);
      EXPECT_EQ(got, q) << "vertex " << region << " trial " << trial;  // exactly the vertex
    } else if (region < 6) {  // edge interior: in-plane outward normal and the plane normal
      const Vec3& a = t[region - 3];
      const Vec3& b = t[(region - 2) % 3];
      const Vec3& c = t[(region - 1) % 3];
      const Vec3 e = unit(b - a);
      Vec3 out = unit(cross(e, n));
      if (dot(out, c - a) > 0) out = -out;
      q = a + (0.05 + 0.9 * u01(rng)) * (b - a);
      const double angle = (u01(rng) - 0.5) * 0.95 * std::numbers::pi;  // within the wedge
      p = q + h * (std::cos(angle) * out + std::sin(angle) * n);
    } else {  // face interior
      double w1 = u01(rng), w2 = u01(rng);
      if (w1 + w2 > 1.0) w1 = 1.0 - w1, w2 = 1.0 - w2;
      w1 = 0.02 + 0.96 * w1, w2 = 0.02 + 0.96 * w2;
      if (w1 + w2 > 0.98) continue;
      q = t[0] + w1 * (t[1] - t[0]) + w2 * (t[2] - t[0]);
      p = q + (u01(rng) < 0.5 ? h : -h) * n;
    }
    ++hits[region];
    const Vec3 got = closest_point_on_triangle(p, t[0], t[1], t[2]);
    const double error = norm(got - q) / (1.0 + norm(p));
    worst = std::max(worst, error);
    EXPECT_LT(error, 1e-14) << "region " << region << " trial " << trial;
  }
  for (int r = 0; r < 7; ++r) EXPECT_GT(hits[r], 350) << "region " << r;
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(ClosestPointOnTriangle, MatchesLongDoubleReferenceAndSampling) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 20000; ++trial) {
    const Triangle t = random_triangle(rng);
    const Vec3 p = random_vec(rng, -4, 4);
    const Vec3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
    const double d = norm(p - q);
    const double ref = std::sqrt(static_cast<double>(reference_distance2(p, t)));
    ASSERT_NEAR(d, ref, 1e-14 * (1.0 + norm(p))) << "trial " << trial;
    // q lies on the triangle.
    ASSERT_LT(std::sqrt(static_cast<double>(reference_distance2(q, t))), 1e-14 * (1.0 + norm(p)));
  }
  // Dense sampling of a few triangles finds no point nearer than q.
  for (int trial = 0; trial < 50; ++trial) {
    const Triangle t = random_triangle(rng);
    const Vec3 p = random_vec(rng, -3, 3);
    const double d = norm(p - closest_point_on_triangle(p, t[0], t[1], t[2]));
    const int m = 200;
    double sampled = 1e300;
    for (int i = 0; i <= m; ++i)
      for (int j = 0; i + j <= m; ++j) {
        const Vec3 x = t[0] + (double(i) / m) * (t[1] - t[0]) + (double(j) / m) * (t[2] - t[0]);
        sampled = std::min(sampled, norm(p - x));
      }
    EXPECT_LE(d, sampled + 1e-15) << "trial " << trial;
    EXPECT_LT(sampled - d, 0.05) << "trial " << trial;  // the sampling spacing bounds the gap
  }
}

TEST(ClosestPointOnTriangle, SliversAndDegenerateTrianglesStayOnTheTriangle) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto check = [](const Vec3& p, const Triangle& t, double tolerance, const char* what) {
    const Vec3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
    ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)) << what;
    const double ref = std::sqrt(static_cast<double>(reference_distance2(p, t)));
    const double scale = 1.0 + norm(p);
    EXPECT_LT(std::sqrt(static_cast<double>(reference_distance2(q, t))), 1e-14 * scale) << what;
    EXPECT_NEAR(norm(p - q), ref, tolerance * scale) << what;
  };
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec3 a = random_vec(rng, -1, 1), b = random_vec(rng, -1, 1);
    const Vec3 off = random_vec(rng, -1, 1);
    const Vec3 p = random_vec(rng, -2, 2);
    // Slivers: the third vertex at height 1e-4 / 1e-8 / 1e-12 of |ab| off the edge.
    for (const double height : {1e-4, 1e-8, 1e-12}) {
      const Vec3 c = a + u01(rng) * (b - a) + (height * norm(b - a)) * unit(cross(b - a, off));
      check(p, {a, b, c}, 1e-13, "sliver");
      check(p, {c, a, b}, 1e-13, "sliver, rotated");
    }
    // Needle: two vertices 1e-9 apart.
    check(p, {a, b, b + 1e-9 * off}, 1e-13, "needle");
    // Exactly degenerate: collinear (midpoint), two equal vertices, three equal vertices.
    check(p, {a, b, 0.5 * (a + b)}, 1e-14, "collinear");
    check(p, {a, 0.5 * (a + b), b}, 1e-14, "collinear, middle vertex second");
    check(p, {a, a, b}, 1e-14, "a == b");
    check(p, {a, b, a}, 1e-14, "a == c");
    check(p, {b, a, a}, 1e-14, "b == c");
    check(p, {a, a, a}, 1e-15, "a point");
  }
}

TEST(ClosestPointOnTriangle, PointsAboveSliversGetTheirHeight) {
  // p = q + z n with q inside a sliver of relative height h and n its exact unit normal, so
  // that |z| is the exact distance (the vertices' rounding moves it by 1e-16 at most: the
  // distance is 1-Lipschitz in the vertices). Expected error, beside round-off: above
  // h = 2^-10 the double barycentric weights are off by about delta = eps / h^2 along the
  // plane, which changes the distance by min(delta, delta^2 / 2|z|); below it the long-double
  // plane projection errs by about 3e-20 L^2 / h; below 2^-32 the edges alone by under h L.
  // Each bound is taken with a margin: the worst measured error is a quarter of it or less.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const double h : {1e-2, 2e-3, 9e-4, 1e-4, 1e-6, 1e-8, 1e-9, 2e-10, 1e-10, 1e-12, 1e-14}) {
    double worst = 0.0;  // error over its bound
    for (int trial = 0; trial < 20000; ++trial) {
      const Vec3 a = random_vec(rng, -1, 1), b = random_vec(rng, -1, 1);
      const Vec3 ab = b - a;
      const double length = norm(ab);
      const Vec3 e = unit(cross(ab, random_vec(rng, -1, 1)));
      const Vec3 n = unit(cross(ab, e));
      const double t = 0.05 + 0.9 * u01(rng), s = 0.02 + 0.96 * u01(rng);
      const Vec3 c = a + t * ab + (h * length) * e;
      const double w = 0.9 * std::min(s / t, (1 - s) / (1 - t)) * u01(rng);
      const Vec3 q = a + s * ab + (w * h * length) * e;
      const double z = std::pow(10.0, -8.0 + 8.0 * u01(rng)) * (u01(rng) < 0.5 ? -1.0 : 1.0);
      const Vec3 p = q + z * n;
      const double delta = 1e-15 / (h * h);
      const double bound = 1e-15 + (h > 0x1p-10 ? std::min(delta, delta * delta / std::abs(z))
                                                : std::min(1e-18 / h, 4.0 * h));
      for (const Triangle& tri : {Triangle{a, b, c}, Triangle{b, c, a}, Triangle{c, a, b}}) {
        const double d = norm(p - closest_point_on_triangle(p, tri[0], tri[1], tri[2]));
        worst = std::max(worst, std::abs(d - std::abs(z)) / (1.0 + norm(p)) / bound);
      }
    }
    EXPECT_LT(worst, 1.0) << "h = " << h;
    char name[64];
    std::snprintf(name, sizeof name, "error_over_bound_h_%g", h);
    RecordProperty(name, std::to_string(worst));
  }
}

// --- walls for the Embree tests -----------------------------------------------------------------

// A latitude-longitude sphere (poles as fans) and a closed box beside it: two components.
WallSurface sphere_and_box() {
  WallSurface w;
  const Vec3 centre{0.3, -0.2, 0.1};
  const double r = 0.5;
  const int nt = 24, np = 48;
  w.points_m.push_back(centre + Vec3{0, 0, r});
  for (int i = 1; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double th = std::numbers::pi * i / nt, ph = 2 * std::numbers::pi * j / np;
      w.points_m.push_back(centre + r * Vec3{std::sin(th) * std::cos(ph),
                                             std::sin(th) * std::sin(ph), std::cos(th)});
    }
  w.points_m.push_back(centre + Vec3{0, 0, -r});
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * np + (j % np); };
  const int south = static_cast<int>(w.points_m.size()) - 1;
  for (int j = 0; j < np; ++j) {
    w.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    w.triangles.push_back({south, ring(nt - 1, j + 1), ring(nt - 1, j)});
  }
  for (int i = 1; i + 1 < nt; ++i)
    for (int j = 0; j < np; ++j) {
      w.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      w.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  // Box [1.2, 1.8] x [-0.3, 0.3] x [-0.3, 0.3], each face 4 x 4 quads split in two.
  const mesh::Mesh box = mesh::make_box_mesh(
      {{1.2, -0.3, -0.3}, {1.8, 0.3, 0.3}, {4, 4, 4}, mesh::BoxPattern::hex, 0.0});
  for (const char* m : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) append_wall(box, m, w);
  return w;
}

struct Answer {
  std::vector<double> distance;
  std::vector<mesh::Index> nearest;
};

// Every triangle, lowest squared distance, ties to the lowest index.
Answer brute_force(const WallSurface& w, std::span<const Vec3> queries) {
  Answer a{std::vector<double>(queries.size()), std::vector<mesh::Index>(queries.size())};
  for (std::size_t i = 0; i < queries.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    mesh::Index id = -1;
    for (std::size_t t = 0; t < w.triangles.size(); ++t) {
      const auto& v = w.triangles[t];
      const Vec3 d = queries[i] - closest_point_on_triangle(queries[i], w.points_m[v[0]],
                                                            w.points_m[v[1]], w.points_m[v[2]]);
      if (dot(d, d) < best) best = dot(d, d), id = static_cast<mesh::Index>(t);
    }
    a.distance[i] = std::sqrt(best);
    a.nearest[i] = id;
  }
  return a;
}

Answer embree(const WallDistance& wd, std::span<const Vec3> queries) {
  Answer a{std::vector<double>(queries.size()), std::vector<mesh::Index>(queries.size())};
  wd.compute(queries, a.distance, a.nearest);
  return a;
}

void expect_same(const Answer& got, const Answer& want, const char* what) {
  ASSERT_EQ(got.distance.size(), want.distance.size());
  int wrong = 0;
  for (std::size_t i = 0; i < got.distance.size(); ++i)
    if (got.distance[i] != want.distance[i] || got.nearest[i] != want.nearest[i]) {
      if (++wrong <= 5)
        ADD_FAILURE() << what << ": query " << i << " distance " << got.distance[i] << " (triangle "
                      << got.nearest[i] << "), brute force " << want.distance[i] << " (triangle "
                      << want.nearest[i] << ")";
    }
  EXPECT_EQ(wrong, 0) << what;
}

// Points at distances 1e-6 .. 1 on both sides of random triangles, points on the wall and the
// wall's vertices, and random points in a box around it all.
std::vector<Vec3> queries_for(const WallSurface& w, std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, w.triangles.size() - 1);
  std::vector<Vec3> q;
  Vec3 lo{1e300, 1e300, 1e300}, hi = -lo;
  for (const Vec3& p : w.points_m) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  for (int k = 0; k < count; ++k) {
    const auto& t = w.triangles[pick(rng)];
    const Vec3 a = w.points_m[t[0]], b = w.points_m[t[1]], c = w.points_m[t[2]];
    double s = u01(rng), r = u01(rng);
    if (s + r > 1) s = 1 - s, r = 1 - r;
    const Vec3 on = a + s * (b - a) + r * (c - a);
    const Vec3 n = unit(cross(b - a, c - a));
    const double h = std::pow(10.0, -6.0 + 6.0 * u01(rng));  // 1e-6 .. 1
    q.push_back(on + (k % 2 ? h : -h) * n);
    if (k % 10 == 0) q.push_back(on);
    if (k % 10 == 1) q.push_back(a);
  }
  const Vec3 size = hi - lo;
  for (int k = 0; k < count; ++k)
    q.push_back(lo - size +
                Vec3{3 * size.x * u01(rng), 3 * size.y * u01(rng), 3 * size.z * u01(rng)});
  return q;
}

TEST(WallDistance, EqualsBruteForceOnRandomAndNearWallPoints) {
  const WallSurface w = sphere_and_box();
  ASSERT_EQ(w.triangles.size(), 2u * 48u * 23u + 6u * 32u);
  std::mt19937_64 rng(21);
  const std::vector<Vec3> q = queries_for(w, rng, 1500);
  const Answer want = brute_force(w, q);
  for (const BvhUpdate mode : {BvhUpdate::refit, BvhUpdate::rebuild}) {
    const WallDistance wd(w, {mode, {}});
    Answer got{std::vector<double>(q.size()), std::vector<mesh::Index>(q.size())};
    const WallQueryStats stats = wd.compute(q, got.distance, got.nearest);
    expect_same(got, want, mode == BvhUpdate::refit ? "refit tree" : "rebuild tree");
    // The hierarchy prunes: far fewer closest-point evaluations than a brute-force loop.
    EXPECT_LT(stats.triangle_tests, q.size() * w.triangles.size() / 20);
    EXPECT_GE(stats.triangle_tests, q.size());
    EXPECT_EQ(wd.distance(q[7]), want.distance[7]);
  }
  // The near-wall points are where they were put (to round-off).
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_TRUE(std::isfinite(want.distance[i]));
}

TEST(WallDistance, InteriorOfABoxIsTheDistanceToItsNearestSide) {
  const mesh::Mesh box = mesh::make_box_mesh(
      {{-1.0, 0.0, 2.0}, {1.0, 0.5, 3.0}, {5, 3, 4}, mesh::BoxPattern::hex, 0.0});
  WallSurface w;
  for (const char* m : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) {
    const std::vector<mesh::Index> vertices = append_wall(box, m, w);
    for (std::size_t k = 0; k < vertices.size(); ++k)
      EXPECT_EQ(box.point(vertices[k]), w.points_m[w.points_m.size() - vertices.size() + k]);
  }
  EXPECT_EQ(w.triangles.size(), 2u * 2u * (5 * 3 + 5 * 4 + 3 * 4));
  const WallDistance wd(w);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> ux(-1, 1), uy(0, 0.5), uz(2, 3);
  for (int k = 0; k < 500; ++k) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    const double want = std::min({p.x + 1.0, 1.0 - p.x, p.y, 0.5 - p.y, p.z - 2.0, 3.0 - p.z});
    EXPECT_NEAR(wd.distance(p), want, 1e-15);
  }
}

TEST(WallDistance, TriangleSmallerThanTheFloatSpacingIsNotMissed) {
  // A small sphere 1e4 m from the origin: floats there are 1e-3 m apart, the triangles are
  // about 1e-3 m across and the near-wall points 1e-6 m off the wall.
  WallSurface w = sphere_and_box();
  for (Vec3& p : w.points_m) p = Vec3{1e4, -2e4, 5e3} + 0.002 * p;
  std::mt19937_64 rng(23);
  const std::vector<Vec3> q = queries_for(w, rng, 800);
  expect_same(embree(WallDistance(w), q), brute_force(w, q), "far from the origin");
}

TEST(WallDistance, TiesGoToTheLowestTriangle) {
  // The centre of a cube is equally far from the centre of every face: 12 triangles whose
  // closest points are on a diagonal (a shared edge) tie.
  const mesh::Mesh box = mesh::make_box_mesh(
      {{-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {1, 1, 1}, mesh::BoxPattern::hex, 0.0});
  WallSurface w;
  for (const char* m : {"zmax", "ymin", "xmax", "zmin", "xmin", "ymax"}) append_wall(box, m, w);
  // Reverse the triangle order so that the lowest index is not the first one Embree meets.
  std::reverse(w.triangles.begin(), w.triangles.end());
  const std::vector<Vec3> q{{0, 0, 0}, {0.1, 0.1, 0}, {0, 0, 0.2}, {0.25, -0.25, 0}};
  const Answer want = brute_force(w, q);
  int ties = 0;
  for (std::size_t t = 0; t < w.triangles.size(); ++t) {
    const auto& v = w.triangles[t];
    ties += norm(q[0] - closest_point_on_triangle(q[0], w.points_m[v[0]], w.points_m[v[1]],
                                                  w.points_m[v[2]])) == want.distance[0];
  }
  EXPECT_GE(ties, 6);  // the test does see ties
  for (const BvhUpdate mode : {BvhUpdate::refit, BvhUpdate::rebuild})
    expect_same(embree(WallDistance(w, {mode, {}}), q), want, "ties");
}

TEST(WallDistance, FollowsTheMovingWall) {
  WallSurface w = sphere_and_box();
  std::mt19937_64 rng(24);
  const std::vector<Vec3> q = queries_for(w, rng, 600);
  for (const BvhUpdate mode : {BvhUpdate::refit, BvhUpdate::rebuild}) {
    WallDistance wd(w, {mode, {}});
    const Answer before = embree(wd, q);
    // Translate and rotate the whole wall, and the queries with it.
    const Vec3 phi{0.3, -0.5, 0.8}, shift{0.7, -1.1, 2.3};
    WallSurface moved = w;
    for (Vec3& p : moved.points_m) p = shift + rotate(phi, p);
    std::vector<Vec3> q_moved(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) q_moved[i] = shift + rotate(phi, q[i]);
    wd.update(moved.points_m);
    EXPECT_EQ(wd.points()[5], moved.points_m[5]);
    expect_same(embree(wd, q_moved), brute_force(moved, q_moved), "after a rigid motion");
    // The same distances as before the motion, to round-off.
    const Answer after = embree(wd, q_moved);
    for (std::size_t i = 0; i < q.size(); ++i)
      ASSERT_NEAR(after.distance[i], before.distance[i], 1e-14 * 4.0) << i;
    // Move only the sphere (one component) far down, the box stays: the refit tree's boxes
    // stretch, the answers must not change.
    WallSurface dropped = moved;
    for (std::size_t k = 0; k < 2 + 48 * 23; ++k) dropped.points_m[k] += Vec3{0.4, 0.2, -3.0};
    wd.update(dropped.points_m);
    expect_same(embree(wd, q_moved), brute_force(dropped, q_moved), "after one component fell");
  }
}

TEST(WallDistance, SameBitsOnOneAndTwoThreads) {
  const WallSurface w = sphere_and_box();
  std::mt19937_64 rng(25);
  const std::vector<Vec3> q = queries_for(w, rng, 4000);
  const WallDistance wd(w);
  const auto run = [&](int threads) {
    Answer a{std::vector<double>(q.size()), std::vector<mesh::Index>(q.size())};
    tbb::task_arena arena(threads);
    arena.execute([&] { wd.compute(q, a.distance, a.nearest); });
    return a;
  };
  const Answer one = run(1), two = run(2);
  EXPECT_EQ(std::memcmp(one.distance.data(), two.distance.data(), q.size() * sizeof(double)), 0);
  EXPECT_EQ(one.nearest, two.nearest);
  // A tree built on 2 threads answers with the same bits as one built on 1.
  Answer built_on_two;
  tbb::task_arena(2).execute([&] {
    const WallDistance other(w, {BvhUpdate::rebuild, {}});
    built_on_two = embree(other, q);
  });
  EXPECT_EQ(
      std::memcmp(one.distance.data(), built_on_two.distance.data(), q.size() * sizeof(double)), 0);
  EXPECT_EQ(one.nearest, built_on_two.nearest);
}

// --- errors -------------------------------------------------------------------------------------

template <class E, class F>
void expect_error(F&& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning '" << fragment << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(WallDistance, BadInputIsReported) {
  const WallSurface w = sphere_and_box();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_error<InputError>([&] { WallDistance(w.points_m, {}); }, "no wall triangles");
  expect_error<InputError>(
      [&] { WallDistance(std::span<const Vec3>{}, std::span<const WallTriangle>{}); },
      "no wall triangles");
  for (const mesh::Index bad : {-1, static_cast<mesh::Index>(w.points_m.size())}) {
    WallSurface b = w;
    b.triangles[17][1] = bad;
    expect_error<InputError>([&] { WallDistance{b}; }, "wall triangle 17 has vertex");
  }
  for (const Vec3 bad : {Vec3{nan, 0, 0}, Vec3{0, inf, 0}, Vec3{0, 0, 2e30}}) {
    WallSurface b = w;
    b.points_m[9] = bad;
    expect_error<InputError>([&] { WallDistance{b}; }, "wall point 9 is");
  }
  WallDistance wd(w);
  std::vector<Vec3> moved = w.points_m;
  moved.pop_back();
  expect_error<InputError>([&] { wd.update(moved); },
                           "expected " + std::to_string(w.points_m.size()));
  moved = w.points_m;
  moved[3].z = nan;
  expect_error<InputError>([&] { wd.update(moved); }, "moved wall point 3 is");
  std::vector<Vec3> q{{0, 0, 0}, {1, 2, 3}, {0, nan, 0}};
  std::vector<double> d(3);
  expect_error<InputError>([&] { wd.compute(q, d); }, "query point 2 is");
  std::vector<double> short_d(2);
  expect_error<InputError>([&] { wd.compute(q, short_d); }, "3 query points but 2 distances");
  std::vector<mesh::Index> short_n(1);
  q.pop_back();
  expect_error<InputError>([&] { wd.compute(q, short_d, short_n); }, "1 nearest-triangle");
  expect_error<InputError>([&] { (void)wd.distance({inf, 0, 0}); }, "query point 0 is");
  // The object still answers after the errors.
  EXPECT_TRUE(std::isfinite(wd.distance({0, 0, 0})));
  const mesh::Mesh box = mesh::make_box_mesh({});
  WallSurface s;
  expect_error<InputError>([&] { append_wall(box, "wing", s); }, "no boundary marker 'wing'");
}

TEST(WallDistance, EmbreeErrorsBecomeRunErrors) {
  const WallSurface w = sphere_and_box();
  // A configuration Embree cannot parse: no device.
  expect_error<RunError>(
      [&] {
        WallDistance(w, {BvhUpdate::refit, "threads=abc"});
      },
      "cannot create the Embree device (config 'threads=abc')");
  // A device whose scene cannot be built: the error reported through the error function.
  for (const BvhUpdate mode : {BvhUpdate::refit, BvhUpdate::rebuild})
    expect_error<RunError>(
        [&] {
          WallDistance(w, {mode, "object_accel=nonsense"});
        },
        "Embree failed building the wall hierarchy: invalid argument: "
        "unknown user geometry accel nonsense");
}

}  // namespace
}  // namespace mtsflow::motion
