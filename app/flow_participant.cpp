// The flow participant (flow_participant.hpp): set-up, the stages of a physical step, records.
// Its outputs are written by flow_outputs.cpp.
#include <fmt/core.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>

#include "app/flow_outputs.hpp"
#include "app/flow_participant.hpp"
#include "app/progress.hpp"
#include "app/pseudo_time_loop.hpp"
#include "engine/core/error.hpp"
#include "engine/coupling/body_loads.hpp"
#include "engine/flow/freestream.hpp"
#include "engine/motion/prescribed_motion.hpp"

namespace mtsflow::app {
namespace {

flow::SolverOptions options_of(const io::Case& c) {
  const io::FlowSpec& spec = *c.flow;
  flow::SolverOptions o = solver_options(spec);
  if (spec.mode == io::FlowMode::unsteady) {
    o.time = spec.time_scheme;
    o.physical_step_s = c.step_s;
    o.cfl = spec.cfl;
  }
  return o;
}

class FlowRun final : public FlowParticipant {
 public:
  FlowRun(const io::Case& c, PreparedGrid& g, const coupling::Clock& clock,
          std::filesystem::path out)
      : c_(c),
        spec_(*c.flow),
        g_(g),
        clock_(clock),
        out_(std::move(out)),
        inf_(freestream(gas_, spec_)),
        q_inf_(flow::dynamic_pressure(inf_)),
        geometry_(flow_geometry(c, g)),
        solver_(gas_, geometry_, inf_, options_of(c)),
        moving_(std::make_unique<coupling::MovingGrid>(g.grid, g.dual,
                                                       coupling::prescribed_motion_source(g.grid))),
        loop_(solver_, g.grid.name, spec_, steady(),
              steady() ? spec_.max_iterations : spec_.inner_iterations,
              steady() ? spec_.residual_orders : spec_.inner_orders,
              [this](std::int64_t it, double norm, double drop) { observe(it, norm, drop); }) {
    if (steady() && motion::moves(g.grid))
      spdlog::warn("[flow] mode = \"steady\": grid '{}' is solved at rest, its motion ignored",
                   g.grid.name);
    moving_->set_gcl(gcl());
    log_implicit_lines(solver_);
    set_wall_distance(c_, g_, geometry_, solver_);
  }

  // --- FlowParticipant -------------------------------------------------------------------------
  void set_motion_source(std::unique_ptr<coupling::MotionSource> source) override {
    moving_ = std::make_unique<coupling::MovingGrid>(g_.grid, g_.dual, std::move(source));
    moving_->set_gcl(gcl());
  }
  std::vector<Vec3> nodal_pressure_forces(const std::string& marker,
                                          const std::string& key) const override {
    for (std::size_t m = 0; m < g_.dual.boundary.size(); ++m)
      if (g_.dual.boundary[m].marker == marker && flow::is_wall(geometry_.marker_kind[m]))
        return coupling::nodal_pressure_forces(g_.dual.boundary[m], solver_.primitive(), inf_.p);
    throw InputError(fmt::format("{}: key '{}': '{}' is not a wall marker of grid '{}'",
                                 c_.file.string(), key, marker, g_.grid.name));
  }
  const PreparedGrid& grid() const override { return g_; }
  const flow::FlowSolver& solver() const override { return solver_; }
  double freestream_pressure_pa() const override { return inf_.p; }
  bool steady() const override { return spec_.mode == io::FlowMode::steady; }

  // --- Participant -----------------------------------------------------------------------------
  std::vector<io::Column> columns() const override {
    if (steady())
      return {{"residual_rho", "kg/(m^3 s)"},
              {"residual_drop_orders", ""},
              {"cfl", ""},
              {"cl", ""},
              {"cd", ""},
              {"cs", ""},
              {"cm", ""}};
    return {{"cl", ""},
            {"cd", ""},
            {"cs", ""},
            {"cm", ""},
            {"pitch_deg", "deg"},
            {"inner_iterations", ""},
            {"inner_drop_orders", ""}};
  }

  void record(std::vector<double>& row) const override {
    const flow::Coefficients& k = coefficients_;
    row.insert(row.end(), {k.lift, k.drag, k.side, k.pitch, pitch_deg(clock_.time_s),
                           static_cast<double>(inner_), inner_drop_});
  }

  bool records_iterations() const override { return steady(); }
  void set_history(io::History* history) override { history_ = history; }

  void start() override;
  void add_stages(graph::PhysicalStepGraph& step) override;
  void write_snapshot() override;
  void checkpoint(io::CheckpointData& data) const override {
    if (steady()) data.integers["iteration"] = {loop_.iterations()};
    add_flow_state(data, g_.grid.name, solver_);
  }
  std::string failed(const std::string& what) override;
  void finish() override;

