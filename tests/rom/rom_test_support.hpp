#pragma once
// Shared helpers of the ROM tests: a portable deterministic random source and known systems.
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "engine/rom/arx.hpp"

namespace mtsflow::rom::test {

/// Portable uniform/normal numbers (mt19937_64 raw output; std distributions are not portable).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double symmetric() { return 2.0 * uniform() - 1.0; }
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  Eigen::MatrixXd matrix(Eigen::Index rows, Eigen::Index cols, double scale = 1.0) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = scale * symmetric();
    return m;
  }

 private:
  std::mt19937_64 engine_;
};

/// A stable MIMO ARX system with random coefficients (spectral radius checked by the caller).
inline ArxModel random_arx(Random& rng, int na, int nb, Eigen::Index ny, Eigen::Index nu) {
  ArxModel m;
  m.orders = {na, nb};
  m.time_step_s = 1e-3;
  for (int i = 0; i < na; ++i) m.a.push_back(rng.matrix(ny, ny, 0.3 / (i + 1)));
  for (int i = 0; i < nb; ++i) m.b.push_back(rng.matrix(ny, nu));
  m.intercept = rng.matrix(ny, 1, 0.5);
  return m;
}

/// Samples of `model` driven by white-noise inputs from rest (history y = 0).
inline Samples arx_samples(const ArxModel& model, Random& rng, Eigen::Index steps) {
  Samples s;
  s.time_step_s = model.time_step_s;
  s.u = rng.matrix(steps, model.input_count());
  s.y = simulate_arx(model, s.u, Eigen::MatrixXd::Zero(model.history(), model.output_count()));
  return s;
}

}  // namespace mtsflow::rom::test
