#include "app/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace mtsflow::app {

void setup_logging(const std::string& level) {
  auto logger = spdlog::stdout_color_mt("mtsflow");
  logger->set_pattern("%^[%H:%M:%S.%e %l]%$ %v");
  logger->set_level(spdlog::level::from_str(level));
  spdlog::set_default_logger(logger);
}

}  // namespace mtsflow::app
