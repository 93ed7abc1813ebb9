#pragma once
// Plain geometry of the wing and store (no Gmsh): planform lines, the store's placement in the
// CFD frame, its profile and its exact wetted area and volume.
#include <array>
#include <vector>

#include "engine/core/vec3.hpp"
#include "io/geometry/geometry_spec.hpp"

namespace mtsflow::geometry {

// --- wing ---------------------------------------------------------------------------------------
double wing_leading_edge_x_m(const WingSpec& wing, double y_m);
double wing_chord_m(const WingSpec& wing, double y_m);
double wing_planform_area_m2(const WingSpec& wing);
/// Sweep angles [deg] of the leading edge and of the quarter-chord line.
double wing_leading_edge_sweep_deg(const WingSpec& wing);
double wing_quarter_chord_sweep_deg(const WingSpec& wing);

// --- store --------------------------------------------------------------------------------------
/// Rotation from the store's body frame to the CFD frame, R = Rz(yaw) Ry(pitch) Rx(roll), rows.
using Rotation = std::array<Vec3, 3>;
Rotation store_rotation(const StoreSpec& store);
Vec3 rotate(const Rotation& r, const Vec3& v);
Vec3 rotate_back(const Rotation& r, const Vec3& v);  ///< R^T v

/// Where the store is: every point in the CFD frame.
struct StorePlacement {
  Vec3 nose_m;
  Vec3 centre_of_mass_m;
  Vec3 axis;  ///< unit vector from nose to tail
  Rotation rotation;
};
StorePlacement store_placement(const StoreSpec& store);
/// Body-frame point -> CFD frame.
Vec3 store_to_cfd(const StorePlacement& p, const Vec3& body_m);

/// Body radius at body-frame station x (0 at the nose, tail_base_diameter/2 at x = length).
double store_radius_m(const StoreSpec& store, double x_m);
/// Body-frame x of the delta wing's apex (its root chord ends at the base, x = length).
double store_wing_apex_x_m(const StoreSpec& store);
/// Half span of the delta wing at body-frame station x (0 ahead of the apex).
double store_wing_half_span_m(const StoreSpec& store, double x_m);

/// Body-frame points spread over the store's surface (body circles, delta wing outline), for
/// bounding boxes and clearance checks.
std::vector<Vec3> store_sample_points(const StoreSpec& store);

/// Exact wetted area and volume of the store (body of revolution fused with the flat-plate
/// delta wing), from the closed-form integrands of docs/geometry.md integrated by composite
/// Simpson rules fine enough for 1e-8 relative accuracy.
struct StoreMeasures {
  double wetted_area_m2 = 0.0;
  double volume_m3 = 0.0;
};
StoreMeasures store_measures(const StoreSpec& store);

}  // namespace mtsflow::geometry
