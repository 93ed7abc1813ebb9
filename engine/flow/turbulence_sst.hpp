#pragma once
// Point core of Menter's SST model in its 2003 form (docs/theory/turbulence.md section 3): the
// "SST-2003" of the NASA Turbulence Modeling Resource (Menter, Kuntz & Langtry 2003), for the
// conservative variables rho k and rho omega:
//   d(rho k)/dt + div(rho u k) = P~ - beta* rho omega k + div((mu + sigma_k mu_t) grad k),
//   d(rho w)/dt + div(rho u w) = (gamma rho / mu_t) P~ - beta rho w^2
//                                + div((mu + sigma_w mu_t) grad w)
//                                + 2 (1 - F1) rho sigma_w2 grad k . grad w / w,
//   P~ = min(mu_t S^2, 10 beta* rho k w),  S = sqrt(2 S_ij S_ij),
//   mu_t = rho a1 k / max(a1 w, S F2),     phi = F1 phi_1 + (1 - F1) phi_2.
// No mesh, no loops. Sources per unit volume: kg/(m s^3) for k, kg/(m^3 s^2) for omega.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "engine/core/error.hpp"
#include "engine/core/vec3.hpp"

namespace mtsflow::flow {

/// Model constants (set 1: inner, k-omega; set 2: outer, k-epsilon) of SST-2003.
struct SstConstants {
  double sigma_k1 = 0.85;
  double sigma_w1 = 0.5;
  double beta1 = 0.075;
  double sigma_k2 = 1.0;
  double sigma_w2 = 0.856;
  double beta2 = 0.0828;
  double beta_star = 0.09;
  double a1 = 0.31;
  double kappa = 0.41;
  double gamma1 = 5.0 / 9.0;
  double gamma2 = 0.44;
  double production_limit = 10.0;  ///< P~ <= production_limit beta* rho k w (SST-1994: 20)
  /// Floor of CD_kw in arg1, kg/(m^3 s^2) (Menter et al. 2003: 1e-10, SST-1994: 1e-20).
  double cross_diffusion_floor = 1e-10;
  /// Discretisation, not model, and only where the dual has no cell pieces (the edge-based
  /// fallback of turbulence_sst_residual.hpp): the non-orthogonal correction of the k and omega
  /// diffusion fluxes is limited to this multiple of their edge-normal part (OpenFOAM's
  /// "limited corrected psi" with limit = psi / (1 - psi); 0: two-point fluxes only; 1e300: the
  /// full edge-corrected gradient).
  double diffusion_correction_limit = 0.5;
};

/// phi = F1 phi_1 + (1 - F1) phi_2.
constexpr double blend(double f1, double set1, double set2) {
  return f1 * set1 + (1.0 - f1) * set2;
}

/// One vertex's state as the model needs it.
struct SstPoint {
  double rho = 0.0;                     ///< kg/m^3
  double mu = 0.0;                      ///< molecular viscosity, Pa s
  double k = 0.0;                       ///< m^2/s^2
  double omega = 0.0;                   ///< 1/s, > 0
  double distance_m = 0.0;              ///< wall distance; 0 at a wall vertex
  std::array<Vec3, 3> grad_velocity{};  ///< rows: grad u, grad v, grad w (1/s)
  Vec3 grad_k{};                        ///< m/s^2
  Vec3 grad_omega{};                    ///< 1/(m s)
};

struct SstBlending {
  double f1 = 1.0;  ///< F1 = tanh(arg1^4)
  double f2 = 1.0;  ///< F2 = tanh(arg2^2)
  /// CD_kw = max(2 rho sigma_w2 grad k . grad w / w, floor), kg/(m^3 s^2).
  double cross_diffusion = 0.0;
};

/// The point sources per unit volume and the implicit diagonals.
struct SstSource {
  double production_k = 0.0;           ///< P~, kg/(m s^3)
  double destruction_k = 0.0;          ///< beta* rho k w
  double production_omega = 0.0;       ///< (gamma rho / mu_t) P~, kg/(m^3 s^2)
  double destruction_omega = 0.0;      ///< beta rho w^2
  double cross_diffusion_omega = 0.0;  ///< 2 (1 - F1) rho sigma_w2 grad k . grad w / w
  /// d(net_k)/d(rho k) = -beta* w, 1/s: exact (destruction only; P~'s derivative is >= 0 and left
  /// out).
  double jacobian_k = 0.0;
  /// A non-positive estimate of d(net_omega)/d(rho w), 1/s, with F1 frozen:
  /// -2 beta w - |cross_diffusion_omega| / (rho w). For a positive cross-diffusion term its
  /// exact derivative; a negative one (a sink C / w, whose derivative is positive) is taken as
  /// the sink (C / w^2) w (Patankar), so that an implicit update of rho w by its sources can
  /// never make it negative, however large the sink (-jacobian rho w >= destruction + |C / w|).
  /// The production's derivative (>= 0) is left out.
  double jacobian_omega = 0.0;

