#include "engine/structure/modal_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "engine/core/error.hpp"

namespace mtsflow::structure {
namespace {

std::string shape_of(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

void require_size(const Eigen::MatrixXd& m, Eigen::Index n, const std::string& key,
                  const std::string& mass_key) {
  if (m.rows() != n || m.cols() != n) {
    throw InputError(key + ": mismatched mode counts: expected " + std::to_string(n) + " x " +
                     std::to_string(n) + " like " + mass_key + ", found " + shape_of(m));
  }
}

void require_finite(const Eigen::MatrixXd& m, const std::string& key) {
  if (!m.allFinite()) throw InputError(key + ": expected finite values, found NaN or infinity");
}

void require_symmetric(const Eigen::MatrixXd& m, const std::string& key) {
  const double scale = m.cwiseAbs().maxCoeff();
  const double asymmetry = (m - m.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    std::ostringstream s;
    s << key << ": expected a symmetric matrix, found max |A - A^T| = " << asymmetry;
    throw InputError(s.str());
  }
}

// Smallest eigenvalue of the symmetric matrix m, relative to its largest magnitude.
void require_semi_definite(const Eigen::MatrixXd& m, const std::string& key, const char* what) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    if (m(i, i) < 0.0) {
      std::ostringstream s;
      s << key << ": diagonal entry " << i + 1 << " is " << m(i, i) << "; expected >= 0 (" << what
        << ")";
      throw InputError(s.str());
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  const double smallest = eig.eigenvalues().minCoeff();
  if (smallest < -1e-12 * largest) {
    std::ostringstream s;
    s << key << ": expected a positive semi-definite matrix, found the eigenvalue " << smallest
      << " (" << what << ")";
    throw InputError(s.str());
  }
}

}  // namespace

ModalModel make_modal_model(const ModeShapes& shapes, std::span<const double> generalized_stiffness,
                            int mode_count, const ModalKeys& keys) {
  if (mode_count < 1) {
    throw InputError(keys.modes + ": expected at least 1 mode, found " +
                     std::to_string(mode_count));
  }
  validate_mode_shapes(shapes, mode_count, keys.modes);
  if (std::ssize(generalized_stiffness) < mode_count) {
    throw InputError(keys.stiffness +
                     ": mismatched mode counts: " + std::to_string(generalized_stiffness.size()) +
                     " generalized stiffness values for " + std::to_string(mode_count) + " modes");
  }
  const Eigen::Index n = mode_count;
  ModalModel model;
  model.mass = Eigen::MatrixXd::Identity(n, n);
  model.damping = Eigen::MatrixXd::Zero(n, n);
  model.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) model.stiffness(i, i) = generalized_stiffness[i];
  model.shapes.node_ids = shapes.node_ids;
  model.shapes.nodes_m = shapes.nodes_m;
  model.shapes.dz = shapes.dz.leftCols(n);
  validate_modal_model(model, keys);
  return model;
}

Eigen::MatrixXd stiffness_from_frequencies_hz(std::span<const double> frequencies_hz,
                                              const std::string& key) {
  const auto n = static_cast<Eigen::Index>(frequencies_hz.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double f = frequencies_hz[i];
    if (!std::isfinite(f) || f < 0.0) {
      std::ostringstream s;
      s << key << ": frequency " << i + 1 << " is " << f << " Hz; expected a finite value >= 0";
      throw InputError(s.str());
    }
    const double omega = 2.0 * std::numbers::pi * f;
    k(i, i) = omega * omega;
  }
  return k;
}

Eigen::MatrixXd modal_damping(const ModalModel& model, std::span<const double> damping_ratios,
                              const std::string& key) {
  const Eigen::Index n = model.mode_count();
  if (std::ssize(damping_ratios) != n) {
    throw InputError(key + ": mismatched mode counts: " + std::to_string(damping_ratios.size()) +
                     " damping ratios for " + std::to_string(n) + " modes");
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(model.stiffness, model.mass);
  Eigen::VectorXd c(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double zeta = damping_ratios[i];
    if (!std::isfinite(zeta) || zeta < 0.0) {
      std::ostringstream s;
      s << key << ": damping ratio " << i + 1 << " is " << zeta << "; expected >= 0";
      throw InputError(s.str());
    }
    c(i) = 2.0 * zeta * std::sqrt(std::max(eig.eigenvalues()(i), 0.0));
  }
  const Eigen::MatrixXd m_phi = model.mass * eig.eigenvectors();
  return m_phi * c.asDiagonal() * m_phi.transpose();
}

void validate_mode_shapes(const ModeShapes& shapes, int mode_count, const std::string& key) {
  const auto nodes = shapes.nodes_m.size();
  if (shapes.node_ids.size() != nodes || static_cast<std::size_t>(shapes.dz.rows()) != nodes) {
    throw InputError(key + ": inconsistent mode data: " + std::to_string(shapes.node_ids.size()) +
                     " node ids, " + std::to_string(nodes) + " positions, " +
                     std::to_string(shapes.dz.rows()) + " rows of deflections");
  }
  if (nodes < 3) {
    throw InputError(key + ": expected at least 3 nodes of mode data, found " +
                     std::to_string(nodes));
  }
  if (shapes.mode_count() < mode_count) {
    throw InputError(key + ": missing mode data: " + std::to_string(mode_count) +
                     " modes requested, the mode data has " + std::to_string(shapes.mode_count()));
  }
  for (const Vec3& p : shapes.nodes_m) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw InputError(key + ": expected finite node positions, found NaN or infinity");
    }
  }
  require_finite(shapes.dz, key);
}

