#pragma once
// The sailprop subcommands, callable from main() and from tests.

#include <spdlog/logger.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sailprop {

struct GlobalOptions {
  std::vector<std::filesystem::path> plugin_files;
  std::vector<std::filesystem::path> plugin_dirs;
  std::string log_level = "info";
  std::shared_ptr<spdlog::logger> logger;
};

int cmd_run(const GlobalOptions& g, const std::filesystem::path& scenario, const std::filesystem::path& output_dir);
int cmd_eval(const GlobalOptions& g, const std::filesystem::path& scenario, bool json);
int cmd_plugins(const GlobalOptions& g, bool json);
int cmd_sweep(const GlobalOptions& g, const std::filesystem::path& sweep, const std::filesystem::path& output_dir,
              int jobs, bool resume);
/// Draws the run plots of a results folder (plot.cpp).
int cmd_plot(const GlobalOptions& g, const std::filesystem::path& results_dir);

}  // namespace sailprop