 private:
  /// After each pseudo-time iteration: a steady run's history row, last good state, progress.
  void observe(std::int64_t it, double norm, double drop) {
    if (!steady()) return;
    const flow::Coefficients k = wall_coefficients(spec_, g_, geometry_, solver_, inf_);
    if (history_)
      history_->append(
          it, 0.0, std::vector<double>{norm, drop, loop_.cfl(), k.lift, k.drag, k.side, k.pitch});
    if (it % 50 == 0) last_good_.assign(solver_.primitive().begin(), solver_.primitive().end());
    if (progress_) progress_->update(it);
  }
  double pitch_deg(double t) const {
    return g_.grid.motion == mesh::MotionKind::pitch
               ? motion::pitch_angle(g_.grid.pitch, t) * 180.0 / std::numbers::pi
               : 0.0;
  }
  void take_face_speeds() {
    const coupling::FaceSpeeds& s = moving_->face_speeds();
    geometry_.edge_face_speed = s.edge;
    geometry_.boundary_face_speed = s.boundary;
    geometry_.vertex_velocity = s.vertex_velocity;
  }
  void initial_steady_state();
  /// The wall loads of the current state: a viscous model's friction from the gradients of that
  /// state (refresh_viscous), not those of the last iteration's start.
  flow::Coefficients step_loads() {
    if (solver_.viscous()) solver_.refresh_viscous();
    return wall_coefficients(spec_, g_, geometry_, solver_, inf_);
  }
  /// The GCL of the deforming face speeds: that of the physical time scheme.
  motion::GclScheme gcl() const {
    return solver_.options().time == flow::TimeScheme::bdf1 ? motion::GclScheme::bdf1
                                                            : motion::GclScheme::bdf2;
  }

