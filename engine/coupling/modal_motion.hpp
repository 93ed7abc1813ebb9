#pragma once
// A grid deformed by the modes of an elastic structure: each vertex moves by
//   x = x0 + sum_i xi_i D_i(x0),
// with one displacement field D_i per mode computed once on the volume grid. The provisional
// field (until the production deformation of the aeroelastic wing replaces it) carries the
// plate-spline mode shape Phi_i(x, y) = (0, 0, dz_i(x, y)) of the structure into the volume and
// fades it with the distance d to the moving wall,
//   D_i(x) = Phi_i(x, y) b(d / R),   b(r) = 1 - 3 r^2 + 2 r^3 (r < 1),  b = 0 (r >= 1),
// so that wall vertices (d = 0) move exactly by Phi xi, the grid is still beyond the radius R
// (the far field), and a symmetry plane y = 0 keeps its plane (the modes move points along z).
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/coupling/motion_source.hpp"
#include "engine/structure/modal_model.hpp"

namespace mtsflow::coupling {

/// The blending b(r) of the provisional deformation.
double modal_blend(double r);

/// D_i at every point (mode-major: fields[i][v]), from the shapes fitted by the plate spline,
/// the distance of each point to the moving wall and the radius R (> 0). `key` names the mode
/// data in errors.
std::vector<std::vector<Vec3>> modal_deformation_fields(const structure::ModeShapes& shapes,
                                                        std::span<const Vec3> points_m,
                                                        std::span<const double> wall_distance_m,
                                                        double radius_m, const std::string& key);

/// The deforming source of a grid following modal coordinates; `xi` reports the structure's
/// current coordinates (at the time of the motion).
std::unique_ptr<MotionSource> modal_motion_source(std::vector<std::vector<Vec3>> fields,
                                                  std::function<const Eigen::VectorXd&()> xi);

}  // namespace mtsflow::coupling
