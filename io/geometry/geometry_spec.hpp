#pragma once
// Parameters of the reference case's geometry (AGARD 445.6 carrier wing and a delta-wing store)
// and of its grids. CFD frame: x streamwise (aft), y spanwise along the right wing from the
// symmetry plane y = 0, z up; the wing's root leading edge is the origin. Defaults are the
// mission's reference case (docs/geometry.md explains the store's position).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/vec3.hpp"
#include "engine/structure/agard445.hpp"

namespace mtsflow::geometry {

static_assert(structure::agard445::planform.root_leading_edge_x_m == 0.0,
              "WingSpec puts the root leading edge at the origin");

/// Straight-tapered half wing with one symmetric section (no twist, no dihedral): flat tip,
/// closed (sharp) trailing edge, root section in the symmetry plane, root leading edge at the
/// origin. Defaults: the AGARD 445.6 planform of the engine (structure::agard445::planform).
struct WingSpec {
  double root_chord_m = structure::agard445::planform.root_chord_m;
  double tip_chord_m = structure::agard445::planform.tip_chord_m;
  double semi_span_m = structure::agard445::planform.semi_span_m;
  double tip_leading_edge_x_m = structure::agard445::planform.tip_leading_edge_x_m;
  /// Half-thickness table (x/c and z/c in percent, '#' comments, one header line); relative
  /// paths are taken from the current directory.
  std::filesystem::path section_file = "data/agard445/naca65a004_half_thickness.csv";
};

/// Store: body of revolution (tangent-ogive nose, cylinder, conical boat-tail closed by a flat
/// base) with a thin flat-plate delta wing in the body's x-y plane whose trailing edge lies in
/// the base plane. Body frame: x from the nose (origin) to the tail, z "up" (the delta wing lies
/// in z = 0). The body frame is placed in the CFD frame by nose_position_m and the rotation
/// R = Rz(yaw) Ry(pitch) Rx(roll) (all zero: body axes = CFD axes; positive pitch is nose-up).
struct StoreSpec {
  double length_m = 0.800;
  double diameter_m = 0.060;
  double nose_length_m = 0.180;         ///< tangent ogive (fineness 3)
  double tail_length_m = 0.060;         ///< boat-tail cone ending at the base
  double tail_base_diameter_m = 0.040;  ///< flat base disk
  double wing_span_m = 0.364;           ///< tip to tip
  double wing_sweep_deg = 70.0;         ///< leading-edge sweep
  double wing_thickness_m = 0.005;      ///< flat plate, square edges
  double centre_of_mass_from_nose_m = 0.300;
  Vec3 nose_position_m{0.20, 0.381, -0.10};
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
};

/// Refinement region of the background grid along the store's fall path: the store's bounding
/// box grown by margin_m (sides, front, top), by aft_m + margin_m aft, and reaching depth_m below
/// the wing's mid-plane (clipped at the symmetry plane).
struct FallPathSpec {
  double depth_m = 5.0;
  double aft_m = 0.5;
  double margin_m = 0.4;
};

/// Prism boundary layer on the walls (the wing in the background and wing_alone grids, the store
/// in the store and store_alone grids), tetrahedra outside (docs/geometry.md, "Prism boundary
/// layers"). reference_boundary_layer() gives the layers for y+ ~ 1 at the reference Reynolds
/// number.
struct BoundaryLayerSpec {
  double first_cell_height_m = 8.4e-6;  ///< along the marching direction
  double growth = 1.2;                  ///< layer k (0-based) is first_cell_height_m growth^k high
  int layers = 31;
};

struct ReferenceGeometry {
  WingSpec wing;
  StoreSpec store;
  FallPathSpec fall_path;
  /// Where the store's weight acts on the wing before release; default: on the wing mid-surface
  /// (z = 0) above the store's centre of mass.
  std::optional<Vec3> attachment_point_m;
  /// Far-field distance of the background and store-alone grids, in wing root chords.
  double farfield_root_chords = 10.0;
  /// Gap between the store's bounding box and the near-body grid's outer box, in store lengths.
  double store_grid_gap_lengths = 0.5;
  /// Prism layers on the walls; none (all-tetrahedral grids) by default.
  std::optional<BoundaryLayerSpec> boundary_layer;
};

/// Grid resolution levels; the target totals (background + store) are about 5e4, 3e5 and 1.5e6
/// vertices.
enum class MeshLevel { coarse, medium, fine };

/// background: wing in the half-space box, refined along the fall path (store not cut out).
/// store: near-body grid from the store to the overset box. wing_alone: background without the
/// fall-path refinement. store_alone: the store in a far-field box (no wing), body-fitted.
enum class GridKind { background, store, wing_alone, store_alone };

/// Reference flow of the case (Mach 0.7): Reynolds number on the wing's root chord.
inline constexpr double reference_reynolds_number = 1.58e6;

/// Layers for a target y+ at `reynolds` on the wing's root chord (flat-plate estimate of
/// engine/mesh/prism_layer.hpp: first height from Cf = 0.027 Re^(-1/7), enough layers of `growth`
/// to hold the boundary layer delta = 0.16 c Re^(-1/7), but no layer higher than the level's
/// finest wall size, the tetrahedra there).
BoundaryLayerSpec reference_boundary_layer(const ReferenceGeometry& geometry, MeshLevel level,
                                           double y_plus = 1.0,
                                           double reynolds = reference_reynolds_number,
                                           double growth = 1.2);

std::string_view level_name(MeshLevel level);
/// InputError naming `key` unless `name` is coarse, medium or fine.
MeshLevel parse_mesh_level(std::string_view name, std::string_view key = "level");
std::string_view grid_name(GridKind kind);

/// InputError naming the parameter at fault: non-positive or non-finite sizes, sweep out of
/// range, a store that does not fit its own parts (nose + tail longer than the body, delta wing
/// apex on the nose, ...), a store crossing the symmetry plane or intersecting the wing, an
/// attachment point off the wing, a bad section table.
void validate(const ReferenceGeometry& geometry);

}  // namespace mtsflow::geometry