  double net_k() const { return production_k - destruction_k; }
  double net_omega() const { return production_omega - destruction_omega + cross_diffusion_omega; }
};

/// Strain-rate magnitude S = sqrt(2 S_ij S_ij), S_ij = (du_i/dx_j + du_j/dx_i) / 2, from the rows
/// grad u, grad v, grad w.
inline double strain_rate_magnitude(const std::array<Vec3, 3>& g) {
  const double s12 = g[0].y + g[1].x, s13 = g[0].z + g[2].x, s23 = g[1].z + g[2].y;
  return std::sqrt(2.0 * (g[0].x * g[0].x + g[1].y * g[1].y + g[2].z * g[2].z) + s12 * s12 +
                   s13 * s13 + s23 * s23);
}

/// F1, F2 and CD_kw (Menter et al. 2003; a negative k counts as 0). At a wall vertex
/// (distance_m <= 0) F1 = F2 = 1, their limit as d -> 0.
inline SstBlending sst_blending(const SstConstants& c, const SstPoint& p) {
  SstBlending b;
  const double w = p.omega;
  b.cross_diffusion =
      std::max(2.0 * p.rho * c.sigma_w2 * dot(p.grad_k, p.grad_omega) / w, c.cross_diffusion_floor);
  const double d = p.distance_m;
  if (!(d > 0.0)) return b;
  const double k = std::max(p.k, 0.0), sqrt_k = std::sqrt(k);
  const double d2 = d * d;
  const double viscous = 500.0 * p.mu / (p.rho * d2 * w);
  const double turbulent = sqrt_k / (c.beta_star * w * d);
  const double arg1 = std::min(std::max(turbulent, viscous),
                               4.0 * p.rho * c.sigma_w2 * k / (b.cross_diffusion * d2));
  const double arg2 = std::max(2.0 * turbulent, viscous);
  const double arg1_2 = arg1 * arg1;
  b.f1 = std::tanh(arg1_2 * arg1_2);
  b.f2 = std::tanh(arg2 * arg2);
  return b;
}

/// mu_t = rho a1 k / max(a1 w, S F2), Pa s (a negative k counts as 0).
inline double sst_eddy_viscosity(const SstConstants& c, double rho, double k, double omega,
                                 double strain_rate, double f2) {
  return rho * c.a1 * std::max(k, 0.0) / std::max(c.a1 * omega, strain_rate * f2);
}
inline double sst_eddy_viscosity(const SstConstants& c, const SstPoint& p, const SstBlending& b) {
  return sst_eddy_viscosity(c, p.rho, p.k, p.omega, strain_rate_magnitude(p.grad_velocity), b.f2);
}

/// Diffusion coefficient of grad k, mu + sigma_k mu_t, Pa s.
constexpr double sst_diffusion_coefficient_k(const SstConstants& c, double mu, double mu_t,
                                             double f1) {
  return mu + blend(f1, c.sigma_k1, c.sigma_k2) * mu_t;
}
/// Diffusion coefficient of grad omega, mu + sigma_w mu_t, Pa s.
constexpr double sst_diffusion_coefficient_omega(const SstConstants& c, double mu, double mu_t,
                                                 double f1) {
  return mu + blend(f1, c.sigma_w1, c.sigma_w2) * mu_t;
}

/// The sources of one vertex with its blending functions. With zeta = max(a1 w, S F2):
/// P~ = min(mu_t S^2, L beta* rho k w) and (gamma rho / mu_t) P~ = gamma rho min(S^2,
/// L beta* w zeta / a1), which needs no division by mu_t (finite at k = 0). A negative k gives no
/// production and a negative destruction (a restoring source).
inline SstSource sst_source(const SstConstants& c, const SstPoint& p, const SstBlending& b) {
  SstSource s;
  const double rho = p.rho, w = p.omega, k_pos = std::max(p.k, 0.0);
  const double strain = strain_rate_magnitude(p.grad_velocity);
  const double strain2 = strain * strain;
  const double zeta = std::max(c.a1 * w, strain * b.f2);
  const double mu_t = rho * c.a1 * k_pos / zeta;
  s.production_k = std::min(mu_t * strain2, c.production_limit * c.beta_star * rho * k_pos * w);
  s.destruction_k = c.beta_star * rho * p.k * w;
  const double gamma = blend(b.f1, c.gamma1, c.gamma2);
  const double beta = blend(b.f1, c.beta1, c.beta2);
  s.production_omega =
      gamma * rho * std::min(strain2, c.production_limit * c.beta_star * w * zeta / c.a1);
  s.destruction_omega = beta * rho * w * w;
  s.cross_diffusion_omega = 2.0 * (1.0 - b.f1) * rho * c.sigma_w2 * dot(p.grad_k, p.grad_omega) / w;
  s.jacobian_k = -c.beta_star * w;
  s.jacobian_omega = -2.0 * beta * w - std::abs(s.cross_diffusion_omega) / (rho * w);
  return s;
}
inline SstSource sst_source(const SstConstants& c, const SstPoint& p) {
  return sst_source(c, p, sst_blending(c, p));
}

namespace detail {
[[noreturn]] inline void sst_input_error(const char* what, double value, const char* expected) {
  std::ostringstream s;
  s << "SST: " << what << " must be " << expected << ", got " << value;
  throw InputError(s.str());
}
inline void sst_require_positive(const char* what, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    sst_input_error(what, value, "positive and finite");
  }
}
}  // namespace detail

