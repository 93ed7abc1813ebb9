#pragma once
// Steger-Warming flux-vector splitting (Steger & Warming 1981) on a moving face
// (docs/theory/flow-numerics.md section 3.2):
//   F = F+(W_L) + F-(W_R),   F+-(W) = R diag(lambda_k+-) L U,   lambda+- = (lambda +- |lambda|) /
//   2,
// with the ALE eigenvalues (area-scaled) l1 = V_r (three times), l4 = V_r + c|n|, l5 = V_r - c|n|,
// V_r = u . n - s. Written out (nh = n / |n|):
//   F+- = rho / (2 gamma) ( 2 (gamma-1) l1 + l4 + l5,
//                           2 (gamma-1) l1 u + l4 (u + c nh) + l5 (u - c nh),
//                           (gamma-1) l1 |u|^2 + l4 |u + c nh|^2 / 2 + l5 |u - c nh|^2 / 2 + W ),
//   W = (3 - gamma) (l4 + l5) c^2 / (2 (gamma - 1)),  each l taken as its + or - part.
#include <cmath>

#include "engine/flow/gas.hpp"

namespace mtsflow::flow {

struct FluxStegerWarming {
  Gas gas;

  /// The split flux F+ (sign > 0) or F- (sign < 0) of one state.
  Flux split(const Prim& w, const Vec3& area_normal, double face_speed, double sign) const {
    const double area = norm(area_normal);
    const Vec3 nh = (1.0 / area) * area_normal;
    const double g = gas.gamma;
    const double c = sound_speed(gas, w);
    const double vr = dot(w.u, area_normal) - face_speed;
    auto part = [sign](double lambda) { return 0.5 * (lambda + sign * std::abs(lambda)); };
    const double l1 = part(vr), l4 = part(vr + c * area), l5 = part(vr - c * area);

    const Vec3 up = w.u + c * nh, um = w.u - c * nh;
    const double k = w.rho / (2.0 * g);
    Flux f;
    f.mass = k * (2.0 * (g - 1.0) * l1 + l4 + l5);
    f.momentum = k * (2.0 * (g - 1.0) * l1 * w.u + l4 * up + l5 * um);
    f.energy = k * ((g - 1.0) * l1 * dot(w.u, w.u) + 0.5 * l4 * dot(up, up) +
                    0.5 * l5 * dot(um, um) + (3.0 - g) * (l4 + l5) * c * c / (2.0 * (g - 1.0)));
    return f;
  }

  Flux operator()(const Prim& left, const Prim& right, const Vec3& area_normal,
                  double face_speed) const {
    return split(left, area_normal, face_speed, 1.0) + split(right, area_normal, face_speed, -1.0);
  }
};

}  // namespace mtsflow::flow
