#include "engine/flow/turbulence_sst_equations.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "engine/core/deterministic_sum.hpp"
#include "engine/core/error.hpp"
#include "engine/flow/turbulence_sa_residual.hpp"
#include "engine/flow/turbulence_sst_residual.hpp"
#include "engine/flow/vertex_loops.hpp"

namespace mtsflow::flow {

SstEquations::SstEquations(const SstConstants& constants, const FlowGeometry& geometry,
                           const SstFreestream& farfield, int sweeps)
    : c_(constants), geometry_(&geometry), farfield_(farfield), sweeps_(sweeps) {
  const std::size_t n = geometry.points.size();
  for (std::vector<double>* a :
       {&k_, &omega_, &rho_k_, &rho_omega_, &f1_, &residual_k_, &residual_omega_, &outflow_k_,
        &outflow_omega_, &jacobian_k_, &jacobian_omega_, &diagonal_, &delta_})
    a->resize(n);
  grad_k_.resize(n);
  grad_omega_.resize(n);
  const auto edges = static_cast<std::size_t>(geometry.dual->edges.size());
  edge_mass_.resize(edges);
  edge_diffusion_k_.resize(edges);
  edge_diffusion_omega_.resize(edges);
  for (std::size_t v = 0; v < n; ++v)
    if (geometry.no_slip[v]) no_slip_.push_back(static_cast<mesh::Index>(v));
}

void SstEquations::set_wall_distance(std::span<const double> distance_m) {
  const FlowGeometry& g = *geometry_;
  if (distance_m.size() != g.points.size())
    throw std::invalid_argument(
        "SstEquations::set_wall_distance: one distance per vertex expected");
  distance_.assign(distance_m.begin(), distance_m.end());
  first_distance_.assign(no_slip_.size(), 0.0);
  const mesh::VertexGraph& graph = g.graph;
  for (std::size_t n = 0; n < no_slip_.size(); ++n) {
    const mesh::Index v = no_slip_[n];
    double off_wall = std::numeric_limits<double>::infinity();
    double shortest = std::numeric_limits<double>::infinity();
    for (std::int64_t s = graph.begin(v); s < graph.end(v); ++s) {
      const auto j = static_cast<std::size_t>(graph.neighbour[static_cast<std::size_t>(s)]);
      shortest = std::min(shortest, norm(g.points[j] - g.points[static_cast<std::size_t>(v)]));
      if (!g.no_slip[j]) off_wall = std::min(off_wall, distance_[j]);
    }
    first_distance_[n] = std::isfinite(off_wall) && off_wall > 0.0 ? off_wall : shortest;
  }
}

double SstEquations::wall_omega(std::size_t n, double mu_w, double rho_w) const {
  const double d1 = first_distance_[n];
  return 60.0 * mu_w / (rho_w * c_.beta1 * d1 * d1);
}

void SstEquations::impose_wall_values(std::span<const State5> w,
                                      std::span<const double> viscosity) {
  for (std::size_t n = 0; n < no_slip_.size(); ++n) {
    const auto v = static_cast<std::size_t>(no_slip_[n]);
    k_[v] = 0.0;
    rho_k_[v] = 0.0;
    omega_[v] = first_distance_.empty() ? farfield_.omega : wall_omega(n, viscosity[v], w[v][0]);
    rho_omega_[v] = w[v][0] * omega_[v];
  }
}

void SstEquations::initialise(std::span<const State5> w, std::span<const double> viscosity) {
  std::fill(k_.begin(), k_.end(), farfield_.k);
  std::fill(omega_.begin(), omega_.end(), farfield_.omega);
  follow_density(w, viscosity);
}

void SstEquations::follow_density(std::span<const State5> w, std::span<const double> viscosity) {
  for_vertices(w.size(), [&](std::size_t v) {
    rho_k_[v] = w[v][0] * k_[v];
    rho_omega_[v] = w[v][0] * omega_[v];
  });
  impose_wall_values(w, viscosity);
}

namespace {

SstResidualInput input(const TurbulenceContext& ctx, std::span<const double> k,
                       std::span<const double> omega, std::span<const Vec3> grad_k,
                       std::span<const Vec3> grad_omega, std::span<const double> distance,
                       std::span<const double> f1, std::span<const double> eddy,
                       const SstFreestream& farfield) {
  return {ctx.w,    ctx.grad, ctx.viscosity, k,        omega, grad_k, grad_omega,
          distance, f1,       eddy,          farfield, {},    {}};
}

}  // namespace

void SstEquations::eddy_viscosity(const TurbulenceContext& ctx, std::span<double> eddy) {
  if (distance_.empty())
    throw std::logic_error("SstEquations: the wall distance is needed (set_wall_distance)");
  sst_vertex_terms(
      c_, input(ctx, k_, omega_, grad_k_, grad_omega_, distance_, f1_, eddy, farfield_), f1_, eddy);
}

void SstEquations::residual(const TurbulenceContext& ctx, std::span<double> eddy) {
  if (distance_.empty())
    throw std::logic_error("SstEquations: the wall distance is needed (set_wall_distance)");
  const std::size_t n = ctx.w.size();
  for_vertices(n, [&](std::size_t v) {
    k_[v] = rho_k_[v] / ctx.w[v][0];
    omega_[v] = rho_omega_[v] / ctx.w[v][0];
  });
  impose_wall_values(ctx.w, ctx.viscosity);
  ctx.gradient->compute(std::span<const double>(k_), std::span<Vec3>(grad_k_));
  ctx.gradient->compute(std::span<const double>(omega_), std::span<Vec3>(grad_omega_));
  SstResidualInput in =
      input(ctx, k_, omega_, grad_k_, grad_omega_, distance_, f1_, eddy, farfield_);
  const mesh::EdgeCellPieces& pieces = geometry_->dual->cell_pieces;
  if (!pieces.empty()) {
    // The dual is rebuilt when the grid moves: its pieces may be new, the cells are the same.
    cell_grad_k_.resize(static_cast<std::size_t>(pieces.cell_count()));
    cell_grad_omega_.resize(cell_grad_k_.size());
    mesh::cell_gradients(pieces, k_, cell_grad_k_);
    mesh::cell_gradients(pieces, omega_, cell_grad_omega_);
    in.cell_grad_k = cell_grad_k_;
    in.cell_grad_omega = cell_grad_omega_;
  }
  sst_vertex_terms(c_, in, f1_, eddy);
  const SstResidualOutput out{
      edge_mass_,
      {residual_k_, edge_diffusion_k_, outflow_k_, jacobian_k_},
      {residual_omega_, edge_diffusion_omega_, outflow_omega_, jacobian_omega_}};
  add_sst_edge_fluxes(c_, *geometry_, in, out);
  add_sst_boundary_fluxes(*geometry_, in, out);
  add_sst_sources(c_, *geometry_, in, out);
  const std::vector<double>& volume = geometry_->dual->volume;
  if (ctx.unsteady) {
    const bool second = ctx.bdf[2] != 0.0;
    for_vertices(n, [&](std::size_t v) {
      double tk = ctx.bdf[0] * volume[v] * rho_k_[v] + ctx.bdf[1] * ctx.volume_n[v] * rho_k_n_[v];
      double tw =
          ctx.bdf[0] * volume[v] * rho_omega_[v] + ctx.bdf[1] * ctx.volume_n[v] * rho_omega_n_[v];
      if (second) {
        tk += ctx.bdf[2] * ctx.volume_nm1[v] * rho_k_nm1_[v];
        tw += ctx.bdf[2] * ctx.volume_nm1[v] * rho_omega_nm1_[v];
      }
      residual_k_[v] += tk;
      residual_omega_[v] += tw;
    });
  }
  for (mesh::Index v : no_slip_) {
    residual_k_[static_cast<std::size_t>(v)] = 0.0;
    residual_omega_[static_cast<std::size_t>(v)] = 0.0;
  }
  const auto rms = [&](const std::vector<double>& r) {
    const double sum = deterministic_sum(n, [&](std::size_t v) {
      const double x = r[v] / volume[v];
      return x * x;
    });
    return std::sqrt(sum / static_cast<double>(n));
  };
  norm_k_ = rms(residual_k_);
  norm_omega_ = rms(residual_omega_);
}

void SstEquations::throw_not_finite(const char* name, std::size_t v,
                                    std::span<const double> residual,
                                    std::span<const double> rho_phi) const {
  const Vec3& x = geometry_->points[v];
  throw RunError(fmt::format(
      "SST: the {} increment is not finite at vertex {} (x = {:.6g}, {:.6g}, {:.6g} m): residual "
      "{:.6g}, implicit diagonal {:.6g}, previous value {:.6g}, k {:.6g} J/kg, omega {:.6g} 1/s, "
      "wall distance {:.6g} m",
      name, v, x.x, x.y, x.z, residual[v], diagonal_[v], rho_phi[v], k_[v], omega_[v],
      distance_[v]));
}

void SstEquations::update(const TurbulenceContext& ctx, std::span<double> eddy) {
  const FlowGeometry& g = *geometry_;
  const auto solve = [&](std::vector<double>& residual, std::vector<double>& diffusion,
                         std::vector<double>& outflow, std::vector<double>& jacobian,
                         std::vector<double>& rho_phi, const char* name) {
    const SaResidualOutput coefficients{residual, edge_mass_, diffusion, outflow, jacobian};
    sa_implicit_diagonal(g, ctx.w, ctx.time_term, coefficients, diagonal_);
    sa_implicit_solve(g, {ctx.w, residual, diagonal_, edge_mass_, diffusion, ctx.lines}, delta_,
                      sweeps_);
    // Positivity: never below a tenth of the previous value. A non-finite increment leaves its
    // vertex as it was and stops the run, naming the first one.
    const std::size_t bad = first_failing_vertex(ctx.w.size(), [&](std::size_t v) {
      if (!std::isfinite(delta_[v])) return false;
      rho_phi[v] = std::max(rho_phi[v] + delta_[v], 0.1 * rho_phi[v]);
      return true;
    });
    if (bad != no_vertex) throw_not_finite(name, bad, residual, rho_phi);
  };
  solve(residual_k_, edge_diffusion_k_, outflow_k_, jacobian_k_, rho_k_, "rho k");
  solve(residual_omega_, edge_diffusion_omega_, outflow_omega_, jacobian_omega_, rho_omega_,
        "rho omega");
  average_pairs<double>(ctx.span_pairs, rho_k_);
  average_pairs<double>(ctx.span_pairs, rho_omega_);
  for_vertices(ctx.w.size(), [&](std::size_t v) {
    k_[v] = rho_k_[v] / ctx.w[v][0];
    omega_[v] = rho_omega_[v] / ctx.w[v][0];
  });
  impose_wall_values(ctx.w, ctx.viscosity);
  eddy_viscosity(ctx, eddy);
}

void SstEquations::begin_physical_step() {
  rho_k_nm1_.swap(rho_k_n_);
  rho_omega_nm1_.swap(rho_omega_n_);
  rho_k_n_ = rho_k_;
  rho_omega_n_ = rho_omega_;
}

}  // namespace mtsflow::flow
