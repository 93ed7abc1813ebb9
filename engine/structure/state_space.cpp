#include "engine/structure/state_space.hpp"

namespace mtsflow::structure {

StateSpace modal_state_space(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                             const Eigen::MatrixXd& stiffness) {
  const Eigen::Index n = mass.rows();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(mass);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  StateSpace s;
  s.a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  s.a.topRightCorner(n, n) = identity;
  s.a.bottomLeftCorner(n, n) = -lu.solve(stiffness);
  s.a.bottomRightCorner(n, n) = -lu.solve(damping);
  s.b = Eigen::MatrixXd::Zero(2 * n, n);
  s.b.bottomRows(n) = lu.solve(identity);
  return s;
}

}  // namespace mtsflow::structure
