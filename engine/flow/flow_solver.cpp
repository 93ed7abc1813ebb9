#include "engine/flow/flow_solver.hpp"

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/core/deterministic_sum.hpp"
#include "engine/core/error.hpp"
#include "engine/core/named_enum.hpp"
#include "engine/flow/lusgs.hpp"
#include "engine/flow/sgs.hpp"

namespace mtsflow::flow {

namespace {

constexpr std::size_t grain = 4096;

bool physical(const State5& w) {
  return std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2]) && std::isfinite(w[3]) &&
         std::isfinite(w[4]) && w[0] > 0.0 && w[4] > 0.0;
}

}  // namespace

std::string_view implicit_scheme_name(ImplicitScheme scheme) {
  switch (scheme) {
    case ImplicitScheme::lusgs:
      return "lusgs";
    case ImplicitScheme::sgs:
      return "sgs";
    case ImplicitScheme::line_sgs:
      return "line_sgs";
  }
  return "unknown";
}

ImplicitScheme parse_implicit_scheme(std::string_view name, std::string_view key) {
  return parse_named(name, all_implicit_schemes, implicit_scheme_name, key, "implicit scheme");
}

std::string_view flow_model_name(FlowModel model) {
  switch (model) {
    case FlowModel::euler:
      return "euler";
    case FlowModel::laminar:
      return "laminar";
    case FlowModel::sa:
      return "sa";
    case FlowModel::sa_neg:
      return "sa_neg";
    case FlowModel::sst:
      return "sst";
  }
  return "unknown";
}

FlowModel parse_flow_model(std::string_view name, std::string_view key) {
  return parse_named(name, all_flow_models, flow_model_name, key, "flow model");
}

