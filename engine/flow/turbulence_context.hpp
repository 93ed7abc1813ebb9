#pragma once
// What the turbulence equations (SaEquations, SstEquations) need of the mean flow and its solver
// for their stages: the loosely coupled equations are marched after the mean flow's update, with
// the updated mean flow (docs/theory/turbulence.md sections 5.3 and 6).
#include <array>
#include <span>

#include "engine/flow/gas.hpp"
#include "engine/flow/gradient.hpp"
#include "engine/flow/vertex_loops.hpp"
#include "engine/mesh/implicit_lines.hpp"

namespace mtsflow::flow {

struct TurbulenceContext {
  std::span<const State5> w;          ///< primitive state per vertex (updated)
  std::span<const Gradient5> grad;    ///< its gradients (of this iteration)
  std::span<const double> viscosity;  ///< mu per vertex at w, Pa s
  const GradientOperator* gradient = nullptr;
  /// V_i / dt_i of the mean flow's local time step (+ c0 V_i in dual time), per vertex.
  std::span<const double> time_term;
  /// Dual time: c0, c1, c2 over dt and the dual volumes at levels n and n-1 (unsteady only).
  bool unsteady = false;
  std::array<double, 3> bdf{};
  std::span<const double> volume_n, volume_nm1;
  /// Line SGS's lines (the scalar sweeps then run along them), or null.
  const mesh::ImplicitLines* lines = nullptr;
  /// Quasi-2-D: vertex pairs across the span whose conservative turbulence variables are
  /// averaged after each update (FlowSolver's quasi_2d), or empty.
  std::span<const SpanPair> span_pairs;
};

}  // namespace mtsflow::flow
