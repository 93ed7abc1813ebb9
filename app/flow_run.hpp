#pragma once
// The flow solver in the command line: a case's [flow] table on its prepared grids.
#include <filesystem>
#include <span>
#include <vector>

#include "app/grids.hpp"
#include "engine/flow/flow_solver.hpp"
#include "io/case/case.hpp"
#include "io/vtk/field.hpp"

namespace mtsflow::app {

/// The flow geometry of a prepared grid with the case's [[flow.boundary]] kinds; InputError
/// naming the case file for a marker without a kind or a kind for a marker the grid lacks.
flow::FlowGeometry flow_geometry(const io::Case& c, const PreparedGrid& g);

/// Point fields of a flow solution for ParaView.
struct FlowFields {
  std::vector<double> density, velocity, pressure, mach, cp, residual;
  std::vector<io::Field> point_fields() const {
    std::vector<io::Field> f{{"density", 1, density},
                             {"velocity", 3, velocity},
                             {"pressure", 1, pressure},
                             {"mach", 1, mach},
                             {"cp", 1, cp}};
    if (!residual.empty()) f.push_back({"residual_density", 1, residual});
    return f;
  }
};
FlowFields flow_fields(const flow::Gas& gas, std::span<const flow::State5> w, double p_inf,
                       double q_inf);

/// Runs a steady flow (mode = "steady") on the first grid; writes into `out`. Returns the exit
/// code. A non-physical state is a RunError (exit 2) after the last good state is written.
int steady_flow_run(const io::Case& c, std::vector<PreparedGrid>& grids,
                    const std::filesystem::path& out, const std::filesystem::path& dump_graph);

}  // namespace mtsflow::app
