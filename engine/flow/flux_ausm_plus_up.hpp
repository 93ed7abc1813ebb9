#pragma once
// AUSM+-up (Liou 2006) on a moving face (docs/theory/flow-numerics.md section 3.5). With
// M_L,R = q_L,R / c_1/2 (q relative to the face), Mbar^2 = (q_L^2 + q_R^2) / (2 c_1/2^2),
//   M_o^2 = min(1, max(Mbar^2, M_inf^2)),  f_a = M_o (2 - M_o),  alpha = 3/16 (-4 + 5 f_a^2),
//   M_p = -(K_p / f_a) max(1 - sigma Mbar^2, 0) (p_R - p_L) / (rho_1/2 c_1/2^2),
//   m = M+(M_L) + M-(M_R) + M_p,  mdot = c_1/2 m (rho_L if m > 0 else rho_R),
//   p_u = -K_u P+(M_L) P-(M_R) (rho_L + rho_R) f_a c_1/2 (q_R - q_L),
//   p_1/2 = P+(M_L) p_L + P-(M_R) p_R + p_u,
//   F = |n| ( mdot (1, u, H)_upwind + p_1/2 (0, nh, s / |n|) ),  rho_1/2 = (rho_L + rho_R) / 2.
#include <algorithm>
#include <cmath>

#include "engine/flow/ausm_splitting.hpp"
#include "engine/flow/gas.hpp"

namespace mtsflow::flow {

struct FluxAusmPlusUp {
  Gas gas;
  double kp = 0.25;       ///< pressure diffusion in the mass flux
  double ku = 0.75;       ///< velocity diffusion in the pressure flux
  double sigma = 1.0;     ///< scaling of Mbar^2 in the pressure diffusion
  double mach_inf = 1.0;  ///< reference (free-stream) Mach, > 0; >= 1 disables low-Mach scaling

  Flux operator()(const Prim& left, const Prim& right, const Vec3& area_normal,
                  double face_speed) const {
    const double area = norm(area_normal);
    const Vec3 nh = (1.0 / area) * area_normal;
    const double ws = face_speed / area;
    const double ql = dot(left.u, nh) - ws, qr = dot(right.u, nh) - ws;
    const double c = ausm::interface_sound_speed(gas, left, right, ql, qr);
    const double ml = ql / c, mr = qr / c;

    const double mbar2 = 0.5 * (ql * ql + qr * qr) / (c * c);
    const double mo = std::sqrt(std::min(1.0, std::max(mbar2, mach_inf * mach_inf)));
    const double fa = mo * (2.0 - mo);
    const double alpha = 3.0 / 16.0 * (-4.0 + 5.0 * fa * fa);
    const double rho_half = 0.5 * (left.rho + right.rho);

    const double mp =
        -(kp / fa) * std::max(1.0 - sigma * mbar2, 0.0) * (right.p - left.p) / (rho_half * c * c);
    const double m = ausm::mach_split(ml, 1.0) + ausm::mach_split(mr, -1.0) + mp;

    const double pl = ausm::pressure_split(ml, 1.0, alpha);
    const double pr = ausm::pressure_split(mr, -1.0, alpha);
    const double pu = -ku * pl * pr * (left.rho + right.rho) * fa * c * (qr - ql);
    const double p = pl * left.p + pr * right.p + pu;

    const Prim& up = m > 0.0 ? left : right;
    const double mdot = c * m * up.rho;
    const Flux f{mdot, mdot * up.u + p * nh, mdot * total_enthalpy(gas, up) + p * ws};
    return area * f;
  }
};

}  // namespace mtsflow::flow
