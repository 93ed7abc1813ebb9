// Eq. 7-8 of the paper against the general vector form m (dV/dt + w x V) = F,
// I dw/dt + w x (I w) = M used by the code, term by term for Ixy = Iyz = 0.
#include <gtest/gtest.h>

#include <random>

#include "engine/rigid/dynamics.hpp"
#include "engine/rigid/mass_properties.hpp"

namespace mtsflow::rigid {
namespace {

struct Eq8Input {
  double m, ix, iy, iz, ixz;
  Eigen::Vector3d v, w, f, moment;
};

// Accelerations (du, dv, dw, dp, dq, dr) exactly as Eq. 8 prints them, or corrected: the q row
// printed "- (Iz - Ix) r p" becomes "+ (Iz - Ix) r p", and the r row's last term printed
// "(Iy - Ix) Ixz q r" becomes "(Iy - Iz) Ixz q r".
Eigen::Matrix<double, 6, 1> paper_eq8(const Eq8Input& in, bool corrected) {
  const double m = in.m, ix = in.ix, iy = in.iy, iz = in.iz, ixz = in.ixz;
  const double u = in.v(0), v = in.v(1), w = in.v(2);
  const double p = in.w(0), q = in.w(1), r = in.w(2);
  const double fx = in.f(0), fy = in.f(1), fz = in.f(2);
  const double mx = in.moment(0), my = in.moment(1), mz = in.moment(2);
  const double g = ix * iz - ixz * ixz;
  const double last = corrected ? (iy - iz) : (iy - ix);
  const double sign_q = corrected ? 1.0 : -1.0;
  Eigen::Matrix<double, 6, 1> a;
  a << (fx + m * v * r - m * w * q) / m,  //
      (fy + m * w * p - m * u * r) / m,   //
      (fz + m * u * q - m * v * p) / m,   //
      (iz * mx + ixz * mz + iz * ixz * p * q - ixz * ixz * q * r + (iy - iz) * iz * q * r +
       (ix - iy) * ixz * p * q) /
          g,
      (my + ixz * (r * r - p * p) + sign_q * (iz - ix) * r * p) / iy,
      (ixz * mx + ix * mz + ixz * ixz * p * q - ix * ixz * q * r + (ix - iy) * ix * p * q +
       last * ixz * q * r) /
          g;
  return a;
}

Eigen::Matrix<double, 6, 1> general_form(const Eq8Input& in) {
  MassProperties mp{in.m, in.ix, in.iy, in.iz, 0.0, 0.0, in.ixz};
  const Eigen::Matrix3d t = inertia_tensor(mp);
  Eigen::Matrix<double, 6, 1> a;
  a << translational_acceleration(in.m, in.v, in.w, in.f),
      angular_acceleration(t, t.inverse(), in.w, in.moment);
  return a;
}

std::vector<Eq8Input> random_inputs() {
  std::mt19937 gen(8);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  const auto vec = [&] { return Eigen::Vector3d(d(gen), d(gen), d(gen)); };
  std::vector<Eq8Input> in;
  const MassProperties s = store_mass_properties();
  for (int k = 0; k < 50; ++k) {
    in.push_back({s.mass_kg, s.ix_kg_m2, s.iy_kg_m2, s.iz_kg_m2, s.ixz_kg_m2, vec(), vec(), vec(),
                  0.1 * vec()});
  }
  in.push_back({2.0, 0.5, 0.8, 1.1, -0.2, vec(), vec(), vec(), vec()});  // a second body
  return in;
}

TEST(RigidBodyEq8, GeneralFormEqualsCorrectedEq8AndShowsTwoPrintedTypos) {
  for (const Eq8Input& in : random_inputs()) {
    const auto general = general_form(in);
    const auto printed = paper_eq8(in, false);
    const auto corrected = paper_eq8(in, true);
    const double tol = 1e-12 * (1.0 + general.norm());
    for (int row = 0; row < 6; ++row) EXPECT_NEAR(corrected(row), general(row), tol) << row;
    // Rows u, v, w, p are printed right.
    for (int row = 0; row < 4; ++row) EXPECT_NEAR(printed(row), general(row), tol) << row;
    const double p = in.w(0), q = in.w(1), r = in.w(2);
    // q row: the sign of (Iz - Ix) r p is flipped in print (Eq. 7 has it right).
    EXPECT_NEAR(printed(4) - general(4), -2.0 * (in.iz - in.ix) * r * p / in.iy, tol);
    // r row: Ix printed for Iz in the last term, off by (Iz - Ix) Ixz q r / (Ix Iz - Ixz^2).
    const double gamma = in.ix * in.iz - in.ixz * in.ixz;
    EXPECT_NEAR(printed(5) - general(5), (in.iz - in.ix) * in.ixz * q * r / gamma, tol);
  }
  // For the store neither typo is small: 1.918 and 0.207 rad/s^2 per (rad/s)^2.
  const MassProperties s = store_mass_properties();
  const Eq8Input unit{s.mass_kg, s.ix_kg_m2, s.iy_kg_m2, s.iz_kg_m2, s.ixz_kg_m2,
                      {0, 0, 0}, {1, 1, 1},  {0, 0, 0},  {0, 0, 0}};
  EXPECT_NEAR(paper_eq8(unit, false)(4) - general_form(unit)(4), -1.918, 1e-3);
  EXPECT_NEAR(paper_eq8(unit, false)(5) - general_form(unit)(5), 0.2071, 1e-3);
}

// Eq. 7 (the implicit form) holds for the accelerations of the general form.
TEST(RigidBodyEq8, GeneralFormSatisfiesEq7) {
  for (const Eq8Input& in : random_inputs()) {
    const auto a = general_form(in);
    const double u = in.v(0), v = in.v(1), w = in.v(2);
    const double p = in.w(0), q = in.w(1), r = in.w(2);
    const double tol = 1e-12 * (1.0 + in.f.norm() + in.moment.norm());
    EXPECT_NEAR(in.m * (a(0) - v * r + w * q), in.f(0), tol);
    EXPECT_NEAR(in.m * (a(1) - w * p + u * r), in.f(1), tol);
    EXPECT_NEAR(in.m * (a(2) - u * q + v * p), in.f(2), tol);
    EXPECT_NEAR(a(3) * in.ix - in.ixz * (a(5) + p * q) - (in.iy - in.iz) * q * r, in.moment(0),
                tol);
    EXPECT_NEAR(a(4) * in.iy - in.ixz * (r * r - p * p) - (in.iz - in.ix) * r * p, in.moment(1),
                tol);
    EXPECT_NEAR(a(5) * in.iz - in.ixz * (a(3) - q * r) - (in.ix - in.iy) * p * q, in.moment(2),
                tol);
  }
}

// With all products of inertia non-zero the general form still conserves energy and |h| in
// torque-free motion: w . dw/dt-terms vanish.
TEST(RigidBodyEq8, FullTensorTorqueFreeRatesKeepEnergyAndMomentumStationary) {
  MassProperties mp{1.0, 0.3, 0.5, 0.6, 0.05, -0.04, 0.07};
  const Eigen::Matrix3d t = inertia_tensor(mp);
  const Eigen::Vector3d w(1.2, -0.7, 2.1);
  const Eigen::Vector3d dw = angular_acceleration(t, t.inverse(), w, Eigen::Vector3d::Zero());
  EXPECT_NEAR(w.dot(t * dw), 0.0, 1e-14);        // d/dt (w.Iw / 2)
  EXPECT_NEAR((t * w).dot(t * dw), 0.0, 1e-14);  // d/dt (|Iw|^2 / 2)
  // Spin about a principal axis is steady.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(t);
  const Eigen::Vector3d axis = eig.eigenvectors().col(1);
  EXPECT_LT(angular_acceleration(t, t.inverse(), 3.0 * axis, Eigen::Vector3d::Zero()).norm(),
            1e-14);
}

// Gravity and earth-axis loads are turned into body axes with the attitude.
TEST(RigidBodyEq8, EarthLoadsAndGravityAreTurnedIntoBodyAxes) {
  const RigidBody body = make_rigid_body(store_mass_properties());
  RigidState s;
  s.attitude = make_attitude(AttitudeKind::euler, 0.0, 0.5, 0.0);  // nose up 0.5 rad
  Loads l;
  l.force_earth_N = {10.0, 0.0, 0.0};
  l.moment_earth_N_m = {0.0, 0.0, 1.0};
  const BodyLoads b = total_body_loads(body, s, l);
  const double mg = body.mass.mass_kg * standard_gravity_m_per_s2;
  // Body x points forward and up: gravity pulls it back, the earth x force pushes it forward.
  EXPECT_NEAR(b.force_N.x(), 10.0 * std::cos(0.5) - mg * std::sin(0.5), 1e-12);
  EXPECT_NEAR(b.force_N.z(), 10.0 * std::sin(0.5) + mg * std::cos(0.5), 1e-12);
  EXPECT_NEAR(b.force_N.y(), 0.0, 1e-12);
  EXPECT_NEAR(b.moment_N_m.x(), -std::sin(0.5), 1e-15);
  EXPECT_NEAR(b.moment_N_m.z(), std::cos(0.5), 1e-15);
}

}  // namespace
}  // namespace mtsflow::rigid
