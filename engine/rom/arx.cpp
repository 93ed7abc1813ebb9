#include "engine/rom/arx.hpp"

#include <algorithm>
#include <sstream>

#include "engine/core/error.hpp"

namespace mtsflow::rom {
namespace {

// Name of regressor column c for the error message of a rank-deficient fit.
std::string column_name(Eigen::Index c, int na, int nb, Eigen::Index ny, Eigen::Index nu) {
  std::ostringstream s;
  if (c < na * ny) {
    s << "output f_a" << (c % ny) + 1 << " (lag " << c / ny + 1 << ")";
  } else if (c < na * ny + nb * nu) {
    const Eigen::Index r = c - na * ny;
    s << "input xi" << (r % nu) + 1 << " (mode " << (r % nu) + 1 << ", lag " << r / nu << ")";
  } else {
    s << "static term";
  }
  return s.str();
}

}  // namespace

ArxModel fit_arx(const Samples& training, ArxOrders orders, const ArxFitOptions& options) {
  validate_samples(training);
  const int na = orders.na, nb = orders.nb;
  if (na < 1 || nb < 1) {
    throw InputError(training.name + ": ARX orders must be na >= 1 and nb >= 1, found na = " +
                     std::to_string(na) + ", nb = " + std::to_string(nb));
  }
  if (!(options.tikhonov >= 0.0)) throw InputError("rom.tikhonov: expected lambda >= 0");
  const Eigen::Index ny = training.y.cols(), nu = training.u.cols();
  if (ny < 1 || nu < 1) throw InputError(training.name + ": expected inputs and outputs");
  const Eigen::Index p = std::max(na, nb - 1);
  const Eigen::Index cols = na * ny + nb * nu + (options.static_term ? 1 : 0);
  const Eigen::Index rows = training.step_count() - p;
  if (rows < cols) {
    throw InputError(training.name + ": too few samples for na = " + std::to_string(na) +
                     ", nb = " + std::to_string(nb) + ": " + std::to_string(training.step_count()) +
                     " time steps give " + std::to_string(std::max<Eigen::Index>(rows, 0)) +
                     " equations for " + std::to_string(cols) +
                     " unknowns per output; need at least " + std::to_string(cols + p) +
                     " time steps");
  }
  Eigen::MatrixXd phi(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Eigen::Index k = r + p;
    for (int i = 1; i <= na; ++i) phi.row(r).segment((i - 1) * ny, ny) = training.y.row(k - i);
    for (int i = 0; i < nb; ++i) phi.row(r).segment(na * ny + i * nu, nu) = training.u.row(k - i);
    if (options.static_term) phi(r, cols - 1) = 1.0;
  }
  const Eigen::MatrixXd target = training.y.bottomRows(rows);
  Eigen::VectorXd scale = phi.colwise().norm().transpose();
  std::vector<Eigen::Index> dead;
  for (Eigen::Index c = 0; c < cols; ++c) {
    if (scale(c) == 0.0) {
      dead.push_back(c);
      scale(c) = 1.0;
    }
  }
  phi = phi * scale.cwiseInverse().asDiagonal();
  Eigen::MatrixXd theta;
  if (options.tikhonov > 0.0) {
    Eigen::MatrixXd stacked(rows + cols, cols);
    stacked << phi, std::sqrt(options.tikhonov) * Eigen::MatrixXd::Identity(cols, cols);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(rows + cols, ny);
    rhs.topRows(rows) = target;
    theta = stacked.colPivHouseholderQr().solve(rhs);
  } else {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(phi);
    qr.setThreshold(options.rank_tolerance);
    if (!dead.empty() || qr.rank() < cols) {
      if (dead.empty()) {
        for (Eigen::Index c = qr.rank(); c < cols; ++c)
          dead.push_back(qr.colsPermutation().indices()(c));
      }
      std::sort(dead.begin(), dead.end());
      std::ostringstream s;
      s << training.name << ": ARX regressors are rank deficient (rank " << qr.rank() << " of "
        << cols << " for na = " << na << ", nb = " << nb << "); not excited or linearly dependent:";
      for (const auto c : dead) s << " " << column_name(c, na, nb, ny, nu) << ";";
      s << " excite every mode in the training signal, lower the orders or set a Tikhonov lambda";
      throw InputError(s.str());
    }
    theta = qr.solve(target);
  }
  theta = scale.cwiseInverse().asDiagonal() * theta;
  ArxModel m;
  m.orders = orders;
  m.time_step_s = training.time_step_s;
  for (int i = 1; i <= na; ++i) m.a.push_back(theta.middleRows((i - 1) * ny, ny).transpose());
  for (int i = 0; i < nb; ++i) m.b.push_back(theta.middleRows(na * ny + i * nu, nu).transpose());
  m.intercept = options.static_term ? Eigen::VectorXd(theta.row(cols - 1).transpose())
                                    : Eigen::VectorXd::Zero(ny);
  return m;
}

Eigen::VectorXd static_force(const ArxModel& model) {
  const Eigen::Index ny = model.output_count();
  Eigen::MatrixXd g = Eigen::MatrixXd::Identity(ny, ny);
  for (const auto& ai : model.a) g -= ai;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(g);
  if (!lu.isInvertible()) {
    throw RunError("ARX model: I - sum A_i is singular (a pole at z = 1), no static force f_a0");
  }
  return lu.solve(model.intercept);
}

Eigen::VectorXd arx_output(const ArxModel& model, const Eigen::MatrixXd& y_past,
                           const Eigen::MatrixXd& u_past) {
  Eigen::VectorXd y = model.intercept;
  for (int i = 1; i <= model.orders.na; ++i)
    y.noalias() += model.a[i - 1] * y_past.row(i - 1).transpose();
  for (int i = 0; i < model.orders.nb; ++i) y.noalias() += model.b[i] * u_past.row(i).transpose();
  return y;
}

namespace {

Eigen::MatrixXd run(const ArxModel& model, const Eigen::MatrixXd& u, const Eigen::MatrixXd& y0,
                    bool feed_back) {
  const Eigen::Index p = model.history(), n = u.rows(), ny = model.output_count();
  if (u.cols() != model.input_count() || y0.cols() != ny || y0.rows() < std::min(p, n) ||
      (!feed_back && y0.rows() < n)) {
    throw InputError("ARX prediction: expected " + std::to_string(model.input_count()) +
                     " inputs and " + std::to_string(ny) + " outputs with at least " +
                     std::to_string(p) + " initial time steps");
  }
  require_finite(u, "ARX prediction inputs (xi)");
  Eigen::MatrixXd y(n, ny);
  y.topRows(std::min(p, n)) = y0.topRows(std::min(p, n));
  Eigen::MatrixXd y_past(model.orders.na, ny), u_past(model.orders.nb, u.cols());
  for (Eigen::Index k = p; k < n; ++k) {
    const Eigen::MatrixXd& src = feed_back ? y : y0;
    for (int i = 1; i <= model.orders.na; ++i) y_past.row(i - 1) = src.row(k - i);
    for (int i = 0; i < model.orders.nb; ++i) u_past.row(i) = u.row(k - i);
    y.row(k) = arx_output(model, y_past, u_past).transpose();
  }
  return y;
}

}  // namespace

Eigen::MatrixXd simulate_arx(const ArxModel& model, const Eigen::MatrixXd& u,
                             const Eigen::MatrixXd& y_initial) {
  return run(model, u, y_initial, true);
}

Eigen::MatrixXd predict_one_step(const ArxModel& model, const Eigen::MatrixXd& u,
                                 const Eigen::MatrixXd& y) {
  return run(model, u, y, false);
}

}  // namespace mtsflow::rom
