#pragma once
// Time samples of a MIMO system for the ARX reduced-order model (paper section 2.5): one row per
// time level k (t_k = k ts), inputs u = generalized displacements xi, outputs y = generalized
// aerodynamic forces f_a (paper Eq. 13-14).
#include <Eigen/Dense>
#include <string>

namespace mtsflow::rom {

struct Samples {
  Eigen::MatrixXd u;             ///< steps x input_count (xi)
  Eigen::MatrixXd y;             ///< steps x output_count (f_a); may be empty for a pure signal
  double time_step_s = 0.0;      ///< ts
  std::string name = "samples";  ///< named in error messages (file or case key)

  Eigen::Index step_count() const { return u.rows(); }
};

/// Throws InputError naming `name`, the matrix, the row (time step) and column of the first NaN
/// or infinity.
void require_finite(const Eigen::MatrixXd& values, const std::string& name);

/// Checks a sample set: positive finite ts, u and y with equal row counts, finite values.
void validate_samples(const Samples& samples);

/// Relative RMS error ||predicted - measured||_F / ||measured - mean(measured)||_F over the rows
/// from first_row on (the mean taken over the same rows, so a constant static force does not
/// hide the error of the fluctuation).
double relative_rms_error(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& measured,
                          Eigen::Index first_row = 0);

/// Number of non-rest rows of b (|row|_inf > tolerance * max|b|) that coincide with some row of a
/// to within tolerance * max(max|a|, max|b|) in every component. Zero means disjoint samples.
Eigen::Index shared_sample_count(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                 double tolerance = 1e-12);

/// Throws InputError when the verifying inputs share samples with the training inputs (paper
/// section 3.2: "no intersections between training samples and verifying samples").
void require_disjoint(const Samples& training, const Samples& verifying, double tolerance = 1e-12);

}  // namespace mtsflow::rom
