#include "app/pseudo_time_loop.hpp"

#include <spdlog/spdlog.h>

#include "app/flow_run.hpp"

namespace mtsflow::app {

PseudoTimeLoop::PseudoTimeLoop(flow::FlowSolver& solver, const std::string& grid_name,
                               const io::FlowSpec& spec, bool steady, std::int64_t max_iterations,
                               double orders, Observer observer)
    : solver_(solver),
      spec_(spec),
      steady_(steady),
      max_iterations_(max_iterations),
      orders_(orders),
      observer_(std::move(observer)),
      pseudo_({{grid_name, &solver}}),
      cfl_(solver.options().cfl) {
  const auto prepare = body_.add("prepare", [this] {
    ++iterations_;
    if (!steady_) return;
    cfl_ = ramped_cfl(spec_, iterations_);
    solver_.set_cfl(cfl_);
    solver_.set_first_order(iterations_ <= spec_.first_order_iterations);
    if (iterations_ == spec_.first_order_iterations + 1 && spec_.first_order_iterations > 0)
      spdlog::info("second order from iteration {}", iterations_);
  });
  const auto iteration = body_.add_graph("iteration", pseudo_.stages(), {{prepare, "cfl_set"}});
  body_.add("convergence",
            [this] {
              norm_ = pseudo_.norms().front();
              const double drop = drop_.observe(norm_);
              if (observer_) observer_(iterations_, norm_, drop);
              if (steady_ && freezes_limiter(spec_) && !solver_.limiter_frozen() &&
                  drop >= spec_.limiter_freeze_orders) {
                solver_.freeze_limiter(true);
                spdlog::info("limiter frozen at iteration {} (residual dropped {:.2f} orders)",
                             iterations_, drop);
              }
            },
            {{iteration, "residual_norms"}});
}

bool PseudoTimeLoop::until(std::int64_t /*runs*/) const {
  return converged() || iterations_ >= max_iterations_;
}

void PseudoTimeLoop::reset() {
  drop_.reset();
  iterations_ = 0;
  norm_ = 0.0;
}

}  // namespace mtsflow::app
