#pragma once
// Aeroelastic eigen-analysis of structure + ROM versus dynamic pressure (flutter).
// Structure (Eq. 6, corrected): x_s = [xi; xi'], x_s' = A_s x_s + B_s Q. ROM (Eq. 12, f_a0
// dropped: it only shifts the equilibrium): x_a' = A_a x_a + B_a xi, f_a = C_a x_a + D_a xi,
// trained at q_train and scaled with lambda = q / q_train (fixed Mach, forces proportional to q):
//   [x_s; x_a]' = [[A_s + lambda B_s D_a S, lambda B_s C_a], [B_a S, A_a]] [x_s; x_a],
//   S = [I 0] (xi = S x_s).
// Flutter point: the first q on the scan grid where the largest real part of the eigenvalues
// becomes positive (> growth_tolerance |s|), refined by bisection.
#include <Eigen/Dense>
#include <vector>

#include "engine/rom/arx_state_space.hpp"
#include "engine/structure/modal_model.hpp"

namespace mtsflow::coupling {

/// The coupled continuous state matrix at dynamic pressure q (ROM must be continuous, with as
/// many inputs/outputs as the structure has modes; InputError otherwise).
Eigen::MatrixXd aeroelastic_matrix(const structure::ModalModel& structure,
                                   const rom::RomStateSpace& rom, double q_train_pa, double q_pa);

struct FlutterOptions {
  double q_min_pa = 0.0;
  double q_max_pa = 1e5;
  int scan_points = 200;             ///< uniform grid on [q_min, q_max]
  double relative_tolerance = 1e-8;  ///< bisection stops at (q_hi - q_lo) <= tol q_hi
  double growth_tolerance = 1e-9;    ///< Re s > tol |s| counts as unstable
};

struct FlutterCurvePoint {
  double q_pa = 0.0;
  std::vector<rom::Pole> poles;  ///< continuous poles (frequency, damping), by frequency
};

struct FlutterResult {
  bool found = false;
  double q_pa = 0.0;                     ///< flutter dynamic pressure
  double frequency_hz = 0.0;             ///< |Im s| / 2 pi of the critical pole at flutter
  std::vector<FlutterCurvePoint> curve;  ///< the scan (damping/frequency curves)
};

FlutterResult find_flutter(const structure::ModalModel& structure, const rom::RomStateSpace& rom,
                           double q_train_pa, const FlutterOptions& options = {});

/// Flutter speed index V_f / (b_s omega_alpha sqrt(mu)), V_f = sqrt(2 q_f / rho).
double flutter_speed_index(double q_flutter_pa, double density_kg_m3, double semi_chord_m,
                           double omega_alpha_rad_s, double mass_ratio);

}  // namespace mtsflow::coupling
