#include "engine/mesh/prism_layer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <sstream>
#include <string>

#include "engine/core/error.hpp"
#include "engine/mesh/cell_dual.hpp"
#include "engine/mesh/prism_layer_checks.hpp"

namespace mtsflow::mesh {
namespace {

std::string where(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

// v / |v| by division, so that an axis-aligned vector comes out exactly of unit length.
Vec3 unit(const Vec3& v) {
  const double l = norm(v);
  return {v.x / l, v.y / l, v.z / l};
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("prism layers: " + what);
}

void check_spec(const PrismLayerSpec& s) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(positive(s.first_height_m), "first_height_m must be a positive finite number");
  require(std::isfinite(s.growth) && s.growth >= 1.0, "growth must be >= 1");
  require(s.layers >= 1, "layers must be >= 1");
  require(s.smoothing_passes >= 0, "smoothing_passes must be >= 0");
  require(s.smoothing_weight > 0.0 && s.smoothing_weight <= 1.0,
          "smoothing_weight must be in (0, 1]");
  require(s.smoothing_angle_deg >= 0.0 && s.smoothing_angle_deg < 180.0,
          "smoothing_angle_deg must be in [0, 180)");
  require(s.concave_limit > 0.0 && s.concave_limit < 1.0, "concave_limit must be in (0, 1)");
  require(positive(s.turning_limit), "turning_limit must be positive");
  require(std::isfinite(s.fan_length_m) && s.fan_length_m >= 0.0,
          "fan_length_m must be a finite number >= 0");
  require(positive(s.gradation), "gradation must be positive");
  require(s.max_repair_passes >= 0, "max_repair_passes must be >= 0");
  require(s.pin_edge_angle_deg > 0.0 && s.pin_edge_angle_deg <= 180.0,
          "pin_edge_angle_deg must be in (0, 180]");
}

// Wall connectivity: the triangles around each vertex and the unique edges.
struct Wall {
  std::span<const Vec3> x;
  std::span<const std::array<Index, 3>> tri;
  std::vector<Vec3> face_normal;                 // unit
  std::vector<std::vector<Index>> vertex_faces;  // triangles around each vertex
  std::vector<std::array<Index, 2>> edges;       // (lo, hi), sorted
  std::vector<std::vector<Index>> neighbours;    // edge neighbours of each vertex
};

Wall make_wall(std::span<const Vec3> x, std::span<const std::array<Index, 3>> tri) {
  Wall w{x, tri, {}, {}, {}, {}};
  const auto n = static_cast<Index>(x.size());
  w.face_normal.resize(tri.size());
  w.vertex_faces.resize(x.size());
  w.neighbours.resize(x.size());
  for (std::size_t t = 0; t < tri.size(); ++t) {
    for (Index v : tri[t])
      require(v >= 0 && v < n, "triangle " + std::to_string(t) + " has a vertex out of range");
    const Vec3 a = x[tri[t][0]], b = x[tri[t][1]], c = x[tri[t][2]];
    const Vec3 s = cross(b - a, c - a);
    const double l2 = std::max({dot(b - a, b - a), dot(c - b, c - b), dot(a - c, a - c)});
    require(norm(s) > 1e-12 * l2, "degenerate wall triangle " + std::to_string(t) + " at " +
                                      where((1.0 / 3.0) * (a + b + c)));
    w.face_normal[t] = unit(s);
    for (int k = 0; k < 3; ++k) {
      w.vertex_faces[tri[t][k]].push_back(static_cast<Index>(t));
      const Index p = tri[t][k], q = tri[t][(k + 1) % 3];
      w.edges.push_back({std::min(p, q), std::max(p, q)});
    }
  }
  std::sort(w.edges.begin(), w.edges.end());
  w.edges.erase(std::unique(w.edges.begin(), w.edges.end()), w.edges.end());
  for (const auto& [p, q] : w.edges) {
    w.neighbours[p].push_back(q);
    w.neighbours[q].push_back(p);
  }
  return w;
}

// Points on sharp convex edges: the two triangles of a wall edge turn by more than the pinning
// angle (their normals nearly opposite, as at a closed trailing edge), and the edge is convex
// (the other triangle's third point lies behind the first triangle's plane).
std::vector<char> pinned_points(const Wall& w, double angle_deg) {
  std::vector<char> pinned(w.x.size(), 0);
  if (angle_deg >= 180.0) return pinned;
  const double cos_pin = std::cos(angle_deg * std::numbers::pi / 180.0);
  std::vector<std::pair<std::array<Index, 2>, Index>> edge_face;
  for (std::size_t t = 0; t < w.tri.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index p = w.tri[t][k], q = w.tri[t][(k + 1) % 3];
      edge_face.push_back({{std::min(p, q), std::max(p, q)}, static_cast<Index>(t)});
    }
  std::sort(edge_face.begin(), edge_face.end());
  for (std::size_t e = 0; e + 1 < edge_face.size(); ++e) {
    if (edge_face[e].first != edge_face[e + 1].first) continue;
    if (e + 2 < edge_face.size() && edge_face[e + 2].first == edge_face[e].first) continue;
    const Index f = edge_face[e].second, g = edge_face[e + 1].second;
    if (!(dot(w.face_normal[f], w.face_normal[g]) < cos_pin)) continue;
    Index third = w.tri[g][0];
    for (Index v : w.tri[g])
      if (v != edge_face[e].first[0] && v != edge_face[e].first[1]) third = v;
    if (dot(w.x[third] - w.x[edge_face[e].first[0]], w.face_normal[f]) >= 0.0) continue;
    pinned[edge_face[e].first[0]] = pinned[edge_face[e].first[1]] = 1;
  }
  return pinned;
}

// Smallest cosine between d and the normals of the triangles around v.
double visibility(const Wall& w, Index v, const Vec3& d) {
  double vis = 1.0;
  for (Index f : w.vertex_faces[v]) vis = std::min(vis, dot(d, w.face_normal[f]));
  return vis;
}

Vec3 constrain(const Vec3& d, std::span<const Vec3> planes, Index v) {
  Vec3 r = d;
  if (!planes.empty() && dot(planes[v], planes[v]) > 0.0) r -= dot(r, planes[v]) * planes[v];
  const double l = norm(r);
  return l > 0.0 ? unit(r) : r;
}

// Angle-weighted normals, made visible from every triangle, then smoothed.
std::vector<Vec3> directions(const Wall& w, const PrismLayerSpec& spec,
                             std::span<const Vec3> planes, const std::vector<char>& pinned) {
  const auto n = static_cast<Index>(w.x.size());
  std::vector<Vec3> d(w.x.size());
  for (std::size_t t = 0; t < w.tri.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = w.x[w.tri[t][k]];
      const Vec3 a = w.x[w.tri[t][(k + 1) % 3]] - p, b = w.x[w.tri[t][(k + 2) % 3]] - p;
      const double angle = std::acos(std::clamp(dot(a, b) / (norm(a) * norm(b)), -1.0, 1.0));
      d[w.tri[t][k]] += angle * w.face_normal[t];
    }
  }
  std::vector<double> vis0(w.x.size(), 1.0);
  for (Index v = 0; v < n; ++v) {
    if (w.vertex_faces[v].empty()) continue;
    d[v] = constrain(d[v], planes, v);
    // Not visible from some triangle (a saddle or a fold): push the direction towards the normals
    // it does not see, damped by the triangle count, until it sees them all.
    const double damping = 1.0 / static_cast<double>(w.vertex_faces[v].size());
    for (int it = 0; it < 100 && !(visibility(w, v, d[v]) > 0.0); ++it) {
      Vec3 push = d[v];
      for (Index f : w.vertex_faces[v]) {
        const double c = dot(d[v], w.face_normal[f]);
        if (c < 0.05) push += damping * (0.05 - c) * w.face_normal[f];
      }
      d[v] = constrain(push, planes, v);
    }
    vis0[v] = visibility(w, v, d[v]);
    require(norm(d[v]) > 0.5 && vis0[v] > 0.0,
            "no marching direction is visible from every triangle at the wall point " +
                where(w.x[v]) + " (a cusp or a fold of the surface)");
  }
  // Smoothing where the directions turn sharply: a vertex moves towards the mean of its
  // neighbours only while one of them is more than smoothing_angle_deg away, so that a smooth
  // surface keeps its normals and a sharp edge spreads its turn over a few cells.
  const double omega = spec.smoothing_weight;
  const double cos_kink = std::cos(spec.smoothing_angle_deg * std::numbers::pi / 180.0);
  for (int pass = 0; pass < spec.smoothing_passes; ++pass) {
    std::vector<Vec3> next = d;
    for (Index v = 0; v < n; ++v) {
      if (w.neighbours[v].empty() || pinned[v]) continue;
      // Pinned points do not march: their directions take no part.
      Vec3 mean;
      double kink = 1.0;
      int count = 0;
      for (Index u : w.neighbours[v]) {
        if (pinned[u]) continue;
        mean += d[u];
        kink = std::min(kink, dot(d[u], d[v]));
        ++count;
      }
      if (count == 0 || kink >= cos_kink) continue;
      mean *= 1.0 / static_cast<double>(count);
      const Vec3 trial = constrain((1.0 - omega) * d[v] + omega * mean, planes, v);
      if (norm(trial) > 0.5 && visibility(w, v, trial) >= 0.5 * vis0[v]) next[v] = trial;
    }
    d = std::move(next);
  }
  return d;
}

// T_v <= T_u + gradation * |x_u - x_v| over all edges (Dijkstra from the thinnest stacks).
void grade(const Wall& w, double gradation, std::vector<double>& thickness) {
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (Index v = 0; v < static_cast<Index>(thickness.size()); ++v) queue.push({thickness[v], v});
  while (!queue.empty()) {
    const auto [t, v] = queue.top();
    queue.pop();
    if (t > thickness[v]) continue;
    for (Index u : w.neighbours[v]) {
      const double limit = t + gradation * norm(w.x[u] - w.x[v]);
      if (limit < thickness[u]) {
        thickness[u] = limit;
        queue.push({limit, u});
      }
    }
  }
}

// Thickness limits of the edges where the directions converge or turn strongly.
void limit_by_edges(const Wall& w, const std::vector<Vec3>& d, const PrismLayerSpec& spec,
                    const std::vector<char>& pinned, std::vector<double>& thickness) {
  for (const auto& [p, q] : w.edges) {
    if (pinned[p] || pinned[q]) continue;  // the gradation from the pinned zero binds there
    const Vec3 e = w.x[q] - w.x[p];
    const double length = norm(e);
    const Vec3 turn = d[q] - d[p];
    double limit = INFINITY;
    const double shrink = -dot(turn, e) / length;  // rate at which the top edge shortens
    if (shrink > 0.0) limit = spec.concave_limit * length / shrink;
    if (norm(turn) > 0.0) {
      // Converging directions keep the plain limit; diverging ones may fan to fan_length_m.
      const double opening = shrink > 0.0
                                 ? spec.turning_limit * length
                                 : std::max(spec.turning_limit * length, spec.fan_length_m);
      limit = std::min(limit, opening / norm(turn));
    }
    thickness[p] = std::min(thickness[p], limit);
    thickness[q] = std::min(thickness[q], limit);
  }
}

// The cell of layer k over a wall triangle: a prism, or collapsed where points are pinned (the
// triangle rotated so that the pinned points come first; orientation kept). count 0: no cell.
struct LayerCell {
  CellType type = CellType::prism;
  int count = 0;
  std::array<Index, 6> v{};
};

LayerCell layer_cell(const PrismLayers& out, std::array<Index, 3> t, int k) {
  auto pin = [&](Index v) { return out.slot[v] < 0; };
  const int pinned = int{pin(t[0])} + int{pin(t[1])} + int{pin(t[2])};
  LayerCell c;
  if (pinned == 0) {
    c.type = CellType::prism;
    c.count = 6;
    c.v = {out.point_index(t[0], k),     out.point_index(t[1], k),
           out.point_index(t[2], k),     out.point_index(t[0], k + 1),
           out.point_index(t[1], k + 1), out.point_index(t[2], k + 1)};
    return c;
  }
  if (pinned == 3) return c;
  // Rotate: one pinned point first, or the free point last.
  for (int r = 0; r < 3; ++r) {
    const bool ok = pinned == 1 ? pin(t[0]) : !pin(t[2]);
    if (ok) break;
    t = {t[1], t[2], t[0]};
  }
  const Index a = t[0], b = t[1], cc = t[2];
  if (pinned == 1) {
    c.type = CellType::pyramid;
    c.count = 5;
    c.v = {out.point_index(b, k),
           out.point_index(b, k + 1),
           out.point_index(cc, k + 1),
           out.point_index(cc, k),
           a,
           0};
  } else {
    c.type = CellType::tet;
    c.count = 4;
    c.v = {a, b, out.point_index(cc, k), out.point_index(cc, k + 1), 0, 0};
  }
  return c;
}

std::array<Vec3, 6> cell_points(const PrismLayers& out, std::span<const Vec3> wall,
                                const LayerCell& c) {
  std::array<Vec3, 6> x;
  const Index n = out.wall_point_count;
  for (int k = 0; k < c.count; ++k) x[k] = c.v[k] < n ? wall[c.v[k]] : out.points[c.v[k] - n];
  return x;
}

bool cell_valid(const LayerCell& c, std::span<const Vec3> x) {
  if (c.type == CellType::prism && !(prism_min_scaled_jacobian(x) > 0.0)) return false;
  const CellDual dual = compute_cell_dual(c.type, x.first(static_cast<std::size_t>(c.count)));
  for (int k = 0; k < dual.sub_tet_count; ++k)
    if (!(dual.sub_tet_volume[k] > 0.0)) return false;
  return true;
}

void place_points(std::span<const Vec3> wall, const PrismLayerSpec& spec, PrismLayers& out) {
  const Index n = out.wall_point_count, m = out.free_point_count;
  out.points.resize(static_cast<std::size_t>(m) * spec.layers);
  for (Index v = 0; v < n; ++v) {
    if (out.slot[v] < 0) {
      out.first_height[v] = 0.0;
      continue;
    }
    const auto h = layer_heights(out.thickness[v], spec.first_height_m, spec.growth, spec.layers);
    out.first_height[v] = h[0];
    for (int k = 1; k <= spec.layers; ++k)
      out.points[static_cast<std::size_t>(k - 1) * m + out.slot[v]] =
          wall[v] + h[k - 1] * out.direction[v];
  }
}

}  // namespace

