// Pressure loads per body: agreement with flow::pressure_loads, closed surfaces under uniform and
// linear pressure, the moment transfer and the body frame.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "coupling_test_support.hpp"
#include "engine/core/error.hpp"
#include "engine/coupling/body_loads.hpp"
#include "engine/flow/forces.hpp"
#include "engine/rigid/attitude.hpp"
#include "engine/rigid/frames.hpp"

namespace mtsflow::coupling {
namespace {

using test::BoxSurface;
using test::make_box_surface;
using test::max_abs;

const std::vector<std::string> box_markers{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
constexpr double eps = std::numeric_limits<double>::epsilon();

/// Primitive states with pressure p(x) (the other components are not used by the loads).
template <class P>
std::vector<flow::State5> states(const mesh::Mesh& m, P&& p) {
  std::vector<flow::State5> w;
  for (const Vec3& x : m.points()) w.push_back({1.2, 0.0, 0.0, 0.0, p(x)});
  return w;
}

/// The box surface seen from outside: the same vertices with the area shares reversed, out of
/// the fluid around the box and into the box, as for a body immersed in the fluid.
std::vector<mesh::BoundaryMetrics> reversed(std::vector<mesh::BoundaryMetrics> boundary) {
  for (mesh::BoundaryMetrics& b : boundary)
    for (Vec3& s : b.area) s = -s;
  return boundary;
}

/// Round-off bound of a serial sum of n terms: (n + 10) eps sum |term| (n - 1 for the additions,
/// a few for the rounding of each term).
struct Scale {
  double force = 0.0, moment = 0.0, terms = 0.0;
  double force_tolerance() const { return (terms + 10.0) * eps * force; }
  double moment_tolerance() const { return (terms + 10.0) * eps * moment; }
};
Scale scale_of(const std::vector<mesh::BoundaryMetrics>& boundary, const mesh::Mesh& m,
               const std::vector<flow::State5>& w, double p_inf, const Vec3& x_ref) {
  Scale s;
  for (const mesh::BoundaryMetrics& b : boundary) {
    const std::vector<Vec3> f = nodal_pressure_forces(b, w, p_inf);
    for (std::size_t k = 0; k < f.size(); ++k) {
      s.force += norm(f[k]);
      s.moment += norm(m.points()[b.vertices[k]] - x_ref) * norm(f[k]);
      s.terms += 1.0;
    }
  }
  return s;
}

const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();

TEST(BodyLoads, NodalForcesSumToPressureLoadsBitForBit) {
  test::Random rng(7);
  const BoxSurface box = make_box_surface(mesh::BoxPattern::mixed,
                                          test::turned(0.4, {1.0, 2.0, -0.5}), {0.3, -1.0, 2.0});
  const auto w = states(box.mesh, [&](const Vec3&) { return 9e4 + 2e4 * rng.uniform(); });
  const double p_inf = 1.01325e5;
  const Vec3 c{0.7, -0.2, 1.9};
  flow::Loads sum;  // as app/flow_common.cpp wall_loads adds the markers
  for (const mesh::BoundaryMetrics& b : box.dual.boundary) {
    const flow::Loads reference = flow::pressure_loads(b, box.mesh.points(), w, p_inf, c);
    const BodyLoads l =
        body_loads(box.mesh.points(), b.vertices, nodal_pressure_forces(b, w, p_inf), c, identity);
    EXPECT_EQ(l.force_cfd_n, reference.force_n) << b.marker;
    EXPECT_EQ(l.moment_cfd_n_m, reference.moment_n_m) << b.marker;
    sum.force_n += reference.force_n;
    sum.moment_n_m += reference.moment_n_m;
  }
  const BodyLoads all = body_pressure_loads({"box", box_markers, c}, box.dual.boundary,
                                            box.mesh.points(), w, p_inf, identity);
  EXPECT_EQ(all.force_cfd_n, sum.force_n);
  EXPECT_EQ(all.moment_cfd_n_m, sum.moment_n_m);
  EXPECT_GT(norm(sum.force_n), 1.0);  // the random field does load the box
}

// A closed planar-faced surface: sum S_b,i = 0, and the vertex shares of a planar triangle or
// rectangle (A/3, A/4) integrate x x n exactly, so sum x_i x S_b,i = oint x x n dA = 0 too.
TEST(BodyLoads, UniformPressureOnAClosedBoxGivesNoLoad) {
  for (const auto pattern :
       {mesh::BoxPattern::tet, mesh::BoxPattern::pyramid, mesh::BoxPattern::prism,
        mesh::BoxPattern::hex, mesh::BoxPattern::mixed}) {
    const BoxSurface box =
        make_box_surface(pattern, test::turned(0.7, {0.3, -1.0, 0.8}), {-2.0, 0.5, 1.0});
    const auto w = states(box.mesh, [](const Vec3&) { return 1.3e5; });
    const double p_inf = 1e5;
    const Vec3 c{0.4, 0.1, -0.3};
    const BodyLoads l = body_pressure_loads({"box", box_markers, c}, box.dual.boundary,
                                            box.mesh.points(), w, p_inf, identity);
    const Scale s = scale_of(box.dual.boundary, box.mesh, w, p_inf, c);
    EXPECT_LE(max_abs(l.force_cfd_n), s.force_tolerance()) << static_cast<int>(pattern);
    EXPECT_LE(max_abs(l.moment_cfd_n_m), s.moment_tolerance()) << static_cast<int>(pattern);
  }
}

// p = p0 + a z: oint p n dA = a V e_z over the box's outward normals, and the vertex shares
// integrate the linear p exactly on each planar triangle or rectangle, so the discrete sum is the
// exact integral up to round-off. Seen from outside (a body immersed in the fluid, normals into
// the body) the force is the buoyancy -a V e_z (a = -rho g: rho g V upward). The moment's
// integrand (x - x_ref) p is quadratic, which the vertex shares do not integrate exactly in
// general; on a box the quadratic parts of opposite faces (same triangulation, translated)
// cancel, leaving the exact V (c - x_ref) x F.
TEST(BodyLoads, LinearPressureOnAClosedBoxGivesTheBuoyancy) {
  for (const auto pattern :
       {mesh::BoxPattern::tet, mesh::BoxPattern::pyramid, mesh::BoxPattern::prism,
        mesh::BoxPattern::hex, mesh::BoxPattern::mixed}) {
    const BoxSurface box =
        make_box_surface(pattern, test::turned(-0.5, {1.0, 0.2, 0.4}), {0.5, 1.5, -0.7});
    const double p0 = 1.1e5, a = -1.225 * 9.80665 * 1e3, p_inf = 1e5;
    const auto w = states(box.mesh, [&](const Vec3& x) { return p0 + a * x.z; });
    const Vec3 c{0.2, 0.9, -0.1};
    const std::vector<mesh::BoundaryMetrics> outside = reversed(box.dual.boundary);
    const BodyLoads l = body_pressure_loads({"box", box_markers, c}, outside, box.mesh.points(), w,
                                            p_inf, identity);
    const Vec3 buoyancy{0.0, 0.0, -a * box.volume_m3};
    const Scale s = scale_of(outside, box.mesh, w, p_inf, c);
    EXPECT_LE(max_abs(l.force_cfd_n - buoyancy), s.force_tolerance()) << static_cast<int>(pattern);
    EXPECT_LE(max_abs(l.moment_cfd_n_m - cross(box.centroid_m - c, buoyancy)), s.moment_tolerance())
        << static_cast<int>(pattern);
    // The errors in units of eps sum |term|, rounded up (recorded; measured: 1, the bound ~ n).
    const std::string p = std::to_string(static_cast<int>(pattern));
    RecordProperty(
        "force_error_eps_" + p,
        static_cast<int>(std::ceil(max_abs(l.force_cfd_n - buoyancy) / (eps * s.force))));
    RecordProperty(
        "moment_error_eps_" + p,
        static_cast<int>(std::ceil(max_abs(l.moment_cfd_n_m - cross(box.centroid_m - c, buoyancy)) /
                                   (eps * s.moment))));
    RecordProperty("terms", static_cast<int>(s.terms));
  }
}

TEST(BodyLoads, MomentTransfer) {
  test::Random rng(11);
  const BoxSurface box =
      make_box_surface(mesh::BoxPattern::tet, test::turned(0.2, {0.0, 1.0, 1.0}), {1.0, 1.0, 1.0});
  const auto w = states(box.mesh, [&](const Vec3&) { return 1e5 * (1.0 + 0.1 * rng.symmetric()); });
  const Vec3 r1{0.1, 0.2, 0.3}, r2{-1.5, 2.0, 0.7};
  const Body body{"box", {"zmin", "xmax"}, r1};
  const BodyLoads l1 =
      body_pressure_loads(body, box.dual.boundary, box.mesh.points(), w, 1e5, identity);
  const BodyLoads l2 = body_pressure_loads({"box", body.markers, r2}, box.dual.boundary,
                                           box.mesh.points(), w, 1e5, identity);
  EXPECT_EQ(l1.force_cfd_n, l2.force_cfd_n);
  const Scale s = scale_of(box.dual.boundary, box.mesh, w, 1e5, r2);
  EXPECT_LE(max_abs(transfer_moment(l1.moment_cfd_n_m, l1.force_cfd_n, r1, r2) - l2.moment_cfd_n_m),
            s.moment_tolerance());
  EXPECT_GT(norm(l2.moment_cfd_n_m - l1.moment_cfd_n_m), 1.0);
}

TEST(BodyLoads, BodyFrameIsTheRotatedCfdFrame) {
  test::Random rng(13);
  const BoxSurface box = make_box_surface(mesh::BoxPattern::hex, identity, {});
  const auto w = states(box.mesh, [&](const Vec3&) { return 1e5 * (1.0 + 0.1 * rng.symmetric()); });
  rigid::RigidState s;
  s.attitude = rigid::make_attitude(rigid::AttitudeKind::quaternion, 0.3, -0.2, 1.1);
  const Eigen::Matrix3d r = cfd_to_body(s);
  const BodyLoads l = body_pressure_loads({"box", {"xmin", "zmax"}, {0.5, 0.5, 0.5}},
                                          box.dual.boundary, box.mesh.points(), w, 1e5, r);
  EXPECT_EQ(l.force_body_n, rigid::to_vec3(r * rigid::to_eigen(l.force_cfd_n)));
  EXPECT_EQ(l.moment_body_n_m, rigid::to_vec3(r * rigid::to_eigen(l.moment_cfd_n_m)));
  // CFD -> body = (T R)^T: back to CFD axes by body_to_cfd, a proper rotation.
  const Eigen::Matrix3d back = rigid::body_to_cfd(rigid::body_to_earth(s.attitude));
  EXPECT_LT((back * r - identity).norm(), 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
  // Level flight (zero attitude): body x forward = CFD -x, body z down = CFD -z.
  const Eigen::Matrix3d level = cfd_to_body(rigid::RigidState{});
  EXPECT_EQ(level * Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(-1.0, 0.0, 0.0));
  EXPECT_EQ(level * Eigen::Vector3d(0.0, 1.0, 0.0), Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_EQ(level * Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(0.0, 0.0, -1.0));
  // Pitched nose-up by theta: a lift (CFD +z) has the body components (sin theta, 0, -cos theta),
  // forward and up (-z) in the body.
  rigid::RigidState pitched;
  pitched.attitude = rigid::make_attitude(rigid::AttitudeKind::euler, 0.0, 0.25, 0.0);
  const Eigen::Vector3d lift = cfd_to_body(pitched) * Eigen::Vector3d(0.0, 0.0, 1.0);
  EXPECT_LT((lift - Eigen::Vector3d(std::sin(0.25), 0.0, -std::cos(0.25))).norm(), 1e-15);
}

TEST(BodyLoads, Errors) {
  const BoxSurface box =
      make_box_surface(mesh::BoxPattern::tet, identity, {}, {1, 1, 1}, {2, 2, 2});
  const auto w = states(box.mesh, [](const Vec3&) { return 1e5; });
  const auto error_of = [&](const Body& b) -> std::string {
    try {
      body_pressure_loads(b, box.dual.boundary, box.mesh.points(), w, 1e5, identity);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return {};
  };
  EXPECT_EQ(error_of({"store", {"zmin", "wing"}, {}}),
            "body 'store': expected a marker of the grid (xmin, xmax, ymin, ymax, zmin, zmax), "
            "found 'wing'");
  EXPECT_EQ(error_of({"store", {"zmin", "zmin"}, {}}), "body 'store': marker 'zmin' listed twice");
  EXPECT_EQ(error_of({"store", {}, {}}), "body 'store': expected wall markers");
  const mesh::BoundaryMetrics& b = box.dual.boundary[0];
  const std::vector<Vec3> one(1);
  EXPECT_THROW(body_loads(box.mesh.points(), b.vertices, one, {}, identity), RunError);
}

}  // namespace
}  // namespace mtsflow::coupling
