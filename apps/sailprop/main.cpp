// sailprop: propagate solar-sail trajectories with force models composed by name from plugins.
#include "commands.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"sailprop: solar-sail propagation with plugin force models (gravity, SRP, planetary radiation pressure)"};
  app.require_subcommand(1);
  sailprop::GlobalOptions g;
  app.add_option("--plugin-dir", g.plugin_dirs, "Directory to search for force plugins (repeatable; searched first)");
  app.add_option("--plugin", g.plugin_files, "Load this plugin file (repeatable; before any directory)");
  app.add_option("--log-level", g.log_level, "Log level: trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  std::string scenario, output;
  bool json = false;
  auto* run = app.add_subcommand("run", "Propagate a scenario and write trajectory.csv, trajectory.oem, summary.json");
  run->add_option("scenario", scenario, "Scenario file (TOML)")->required();
  run->add_option("--output,-o", output, "Output directory (default results/<scenario-name>/)");

  auto* eval = app.add_subcommand("eval", "Evaluate each force model at the scenario's initial state and attitude");
  eval->add_option("scenario", scenario, "Scenario file (TOML)")->required();
  eval->add_flag("--json", json, "Print JSON with each model's diagnostics");

  auto* plugins = app.add_subcommand("plugins", "List discovered plugins, their models, versions and load failures");
  plugins->add_flag("--json", json, "Print JSON");

  int jobs = 0;
  bool resume = false;
  auto* sweep = app.add_subcommand("sweep", "Run a grid of cases (LTAN x start date x law x PRP model) and the "
                                            "relative error of each model against the reference (paper Fig. 3)");
  sweep->add_option("sweep", scenario, "Sweep file (TOML)")->required();
  sweep->add_option("--output,-o", output, "Output directory (default results/<sweep-name>/)");
  sweep
      ->add_option("--jobs,-j", jobs,
                   "Parallel cases, >= 1 (default: number of cores; at most the cases to run, 4 per core and 256)")
      ->check(CLI::Range(1, 1 << 30));
  sweep->add_flag("--resume", resume, "Complete an interrupted sweep in the same output directory");

  CLI11_PARSE(app, argc, argv);

  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  g.logger = std::make_shared<spdlog::logger>("sailprop", sink);
  g.logger->set_level(spdlog::level::from_str(g.log_level));
  g.logger->set_pattern("[%l] %n: %v");
  try {
    if (*run) return sailprop::cmd_run(g, scenario, output);
    if (*eval) return sailprop::cmd_eval(g, scenario, json);
    if (*plugins) return sailprop::cmd_plugins(g, json);
    if (*sweep) return sailprop::cmd_sweep(g, scenario, output, jobs, resume);
  } catch (const std::exception& e) {
    std::cerr << "sailprop: error: " << e.what() << "\n";
    return 2;
  }
  return 1;
}