double stack_thickness(double first_height, double growth, int layers) {
  double total = 0.0, h = first_height;
  for (int k = 0; k < layers; ++k, h *= growth) total += h;
  return total;
}

std::vector<double> layer_heights(double thickness, double first_height, double growth,
                                  int layers) {
  double g = growth, h1 = first_height;
  if (thickness < stack_thickness(first_height, growth, layers)) {
    if (thickness <= layers * first_height) {
      g = 1.0;
      h1 = thickness / layers;
    } else {  // the growth that reaches `thickness` with h1 kept (the sum rises with g)
      double lo = 1.0, hi = growth;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (stack_thickness(first_height, mid, layers) < thickness ? lo : hi) = mid;
      }
      g = 0.5 * (lo + hi);
    }
  }
  std::vector<double> heights(static_cast<std::size_t>(layers));
  double total = 0.0, h = h1;
  for (int k = 0; k < layers; ++k, h *= g) heights[k] = total += h;
  return heights;
}

double prism_min_scaled_jacobian(std::span<const Vec3> x) {
  // Corner c: its two triangle neighbours (counter-clockwise seen from the top) and its vertical.
  static constexpr std::array<std::array<int, 3>, 6> corners{
      {{1, 2, 3}, {2, 0, 4}, {0, 1, 5}, {5, 4, 0}, {3, 5, 1}, {4, 3, 2}}};
  double smallest = INFINITY;
  for (int c = 0; c < 6; ++c) {
    const Vec3 a = x[corners[c][0]] - x[c], b = x[corners[c][1]] - x[c];
    const Vec3 e = x[corners[c][2]] - x[c];
    const double j = dot(cross(a, b), e) / (norm(a) * norm(b) * norm(e));
    smallest = std::min(smallest, j * (2.0 / std::numbers::sqrt3));
  }
  return smallest;
}

