// The viscous keys of [flow]: model, viscosity law, Prandtl number, Reynolds number, no-slip walls,
// and their errors.
#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.hpp"
#include "io/case/case.hpp"

namespace mtsflow::io {
namespace {

// Line numbers matter below: the text starts on line 1.
std::string flow_case(const std::string& flow, const std::string& kind = "no_slip_wall") {
  return R"([case]
name = "plate"
[time]
step_s = 1.0
steps = 1
[[grid]]
name = "box"
[grid.mesh]
source = "structured_box"
min_m = [0, 0, 0]
max_m = [1, 1, 0.5]
cells = [4, 4, 2]
[flow]
mach = 0.2
)" + flow +
         R"(
[[flow.boundary]]
marker = "ymin"
kind = ")" +
         kind +
         R"("
)";
}

std::string error_of(const std::string& text) {
  try {
    parse_case(text, "dir/bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {};
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in:\n" << message;
}

TEST(CaseFlowViscous, LaminarKeysAreRead) {
  const Case c = parse_case(flow_case(R"(model = "laminar"
viscosity_law = "constant"
viscosity_pa_s = 2.0e-3
prandtl = 0.71
reynolds_number = 1.0e5
reynolds_length_m = 2.0)"),
                            "dir/ok.toml");
  const FlowSpec& f = *c.flow;
  EXPECT_EQ(f.model, flow::FlowModel::laminar);
  EXPECT_EQ(f.viscosity_law, flow::ViscosityLaw::constant);
  EXPECT_EQ(f.viscosity_pa_s, 2.0e-3);
  EXPECT_EQ(f.prandtl, 0.71);
  EXPECT_EQ(f.reynolds_number, 1.0e5);
  EXPECT_EQ(f.reynolds_length_m, 2.0);
  EXPECT_EQ(f.boundary.front().kind, flow::BoundaryKind::no_slip_wall);
}

TEST(CaseFlowViscous, DefaultsAreEulerAndAirAtTheGivenPressure) {
  const Case c = parse_case(flow_case("", "slip_wall"), "dir/ok.toml");
  const FlowSpec& f = *c.flow;
  EXPECT_EQ(f.model, flow::FlowModel::euler);
  EXPECT_EQ(f.reynolds_number, 0.0);
  EXPECT_EQ(f.pressure_pa, 101325.0);
  const Case l = parse_case(flow_case(R"(model = "laminar")"), "dir/ok.toml");
  EXPECT_EQ(l.flow->viscosity_law, flow::ViscosityLaw::sutherland);
  EXPECT_EQ(l.flow->viscosity_pa_s, 1.716e-5);
  EXPECT_EQ(l.flow->prandtl, 0.72);
}

TEST(CaseFlowViscous, AnOutletPressureIsReadForAPressureOutletOnly) {
  const Case c =
      parse_case(flow_case("", "pressure_outlet") + "pressure_pa = 9.0e4\n", "dir/ok.toml");
  EXPECT_EQ(c.flow->boundary.front().kind, flow::BoundaryKind::pressure_outlet);
  EXPECT_EQ(c.flow->boundary.front().pressure_pa, 9.0e4);
  EXPECT_EQ(parse_case(flow_case("", "pressure_outlet"), "dir/ok.toml")
                .flow->boundary.front()
                .pressure_pa,
            0.0);  // the free stream's
  expect_contains(error_of(flow_case("", "farfield") + "pressure_pa = 9.0e4\n"),
                  "key 'flow.boundary[0].pressure_pa' is not used when");
  expect_contains(error_of(flow_case("", "pressure_outlet") + "pressure_pa = -1.0\n"),
                  "key 'flow.boundary[0].pressure_pa'");
}

TEST(CaseFlowViscous, NoSlipWallNeedsAViscousModel) {
  const std::string m = error_of(flow_case(""));
  expect_contains(m,
                  "dir/bad.toml:18:8: key 'flow.boundary[0].kind': a no_slip_wall needs a "
                  "viscous flow.model (laminar), found model = \"euler\"");
}

TEST(CaseFlowViscous, ReynoldsNumberAndPressureAreExclusive) {
  const std::string m = error_of(flow_case(R"(model = "laminar"
reynolds_number = 1e6
pressure_pa = 5e4)"));
  expect_contains(m,
                  "dir/bad.toml:16:19: key 'flow.reynolds_number': expected either "
                  "reynolds_number (the pressure follows from it) or pressure_pa, found both");
}

TEST(CaseFlowViscous, TurbulenceModelNeedsANoSlipWall) {
  const Case c = parse_case(flow_case(R"(model = "sa_neg"
prandtl_turbulent = 0.85
turbulence_sweeps = 2)"),
                            "dir/ok.toml");
  EXPECT_EQ(c.flow->model, flow::FlowModel::sa_neg);
  EXPECT_EQ(c.flow->prandtl_turbulent, 0.85);
  EXPECT_EQ(c.flow->turbulence_sweeps, 2);
  expect_contains(error_of(flow_case(R"(model = "sa")", "slip_wall")),
                  "dir/bad.toml:15:9: key 'flow.model': the turbulence model \"sa\" needs at "
                  "least one [[flow.boundary]] of kind \"no_slip_wall\" (its wall distance), "
                  "found none");
  expect_contains(error_of(flow_case(R"(model = "sa"
turbulence_sweeps = 0)")),
                  "flow.turbulence_sweeps");
  // Turbulence keys with the laminar model are refused, not ignored.
  expect_contains(error_of(flow_case(R"(model = "laminar"
prandtl_turbulent = 0.9)")),
                  "flow.prandtl_turbulent");
}

TEST(CaseFlowViscous, SstKeysAndTheirErrors) {
  const Case d = parse_case(flow_case(R"(model = "sst")"), "dir/ok.toml");
  EXPECT_EQ(d.flow->model, flow::FlowModel::sst);
  EXPECT_EQ(d.flow->turbulence_intensity, 0.001);
  EXPECT_EQ(d.flow->eddy_viscosity_ratio, 0.01);
  const Case c = parse_case(flow_case(R"(model = "sst"
turbulence_intensity = 0.02
eddy_viscosity_ratio = 5.0)"),
                            "dir/ok.toml");
  EXPECT_EQ(c.flow->turbulence_intensity, 0.02);
  EXPECT_EQ(c.flow->eddy_viscosity_ratio, 5.0);
  // A negative intensity: the file, line and column, the key, what was expected and found.
  const std::string negative = error_of(flow_case(R"(model = "sst"
turbulence_intensity = -0.01)"));
  expect_contains(negative, "dir/bad.toml:16:");
  expect_contains(negative, "flow.turbulence_intensity");
  expect_contains(negative, "-0.01");
  expect_contains(error_of(flow_case(R"(model = "sst"
eddy_viscosity_ratio = 0.0)")),
                  "flow.eddy_viscosity_ratio");
  // SST needs a no-slip wall like SA, and its keys are refused with the other models.
  expect_contains(error_of(flow_case(R"(model = "sst")", "slip_wall")),
                  "key 'flow.model': the turbulence model \"sst\" needs at least one "
                  "[[flow.boundary]] of kind \"no_slip_wall\"");
  expect_contains(error_of(flow_case(R"(model = "sa"
turbulence_intensity = 0.01)")),
                  "flow.turbulence_intensity");
}

TEST(CaseFlowViscous, BoundaryLayerKeysOfTheReferenceGeometryAreRead) {
  const Case d = parse_case(flow_case("", "slip_wall"), "dir/ok.toml");
  EXPECT_FALSE(d.geometry.boundary_layer);
  const Case c = parse_case(flow_case(R"(model = "laminar")") + R"([geometry]
boundary_layer = true
boundary_layer_y_plus = 0.5
boundary_layer_growth = 1.15
)",
                            "dir/ok.toml");
  EXPECT_TRUE(c.geometry.boundary_layer);
  EXPECT_EQ(c.geometry.boundary_layer_y_plus, 0.5);
  EXPECT_EQ(c.geometry.boundary_layer_growth, 1.15);
  expect_contains(error_of(flow_case("", "slip_wall") + R"([geometry]
boundary_layer_growth = 2.0
)"),
                  "geometry.boundary_layer_growth");
}

TEST(CaseFlowViscous, BadValuesNameTheirKey) {
  expect_contains(error_of(flow_case(R"(model = "k_omega")")), "flow.model");
  expect_contains(error_of(flow_case(R"(model = "laminar"
viscosity_law = "power")")),
                  "flow.viscosity_law");
  expect_contains(error_of(flow_case(R"(model = "laminar"
prandtl = -0.7)")),
                  "flow.prandtl");
  expect_contains(error_of(flow_case(R"(model = "laminar"
reynolds_number = 0.0)")),
                  "flow.reynolds_number");
  // Viscous keys with the Euler model are refused, not ignored.
  expect_contains(error_of(flow_case(R"(prandtl = 0.7)", "slip_wall")), "flow.prandtl");
}

}  // namespace
}  // namespace mtsflow::io