  const io::Case& c_;
  const io::FlowSpec& spec_;
  PreparedGrid& g_;
  const coupling::Clock& clock_;
  std::filesystem::path out_;
  flow::Gas gas_;
  flow::Prim inf_;
  double q_inf_;
  flow::FlowGeometry geometry_;
  flow::FlowSolver solver_;
  std::unique_ptr<coupling::MovingGrid> moving_;
  PseudoTimeLoop loop_;
  io::History* history_ = nullptr;
  std::unique_ptr<Progress> progress_;
  std::vector<flow::State5> last_good_;
  std::unique_ptr<FlowOutputs> outputs_;
  flow::Coefficients coefficients_;
  std::int64_t inner_ = 0, total_inner_ = 0, unconverged_ = 0;
  double inner_drop_ = 0.0, seconds_ = 0.0;
};

void FlowRun::initial_steady_state() {
  // The steady flow about the grid held at its t = 0 position: a fixed-grid solver of its own,
  // through the same pseudo-time loop as a steady run.
  const flow::FlowGeometry fixed = flow_geometry(c_, g_);
  flow::SolverOptions options = solver_options(spec_);
  options.time = flow::TimeScheme::steady;
  flow::FlowSolver steady(gas_, fixed, inf_, options);
  set_wall_distance(c_, g_, fixed, steady);
  PseudoTimeLoop loop(steady, g_.grid.name, spec_, true, spec_.initial_iterations,
                      spec_.initial_orders);
  graph::StageGraph initial("initial_state");
  initial.add_repeat("pseudo_time", loop.body(), [&](std::int64_t k) { return loop.until(k); });
  initial.run();
  spdlog::info(
      "initial state: steady flow at t = 0, residual dropped {:.2f} orders in {} iterations",
      loop.drop(), loop.iterations());
  if (!loop.converged())
    spdlog::warn("the initial steady solve dropped {:.2f} orders, not the {} asked", loop.drop(),
                 spec_.initial_orders);
  solver_.set_primitive(steady.primitive());
}

void FlowRun::start() {
  outputs_ = std::make_unique<FlowOutputs>(gas_, inf_, q_inf_, out_);
  if (steady()) {
    spdlog::info(
        "steady flow on '{}': {} vertices, {} edges in {} colours, {} vertex colours; M = "
        "{}, alpha = {} deg, p = {:.6g} Pa, {}, {} {} order, {}",
        g_.grid.name, geometry_.vertex_count(), g_.dual.edges.size(),
        geometry_.edge_colours.colour_count(), geometry_.vertex_colours.colour_count(), spec_.mach,
        spec_.angle_of_attack_deg, inf_.p, flow::flow_model_name(spec_.model),
        flow::flux_scheme_name(spec_.flux), spec_.second_order ? "second" : "first",
        flow::implicit_scheme_name(spec_.implicit));
    last_good_.assign(solver_.primitive().begin(), solver_.primitive().end());
    progress_ = std::make_unique<Progress>("steady flow", spec_.max_iterations, "iterations");
    return;
  }
  moving_->start();
  if (moving_->moving()) take_face_speeds();
  solver_.geometry_changed();
  if (spec_.initial == io::InitialState::steady) initial_steady_state();
  spdlog::info(
      "unsteady flow on '{}': {} vertices, {} steps of {} s ({}), {} grid, up to {} "
      "inner iterations or {} orders per step",
      g_.grid.name, geometry_.vertex_count(), c_.steps, c_.step_s, io::to_string(spec_.time_scheme),
      moving_->moving() ? "moving" : "fixed", spec_.inner_iterations, spec_.inner_orders);
  coefficients_ = step_loads();
}

void FlowRun::add_stages(graph::PhysicalStepGraph& step) {
  using graph::Phase;
  const std::string& n = g_.grid.name;
  if (steady()) {
    step.add_repeat(Phase::flow, "pseudo_time " + n, loop_.body(),
                    [this](std::int64_t k) { return loop_.until(k); });
    return;
  }
  step.add(Phase::begin, "begin_physical_step " + n, [this] {
    solver_.begin_physical_step();
    loop_.reset();
  });
  if (moving_->moving()) {
    const auto moved = step.add(Phase::motion, "grid_motion " + n, [this] {
      moving_->move_to(clock_.time_s, clock_.step_s);
      take_face_speeds();
    });
    (void)moved;
    auto last = -1;
    if (solver_.turbulent() && moving_->deforming())
      last = step.add(Phase::geometry, "wall_distance",
                      [this] { set_wall_distance(c_, g_, geometry_, solver_); });
    step.add(
        Phase::geometry, "geometry_changed " + n, [this] { solver_.geometry_changed(); },
        last >= 0 ? std::vector<int>{last} : std::vector<int>{}, "wall_distance_ready");
  }
  step.add_repeat(Phase::flow, "pseudo_time " + n, loop_.body(),
                  [this](std::int64_t k) { return loop_.until(k); });
  step.add(Phase::loads, "wall_loads " + n, [this] {
    inner_ = loop_.iterations();
    inner_drop_ = loop_.drop();
    if (!loop_.converged()) ++unconverged_;
    total_inner_ += inner_;
    coefficients_ = step_loads();
  });
}

void FlowRun::write_snapshot() {
  if (steady()) return;  // a steady run writes its solution once, at the end
  outputs_->write_series(g_, geometry_, solver_, clock_.step, clock_.time_s);
}

std::string FlowRun::failed(const std::string& what) {
  if (!steady()) return what;
  const std::int64_t it = loop_.iterations();
  const auto [good, bad] = outputs_->write_failure(g_, solver_, last_good_);
  return fmt::format(
      "{} (iteration {}); the last good state (iteration {}) is in {}, the failed one in {}", what,
      it, (it / 50) * 50, good.string(), bad.string());
}

void FlowRun::finish() {
  if (steady()) {
    if (progress_) progress_->finish();
    outputs_->write_steady(g_, geometry_, solver_);
    outputs_->steady_report(c_, g_, geometry_, solver_, loop_);
    return;
  }
  outputs_->write_timings(loop_);
  const flow::Coefficients k = wall_coefficients(spec_, g_, geometry_, solver_, inf_);
  const std::string report = fmt::format(
      "unsteady flow '{}' on grid '{}' ({} vertices): {} steps of {} s, {:.1f} inner iterations "
      "per step, {} steps short of {} orders\nfinal CL = {:.6f}  CD = {:.6f}  CM = {:.6f}\n",
      c_.name, g_.grid.name, geometry_.vertex_count(), c_.steps, c_.step_s,
      static_cast<double>(total_inner_) / static_cast<double>(c_.steps), unconverged_,
      spec_.inner_orders, k.lift, k.drag, k.pitch);
  std::string deformed;
  if (moving_->deforming()) {
    const coupling::DeformedQuality& q = moving_->deformed_quality();
    deformed = fmt::format(
        "grid '{}' deformed: worst cell skewness {:.4f} at t = {:.6g} s ({:.4f} at t = 0), "
        "smallest cell volume {:.4e} m^3\n",
        g_.grid.name, q.worst_max_skewness, q.worst_time_s, q.initial_max_skewness,
        q.min_volume_m3);
  }
  outputs_->write_report(report + deformed);
}

}  // namespace

std::unique_ptr<FlowParticipant> make_flow_participant(const io::Case& c, PreparedGrid& grid,
                                                       const coupling::Clock& clock,
                                                       const std::filesystem::path& out) {
  return std::make_unique<FlowRun>(c, grid, clock, out);
}

}  // namespace mtsflow::app
