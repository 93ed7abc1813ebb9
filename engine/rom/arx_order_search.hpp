#pragma once
// Order selection for the ARX model (paper section 3.2: "na and nb ... determined to minimize the
// model error"): every (na, nb) in [1, na_max] x [1, nb_max] is fitted on the training samples
// and simulated (outputs fed back) on the verifying samples. Pick: the smallest na + nb (then
// the smallest na) whose verifying error is <= (1 + relative_margin) * best + absolute_margin,
// so that over-parametrised orders that fit equally well do not win by round-off.
#include <string>
#include <vector>

#include "engine/rom/arx.hpp"

namespace mtsflow::rom {

struct OrderSearchRow {
  ArxOrders orders;
  double training_error = 0.0;   ///< relative RMS, simulation mode, on the training samples
  double verifying_error = 0.0;  ///< relative RMS, simulation mode, on the verifying samples
  bool fitted = false;           ///< false: the fit failed (message in `failure`)
  std::string failure;
};

struct OrderSearchOptions {
  int na_max = 4;
  int nb_max = 4;
  double relative_margin = 0.1;
  double absolute_margin = 1e-9;
  ArxFitOptions fit;
};

struct OrderSearchResult {
  std::vector<OrderSearchRow> table;  ///< one row per (na, nb), na outer
  ArxOrders best;
  ArxModel model;  ///< fitted at `best`
};

/// Throws InputError when no order could be fitted, or for disjointness/validation failures.
OrderSearchResult search_arx_orders(const Samples& training, const Samples& verifying,
                                    const OrderSearchOptions& options = {});

/// The table as fixed-width text: na nb training_error verifying_error [failure].
std::string format_order_table(const OrderSearchResult& result);

}  // namespace mtsflow::rom
