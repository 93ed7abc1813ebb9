// Modal model: reference frequencies, energy, state space of Eq. 6 (corrected), validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/structure/modal_model.hpp"
#include "engine/structure/state_space.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::structure {
namespace {

using test::agard_model;
using test::input_error_of;

// A coupled 3-mode model with non-diagonal M, G and K (all symmetric positive definite).
ModalModel coupled_model() {
  ModalModel m = agard_model(3);
  m.mass << 2.0, 0.3, 0.1, 0.3, 1.5, 0.2, 0.1, 0.2, 1.0;
  m.stiffness << 400.0, -50.0, 10.0, -50.0, 900.0, -30.0, 10.0, -30.0, 2500.0;
  m.damping = 0.01 * m.stiffness + 0.2 * m.mass;
  return m;
}

TEST(ModalModel, AgardFrequenciesFromGeneralizedStiffness) {
  const ModalModel model = agard_model(4);
  ASSERT_EQ(model.mode_count(), 4);
  EXPECT_EQ(model.shapes.node_count(), 121);
  EXPECT_TRUE(model.mass.isIdentity(0.0));
  EXPECT_TRUE(model.damping.isZero(0.0));
  const Eigen::VectorXd f = natural_frequencies_hz(model);
  for (int i = 0; i < 4; ++i) {
    // The quoted frequencies are rounded to 4 decimals.
    EXPECT_NEAR(f(i), agard445::frequencies_hz[i], 6e-5) << "mode " << i + 1;
  }
}

TEST(ModalModel, EnergyIsKineticPlusStrain) {
  const ModalModel m = coupled_model();
  const Eigen::Vector3d xi(0.1, -0.2, 0.05), v(1.0, 0.5, -2.0);
  const double expected = 0.5 * v.dot(m.mass * v) + 0.5 * xi.dot(m.stiffness * xi);
  EXPECT_DOUBLE_EQ(modal_energy(m, xi, v), expected);
}

TEST(ModalStateSpace, CorrectedEq6Blocks) {
  const ModalModel m = coupled_model();
  const StateSpace s = modal_state_space(m);
  ASSERT_EQ(s.a.rows(), 6);
  ASSERT_EQ(s.b.cols(), 3);
  EXPECT_TRUE(s.a.topLeftCorner(3, 3).isZero(0.0));
  EXPECT_TRUE(s.a.topRightCorner(3, 3).isIdentity(0.0));
  EXPECT_TRUE(s.b.topRows(3).isZero(0.0));
  // x' = A x + B Q reproduces M xi'' + G xi' + K xi = Q.
  const Eigen::Vector3d xi(0.3, -0.1, 0.7), v(-1.0, 2.0, 0.5), q(5.0, -3.0, 1.0);
  Eigen::VectorXd x(6);
  x << xi, v;
  const Eigen::VectorXd rate = s.a * x + s.b * q;
  EXPECT_LT((rate.head(3) - v).norm(), 1e-14);
  const Eigen::VectorXd residual = m.mass * rate.tail(3) + m.damping * v + m.stiffness * xi - q;
  EXPECT_LT(residual.norm(), 1e-11 * q.norm());
}

TEST(ModalStateSpace, UndampedEigenvaluesAreImaginaryFrequencies) {
  const ModalModel m = agard_model(4);
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(modal_state_space(m).a);
  std::vector<double> omegas;
  for (const auto& lambda : eig.eigenvalues()) {
    EXPECT_NEAR(lambda.real(), 0.0, 1e-9);
    if (lambda.imag() > 0.0) omegas.push_back(lambda.imag());
  }
  std::sort(omegas.begin(), omegas.end());
  ASSERT_EQ(omegas.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(omegas[i] * omegas[i], agard445::generalized_stiffness[i],
                1e-9 * agard445::generalized_stiffness[i]);
  }
}

TEST(ModalDamping, RatiosGiveDiagonalDampingForUnitMass) {
  ModalModel m = agard_model(4);
  const std::vector<double> zeta{0.01, 0.02, 0.0, 0.05};
  const Eigen::MatrixXd g = modal_damping(m, zeta, "structure.damping_ratios");
  for (int i = 0; i < 4; ++i) {
    const double expected = 2.0 * zeta[i] * std::sqrt(agard445::generalized_stiffness[i]);
    EXPECT_NEAR(g(i, i), expected, 1e-9 * std::max(expected, 1.0));
  }
  EXPECT_NEAR((g - Eigen::MatrixXd(g.diagonal().asDiagonal())).norm(), 0.0, 1e-9);
  EXPECT_HAS_SUBSTR(input_error_of([&] { modal_damping(m, std::vector<double>{0.1}, "s.zeta"); }),
                    "s.zeta: mismatched mode counts");
  EXPECT_HAS_SUBSTR(input_error_of([&] {
                      modal_damping(m, std::vector<double>{0.1, -0.1, 0.0, 0.0}, "s.zeta");
                    }),
                    "s.zeta: damping ratio 2 is -0.1");
}

TEST(ModalValidation, NonPositiveDefiniteMassNamesKey) {
  ModalModel m = coupled_model();
  m.mass(1, 1) = -1.0;
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.mass: expected a symmetric positive definite");
  // Positive diagonal, yet indefinite: only the Cholesky factorisation finds it.
  m.mass << 1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0;
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.mass: expected a symmetric positive definite");
  m.mass << 1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0;
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.mass: expected a symmetric matrix");
}

TEST(ModalValidation, NegativeStiffnessOrFrequencyNamesKey) {
  ModalModel m = agard_model(4);
  m.stiffness(2, 2) = -92275.89;
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.stiffness: diagonal entry 3 is -92275.9; expected >= 0");
  std::vector<double> k(agard445::generalized_stiffness.begin(),
                        agard445::generalized_stiffness.end());
  k[1] = -1.0;
  const ModeShapes shapes = m.shapes;
  EXPECT_HAS_SUBSTR(input_error_of([&] { make_modal_model(shapes, k, 4); }),
                    "structure.stiffness: diagonal entry 2 is -1");
  // Indefinite with a positive diagonal.
  m = coupled_model();
  m.stiffness << 1.0, 3.0, 0.0, 3.0, 1.0, 0.0, 0.0, 0.0, 1.0;
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.stiffness: expected a positive semi-definite matrix");
  const std::vector<double> f{9.6, -38.2};
  EXPECT_HAS_SUBSTR(
      input_error_of([&] { stiffness_from_frequencies_hz(f, "structure.frequencies_hz"); }),
      "structure.frequencies_hz: frequency 2 is -38.2 Hz");
  const Eigen::MatrixXd k2 = stiffness_from_frequencies_hz(std::vector<double>{1.0}, "f");
  EXPECT_NEAR(k2(0, 0), 4.0 * std::numbers::pi * std::numbers::pi, 1e-12);
}

TEST(ModalValidation, MissingModeDataNamesKey) {
  const ModeShapes three = io::read_modes_csv(test::agard_modes_file(), 3);
  EXPECT_HAS_SUBSTR(
      input_error_of([&] { make_modal_model(three, agard445::generalized_stiffness, 4); }),
      "structure.modes: missing mode data: 4 modes requested, the mode data "
      "has 3");
  ModeShapes two_nodes = three;
  two_nodes.nodes_m.resize(2);
  two_nodes.node_ids.resize(2);
  two_nodes.dz.conservativeResize(2, 3);
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_mode_shapes(two_nodes, 3, "wing.modes"); }),
                    "wing.modes: expected at least 3 nodes");
}