PrismLayers extrude_prism_layers(std::span<const Vec3> wall_points,
                                 std::span<const std::array<Index, 3>> wall_triangles,
                                 const PrismLayerSpec& spec, std::span<const Vec3> plane_normals) {
  check_spec(spec);
  require(!wall_triangles.empty(), "no wall triangles");
  require(plane_normals.empty() || plane_normals.size() == wall_points.size(),
          "plane_normals must be empty or have one entry per wall point");
  const Wall w = make_wall(wall_points, wall_triangles);
  const auto n = static_cast<Index>(wall_points.size());
  const auto nt = static_cast<Index>(wall_triangles.size());
  PrismLayers out;
  out.wall_point_count = n;
  out.layers = spec.layers;
  const std::vector<char> pinned = pinned_points(w, spec.pin_edge_angle_deg);
  out.slot.assign(wall_points.size(), -1);
  for (Index v = 0; v < n; ++v) {
    if (pinned[v]) {
      ++out.pinned_points;
    } else {
      out.slot[v] = out.free_point_count++;
    }
  }
  out.direction = directions(w, spec, plane_normals, pinned);
  out.full_thickness = stack_thickness(spec.first_height_m, spec.growth, spec.layers);
  out.thickness.assign(wall_points.size(), out.full_thickness);
  for (Index v = 0; v < n; ++v)
    if (pinned[v]) out.thickness[v] = 0.0;
  out.first_height.assign(wall_points.size(), 0.0);
  limit_by_edges(w, out.direction, spec, pinned, out.thickness);
  grade(w, spec.gradation, out.thickness);

  std::vector<Index> bad;
  for (int pass = 0;; ++pass) {
    place_points(wall_points, spec, out);
    std::vector<char> flagged(wall_points.size(), 0);
    for (Index t = 0; t < nt; ++t) {
      const auto& tri = wall_triangles[t];
      for (int k = 0; k < spec.layers; ++k) {
        const LayerCell c = layer_cell(out, tri, k);
        if (c.count == 0) break;
        const auto x = cell_points(out, wall_points, c);
        if (cell_valid(c, std::span<const Vec3>(x.data(), 6))) continue;
        for (Index v : tri) flagged[v] = 1;
        break;
      }
    }
    std::vector<Vec3> top(wall_points.size());
    for (Index v = 0; v < n; ++v) top[v] = out.position(wall_points, v, spec.layers);
    for (Index v : detail::crossing_vertices(wall_points, top, wall_triangles)) flagged[v] = 1;
    // A pinned point cannot be thinned: its free neighbours are.
    for (Index v = 0; v < n; ++v)
      if (flagged[v] && pinned[v])
        for (Index f : w.vertex_faces[v])
          for (Index u : wall_triangles[f])
            if (!pinned[u]) flagged[u] = 1;
    bad.clear();
    for (Index v = 0; v < n; ++v)
      if (flagged[v] && !pinned[v]) bad.push_back(v);
    if (bad.empty()) break;
    if (pass == spec.max_repair_passes) {
      throw InputError("prism layers: " + std::to_string(bad.size()) +
                       " wall point(s) still carry an inverted prism or a crossing after " +
                       std::to_string(pass) + " repair passes, first at " +
                       where(wall_points[bad.front()]) +
                       "; lower first_height_m or layers, or refine the wall triangulation there");
    }
    ++out.repair_passes;
    for (Index v : bad) out.thickness[v] *= 0.5;
    grade(w, spec.gradation, out.thickness);
  }

  out.prisms.reserve(static_cast<std::size_t>(nt) * spec.layers);
  out.min_volume = INFINITY;
  out.min_scaled_jacobian = INFINITY;
  for (int k = 0; k < spec.layers; ++k) {
    for (const auto& tri : wall_triangles) {
      const LayerCell c = layer_cell(out, tri, k);
      if (c.count == 0) continue;
      const auto x = cell_points(out, wall_points, c);
      const std::span<const Vec3> xs(x.data(), static_cast<std::size_t>(c.count));
      out.min_volume = std::min(out.min_volume, cell_volume(c.type, xs));
      if (c.type == CellType::prism) {
        out.prisms.push_back(c.v);
        out.min_scaled_jacobian = std::min(out.min_scaled_jacobian, prism_min_scaled_jacobian(x));
      } else if (c.type == CellType::pyramid) {
        out.pyramids.push_back({c.v[0], c.v[1], c.v[2], c.v[3], c.v[4]});
      } else {
        out.tets.push_back({c.v[0], c.v[1], c.v[2], c.v[3]});
      }
    }
  }
  for (const auto& tri : wall_triangles)
    out.top.push_back({out.point_index(tri[0], spec.layers), out.point_index(tri[1], spec.layers),
                       out.point_index(tri[2], spec.layers)});
  for (Index v = 0; v < n; ++v)
    if (!w.vertex_faces[v].empty() && !pinned[v] &&
        out.thickness[v] < out.full_thickness * (1.0 - 1e-12))
      ++out.reduced_points;
  return out;
}

