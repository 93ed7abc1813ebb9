#include "app/flow_outputs.hpp"

#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <fstream>

#include "io/vtk/vtu_writer.hpp"

namespace mtsflow::app {

FlowOutputs::FlowOutputs(const flow::Gas& gas, const flow::Prim& inf, double q_inf,
                         std::filesystem::path out)
    : gas_(gas),
      inf_(inf),
      q_inf_(q_inf),
      out_(std::move(out)),
      volume_(out_ / "solution.pvd"),
      surface_(out_ / "surface.pvd"),
      start_(std::chrono::steady_clock::now()) {}

void FlowOutputs::write_series(const PreparedGrid& g, const flow::FlowGeometry& geometry,
                               flow::FlowSolver& solver, std::int64_t step, double time_s) {
  solver.refresh_viscous();
  FlowFields f = flow_fields(gas_, solver.primitive(), inf_.p, q_inf_);
  add_skin_friction(f, solver, q_inf_);
  add_turbulence_fields(f, solver);
  const std::filesystem::path vtu =
      out_ / "solution" / fmt::format("{}_{:06d}.vtu", g.grid.name, step);
  io::write_vtu(vtu, g.grid.mesh, f.point_fields());
  volume_.add(time_s, 0, vtu);
  volume_.write();
  int part = 0;
  for (const auto& file :
       write_wall_surfaces(g, geometry, f, out_ / "solution", fmt::format("_{:06d}", step)))
    surface_.add(time_s, part++, file);
  surface_.write();
}

void FlowOutputs::write_steady(const PreparedGrid& g, const flow::FlowGeometry& geometry,
                               flow::FlowSolver& solver) {
  solver.refresh_viscous();
  FlowFields f = flow_fields(gas_, solver.primitive(), inf_.p, q_inf_);
  add_skin_friction(f, solver, q_inf_);
  add_solver_fields(f, solver, g.dual.volume);
  io::write_vtu(out_ / "solution.vtu", g.grid.mesh, f.point_fields());
  write_wall_surfaces(g, geometry, f, out_, "");
}

std::pair<std::filesystem::path, std::filesystem::path> FlowOutputs::write_failure(
    const PreparedGrid& g, const flow::FlowSolver& solver,
    std::span<const flow::State5> last_good) {
  const FlowFields f = flow_fields(gas_, last_good, inf_.p, q_inf_);
  io::write_vtu(out_ / "last_good.vtu", g.grid.mesh, f.point_fields());
  // The state the failure left (non-finite values included) with the turbulence model's fields,
  // the limiter and the residual of the failing iteration: where it went wrong.
  FlowFields failed = flow_fields(gas_, solver.primitive(), inf_.p, q_inf_);
  add_solver_fields(failed, solver, g.dual.volume);
  io::write_vtu(out_ / "failed.vtu", g.grid.mesh, failed.point_fields());
  return {out_ / "last_good.vtu", out_ / "failed.vtu"};
}

void FlowOutputs::write_timings(const PseudoTimeLoop& loop) {
  const graph::StageGraph& stages = loop.pseudo_time().stages();
  std::ofstream(out_ / "flow_graph.dot") << stages.dot();
  for (const graph::StageTiming& t : stages.timings())
    fmt::print("{:<28} {:>8} {:>10.3f}\n", t.name, t.calls, t.seconds);
}

void FlowOutputs::write_report(const std::string& report) {
  fmt::print("{}", report);
  std::ofstream(out_ / "report.txt") << report;
}

void FlowOutputs::steady_report(const io::Case& c, const PreparedGrid& g,
                                const flow::FlowGeometry& geometry, const flow::FlowSolver& solver,
                                const PseudoTimeLoop& loop) {
  const io::FlowSpec& spec = *c.flow;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::int64_t it = loop.iterations();
  const double drop = loop.drop();
  write_timings(loop);
  const WallLoads wl = wall_loads(spec, g, geometry, solver, inf_);
  const flow::Coefficients& k = wl.total;
  write_report(fmt::format(
      "steady flow '{}' on grid '{}' ({} vertices): {} iterations, residual dropped {:.2f} "
      "orders, {:.3f} s ({:.3g} s per iteration, {:.3g} vertex-iterations/s)\n"
      "M = {}, alpha = {} deg, q = {:.6g} Pa, S_ref = {} m^2, L_ref = {} m\n"
      "CL = {:.6f}  CD = {:.6f}  CS = {:.6f}  CM = {:.6f}\n{}",
      c.name, g.grid.name, geometry.vertex_count(), it, drop, seconds,
      seconds / static_cast<double>(it),
      static_cast<double>(geometry.vertex_count()) * static_cast<double>(it) / seconds, spec.mach,
      spec.angle_of_attack_deg, q_inf_, spec.reference_area_m2, spec.reference_length_m, k.lift,
      k.drag, k.side, k.pitch,
      solver.viscous()
          ? fmt::format("pressure: CL = {:.6f}  CD = {:.6f}; friction: CL = {:.6f}  CD = {:.6f}\n",
                        wl.pressure.lift, wl.pressure.drag, wl.friction.lift, wl.friction.drag)
          : std::string()));
  if (drop < spec.residual_orders)
    spdlog::warn("the residual dropped {:.2f} orders, not the {} asked, in {} iterations", drop,
                 spec.residual_orders, it);
}

}  // namespace mtsflow::app
