#pragma once
// Integrated pressure force and moment on boundary markers (CFD axes: x aft, y right wing, z up):
//   F = sum_i (p_i - p_inf) S_b,i,   M = sum_i (x_i - x_ref) x (p_i - p_inf) S_b,i,
// over the marker's vertices with their outward (out of the fluid, into the body) area shares
// S_b,i, so F is the force of the fluid on the body. p_inf is subtracted so that an open surface
// (a half wing on a symmetry plane) gives the same force as the closed body would.
// Coefficients with q_inf S_ref (and L_ref for moments): lift along (-sin a, 0, cos a), drag along
// the free-stream direction, side force along y; C_m = M_y / (q S L), positive nose-up (about +y:
// the nose at -x rises).
#include <span>

#include "engine/flow/gas.hpp"
#include "engine/mesh/median_dual.hpp"

namespace mtsflow::flow {

struct Loads {
  Vec3 force_n;
  Vec3 moment_n_m;
};

Loads pressure_loads(const mesh::BoundaryMetrics& marker, std::span<const Vec3> points,
                     std::span<const State5> w, double p_inf, const Vec3& moment_centre_m);

struct Coefficients {
  double lift = 0.0, drag = 0.0, side = 0.0, pitch = 0.0;
};

/// alpha, beta in degrees; q_inf the free-stream dynamic pressure.
Coefficients coefficients(const Loads& loads, double q_inf, double area_m2, double length_m,
                          double alpha_deg, double beta_deg);

}  // namespace mtsflow::flow