TEST(ModalValidation, MismatchedModeCountsNameKey) {
  ModalModel m = agard_model(4);
  m.stiffness = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.stiffness: mismatched mode counts: expected 4 x 4");
  m = agard_model(4);
  m.damping = Eigen::MatrixXd::Zero(4, 5);
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.damping: mismatched mode counts");
  m = agard_model(4);
  m.shapes.dz.conservativeResize(Eigen::NoChange, 3);
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.modes: mismatched mode counts: the mode data has 3 modes");
  const std::vector<double> k{1.0, 2.0};
  EXPECT_HAS_SUBSTR(input_error_of([&] { make_modal_model(m.shapes, k, 3); }),
                    "structure.stiffness: mismatched mode counts: 2 generalized stiffness");
}

TEST(ModalValidation, CallerKeysAppearInMessages) {
  ModalModel m = agard_model(2);
  m.mass(0, 0) = 0.0;
  ModalKeys keys;
  keys.mass = "case.wing.generalized_mass";
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m, keys); }),
                    "case.wing.generalized_mass: ");
  m = agard_model(2);
  m.damping(0, 0) = -1.0;
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.damping: diagonal entry 1 is -1");
  m = agard_model(2);
  m.stiffness(0, 1) = std::nan("");
  EXPECT_HAS_SUBSTR(input_error_of([&] { validate_modal_model(m); }),
                    "structure.stiffness: expected finite values");
}

}  // namespace
}  // namespace mtsflow::structure
