#pragma once
// The point of a triangle nearest to a given point, in double precision: the region-based
// algorithm (Ericson, Real-Time Collision Detection, 2005, section 5.1.5). The plane of the
// triangle is split into seven Voronoi regions (three vertices, three edges, the face) by
// signs of dot products of the edges with the vectors from the vertices to p; the closest point
// is that vertex, the projection onto that edge, or the projection onto the plane, written in
// barycentric form. No square root and no normal is formed.
//
// Slivers (height below about 1e-3 of the longest edge) and degenerate triangles (collinear or
// coincident vertices) are handled apart: their barycentric weights are ratios of round-off
// (the weights' error grows like eps / (height / length)^2), so for them the nearest of the
// plane projection (when it falls inside) and the three edges is taken in long double, and for
// height / length below 2^-32 the edges alone.
// docs/theory/wall-distance.md derives the region tests and the error bounds.
#include <algorithm>

#include "engine/core/vec3.hpp"

namespace mtsflow::motion {

namespace detail {

struct Vec3L {
  long double x = 0, y = 0, z = 0;
};
constexpr Vec3L widen(const Vec3& v) {
  return {v.x, v.y, v.z};
}
constexpr Vec3L operator-(const Vec3L& a, const Vec3L& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3L operator+(const Vec3L& a, const Vec3L& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3L operator*(long double s, const Vec3L& a) {
  return {s * a.x, s * a.y, s * a.z};
}
constexpr long double dot(const Vec3L& a, const Vec3L& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3L cross(const Vec3L& a, const Vec3L& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// The point of segment [a, b] nearest to p (a when a == b).
constexpr Vec3L closest_point_on_segment(const Vec3L& p, const Vec3L& a, const Vec3L& b) {
  const Vec3L ab = b - a;
  const long double length2 = dot(ab, ab);
  if (!(length2 > 0)) return a;
  return a + std::clamp(dot(p - a, ab) / length2, 0.0L, 1.0L) * ab;
}

/// True when the triangle's height is below 2^-10 (about 1e-3) of its longest edge, or it has
/// no area: |ab x ac|^2 = (2 area)^2 < 2^-20 (longest edge)^4.
constexpr bool is_sliver(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, bc = c - b;
  const Vec3 n = mtsflow::cross(ab, ac);
  const double longest2 =
      std::max({mtsflow::dot(ab, ab), mtsflow::dot(ac, ac), mtsflow::dot(bc, bc)});
  return !(mtsflow::dot(n, n) >= 0x1p-20 * longest2 * longest2);
}

/// The nearest point of a sliver or degenerate triangle, in long double: the nearest point of
/// its three edges, or its plane projection when that falls inside all three edges and is
/// nearer. The projection uses the normal ab x ac, whose direction is only known to about
/// eps_ld / (height / length) (eps_ld = 2^-64 on x86-64); below height / length = 2^-32 that
/// error would exceed the height itself, and the edges alone are taken (within the height of
/// the exact answer, and on the triangle).
constexpr Vec3 closest_point_on_sliver(const Vec3& pd, const Vec3& ad, const Vec3& bd,
                                       const Vec3& cd) {
  const Vec3L p = widen(pd), a = widen(ad), b = widen(bd), c = widen(cd);
  const Vec3L q1 = closest_point_on_segment(p, a, b);
  const Vec3L q2 = closest_point_on_segment(p, b, c);
  const Vec3L q3 = closest_point_on_segment(p, c, a);
  const long double e1 = dot(p - q1, p - q1), e2 = dot(p - q2, p - q2), e3 = dot(p - q3, p - q3);
  Vec3L best = e1 <= e2 && e1 <= e3 ? q1 : (e2 <= e3 ? q2 : q3);
  const long double best2 = std::min({e1, e2, e3});
  const Vec3L ab = b - a, ac = c - a, bc = c - b;
  const Vec3L n = cross(ab, ac);
  const long double n2 = dot(n, n);
  const long double longest2 = std::max({dot(ab, ab), dot(ac, ac), dot(bc, bc)});
  if (n2 >= 0x1p-64L * longest2 * longest2 && n2 > 0 && dot(cross(ab, p - a), n) >= 0 &&
      dot(cross(bc, p - b), n) >= 0 && dot(cross(a - c, p - c), n) >= 0) {
    const Vec3L face = p - (dot(p - a, n) / n2) * n;
    if (dot(p - face, p - face) <= best2) best = face;
  }
  return {static_cast<double>(best.x), static_cast<double>(best.y), static_cast<double>(best.z)};
}

}  // namespace detail

/// The point of segment [a, b] nearest to p (a when a == b).
constexpr Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = dot(ab, ab);
  if (!(length2 > 0.0)) return a;
  return a + std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) * ab;
}

/// The point of triangle (a, b, c) nearest to p.
constexpr Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                         const Vec3& c) {
  if (detail::is_sliver(a, b, c)) return detail::closest_point_on_sliver(p, a, b, c);
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;  // vertex region of a

  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;  // vertex region of b

  // vc, vb, va: the barycentric weights of c, b, a times |ab x ac|^2 = (2 area)^2.
  const double vc = d1 * d4 - d3 * d2;
  // Edges (each denominator is the edge's length squared, positive unless p is some 1e16 edge
  // lengths away; such a p falls through to the sliver routine).
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0)  // edge ab
    return a + (d1 / (d1 - d3)) * ab;

  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;  // vertex region of c

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0)  // edge ac
    return a + (d2 / (d2 - d6)) * ac;

  const double va = d3 * d6 - d5 * d4;
  const double bc_b = d4 - d3, bc_c = d5 - d6;  // (c - b).(p - b) and (b - c).(p - c)
  if (va <= 0.0 && bc_b >= 0.0 && bc_c >= 0.0 && bc_b + bc_c > 0.0)  // edge bc
    return b + (bc_b / (bc_b + bc_c)) * (c - b);

  // Face region: p projects inside, va, vb, vc > 0 (a round-off sign is left to the sliver
  // routine).
  if (!(va > 0.0 && vb > 0.0 && vc > 0.0)) return detail::closest_point_on_sliver(p, a, b, c);
  const double sum = va + vb + vc;
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

}  // namespace mtsflow::motion
