// Static deformation under the store's weight and the generalized-force transfer.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/structure/static_deflection.hpp"
#include "engine/structure/surface_modes.hpp"
#include "structure_test_support.hpp"

namespace mtsflow::structure {
namespace {

using test::agard_model;
using test::input_error_of;

TEST(StaticDeformation, StoreWeightAtMidSemiSpanTipDeflections) {
  const ModalModel model = agard_model(4);
  const Vec3 attachment = test::store_attachment_m();
  EXPECT_NEAR(attachment.x, 0.636425, 1e-12);
  EXPECT_NEAR(attachment.y, 0.381, 1e-12);
  const Vec3 load{0.0, 0.0, -test::store_weight_n};
  const StaticDeflection deflection(model, attachment, load);
  const Vec3 tip_le = agard445::planform.point_m(agard445::planform.semi_span_m, 0.0);
  const Vec3 tip_te = agard445::planform.point_m(agard445::planform.semi_span_m, 1.0);
  const double le = deflection.deflection_z_m(tip_le);
  const double te = deflection.deflection_z_m(tip_te);
  const double at_load = deflection.deflection_z_m(attachment);
  std::printf("store weight %.4f N at (%.6f, %.3f): xi = [%.6e %.6e %.6e %.6e]\n",
              test::store_weight_n, attachment.x, attachment.y, deflection.xi()(0),
              deflection.xi()(1), deflection.xi()(2), deflection.xi()(3));
  std::printf("deflection: tip LE %.4f mm, tip TE %.4f mm, at the load %.4f mm\n", 1e3 * le,
              1e3 * te, 1e3 * at_load);
  RecordProperty("tip_le_mm", test::sci(1e3 * le));
  RecordProperty("tip_te_mm", test::sci(1e3 * te));
  // Downward everywhere it matters; the tip bends more than the load point.
  EXPECT_LT(le, 0.0);
  EXPECT_LT(te, 0.0);
  EXPECT_LT(at_load, 0.0);
  EXPECT_LT(std::min(le, te), at_load);
  // Modal equilibrium: K xi = Phi(p)^T F, and the deflection at the load point is the
  // flexibility sum_i dz_i(p)^2 / k_i times F.
  const SurfaceModes at_point(model.shapes, std::vector<Vec3>{attachment});
  double flexibility = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double dz = at_point.dz()(0, i);
    EXPECT_NEAR(model.stiffness(i, i) * deflection.xi()(i), dz * load.z, 1e-9 * std::abs(load.z));
    flexibility += dz * dz / agard445::generalized_stiffness[i];
  }
  EXPECT_NEAR(at_load, flexibility * load.z, 1e-12);
  // Work of the load = strain energy * 2.
  EXPECT_NEAR(load.z * at_load, deflection.xi().dot(model.stiffness * deflection.xi()), 1e-12);
}

TEST(StaticDeformation, MaxwellBettiReciprocity) {
  const ModalModel model = agard_model(4);
  const Vec3 a = agard445::planform.point_m(0.2, 0.3), b = agard445::planform.point_m(0.7, 0.8);
  const Vec3 unit{0.0, 0.0, 1.0};
  const double ab = StaticDeflection(model, a, unit).deflection_z_m(b);
  const double ba = StaticDeflection(model, b, unit).deflection_z_m(a);
  EXPECT_NEAR(ab, ba, 1e-10 * std::abs(ab));  // two spline paths: round-off ~1e-12
}

TEST(StaticDeformation, SingularStiffnessNamesKey) {
  ModalModel model = agard_model(2);
  model.stiffness(1, 1) = 0.0;  // a rigid-body mode
  ModalKeys keys;
  keys.stiffness = "wing.stiffness";
  EXPECT_HAS_SUBSTR(input_error_of([&] {
                      StaticDeflection d(model, test::store_attachment_m(), {0.0, 0.0, -1.0}, keys);
                    }),
                    "wing.stiffness: singular generalized stiffness");
}

TEST(ModalGeneralizedForces, EqualVirtualWorkOfFaceForces) {
  const ModalModel model = agard_model(4);
  std::vector<Vec3> points, forces;
  for (int k = 0; k < 50; ++k) {
    const double s = k / 49.0;
    points.push_back(agard445::planform.point_m(0.76 * s, std::fmod(0.37 * k, 1.0)));
    forces.push_back({3.0 * std::sin(k * 1.0), -2.0 * std::cos(k * 0.3), 10.0 * std::cos(0.2 * k)});
  }
  const SurfaceModes surface(model.shapes, points);
  const Eigen::VectorXd q = surface.generalized_forces(forces);
  const Eigen::Vector4d virtual_xi(0.3, -1.1, 0.7, 0.05);
  const std::vector<Vec3> w = surface.displacements_m(virtual_xi);
  double work = 0.0;
  for (std::size_t f = 0; f < forces.size(); ++f) work += dot(forces[f], w[f]);
  EXPECT_NEAR(q.dot(virtual_xi), work, 1e-12 * std::abs(work));
  // In-plane forces do no work on out-of-plane shapes.
  std::vector<Vec3> in_plane = forces;
  for (Vec3& f : in_plane) f.z = 0.0;
  EXPECT_TRUE(surface.generalized_forces(in_plane).isZero(0.0));
  // The one-shot form agrees, and at the nodes the shapes are the table's.
  EXPECT_LT((generalized_forces(model.shapes, points, forces) - q).norm(), 1e-12 * q.norm());
  const SurfaceModes nodes(model.shapes, model.shapes.nodes_m);
  EXPECT_LT((nodes.dz() - model.shapes.dz).cwiseAbs().maxCoeff(), 1e-10 * 8.0);
  EXPECT_EQ(nodes.shape(120, 0).z, nodes.dz()(120, 0));
  EXPECT_THROW(surface.generalized_forces(std::vector<Vec3>(3)), RunError);
}

}  // namespace
}  // namespace mtsflow::structure
