// Shared by the steady and unsteady flow runs: boundary kinds, solver options from [flow], force
// coefficients over the walls (pressure and friction), ParaView fields and surfaces.
#include <fmt/core.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/flow_run.hpp"
#include "engine/core/error.hpp"
#include "engine/flow/forces.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/flow/viscous_residual.hpp"
#include "engine/motion/wall_distance.hpp"
#include "io/vtk/vtp_writer.hpp"

namespace mtsflow::app {

flow::Transport transport(const io::FlowSpec& f) {
  flow::Transport t;
  t.law = f.viscosity_law;
  t.viscosity_ref_pa_s = f.viscosity_pa_s;
  t.prandtl = f.prandtl;
  t.prandtl_turbulent = f.prandtl_turbulent;
  return t;
}

flow::Prim freestream(const flow::Gas& gas, const io::FlowSpec& f) {
  const double p = f.reynolds_number > 0.0
                       ? flow::reynolds_pressure(gas, transport(f), f.mach, f.temperature_K,
                                                 f.reynolds_number, f.reynolds_length_m)
                       : f.pressure_pa;
  return flow::freestream_state(
      gas, {f.mach, f.angle_of_attack_deg, f.sideslip_deg, p, f.temperature_K});
}

flow::SolverOptions solver_options(const io::FlowSpec& f) {
  flow::SolverOptions o;
  o.model = f.model;
  o.transport = transport(f);
  o.turbulence_sweeps = f.turbulence_sweeps;
  o.turbulence_intensity = f.turbulence_intensity;
  o.eddy_viscosity_ratio = f.eddy_viscosity_ratio;
  o.residual.scheme = f.flux;
  o.residual.parameters.ausm_up_mach_inf = f.mach;
  o.residual.parameters.roe_low_mach_fix = f.roe_low_mach_fix;
  o.residual.muscl_kappa = f.muscl_kappa;
  o.second_order = f.second_order;
  o.gradient = f.gradient.kind;
  o.gradient_weighting = f.gradient.weighting;
  o.limiter.kind = f.limiter;
  o.limiter.venkat_k = f.venkat_k;
  o.limiter.venkat_range_fraction = f.venkat_range_fraction;
  o.cfl = f.cfl_start;
  o.omega = f.lusgs_omega;
  o.implicit = f.implicit;
  o.strong_symmetry = f.strong_symmetry;
  o.strong_slip_wall = f.strong_slip_wall;
  o.quasi_2d = f.quasi_2d;
  o.sgs_sweeps = f.sgs_sweeps;
  o.line_interior = f.line_interior;
  return o;
}

double ramped_cfl(const io::FlowSpec& f, std::int64_t it) {
  const double ramp =
      f.cfl_ramp_iterations > 0
          ? std::min(1.0, static_cast<double>(it - 1) / static_cast<double>(f.cfl_ramp_iterations))
          : 1.0;
  return f.cfl_start * std::pow(f.cfl / f.cfl_start, ramp);
}

flow::FlowGeometry flow_geometry(const io::Case& c, const PreparedGrid& g) {
  const io::FlowSpec& f = *c.flow;
  std::string markers;
  for (const mesh::BoundaryMetrics& b : g.dual.boundary) markers += " '" + b.marker + "'";
  for (const io::FlowSpec::Boundary& b : f.boundary) {
    bool found = false;
    for (const mesh::BoundaryMetrics& m : g.dual.boundary) found = found || m.marker == b.marker;
    if (!found)
      throw InputError(
          fmt::format("{}: [[flow.boundary]] marker '{}' is not a marker of grid "
                      "'{}' (its markers:{})",
                      c.file.string(), b.marker, g.grid.name, markers));
  }
  flow::FlowGeometry geometry =
      flow::make_flow_geometry(g.grid.mesh.points(), g.dual, [&](const std::string& name) {
        for (const io::FlowSpec::Boundary& b : f.boundary)
          if (b.marker == name) return b.kind;
        throw InputError(
            fmt::format("{}: marker '{}' of grid '{}' has no [[flow.boundary]] entry "
                        "(give it kind = \"farfield\", \"slip_wall\" or \"symmetry\")",
                        c.file.string(), name, g.grid.name));
      });
  for (std::size_t m = 0; m < g.dual.boundary.size(); ++m)
    for (const io::FlowSpec::Boundary& b : f.boundary)
      if (b.marker == g.dual.boundary[m].marker) geometry.marker_pressure[m] = b.pressure_pa;
  return geometry;
}

std::vector<double> wall_distances(const io::Case& c, const PreparedGrid& g,
                                   const flow::FlowGeometry& geometry) {
  motion::WallSurface wall;
  for (std::size_t m = 0; m < geometry.marker_kind.size(); ++m)
    if (geometry.marker_kind[m] == flow::BoundaryKind::no_slip_wall)
      motion::append_wall(g.grid.mesh, g.dual.boundary[m].marker, wall);
  if (wall.triangles.empty())
    throw InputError(
        fmt::format("{}: flow.model = \"{}\" needs a no_slip_wall marker on grid "
                    "'{}' (the turbulence model's wall distance), found none",
                    c.file.string(), flow::flow_model_name(c.flow->model), g.grid.name));
  const motion::WallDistance distance(wall.points_m, wall.triangles);
  std::vector<double> d(g.grid.mesh.points().size());
  distance.compute(g.grid.mesh.points(), d);
  return d;
}

void set_wall_distance(const io::Case& c, const PreparedGrid& g, const flow::FlowGeometry& geometry,
                       flow::FlowSolver& solver) {
  if (!solver.turbulent()) return;
  const auto start = std::chrono::steady_clock::now();
  solver.set_wall_distance(wall_distances(c, g, geometry));
  spdlog::info("wall distance of '{}': {} vertices in {:.3f} s", g.grid.name,
               geometry.vertex_count(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void add_flow_state(io::CheckpointData& data, const std::string& grid,
                    const flow::FlowSolver& solver) {
  const std::string prefix = "flow/" + grid + "/";
  std::vector<double>& state = data.reals[prefix + "conservative"];
  state.clear();
  for (const flow::State5& x : solver.conservative()) state.insert(state.end(), x.begin(), x.end());
  if (const flow::SstEquations* sst = solver.sst()) {
    data.reals[prefix + "k"].assign(sst->k().begin(), sst->k().end());
    data.reals[prefix + "omega"].assign(sst->omega().begin(), sst->omega().end());
  } else if (solver.turbulent()) {
    data.reals[prefix + "nu_tilde"].assign(solver.turbulence().begin(), solver.turbulence().end());
  }
}

void log_implicit_lines(const flow::FlowSolver& solver) {
  const mesh::ImplicitLines& lines = solver.implicit_lines();
  if (lines.first.empty()) return;
  const mesh::Index n = static_cast<mesh::Index>(lines.vertices.size());
  const mesh::Index on = lines.line_vertex_count();
  spdlog::info("line SGS: {} lines hold {} of {} vertices ({:.1f} %, {:.1f} per line), {} colours",
               lines.line_count, on, n, 100.0 * on / std::max<mesh::Index>(n, 1),
               lines.line_count > 0 ? static_cast<double>(on) / lines.line_count : 0.0,
               lines.colour_count());
}

void add_turbulence_fields(FlowFields& f, const flow::FlowSolver& solver) {
  if (!solver.turbulent()) return;
  f.nu_tilde.assign(solver.turbulence().begin(), solver.turbulence().end());
  if (const flow::SstEquations* sst = solver.sst()) {
    f.turbulent_kinetic_energy.assign(sst->k().begin(), sst->k().end());
    f.specific_dissipation.assign(sst->omega().begin(), sst->omega().end());
  }
  f.wall_distance.assign(solver.wall_distance().begin(), solver.wall_distance().end());
  const flow::ViscousInput in = solver.viscous_input();
  f.eddy_viscosity_ratio.resize(solver.eddy_viscosity().size());
  for (std::size_t v = 0; v < f.eddy_viscosity_ratio.size(); ++v)
    f.eddy_viscosity_ratio[v] = solver.eddy_viscosity()[v] / in.viscosity[v];
}

void add_solver_fields(FlowFields& f, const flow::FlowSolver& solver,
                       std::span<const double> dual_volume) {
  add_turbulence_fields(f, solver);
  for (const flow::State5& phi : solver.limiter_factors())
    f.limiter.insert(f.limiter.end(), phi.begin(), phi.end());
  for (std::size_t v = 0; v < dual_volume.size(); ++v)
    f.residual.push_back(solver.residual()[v][0] / dual_volume[v]);
}

FlowFields flow_fields(const flow::Gas& gas, std::span<const flow::State5> w, double p_inf,
                       double q_inf) {
  FlowFields f;
  for (const flow::State5& x : w) {
    const flow::Prim p = flow::prim_from_array(x);
    f.density.push_back(p.rho);
    f.velocity.insert(f.velocity.end(), {p.u.x, p.u.y, p.u.z});
    f.pressure.push_back(p.p);
    f.mach.push_back(flow::mach(gas, p));
    f.cp.push_back((p.p - p_inf) / q_inf);
  }
  return f;
}

WallLoads wall_loads(const io::FlowSpec& spec, const PreparedGrid& g,
                     const flow::FlowGeometry& geometry, const flow::FlowSolver& solver,
                     const flow::Prim& inf) {
  flow::Loads pressure, friction;
  const auto add = [](flow::Loads& sum, const flow::Loads& l) {
    sum.force_n += l.force_n;
    sum.moment_n_m += l.moment_n_m;
  };
  for (std::size_t m = 0; m < geometry.marker_kind.size(); ++m) {
    if (!flow::is_wall(geometry.marker_kind[m])) continue;
    add(pressure, flow::pressure_loads(g.dual.boundary[m], geometry.points, solver.primitive(),
                                       inf.p, spec.moment_centre_m));
    if (solver.viscous() && geometry.marker_kind[m] == flow::BoundaryKind::no_slip_wall)
      add(friction, flow::friction_loads(solver.gas(), geometry, m, solver.viscous_input(),
                                         spec.moment_centre_m));
  }
  const auto coefficients = [&](const flow::Loads& l) {
    return flow::coefficients(l, flow::dynamic_pressure(inf), spec.reference_area_m2,
                              spec.reference_length_m, spec.angle_of_attack_deg, spec.sideslip_deg);
  };
  flow::Loads total = pressure;
  add(total, friction);
  return {coefficients(total), coefficients(pressure), coefficients(friction)};
}

flow::Coefficients wall_coefficients(const io::FlowSpec& spec, const PreparedGrid& g,
                                     const flow::FlowGeometry& geometry,
                                     const flow::FlowSolver& solver, const flow::Prim& inf) {
  return wall_loads(spec, g, geometry, solver, inf).total;
}

void add_skin_friction(FlowFields& f, const flow::FlowSolver& solver, double q_inf) {
  if (!solver.viscous()) return;
  const flow::FlowGeometry& geometry = solver.geometry();
  f.skin_friction.assign(3 * static_cast<std::size_t>(geometry.vertex_count()), 0.0);
  for (std::size_t m = 0; m < geometry.marker_kind.size(); ++m) {
    if (geometry.marker_kind[m] != flow::BoundaryKind::no_slip_wall) continue;
    const mesh::BoundaryMetrics& b = geometry.dual->boundary[m];
    const std::vector<Vec3> ts =
        flow::wall_stress_areas(solver.gas(), geometry, m, solver.viscous_input());
    for (std::size_t k = 0; k < b.vertices.size(); ++k) {
      // The viscous traction on the body, -tau n (n out of the fluid), less its normal part.
      const Vec3 n = (1.0 / norm(b.area[k])) * b.area[k];
      const Vec3 t = (-1.0 / norm(b.area[k])) * ts[k];
      const Vec3 shear = t - dot(t, n) * n;
      const auto v = 3 * static_cast<std::size_t>(b.vertices[k]);
      f.skin_friction[v] = shear.x / q_inf;
      f.skin_friction[v + 1] = shear.y / q_inf;
      f.skin_friction[v + 2] = shear.z / q_inf;
    }
  }
}

std::vector<std::filesystem::path> write_wall_surfaces(const PreparedGrid& g,
                                                       const flow::FlowGeometry& geometry,
                                                       const FlowFields& f,
                                                       const std::filesystem::path& folder,
                                                       const std::string& suffix) {
  std::vector<std::filesystem::path> written;
  for (std::size_t m = 0; m < geometry.marker_kind.size(); ++m) {
    if (!flow::is_wall(geometry.marker_kind[m])) continue;
    const mesh::Index marker = g.grid.mesh.find_marker(g.dual.boundary[m].marker);
    const std::vector<mesh::Index> vs = io::marker_vertices(g.grid.mesh, marker);
    const bool friction =
        !f.skin_friction.empty() && geometry.marker_kind[m] == flow::BoundaryKind::no_slip_wall;
    FlowFields s;
    for (mesh::Index v : vs) {
      const auto i = static_cast<std::size_t>(v);
      s.pressure.push_back(f.pressure[i]);
      s.cp.push_back(f.cp[i]);
      s.mach.push_back(f.mach[i]);
      if (friction)
        s.skin_friction.insert(s.skin_friction.end(), f.skin_friction.begin() + 3 * i,
                               f.skin_friction.begin() + 3 * i + 3);
    }
    std::vector<io::Field> fields{
        {"pressure", 1, s.pressure}, {"cp", 1, s.cp}, {"mach", 1, s.mach}};
    if (friction) fields.push_back({"skin_friction", 3, s.skin_friction});
    const std::filesystem::path file =
        folder / fmt::format("surface_{}{}.vtp", g.dual.boundary[m].marker, suffix);
    io::write_vtp(file, g.grid.mesh, marker, fields);
    written.push_back(file);
  }
  return written;
}

}  // namespace mtsflow::app
