#pragma once
// The flow solver in the command line: a case's [flow] table on its prepared grids (options,
// geometry, wall distance, loads, ParaView fields); the flow participant (flow_participant.hpp)
// runs it.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "app/grids.hpp"
#include "engine/flow/flow_solver.hpp"
#include "engine/flow/forces.hpp"
#include "io/case/case.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/vtk/field.hpp"

namespace mtsflow::app {

/// The flow geometry of a prepared grid with the case's [[flow.boundary]] kinds; InputError
/// naming the case file for a marker without a kind or a kind for a marker the grid lacks.
flow::FlowGeometry flow_geometry(const io::Case& c, const PreparedGrid& g);

/// Point fields of a flow solution for ParaView.
struct FlowFields {
  std::vector<double> density, velocity, pressure, mach, cp, residual;
  /// Viscous models: the wall shear stress over q_inf at no-slip wall vertices (3 per vertex,
  /// zero elsewhere); surfaces only.
  std::vector<double> skin_friction;
  /// Turbulent models: mu_t / mu and the wall distance per vertex; SA: nu~; SST: k and omega.
  std::vector<double> nu_tilde, eddy_viscosity_ratio, wall_distance;
  std::vector<double> turbulent_kinetic_energy, specific_dissipation;
  /// Second order: the limiter factors phi of density, the three velocity components and
  /// pressure (5 per vertex, 1 = unlimited).
  std::vector<double> limiter;
  std::vector<io::Field> point_fields() const {
    std::vector<io::Field> f{{"density", 1, density},
                             {"velocity", 3, velocity},
                             {"pressure", 1, pressure},
                             {"mach", 1, mach},
                             {"cp", 1, cp}};
    if (!residual.empty()) f.push_back({"residual_density", 1, residual});
    if (!nu_tilde.empty()) f.push_back({"nu_tilde", 1, nu_tilde});
    if (!turbulent_kinetic_energy.empty()) {
      f.push_back({"turbulent_kinetic_energy", 1, turbulent_kinetic_energy});
      f.push_back({"specific_dissipation", 1, specific_dissipation});
    }
    if (!eddy_viscosity_ratio.empty())
      f.push_back({"eddy_viscosity_ratio", 1, eddy_viscosity_ratio});
    if (!wall_distance.empty()) f.push_back({"wall_distance", 1, wall_distance});
    if (!limiter.empty()) f.push_back({"limiter", 5, limiter});
    return f;
  }
};
FlowFields flow_fields(const flow::Gas& gas, std::span<const flow::State5> w, double p_inf,
                       double q_inf);

/// The solver's state into a checkpoint: "flow/GRID/conservative" (5 per vertex), and for a
/// turbulence model "flow/GRID/nu_tilde" (SA, m^2/s) or "flow/GRID/k" (J/kg) and
/// "flow/GRID/omega" (1/s) (SST), one per vertex.
void add_flow_state(io::CheckpointData& data, const std::string& grid,
                    const flow::FlowSolver& solver);
/// Line SGS: logs the count of lines, the vertices on them and the colours; nothing otherwise.
void log_implicit_lines(const flow::FlowSolver& solver);
/// The viscosity law and Prandtl number of [flow].
flow::Transport transport(const io::FlowSpec& f);
/// The free stream of [flow]: from pressure_pa, or from reynolds_number when given.
flow::Prim freestream(const flow::Gas& gas, const io::FlowSpec& f);
/// Exact distances (engine/motion/wall_distance.hpp) from every vertex of the grid to its
/// no-slip walls; InputError naming the case file when it has none.
std::vector<double> wall_distances(const io::Case& c, const PreparedGrid& g,
                                   const flow::FlowGeometry& geometry);
/// Turbulent models: gives the solver the wall distance of its grid (timed, logged); nothing
/// otherwise.
void set_wall_distance(const io::Case& c, const PreparedGrid& g, const flow::FlowGeometry& geometry,
                       flow::FlowSolver& solver);
/// Turbulent models: nu~ and mu_t / mu into the fields; nothing otherwise.
void add_turbulence_fields(FlowFields& f, const flow::FlowSolver& solver);
/// The turbulence fields, the limiter factors and the density residual per unit volume.
void add_solver_fields(FlowFields& f, const flow::FlowSolver& solver,
                       std::span<const double> dual_volume);
/// Solver options from [flow] (the CFL is the ramp's start).
flow::SolverOptions solver_options(const io::FlowSpec& f);
/// True when the limiter is to be frozen at some drop: second order with a limiter and a
/// positive limiter_freeze_orders.
inline bool freezes_limiter(const io::FlowSpec& f) {
  return f.second_order && f.limiter != flow::LimiterKind::none && f.limiter_freeze_orders > 0.0;
}
/// The steady CFL number of iteration `it` (from 1): cfl_start growing geometrically to cfl over
/// cfl_ramp_iterations.
double ramped_cfl(const io::FlowSpec& f, std::int64_t it);

/// Force and moment coefficients over every wall marker (slip and no-slip): pressure, friction
/// (viscous models, no-slip walls, from the solver's current gradients) and their sum.
struct WallLoads {
  flow::Coefficients total, pressure, friction;
};
WallLoads wall_loads(const io::FlowSpec& spec, const PreparedGrid& g,
                     const flow::FlowGeometry& geometry, const flow::FlowSolver& solver,
                     const flow::Prim& inf);
/// wall_loads(...).total.
flow::Coefficients wall_coefficients(const io::FlowSpec& spec, const PreparedGrid& g,
                                     const flow::FlowGeometry& geometry,
                                     const flow::FlowSolver& solver, const flow::Prim& inf);

/// The skin-friction field of a viscous solution (from the solver's current gradients and
/// viscosities: call refresh_viscous() first); nothing for Euler.
void add_skin_friction(FlowFields& f, const flow::FlowSolver& solver, double q_inf);

/// surface_MARKER<suffix>.vtp with pressure, Cp and Mach for every wall, and the skin friction
/// on no-slip walls; returns the files.
std::vector<std::filesystem::path> write_wall_surfaces(const PreparedGrid& g,
                                                       const flow::FlowGeometry& geometry,
                                                       const FlowFields& f,
                                                       const std::filesystem::path& folder,
                                                       const std::string& suffix);

}  // namespace mtsflow::app