void validate_modal_model(const ModalModel& model, const ModalKeys& keys) {
  const Eigen::Index n = model.mass.rows();
  if (n < 1 || model.mass.cols() != n) {
    throw InputError(keys.mass + ": expected a square matrix of at least 1 x 1, found " +
                     shape_of(model.mass));
  }
  require_size(model.damping, n, keys.damping, keys.mass);
  require_size(model.stiffness, n, keys.stiffness, keys.mass);
  require_finite(model.mass, keys.mass);
  require_finite(model.damping, keys.damping);
  require_finite(model.stiffness, keys.stiffness);
  require_symmetric(model.mass, keys.mass);
  if (Eigen::LLT<Eigen::MatrixXd>(model.mass).info() != Eigen::Success) {
    throw InputError(keys.mass +
                     ": expected a symmetric positive definite generalized mass matrix, the "
                     "Cholesky factorisation failed (a zero or negative mass)");
  }
  require_symmetric(model.stiffness, keys.stiffness);
  require_semi_definite(model.stiffness, keys.stiffness,
                        "a negative generalized stiffness is an imaginary frequency");
  const Eigen::MatrixXd g_sym = 0.5 * (model.damping + model.damping.transpose());
  require_semi_definite(g_sym, keys.damping, "negative damping feeds energy in");
  if (model.shapes.mode_count() != n) {
    throw InputError(keys.modes + ": mismatched mode counts: the mode data has " +
                     std::to_string(model.shapes.mode_count()) + " modes, " + keys.mass + " is " +
                     shape_of(model.mass));
  }
  validate_mode_shapes(model.shapes, static_cast<int>(n), keys.modes);
}

double modal_energy(const ModalModel& model, const Eigen::VectorXd& xi,
                    const Eigen::VectorXd& xi_dot) {
  return 0.5 * xi_dot.dot(model.mass * xi_dot) + 0.5 * xi.dot(model.stiffness * xi);
}

Eigen::VectorXd natural_frequencies_hz(const ModalModel& model) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(model.stiffness, model.mass,
                                                                      Eigen::EigenvaluesOnly);
  return eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() / (2.0 * std::numbers::pi);
}

}  // namespace mtsflow::structure
