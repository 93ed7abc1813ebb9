#pragma once
// The box cases of the flow-solver tests (test_flow_solver.cpp, test_sgs.cpp): a perturbed mixed
// box 2 x 1 x 1 m with chosen boundary kinds, the deviation of a state from the free stream, and
// a smooth density and pressure bump on the free stream.
#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/flow/flow_geometry.hpp"
#include "engine/flow/gas.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/median_dual.hpp"
#include "engine/mesh/topology.hpp"

namespace mtsflow::flow::test {

struct Box {
  mesh::Mesh mesh;
  mesh::MedianDual dual;
  FlowGeometry geometry;
};

/// A perturbed mixed box 2 x 1 x 1 m; markers ymin/ymax as `sides`, zmin as `floor`, the rest
/// far field; cell_pieces: the dual carries its cell pieces (the SST equations' element-based
/// diffusion).
inline std::unique_ptr<Box> make_box(BoundaryKind sides, BoundaryKind floor, int n = 6,
                                     mesh::BoxPattern pattern = mesh::BoxPattern::mixed,
                                     bool cell_pieces = false) {
  auto b = std::make_unique<Box>();
  mesh::BoxSpec s;
  s.max_m = {2.0, 1.0, 1.0};
  s.cells = {2 * n, n, n};
  s.pattern = pattern;
  s.perturbation = 0.15;
  b->mesh = mesh::make_box_mesh(s);
  mesh::prepare_boundary(b->mesh, "box");
  b->dual = mesh::build_median_dual(b->mesh, cell_pieces);
  b->geometry = make_flow_geometry(b->mesh.points(), b->dual, [&](const std::string& m) {
    if (m == "ymin" || m == "ymax") return sides;
    if (m == "zmin") return floor;
    return BoundaryKind::farfield;
  });
  return b;
}

/// A unit box of n x n x levels blocks (`pattern`, unperturbed) whose z levels grow
/// geometrically from `first_height_m` by `growth` until their spacing reaches the horizontal
/// one, 1 / n, and stay at that spacing above: a boundary-layer grid over the floor z = 0
/// (aspect ratio n first_height_m : 1 at the wall). Markers as in make_box.
inline std::unique_ptr<Box> make_stretched_box(BoundaryKind sides, BoundaryKind floor, int n,
                                               int levels, double first_height_m, double growth,
                                               mesh::BoxPattern pattern = mesh::BoxPattern::prism) {
  auto b = std::make_unique<Box>();
  mesh::BoxSpec s;
  s.cells = {n, n, levels};
  s.pattern = pattern;
  b->mesh = mesh::make_box_mesh(s);
  std::vector<double> z{0.0};
  for (double dz = first_height_m; static_cast<int>(z.size()) <= levels; dz *= growth)
    z.push_back(z.back() + std::min(dz, 1.0 / n));
  for (Vec3& x : b->mesh.points()) x.z = z[static_cast<std::size_t>(std::lround(x.z * levels))];
  mesh::prepare_boundary(b->mesh, "stretched box");
  b->dual = mesh::build_median_dual(b->mesh);
  b->geometry = make_flow_geometry(b->mesh.points(), b->dual, [&](const std::string& m) {
    if (m == "ymin" || m == "ymax") return sides;
    if (m == "zmin") return floor;
    return BoundaryKind::farfield;
  });
  return b;
}

/// Largest deviation from the free stream f, per component relative to rho, |u| and p.
inline double max_deviation(std::span<const State5> w, const Prim& f) {
  const State5 ref = to_array(f);
  const double scale[5] = {f.rho, norm(f.u), norm(f.u), norm(f.u), f.p};
  double m = 0.0;
  for (const State5& x : w)
    for (std::size_t q = 0; q < 5; ++q) m = std::max(m, std::abs(x[q] - ref[q]) / scale[q]);
  return m;
}

/// The distance to the box's floor z = 0 (which spans the box: exact for every point above it).
inline std::vector<double> floor_distance(const Box& box) {
  std::vector<double> d;
  for (const Vec3& x : box.mesh.points()) d.push_back(x.z);
  return d;
}

/// The free stream with a smooth density and pressure bump in the middle of the box.
inline std::vector<State5> perturbed(const Box& b, const Prim& inf) {
  std::vector<State5> w(b.mesh.points().size());
  for (std::size_t v = 0; v < w.size(); ++v) {
    const Vec3 d = b.mesh.points()[v] - Vec3{1.0, 0.5, 0.5};
    const double bump = 0.2 * std::exp(-dot(d, d) / 0.02);
    w[v] = to_array(Prim{inf.rho * (1.0 + bump), inf.u, inf.p * (1.0 + bump)});
  }
  return w;
}

}  // namespace mtsflow::flow::test
