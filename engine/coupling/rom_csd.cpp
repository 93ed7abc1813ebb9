#include "engine/coupling/rom_csd.hpp"

#include <cmath>
#include <utility>

#include "engine/core/error.hpp"

namespace mtsflow::coupling {

RomCsdMarcher::RomCsdMarcher(const structure::ModalModel& structure, rom::ArxModel rom,
                             double time_step_s, double force_scale)
    : rom_(std::move(rom)), force_scale_(force_scale), silms_(structure, time_step_s) {
  const int n = structure.mode_count();
  if (rom_.input_count() != n || rom_.output_count() != n) {
    throw InputError("ROM/CSD: the ROM has " + std::to_string(rom_.input_count()) + " inputs and " +
                     std::to_string(rom_.output_count()) + " outputs, the structure " +
                     std::to_string(n) + " modes");
  }
  if (!(std::abs(time_step_s - rom_.time_step_s) <= 1e-9 * rom_.time_step_s)) {
    throw InputError("ROM/CSD: time step " + std::to_string(time_step_s) +
                     " s differs from the ROM's training step " + std::to_string(rom_.time_step_s) +
                     " s");
  }
  reset(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
}

void RomCsdMarcher::reset(const Eigen::VectorXd& xi, const Eigen::VectorXd& xi_dot, double time_s) {
  silms_.reset(xi, xi_dot, time_s);
  const Eigen::Index n = xi.size();
  u_past_ = xi.transpose().replicate(rom_.orders.nb, 1);
  // Steady ARX output for constant xi: (I - sum A_i) f = sum B_i xi + c.
  Eigen::MatrixXd g = Eigen::MatrixXd::Identity(n, n);
  for (const auto& a : rom_.a) g -= a;
  Eigen::VectorXd rhs = rom_.intercept;
  for (const auto& b : rom_.b) rhs += b * xi;
  const Eigen::VectorXd steady = g.fullPivLu().solve(rhs);
  y_past_ = steady.transpose().replicate(rom_.orders.na, 1);
  correction_ = Eigen::VectorXd::Zero(n);
  external_ = Eigen::VectorXd::Zero(n);
}

Eigen::VectorXd RomCsdMarcher::arx_force() const {
  Eigen::MatrixXd u = u_past_;
  u.row(0) = silms_.xi().transpose();
  return force_scale_ * rom::arx_output(rom_, y_past_, u);
}

void RomCsdMarcher::set_cfd_force(const Eigen::VectorXd& f_cfd) {
  if (f_cfd.size() != silms_.mode_count() || !f_cfd.allFinite()) {
    throw InputError("ROM/CSD: expected a finite CFD generalized force per mode");
  }
  correction_ = f_cfd - arx_force();
}

void RomCsdMarcher::advance(long steps) {
  for (long s = 0; s < steps; ++s) {
    u_past_.row(0) = silms_.xi().transpose();
    const Eigen::VectorXd f_arx = rom::arx_output(rom_, y_past_, u_past_);
    silms_.step(Eigen::VectorXd(force_scale_ * f_arx + correction_ + external_));
    for (Eigen::Index i = y_past_.rows() - 1; i > 0; --i) y_past_.row(i) = y_past_.row(i - 1);
    y_past_.row(0) = f_arx.transpose();
    for (Eigen::Index i = u_past_.rows() - 1; i > 0; --i) u_past_.row(i) = u_past_.row(i - 1);
  }
}

}  // namespace mtsflow::coupling
