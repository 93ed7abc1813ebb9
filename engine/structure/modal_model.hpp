#pragma once
// Modal structural model (paper Eq. 4-5): M xi'' + G xi' + K xi = Q with the elastic
// displacement w(x, y, z, t) = sum_i Phi_i(x, y, z) xi_i(t). The mode shapes are tabulated at
// structural nodes; only their out-of-plane component dz is known, so Phi_i = (0, 0, dz_i).
#include <Eigen/Dense>
#include <span>
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"

namespace mtsflow::structure {

/// Mode shapes tabulated at structural nodes: out-of-plane deflection dz of each mode
/// (mass-normalised shapes have units m / sqrt(kg)).
struct ModeShapes {
  std::vector<int> node_ids;  ///< node numbers as given by the source table
  std::vector<Vec3> nodes_m;  ///< node positions (the AGARD table lies on the plane z = 0)
  Eigen::MatrixXd dz;         ///< node_count x mode_count

  int node_count() const { return static_cast<int>(nodes_m.size()); }
  int mode_count() const { return static_cast<int>(dz.cols()); }
};

/// Generalized matrices of N modes together with their shapes.
struct ModalModel {
  Eigen::MatrixXd mass;       ///< M, N x N, symmetric positive definite [kg for unit shapes]
  Eigen::MatrixXd damping;    ///< G, N x N (zero unless the case sets it) [kg/s]
  Eigen::MatrixXd stiffness;  ///< K, N x N, symmetric positive semi-definite [kg/s^2]
  ModeShapes shapes;          ///< the N modes at the structural nodes

  int mode_count() const { return static_cast<int>(mass.rows()); }
};

/// Input keys named in error messages (the case file's keys of each item).
struct ModalKeys {
  std::string mass = "structure.mass";
  std::string damping = "structure.damping";
  std::string stiffness = "structure.stiffness";
  std::string modes = "structure.modes";
};

/// The first mode_count modes of mass-normalised data: M = I, G = 0, K = diag(stiffness[0..N)).
/// Throws InputError (keys.modes / keys.stiffness) when fewer modes than requested are available,
/// and validates the result (validate_modal_model).
ModalModel make_modal_model(const ModeShapes& shapes, std::span<const double> generalized_stiffness,
                            int mode_count, const ModalKeys& keys = {});

/// K = diag((2 pi f_i)^2) for unit generalized masses; throws InputError(key) on a negative or
/// non-finite frequency.
Eigen::MatrixXd stiffness_from_frequencies_hz(std::span<const double> frequencies_hz,
                                              const std::string& key);

/// Damping matrix with modal damping ratios zeta_i: G = M Phi diag(2 zeta_i omega_i) Phi^T M,
/// where K Phi = M Phi diag(omega^2) and Phi^T M Phi = I. Throws InputError(key) when the count
/// differs from the model's or a ratio is negative.
Eigen::MatrixXd modal_damping(const ModalModel& model, std::span<const double> damping_ratios,
                              const std::string& key);

/// Checks sizes (all N x N, shapes with N modes), finiteness, M symmetric positive definite
/// (Cholesky), K symmetric positive semi-definite, G non-negative definite in its symmetric part.
/// Throws InputError naming the key of the offending item.
void validate_modal_model(const ModalModel& model, const ModalKeys& keys = {});

/// Checks tabulated shapes: equal node/position/row counts, at least 3 nodes, at least
/// mode_count modes, finite values. Throws InputError(key).
void validate_mode_shapes(const ModeShapes& shapes, int mode_count, const std::string& key);

/// E = 1/2 xi_dot^T M xi_dot + 1/2 xi^T K xi.
double modal_energy(const ModalModel& model, const Eigen::VectorXd& xi,
                    const Eigen::VectorXd& xi_dot);

/// Undamped natural frequencies [Hz] of K phi = omega^2 M phi, ascending.
Eigen::VectorXd natural_frequencies_hz(const ModalModel& model);

}  // namespace mtsflow::structure