FlowSolver::FlowSolver(const Gas& gas, const FlowGeometry& geometry, const Prim& freestream,
                       const SolverOptions& options)
    : gas_(gas),
      geometry_(&geometry),
      freestream_(freestream),
      options_(options),
      implicit_(options.implicit) {
  if (options.sgs_sweeps < 1)
    throw InputError(
        fmt::format("flow.sgs_sweeps: must be at least 1, found {}", options.sgs_sweeps));
  if (options.turbulence_sweeps < 1)
    throw InputError(fmt::format("flow.turbulence_sweeps: must be at least 1, found {}",
                                 options.turbulence_sweeps));
  const auto n = static_cast<std::size_t>(geometry.vertex_count());
  u_.resize(n);
  w_.resize(n);
  r_.resize(n);
  du_.resize(n);
  if (implicit_ == ImplicitScheme::lusgs) dstar_.resize(n);
  if (implicit_ == ImplicitScheme::sgs) {
    sgs_factors_.resize(n);
    sgs_terms_.resize(n);
  }
  if (implicit_ == ImplicitScheme::line_sgs) sgs_terms_.resize(n);
  spectral_sum_.resize(n);
  diagonal_.resize(n);
  edge_spectral_.resize(static_cast<std::size_t>(geometry.dual->edges.size()));
  const bool viscous = options.model != FlowModel::euler;
  if (options.second_order || viscous) {
    gradient_.emplace(geometry.graph, *geometry.dual, geometry.points, options.gradient,
                      options.gradient_weighting);
    grad_.resize(n);
  }
  if (options.second_order) {
    limiter_.emplace(geometry.graph, *geometry.dual, geometry.points, options.limiter);
    phi_.resize(n);
  }
  if (viscous) {
    viscosity_.resize(n);
    viscous_sum_.resize(n);
    edge_viscous_.resize(edge_spectral_.size());
  }
  const double mu_inf =
      viscosity(options.transport, freestream.p / (freestream.rho * gas.gas_constant_J_per_kg_K));
  if (is_turbulent(options.model)) {
    eddy_.resize(n);
    time_term_.resize(n);
  }
  if (options.model == FlowModel::sst) {
    const auto positive = [](std::string_view key, double value, std::string_view what) {
      if (!(value > 0.0) || !std::isfinite(value))
        throw InputError(
            fmt::format("{}: the SST model needs a positive {}, found {}", key, what, value));
    };
    positive("flow.turbulence_intensity", options.turbulence_intensity,
             "free-stream turbulence intensity (a fraction)");
    positive("flow.eddy_viscosity_ratio", options.eddy_viscosity_ratio,
             "free-stream eddy-viscosity ratio mu_t/mu");
    if (!(norm(freestream.u) > 0.0))
      throw InputError(
          "flow.mach: the SST model sets k and omega of the free stream from its speed, found a "
          "free stream at rest");
    sst_.emplace(options.sst, geometry,
                 sst_freestream(freestream.rho, mu_inf, norm(freestream.u),
                                options.turbulence_intensity, options.eddy_viscosity_ratio),
                 options.turbulence_sweeps);
  }
  if (is_spalart_allmaras(options.model))
    sa_.emplace(options.sa, geometry, sa_farfield_nu_tilde(mu_inf / freestream.rho),
                options.model == FlowModel::sa, options.turbulence_sweeps);
  for (std::size_t m = 0; m < geometry.marker_kind.size(); ++m) {
    if (geometry.marker_kind[m] != BoundaryKind::no_slip_wall) continue;
    if (!viscous)
      throw InputError(fmt::format(
          "flow.boundary: marker '{}' is a no_slip_wall, which needs a viscous flow.model "
          "(laminar, sa, sa_neg, sst), found euler",
          geometry.dual->boundary[m].marker));
    const std::vector<mesh::Index>& vs = geometry.dual->boundary[m].vertices;
    no_slip_.insert(no_slip_.end(), vs.begin(), vs.end());
  }
  std::sort(no_slip_.begin(), no_slip_.end());
  no_slip_.erase(std::unique(no_slip_.begin(), no_slip_.end()), no_slip_.end());
  if (implicit_ == ImplicitScheme::line_sgs)
    lines_ = mesh::build_implicit_lines(geometry.graph, *geometry.dual, geometry.points, no_slip_,
                                        options.line_ratio, options.line_interior);
  find_symmetry_vertices();
  find_span_pairs();
  if (options.time != TimeScheme::steady && !(options.physical_step_s > 0.0))
    throw InputError(
        fmt::format("flow.time_step_s: dual time stepping needs a positive physical "
                    "step, found {}",
                    options.physical_step_s));
  initialise(freestream);
}

void FlowSolver::initialise(const Prim& w) {
  const State5 u = to_array(to_cons(gas_, w));
  std::fill(u_.begin(), u_.end(), u);
  impose_strong_values();
  primitives();
  if (sa_) sa_->initialise(w_);
  if (sst_) {
    vertex_viscosity(gas_, options_.transport, w_, viscosity_);
    sst_->initialise(w_, viscosity_);
  }
  turbulence_from_primitive();
}

void FlowSolver::set_primitive(std::span<const State5> w) {
  for_vertices(u_.size(),
               [&](std::size_t v) { u_[v] = to_array(to_cons(gas_, prim_from_array(w[v]))); });
  impose_strong_values();
  primitives();
  turbulence_from_primitive();
}

void FlowSolver::set_turbulence(std::span<const double> nu_tilde) {
  if (!turbulent()) throw std::logic_error("FlowSolver::set_turbulence: not a turbulence model");
  if (nu_tilde.size() != turbulence().size())  // SST: no nu~
    throw std::invalid_argument("FlowSolver::set_turbulence: one value per vertex expected");
  if (sa_) sa_->set_nu_tilde(w_, nu_tilde);
  turbulence_from_primitive();
}

void FlowSolver::set_wall_distance(std::vector<double> distance_m) {
  if (distance_m.size() != u_.size())
    throw std::invalid_argument("FlowSolver::set_wall_distance: one distance per vertex expected");
  wall_distance_ = std::move(distance_m);
  if (sa_) sa_->set_wall_distance(wall_distance_);
  if (sst_) {
    sst_->set_wall_distance(wall_distance_);
    turbulence_from_primitive();
  }
}

