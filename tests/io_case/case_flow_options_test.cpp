// The [flow] options picked by name: the schema allows exactly the names of the engine's tables
// (and of case_schema.hpp's), and each allowed name is read into the typed value of that name.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/case/case.hpp"
#include "io/case/case_schema.hpp"

namespace mtsflow::io {
namespace {

std::string flow_case(const std::string& flow, const std::string& kind) {
  return R"([case]
name = "options"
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
         kind + "\"\n";
}

/// [flow] read from the lines `flow`, the one boundary of kind `kind`.
FlowSpec read(const std::string& flow, const std::string& kind = "slip_wall") {
  return *parse_case(flow_case(flow, kind), "dir/ok.toml").flow;
}

/// `key = "name"`.
std::string line(const std::string& key, std::string_view name) {
  return key + " = \"" + std::string(name) + "\"\n";
}

/// The names the schema allows for [flow]'s `key`.
std::vector<std::string> allowed(const std::string& key) {
  return case_schema().child("flow")->child(key)->allowed;
}

template <class Range, class NameOf>
std::vector<std::string> names_of(const Range& all, NameOf name_of) {
  std::vector<std::string> out;
  for (const auto value : all) out.emplace_back(name_of(value));
  return out;
}

template <class E, std::size_t N>
std::vector<std::string> names_of(const std::array<NamedValue<E>, N>& table) {
  std::vector<std::string> out;
  for (const auto& [name, value] : table) out.emplace_back(name);
  return out;
}

TEST(CaseFlowOptions, TheSchemaAllowsTheNamesOfTheEnumerations) {
  EXPECT_EQ(allowed("model"), names_of(flow::all_flow_models, flow::flow_model_name));
  EXPECT_EQ(allowed("viscosity_law"), names_of(flow::all_viscosity_laws, flow::viscosity_law_name));
  EXPECT_EQ(allowed("flux"), names_of(flow::all_flux_schemes, flow::flux_scheme_name));
  EXPECT_EQ(allowed("gradient"), names_of(flow::all_gradient_methods, flow::gradient_method_name));
  EXPECT_EQ(allowed("limiter"), names_of(flow::all_limiter_kinds, flow::limiter_kind_name));
  EXPECT_EQ(allowed("implicit"), names_of(flow::all_implicit_schemes, flow::implicit_scheme_name));
  EXPECT_EQ(allowed("mode"), names_of(flow_mode_names));
  EXPECT_EQ(allowed("time_scheme"), names_of(time_scheme_names));
  EXPECT_EQ(allowed("initial"), names_of(initial_state_names));
  EXPECT_EQ(allowed("symmetry"), names_of(imposition_names));
  EXPECT_EQ(allowed("slip_wall"), names_of(imposition_names));
  // Every boundary kind but interface, which no case file sets.
  std::vector<std::string> kinds;
  for (const flow::BoundaryKind k : flow::all_boundary_kinds)
    if (k != flow::BoundaryKind::interface) kinds.emplace_back(flow::boundary_kind_name(k));
  EXPECT_EQ(case_schema().child("flow")->child("boundary")->child("kind")->allowed, kinds);
}

TEST(CaseFlowOptions, EveryAllowedNameIsReadAsItsValue) {
  for (const flow::FlowModel m : flow::all_flow_models) {
    const std::string wall = m == flow::FlowModel::euler ? "slip_wall" : "no_slip_wall";
    EXPECT_EQ(read(line("model", flow::flow_model_name(m)), wall).model, m);
  }
  for (const flow::ViscosityLaw law : flow::all_viscosity_laws)
    EXPECT_EQ(read("model = \"laminar\"\n" + line("viscosity_law", flow::viscosity_law_name(law)),
                   "no_slip_wall")
                  .viscosity_law,
              law);
  for (const flow::FluxScheme s : flow::all_flux_schemes)
    EXPECT_EQ(read(line("flux", flow::flux_scheme_name(s))).flux, s);
  for (const flow::GradientMethod g : flow::all_gradient_methods)
    EXPECT_TRUE(read(line("gradient", flow::gradient_method_name(g))).gradient == g)
        << flow::gradient_method_name(g);
  for (const flow::LimiterKind l : flow::all_limiter_kinds)
    EXPECT_EQ(read(line("limiter", flow::limiter_kind_name(l))).limiter, l);
  for (const flow::ImplicitScheme s : flow::all_implicit_schemes)
    EXPECT_EQ(read(line("implicit", flow::implicit_scheme_name(s))).implicit, s);
  for (const auto& [name, mode] : flow_mode_names) EXPECT_EQ(read(line("mode", name)).mode, mode);
  for (const auto& [name, scheme] : time_scheme_names)
    EXPECT_EQ(read("mode = \"unsteady\"\n" + line("time_scheme", name)).time_scheme, scheme);
  for (const auto& [name, state] : initial_state_names)
    EXPECT_EQ(read("mode = \"unsteady\"\n" + line("initial", name)).initial, state);
  for (const auto& [name, strong] : imposition_names) {
    EXPECT_EQ(read(line("symmetry", name)).strong_symmetry, strong);
    EXPECT_EQ(read(line("slip_wall", name)).strong_slip_wall, strong);
  }
  for (const flow::BoundaryKind k : flow::all_boundary_kinds) {
    if (k == flow::BoundaryKind::interface) continue;
    const std::string model = k == flow::BoundaryKind::no_slip_wall ? "laminar" : "euler";
    EXPECT_EQ(
        read(line("model", model), std::string(flow::boundary_kind_name(k))).boundary.front().kind,
        k);
  }
}

// Where a key does not apply, FlowSpec keeps its own default: the schema's.
TEST(CaseFlowOptions, TheTypedDefaultsAreTheSchemaDefaults) {
  const FlowSpec d;
  const FlowSpec steady = read("");
  EXPECT_EQ(steady.model, d.model);
  EXPECT_EQ(steady.flux, d.flux);
  EXPECT_TRUE(steady.gradient == d.gradient);
  EXPECT_EQ(steady.limiter, d.limiter);
  EXPECT_EQ(steady.implicit, d.implicit);
  EXPECT_EQ(steady.strong_symmetry, d.strong_symmetry);
  EXPECT_EQ(steady.strong_slip_wall, d.strong_slip_wall);
  EXPECT_EQ(steady.mode, d.mode);
  const FlowSpec unsteady = read("mode = \"unsteady\"\n");
  EXPECT_EQ(unsteady.time_scheme, d.time_scheme);
  EXPECT_EQ(unsteady.initial, d.initial);
  EXPECT_EQ(read("model = \"laminar\"\n", "no_slip_wall").viscosity_law, d.viscosity_law);
}

}  // namespace
}  // namespace mtsflow::io
