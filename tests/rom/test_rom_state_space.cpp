// State-space forms of the ARX model (paper Eq. 11-12): structure as printed, equivalence with
// the recursion, discrete <-> continuous round trip, refusal where no logarithm exists, poles.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/core/error.hpp"
#include "engine/rom/arx_state_space.hpp"
#include "rom_test_support.hpp"

namespace mtsflow::rom {
namespace {

using test::Random;

TEST(RomStateSpace, Eq11BlocksAreAsPrinted) {
  ArxModel m;  // SISO, na = 2, nb = 3: x_a = [f(k-1), f(k-2), xi(k-1), xi(k-2)]
  m.orders = {2, 3};
  m.time_step_s = 0.01;
  m.a = {Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::MatrixXd::Constant(1, 1, -0.2)};
  m.b = {Eigen::MatrixXd::Constant(1, 1, 3.0), Eigen::MatrixXd::Constant(1, 1, 4.0),
         Eigen::MatrixXd::Constant(1, 1, 5.0)};
  m.intercept = Eigen::VectorXd::Constant(1, 0.7);
  const RomStateSpace s = discrete_state_space(m);
  Eigen::Matrix4d a;
  a << 0.5, -0.2, 4.0, 5.0,  // A_1 A_2 B_1 B_2
      1.0, 0.0, 0.0, 0.0,    // f(k-1) shifted
      0.0, 0.0, 0.0, 0.0,    // the xi(k) row: from B~
      0.0, 0.0, 1.0, 0.0;    // xi(k-1) shifted
  EXPECT_EQ(s.a, Eigen::MatrixXd(a));
  EXPECT_EQ(s.b, Eigen::MatrixXd(Eigen::Vector4d(3.0, 0.0, 1.0, 0.0)));
  EXPECT_EQ(s.c, Eigen::MatrixXd(a.topRows(1)));
  EXPECT_EQ(s.d(0, 0), 3.0);
  EXPECT_NEAR(s.f_a0(0), 0.7 / (1.0 - 0.5 + 0.2), 1e-15);
}

TEST(RomStateSpace, Eq11AndObserverFormReproduceTheRecursion) {
  Random rng(21);
  const ArxModel m = test::random_arx(rng, 3, 4, 2, 3);
  const Eigen::MatrixXd u = rng.matrix(400, 3);
  for (const RomStateSpace& s : {discrete_state_space(m), observer_state_space(m)}) {
    const Eigen::MatrixXd y_ss = simulate_state_space(s, u);
    const Eigen::MatrixXd y_arx = simulate_arx(m, u, y_ss.topRows(m.history()));
    EXPECT_LT((y_ss - y_arx).norm() / y_arx.norm(), 1e-12);
  }
  EXPECT_EQ(discrete_state_space(m).a.rows(), 3 * 2 + 3 * 3);
  EXPECT_EQ(observer_state_space(m).a.rows(), 3 * 2);
}

TEST(RomStateSpace, ContinuousDiscreteRoundTrip) {
  Random rng(22);
  RomStateSpace c;
  c.continuous = true;
  c.a = rng.matrix(6, 6, 20.0) - 60.0 * Eigen::MatrixXd::Identity(6, 6);
  c.b = rng.matrix(6, 2);
  c.c = rng.matrix(3, 6);
  c.d = rng.matrix(3, 2);
  c.f_a0 = Eigen::VectorXd::Zero(3);
  const double ts = 1e-3;
  const RomStateSpace d = discrete_from_continuous(c, ts);
  const RomStateSpace back = continuous_from_discrete(d);
  EXPECT_LT((back.a - c.a).norm() / c.a.norm(), 1e-10);
  EXPECT_LT((back.b - c.b).norm() / c.b.norm(), 1e-10);
  const RomStateSpace again = discrete_from_continuous(back, ts);
  EXPECT_LT((again.a - d.a).norm() / d.a.norm(), 1e-12);
  EXPECT_LT((again.b - d.b).norm() / d.b.norm(), 1e-12);
}

TEST(RomStateSpace, RefusesWhereTheLogarithmIsUndefined) {
  RomStateSpace d;
  d.time_step_s = 1e-3;
  d.a = Eigen::Vector2d(-0.5, 0.9).asDiagonal();
  d.b = Eigen::MatrixXd::Ones(2, 1);
  d.c = Eigen::MatrixXd::Ones(1, 2);
  d.d = Eigen::MatrixXd::Zero(1, 1);
  try {
    continuous_from_discrete(d);
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("-0.5 + 0i on the closed negative real axis"),
              std::string::npos)
        << e.what();
  }
  // Eq. 11 with nb >= 2 has pure-delay (zero) eigenvalues; the observer form has none.
  Random rng(23);
  const ArxModel m = test::random_arx(rng, 2, 2, 2, 2);
  EXPECT_THROW(continuous_from_discrete(discrete_state_space(m)), RunError);
  ArxModel bad = m;
  bad.orders.nb = 4;
  bad.b.push_back(bad.b[0]);
  bad.b.push_back(bad.b[0]);
  EXPECT_THROW(observer_state_space(bad), InputError);  // nb - 1 > na
}

TEST(RomStateSpace, StabilityReportGivesFrequencyAndDamping) {
  const double f = 10.0, zeta = 0.05, w = 2.0 * std::numbers::pi * f, ts = 1e-3;
  RomStateSpace c;
  c.continuous = true;
  c.a.resize(2, 2);
  c.a << 0.0, 1.0, -w * w, -2.0 * zeta * w;
  c.b = Eigen::Vector2d(0.0, 1.0);
  c.c = Eigen::MatrixXd::Identity(2, 2);
  c.d = Eigen::MatrixXd::Zero(2, 1);
  const StabilityReport rd = stability_report(discrete_from_continuous(c, ts));
  ASSERT_EQ(rd.poles.size(), 2u);
  for (const Pole& p : rd.poles) {
    EXPECT_NEAR(p.frequency_hz, f * std::sqrt(1.0 - zeta * zeta), 1e-9);
    EXPECT_NEAR(p.damping_ratio, zeta, 1e-9);
  }
  EXPECT_NEAR(rd.spectral_radius, std::exp(-zeta * w * ts), 1e-12);
  EXPECT_TRUE(rd.stable);
  const StabilityReport rc = stability_report(c);
  EXPECT_NEAR(rc.spectral_abscissa, -zeta * w, 1e-9);
  EXPECT_NEAR(rc.poles[0].damping_ratio, zeta, 1e-12);
  EXPECT_TRUE(rc.stable);
}

}  // namespace
}  // namespace mtsflow::rom
