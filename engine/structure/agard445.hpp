#pragma once
// Reference data of the AGARD 445.6 weakened wing (Yates, AGARD Report 765 / NASA TM-100492):
// generalized stiffness of the mass-normalised modes of data/agard445 and the planform.
#include <array>

#include "engine/core/vec3.hpp"

namespace mtsflow::structure {

/// A straight-tapered half-wing planform in the plane z = 0, root at y = 0, span along +y.
struct TrapezoidalPlanform {
  double root_leading_edge_x_m = 0.0;
  double root_chord_m = 0.0;
  double tip_leading_edge_x_m = 0.0;
  double tip_chord_m = 0.0;
  double semi_span_m = 0.0;

  /// Local leading-edge x at spanwise station y (linear between root and tip).
  constexpr double leading_edge_x_m(double y_m) const {
    return root_leading_edge_x_m +
           (tip_leading_edge_x_m - root_leading_edge_x_m) * y_m / semi_span_m;
  }
  /// Local chord at spanwise station y.
  constexpr double chord_m(double y_m) const {
    return root_chord_m + (tip_chord_m - root_chord_m) * y_m / semi_span_m;
  }
  /// The point at chord fraction (0 leading edge, 1 trailing edge) of station y, on z = 0.
  constexpr Vec3 point_m(double y_m, double chord_fraction) const {
    return {leading_edge_x_m(y_m) + chord_fraction * chord_m(y_m), y_m, 0.0};
  }
};

namespace agard445 {

/// Generalized stiffness diag(omega^2) [1/s^2] of modes 1-6 (generalized mass = identity).
inline constexpr std::array<double, 6> generalized_stiffness = {3637.72115, 57501.1281, 92275.89,
                                                                330845.6,   550800.2,   776008.2};

/// Natural frequencies [Hz] of modes 1-6 as quoted with the data (sqrt(K) / 2 pi).
inline constexpr std::array<double, 6> frequencies_hz = {9.5992,  38.1644,  48.3464,
                                                         91.5446, 118.1183, 140.2017};

/// Root chord 0.5587 m at y = 0 from x = 0, tip chord 0.3682 m at y = 0.762 m with the tip
/// leading edge at x = 0.8094 m (45 deg quarter-chord sweep, taper 0.66).
inline constexpr TrapezoidalPlanform planform = {0.0, 0.5587, 0.8094, 0.3682, 0.762};

}  // namespace agard445
}  // namespace mtsflow::structure
