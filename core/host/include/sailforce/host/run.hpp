#pragma once
/// \file
/// Composing a scenario's models by name, running it and writing its outputs.

#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run_result.hpp>
#include <sailforce/host/scenario.hpp>

#include <spdlog/logger.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::io {
class DirLock;
}  // namespace sailforce::io

namespace sailforce::host {

/// The scenario's models and law, created through the registry.
struct ComposedModels {
  std::vector<ForceTerm> forces;
  LawPtr law;
};

/// Creates every [[forces]] model and the attitude law. Throws ConfigError naming the key.
ComposedModels compose(const Scenario& sc, const PluginRegistry& registry, const std::shared_ptr<spdlog::logger>& log,
                       const std::vector<std::filesystem::path>& data_dirs);

struct RunOptions {
  bool write_files = true;
  bool progress = false;  ///< progress bar on stderr
  const std::atomic<bool>* stop = nullptr;
  /// Keep every output sample in RunResult::trajectory and every dependent row in
  /// RunResult::dependent (a sweep, which reads only the end, and `sailprop run`, whose files
  /// have them, do not).
  bool keep_trajectory = true;
  /// Called at every output sample (t = 0, each output step, the end; a repeated end time
  /// included), files or not: in-memory consumers such as the Python API take the trajectory here.
  OutputCallback on_output;
};

/// The files a run may write into its output folder (whichever outputs are enabled).
const std::vector<std::string>& run_output_files();

/// Makes `out_dir` ready for a run and holds it: created if missing, checked to be a writable
/// directory, locked (io::DirLock on `out_dir/.lock`, the file removed with the lock: a second
/// run or a sweep there fails at once, naming the folder), and every file of run_output_files()
/// removed (never following a link), with the temporaries of a run killed before its end
/// (`.trajectory.csv.sailforce-XXXXXX`, ...). Returns the lock, to hold until the run's files
/// are in place. Throws io::FileError naming the folder or file.
std::unique_ptr<io::DirLock> prepare_run_folder(const std::filesystem::path& out_dir);

/// Removes `out_dir`/summary.json if it exists, ignoring errors: after a failed validation, an
/// earlier summary must not claim success for this run.
void remove_stale_summary(const std::filesystem::path& out_dir) noexcept;

/// Propagates a composed scenario into a RunResult. With write_files, first checks the chosen
/// writers ([output] formats, host/outputs.hpp) and prepares `out_dir` (prepare_run_folder: before
/// any propagation), then writes each file atomically as the run makes it (an exclusive temporary
/// filled in pieces and renamed at the end: no planted link is followed, memory stays flat);
/// summary.json is written last, so a summary with "status": "completed" means a complete run. A
/// write that fails mid-run stops the run, and run_scenario throws io::FileError naming the file. The dependent
/// variables ([output] dependent) are in the result, files or not.
RunResult run_scenario(const Scenario& sc, ComposedModels& models, const std::filesystem::path& out_dir,
                       const RunOptions& options);

/// Writes `text` to `file` atomically (temporary name + rename).
void write_file_atomic(const std::filesystem::path& file, const std::string& text);

}  // namespace sailforce::host
