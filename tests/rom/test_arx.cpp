// ARX identification (paper Eq. 10): exact recovery of a known MIMO system, order search and
// bad-input errors.
#include <gtest/gtest.h>

#include <iostream>

#include "engine/core/error.hpp"
#include "engine/rom/arx_order_search.hpp"
#include "engine/rom/arx_state_space.hpp"
#include "rom_test_support.hpp"

namespace mtsflow::rom {
namespace {

using test::Random;

double max_relative_coefficient_error(const ArxModel& fit, const ArxModel& truth) {
  double err = 0.0, scale = 0.0;
  for (size_t i = 0; i < truth.a.size(); ++i) {
    err = std::max(err, (fit.a[i] - truth.a[i]).cwiseAbs().maxCoeff());
    scale = std::max(scale, truth.a[i].cwiseAbs().maxCoeff());
  }
  for (size_t i = 0; i < truth.b.size(); ++i) {
    err = std::max(err, (fit.b[i] - truth.b[i]).cwiseAbs().maxCoeff());
    scale = std::max(scale, truth.b[i].cwiseAbs().maxCoeff());
  }
  err = std::max(err, (fit.intercept - truth.intercept).cwiseAbs().maxCoeff());
  return err / scale;
}

TEST(ArxIdentification, RecoversKnownMimoCoefficients) {
  Random rng(11);
  const ArxModel truth = test::random_arx(rng, 2, 3, 2, 3);
  ASSERT_LT(stability_report(discrete_state_space(truth)).spectral_radius, 0.95);
  const Samples training = test::arx_samples(truth, rng, 1500);
  const ArxModel fit = fit_arx(training, {2, 3});
  EXPECT_LT(max_relative_coefficient_error(fit, truth), 1e-10);
  // Noise-free: both prediction modes reproduce the samples.
  EXPECT_LT(relative_rms_error(simulate_arx(fit, training.u, training.y), training.y), 1e-10);
  EXPECT_LT(relative_rms_error(predict_one_step(fit, training.u, training.y), training.y), 1e-10);
}

TEST(ArxIdentification, TikhonovShrinksTowardsZeroAndVanishesForSmallLambda) {
  Random rng(12);
  const ArxModel truth = test::random_arx(rng, 2, 2, 2, 2);
  const Samples training = test::arx_samples(truth, rng, 800);
  ArxFitOptions small, large;
  small.tikhonov = 1e-14;
  large.tikhonov = 1e2;
  EXPECT_LT(max_relative_coefficient_error(fit_arx(training, {2, 2}, small), truth), 1e-6);
  EXPECT_GT(max_relative_coefficient_error(fit_arx(training, {2, 2}, large), truth), 1e-3);
}

TEST(ArxOrderSearch, PicksTheTrueOrders) {
  Random rng(13);
  const ArxModel truth = test::random_arx(rng, 2, 3, 2, 2);
  const Samples training = test::arx_samples(truth, rng, 1200);
  const Samples verifying = test::arx_samples(truth, rng, 600);
  OrderSearchOptions options;
  options.na_max = 4;
  options.nb_max = 4;
  const OrderSearchResult r = search_arx_orders(training, verifying, options);
  std::cout << format_order_table(r);
  EXPECT_EQ(r.best.na, 2);
  EXPECT_EQ(r.best.nb, 3);
  EXPECT_EQ(r.table.size(), 16u);
  EXPECT_LT(max_relative_coefficient_error(r.model, truth), 1e-10);
}

TEST(ArxErrors, TooFewSamplesForTheOrders) {
  Random rng(14);
  const ArxModel truth = test::random_arx(rng, 1, 1, 4, 4);
  Samples s = test::arx_samples(truth, rng, 30);
  s.name = "train.csv";
  try {
    fit_arx(s, {4, 4});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("train.csv: too few samples for na = 4, nb = 4"),
              std::string::npos)
        << e.what();
  }
}

TEST(ArxErrors, NanInSamplesNamesTheStep) {
  Random rng(15);
  Samples s = test::arx_samples(test::random_arx(rng, 1, 1, 2, 2), rng, 100);
  s.y(42, 1) = std::nan("");
  try {
    fit_arx(s, {1, 1});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outputs (f_a): expected finite values, found nan at "
                                         "time step 42, column 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(ArxErrors, RankDeficientRegressorsNameTheUnexcitedMode) {
  Random rng(16);
  const ArxModel truth = test::random_arx(rng, 1, 2, 3, 3);
  Samples s;
  s.time_step_s = 1e-3;
  s.u = rng.matrix(300, 3);
  s.u.col(2).setZero();  // mode 3 never excited
  s.y = simulate_arx(truth, s.u, Eigen::MatrixXd::Zero(1, 3));
  try {
    fit_arx(s, {1, 2});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rank deficient"), std::string::npos) << what;
    EXPECT_NE(what.find("input xi3 (mode 3, lag 0)"), std::string::npos) << what;
    EXPECT_NE(what.find("input xi3 (mode 3, lag 1)"), std::string::npos) << what;
    EXPECT_EQ(what.find("xi1"), std::string::npos) << what;
  }
  // Mode 3 a copy of mode 1: dependent rather than zero, still reported.
  s.u.col(2) = s.u.col(0);
  EXPECT_THROW(fit_arx(s, {1, 2}), InputError);
  // Orders below 1.
  EXPECT_THROW(fit_arx(s, {0, 2}), InputError);
}

}  // namespace
}  // namespace mtsflow::rom
