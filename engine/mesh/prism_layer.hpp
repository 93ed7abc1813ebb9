#pragma once
// Prism boundary layers extruded from a triangulated wall (no mesh generator involved): every
// unpinned wall vertex marches along one smoothed direction, every wall triangle becomes a stack of
// `layers` prisms, and the top of the stack is a triangulated surface that a tetrahedral mesher
// can take as its inner boundary (docs/geometry.md, "Prism boundary layers").
//
// Algorithm: points on sharp convex edges (a closed trailing edge) pinned to the wall, the cells
// over their triangles collapsed into pyramids and tetrahedra; angle-weighted vertex normals,
// Laplacian smoothing of the directions where they turn sharply (keeping every direction visible
// from all its triangles), projection into a plane at constrained vertices (a symmetry plane),
// layer heights h1 g^k, local thickness reduction where directions converge (concave edges) or
// fan out strongly (convex edges and small radii), a gradation limit on the thickness, and checks
// that repair by halving the thickness locally: every cell positive (the prisms' corner
// Jacobians and the median-dual decomposition of engine/mesh/quality.cpp), no crossing between
// the top surface, the wall and the marching rays.
#include <array>
#include <span>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

struct PrismLayerSpec {
  double first_height_m = 1e-3;  ///< h1, the first layer's height along the marching direction
  double growth = 1.2;           ///< g >= 1: layer k (0-based) is h1 g^k high
  int layers = 10;
  int smoothing_passes = 10;      ///< Laplacian passes over the marching directions
  double smoothing_weight = 0.5;  ///< relaxation of one pass, in (0, 1]
  /// A vertex is smoothed only while its direction and a neighbour's differ by more than this.
  double smoothing_angle_deg = 10.0;
  /// Concave edges: the top edge keeps at least (1 - concave_limit) of the wall edge's length.
  double concave_limit = 0.5;
  /// Every edge: thickness <= turning_limit * edge length / |d_u - d_v| (d the unit directions);
  /// it binds where the directions fan out, at sharp convex edges (a closed trailing edge) and
  /// round small radii: a top edge is at most (1 + turning_limit) times its wall edge.
  double turning_limit = 1.0;
  /// Convex fans may open further: thickness <= max(turning_limit * edge length, fan_length_m)
  /// / |d_u - d_v|, so that round a leading edge resolved by short wall edges the top edges
  /// may grow to about fan_length_m (0: no allowance).
  double fan_length_m = 0.0;
  /// Thickness changes at most by gradation * edge length from one vertex to the next.
  double gradation = 0.5;
  int max_repair_passes = 30;  ///< passes of "check, halve the thickness where it fails"
  /// Sharp convex edges: a wall edge whose two triangles' normals turn by more than this (a
  /// closed trailing edge: 180 deg minus the wedge angle; on the AGARD wing's coarse wall also
  /// the leading edge, 130 to 150 deg, and the flat tip's edges, 70 to 100 deg) pins its two
  /// points to the wall (no stack: the cells over their triangles collapse into pyramids and
  /// tetrahedra). A single marching direction there would see both faces at less than 90 deg
  /// minus half the turn, and the points marching along it make a duct of median-dual cells
  /// along the edge in which the discrete flow runs away (docs/validation/rans-wing.md). 180
  /// turns pinning off.
  double pin_edge_angle_deg = 60.0;
};

