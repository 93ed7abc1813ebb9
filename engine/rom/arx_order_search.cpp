#include "engine/rom/arx_order_search.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/error.hpp"

namespace mtsflow::rom {

OrderSearchResult search_arx_orders(const Samples& training, const Samples& verifying,
                                    const OrderSearchOptions& options) {
  validate_samples(training);
  validate_samples(verifying);
  if (options.na_max < 1 || options.nb_max < 1) {
    throw InputError("rom.order_search: expected na_max >= 1 and nb_max >= 1");
  }
  OrderSearchResult result;
  double best = std::numeric_limits<double>::infinity();
  for (int na = 1; na <= options.na_max; ++na) {
    for (int nb = 1; nb <= options.nb_max; ++nb) {
      OrderSearchRow row;
      row.orders = {na, nb};
      try {
        const ArxModel m = fit_arx(training, row.orders, options.fit);
        const Eigen::Index p = m.history();
        row.training_error =
            relative_rms_error(simulate_arx(m, training.u, training.y), training.y, p);
        row.verifying_error =
            relative_rms_error(simulate_arx(m, verifying.u, verifying.y), verifying.y, p);
        row.fitted = std::isfinite(row.verifying_error);
        if (!row.fitted) row.failure = "unstable on the verifying samples";
      } catch (const InputError& e) {
        row.failure = e.what();
      }
      if (row.fitted) best = std::min(best, row.verifying_error);
      result.table.push_back(row);
    }
  }
  if (!std::isfinite(best)) {
    throw InputError(training.name +
                     ": no ARX order could be fitted: " + result.table.front().failure);
  }
  const double limit = (1.0 + options.relative_margin) * best + options.absolute_margin;
  int best_total = std::numeric_limits<int>::max();
  for (const auto& row : result.table) {
    const int total = row.orders.na + row.orders.nb;
    if (row.fitted && row.verifying_error <= limit &&
        (total < best_total || (total == best_total && row.orders.na < result.best.na))) {
      best_total = total;
      result.best = row.orders;
    }
  }
  result.model = fit_arx(training, result.best, options.fit);
  return result;
}

std::string format_order_table(const OrderSearchResult& result) {
  std::string out = "  na  nb  training_error  verifying_error\n";
  char line[96];
  for (const auto& row : result.table) {
    if (row.fitted) {
      std::snprintf(line, sizeof line, "%4d%4d  %14.6e  %15.6e%s\n", row.orders.na, row.orders.nb,
                    row.training_error, row.verifying_error,
                    (row.orders.na == result.best.na && row.orders.nb == result.best.nb)
                        ? "  <- chosen"
                        : "");
      out += line;
    } else {
      std::snprintf(line, sizeof line, "%4d%4d  not fitted: ", row.orders.na, row.orders.nb);
      out += line + row.failure.substr(0, 120) + "\n";
    }
  }
  return out;
}

}  // namespace mtsflow::rom
