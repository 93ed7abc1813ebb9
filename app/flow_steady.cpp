// A steady flow run (`mtsflow run` on a case with [flow] mode = "steady"): pseudo-time
// iterations of the case's first grid through the pseudo-time flow graph, with the CFL ramp, until
// the density residual has dropped `residual_orders` or `max_iterations` are done. Writes the
// history (residual, CFL, force coefficients per iteration), the volume solution (.vtu), the
// surface pressure of every slip wall (.vtp), a checkpoint, the graph (DOT) and a report.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "app/flow_run.hpp"
#include "app/progress.hpp"
#include "engine/core/error.hpp"
#include "engine/flow/forces.hpp"
#include "engine/flow/freestream.hpp"
#include "graph/pseudo_time_graph.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/hdf5/history.hpp"
#include "io/vtk/vtp_writer.hpp"
#include "io/vtk/vtu_writer.hpp"

namespace mtsflow::app {

int steady_flow_run(const io::Case& c, std::vector<PreparedGrid>& grids,
                    const std::filesystem::path& out, const std::filesystem::path& dump_graph) {
  const io::FlowSpec& spec = *c.flow;
  const PreparedGrid& g = grids.front();
  if (grids.size() > 1)
    spdlog::warn("[flow]: solving on grid '{}' only (overset assembly is not available yet)",
                 g.grid.name);
  const flow::Gas gas;
  const flow::Prim inf = freestream(gas, spec);
  const double q_inf = flow::dynamic_pressure(inf);
  const flow::FlowGeometry geometry = flow_geometry(c, g);
  flow::FlowSolver solver(gas, geometry, inf, solver_options(spec));
  set_wall_distance(c, g, geometry, solver);
  graph::PseudoTimeGraph iteration({{g.grid.name, &solver}});
  spdlog::info(
      "steady flow on '{}': {} vertices, {} edges in {} colours, {} vertex colours; M = "
      "{}, alpha = {} deg, p = {:.6g} Pa, {}, {} {} order, {}",
      g.grid.name, geometry.vertex_count(), g.dual.edges.size(),
      geometry.edge_colours.colour_count(), geometry.vertex_colours.colour_count(), spec.mach,
      spec.angle_of_attack_deg, inf.p, spec.model, spec.flux,
      spec.second_order ? "second" : "first", spec.implicit);
  log_implicit_lines(solver);

  const auto loads = [&] { return wall_coefficients(spec, g, geometry, solver, inf); };

  io::History history =
      io::History::create((out / "history.h5").string(), {{"residual_rho", "kg/(m^3 s)"},
                                                          {"residual_drop_orders", ""},
                                                          {"cfl", ""},
                                                          {"cl", ""},
                                                          {"cd", ""},
                                                          {"cs", ""},
                                                          {"cm", ""}});
  Progress progress("steady flow", spec.max_iterations, "iterations");
  const auto start = std::chrono::steady_clock::now();
  double first = 0.0, drop = 0.0;
  std::int64_t it = 0;
  std::vector<flow::State5> last_good(solver.primitive().begin(), solver.primitive().end());
  try {
    for (it = 1; it <= spec.max_iterations; ++it) {
      const double cfl = ramped_cfl(spec, it);
      solver.set_cfl(cfl);
      solver.set_first_order(it <= spec.first_order_iterations);
      if (it == spec.first_order_iterations + 1 && spec.first_order_iterations > 0)
        spdlog::info("second order from iteration {}", it);
      const double norm = iteration.run().front();
      // The drop is measured from the largest residual so far: an impulsive start is not always
      // the worst (a no-slip wall in a uniform stream starts at round-off and rises).
      first = std::max(first, norm);
      drop = first > 0.0 && norm > 0.0 ? std::log10(first / norm) : 0.0;
      const flow::Coefficients k = loads();
      history.append(it, 0.0,
                     std::vector<double>{norm, drop, cfl, k.lift, k.drag, k.side, k.pitch});
      if (freezes_limiter(spec) && !solver.limiter_frozen() && drop >= spec.limiter_freeze_orders) {
        solver.freeze_limiter(true);
        spdlog::info("limiter frozen at iteration {} (residual dropped {:.2f} orders)", it, drop);
      }
      if (it % 50 == 0) last_good.assign(solver.primitive().begin(), solver.primitive().end());
      progress.update(it);
      if (drop >= spec.residual_orders) break;
    }
  } catch (const RunError& e) {
    history.close();
    const FlowFields f = flow_fields(gas, last_good, inf.p, q_inf);
    io::write_vtu(out / "last_good.vtu", g.grid.mesh, f.point_fields());
    // The state the failure left (non-finite values included) with the turbulence model's
    // fields, the limiter and the residual of the failing iteration: where it went wrong.
    FlowFields failed = flow_fields(gas, solver.primitive(), inf.p, q_inf);
    add_solver_fields(failed, solver, g.dual.volume);
    io::write_vtu(out / "failed.vtu", g.grid.mesh, failed.point_fields());
    throw RunError(fmt::format(
        "{} (iteration {}); the last good state (iteration {}) is in {}, the failed one in {}",
        e.what(), it, (it / 50) * 50, (out / "last_good.vtu").string(),
        (out / "failed.vtu").string()));
  }
  it = std::min(it, spec.max_iterations);
  progress.finish();
  history.close();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  solver.refresh_viscous();
  FlowFields f = flow_fields(gas, solver.primitive(), inf.p, q_inf);
  add_skin_friction(f, solver, q_inf);
  add_solver_fields(f, solver, g.dual.volume);
  io::write_vtu(out / "solution.vtu", g.grid.mesh, f.point_fields());
  write_wall_surfaces(g, geometry, f, out, "");
  io::CheckpointData data;
  data.integers["iteration"] = {it};
  data.strings["case"] = c.name;
  add_flow_state(data, g.grid.name, solver);
  io::write_checkpoint((out / "checkpoint.h5").string(), data);
  std::ofstream(dump_graph.empty() ? out / "flow_graph.dot" : dump_graph)
      << iteration.stages().dot();

  const WallLoads wl = wall_loads(spec, g, geometry, solver, inf);
  const flow::Coefficients& k = wl.total;
  fmt::print("{:<28} {:>8} {:>10}\n", "stage", "calls", "time s");
  for (const graph::StageTiming& t : iteration.stages().timings())
    fmt::print("{:<28} {:>8} {:>10.3f}\n", t.name, t.calls, t.seconds);
  const std::string report = fmt::format(
      "steady flow '{}' on grid '{}' ({} vertices): {} iterations, residual dropped {:.2f} "
      "orders, {:.3f} s ({:.3g} s per iteration, {:.3g} vertex-iterations/s)\n"
      "M = {}, alpha = {} deg, q = {:.6g} Pa, S_ref = {} m^2, L_ref = {} m\n"
      "CL = {:.6f}  CD = {:.6f}  CS = {:.6f}  CM = {:.6f}\n{}",
      c.name, g.grid.name, geometry.vertex_count(), it, drop, seconds,
      seconds / static_cast<double>(it),
      static_cast<double>(geometry.vertex_count()) * static_cast<double>(it) / seconds, spec.mach,
      spec.angle_of_attack_deg, q_inf, spec.reference_area_m2, spec.reference_length_m, k.lift,
      k.drag, k.side, k.pitch,
      solver.viscous()
          ? fmt::format("pressure: CL = {:.6f}  CD = {:.6f}; friction: CL = {:.6f}  CD = {:.6f}\n",
                        wl.pressure.lift, wl.pressure.drag, wl.friction.lift, wl.friction.drag)
          : std::string());
  fmt::print("{}", report);
  std::ofstream(out / "report.txt") << report;
  if (drop < spec.residual_orders)
    spdlog::warn("the residual dropped {:.2f} orders, not the {} asked, in {} iterations", drop,
                 spec.residual_orders, it);
  spdlog::info("wrote {}, solution.vtu, surface_*.vtp, checkpoint.h5, report.txt in {}",
               history.path(), out.string());
  return 0;
}

}  // namespace mtsflow::app
