// Wall transfer with the AGARD 445.6 plate-spline modes: Q = Phi^T F against an independent sum,
// the virtual work identity sum F . (Phi xi) = Q . xi, the nodes' own deflections and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "coupling_test_support.hpp"
#include "engine/core/error.hpp"
#include "engine/coupling/structural_transfer.hpp"
#include "engine/structure/plate_spline.hpp"
#include "tests/structure/structure_test_support.hpp"

namespace mtsflow::coupling {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// Points on (and slightly off, in z) the wing's planform, as wall vertices would be.
std::vector<Vec3> wall_points(test::Random& rng, int count) {
  const auto& planform = structure::agard445::planform;
  std::vector<Vec3> p;
  for (int i = 0; i < count; ++i) {
    const double y = planform.semi_span_m * rng.uniform();
    Vec3 x = planform.point_m(y, rng.uniform());
    x.z = 0.01 * rng.symmetric();
    p.push_back(x);
  }
  return p;
}

std::vector<Vec3> random_forces(test::Random& rng, std::size_t count) {
  std::vector<Vec3> f;
  for (std::size_t i = 0; i < count; ++i) f.push_back(rng.vec3(50.0));
  return f;
}

struct Fixture {
  structure::ModalModel model = structure::test::agard_model(4);
  test::Random rng{2024};
  std::vector<Vec3> points = wall_points(rng, 300);
  std::unique_ptr<WallTransfer> transfer =
      make_modal_wall_transfer(model.shapes, points, "structure.modes");
};

TEST(WallTransfer, GeneralizedForcesArePhiTransposeF) {
  Fixture f;
  ASSERT_EQ(f.transfer->mode_count(), 4);
  ASSERT_EQ(f.transfer->point_count(), f.points.size());
  // Phi from the plate spline directly, Phi_i(p) = (0, 0, dz_i(p)); Q_i = sum_p F_p . Phi_i(p).
  const structure::PlateSpline spline(f.model.shapes.nodes_m);
  const Eigen::MatrixXd dz = spline.interpolate(f.model.shapes.dz, f.points);
  const std::vector<Vec3> forces = random_forces(f.rng, f.points.size());
  const Eigen::VectorXd q = f.transfer->generalized_forces(forces);
  for (int i = 0; i < 4; ++i) {
    double expected = 0.0, scale = 0.0;
    for (std::size_t p = 0; p < f.points.size(); ++p) {
      const Vec3 phi{0.0, 0.0, dz(static_cast<Eigen::Index>(p), i)};
      expected += dot(forces[p], phi);
      scale += std::abs(dot(forces[p], phi));
    }
    EXPECT_NEAR(q(i), expected, 1e3 * eps * scale) << "mode " << i + 1;
  }
  // The same Phi through the displacements: Q_i = sum_p F_p . (Phi e_i)_p.
  std::vector<Vec3> w(f.points.size());
  for (int i = 0; i < 4; ++i) {
    f.transfer->displacements_m(Eigen::VectorXd::Unit(4, i), w);
    double expected = 0.0, scale = 0.0;
    for (std::size_t p = 0; p < w.size(); ++p) {
      expected += dot(forces[p], w[p]);
      scale += std::abs(dot(forces[p], w[p]));
    }
    EXPECT_NEAR(q(i), expected, 1e3 * eps * scale) << "mode " << i + 1;
  }
}

TEST(WallTransfer, VirtualWorkIdentity) {
  Fixture f;
  std::vector<Vec3> w(f.points.size());
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Vec3> forces = random_forces(f.rng, f.points.size());
    Eigen::VectorXd xi(4);
    for (int i = 0; i < 4; ++i) xi(i) = 0.1 * f.rng.symmetric();
    f.transfer->displacements_m(xi, w);
    double work = 0.0, scale = 0.0;
    for (std::size_t p = 0; p < w.size(); ++p) {
      work += dot(forces[p], w[p]);
      scale += norm(forces[p]) * norm(w[p]);
    }
    const Eigen::VectorXd q = f.transfer->generalized_forces(forces);
    EXPECT_NEAR(work, q.dot(xi), 1e3 * eps * scale) << "trial " << trial;
    EXPECT_GT(std::abs(work), 1e-6 * scale);  // not a trivially zero work
  }
}

TEST(WallTransfer, InterpolatesTheTabulatedShapesAtTheNodes) {
  const structure::ModalModel model = structure::test::agard_model(4);
  const auto transfer = make_modal_wall_transfer(model.shapes, model.shapes.nodes_m, "modes");
  const Eigen::Vector4d xi(1.0, -0.5, 0.25, 2.0);
  std::vector<Vec3> w(model.shapes.nodes_m.size());
  transfer->displacements_m(xi, w);
  const Eigen::VectorXd expected = model.shapes.dz * xi;
  for (std::size_t n = 0; n < w.size(); ++n) {
    EXPECT_EQ(w[n].x, 0.0);
    EXPECT_EQ(w[n].y, 0.0);
    EXPECT_NEAR(w[n].z, expected(static_cast<Eigen::Index>(n)),
                1e-10 * expected.cwiseAbs().maxCoeff());
  }
}

TEST(WallTransfer, CountMismatchesAreErrors) {
  Fixture f;
  const std::vector<Vec3> short_forces(f.points.size() - 1);
  EXPECT_THROW(f.transfer->generalized_forces(short_forces), RunError);
  std::vector<Vec3> w(f.points.size());
  EXPECT_THROW(f.transfer->displacements_m(Eigen::VectorXd::Zero(3), w), RunError);
  std::vector<Vec3> short_w(f.points.size() + 1);
  EXPECT_THROW(f.transfer->displacements_m(Eigen::VectorXd::Zero(4), short_w), RunError);
  structure::ModeShapes bad = f.model.shapes;
  bad.nodes_m.pop_back();  // a node without its position
  EXPECT_THROW(make_modal_wall_transfer(bad, f.points, "structure.modes"), InputError);
}

}  // namespace
}  // namespace mtsflow::coupling