void FlowSolver::require_wall_distance() const {
  if (turbulent() && wall_distance_.empty())
    throw std::logic_error(
        fmt::format("FlowSolver: flow model {} needs the wall distance (set_wall_distance) before "
                    "the first iteration",
                    flow_model_name(options_.model)));
}

void FlowSolver::turbulence_from_primitive() {
  if (!turbulent()) return;
  if (sst_) {
    vertex_viscosity(gas_, options_.transport, w_, viscosity_);
    sst_->follow_density(w_, viscosity_);
  } else {
    sa_->follow_density(w_);
  }
  refresh_eddy_viscosity();
}

void FlowSolver::refresh_eddy_viscosity() {
  vertex_viscosity(gas_, options_.transport, w_, viscosity_);
  if (sst_) {
    if (sst_->has_wall_distance()) {
      sst_->eddy_viscosity(turbulence_context(), eddy_);
    } else {  // before the wall distance is known: mu_t = rho k / omega
      for_vertices(u_.size(), [&](std::size_t v) {
        eddy_[v] = w_[v][0] * std::max(sst_->k()[v], 0.0) / sst_->omega()[v];
      });
    }
  } else {
    sa_->eddy_viscosity(turbulence_context(), eddy_);
  }
}

void FlowSolver::set_source(std::vector<State5> volume_source) {
  if (!volume_source.empty() && volume_source.size() != u_.size())
    throw std::invalid_argument("FlowSolver::set_source: one source per vertex expected");
  source_ = std::move(volume_source);
}

void FlowSolver::fix_states(std::vector<mesh::Index> vertices, std::span<const State5> w) {
  if (vertices.size() != w.size())
    throw std::invalid_argument("FlowSolver::fix_states: one state per vertex expected");
  fixed_ = std::move(vertices);
  fixed_u_.resize(w.size());
  for (std::size_t k = 0; k < w.size(); ++k)
    fixed_u_[k] = to_array(to_cons(gas_, prim_from_array(w[k])));
  impose_strong_values();
  primitives();
  turbulence_from_primitive();
}

void FlowSolver::impose_strong_values() {
  const bool moving = geometry_->moving();
  const double gm1 = gas_.gamma - 1.0;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, no_slip_.size(), grain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
          const auto v = static_cast<std::size_t>(no_slip_[k]);
          const Cons c = cons_from_array(u_[v]);
          const double p = pressure(gas_, c);
          const Vec3 wall = moving ? geometry_->vertex_velocity[v] : Vec3{};
          u_[v] = to_array(Cons{c.rho, c.rho * wall, p / gm1 + 0.5 * c.rho * dot(wall, wall)});
        }
      });
  for_vertices(symmetry_.size(), [&](std::size_t k) {
    const SymmetryVertex& s = symmetry_[k];
    const auto v = static_cast<std::size_t>(s.vertex);
    State5& u = u_[v];
    Vec3 m{u[1], u[2], u[3]};
    const double before = dot(m, m);
    // The momentum relative to the grid loses its normal part (a symmetry plane's vertices move
    // in their plane, so there the grid's normal velocity is 0).
    const Vec3 grid = moving ? u[0] * geometry_->vertex_velocity[v] : Vec3{};
    for (int q = 0; q < s.normals; ++q) m = m - dot(m - grid, s.normal[q]) * s.normal[q];
    u = {u[0], m.x, m.y, m.z, u[4] - 0.5 * (before - dot(m, m)) / u[0]};  // p kept
  });
  average_pairs<State5>(span_pairs_, u_);
  for (std::size_t k = 0; k < fixed_.size(); ++k)
    u_[static_cast<std::size_t>(fixed_[k])] = fixed_u_[k];
}

