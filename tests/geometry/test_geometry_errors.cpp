// Bad parameters give InputError naming the parameter, before Gmsh runs; the attachment point.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "engine/core/error.hpp"
#include "geometry_test_support.hpp"
#include "io/geometry/section_table.hpp"
#include "io/geometry/shapes.hpp"

namespace mtsflow::geometry {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_rejected(const std::function<void(ReferenceGeometry&)>& edit, const std::string& key) {
  ReferenceGeometry g{};
  edit(g);
  const std::string message = error_of([&] { validate(g); });
  EXPECT_NE(message.find(key), std::string::npos) << "message: '" << message << "'";
}

TEST(WingSpecErrors, NamedParameters) {
  expect_rejected([](ReferenceGeometry& g) { g.wing.root_chord_m = 0.0; }, "wing.root_chord_m");
  expect_rejected([](ReferenceGeometry& g) { g.wing.tip_chord_m = -1.0; }, "wing.tip_chord_m");
  expect_rejected([](ReferenceGeometry& g) { g.wing.semi_span_m = NAN; }, "wing.semi_span_m");
  expect_rejected([](ReferenceGeometry& g) { g.wing.tip_leading_edge_x_m = 10.0; },
                  "wing.tip_leading_edge_x_m");
  expect_rejected([](ReferenceGeometry& g) { g.wing.section_file = "no/such/file.csv"; },
                  "no/such/file.csv");
}

TEST(WingSpecErrors, SectionTableNamesFileAndLine) {
  const auto dir = test::scratch("bad_section");
  std::ofstream(dir / "open.csv") << "x,t\n0,0\n10,1\n50,2\n90,1\n100,0.2\n";
  std::ofstream(dir / "order.csv") << "# c\nx,t\n0,0\n10,1\n5,2\n90,1\n100,0\n";
  std::ofstream(dir / "text.csv") << "x,t\n0,0\n10,abc\n";
  EXPECT_NE(error_of([&] { read_section_table(dir / "open.csv"); }).find("closed trailing edge"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_section_table(dir / "order.csv"); }).find("order.csv:5"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_section_table(dir / "text.csv"); }).find("text.csv:3"),
            std::string::npos);
}

TEST(StoreSpecErrors, GeneratorValidatesFirst) {
  ReferenceGeometry g{};
  g.store.nose_position_m.z = -0.03;
  EXPECT_NE(error_of([&] {
              generate_grid(GridKind::background, g, MeshLevel::coarse);
            }).find("store.nose_position_m"),
            std::string::npos);
}

TEST(StoreSpecErrors, NamedParameters) {
  expect_rejected([](ReferenceGeometry& g) { g.store.diameter_m = 0.0; }, "store.diameter_m");
  expect_rejected([](ReferenceGeometry& g) { g.store.wing_sweep_deg = 89.0; },
                  "store.wing_sweep_deg");
  expect_rejected([](ReferenceGeometry& g) { g.store.nose_length_m = 0.75; }, "store.length_m");
  expect_rejected([](ReferenceGeometry& g) { g.store.wing_span_m = 0.07; }, "store.wing_span_m");
  expect_rejected([](ReferenceGeometry& g) { g.store.wing_thickness_m = 0.03; },
                  "store.wing_thickness_m");
  expect_rejected([](ReferenceGeometry& g) { g.store_grid_gap_lengths = -1.0; },
                  "store_grid_gap_lengths");
  expect_rejected([](ReferenceGeometry& g) { g.farfield_root_chords = 1.0; },
                  "farfield_root_chords");
}

TEST(StoreSpecErrors, StoreMustNotTouchTheWingOrTheSymmetryPlane) {
  expect_rejected([](ReferenceGeometry& g) { g.store.nose_position_m.z = -0.03; },
                  "intersects the wing");
  expect_rejected([](ReferenceGeometry& g) { g.store.nose_position_m.y = 0.1; }, "symmetry plane");
  expect_rejected([](ReferenceGeometry& g) { g.store.pitch_deg = -20.0; }, "intersects the wing");
  expect_rejected(
      [](ReferenceGeometry& g) {
        g.attachment_point_m = Vec3{0.0, 0.7, 0.0};
      },
      "attachment_point_m");
}

TEST(StorePlacementDefaults, UnderTheWingAtMidSpanOneDiameterBelow) {
  const ReferenceGeometry g{};
  const StoreSpec& s = g.store;
  EXPECT_NO_THROW(validate(g));
  EXPECT_DOUBLE_EQ(s.nose_position_m.y, 0.381);
  EXPECT_LT(s.nose_position_m.x, wing_leading_edge_x_m(g.wing, 0.381));  // nose ahead of the LE
  // Clearance between the body top and the wing's lowest point at that station (2 % chord).
  const double lower = -0.02 * wing_chord_m(g.wing, 0.381);
  const double clearance = lower - (s.nose_position_m.z + 0.5 * s.diameter_m);
  EXPECT_NEAR(clearance, s.diameter_m, 0.15 * s.diameter_m);
}

TEST(StorePlacementDefaults, AttachmentPointWrittenBesideTheMeshes) {
  const ReferenceGeometry g{};
  const Vec3 a = attachment_point(g);
  EXPECT_DOUBLE_EQ(a.x, 0.5);
  EXPECT_DOUBLE_EQ(a.y, 0.381);
  EXPECT_DOUBLE_EQ(a.z, 0.0);
  const auto file = test::scratch("attachment") / "attachment.csv";
  write_attachment_csv(file, g);
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("attachment_point,0.5,0.381,0"), std::string::npos) << text;
  EXPECT_NE(text.find("store_centre_of_mass,0.5,0.381,-0.1"), std::string::npos) << text;
}

TEST(MeshLevelNames, ParseAndReject) {
  EXPECT_EQ(parse_mesh_level("medium"), MeshLevel::medium);
  EXPECT_NE(error_of([] { parse_mesh_level("huge", "mesh.level"); }).find("mesh.level"),
            std::string::npos);
  EXPECT_LT(level_size_factor(MeshLevel::fine), level_size_factor(MeshLevel::medium));
}

}  // namespace
}  // namespace mtsflow::geometry
