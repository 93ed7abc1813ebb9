// Case files read into the typed Case, and every class of error they can contain.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/error.hpp"
#include "io/case/case.hpp"

namespace mtsflow::io {
namespace {

namespace fs = std::filesystem;

// Line numbers matter below: the text starts on line 1.
constexpr const char* valid_case = R"([case]
name = "demo"
description = "Two grids."

[time]
step_s = 0.01
steps = 20

[output]
directory = "results"
write_every_steps = 5

[[grid]]
name = "background"
[grid.mesh]
source = "structured_box"
element = "mixed"
min_m = [-1, -1, -1]
max_m = [1.0, 1.0, 2.0]
cells = [8, 8, 16]
perturbation = 0.1

[[grid]]
name = "body"
[grid.mesh]
source = "gmsh_sphere_shell"
size_m = 0.12
centre_m = [0, 0, 0.5]
radius_inner_m = 0.25
radius_outer_m = 0.8
[grid.motion]
kind = "rigid"
velocity_m_per_s = [0, 0, -1]
angular_velocity_rad_per_s = [0, 0.5, 0]
centre_m = [0, 0, 0.5]
)";

/// The InputError message for `text`, or a failure when it parses.
std::string error_of(const std::string& text, const fs::path& file = "dir/bad.toml") {
  try {
    parse_case(text, file);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {};
}

/// valid_case with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = valid_case;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in:\n" << message;
}

TEST(CaseFile, ValidCaseRoundTrips) {
  const Case c = parse_case(valid_case, "somewhere/case.toml");
  const fs::path folder = fs::absolute("somewhere").lexically_normal();
  EXPECT_EQ(c.file, fs::path("somewhere/case.toml"));
  EXPECT_EQ(c.folder, folder);
  EXPECT_EQ(c.name, "demo");
  EXPECT_EQ(c.description, "Two grids.");
  EXPECT_DOUBLE_EQ(c.step_s, 0.01);
  EXPECT_EQ(c.steps, 20);
  EXPECT_EQ(c.output_directory, folder / "results");
  EXPECT_EQ(c.write_every_steps, 5);
  EXPECT_EQ(c.checkpoint_every_steps, 0);
  ASSERT_EQ(c.grids.size(), 2u);

  const GridSpec& bg = c.grids[0];
  EXPECT_EQ(bg.name, "background");
  EXPECT_EQ(bg.mesh.source, MeshSource::structured_box);
  EXPECT_EQ(bg.mesh.element, mesh::BoxPattern::mixed);
  EXPECT_EQ(bg.mesh.min_m, (Vec3{-1, -1, -1}));
  EXPECT_EQ(bg.mesh.max_m, (Vec3{1, 1, 2}));
  EXPECT_EQ(bg.mesh.cells, (std::array<int, 3>{8, 8, 16}));
  EXPECT_DOUBLE_EQ(bg.mesh.perturbation, 0.1);
  EXPECT_EQ(bg.motion, mesh::MotionKind::fixed);
  EXPECT_EQ(bg.rigid.velocity_m_per_s, Vec3{});

  const GridSpec& body = c.grids[1];
  EXPECT_EQ(body.name, "body");
  EXPECT_EQ(body.mesh.source, MeshSource::gmsh_sphere_shell);
  EXPECT_DOUBLE_EQ(body.mesh.size_m, 0.12);
  EXPECT_EQ(body.mesh.centre_m, (Vec3{0, 0, 0.5}));
  EXPECT_DOUBLE_EQ(body.mesh.radius_inner_m, 0.25);
  EXPECT_DOUBLE_EQ(body.mesh.radius_outer_m, 0.8);
  EXPECT_EQ(body.motion, mesh::MotionKind::rigid);
  EXPECT_EQ(body.rigid.velocity_m_per_s, (Vec3{0, 0, -1}));
  EXPECT_EQ(body.rigid.angular_velocity_rad_per_s, (Vec3{0, 0.5, 0}));
  EXPECT_EQ(body.rigid.centre_m, (Vec3{0, 0, 0.5}));
  EXPECT_EQ(to_string(body.mesh.source), "gmsh_sphere_shell");
}

TEST(CaseFile, DefaultsApplied) {
  const Case c = parse_case(R"([case]
name = "minimal"
[time]
step_s = 1
steps = 1
[[grid]]
name = "g"
mesh = { source = "structured_box", min_m = [0, 0, 0], max_m = [1, 1, 1], cells = [1, 2, 3] }
)",
                            "/cases/min/case.toml");
  EXPECT_EQ(c.description, "");
  EXPECT_DOUBLE_EQ(c.step_s, 1.0);
  EXPECT_EQ(c.output_directory, fs::path("/cases/min/output"));
  EXPECT_EQ(c.write_every_steps, 1);
  EXPECT_EQ(c.checkpoint_every_steps, 0);
  ASSERT_EQ(c.grids.size(), 1u);
  EXPECT_EQ(c.grids[0].mesh.element, mesh::BoxPattern::tet);
  EXPECT_EQ(c.grids[0].mesh.cells, (std::array<int, 3>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(c.grids[0].mesh.perturbation, 0.0);
  EXPECT_EQ(c.grids[0].motion, mesh::MotionKind::fixed);
}

TEST(CaseFileErrors, MalformedToml) {
  const std::string m = error_of(edited("steps = 20", "steps = = 20"));
  expect_contains(m, "dir/bad.toml:7:");
  expect_contains(m, "malformed TOML");
}

TEST(CaseFileErrors, UnknownKeyWithSuggestion) {
  const std::string m = error_of(edited("step_s = 0.01", "stpe_s = 0.01"));
  expect_contains(m, "dir/bad.toml:6:1: unknown key 'time.stpe_s'; did you mean 'step_s'?");
  // the real key is now missing too, reported at its table
  expect_contains(m, "dir/bad.toml:5:1: key 'time.step_s' is missing: expected a float > 0");
}

TEST(CaseFileErrors, UnknownKeyInGridWithSuggestion) {
  const std::string m = error_of(edited("size_m = 0.12", "sise_m = 0.12"));
  expect_contains(m,
                  "dir/bad.toml:27:1: unknown key 'grid[1].mesh.sise_m'; did you mean "
                  "'size_m'?");
}

TEST(CaseFileErrors, UnknownKeyFarFromAnyHasNoSuggestion) {
  const std::string m = error_of(edited("steps = 20", "steps = 20\ncolour = \"red\""));
  expect_contains(m, "dir/bad.toml:8:1: unknown key 'time.colour'");
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
}

TEST(CaseFileErrors, WrongType) {
  const std::string m = error_of(edited("steps = 20", "steps = 20.5"));
  EXPECT_EQ(m, "dir/bad.toml:7:9: key 'time.steps': expected an integer >= 1, found a float 20.5");
  const std::string s = error_of(edited("step_s = 0.01", "step_s = \"0.01\""));
  EXPECT_EQ(s,
            "dir/bad.toml:6:10: key 'time.step_s': expected a float > 0, found a string "
            "\"0.01\"");
}

TEST(CaseFileErrors, OutOfRange) {
  const std::string m = error_of(edited("size_m = 0.12", "size_m = -0.1"));
  EXPECT_EQ(m, "dir/bad.toml:27:10: key 'grid[1].mesh.size_m': expected a float > 0, found -0.1");
  const std::string p = error_of(edited("perturbation = 0.1", "perturbation = 0.5"));
  EXPECT_EQ(p,
            "dir/bad.toml:21:16: key 'grid[0].mesh.perturbation': expected a float in "
            "[0, 0.3], found 0.5");
  const std::string c = error_of(edited("cells = [8, 8, 16]", "cells = [8, 0, 16]"));
  EXPECT_EQ(c,
            "dir/bad.toml:20:9: key 'grid[0].mesh.cells': expected an array of 3 integers "
            "in [1, 1000000], found [8, 0, 16]");
}

TEST(CaseFileErrors, BadEnumValueWithSuggestion) {
  const std::string m = error_of(edited("\"mixed\"", "\"mixd\""));
  expect_contains(m,
                  "dir/bad.toml:17:11: key 'grid[0].mesh.element': expected one of 'tet', "
                  "'pyramid', 'prism', 'hex', 'mixed', found \"mixd\"; did you mean 'mixed'?");
}

TEST(CaseFileErrors, MissingRequiredKey) {
  const std::string m = error_of(edited("name = \"demo\"\n", ""));
  EXPECT_EQ(m,
            "dir/bad.toml:1:1: key 'case.name' is missing: expected a non-empty string "
            "(required)");
}

TEST(CaseFileErrors, MissingRequiredTableAndAnythingToRun) {
  const std::string m = error_of("[case]\nname = \"x\"\n");
  expect_contains(m, "key 'time' is missing: expected a table (required)");
  expect_contains(m,
                  "expected at least one of [[grid]], [structure], [rigid] or [rom], found none");
}

TEST(CaseFileErrors, DuplicateGridName) {
  const std::string m = error_of(edited("name = \"body\"", "name = \"background\""));
  EXPECT_EQ(m,
            "dir/bad.toml:24:8: key 'grid[1].name': expected a unique grid name, found "
            "\"background\" again (first used by grid[0])");
}

TEST(CaseFileErrors, KeyNotUsedBySource) {
  const std::string m =
      error_of(edited("source = \"structured_box\"", "source = \"gmsh_box\"\nsize_m = 0.5"));
  expect_contains(m,
                  "dir/bad.toml:18:1: key 'grid[0].mesh.element' is not used when source = "
                  "'gmsh_box'");
  expect_contains(m,
                  "dir/bad.toml:21:1: key 'grid[0].mesh.cells' is not used when source = "
                  "'gmsh_box'");
  expect_contains(m,
                  "dir/bad.toml:22:1: key 'grid[0].mesh.perturbation' is not used when "
                  "source = 'gmsh_box'");
}

TEST(CaseFileErrors, KeyNeededBySourceMissing) {
  const std::string m = error_of(edited("size_m = 0.12\n", ""));
  EXPECT_EQ(m,
            "dir/bad.toml:25:1: key 'grid[1].mesh.size_m' is missing: expected a float > 0 "
            "(required when source = 'gmsh_sphere_shell')");
}

TEST(CaseFileErrors, MotionKeysNeedRigidKind) {
  const std::string m = error_of(edited("kind = \"rigid\"", "kind = \"fixed\""));
  expect_contains(m,
                  "dir/bad.toml:33:1: key 'grid[1].motion.velocity_m_per_s' is not used "
                  "when kind = 'fixed'");
}

TEST(CaseFileErrors, BoxCornersAndRadii) {
  const std::string m = error_of(edited("max_m = [1.0, 1.0, 2.0]", "max_m = [1.0, -1.0, 2.0]"));
  EXPECT_EQ(m,
            "dir/bad.toml:19:9: key 'grid[0].mesh.max_m': expected every component > min_m "
            "[-1, -1, -1], found [1, -1, 2]");
  const std::string r = error_of(edited("radius_outer_m = 0.8", "radius_outer_m = 0.2"));
  EXPECT_EQ(r,
            "dir/bad.toml:30:18: key 'grid[1].mesh.radius_outer_m': expected a float > "
            "radius_inner_m (0.25), found 0.2");
}

TEST(CaseFile, DeformMotionIsRead) {
  const Case c = parse_case(edited(R"(kind = "rigid"
velocity_m_per_s = [0, 0, -1]
angular_velocity_rad_per_s = [0, 0.5, 0]
centre_m = [0, 0, 0.5])",
                                   R"(kind = "deform"
box_min_m = [-0.5, -0.5, 0.0]
box_max_m = [0.5, 0.5, 1.0]
amplitude_m = 0.02
frequency_hz = 5.0
direction = [1.0, 0.0, 0.0]
twist = 0.25)"),
                            "dir/ok.toml");
  const GridSpec& g = c.grids[1];
  EXPECT_EQ(g.motion, mesh::MotionKind::deform);
  EXPECT_EQ(to_string(g.motion), "deform");
  EXPECT_EQ(g.deform.min_m.z, 0.0);
  EXPECT_EQ(g.deform.max_m.x, 0.5);
  EXPECT_EQ(g.deform.amplitude_m, 0.02);
  EXPECT_EQ(g.deform.frequency_hz, 5.0);
  EXPECT_EQ(g.deform.direction.x, 1.0);
  EXPECT_EQ(g.deform.twist, 0.25);
}

// That the deformation keeps cells from folding is checked where the grid's motion is set up
// (motion::check_deformation, tests/motion): the reader checks the box's sides.
TEST(CaseFileErrors, DeformMotionNeedsABoxWithPositiveSides) {
  const std::string motion = R"(kind = "rigid"
velocity_m_per_s = [0, 0, -1]
angular_velocity_rad_per_s = [0, 0.5, 0]
centre_m = [0, 0, 0.5])";
  const std::string b = error_of(edited(motion, R"(kind = "deform"
box_min_m = [-0.5, -0.5, 0.0]
box_max_m = [0.5, -0.5, 1.0]
amplitude_m = 0.01
frequency_hz = 5.0)"));
  expect_contains(b,
                  "key 'grid[1].motion.box_max_m': expected every component > box_min_m "
                  "[-0.5, -0.5, 0], found [0.5, -0.5, 1]");
  const std::string k = error_of(edited(motion, R"(kind = "deform"
box_min_m = [-0.5, -0.5, 0.0]
box_max_m = [0.5, 0.5, 1.0]
frequency_hz = 5.0)"));
  expect_contains(k, "amplitude_m");
}

TEST(CaseFileErrors, MissingMeshFile) {
  const std::string m =
      error_of(edited("source = \"gmsh_sphere_shell\"\nsize_m = 0.12\ncentre_m = [0, 0, 0.5]\n"
                      "radius_inner_m = 0.25\nradius_outer_m = 0.8\n",
                      "source = \"file\"\nfile = \"meshes/body.msh\"\n"),
               "/nowhere/case.toml");
  EXPECT_EQ(m,
            "/nowhere/case.toml:27:8: key 'grid[1].mesh.file': expected an existing mesh "
            "file, found \"meshes/body.msh\" (resolved to '/nowhere/meshes/body.msh', which "
            "does not exist)");
}

TEST(CaseFileErrors, SeveralErrorsReportedTogetherInLineOrder) {
  std::string text = edited("steps = 20", "steps = 0");
  text.replace(text.find("size_m = 0.12"), 13, "size_m = -1");
  text.replace(text.find("name = \"body\""), 13, "name = \"background\"");
  text.replace(text.find("write_every_steps"), 17, "write_evry_steps");
  const std::string m = error_of(text);
  EXPECT_EQ(m,
            "dir/bad.toml:7:9: key 'time.steps': expected an integer >= 1, found 0\n"
            "dir/bad.toml:11:1: unknown key 'output.write_evry_steps'; did you mean "
            "'write_every_steps'?\n"
            "dir/bad.toml:24:8: key 'grid[1].name': expected a unique grid name, found "
            "\"background\" again (first used by grid[0])\n"
            "dir/bad.toml:27:10: key 'grid[1].mesh.size_m': expected a float > 0, found -1");
}

TEST(CaseFile, LoadsFromDiskWithMeshFileRelativeToCase) {
  const fs::path dir = fs::path(MTSFLOW_TEST_TMP) / "load";
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "body.msh") << "$MeshFormat\n";
  std::ofstream(dir / "case.toml") << R"([case]
name = "from-disk"
[time]
step_s = 0.5
steps = 2
[[grid]]
name = "g"
[grid.mesh]
source = "file"
file = "meshes/body.msh"
)";
  const Case c = load_case(dir / "case.toml");
  EXPECT_EQ(c.name, "from-disk");
  ASSERT_EQ(c.grids.size(), 1u);
  EXPECT_EQ(c.grids[0].mesh.source, MeshSource::file);
  EXPECT_EQ(c.grids[0].mesh.file, (fs::absolute(dir) / "meshes" / "body.msh").lexically_normal());
  EXPECT_TRUE(fs::exists(c.grids[0].mesh.file));
}

