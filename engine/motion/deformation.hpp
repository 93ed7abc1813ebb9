#pragma once
// A prescribed smooth deformation of a box-shaped grid, for tests of deforming grids and as a
// prescribed motion: the point that starts at x0 is at
//   x(t) = x0 + a sin(omega t) [ phi(x0) e + b chi(x0) ],
//   phi = sin(pi xi) sin(pi eta) sin(pi zeta),
//   chi = ( sin(pi xi) sin(2 pi eta) sin(pi zeta),
//           sin(pi xi) sin(pi eta) sin(2 pi zeta),
//           sin(2 pi xi) sin(pi eta) sin(pi zeta) ),
// with (xi, eta, zeta) = (x0 - min) / (max - min) componentwise the coordinates of x0 in the box
// [min, max] (points outside the box do not move: phi and chi vanish on its faces, so the
// displacement is continuous), a the amplitude, omega the angular frequency, e the direction of the
// bulge (not normalised) and b the twist. phi and chi vanish on the box's faces, so boundary points
// stay where they are (to the round-off of sin(pi)) and the box keeps its shape; the interior
// bulges back and forth along e. The twist makes the direction of the displacement vary in space:
// with b = 0 every point moves along e, and then the component of any area vector along e, the only
// one a displacement along e sees, does not change (so even a midpoint rule would give exact swept
// volumes: too weak a test). The map x0 -> x(t) is one-to-one while its displacement gradient
// has a norm below 1; it is bounded by max_displacement_gradient() =
// |a| pi G (|e| + 2 sqrt(3) |b|), G = sqrt(sum_k 1 / L_k^2), L the box's sides.
#include <span>

#include "engine/core/vec3.hpp"

namespace mtsflow::motion {

struct BoxDeformation {
  Vec3 min_m{0.0, 0.0, 0.0};
  Vec3 max_m{1.0, 1.0, 1.0};
  double amplitude_m = 0.05;                 ///< a
  double angular_frequency_rad_per_s = 1.0;  ///< omega
  Vec3 direction{1.0, 0.5, -0.3};            ///< e
  double twist = 0.5;                        ///< b

  /// phi(x0) e + b chi(x0): the displacement at sin(omega t) = 1 over a (0 on the box's faces).
  Vec3 shape(const Vec3& x0) const;
  /// x(t) - x0.
  Vec3 displacement(const Vec3& x0, double time_s) const;
  Vec3 position(const Vec3& x0, double time_s) const { return x0 + displacement(x0, time_s); }
  /// dx/dt = a omega cos(omega t) shape(x0).
  Vec3 velocity(const Vec3& x0, double time_s) const;
  /// Bound of the Frobenius norm of dx/dx0 - I over the box and over time.
  double max_displacement_gradient() const;
};

/// Moves every point from its position at t = 0 (x0) to its position at time t (x).
void apply_deformation(const BoxDeformation& d, std::span<const Vec3> x0, double time_s,
                       std::span<Vec3> x);

}  // namespace mtsflow::motion
