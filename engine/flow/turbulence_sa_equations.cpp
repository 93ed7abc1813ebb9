#include "engine/flow/turbulence_sa_equations.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/deterministic_sum.hpp"
#include "engine/flow/turbulence_sa_residual.hpp"
#include "engine/flow/vertex_loops.hpp"

namespace mtsflow::flow {

SaEquations::SaEquations(const SaConstants& constants, const FlowGeometry& geometry,
                         double farfield, bool clip, int sweeps)
    : c_(constants), geometry_(&geometry), farfield_(farfield), clip_(clip), sweeps_(sweeps) {
  const std::size_t n = geometry.points.size();
  for (std::vector<double>* a :
       {&nu_tilde_, &rho_nu_tilde_, &residual_, &delta_, &diagonal_, &outflow_, &jacobian_})
    a->resize(n);
  grad_nu_tilde_.resize(n);
  const auto edges = static_cast<std::size_t>(geometry.dual->edges.size());
  edge_mass_.resize(edges);
  edge_diffusion_.resize(edges);
  for (std::size_t v = 0; v < n; ++v)
    if (geometry.no_slip[v]) no_slip_.push_back(static_cast<mesh::Index>(v));
}

void SaEquations::set_wall_distance(std::span<const double> distance_m) {
  if (distance_m.size() != nu_tilde_.size())
    throw std::invalid_argument("SaEquations::set_wall_distance: one distance per vertex expected");
  distance_.assign(distance_m.begin(), distance_m.end());
}

void SaEquations::initialise(std::span<const State5> w) {
  std::fill(nu_tilde_.begin(), nu_tilde_.end(), farfield_);
  follow_density(w);
}

void SaEquations::set_nu_tilde(std::span<const State5> w, std::span<const double> nu_tilde) {
  if (nu_tilde.size() != nu_tilde_.size())
    throw std::invalid_argument("SaEquations::set_nu_tilde: one value per vertex expected");
  std::copy(nu_tilde.begin(), nu_tilde.end(), nu_tilde_.begin());
  follow_density(w);
}

void SaEquations::follow_density(std::span<const State5> w) {
  for (mesh::Index v : no_slip_) nu_tilde_[static_cast<std::size_t>(v)] = 0.0;
  for_vertices(w.size(), [&](std::size_t v) { rho_nu_tilde_[v] = w[v][0] * nu_tilde_[v]; });
}

void SaEquations::eddy_viscosity(const TurbulenceContext& ctx, std::span<double> eddy) const {
  for_vertices(ctx.w.size(), [&](std::size_t v) {
    eddy[v] = sa_eddy_viscosity(c_, ctx.w[v][0], ctx.viscosity[v], nu_tilde_[v]);
  });
}

void SaEquations::residual(const TurbulenceContext& ctx) {
  if (distance_.empty())
    throw std::logic_error("SaEquations: the wall distance is needed (set_wall_distance)");
  const std::size_t n = ctx.w.size();
  for_vertices(n, [&](std::size_t v) { nu_tilde_[v] = rho_nu_tilde_[v] / ctx.w[v][0]; });
  ctx.gradient->compute(std::span<const double>(nu_tilde_), std::span<Vec3>(grad_nu_tilde_));
  const SaResidualInput in{ctx.w,          ctx.grad,  ctx.viscosity, nu_tilde_,
                           grad_nu_tilde_, distance_, farfield_};
  const SaResidualOutput out{residual_, edge_mass_, edge_diffusion_, outflow_, jacobian_};
  add_sa_edge_fluxes(c_, *geometry_, in, out);
  add_sa_boundary_fluxes(*geometry_, in, out);
  add_sa_sources(c_, *geometry_, in, out);
  const std::vector<double>& volume = geometry_->dual->volume;
  if (ctx.unsteady) {
    const bool second = ctx.bdf[2] != 0.0;
    for_vertices(n, [&](std::size_t v) {
      double t = ctx.bdf[0] * volume[v] * rho_nu_tilde_[v] +
                 ctx.bdf[1] * ctx.volume_n[v] * rho_nu_tilde_n_[v];
      if (second) t += ctx.bdf[2] * ctx.volume_nm1[v] * rho_nu_tilde_nm1_[v];
      residual_[v] += t;
    });
  }
  for (mesh::Index v : no_slip_) residual_[static_cast<std::size_t>(v)] = 0.0;
  const double sum = deterministic_sum(n, [&](std::size_t v) {
    const double x = residual_[v] / volume[v];
    return x * x;
  });
  norm_ = std::sqrt(sum / static_cast<double>(n));
}

void SaEquations::update(const TurbulenceContext& ctx, std::span<double> eddy) {
  const SaResidualOutput coefficients{residual_, edge_mass_, edge_diffusion_, outflow_, jacobian_};
  sa_implicit_diagonal(*geometry_, ctx.w, ctx.time_term, coefficients, diagonal_);
  sa_implicit_solve(*geometry_,
                    {ctx.w, residual_, diagonal_, edge_mass_, edge_diffusion_, ctx.lines}, delta_,
                    sweeps_);
  for_vertices(ctx.w.size(), [&](std::size_t v) {
    const double x = rho_nu_tilde_[v] + delta_[v];
    rho_nu_tilde_[v] = clip_ ? std::max(x, 0.0) : x;
  });
  average_pairs<double>(ctx.span_pairs, rho_nu_tilde_);  // quasi_2d (rho is already tied)
  for (mesh::Index v : no_slip_) rho_nu_tilde_[static_cast<std::size_t>(v)] = 0.0;
  for_vertices(ctx.w.size(), [&](std::size_t v) {
    nu_tilde_[v] = rho_nu_tilde_[v] / ctx.w[v][0];
    eddy[v] = sa_eddy_viscosity(c_, ctx.w[v][0], ctx.viscosity[v], nu_tilde_[v]);
  });
}

void SaEquations::begin_physical_step() {
  rho_nu_tilde_nm1_.swap(rho_nu_tilde_n_);
  rho_nu_tilde_n_ = rho_nu_tilde_;
}

}  // namespace mtsflow::flow