/// The wall value omega_wall = 10 * 6 nu / (beta1 d1^2) = 60 nu / (beta1 d1^2), 1/s (Menter 1994,
/// TMR), d1 the first-cell wall distance; InputError unless nu > 0 and d1 > 0.
inline double sst_wall_omega(const SstConstants& c, double nu, double first_cell_distance_m) {
  detail::sst_require_positive("the kinematic viscosity nu (m^2/s)", nu);
  detail::sst_require_positive("the first-cell wall distance d1 (m)", first_cell_distance_m);
  return 60.0 * nu / (c.beta1 * first_cell_distance_m * first_cell_distance_m);
}

struct SstFreestream {
  double k = 0.0;      ///< m^2/s^2
  double omega = 0.0;  ///< 1/s
};

/// k = 1.5 (I U)^2, omega = rho k / (mu * ratio), from the turbulence intensity I (a fraction,
/// 0.01 = 1 %) and the eddy-viscosity ratio mu_t / mu. InputError unless rho, mu, U, I and the
/// ratio are positive and finite (I U = 0 would give omega = 0, outside the model).
inline SstFreestream sst_freestream(double rho, double mu, double speed, double intensity,
                                    double viscosity_ratio) {
  detail::sst_require_positive("the free-stream density (kg/m^3)", rho);
  detail::sst_require_positive("the free-stream viscosity (Pa s)", mu);
  detail::sst_require_positive("the free-stream speed (m/s)", speed);
  detail::sst_require_positive("the turbulence intensity", intensity);
  detail::sst_require_positive("the eddy-viscosity ratio mu_t/mu", viscosity_ratio);
  const double u = intensity * speed;
  const double k = 1.5 * u * u;
  return {k, rho * k / (mu * viscosity_ratio)};
}

}  // namespace mtsflow::flow
