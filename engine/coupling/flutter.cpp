#include "engine/coupling/flutter.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "engine/core/error.hpp"
#include "engine/structure/state_space.hpp"

namespace mtsflow::coupling {

Eigen::MatrixXd aeroelastic_matrix(const structure::ModalModel& structure,
                                   const rom::RomStateSpace& rom, double q_train_pa, double q_pa) {
  const Eigen::Index n = structure.mode_count(), na = rom.a.rows();
  if (!rom.continuous || rom.b.cols() != n || rom.c.rows() != n || rom.d.rows() != n ||
      rom.d.cols() != n) {
    throw InputError("flutter: expected a continuous ROM (Eq. 12) with " + std::to_string(n) +
                     " inputs and outputs (one per structural mode)");
  }
  if (!(q_train_pa > 0.0)) throw InputError("flutter: training dynamic pressure must be > 0");
  const double lambda = q_pa / q_train_pa;
  const structure::StateSpace s = structure::modal_state_space(structure);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n + na, 2 * n + na);
  a.topLeftCorner(2 * n, 2 * n) = s.a;
  a.topLeftCorner(2 * n, n) += lambda * s.b * rom.d;
  if (na > 0) {
    a.topRightCorner(2 * n, na) = lambda * s.b * rom.c;
    a.bottomLeftCorner(na, n) = rom.b;
    a.bottomRightCorner(na, na) = rom.a;
  }
  return a;
}

namespace {

// Largest growth rate and the critical pole at q.
struct Growth {
  double rate = -std::numeric_limits<double>::infinity();
  std::complex<double> pole;
};

Growth growth(const structure::ModalModel& st, const rom::RomStateSpace& rom, double q_train,
              double q, double tol) {
  const Eigen::VectorXcd ev = aeroelastic_matrix(st, rom, q_train, q).eigenvalues();
  Growth g;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    const double r = ev(i).real() - tol * std::abs(ev(i));
    if (r > g.rate) {
      g.rate = r;
      g.pole = ev(i);
    }
  }
  return g;
}

}  // namespace

FlutterResult find_flutter(const structure::ModalModel& st, const rom::RomStateSpace& rom,
                           double q_train_pa, const FlutterOptions& o) {
  if (o.scan_points < 2 || !(o.q_max_pa > o.q_min_pa) || !(o.q_min_pa >= 0.0)) {
    throw InputError("flutter: expected 0 <= q_min < q_max and at least 2 scan points");
  }
  FlutterResult r;
  double q_prev = o.q_min_pa;
  bool prev_unstable = growth(st, rom, q_train_pa, q_prev, o.growth_tolerance).rate > 0.0;
  for (int i = 0; i < o.scan_points; ++i) {
    const double q = o.q_min_pa + (o.q_max_pa - o.q_min_pa) * i / (o.scan_points - 1);
    rom::RomStateSpace cont;
    cont.continuous = true;
    cont.a = aeroelastic_matrix(st, rom, q_train_pa, q);
    FlutterCurvePoint point;
    point.q_pa = q;
    point.poles = rom::stability_report(cont).poles;
    r.curve.push_back(point);
    const bool unstable = growth(st, rom, q_train_pa, q, o.growth_tolerance).rate > 0.0;
    if (!r.found && unstable && !prev_unstable) {
      double lo = q_prev, hi = q;
      while (hi - lo > o.relative_tolerance * hi) {
        const double mid = 0.5 * (lo + hi);
        (growth(st, rom, q_train_pa, mid, o.growth_tolerance).rate > 0.0 ? hi : lo) = mid;
      }
      r.found = true;
      r.q_pa = hi;
      r.frequency_hz = std::abs(growth(st, rom, q_train_pa, hi, o.growth_tolerance).pole.imag()) /
                       (2.0 * std::numbers::pi);
    }
    prev_unstable = unstable;
    q_prev = q;
  }
  return r;
}

double flutter_speed_index(double q_flutter_pa, double density_kg_m3, double semi_chord_m,
                           double omega_alpha_rad_s, double mass_ratio) {
  if (!(density_kg_m3 > 0.0) || !(semi_chord_m > 0.0) || !(omega_alpha_rad_s > 0.0) ||
      !(mass_ratio > 0.0) || !(q_flutter_pa >= 0.0)) {
    throw InputError(
        "flutter_speed_index: expected positive density, semi-chord, omega_alpha, "
        "mass ratio and q >= 0");
  }
  const double v = std::sqrt(2.0 * q_flutter_pa / density_kg_m3);
  return v / (semi_chord_m * omega_alpha_rad_s * std::sqrt(mass_ratio));
}

}  // namespace mtsflow::coupling
