// Gmsh generators: volumes, markers on the right surfaces, determinism, .msh round trip,
// validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include "engine/core/error.hpp"
#include "gmsh_test_support.hpp"
#include "io/gmsh/gmsh_generate.hpp"
#include "io/gmsh/gmsh_read.hpp"

namespace mtsflow::io {
namespace {

using mesh::Mesh;

// Same mesh; points equal bit for bit, or within `ulps` units in the last place.
void expect_identical(const Mesh& a, const Mesh& b, double ulps = 0.0) {
  ASSERT_EQ(a.point_count(), b.point_count());
  ASSERT_EQ(a.cell_count(), b.cell_count());
  ASSERT_EQ(a.boundary_face_count(), b.boundary_face_count());
  ASSERT_EQ(a.marker_count(), b.marker_count());
  for (mesh::Index p = 0; p < a.point_count(); ++p) {
    if (ulps == 0.0) {
      ASSERT_EQ(a.point(p), b.point(p)) << p;
      continue;
    }
    const Vec3 d = a.point(p) - b.point(p);
    const double tol = ulps * 2.3e-16 * std::max(1.0, norm(a.point(p)));
    ASSERT_LE(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}), tol) << p;
  }
  EXPECT_TRUE(std::ranges::equal(a.cell_types(), b.cell_types()));
  EXPECT_TRUE(std::ranges::equal(a.cell_offsets(), b.cell_offsets()));
  EXPECT_TRUE(std::ranges::equal(a.cell_nodes(), b.cell_nodes()));
  for (mesh::Index f = 0; f < a.boundary_face_count(); ++f) {
    ASSERT_TRUE(std::ranges::equal(a.boundary_face(f), b.boundary_face(f))) << f;
    ASSERT_EQ(a.marker_name(a.boundary_face_marker(f)), b.marker_name(b.boundary_face_marker(f)));
  }
}

std::string input_error(auto&& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

const GmshBoxSpec box{{-1.0, 0.0, 0.5}, {1.0, 0.5, 1.5}, 0.2};

TEST(GmshGenerateBox, VolumeMarkersAndFacePlanes) {
  const Mesh m = generate_gmsh_box(box);
  EXPECT_EQ(m.cell_type_counts()[0], m.cell_count());
  EXPECT_GT(test::min_cell_volume(m), 0.0);
  EXPECT_NEAR(test::total_volume(m), 1.0, 1e-12);
  // Every vertex of a face on marker "xmin" has x = min.x, and so on.
  const char* names[3][2] = {{"xmin", "xmax"}, {"ymin", "ymax"}, {"zmin", "zmax"}};
  const double lo[3] = {box.min_m.x, box.min_m.y, box.min_m.z};
  const double hi[3] = {box.max_m.x, box.max_m.y, box.max_m.z};
  ASSERT_EQ(m.marker_count(), 6);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const mesh::Index marker = m.find_marker(names[axis][side]);
      ASSERT_GE(marker, 0) << names[axis][side];
      int faces = 0;
      for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) {
        if (m.boundary_face_marker(f) != marker) continue;
        ++faces;
        for (mesh::Index v : m.boundary_face(f)) {
          const Vec3& p = m.point(v);
          const double coordinate = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
          EXPECT_NEAR(coordinate, side == 0 ? lo[axis] : hi[axis], 1e-12) << names[axis][side];
        }
      }
      EXPECT_GT(faces, 0) << names[axis][side];
    }
  }
}

TEST(GmshGenerateBox, DeterministicAndRoundTripsThroughMsh) {
  const auto file = test::scratch("generated_box.msh");
  const Mesh a = generate_gmsh_box(box, file);
  const Mesh b = generate_gmsh_box(box);
  expect_identical(a, b);
  ASSERT_TRUE(std::filesystem::exists(file));
  // ASCII .msh keeps 16 significant digits: the coordinates read back agree to an ulp or two.
  expect_identical(a, read_msh(file), 2.0);
}

TEST(GmshGenerateBox, ConcurrentCallsAreSerialised) {
  Mesh a, b;
  std::thread first([&] { a = generate_gmsh_box(box); });
  std::thread second([&] { b = generate_gmsh_box(box); });
  first.join();
  second.join();
  expect_identical(a, b);
}

TEST(GmshGenerateBox, EstimateIsTheRightOrder) {
  const Mesh m = generate_gmsh_box(box);
  const double estimate = estimated_cell_count(box);
  EXPECT_GT(m.cell_count(), 0.5 * estimate);
  EXPECT_LT(m.cell_count(), 20.0 * estimate);
}