void FlowSolver::find_span_pairs() {
  span_pairs_.clear();
  if (!options_.quasi_2d) return;
  if (!options_.strong_symmetry)
    throw InputError("flow.quasi_2d: needs flow.symmetry = \"strong\", found \"weak\"");
  // The unit normals of each vertex's symmetry shares (no-slip vertices included).
  const std::size_t n = u_.size();
  const mesh::MedianDual& d = *geometry_->dual;
  std::vector<std::vector<Vec3>> normals(n);
  for (std::size_t m = 0; m < d.boundary.size(); ++m) {
    if (geometry_->marker_kind[m] != BoundaryKind::symmetry) continue;
    const mesh::BoundaryMetrics& b = d.boundary[m];
    for (std::size_t k = 0; k < b.vertices.size(); ++k)
      if (norm(b.area[k]) > 0.0)
        normals[static_cast<std::size_t>(b.vertices[k])].push_back((1.0 / norm(b.area[k])) *
                                                                   b.area[k]);
  }
  // The partner: the one neighbour, also on a symmetry plane, along one of the normals.
  std::vector<mesh::Index> partner(n, -1);
  const mesh::VertexGraph& g = geometry_->graph;
  for (std::size_t i = 0; i < n; ++i) {
    if (normals[i].empty()) continue;
    const auto vi = static_cast<mesh::Index>(i);
    for (auto r = g.begin(vi); r < g.end(vi); ++r) {
      const mesh::Index j = g.neighbour[static_cast<std::size_t>(r)];
      if (normals[static_cast<std::size_t>(j)].empty()) continue;
      const Vec3 e = geometry_->points[static_cast<std::size_t>(j)] - geometry_->points[i];
      bool along = false;
      for (const Vec3& nq : normals[i])
        along = along || norm(e - dot(e, nq) * nq) <= 1e-9 * norm(e);
      if (!along) continue;
      if (partner[i] >= 0)
        throw InputError(
            fmt::format("flow.quasi_2d: vertex {} has two partners across the span", i));
      partner[i] = j;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const mesh::Index j = partner[i];
    const Vec3& x = geometry_->points[i];
    if (j < 0 || partner[static_cast<std::size_t>(j)] != static_cast<mesh::Index>(i))
      throw InputError(fmt::format(
          "flow.quasi_2d: vertex {} at ({}, {}, {}) m has no partner across the span: the grid "
          "must be one layer of cells between two symmetry planes",
          i, x.x, x.y, x.z));
    if (static_cast<mesh::Index>(i) < j) span_pairs_.push_back({static_cast<mesh::Index>(i), j});
  }
}

void FlowSolver::primitives() {
  const std::size_t bad = first_failing_vertex(
      u_.size(),
      [&](std::size_t v) {
        w_[v] = to_array(to_prim(gas_, cons_from_array(u_[v])));
        return physical(w_[v]);
      },
      grain);
  if (bad != no_vertex) {
    const Vec3& x = geometry_->points[bad];
    const State5& w = w_[bad];
    throw RunError(
        fmt::format("non-physical flow state at vertex {} (x = {:.6g}, {:.6g}, {:.6g} "
                    "m): density {:.6g} kg/m^3, pressure {:.6g} Pa, velocity ({:.6g}, "
                    "{:.6g}, {:.6g}) m/s",
                    bad, x.x, x.y, x.z, w[0], w[4], w[1], w[2], w[3]));
  }
}

ResidualInput FlowSolver::residual_input() const {
  if (first_order()) return {w_, {}, {}, freestream_};
  return {w_, grad_, phi_, freestream_};
}

ViscousInput FlowSolver::viscous_input() const {
  return {w_, grad_, viscosity_, eddy_};
}

void FlowSolver::refresh_viscous() {
  if (!viscous()) return;
  gradients();
  vertex_viscosity(gas_, options_.transport, w_, viscosity_);
  if (turbulent()) refresh_eddy_viscosity();
}

void FlowSolver::gradients() {
  require_wall_distance();
  if (gradient_) gradient_->compute(w_, grad_);
}

void FlowSolver::limiters() {
  if (limiter_ && !limiter_frozen_ && !first_order_) limiter_->compute(w_, grad_, phi_);
}

ResidualOutput FlowSolver::residual_output() {
  return {r_, spectral_sum_, edge_spectral_};
}

void FlowSolver::edge_fluxes() {
  clear_residual(residual_output());
  add_edge_fluxes(gas_, options_.residual, *geometry_, residual_input(), residual_output());
}

void FlowSolver::boundary_fluxes() {
  add_boundary_fluxes(gas_, options_.residual, *geometry_, residual_input(), residual_output());
}

void FlowSolver::viscous_fluxes() {
  if (!viscous()) return;
  vertex_viscosity(gas_, options_.transport, w_, viscosity_);
  add_viscous_fluxes(gas_, options_.transport, *geometry_, viscous_input(),
                     {r_, spectral_sum_, viscous_sum_, edge_viscous_});
}

void FlowSolver::volume_sources() {
  if (source_.empty()) return;
  for_vertices(r_.size(), [&](std::size_t v) {
    for (std::size_t q = 0; q < 5; ++q) r_[v][q] -= source_[v][q];
  });
}

void FlowSolver::strong_conditions() {
  for (mesh::Index v : no_slip_)
    for (std::size_t q = 1; q < 4; ++q) r_[static_cast<std::size_t>(v)][q] = 0.0;
  for (const SymmetryVertex& s : symmetry_) {
    State5& r = r_[static_cast<std::size_t>(s.vertex)];
    Vec3 m{r[1], r[2], r[3]};
    for (int q = 0; q < s.normals; ++q) m = m - dot(m, s.normal[q]) * s.normal[q];
    r = {r[0], m.x, m.y, m.z, r[4]};
  }
  average_pairs<State5>(span_pairs_, r_);
  for (mesh::Index v : fixed_) r_[static_cast<std::size_t>(v)] = State5{};
}

void FlowSolver::begin_physical_step() {
  if (options_.time == TimeScheme::steady) return;
  const std::vector<double>& volume = geometry_->dual->volume;
  u_nm1_.swap(u_n_);
  vol_nm1_.swap(vol_n_);
  u_n_ = u_;
  vol_n_ = volume;
  if (sa_) sa_->begin_physical_step();
  if (sst_) sst_->begin_physical_step();
  ++physical_steps_;
  const double dt = options_.physical_step_s;
  if (options_.time == TimeScheme::bdf2 && physical_steps_ >= 2)
    bdf_ = {1.5 / dt, -2.0 / dt, 0.5 / dt};
  else
    bdf_ = {1.0 / dt, -1.0 / dt, 0.0};
}

void FlowSolver::geometry_changed() {
  if (gradient_) gradient_->update_geometry();
  if (limiter_) limiter_->update_geometry();
  find_symmetry_vertices();
}

void FlowSolver::find_symmetry_vertices() {
  symmetry_.clear();
  if (!options_.strong_symmetry && !options_.strong_slip_wall) return;
  const mesh::MedianDual& d = *geometry_->dual;
  std::vector<int> slot(u_.size(), -1);
  for (std::size_t m = 0; m < d.boundary.size(); ++m) {
    const BoundaryKind kind = geometry_->marker_kind[m];
    if (!(kind == BoundaryKind::symmetry && options_.strong_symmetry) &&
        !(kind == BoundaryKind::slip_wall && options_.strong_slip_wall))
      continue;
    const mesh::BoundaryMetrics& b = d.boundary[m];
    for (std::size_t k = 0; k < b.vertices.size(); ++k) {
      const auto v = static_cast<std::size_t>(b.vertices[k]);
      if (geometry_->no_slip[v] || !(norm(b.area[k]) > 0.0)) continue;
      if (slot[v] < 0) {
        slot[v] = static_cast<int>(symmetry_.size());
        symmetry_.push_back({b.vertices[k], 0, {}});
      }
      SymmetryVertex& s = symmetry_[static_cast<std::size_t>(slot[v])];
      // Gram-Schmidt against the normals already there; a (nearly) parallel one adds nothing.
      Vec3 n = (1.0 / norm(b.area[k])) * b.area[k];
      for (int q = 0; q < s.normals; ++q) n = n - dot(n, s.normal[q]) * s.normal[q];
      if (s.normals < 2 && norm(n) > 1e-3) s.normal[s.normals++] = (1.0 / norm(n)) * n;
    }
  }
  std::sort(symmetry_.begin(), symmetry_.end(),
            [](const SymmetryVertex& a, const SymmetryVertex& b) { return a.vertex < b.vertex; });
}

void FlowSolver::unsteady_source() {
  if (options_.time == TimeScheme::steady) return;
  if (physical_steps_ == 0)
    throw std::logic_error("FlowSolver: begin_physical_step() before the first iteration");
  const std::vector<double>& volume = geometry_->dual->volume;
  const bool second = bdf_[2] != 0.0;
  for_vertices(r_.size(), [&](std::size_t v) {
    for (std::size_t q = 0; q < 5; ++q) {
      double t = bdf_[0] * volume[v] * u_[v][q] + bdf_[1] * vol_n_[v] * u_n_[v][q];
      if (second) t += bdf_[2] * vol_nm1_[v] * u_nm1_[v][q];
      r_[v][q] += t;
    }
  });
}

void FlowSolver::time_step() {
  // The physical-time term c0 V_i / dt on the diagonal (dual time stepping).
  const std::vector<double>& volume = geometry_->dual->volume;
  const double c0 = options_.time == TimeScheme::steady ? 0.0 : bdf_[0];
  switch (implicit_) {
    case ImplicitScheme::lusgs: {
      // (1 / CFL) sum (lambda + lambda_v) + (omega / 2) sum lambda + sum lambda_v: the spectral
      // sum holds both radii (time step), the Jacobian's diagonal takes lambda_v once.
      const double factor = 1.0 / options_.cfl + 0.5 * options_.omega;
      const bool viscous = this->viscous();
      for_vertices(diagonal_.size(), [&](std::size_t v) {
        diagonal_[v] = factor * spectral_sum_[v] + c0 * volume[v];
        if (viscous) diagonal_[v] += (1.0 - 0.5 * options_.omega) * viscous_sum_[v];
      });
      break;
    }
    case ImplicitScheme::sgs: {
      // V_i / dt_i = sum_j lambda_ij / CFL with the local time step dt_i = CFL V_i / sum lambda.
      const double factor = 1.0 / options_.cfl;
      for_vertices(diagonal_.size(), [&](std::size_t v) {
        diagonal_[v] = factor * spectral_sum_[v] + c0 * volume[v];
      });
      sgs_factor_diagonal(gas_, *geometry_, {w_, diagonal_, options_.omega, viscous_sum_},
                          sgs_factors_);
      sgs_vertex_terms(gas_, w_, sgs_terms_);
      break;
    }
    case ImplicitScheme::line_sgs: {
      const double factor = 1.0 / options_.cfl;
      for_vertices(diagonal_.size(), [&](std::size_t v) {
        diagonal_[v] = factor * spectral_sum_[v] + c0 * volume[v];
      });
      line_sgs_factor(gas_, *geometry_, lines_, {w_, diagonal_, options_.omega, viscous_sum_},
                      edge_viscous_, line_factors_);
      sgs_vertex_terms(gas_, w_, sgs_terms_);
      break;
    }
  }
}

void FlowSolver::sweep_forward() {
  switch (implicit_) {
    case ImplicitScheme::lusgs:
      lusgs_forward(gas_, *geometry_,
                    {w_, r_, diagonal_, edge_spectral_, options_.omega, edge_viscous_}, dstar_);
      break;
    case ImplicitScheme::sgs:
      sgs_forward(gas_, *geometry_,
                  {w_, r_, sgs_factors_, sgs_terms_, options_.omega, edge_viscous_}, du_, true);
      break;
    case ImplicitScheme::line_sgs:  // every sweep in sweep_backward
      break;
  }
}

void FlowSolver::sweep_backward() {
  switch (implicit_) {
    case ImplicitScheme::lusgs:
      lusgs_backward(gas_, *geometry_,
                     {w_, r_, diagonal_, edge_spectral_, options_.omega, edge_viscous_}, dstar_,
                     du_);
      break;
    case ImplicitScheme::sgs: {
      const SgsInput in{w_, r_, sgs_factors_, sgs_terms_, options_.omega, edge_viscous_};
      sgs_backward(gas_, *geometry_, in, du_);
      for (int k = 1; k < options_.sgs_sweeps; ++k) {
        sgs_forward(gas_, *geometry_, in, du_, false);
        sgs_backward(gas_, *geometry_, in, du_);
      }
      break;
    }
    case ImplicitScheme::line_sgs:
      line_sgs_solve(gas_, *geometry_, lines_, {w_, r_, sgs_terms_, options_.omega, edge_viscous_},
                     line_factors_, du_, options_.sgs_sweeps);
      break;
  }
}

void FlowSolver::update() {
  for_vertices(u_.size(), [&](std::size_t v) {
    for (std::size_t q = 0; q < 5; ++q) u_[v][q] += du_[v][q];
  });
  impose_strong_values();
}

TurbulenceContext FlowSolver::turbulence_context() const {
  return {w_,   grad_,  viscosity_, &*gradient_, time_term_, options_.time != TimeScheme::steady,
          bdf_, vol_n_, vol_nm1_,   &lines_,     span_pairs_};
}

void FlowSolver::turbulence_residual() {
  if (!turbulent()) return;
  require_wall_distance();
  if (options_.time != TimeScheme::steady && physical_steps_ == 0)
    throw std::logic_error("FlowSolver: begin_physical_step() before the first iteration");
  vertex_viscosity(gas_, options_.transport, w_, viscosity_);
  if (sst_)
    sst_->residual(turbulence_context(), eddy_);
  else
    sa_->residual(turbulence_context());
}

void FlowSolver::turbulence_update() {
  if (!turbulent()) return;
  // V_i / dt_i of the mean flow's local time step (+ c0 V_i in dual time).
  const std::vector<double>& volume = geometry_->dual->volume;
  const double c0 = options_.time == TimeScheme::steady ? 0.0 : bdf_[0];
  const double factor = 1.0 / options_.cfl;
  for_vertices(u_.size(),
               [&](std::size_t v) { time_term_[v] = factor * spectral_sum_[v] + c0 * volume[v]; });
  if (sst_) {
    sst_->update(turbulence_context(), eddy_);
    // quasi_2d: k and omega are tied, but mu_t also depends on the vertices' own strain rates.
    average_pairs<double>(span_pairs_, eddy_);
  } else {
    sa_->update(turbulence_context(), eddy_);
  }
}

double FlowSolver::residual_norm() const {
  const std::vector<double>& volume = geometry_->dual->volume;
  const double sum = deterministic_sum(r_.size(), [&](std::size_t v) {
    const double x = r_[v][0] / volume[v];
    return x * x;
  });
  return std::sqrt(sum / static_cast<double>(r_.size()));
}

double FlowSolver::iterate() {
  gradients();
  limiters();
  edge_fluxes();
  boundary_fluxes();
  viscous_fluxes();
  unsteady_source();
  volume_sources();
  strong_conditions();
  const double norm = residual_norm();
  time_step();
  sweep_forward();
  sweep_backward();
  update();
  primitives();
  turbulence_residual();
  turbulence_update();
  return norm;
}

}  // namespace mtsflow::flow
