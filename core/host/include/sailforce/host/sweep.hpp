#pragma once
/// \file
/// Sweeps: a grid of LTANs × start dates × steering laws × PRP models, each a propagation of one
/// base scenario, and the paper's relative error (Eq. 32) of every model against a reference.

#include <sailforce/config.hpp>
#include <sailforce/host/registry.hpp>

#include <spdlog/logger.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sailforce::host {

/// One PRP model of the sweep: a label and the [[forces]] table to add (none: PRP neglected).
struct SweepModel {
  std::string label;
  bool has_force = false;
  ConfigNode force;  ///< the [[forces]] entry (with `model = ...`)
};

/// A parsed sweep file (keys: share/scenarios/README.md, "Sweep files").
struct SweepSpec {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path base_scenario;  ///< resolved path
  ConfigNode base_root;                 ///< the base scenario's tree
  std::vector<double> ltan_h;
  std::vector<std::string> start_utc;
  std::vector<std::string> laws;
  std::vector<SweepModel> models;
  std::string reference;                ///< label of the reference model
  ConfigNode propagation_overrides = ConfigNode::table();
};

SweepSpec load_sweep(const std::filesystem::path& file);

/// One propagation of the grid.
struct SweepCase {
  std::string id;  ///< "ltan=06.50|start=2023-01-15T00:00:00|law=orbit-raising|model=optical"
  double ltan_h = 0;
  std::string start_utc, law, model;
};
std::vector<SweepCase> expand_cases(const SweepSpec& spec);

/// What one finished case contributes (one line of cases.jsonl).
struct CaseResult {
  SweepCase c;
  std::string status;
  double initial_altitude_km = 0, final_altitude_km = 0;        ///< a − R (semi-major-axis altitude)
  double initial_inclination_deg = 0, final_inclination_deg = 0;
  long long steps = 0, evaluations = 0;
  double run_time_s = 0;
};

/// Paper Eq. 32: |ϖ_ref,f − ϖ_model,f| / |ϖ_ref,f − ϖ_0|. NaN when the reference did not move.
double relative_error(double reference_final, double model_final, double initial);

/// The quantity the law's metric uses: "altitude" (orbit-raising, a − R in km) or
/// "inclination" (inclination-change, deg); other laws: altitude.
std::string metric_for_law(const std::string& law);

struct SweepOptions {
  std::filesystem::path output_dir;
  int jobs = 1;
  bool resume = false;
  bool progress = true;
  const std::atomic<bool>* stop = nullptr;
  std::vector<std::filesystem::path> data_dirs;
};

struct SweepOutcome {
  std::size_t total = 0, done_before = 0, done_now = 0, failed = 0;
  bool interrupted = false;
  double wall_time_s = 0;
};

/// Runs every case not yet in DIR/cases.jsonl (each finished case is appended and fsync'ed as it
/// ends), then writes cases.csv, errors.csv, summary.json, the plot files and returns.
/// Refuses to write into a directory holding another sweep's results unless resuming it.
SweepOutcome run_sweep(const SweepSpec& spec, const PluginRegistry& registry,
                       const std::shared_ptr<spdlog::logger>& log, const SweepOptions& options);

/// Rebuilds cases.csv, errors.csv, summary.json and plots from DIR/cases.jsonl; returns the
/// printed table of maxima/minima beside the paper's figures.
std::string write_sweep_reports(const SweepSpec& spec, const std::filesystem::path& dir,
                                const std::vector<CaseResult>& results, double wall_time_s);

/// Reads the finished cases of a sweep directory (ignores a truncated last line).
std::vector<CaseResult> read_case_results(const std::filesystem::path& dir);

}  // namespace sailforce::host
