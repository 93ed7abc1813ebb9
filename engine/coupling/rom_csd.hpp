#pragma once
// ROM/CSD time marching at the ROM step ts (the inner loop of the MTS scheme, paper section 2.1):
// the modal structure M xi'' + G xi' + K xi = Q (SILMS, engine/structure/silms.hpp) driven by the
// ARX forces, sub-cycled from a frozen CFD state with the correction
//   f_a(t) = f_ARX(xi history; t) + [f_CFD(t_k) - f_ARX(t_k)],
// the bracket evaluated when a CFD solve delivers f_CFD at t_k and frozen until the next one, so
// that the static loads and store interference seen by CFD are kept while the ROM supplies the
// unsteady response to the elastic motion. The ROM's forces are scaled by q / q_train
// (force_scale), the correction is not (CFD runs at the actual q):
//   Q = force_scale f_ARX + [f_CFD(t_k) - force_scale f_ARX(t_k)] + external.
// At each step the ARX output f_ARX(k) uses xi(k) (B_0 acts instantly) and the histories.
#include <Eigen/Dense>

#include "engine/rom/arx.hpp"
#include "engine/structure/silms.hpp"

namespace mtsflow::coupling {

class RomCsdMarcher {
 public:
  /// Throws InputError when ts differs from the ROM's by more than 1e-9 relative, or when the
  /// ROM's input/output counts differ from the structure's mode count.
  RomCsdMarcher(const structure::ModalModel& structure, rom::ArxModel rom, double time_step_s,
                double force_scale = 1.0);

  /// Restarts at (xi, xi_dot, t) with ARX histories at the static equilibrium of the current xi
  /// (past xi = xi, past f_ARX = its steady value) and a zero correction.
  void reset(const Eigen::VectorXd& xi, const Eigen::VectorXd& xi_dot, double time_s = 0.0);

  /// A CFD solve at the current time t_k delivered f_CFD: correction = f_CFD - f_ARX(t_k).
  void set_cfd_force(const Eigen::VectorXd& f_cfd);
  /// Extra generalized force added to Q (e.g. the store load), frozen until changed.
  void set_external_force(const Eigen::VectorXd& q_external) { external_ = q_external; }

  /// Advances `steps` ROM steps ts.
  void advance(long steps);

  /// force_scale * f_ARX at the current time from the current xi and histories.
  Eigen::VectorXd arx_force() const;
  /// f_a = f_ARX + correction at the current time.
  Eigen::VectorXd aerodynamic_force() const { return arx_force() + correction_; }
  const Eigen::VectorXd& correction() const { return correction_; }
  const structure::SilmsIntegrator& structure() const { return silms_; }

 private:
  rom::ArxModel rom_;
  double force_scale_;
  structure::SilmsIntegrator silms_;
  Eigen::MatrixXd y_past_;  // row i-1 = f_ARX(k-i), i = 1..na
  Eigen::MatrixXd u_past_;  // row i = xi(k-i), i = 0..nb-1 (row 0 refreshed from xi(k))
  Eigen::VectorXd correction_, external_;
};

}  // namespace mtsflow::coupling
