#pragma once
// The subcommands of `mtsflow`. Each returns the process exit code (0 success); bad input throws
// InputError (exit 1), a failed run RunError (exit 2).
#include <filesystem>
#include <optional>
#include <string>

namespace mtsflow::app {

struct GlobalOptions {
  std::optional<std::filesystem::path> output;  ///< --output, overrides the case's directory
  std::optional<std::string> level;  ///< --level of `mesh` and `run`: reference grids' level
  std::filesystem::path dump_graph;  ///< --dump-graph of `run`: where the graph's DOT goes
};

int mesh_command(const std::filesystem::path& case_file, const GlobalOptions& options);
int run_command(const std::filesystem::path& case_file, const GlobalOptions& options);
int info_command(const std::filesystem::path& file, bool schema);
int rom_signal_command(const std::filesystem::path& case_file, const GlobalOptions& options);
int rom_train_command(const std::filesystem::path& case_file, const GlobalOptions& options);
int rom_check_command(const std::filesystem::path& rom_file, const std::filesystem::path& samples,
                      const GlobalOptions& options);
int rom_flutter_command(const std::filesystem::path& rom_file,
                        const std::filesystem::path& case_file, const GlobalOptions& options);

}  // namespace mtsflow::app
