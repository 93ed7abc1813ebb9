#pragma once
// MIMO ARX model of the generalized aerodynamic forces (paper Eq. 10, with a static term):
//   y(k) = sum_{i=1..na} A_i y(k-i) + sum_{i=0..nb-1} B_i u(k-i) + c,
//   c = (I - sum_i A_i) f_a0,
// so that y - f_a0 obeys Eq. 10 exactly and f_a0 is the static force at xi = 0 (the term of
// Eq. 11). y = f_a (generalized aerodynamic forces), u = xi (generalized displacements).
// Identification: linear least squares over the rows k = p..N-1, p = max(na, nb - 1), with the
// regressor phi(k) = [y(k-1)^T .. y(k-na)^T, u(k)^T .. u(k-nb+1)^T, 1]; the columns are scaled
// to unit norm, then solved by column-pivoted Householder QR (or, with Tikhonov regularisation
// lambda > 0, by QR of the stacked [Phi_s; sqrt(lambda) I] on the scaled coefficients).
#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "engine/rom/samples.hpp"

namespace mtsflow::rom {

struct ArxOrders {
  int na = 4;  ///< output (feedback) delay order, >= 1
  int nb = 4;  ///< input delay order (B_0..B_{nb-1}), >= 1
};

struct ArxModel {
  ArxOrders orders;
  std::vector<Eigen::MatrixXd> a;  ///< A_1..A_na, output_count x output_count
  std::vector<Eigen::MatrixXd> b;  ///< B_0..B_{nb-1}, output_count x input_count
  Eigen::VectorXd intercept;       ///< c = (I - sum A_i) f_a0 (zero without a static term)
  double time_step_s = 0.0;        ///< ts of the training samples

  int output_count() const { return static_cast<int>(a.empty() ? 0 : a.front().rows()); }
  int input_count() const { return static_cast<int>(b.empty() ? 0 : b.front().cols()); }
  /// p = max(na, nb - 1): the history length the model needs.
  int history() const { return std::max(orders.na, orders.nb - 1); }
};

struct ArxFitOptions {
  double tikhonov = 0.0;          ///< lambda >= 0 on the column-scaled coefficients
  bool static_term = true;        ///< identify c (and so f_a0)
  double rank_tolerance = 1e-10;  ///< relative pivot threshold of the QR (scaled columns)
};

/// Identifies the ARX model. Throws InputError (naming samples.name) for NaN/inf samples, orders
/// < 1, too few samples for the orders (fewer equations than unknowns per output), and
/// rank-deficient regressors (listing the inputs/modes, lags and outputs not excited).
ArxModel fit_arx(const Samples& training, ArxOrders orders, const ArxFitOptions& options = {});

/// f_a0 = (I - sum A_i)^-1 c. Throws RunError when I - sum A_i is singular (pole at z = 1).
Eigen::VectorXd static_force(const ArxModel& model);

/// Simulation mode: the model's own outputs are fed back; the first p = history() rows are taken
/// from y_initial (measured), the rest predicted from u. Returns steps x output_count.
Eigen::MatrixXd simulate_arx(const ArxModel& model, const Eigen::MatrixXd& u,
                             const Eigen::MatrixXd& y_initial);

/// One-step-ahead prediction from measured past outputs; rows < p copied from y.
Eigen::MatrixXd predict_one_step(const ArxModel& model, const Eigen::MatrixXd& u,
                                 const Eigen::MatrixXd& y);

/// y(k) of Eq. 10 from the histories: y_past.row(i-1) = y(k-i), u_past.row(i) = u(k-i).
Eigen::VectorXd arx_output(const ArxModel& model, const Eigen::MatrixXd& y_past,
                           const Eigen::MatrixXd& u_past);

}  // namespace mtsflow::rom
