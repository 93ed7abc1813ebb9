#pragma once
// First-order form of the modal equations (paper Eq. 6, with the first block row corrected):
//   x = [xi; xi_dot],  x' = A x + B Q,
//   A = [[0, I], [-M^-1 K, -M^-1 G]],  B = [[0], [M^-1]].
// (The paper prints [[I, O], ...] as the first block row: that would make xi' = xi.)
#include <Eigen/Dense>

#include "engine/structure/modal_model.hpp"

namespace mtsflow::structure {

struct StateSpace {
  Eigen::MatrixXd a;  ///< 2N x 2N
  Eigen::MatrixXd b;  ///< 2N x N
};

/// Eq. 6 for the generalized matrices M (invertible), G and K, all N x N.
StateSpace modal_state_space(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                             const Eigen::MatrixXd& stiffness);

inline StateSpace modal_state_space(const ModalModel& model) {
  return modal_state_space(model.mass, model.damping, model.stiffness);
}

}  // namespace mtsflow::structure
