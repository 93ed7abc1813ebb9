// mtsflow: the command line. Parses, dispatches to a subcommand, maps errors to exit codes:
// 0 success, 1 bad input, 2 the run failed.
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "app/logging.hpp"
#include "engine/core/error.hpp"

namespace {

constexpr const char* footer = R"(Examples:
  mtsflow mesh cases/sphere-in-box/case.toml      generate, check and write the case's grids
  mtsflow run cases/sphere-in-box/case.toml       run the case (moving grids, history, ParaView)
  mtsflow info output/mesh/background.msh         element counts, markers and quality of a mesh
  mtsflow rom signal cases/agard445-rom/case.toml  the ROM's training signal (then rom train)
  mtsflow --threads 2 --output /tmp/out run CASE  two threads, results in /tmp/out
Exit codes: 0 success, 1 bad input (case file, mesh), 2 the run failed (divergence, I/O error).
Case-file reference: docs/case-format.md, or `mtsflow info --schema`.)";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mtsflow " MTSFLOW_VERSION
               ": multi-time-scale CFD/CSD/RBD solver for elastic aircraft and store separation"};
  app.footer(footer);
  app.set_version_flag("--version", "mtsflow " MTSFLOW_VERSION);
  app.require_subcommand(1);

  int threads = 0;
  std::string output, log_level = "info";
  app.add_option("--threads", threads, "Worker threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  app.add_option("--output", output, "Output folder (overrides the case's [output] directory)");
  app.add_option("--log-level", log_level, "Log level")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));

  std::string case_file, info_file;
  bool schema = false;
  auto* mesh = app.add_subcommand("mesh",
                                  "Generate or read every grid of a case, check quality, "
                                  "build the median dual, write .msh/.vtu/.vtp/.pvd");
  mesh->add_option("case", case_file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  std::string level;
  mesh->add_option("--level", level, "Level of the reference grids (overrides the case)")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}));
  mesh->footer(
      "Examples: mtsflow mesh cases/sphere-in-box/case.toml\n"
      "          mtsflow mesh cases/agard445-store/case.toml --level medium");
  auto* run = app.add_subcommand("run",
                                 "Run a case: the time loop with its histories (HDF5 + CSV), "
                                 "ParaView series and checkpoints");
  run->add_option("case", case_file, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--level", level, "Level of the reference grids (overrides the case)")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}));
  std::string dump_graph;
  run->add_option("--dump-graph", dump_graph,
                  "Write the step (or pseudo-time) graph as Graphviz DOT to this file");
  run->footer(
      "Examples: mtsflow run cases/sphere-in-box/case.toml\n"
      "          mtsflow run cases/agard445-wing-steady/case.toml --dump-graph graph.dot");
  auto* info = app.add_subcommand("info",
                                  "Describe a mesh (.msh: element counts, markers, "
                                  "quality, dual) or a case file (.toml)");
  info->add_option("file", info_file, "A .msh mesh or a .toml case file")->check(CLI::ExistingFile);
  info->add_flag("--schema", schema, "Print the case-file reference (Markdown)");
  info->footer("Examples: mtsflow info mesh.msh | mtsflow info --schema");

  std::string rom_file, samples_file;
  auto* rom = app.add_subcommand("rom",
                                 "ARX reduced-order model of the generalized aerodynamic "
                                 "forces: training signal, identification, check, flutter");
  rom->require_subcommand(1);
  auto* rom_signal = rom->add_subcommand(
      "signal", "Write the 3211 training and free-vibration verifying signals and spectra");
  rom_signal->add_option("case", case_file, "Case file with [rom]")
      ->required()
      ->check(CLI::ExistingFile);
  auto* rom_train = rom->add_subcommand(
      "train", "Identify the ARX model from sample files (order search), write the ROM file");
  rom_train->add_option("case", case_file, "Case file with [rom]")
      ->required()
      ->check(CLI::ExistingFile);
  auto* rom_check = rom->add_subcommand(
      "check", "Prediction error of a ROM against a sample file (.h5 or .csv), with a plot");
  rom_check->add_option("rom", rom_file, "ROM file (.h5)")->required()->check(CLI::ExistingFile);
  rom_check->add_option("samples", samples_file, "Sample file (.h5 or .csv)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* rom_flutter = rom->add_subcommand(
      "flutter", "Damping and frequency versus dynamic pressure of structure + ROM, flutter point");
  rom_flutter->add_option("rom", rom_file, "ROM file (.h5)")->required()->check(CLI::ExistingFile);
  rom_flutter->add_option("case", case_file, "Case file with [structure] and [rom]")
      ->required()
      ->check(CLI::ExistingFile);
  rom->footer(
      "Examples: mtsflow rom signal cases/agard445-rom/case.toml\n"
      "          mtsflow rom train cases/agard445-rom/case.toml\n"
      "          mtsflow rom check output/rom/rom.h5 output/rom/verifying_samples.h5\n"
      "          mtsflow rom flutter output/rom/rom.h5 cases/agard445-rom/case.toml\n"
      "Sample-file format and the ROM file: docs/theory/rom.md");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 1;
  }

  try {
    mtsflow::app::setup_logging(log_level);
    const int n = threads > 0 ? threads : tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(n));
    spdlog::debug("mtsflow {} on {} thread(s)", MTSFLOW_VERSION, n);
    mtsflow::app::GlobalOptions options;
    if (!output.empty()) options.output = output;
    if (!level.empty()) options.level = level;
    options.dump_graph = dump_graph;
    if (mesh->parsed()) return mtsflow::app::mesh_command(case_file, options);
    if (run->parsed()) return mtsflow::app::run_command(case_file, options);
    if (rom_signal->parsed()) return mtsflow::app::rom_signal_command(case_file, options);
    if (rom_train->parsed()) return mtsflow::app::rom_train_command(case_file, options);
    if (rom_check->parsed())
      return mtsflow::app::rom_check_command(rom_file, samples_file, options);
    if (rom_flutter->parsed())
      return mtsflow::app::rom_flutter_command(rom_file, case_file, options);
    if (info->parsed()) {
      if (!schema && info_file.empty()) throw mtsflow::InputError("info: give a FILE or --schema");
      return mtsflow::app::info_command(info_file, schema);
    }
  } catch (const mtsflow::InputError& e) {
    spdlog::error("bad input: {}", e.what());
    return 1;
  } catch (const mtsflow::RunError& e) {
    spdlog::error("run failed: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("run failed: {}", e.what());
    return 2;
  }
  return 0;
}
