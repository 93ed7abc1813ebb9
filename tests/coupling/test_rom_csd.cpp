// ROM/CSD sub-cycling with the frozen CFD correction (docs/theory/rom.md).
#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/coupling/rom_csd.hpp"
#include "tests/rom/rom_test_support.hpp"

namespace mtsflow::coupling {
namespace {

using rom::ArxModel;
namespace test = rom::test;

structure::ModalModel two_modes() {
  structure::ModalModel m;
  m.mass = Eigen::MatrixXd::Identity(2, 2);
  m.damping = Eigen::MatrixXd::Zero(2, 2);
  const double w1 = 2.0 * std::numbers::pi * 9.6, w2 = 2.0 * std::numbers::pi * 38.2;
  m.stiffness = Eigen::Vector2d(w1 * w1, w2 * w2).asDiagonal();
  return m;
}

ArxModel small_rom(test::Random& rng) {
  ArxModel m = test::random_arx(rng, 2, 2, 2, 2);
  for (auto& b : m.b) b *= 50.0;  // aerodynamic stiffness well below K
  m.time_step_s = 1e-4;
  return m;
}

TEST(RomCsd, FrozenCorrectionReproducesACfdOffsetExactly) {
  test::Random rng(41);
  const ArxModel rom = small_rom(rng);
  // "CFD": the same dynamics plus a static offset dF (store interference, static load).
  const Eigen::Vector2d df(30.0, -12.0);
  ArxModel cfd = rom;
  Eigen::MatrixXd g = Eigen::MatrixXd::Identity(2, 2);
  for (const auto& a : rom.a) g -= a;
  cfd.intercept += g * df;
  const auto model = two_modes();
  RomCsdMarcher reference(model, cfd, 1e-4), mts(model, rom, 1e-4);
  const Eigen::Vector2d xi0(0.0, 0.0), v0(0.01, -0.02);
  reference.reset(xi0, v0);
  mts.reset(xi0, v0);
  for (int cfd_step = 0; cfd_step < 50; ++cfd_step) {
    mts.set_cfd_force(reference.aerodynamic_force());  // a CFD solve at t_k
    EXPECT_LT((mts.correction() - df).norm(), 1e-9 * df.norm());
    reference.advance(10);
    mts.advance(10);  // n = 10 ROM steps in one CFD step
  }
  EXPECT_NEAR(mts.structure().time_s(), 0.05, 1e-12);
  const Eigen::VectorXd& xr = reference.structure().xi();
  EXPECT_LT((mts.structure().xi() - xr).norm(), 1e-10 * xr.norm());
  EXPECT_GT(xr.norm(), 1e-5);  // it moved
}

TEST(RomCsd, ZeroRomAndNoCorrectionIsTheFreeStructure) {
  test::Random rng(42);
  ArxModel rom = small_rom(rng);
  for (auto& b : rom.b) b.setZero();
  rom.intercept.setZero();
  const auto model = two_modes();
  RomCsdMarcher mts(model, rom, 1e-4);
  structure::SilmsIntegrator free(model, 1e-4);
  mts.reset(Eigen::Vector2d(0.001, 0.0), Eigen::Vector2d(0.0, 0.1));
  free.reset(Eigen::Vector2d(0.001, 0.0), Eigen::Vector2d(0.0, 0.1));
  mts.advance(300);
  for (int k = 0; k < 300; ++k) free.step(Eigen::VectorXd::Zero(2));
  EXPECT_EQ(mts.structure().xi(), free.xi());
}

TEST(RomCsd, RefusesMismatchedStepOrModeCount) {
  test::Random rng(43);
  const ArxModel rom = small_rom(rng);
  EXPECT_THROW(RomCsdMarcher(two_modes(), rom, 2e-4), InputError);
  structure::ModalModel three = two_modes();
  three.mass = Eigen::MatrixXd::Identity(3, 3);
  three.damping = Eigen::MatrixXd::Zero(3, 3);
  three.stiffness = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_THROW(RomCsdMarcher(three, rom, 1e-4), InputError);
  RomCsdMarcher ok(two_modes(), rom, 1e-4);
  EXPECT_THROW(ok.set_cfd_force(Eigen::Vector3d::Zero()), InputError);
}

}  // namespace
}  // namespace mtsflow::coupling
