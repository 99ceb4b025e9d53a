#pragma once
/// \file
/// Composing a scenario's models by name, running it and writing its outputs.

#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/scenario.hpp>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::host {

/// The scenario's models and law, created through the registry.
struct ComposedModels {
  std::vector<ForceTerm> forces;
  LawPtr law;
};

/// Creates every [[forces]] model and the attitude law. Throws ConfigError naming the key.
ComposedModels compose(const Scenario& sc, const PluginRegistry& registry, const std::shared_ptr<spdlog::logger>& log,
                       const std::vector<std::filesystem::path>& data_dirs);

/// Osculating elements (GCRF-referenced: i against the GCRF equator) and the radial altitude
/// |r| − R⊕ of a state, for outputs. The altitude of the headline is a − R⊕, not this one.
struct StateReport {
  double a_km, e, i_deg, raan_deg, argp_deg, ta_deg, radial_altitude_km;
};
StateReport report_state(const State& x);

struct RunOptions {
  bool write_files = true;
  bool progress = false;  ///< progress bar on stderr
  const std::atomic<bool>* stop = nullptr;
  /// Called at every output sample (t = 0, each output step, the end; a repeated end time
  /// included), files or not: in-memory consumers such as the Python API take the trajectory here.
  OutputCallback on_output;
};

struct RunOutcome {
  PropagationResult result;
  nlohmann::json summary;  ///< what summary.json holds
};

/// The files a run may write into its output folder (whichever outputs are enabled).
const std::vector<std::string>& run_output_files();

/// Makes `out_dir` ready for a run: created if missing, checked to be a writable directory, and
/// every file of run_output_files() removed (never following a link). Throws io::FileError
/// naming the folder or file.
void prepare_run_folder(const std::filesystem::path& out_dir);

/// Removes `out_dir`/summary.json if it exists, ignoring errors: after a failed validation, an
/// earlier summary must not claim success for this run.
void remove_stale_summary(const std::filesystem::path& out_dir) noexcept;

/// Propagates a composed scenario. With write_files, first prepares `out_dir`
/// (prepare_run_folder: before any propagation), then writes trajectory.csv, trajectory.oem,
/// events.csv (eclipse entries and exits, every run) and summary.json, each atomically (an exclusive temporary renamed:
/// no planted link is followed); summary.json is written last, so a summary with "status": "completed" means a complete
/// run.
RunOutcome run_scenario(const Scenario& sc, ComposedModels& models, const std::filesystem::path& out_dir,
                        const RunOptions& options);

/// Appends `row` to `out` without the sign of a number printed as zero ("-0.000000" becomes
/// "0.000000", "-0.0e+00" becomes "0.0e+00"); numbers are separated by ',', ' ' or '\n'.
void append_without_negative_zeros(std::string& out, std::string_view row);

/// Writes `text` to `file` atomically (temporary name + rename).
void write_file_atomic(const std::filesystem::path& file, const std::string& text);

}  // namespace sailforce::host
