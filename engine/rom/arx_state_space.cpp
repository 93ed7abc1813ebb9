#include "engine/rom/arx_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "engine/core/error.hpp"

namespace mtsflow::rom {

RomStateSpace discrete_state_space(const ArxModel& model) {
  const Eigen::Index na = model.orders.na, nb = model.orders.nb;
  const Eigen::Index ny = model.output_count(), nu = model.input_count();
  const Eigen::Index nf = na * ny, n = nf + (nb - 1) * nu;
  RomStateSpace s;
  s.time_step_s = model.time_step_s;
  s.f_a0 = static_force(model);
  s.c = Eigen::MatrixXd::Zero(ny, n);
  for (Eigen::Index i = 0; i < na; ++i)
    s.c.middleCols(i * ny, ny) = model.a[static_cast<size_t>(i)];
  for (Eigen::Index i = 1; i < nb; ++i) {
    s.c.middleCols(nf + (i - 1) * nu, nu) = model.b[static_cast<size_t>(i)];
  }
  s.d = model.b.front();
  s.a = Eigen::MatrixXd::Zero(n, n);
  s.a.topRows(ny) = s.c;
  for (Eigen::Index i = 1; i < na; ++i) {
    s.a.block(i * ny, (i - 1) * ny, ny, ny).setIdentity();  // f(k-i) <- f(k-i)
  }
  for (Eigen::Index i = 2; i < nb; ++i) {  // xi(k-i+1) <- xi(k-i+1); the xi(k) block row is zero
    s.a.block(nf + (i - 1) * nu, nf + (i - 2) * nu, nu, nu).setIdentity();
  }
  s.b = Eigen::MatrixXd::Zero(n, nu);
  s.b.topRows(ny) = model.b.front();
  if (nb >= 2) s.b.middleRows(nf, nu).setIdentity();
  return s;
}

RomStateSpace observer_state_space(const ArxModel& model) {
  const int na = model.orders.na, nb = model.orders.nb;
  if (nb - 1 > na) {
    throw InputError("ARX observer form needs nb - 1 <= na, found na = " + std::to_string(na) +
                     ", nb = " + std::to_string(nb));
  }
  const Eigen::Index ny = model.output_count(), nu = model.input_count(), n = na * ny;
  RomStateSpace s;
  s.time_step_s = model.time_step_s;
  s.f_a0 = static_force(model);
  s.a = Eigen::MatrixXd::Zero(n, n);
  s.b = Eigen::MatrixXd::Zero(n, nu);
  const Eigen::MatrixXd& b0 = model.b.front();
  for (int i = 0; i < na; ++i) {
    const Eigen::MatrixXd& ai = model.a[static_cast<size_t>(i)];
    s.a.block(i * ny, 0, ny, ny) = ai;
    if (i + 1 < na) s.a.block(i * ny, (i + 1) * ny, ny, ny).setIdentity();
    s.b.middleRows(i * ny, ny) = ai * b0;
    if (i + 1 < nb) s.b.middleRows(i * ny, ny) += model.b[static_cast<size_t>(i + 1)];
  }
  s.c = Eigen::MatrixXd::Zero(ny, n);
  s.c.leftCols(ny).setIdentity();
  s.d = b0;
  return s;
}

RomStateSpace continuous_from_discrete(const RomStateSpace& ds, double tol) {
  if (ds.continuous || !(ds.time_step_s > 0.0)) {
    throw InputError("continuous_from_discrete: expected a discrete state space with ts > 0");
  }
  const Eigen::Index n = ds.a.rows(), m = ds.b.cols();
  const Eigen::VectorXcd z = ds.a.eigenvalues();
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    const double r = std::abs(z(i));
    if (r <= tol || (z(i).real() < 0.0 && std::abs(z(i).imag()) <= tol * r)) {
      std::ostringstream s;
      s << "continuous form (Eq. 12) undefined: the discrete state matrix has the eigenvalue "
        << z(i).real() << (z(i).imag() < 0 ? " - " : " + ") << std::abs(z(i).imag())
        << "i on the closed negative real axis, which has no real matrix logarithm"
        << (r <= tol ? " (a pure delay state: use observer_state_space)" : "")
        << "; sample faster (smaller ts) or lower the ARX orders";
      throw RunError(s.str());
    }
  }
  Eigen::MatrixXd aug = Eigen::MatrixXd::Identity(n + m, n + m);
  aug.topLeftCorner(n, n) = ds.a;
  aug.topRightCorner(n, m) = ds.b;
  const Eigen::MatrixXd log_aug = aug.log() / ds.time_step_s;
  RomStateSpace cs = ds;
  cs.continuous = true;
  cs.a = log_aug.topLeftCorner(n, n);
  cs.b = log_aug.topRightCorner(n, m);
  return cs;
}

RomStateSpace discrete_from_continuous(const RomStateSpace& cs, double time_step_s) {
  if (!cs.continuous || !(time_step_s > 0.0)) {
    throw InputError("discrete_from_continuous: expected a continuous state space and ts > 0");
  }
  const Eigen::Index n = cs.a.rows(), m = cs.b.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = cs.a * time_step_s;
  aug.topRightCorner(n, m) = cs.b * time_step_s;
  const Eigen::MatrixXd e = aug.exp();
  RomStateSpace ds = cs;
  ds.continuous = false;
  ds.time_step_s = time_step_s;
  ds.a = e.topLeftCorner(n, n);
  ds.b = e.topRightCorner(n, m);
  return ds;
}

RomStateSpace continuous_state_space(const ArxModel& model) {
  return continuous_from_discrete(observer_state_space(model));
}

StabilityReport stability_report(const RomStateSpace& system) {
  StabilityReport r;
  const Eigen::VectorXcd ev = system.a.eigenvalues();
  r.spectral_abscissa = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    Pole p;
    p.value = ev(i);
    if (system.continuous) {
      p.s = ev(i);
    } else if (std::abs(ev(i)) == 0.0) {
      p.s = {-std::numeric_limits<double>::infinity(), 0.0};
    } else {
      p.s = std::log(ev(i)) / system.time_step_s;
    }
    const double mag = std::abs(p.s);
    p.frequency_hz = std::isfinite(mag) ? std::abs(p.s.imag()) / (2.0 * std::numbers::pi) : 0.0;
    p.damping_ratio = !std::isfinite(mag) ? 1.0 : (mag > 0.0 ? -p.s.real() / mag : 0.0);
    r.spectral_radius = std::max(r.spectral_radius, std::abs(ev(i)));
    r.spectral_abscissa = std::max(r.spectral_abscissa, p.s.real());
    r.poles.push_back(p);
  }
  std::sort(r.poles.begin(), r.poles.end(),
            [](const Pole& x, const Pole& y) { return x.frequency_hz < y.frequency_hz; });
  r.stable = system.continuous ? r.spectral_abscissa < 0.0 : r.spectral_radius < 1.0;
  return r;
}

Eigen::MatrixXd simulate_state_space(const RomStateSpace& ds, const Eigen::MatrixXd& u,
                                     const Eigen::VectorXd& x0) {
  if (ds.continuous) throw InputError("simulate_state_space: expected a discrete state space");
  Eigen::VectorXd x = x0.size() == 0 ? Eigen::VectorXd::Zero(ds.a.rows()) : x0;
  Eigen::MatrixXd y(u.rows(), ds.c.rows());
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    const Eigen::VectorXd uk = u.row(k).transpose();
    y.row(k) = (ds.c * x + ds.d * uk + ds.f_a0).transpose();
    x = ds.a * x + ds.b * uk;
  }
  return y;
}

}  // namespace mtsflow::rom
