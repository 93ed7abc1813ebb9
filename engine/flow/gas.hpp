#pragma once
// Ideal gas and the five-component states of the Euler equations in ALE form (paper Eq. 1-3,
// docs/theory/flow-numerics.md section 1):
//   conservative U = (rho, rho u, rho E),  primitive W = (rho, u, p),
//   p = (gamma - 1) (rho E - rho |u|^2 / 2)  (Eq. 2),   T = p / (rho R)  (Eq. 3),
//   c^2 = gamma p / rho,   H = E + p / rho = c^2 / (gamma - 1) + |u|^2 / 2,
// and the physical flux through a moving face with area vector n (|n| = face area) and face speed
// s = v_grid . n (the grid velocity's normal component, scaled by the area like n):
//   F(U; n, s) = F_c(U) . n - s U = (rho V_r, rho u V_r + p n, rho E V_r + p V),
//   V = u . n,  V_r = V - s,  spectral radius |V_r| + c |n|.
#include <array>
#include <cmath>

#include "engine/core/vec3.hpp"

namespace mtsflow::flow {

/// A calorically perfect gas. The defaults are dry air.
struct Gas {
  double gamma = 1.4;
  double gas_constant_J_per_kg_K = 287.053;
};

/// Conservative state per unit volume: density, momentum, total energy.
struct Cons {
  double rho = 0.0;
  Vec3 rho_u;
  double rho_E = 0.0;
};

/// Primitive state: density (kg/m^3), velocity (m/s), static pressure (Pa).
struct Prim {
  double rho = 0.0;
  Vec3 u;
  double p = 0.0;
};

/// A flux through a face, already integrated over the face (multiplied by its area).
struct Flux {
  double mass = 0.0;
  Vec3 momentum;
  double energy = 0.0;
};

/// Any of the above as five numbers in the order (rho, x, y, z, energy-like).
using State5 = std::array<double, 5>;

constexpr State5 to_array(const Cons& u) {
  return {u.rho, u.rho_u.x, u.rho_u.y, u.rho_u.z, u.rho_E};
}
constexpr State5 to_array(const Prim& w) {
  return {w.rho, w.u.x, w.u.y, w.u.z, w.p};
}
constexpr State5 to_array(const Flux& f) {
  return {f.mass, f.momentum.x, f.momentum.y, f.momentum.z, f.energy};
}
constexpr Cons cons_from_array(const State5& a) {
  return {a[0], {a[1], a[2], a[3]}, a[4]};
}
constexpr Prim prim_from_array(const State5& a) {
  return {a[0], {a[1], a[2], a[3]}, a[4]};
}
constexpr Flux flux_from_array(const State5& a) {
  return {a[0], {a[1], a[2], a[3]}, a[4]};
}

constexpr Flux operator+(const Flux& a, const Flux& b) {
  return {a.mass + b.mass, a.momentum + b.momentum, a.energy + b.energy};
}
constexpr Flux operator-(const Flux& a, const Flux& b) {
  return {a.mass - b.mass, a.momentum - b.momentum, a.energy - b.energy};
}
constexpr Flux operator-(const Flux& a) {
  return {-a.mass, -a.momentum, -a.energy};
}
constexpr Flux operator*(double s, const Flux& a) {
  return {s * a.mass, s * a.momentum, s * a.energy};
}

/// Eq. 2: p = (gamma - 1) (rho E - rho |u|^2 / 2).
constexpr double pressure(const Gas& gas, const Cons& u) {
  return (gas.gamma - 1.0) * (u.rho_E - 0.5 * dot(u.rho_u, u.rho_u) / u.rho);
}
constexpr Prim to_prim(const Gas& gas, const Cons& u) {
  return {u.rho, (1.0 / u.rho) * u.rho_u, pressure(gas, u)};
}
constexpr Cons to_cons(const Gas& gas, const Prim& w) {
  return {w.rho, w.rho * w.u, w.p / (gas.gamma - 1.0) + 0.5 * w.rho * dot(w.u, w.u)};
}

/// c = sqrt(gamma p / rho), m/s.
inline double sound_speed(const Gas& gas, const Prim& w) {
  return std::sqrt(gas.gamma * w.p / w.rho);
}
/// Total enthalpy per unit mass H = gamma p / ((gamma - 1) rho) + |u|^2 / 2, J/kg.
constexpr double total_enthalpy(const Gas& gas, const Prim& w) {
  return gas.gamma / (gas.gamma - 1.0) * w.p / w.rho + 0.5 * dot(w.u, w.u);
}
/// Mach number |u| / c.
inline double mach(const Gas& gas, const Prim& w) {
  return norm(w.u) / sound_speed(gas, w);
}
/// Eq. 3: T = p / (rho R), K.
constexpr double temperature_K(const Gas& gas, const Prim& w) {
  return w.p / (w.rho * gas.gas_constant_J_per_kg_K);
}

/// The physical ALE flux F_c(U) . n - s U through a face of area vector n and face speed s.
constexpr Flux physical_flux(const Gas& gas, const Prim& w, const Vec3& area_normal,
                             double face_speed) {
  const double v = dot(w.u, area_normal);
  const double vr = v - face_speed;
  const double rho_E = w.p / (gas.gamma - 1.0) + 0.5 * w.rho * dot(w.u, w.u);
  return {w.rho * vr, (w.rho * vr) * w.u + w.p * area_normal, rho_E * vr + w.p * v};
}

/// Largest eigenvalue modulus of dF/dU: |u . n - s| + c |n| (m^3/s for an area vector in m^2).
inline double spectral_radius(const Gas& gas, const Prim& w, const Vec3& area_normal,
                              double face_speed) {
  return std::abs(dot(w.u, area_normal) - face_speed) + sound_speed(gas, w) * norm(area_normal);
}

}  // namespace mtsflow::flow
