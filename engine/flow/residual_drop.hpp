#pragma once
// The one definition of a pseudo-time loop's convergence (steady runs, the initial steady solve
// of an unsteady run, and the inner loop of every dual-time step): the drop in orders of the
// density residual norm from the largest norm seen so far in the loop,
//   drop_k = log10(max_{j <= k} R_j / R_k),
// so that a start at round-off that rises (a no-slip wall in a uniform stream) or a physical step
// whose residual grows over its first inner iterations is measured from its worst, never from a
// small first value. A zero or non-positive norm gives a drop of 0 (nothing to measure).
#include <algorithm>
#include <cmath>

namespace mtsflow::flow {

class ResidualDrop {
 public:
  /// A new loop: forgets the reference.
  void reset() { reference_ = 0.0, drop_ = 0.0; }
  /// The norm of the latest iteration; returns the drop in orders.
  double observe(double norm) {
    reference_ = std::max(reference_, norm);
    drop_ = reference_ > 0.0 && norm > 0.0 ? std::log10(reference_ / norm) : 0.0;
    return drop_;
  }
  double drop() const { return drop_; }
  double reference() const { return reference_; }

 private:
  double reference_ = 0.0, drop_ = 0.0;
};

}  // namespace mtsflow::flow
