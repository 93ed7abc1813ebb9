#pragma once
// Logging set-up for the command line: spdlog to stdout, one level for the whole program.
#include <string>

namespace mtsflow::app {

/// Valid names: trace, debug, info, warn, error, off.
void setup_logging(const std::string& level);

}  // namespace mtsflow::app
