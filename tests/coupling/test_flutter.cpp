// Flutter of a two-degree-of-freedom typical section (plunge h, pitch alpha) with steady
// (quasi-steady, no lag) aerodynamics: f_h = -q S CLa alpha, M_alpha = q S e CLa alpha. Without
// damping, flutter is the coalescence of the two frequencies: det(K - q A_0 - omega^2 M) = 0 has
// a double root omega^2, i.e. the discriminant D(q) = b(q)^2 - 4 a c(q) of the quadratic in
// omega^2 vanishes; D is a quadratic in q, solved in closed form below.
#include <gtest/gtest.h>

#include <iostream>

#include "engine/core/error.hpp"
#include "engine/coupling/flutter.hpp"
#include "engine/rom/signal_3211.hpp"

namespace mtsflow::coupling {
namespace {

using rom::continuous_state_space;
using rom::discrete_from_continuous;
using rom::fit_arx;
using rom::make_signal_3211;
using rom::RomStateSpace;
using rom::Samples;
using rom::Signal3211Options;
using rom::simulate_state_space;

struct TypicalSection {
  double m = 1.0, s_alpha = 0.1, i_alpha = 0.25;   // per unit span, b = 1
  double k_h = 987.0, k_alpha = 987.0;             // omega_h = 31.4, omega_a = 62.8
  double s_cla = 2.0 * std::numbers::pi, e = 0.2;  // S CLa, AC ahead of EA
  structure::ModalModel model() const {
    structure::ModalModel s;
    s.mass.resize(2, 2);
    s.mass << m, s_alpha, s_alpha, i_alpha;
    s.damping = Eigen::MatrixXd::Zero(2, 2);
    s.stiffness = Eigen::Vector2d(k_h, k_alpha).asDiagonal();
    return s;
  }
  Eigen::Matrix2d a0() const {  // Q = q a0 xi, xi = [h; alpha]
    Eigen::Matrix2d a;
    a << 0.0, -s_cla, 0.0, s_cla * e;
    return a;
  }
  double closed_form_flutter_q() const {
    const double a = m * i_alpha - s_alpha * s_alpha;
    const double b0 = k_h * i_alpha + k_alpha * m, b1 = -(s_cla * e * m + s_cla * s_alpha);
    const double c0 = k_h * k_alpha, c1 = -k_h * s_cla * e;
    const double qa = b1 * b1, qb = 2.0 * b0 * b1 - 4.0 * a * c1, qc = b0 * b0 - 4.0 * a * c0;
    const double root = std::sqrt(qb * qb - 4.0 * qa * qc);
    const double r1 = (-qb - root) / (2.0 * qa), r2 = (-qb + root) / (2.0 * qa);
    return r1 > 0.0 ? r1 : r2;
  }
};

constexpr double kQTrain = 1000.0;

TEST(Flutter, TypicalSectionSteadyAeroMatchesClosedForm) {
  const TypicalSection ts;
  RomStateSpace rom;  // no aerodynamic states: f_a = D xi
  rom.continuous = true;
  rom.a.resize(0, 0);
  rom.b.resize(0, 2);
  rom.c.resize(2, 0);
  rom.d = kQTrain * ts.a0();
  FlutterOptions o;
  o.q_max_pa = 700.0;
  const FlutterResult r = find_flutter(ts.model(), rom, kQTrain, o);
  const double q_exact = ts.closed_form_flutter_q();
  ASSERT_TRUE(r.found);
  std::cout << "typical section: q_f = " << r.q_pa << " Pa (closed form " << q_exact
            << "), f_f = " << r.frequency_hz << " Hz\n";
  EXPECT_NEAR(r.q_pa, q_exact, 1e-6 * q_exact);
  EXPECT_LT(q_exact, ts.k_alpha / (ts.s_cla * ts.e));  // flutter before divergence
  EXPECT_EQ(r.curve.size(), 200u);
  const double omega_alpha = std::sqrt(ts.k_alpha / ts.i_alpha);
  const double fsi = flutter_speed_index(r.q_pa, 1.225, 1.0, omega_alpha, 20.0);
  EXPECT_NEAR(fsi, std::sqrt(2.0 * r.q_pa / 1.225) / (omega_alpha * std::sqrt(20.0)), 1e-12);
  EXPECT_THROW(flutter_speed_index(r.q_pa, 0.0, 1.0, omega_alpha, 20.0), InputError);
}

TEST(Flutter, IdentifiedRomRecoversTheFlutterOfTheContinuousModel) {
  const TypicalSection ts;
  RomStateSpace truth;  // steady part plus one lag state per mode
  truth.continuous = true;
  truth.a = -Eigen::Vector2d(150.0, 400.0).asDiagonal().toDenseMatrix();
  truth.b = Eigen::MatrixXd::Identity(2, 2);
  truth.c = kQTrain * 3.0 * ts.a0();
  truth.c(0, 0) = kQTrain * 2.0;  // a plunge lag term (positive aerodynamic damping)
  truth.d = kQTrain * ts.a0();
  truth.f_a0 = Eigen::Vector2d(0.0, 0.0);
  FlutterOptions o;
  o.q_max_pa = 1500.0;
  const FlutterResult reference = find_flutter(ts.model(), truth, kQTrain, o);
  ASSERT_TRUE(reference.found);
  // "CFD" samples of the continuous model at ts under zero-order hold, ARX, Eq. 12.
  const double step = 1e-4;
  Signal3211Options so;
  so.time_step_s = step;
  so.amplitude_ratios = {1.0, 0.1};
  Samples training = make_signal_3211(so);
  training.y = simulate_state_space(discrete_from_continuous(truth, step), training.u);
  const RomStateSpace rom = continuous_state_space(fit_arx(training, {1, 2}));
  const FlutterResult r = find_flutter(ts.model(), rom, kQTrain, o);
  ASSERT_TRUE(r.found);
  std::cout << "lag model: q_f = " << r.q_pa << " Pa (continuous model " << reference.q_pa
            << "), f_f = " << r.frequency_hz << " Hz, f_f / f_alpha = "
            << r.frequency_hz * 2.0 * std::numbers::pi / std::sqrt(ts.k_alpha / ts.i_alpha) << "\n";
  EXPECT_NEAR(r.q_pa, reference.q_pa, 0.01 * reference.q_pa);
  EXPECT_NEAR(r.frequency_hz, reference.frequency_hz, 0.01 * reference.frequency_hz);
}

}  // namespace
}  // namespace mtsflow::coupling
