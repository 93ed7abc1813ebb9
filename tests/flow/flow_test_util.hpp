#pragma once
// Random states, normals and rotations for the flow-core tests, and flux comparisons with a
// per-component scale (mass, momentum and energy fluxes differ by orders of magnitude).
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "engine/flow/gas.hpp"

namespace mtsflow::flow::test {

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double uniform(double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(engine_);
  }
  Vec3 unit_vector() {
    std::normal_distribution<double> g(0.0, 1.0);
    Vec3 v{g(engine_), g(engine_), g(engine_)};
    return (1.0 / norm(v)) * v;
  }

 private:
  std::mt19937_64 engine_;
};

/// A dimensional air state: rho in [0.2, 2] kg/m^3, p in [1e4, 2e5] Pa, |u| < max_mach c.
inline Prim random_prim(const Gas& gas, Random& rng, double max_mach = 2.5) {
  Prim w{rng.uniform(0.2, 2.0), {}, rng.uniform(1e4, 2e5)};
  w.u = (rng.uniform(0.0, max_mach) * sound_speed(gas, w)) * rng.unit_vector();
  return w;
}

/// An area vector of random direction and area in [1e-3, 3] m^2.
inline Vec3 random_area_normal(Random& rng) {
  return std::exp(rng.uniform(std::log(1e-3), std::log(3.0))) * rng.unit_vector();
}

/// A face speed s = v_grid . n with |v_grid . nh| < fraction * c.
inline double random_face_speed(const Gas& gas, Random& rng, const Prim& w, const Vec3& n,
                                double fraction = 0.5) {
  return rng.uniform(-fraction, fraction) * sound_speed(gas, w) * norm(n);
}

/// A proper rotation matrix (rows) from a random unit quaternion.
struct Rotation {
  Vec3 r0, r1, r2;
  Vec3 operator()(const Vec3& v) const { return {dot(r0, v), dot(r1, v), dot(r2, v)}; }
};
inline Rotation random_rotation(Random& rng) {
  std::array<double, 4> q{};
  double len = 0.0;
  for (double& x : q) {
    x = rng.uniform(-1.0, 1.0);
    len += x * x;
  }
  for (double& x : q) x /= std::sqrt(len);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}
inline Prim rotated(const Rotation& r, const Prim& w) {
  return {w.rho, r(w.u), w.p};
}

/// Typical magnitudes of the mass, momentum and energy fluxes between two states.
inline State5 flux_scale(const Gas& gas, const Prim& l, const Prim& r, const Vec3& n, double s) {
  const double area = norm(n);
  const double w = std::max(norm(l.u), norm(r.u)) +
                   std::max(sound_speed(gas, l), sound_speed(gas, r)) + std::abs(s) / area;
  const double rho = std::max(l.rho, r.rho), p = std::max(l.p, r.p);
  const double h = std::max(total_enthalpy(gas, l), total_enthalpy(gas, r));
  const double mass = area * rho * w, mom = area * (rho * w * w + p);
  return {mass, mom, mom, mom, area * (rho * w * h + p * w)};
}

/// max_k |a_k - b_k| / scale_k.
inline double scaled_error(const Flux& a, const Flux& b, const State5& scale) {
  const State5 x = to_array(a), y = to_array(b);
  double e = 0.0;
  for (std::size_t k = 0; k < 5; ++k) e = std::max(e, std::abs(x[k] - y[k]) / scale[k]);
  return e;
}

}  // namespace mtsflow::flow::test
