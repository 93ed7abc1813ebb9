#pragma once
// The flow solver in the command line: a case's [flow] table on its prepared grids.
#include <filesystem>
#include <span>
#include <vector>

#include "app/grids.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/forces.hpp"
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

/// Solver options from [flow] (the CFL is the ramp's start).
flow::SolverOptions solver_options(const io::FlowSpec& f);
/// True when the limiter is to be frozen at some drop: second order with a limiter and a
/// positive limiter_freeze_orders.
inline bool freezes_limiter(const io::FlowSpec& f) {
  return f.second_order && f.limiter != "none" && f.limiter_freeze_orders > 0.0;
}
/// The steady CFL number of iteration `it` (from 1): cfl_start growing geometrically to cfl over
/// cfl_ramp_iterations.
double ramped_cfl(const io::FlowSpec& f, std::int64_t it);

/// Force and moment coefficients over every slip-wall marker.
flow::Coefficients wall_coefficients(const io::FlowSpec& spec, const PreparedGrid& g,
                                     const flow::FlowGeometry& geometry,
                                     const flow::FlowSolver& solver, const flow::Prim& inf);

/// surface_MARKER<suffix>.vtp with pressure, Cp and Mach for every slip wall; returns the files.
std::vector<std::filesystem::path> write_wall_surfaces(const PreparedGrid& g,
                                                       const flow::FlowGeometry& geometry,
                                                       const FlowFields& f,
                                                       const std::filesystem::path& folder,
                                                       const std::string& suffix);

/// Runs a steady flow (mode = "steady") on the first grid; writes into `out`. Returns the exit
/// code. A non-physical state is a RunError (exit 2) after the last good state is written.
int steady_flow_run(const io::Case& c, std::vector<PreparedGrid>& grids,
                    const std::filesystem::path& out, const std::filesystem::path& dump_graph);

/// Runs an unsteady flow (mode = "unsteady"): dual time stepping over the case's [time] steps,
/// the first grid moving with its prescribed motion.
int unsteady_flow_run(const io::Case& c, std::vector<PreparedGrid>& grids,
                      const std::filesystem::path& out, const std::filesystem::path& dump_graph);

}  // namespace mtsflow::app
