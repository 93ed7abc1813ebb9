// The example cases under cases/ parse, and docs/case-format.md matches the schema.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "io/case/case.hpp"
#include "io/case/case_schema.hpp"

namespace mtsflow::io {
namespace {

const std::string source_dir = MTSFLOW_SOURCE_DIR;

TEST(CaseFileExamples, BoxMotionParses) {
  const Case c = load_case(source_dir + "/cases/box-motion/case.toml");
  EXPECT_EQ(c.name, "box-motion");
  EXPECT_EQ(c.steps, 20);
  EXPECT_EQ(c.write_every_steps, 5);
  ASSERT_EQ(c.grids.size(), 1u);
  EXPECT_EQ(c.grids[0].mesh.source, MeshSource::structured_box);
  EXPECT_EQ(c.grids[0].mesh.element, mesh::BoxPattern::mixed);
  EXPECT_EQ(c.grids[0].motion, mesh::MotionKind::rigid);
}

TEST(CaseFileExamples, SphereInBoxParses) {
  const Case c = load_case(source_dir + "/cases/sphere-in-box/case.toml");
  EXPECT_EQ(c.name, "sphere-in-box");
  EXPECT_EQ(c.steps, 50);
  ASSERT_EQ(c.grids.size(), 2u);
  EXPECT_EQ(c.grids[0].mesh.source, MeshSource::gmsh_box);
  EXPECT_EQ(c.grids[0].motion, mesh::MotionKind::fixed);
  EXPECT_EQ(c.grids[1].mesh.source, MeshSource::gmsh_sphere_shell);
  EXPECT_EQ(c.grids[1].motion, mesh::MotionKind::rigid);
  EXPECT_EQ(c.grids[1].rigid.velocity_m_per_s, (Vec3{0, 0, -1}));
}

TEST(CaseFileExamples, AgardRomParses) {
  const Case c = load_case(source_dir + "/cases/agard445-rom/case.toml");
  ASSERT_TRUE(c.rom.has_value());
  ASSERT_TRUE(c.structure.has_value());
  EXPECT_EQ(c.rom->mode_count(), 4);
  EXPECT_EQ(c.rom->mach, 0.96);
  EXPECT_EQ(c.rom->training.na_max, 4);
  EXPECT_EQ(c.rom->flutter.scan_points, 121);
  EXPECT_EQ(c.rom->flutter.torsion_mode, 2);
  ASSERT_TRUE(c.rom->reference_model.has_value());
  EXPECT_EQ(c.rom->reference_model->steady_gain.size(), 16u);
  EXPECT_EQ(c.rom->reference_model->lag_gain[15], 400.0);
  EXPECT_TRUE(c.rom->reference_model->static_force.empty());
  EXPECT_TRUE(c.rom->training.training_samples.empty());
  EXPECT_EQ(c.rom->rom_file, "rom/rom.h5");
}

// The TMR verification cases: the SA and SST flat plates share their grid and conditions, the
// SST one adds the TMR's free-stream turbulence; the airfoil cases parse.
TEST(CaseFileExamples, TmrCasesParse) {
  const Case sa = load_case(source_dir + "/cases/tmr-flat-plate/case.toml");
  const Case sst = load_case(source_dir + "/cases/tmr-flat-plate/case-sst.toml");
  ASSERT_TRUE(sa.flow.has_value());
  ASSERT_TRUE(sst.flow.has_value());
  EXPECT_EQ(sa.flow->model, flow::FlowModel::sa);
  EXPECT_EQ(sst.flow->model, flow::FlowModel::sst);
  EXPECT_DOUBLE_EQ(sst.flow->turbulence_intensity, 3.873e-4);
  EXPECT_DOUBLE_EQ(sst.flow->eddy_viscosity_ratio, 0.009);
  EXPECT_EQ(sst.flow->mach, sa.flow->mach);
  EXPECT_EQ(sst.flow->reynolds_number, sa.flow->reynolds_number);
  ASSERT_EQ(sst.grids.size(), 1u);
  EXPECT_EQ(sst.grids[0].mesh.flat_plate.cells_y, sa.grids[0].mesh.flat_plate.cells_y);
  EXPECT_EQ(sst.grids[0].mesh.flat_plate.first_cell_height_m,
            sa.grids[0].mesh.flat_plate.first_cell_height_m);
  for (const char* name : {"case.toml", "case-alpha0.toml", "case-hex.toml", "case-hex-alpha0.toml",
                           "case-hex-alpha0-sst.toml"})
    EXPECT_NO_THROW(load_case(source_dir + "/cases/tmr-naca0012/" + name)) << name;
  const Case hex = load_case(source_dir + "/cases/tmr-naca0012/case-hex.toml");
  EXPECT_TRUE(hex.grids[0].mesh.airfoil.hexahedra);
  EXPECT_EQ(hex.flow->cfl, 20.0);
  EXPECT_FALSE(hex.flow->roe_low_mach_fix);
  const Case hex0 = load_case(source_dir + "/cases/tmr-naca0012/case-hex-alpha0.toml");
  EXPECT_TRUE(hex0.grids[0].mesh.airfoil.hexahedra);
  EXPECT_EQ(hex0.flow->implicit, flow::ImplicitScheme::line_sgs);
  EXPECT_TRUE(hex0.flow->line_interior);
  EXPECT_EQ(hex0.flow->sideslip_deg, 0.0);
  // The scale-free limiter threshold, never frozen (docs/validation/tmr-naca0012.md).
  EXPECT_EQ(hex0.flow->venkat_k, 0.0);
  EXPECT_DOUBLE_EQ(hex0.flow->venkat_range_fraction, 0.01);
  EXPECT_EQ(hex0.flow->limiter_freeze_orders, 0.0);
  // SST at alpha 0: the same case with the TMR's SST free stream.
  const Case sst0 = load_case(source_dir + "/cases/tmr-naca0012/case-hex-alpha0-sst.toml");
  EXPECT_EQ(sst0.flow->model, flow::FlowModel::sst);
  EXPECT_DOUBLE_EQ(sst0.flow->turbulence_intensity, 5.164e-4);
  EXPECT_DOUBLE_EQ(sst0.flow->eddy_viscosity_ratio, 0.009);
  EXPECT_EQ(sst0.flow->implicit, hex0.flow->implicit);
  EXPECT_EQ(sst0.flow->venkat_k, hex0.flow->venkat_k);
  EXPECT_EQ(sst0.flow->cfl, hex0.flow->cfl);
}

// The RANS wing: the Euler case's conditions at the reference Reynolds number with prism layers,
// line SGS and the limiter's guard from the case file.
TEST(CaseFileExamples, RansWingParses) {
  const Case euler = load_case(source_dir + "/cases/agard445-wing-steady/case.toml");
  const Case sa = load_case(source_dir + "/cases/agard445-wing-steady/case-sa.toml");
  ASSERT_TRUE(sa.flow.has_value());
  EXPECT_EQ(sa.flow->model, flow::FlowModel::sa);
  EXPECT_EQ(sa.flow->implicit, flow::ImplicitScheme::line_sgs);
  EXPECT_EQ(sa.flow->gradient.kind, flow::GradientKind::green_gauss);
  EXPECT_DOUBLE_EQ(sa.flow->venkat_range_fraction, 0.05);
  EXPECT_DOUBLE_EQ(euler.flow->venkat_range_fraction, 1e-3);
  EXPECT_DOUBLE_EQ(sa.flow->reynolds_number, 1.58e6);
  EXPECT_EQ(sa.flow->mach, euler.flow->mach);
  EXPECT_EQ(sa.flow->angle_of_attack_deg, euler.flow->angle_of_attack_deg);
  EXPECT_TRUE(sa.geometry.boundary_layer);
}

TEST(CaseSchemaMarkdown, DocsMatchTheSchema) {
  const std::string path = source_dir + "/docs/case-format.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  const auto generated = schema::extract_generated(text.str());
  ASSERT_TRUE(generated) << path << " lacks the generated-section markers";
  EXPECT_EQ(*generated, case_schema_markdown())
      << path << " is out of date: run the mtsflow_case_doc tool (built in io/case) to "
      << "regenerate its reference section";
}

}  // namespace
}  // namespace mtsflow::io