/// Layers of prisms over the wall. Point numbering: point_index(v, k) is wall point v lifted to
/// layer k (k = 0 is the wall point itself, k = layers the top surface); a pinned point is its
/// own wall point on every layer.
struct PrismLayers {
  Index wall_point_count = 0;
  int layers = 0;
  /// Lifted points of the free (unpinned) wall points, layer after layer:
  /// points[(k - 1) * free_point_count + slot[v]] is point_index(v, k).
  std::vector<Vec3> points;
  std::vector<Index> slot;  ///< per wall point: its rank among the free points, -1 if pinned
  Index free_point_count = 0;
  Index pinned_points =
      0;  ///< wall points on sharp convex edges (PrismLayerSpec::pin_edge_angle_deg)
  /// (a, b, c, a', b', c') over wall triangle (a, b, c) in Gmsh's prism order (positive volume),
  /// over the triangles without a pinned point, layer after layer.
  std::vector<std::array<Index, 6>> prisms;
  /// Collapsed prisms, layer after layer: over a triangle (a, b, c) with a pinned, the pyramid
  /// (b_k, b_k+1, c_k+1, c_k, a) (Gmsh's order, base then apex); with a and b pinned, the
  /// tetrahedron (a, b, c_k, c_k+1). A triangle with three pinned points has no cells.
  std::vector<std::array<Index, 5>> pyramids;
  std::vector<std::array<Index, 4>> tets;
  std::vector<std::array<Index, 3>> top;  ///< top triangles, oriented like the wall's
  std::vector<Vec3> direction;            ///< unit marching direction of each wall point
  std::vector<double> thickness;          ///< total height of each wall point's stack
  std::vector<double> first_height;       ///< first layer's height at each wall point
  Index reduced_points = 0;  ///< wall points whose stack is thinner than the full thickness
  int repair_passes = 0;     ///< check-and-halve passes that found something to repair
  double full_thickness = 0.0;
  double min_volume = 0.0;           ///< smallest cell volume (prisms and collapsed cells)
  double min_scaled_jacobian = 0.0;  ///< smallest prism corner scaled Jacobian (1: right prism)

  Index point_index(Index v, int k) const {
    return k == 0 || slot[v] < 0 ? v : wall_point_count + (k - 1) * free_point_count + slot[v];
  }
  /// Position of point_index(v, k) given the wall points.
  Vec3 position(std::span<const Vec3> wall, Index v, int k) const {
    return k == 0 || slot[v] < 0 ? wall[v] : points[point_index(v, k) - wall_point_count];
  }
};

/// Extrudes `layers` prisms from the wall triangles (right-hand normal pointing into the fluid).
/// plane_normals: empty, or one per wall point: a unit normal of a plane that the point's
/// direction must lie in (zero vector: free), e.g. (0, 1, 0) on a symmetry plane y = 0.
/// InputError: bad parameters, a degenerate triangle, a vertex with no direction visible from all
/// its triangles, or prisms / crossings left after max_repair_passes (the message says where).
PrismLayers extrude_prism_layers(std::span<const Vec3> wall_points,
                                 std::span<const std::array<Index, 3>> wall_triangles,
                                 const PrismLayerSpec& spec,
                                 std::span<const Vec3> plane_normals = {});

/// Adds the wall points, the lifted points, the prisms and the collapsed cells to `mesh` (no
/// boundary faces); returns
/// the mesh index of wall point 0, so that point_index(v, k) + that offset is the mesh point.
Index append_prism_layers(Mesh& mesh, std::span<const Vec3> wall_points, const PrismLayers& layers);

/// Cumulative heights H_1 ... H_layers of a stack of total thickness T: h1 g^k while
/// T >= the full thickness; below it the growth is lowered (h1 kept) until g = 1, then the
/// layers are uniform (T / layers).
std::vector<double> layer_heights(double thickness, double first_height, double growth, int layers);

/// Total thickness h1 (g^n - 1) / (g - 1) of n layers (n h1 for g = 1).
double stack_thickness(double first_height, double growth, int layers);

/// Scaled Jacobian of a prism's six corners, the smallest, normalised so that a right prism on
/// an equilateral triangle gives 1 (negative: inverted corner). x in Gmsh's prism order.
double prism_min_scaled_jacobian(std::span<const Vec3> x);

/// Flat-plate turbulent estimates for the wall spacing at a target y+ (White, Viscous Fluid Flow,
/// eq. 6-70 and 6-72): Cf = 0.027 Re_x^(-1/7), u_tau / U = sqrt(Cf / 2),
/// y1 = y+ x / (Re_x sqrt(Cf / 2)), delta = 0.16 x Re_x^(-1/7).
struct WallSpacingEstimate {
  double skin_friction = 0.0;
  double friction_velocity_ratio = 0.0;  ///< u_tau / U
  double first_height_m = 0.0;
  double thickness_m = 0.0;  ///< boundary-layer thickness delta at x
};
WallSpacingEstimate estimate_wall_spacing(double y_plus, double reynolds, double length_m);

/// Layers of growth g from h1 needed to reach `thickness_m`, at most until a layer's height
/// reaches max_layer_height_m (the local tetrahedron size); at least 1.
int layers_to_cover(double first_height_m, double growth, double thickness_m,
                    double max_layer_height_m);

}  // namespace mtsflow::mesh
