// sailprop: propagate solar-sail trajectories with force models composed by name from plugins.
#include "commands.hpp"

#include <sailforce/config.hpp>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

/// Results go to stdout through buffers: a full disk or a closed file shows only when they are
/// flushed, so a command whose output was lost must not exit 0.
int check_stdout(int rc) {
  // The first failing flush sets errno (std::cout writes through stdout's buffer); keep that one.
  // Output longer than the buffer has already failed while it was printed: its errno is the cause.
  if (!std::ferror(stdout)) errno = 0;
  std::cout.flush();
  int err = errno;
  const bool flush_failed = std::fflush(stdout) != 0;
  if (err == 0) err = errno;
  if (!flush_failed && !std::ferror(stdout) && std::cout) return rc;
  std::cerr << "sailprop: error: cannot write the results to standard output: "
            << (err ? std::strerror(err) : "write error") << "\n";
  return rc != 0 ? rc : 2;
}

/// A word from the command line, quoted and cut so that a huge argument does not flood the message.
std::string quoted(const std::string& word) {
  constexpr std::size_t kMax = 64;
  if (word.size() <= kMax) return "\"" + word + "\"";
  return "\"" + word.substr(0, kMax) + "...\" (" + std::to_string(word.size()) + " characters)";
}

/// CLI11 alone says "A subcommand is required" for `sailprop frobnicate`: name the word instead.
/// Called when no subcommand was given or words were left over at the top level.
int usage_error(const CLI::App& app) {
  std::vector<std::string> names;
  std::string valid;
  for (const auto* sub : app.get_subcommands({})) {
    names.push_back(sub->get_name());
    valid += (valid.empty() ? "" : ", ") + sub->get_name();
  }
  const auto extras = app.remaining();
  // Without a subcommand, the first word that is not an option is the one meant as a subcommand
  // (CLI11 lists the leftovers in no helpful order: `sailprop plugns --json` gives --json first).
  const auto is_word = [](const std::string& a) { return a.rfind('-', 0) != 0; };
  const auto word = std::find_if(extras.begin(), extras.end(), is_word);
  if (app.get_subcommands().empty() && word != extras.end()) {
    const std::string near = sailforce::nearest_spelling(*word, names);
    std::cerr << "sailprop: error: unknown subcommand " << quoted(*word) << "; valid: " << valid
              << (near.empty() ? "" : " (did you mean \"" + near + "\"?)") << "\n";
  } else if (extras.empty()) {
    std::cerr << "sailprop: error: a subcommand is required; valid: " << valid << "\n";
  } else if (extras.front().rfind('-', 0) == 0) {
    std::cerr << "sailprop: error: unknown option " << quoted(extras.front()) << "; see sailprop --help\n";
  } else {
    std::cerr << "sailprop: error: unexpected argument " << quoted(extras.front()) << "\n";
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "sailprop: solar-sail propagation with plugin force models (gravity, SRP, planetary radiation pressure)"};
  // At most one subcommand; none, or a word that is none, is reported by usage_error().
  app.require_subcommand(0, 1);
  sailprop::GlobalOptions g;
  // One value per occurrence: otherwise a vector option swallows the words after it, and
  // `sailprop --plugin-dir D plugns` would take the misspelled subcommand for a directory.
  app.add_option("--plugin-dir", g.plugin_dirs, "Directory to search for force plugins (repeatable; searched first)")
      ->allow_extra_args(false);
  app.add_option("--plugin", g.plugin_files, "Load this plugin file (repeatable; before any directory)")
      ->allow_extra_args(false);
  app.add_option("--log-level", g.log_level, "Log level: trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.set_version_flag("--version", "sailprop " SAILFORCE_VERSION, "Print the version and exit");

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
  auto* sweep = app.add_subcommand("sweep",
                                   "Run a grid of cases ([altitude x] LTAN x start date x law x model label) "
                                   "and the relative error of each model against the reference (paper "
                                   "Fig. 3) or its differences against a baseline label");
  sweep->add_option("sweep", scenario, "Sweep file (TOML)")->required();
  sweep->add_option("--output,-o", output, "Output directory (default results/<sweep-name>/)");
  sweep
      ->add_option("--jobs,-j", jobs,
                   "Parallel cases, >= 1 (default: number of cores; at most the cases to run, 4 per core and 256)")
      ->check(CLI::Range(1, 1 << 30));
  sweep->add_flag("--resume", resume, "Complete an interrupted sweep in the same output directory");

  std::string results_dir;
  auto* plot = app.add_subcommand("plot", "Plot a run's results folder with gnuplot (run_elements, run_accelerations)");
  plot->add_option("results_dir", results_dir, "Results folder of a run (with trajectory.csv)")->required();

  // The global options are accepted after the subcommand too (`sailprop run x.toml --log-level
  // warn`): a subcommand passes the options it does not know to the top level.
  for (auto* sub : {run, eval, plugins, sweep, plot}) sub->fallthrough();
  // Extras are kept at the top level only, so that usage_error() can name an unknown subcommand;
  // each subcommand still refuses its own (allow_extras is inherited when a subcommand is added).
  app.allow_extras();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return check_stdout(app.exit(e));  // --help is printed to stdout
  }
  if (app.get_subcommands().empty() || !app.remaining().empty()) return usage_error(app);

  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  g.logger = std::make_shared<spdlog::logger>("sailprop", sink);
  g.logger->set_level(spdlog::level::from_str(g.log_level));
  g.logger->set_pattern("[%l] %n: %v");
  int rc = 1;
  try {
    if (*run) rc = sailprop::cmd_run(g, scenario, output);
    if (*eval) rc = sailprop::cmd_eval(g, scenario, json);
    if (*plugins) rc = sailprop::cmd_plugins(g, json);
    if (*sweep) rc = sailprop::cmd_sweep(g, scenario, output, jobs, resume);
    if (*plot) rc = sailprop::cmd_plot(g, results_dir);
  } catch (const std::exception& e) {
    std::cerr << "sailprop: error: " << e.what() << "\n";
    rc = 2;
  }
  return check_stdout(rc);
}
