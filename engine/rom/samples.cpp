#include "engine/rom/samples.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/core/error.hpp"

namespace mtsflow::rom {

void require_finite(const Eigen::MatrixXd& values, const std::string& name) {
  for (Eigen::Index j = 0; j < values.cols(); ++j) {
    for (Eigen::Index i = 0; i < values.rows(); ++i) {
      if (!std::isfinite(values(i, j))) {
        throw InputError(name + ": expected finite values, found " + std::to_string(values(i, j)) +
                         " at time step " + std::to_string(i) + ", column " + std::to_string(j));
      }
    }
  }
}

void validate_samples(const Samples& samples) {
  if (!(samples.time_step_s > 0.0) || !std::isfinite(samples.time_step_s)) {
    throw InputError(samples.name + ": time step must be positive and finite, found " +
                     std::to_string(samples.time_step_s));
  }
  if (samples.y.size() != 0 && samples.y.rows() != samples.u.rows()) {
    throw InputError(samples.name + ": inputs (xi) have " + std::to_string(samples.u.rows()) +
                     " time steps but outputs (f_a) have " + std::to_string(samples.y.rows()));
  }
  require_finite(samples.u, samples.name + " inputs (xi)");
  require_finite(samples.y, samples.name + " outputs (f_a)");
}

double relative_rms_error(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& measured,
                          Eigen::Index first_row) {
  const Eigen::Index n = measured.rows() - first_row;
  if (n <= 0 || predicted.rows() != measured.rows() || predicted.cols() != measured.cols()) {
    throw InputError("relative_rms_error: mismatched or empty predicted/measured samples");
  }
  const auto m = measured.bottomRows(n);
  const Eigen::RowVectorXd mean = m.colwise().mean();
  const double scale = (m.rowwise() - mean).norm();
  const double error = (predicted.bottomRows(n) - m).norm();
  return scale > 0.0 ? error / scale : error;
}

Eigen::Index shared_sample_count(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                 double tolerance) {
  if (a.rows() == 0 || b.rows() == 0) return 0;
  if (a.cols() != b.cols()) throw InputError("shared_sample_count: different input counts");
  const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  const double tol = tolerance * (scale > 0.0 ? scale : 1.0);
  const double rest = tolerance * b.cwiseAbs().maxCoeff();
  std::vector<Eigen::Index> order(static_cast<size_t>(a.rows()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index i, Eigen::Index j) { return a(i, 0) < a(j, 0); });
  Eigen::Index shared = 0;
  for (Eigen::Index r = 0; r < b.rows(); ++r) {
    if (b.row(r).cwiseAbs().maxCoeff() <= rest) continue;  // both signals rest at zero
    auto lo = std::lower_bound(order.begin(), order.end(), b(r, 0) - tol,
                               [&](Eigen::Index i, double v) { return a(i, 0) < v; });
    for (auto it = lo; it != order.end() && a(*it, 0) <= b(r, 0) + tol; ++it) {
      if ((a.row(*it) - b.row(r)).cwiseAbs().maxCoeff() <= tol) {
        ++shared;
        break;
      }
    }
  }
  return shared;
}

void require_disjoint(const Samples& training, const Samples& verifying, double tolerance) {
  const Eigen::Index shared = shared_sample_count(training.u, verifying.u, tolerance);
  if (shared > 0) {
    throw InputError(verifying.name + ": " + std::to_string(shared) +
                     " verifying samples coincide with training samples of " + training.name +
                     "; verifying samples must be a different signal (e.g. free vibration)");
  }
}

}  // namespace mtsflow::rom
