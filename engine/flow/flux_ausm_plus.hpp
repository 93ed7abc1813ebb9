#pragma once
// AUSM+ (Liou 1996) on a moving face (docs/theory/flow-numerics.md section 3.4):
//   M_L,R = q_L,R / c_1/2,  m = M+(M_L) + M-(M_R),  p_1/2 = P+(M_L) p_L + P-(M_R) p_R  (alpha =
//   3/16), F = |n| ( c_1/2 (m+ Psi_L + m- Psi_R) + p_1/2 (0, nh, s / |n|) ),  m+- = (m +- |m|) / 2,
//   Psi = (rho, rho u, rho H),
// q the normal velocity relative to the face; the energy flux rho H q + p s/|n| is rho E V_r + p V.
#include <cmath>

#include "engine/flow/ausm_splitting.hpp"
#include "engine/flow/gas.hpp"

namespace mtsflow::flow {

struct FluxAusmPlus {
  Gas gas;

  Flux operator()(const Prim& left, const Prim& right, const Vec3& area_normal,
                  double face_speed) const {
    const double area = norm(area_normal);
    const Vec3 nh = (1.0 / area) * area_normal;
    const double ws = face_speed / area;
    const double ql = dot(left.u, nh) - ws, qr = dot(right.u, nh) - ws;
    const double c = ausm::interface_sound_speed(gas, left, right, ql, qr);
    const double ml = ql / c, mr = qr / c;
    const double m = ausm::mach_split(ml, 1.0) + ausm::mach_split(mr, -1.0);
    constexpr double alpha = 3.0 / 16.0;
    const double p = ausm::pressure_split(ml, 1.0, alpha) * left.p +
                     ausm::pressure_split(mr, -1.0, alpha) * right.p;
    const double mass_l = c * 0.5 * (m + std::abs(m)) * left.rho;
    const double mass_r = c * 0.5 * (m - std::abs(m)) * right.rho;
    const Flux f{mass_l + mass_r, mass_l * left.u + mass_r * right.u + p * nh,
                 mass_l * total_enthalpy(gas, left) + mass_r * total_enthalpy(gas, right) + p * ws};
    return area * f;
  }
};

}  // namespace mtsflow::flow
