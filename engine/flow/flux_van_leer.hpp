#pragma once
// Van Leer flux-vector splitting (Van Leer 1982) on a moving face
// (docs/theory/flow-numerics.md section 3.3). The splitting is done in the frame that moves with
// the face along its normal (velocity u' = u - (s/|n|) nh, relative normal speed q = u . nh -
// s/|n|, M = q / c), per unit area:
//   |M| < 1:  f+- = +-rho c (M +- 1)^2 / 4,
//             F'+- = f+- (1, u' + nh (-q +- 2c) / gamma,
//                         ((gamma-1) q +- 2c)^2 / (2 (gamma^2 - 1)) + (|u'|^2 - q^2) / 2),
//   M >= 1:   F'+ = F'(W), F'- = 0   (M <= -1: the reverse),
// then turned back to the grid-fixed frame by the Galilean map (w = s/|n|)
//   F_mass = F'_mass,  F_mom = F'_mom + w nh F'_mass,  F_E = F'_E + w nh . F'_mom + w^2/2 F'_mass,
// which is exactly F(U) . n - s U for the sum F'+ + F'-, and F = |n| (F+(W_L) + F-(W_R)).
#include <cmath>

#include "engine/flow/gas.hpp"

namespace mtsflow::flow {

struct FluxVanLeer {
  Gas gas;

  /// The split flux F+ (sign > 0) or F- (sign < 0) of one state, integrated over the face.
  Flux split(const Prim& w, const Vec3& area_normal, double face_speed, double sign) const {
    const double area = norm(area_normal);
    const Vec3 nh = (1.0 / area) * area_normal;
    const double ws = face_speed / area;
    const double g = gas.gamma;
    const double c = sound_speed(gas, w);
    const Vec3 ur = w.u - ws * nh;
    const double q = dot(ur, nh);
    const double m = q / c;

    Flux fr;  // in the face frame, per unit area
    if (sign * m >= 1.0) {
      const double rho_E = w.p / (g - 1.0) + 0.5 * w.rho * dot(ur, ur);
      fr = {w.rho * q, (w.rho * q) * ur + w.p * nh, (rho_E + w.p) * q};
    } else if (sign * m > -1.0) {
      const double fm = sign * 0.25 * w.rho * c * (m + sign) * (m + sign);
      const double e = (g - 1.0) * q + sign * 2.0 * c;
      fr.mass = fm;
      fr.momentum = fm * (ur + ((-q + sign * 2.0 * c) / g) * nh);
      fr.energy = fm * (e * e / (2.0 * (g * g - 1.0)) + 0.5 * (dot(ur, ur) - q * q));
    }
    const Flux f{fr.mass, fr.momentum + (ws * fr.mass) * nh,
                 fr.energy + ws * dot(nh, fr.momentum) + 0.5 * ws * ws * fr.mass};
    return area * f;
  }

  Flux operator()(const Prim& left, const Prim& right, const Vec3& area_normal,
                  double face_speed) const {
    return split(left, area_normal, face_speed, 1.0) + split(right, area_normal, face_speed, -1.0);
  }
};

}  // namespace mtsflow::flow
