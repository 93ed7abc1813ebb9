#pragma once
// State-space forms of the ARX model (paper Eq. 11-12).
//
// Eq. 11, exactly as printed: x_a(k) = [f~(k-1); ..; f~(k-na); xi(k-1); ..; xi(k-nb+1)] with
// f~ = f_a - f_a0 (the forces about the static term, so that the printed state equation without
// f_a0 holds), x_b(k) = xi(k):
//   x_a(k+1) = A~ x_a(k) + B~ xi(k),  f_a(k) = C~ x_a(k) + D~ xi(k) + f_a0,
//   A~ = [C~; shift of the f blocks; 0 (the xi(k) block row); shift of the xi blocks],
//   B~ = [B_0; 0..0; I; 0..0] (I in the xi(k) block row), C~ = [A_1..A_na B_1..B_{nb-1}],
//   D~ = B_0.  Dimension na*ny + (nb-1)*nu.
// Its xi-delay blocks are nilpotent (eigenvalue 0 of multiplicity (nb-1) nu for nb >= 2), so the
// matrix logarithm does not exist for it. The continuous form Eq. 12 is therefore built from an
// equivalent realization without pure delays, the observer form (needs nb - 1 <= na):
//   x(k+1) = A_o x(k) + B_o xi(k), f_a(k) = x_1(k) + B_0 xi(k) + f_a0,
//   A_o = [[A_1, I, 0..], [A_2, 0, I, ..], .., [A_na, 0, .., 0]],  B_o,i = B_i + A_i B_0,
// (B_i = 0 for i >= nb) of dimension na*ny, with the poles of Eq. 10.
// Discrete <-> continuous under zero-order hold of xi over a step ts:
//   expm([A_c B_c; 0 0] ts) = [A_d B_d; 0 I]  <=>  [A_c B_c; 0 0] = logm([A_d B_d; 0 I]) / ts,
// C and D unchanged. The principal logarithm exists and is real iff A_d has no eigenvalue on the
// closed negative real axis; continuous_from_discrete refuses (RunError) otherwise.
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "engine/rom/arx.hpp"

namespace mtsflow::rom {

struct RomStateSpace {
  Eigen::MatrixXd a, b, c, d;  ///< x' = a x + b xi (or x(k+1) = ...), f_a = c x + d xi + f_a0
  Eigen::VectorXd f_a0;        ///< static force (Eq. 11-12)
  double time_step_s = 0.0;    ///< ts of the discrete form (also kept on the continuous one)
  bool continuous = false;
};

/// Eq. 11 as printed (state ordering above). f_a0 = static_force(model).
RomStateSpace discrete_state_space(const ArxModel& model);

/// Observer-form realization (needs nb - 1 <= na, else InputError naming the orders).
RomStateSpace observer_state_space(const ArxModel& model);

/// d2c by the matrix logarithm of the augmented matrix (zero-order hold). RunError where A_d has
/// an eigenvalue on the closed negative real axis (|lambda| <= tol, or real part < 0 with
/// |imag| <= tol |lambda|), naming that eigenvalue.
RomStateSpace continuous_from_discrete(const RomStateSpace& discrete, double tol = 1e-12);

/// c2d by the matrix exponential of the augmented matrix (zero-order hold) at step ts.
RomStateSpace discrete_from_continuous(const RomStateSpace& continuous, double time_step_s);

/// Eq. 12 for an ARX model: continuous_from_discrete(observer_state_space(model)).
RomStateSpace continuous_state_space(const ArxModel& model);

/// One pole of a state matrix as frequency and damping: s = log(z)/ts for a discrete matrix,
/// f = |Im s| / 2 pi, zeta = -Re s / |s|.
struct Pole {
  std::complex<double> value;  ///< eigenvalue of the matrix (z or s)
  std::complex<double> s;      ///< continuous pole
  double frequency_hz = 0.0;
  double damping_ratio = 0.0;
};

struct StabilityReport {
  double spectral_radius = 0.0;    ///< max |eigenvalue|
  double spectral_abscissa = 0.0;  ///< max Re s of the continuous poles
  bool stable = false;             ///< radius < 1 (discrete) / abscissa < 0 (continuous)
  std::vector<Pole> poles;         ///< sorted by frequency
};
StabilityReport stability_report(const RomStateSpace& system);

/// Response f_a(k) of a discrete state space from x_a(0) = x0 (zero if empty) to xi(k).
Eigen::MatrixXd simulate_state_space(const RomStateSpace& discrete, const Eigen::MatrixXd& u,
                                     const Eigen::VectorXd& x0 = {});

}  // namespace mtsflow::rom