TEST(CaseFileErrors, MissingCaseFile) {
  try {
    load_case("no/such/case.toml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/case.toml: case file not found");
  }
  EXPECT_THROW(load_case(MTSFLOW_TEST_TMP), InputError);
}

constexpr const char* quasi_2d_case = R"([case]
name = "quasi-2d"
[time]
step_s = 1
steps = 1
[[grid]]
name = "plate"
[grid.mesh]
source = "gmsh_flat_plate"
cells_y = 96
first_cell_height_m = 4e-6
growth_y = 1.15
span_m = 0.02
cell_type = "hex"
[[grid]]
name = "naca0012"
[grid.mesh]
source = "gmsh_airfoil"
farfield_chords = 500
cells_airfoil = 256
first_cell_height_m = 1e-6
te_spacing_m = 0.002
)";

TEST(CaseFile, QuasiTwoDimensionalGridsAreRead) {
  const Case c = parse_case(quasi_2d_case, "q2d/case.toml");
  ASSERT_EQ(c.grids.size(), 2u);
  const MeshSpec& plate = c.grids[0].mesh;
  EXPECT_EQ(plate.source, MeshSource::gmsh_flat_plate);
  EXPECT_EQ(to_string(plate.source), "gmsh_flat_plate");
  EXPECT_EQ(plate.flat_plate.cells_y, 96);
  EXPECT_DOUBLE_EQ(plate.flat_plate.first_cell_height_m, 4e-6);
  EXPECT_DOUBLE_EQ(plate.flat_plate.growth_y, 1.15);
  EXPECT_DOUBLE_EQ(plate.flat_plate.span_m, 0.02);
  EXPECT_TRUE(plate.flat_plate.hexahedra);
  const GmshFlatPlateSpec plate_defaults;  // absent keys keep the generator's defaults
  EXPECT_DOUBLE_EQ(plate.flat_plate.plate_length_m, plate_defaults.plate_length_m);
  EXPECT_DOUBLE_EQ(plate.flat_plate.upstream_m, plate_defaults.upstream_m);
  EXPECT_EQ(plate.flat_plate.cells_x_plate, plate_defaults.cells_x_plate);
  EXPECT_DOUBLE_EQ(plate.flat_plate.growth_x, plate_defaults.growth_x);

  const MeshSpec& airfoil = c.grids[1].mesh;
  EXPECT_EQ(airfoil.source, MeshSource::gmsh_airfoil);
  EXPECT_EQ(to_string(airfoil.source), "gmsh_airfoil");
  EXPECT_DOUBLE_EQ(airfoil.airfoil.farfield_chords, 500.0);
  EXPECT_EQ(airfoil.airfoil.cells_airfoil, 256);
  EXPECT_DOUBLE_EQ(airfoil.airfoil.first_cell_height_m, 1e-6);
  EXPECT_DOUBLE_EQ(airfoil.airfoil.te_spacing_m, 0.002);
  const GmshAirfoilSpec airfoil_defaults;
  EXPECT_DOUBLE_EQ(airfoil.airfoil.span_m, airfoil_defaults.span_m);
  EXPECT_EQ(airfoil.airfoil.cells_normal, airfoil_defaults.cells_normal);
  EXPECT_EQ(airfoil.airfoil.cells_wake, airfoil_defaults.cells_wake);
  EXPECT_DOUBLE_EQ(airfoil.airfoil.growth, airfoil_defaults.growth);
  EXPECT_DOUBLE_EQ(airfoil.airfoil.le_spacing_m, airfoil_defaults.le_spacing_m);
  EXPECT_FALSE(airfoil.airfoil.hexahedra);  // the default: prisms
}

TEST(CaseFileErrors, QuasiTwoDimensionalGridKeysAreChecked) {
  std::string text = quasi_2d_case;
  text.replace(text.find("growth_y = 1.15"), 15, "growth_y = 0.9");
  text.replace(text.find("cells_airfoil = 256"), 19, "cells_airfoil = 255");
  text.replace(text.find("farfield_chords = 500"), 21,
               "farfield_chords = 500\ncells_y = 8\ncell_type = \"tet\"");
  const std::string m = error_of(text);
  expect_contains(m,
                  "dir/bad.toml:12:12: key 'grid[0].mesh.growth_y': expected a float in [1, 1.5], "
                  "found 0.9");
  expect_contains(m,
                  "dir/bad.toml:22:17: key 'grid[1].mesh.cells_airfoil': expected an even integer "
                  "(cells on the lower and upper surface alike), found 255");
  expect_contains(m, "key 'grid[1].mesh.cells_y' is not used when source = 'gmsh_airfoil'");
  expect_contains(m,
                  "dir/bad.toml:21:13: key 'grid[1].mesh.cell_type': expected one of 'prism', "
                  "'hex', found \"tet\"");
}

}  // namespace
}  // namespace mtsflow::io