TEST(GmshGenerateBox, BadParametersAreNamed) {
  GmshBoxSpec zero = box;
  zero.size_m = 0.0;
  EXPECT_NE(input_error([&] { generate_gmsh_box(zero); }).find("size_m = 0"), std::string::npos);
  GmshBoxSpec tiny = box;
  tiny.size_m = 1e-4;
  const std::string message = input_error([&] { generate_gmsh_box(tiny); });
  EXPECT_NE(message.find("increase size_m"), std::string::npos) << message;
  GmshBoxSpec flat = box;
  flat.max_m.y = flat.min_m.y;
  EXPECT_NE(input_error([&] { generate_gmsh_box(flat); }).find("max_m.y"), std::string::npos);
}

const GmshSphereShellSpec shell{{0.5, -0.25, 1.0}, 0.5, 1.5, 0.3, 0.0};

double shell_volume(const GmshSphereShellSpec& s) {
  return 4.0 / 3.0 * std::numbers::pi *
         (std::pow(s.radius_outer_m, 3) - std::pow(s.radius_inner_m, 3));
}

// Every vertex of the marker's faces lies on the sphere of that radius.
int expect_on_sphere(const Mesh& m, const std::string& marker, double radius) {
  const mesh::Index id = m.find_marker(marker);
  EXPECT_GE(id, 0) << marker;
  int faces = 0;
  for (mesh::Index f = 0; f < m.boundary_face_count(); ++f) {
    if (m.boundary_face_marker(f) != id) continue;
    ++faces;
    for (mesh::Index v : m.boundary_face(f)) {
      EXPECT_NEAR(norm(m.point(v) - shell.centre_m), radius, 1e-9 * radius) << marker;
    }
  }
  return faces;
}

TEST(GmshGenerateSphereShell, VolumeAndMarkers) {
  const Mesh m = generate_gmsh_sphere_shell(shell);
  EXPECT_EQ(m.cell_type_counts()[0], m.cell_count());
  EXPECT_GT(test::min_cell_volume(m), 0.0);
  // Flat facets cut the curved spheres; at size 0.3 this costs about 2 % of the volume.
  EXPECT_NEAR(test::total_volume(m) / shell_volume(shell), 1.0, 0.03);
  EXPECT_EQ(m.marker_count(), 2);
  EXPECT_GT(expect_on_sphere(m, "wall", shell.radius_inner_m), 0);
  EXPECT_GT(expect_on_sphere(m, "overset", shell.radius_outer_m), 0);
}

TEST(GmshGenerateSphereShell, FinerNearTheWall) {
  GmshSphereShellSpec graded = shell;
  graded.size_wall_m = 0.1;
  const Mesh uniform = generate_gmsh_sphere_shell(shell);
  const Mesh m = generate_gmsh_sphere_shell(graded);
  EXPECT_GT(expect_on_sphere(m, "wall", shell.radius_inner_m),
            4 * expect_on_sphere(uniform, "wall", shell.radius_inner_m));
  EXPECT_NEAR(test::total_volume(m) / shell_volume(shell), 1.0, 0.03);
  EXPECT_GT(test::min_cell_volume(m), 0.0);
}

TEST(GmshGenerateSphereShell, Deterministic) {
  GmshSphereShellSpec graded = shell;
  graded.size_wall_m = 0.15;
  expect_identical(generate_gmsh_sphere_shell(graded), generate_gmsh_sphere_shell(graded));
}

TEST(GmshGenerateSphereShell, BadParametersAreNamed) {
  GmshSphereShellSpec inverted = shell;
  inverted.radius_outer_m = 0.25;
  EXPECT_NE(input_error([&] {
              generate_gmsh_sphere_shell(inverted);
            }).find("radius_outer_m must exceed radius_inner_m"),
            std::string::npos);
  GmshSphereShellSpec tiny_wall = shell;
  tiny_wall.size_wall_m = 1e-4;
  EXPECT_NE(
      input_error([&] { generate_gmsh_sphere_shell(tiny_wall); }).find("increase size_wall_m"),
      std::string::npos);
  GmshSphereShellSpec negative = shell;
  negative.size_wall_m = -1.0;
  EXPECT_NE(input_error([&] { generate_gmsh_sphere_shell(negative); }).find("size_wall_m = -1"),
            std::string::npos);
}

}  // namespace
}  // namespace mtsflow::io