Index append_prism_layers(Mesh& mesh, std::span<const Vec3> wall_points,
                          const PrismLayers& layers) {
  const Index offset = mesh.point_count();
  for (const Vec3& p : wall_points) mesh.add_point(p);
  for (const Vec3& p : layers.points) mesh.add_point(p);
  auto add = [&](CellType type, std::span<const Index> cell) {
    std::array<Index, 6> v{};
    for (std::size_t k = 0; k < cell.size(); ++k) v[k] = cell[k] + offset;
    mesh.add_cell(type, std::span<const Index>(v.data(), cell.size()));
  };
  for (const auto& c : layers.prisms) add(CellType::prism, c);
  for (const auto& c : layers.pyramids) add(CellType::pyramid, c);
  for (const auto& c : layers.tets) add(CellType::tet, c);
  return offset;
}

WallSpacingEstimate estimate_wall_spacing(double y_plus, double reynolds, double length_m) {
  require(y_plus > 0.0 && reynolds > 0.0 && length_m > 0.0,
          "y+, Reynolds number and length must be positive");
  WallSpacingEstimate e;
  const double re7 = std::pow(reynolds, 1.0 / 7.0);
  e.skin_friction = 0.027 / re7;
  e.friction_velocity_ratio = std::sqrt(0.5 * e.skin_friction);
  e.first_height_m = y_plus * length_m / (reynolds * e.friction_velocity_ratio);
  e.thickness_m = 0.16 * length_m / re7;
  return e;
}

int layers_to_cover(double first_height_m, double growth, double thickness_m,
                    double max_layer_height_m) {
  require(first_height_m > 0.0 && growth >= 1.0 && thickness_m > 0.0 && max_layer_height_m > 0.0,
          "layers_to_cover: heights must be positive and growth >= 1");
  int n = 1;
  double total = first_height_m, h = first_height_m;
  while (total < thickness_m && h * growth <= max_layer_height_m && n < 1000) {
    h *= growth;
    total += h;
    ++n;
  }
  return n;
}

}  // namespace mtsflow::mesh
