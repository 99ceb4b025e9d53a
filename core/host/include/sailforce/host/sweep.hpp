#pragma once
/// \file
/// Sweeps: a grid of LTANs × start dates × steering laws × PRP models, each a propagation of one
/// base scenario, and the paper's relative error (Eq. 32) of every model against a reference.

#include <sailforce/config.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/io/files.hpp>

#include <spdlog/logger.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace sailforce::host {

/// One model label of the sweep: the [[forces]] tables it adds to the base scenario's forces
/// (none: e.g. PRP neglected), and the base scenario's models it replaces (removed before its
/// forces are added). Labels name files (band_<law>_<label>.csv): they must match [A-Za-z0-9._-]+.
struct SweepModel {
  std::string label;
  std::vector<ConfigNode> forces;     ///< the [[forces]] entries (each with `model = ...`)
  std::vector<std::string> replaces;  ///< model names of the base scenario's forces to remove
};

/// What the reports of a sweep compare (share/scenarios/README.md, "[report]").
enum class SweepReportKind {
  kRelativeError,  ///< paper Eq. 32 against the reference label, Fig. 3 bands
  kDifferences,    ///< Δ(a − R) and Δi of each label minus the reference label's, same case
};

/// A parsed and checked sweep file (keys: share/scenarios/README.md, "Sweep keys").
struct SweepSpec {
  std::filesystem::path file;
  std::string name;                     ///< one path component: results/<name>/
  std::string description;              ///< free text; the plots' titles (the name when empty)
  std::filesystem::path base_scenario;  ///< resolved path
  ConfigNode base_root;                 ///< the base scenario's tree
  std::vector<double> ltan_h;
  /// [grid] altitude_km: circular-orbit altitudes above R = 6378.1363 km overriding the base
  /// orbit's; empty: the base scenario's orbit (and case ids without `alt=`).
  std::vector<double> altitude_km;
  /// With altitude_km: the inclination from the J2 sun-synchronous condition at each altitude
  /// (sun_synchronous_inclination_deg), or the base scenario's (`[grid] inclination = "base"`).
  bool sun_synchronous = true;
  std::vector<std::string> start_utc;
  std::vector<SourcePosition> start_utc_pos;  ///< where each start date is written
  std::vector<std::string> laws;
  std::vector<SweepModel> models;
  std::string reference;  ///< label of the reference model (the baseline of a differences report)
  ConfigNode propagation_overrides = ConfigNode::table();
  SweepReportKind report = SweepReportKind::kRelativeError;
  bool paper_figures = false;  ///< [report] paper_figures: the paper's maxima beside the table
  std::string set_beside;      ///< [report] beside: label whose change each row is set beside
};

/// The inclination (deg) of a circular orbit of altitude h above R = 6378.1363 km whose node
/// precesses with the mean Sun (360° per 365.2422 days) under J2 = 1.08263e-3:
/// cos i = −(2/3) Ω̇ a^{7/2} / (J2 R² √μ). Throws when no such orbit exists (|cos i| > 1).
double sun_synchronous_inclination_deg(double altitude_km);

/// Reads and checks a sweep file, writing nothing: ConfigError (file:line: key = value: rule) for
/// a name that is no folder name, duplicate grid values (LTAN, start date, law, model label),
/// labels or laws outside [A-Za-z0-9._-]+, bad start dates, a base scenario that already holds a
/// PRP model, and for any case of the grid whose scenario does not load.
SweepSpec load_sweep(const std::filesystem::path& file);

/// One propagation of the grid.
struct SweepCase {
  /// "ltan=06.004|start=2023-01-15T00:00:00|law=orbit-raising|model=optical", preceded by
  /// "alt=715|" when the grid has an altitude axis. The LTAN and the altitude are the shortest
  /// decimals that read back as the same double (hours padded to two digits), so two distinct
  /// values never share an id.
  std::string id;
  double ltan_h = 0;
  bool has_altitude = false;  ///< the grid has an altitude axis
  double altitude_km = 0;     ///< its value (when has_altitude)
  std::string start_utc, law, model;
};
std::vector<SweepCase> expand_cases(const SweepSpec& spec);

/// The shortest fixed-point decimal that reads back as exactly `v` ("6", "6.004", "0.1").
std::string exact_decimal(double v);

/// What one finished case contributes (one line of cases.jsonl).
struct CaseResult {
  SweepCase c;
  std::string status;
  double initial_altitude_km = 0, final_altitude_km = 0;  ///< a − R (semi-major-axis altitude)
  double initial_inclination_deg = 0, final_inclination_deg = 0;
  long long steps = 0, evaluations = 0;
  double run_time_s = 0;
  std::string message;  ///< why a case did not complete (empty, and not logged, when it did)
};

/// Paper Eq. 32: |ϖ_ref,f − ϖ_model,f| / |ϖ_ref,f − ϖ_0|. NaN when the reference did not move.
double relative_error(double reference_final, double model_final, double initial);

/// The median: the middle value of an odd count, the mean of the middle two of an even count;
/// NaN when empty.
double median(std::vector<double> values);

/// The quantity the law's metric uses: "altitude" (orbit-raising, a − R in km) or
/// "inclination" (inclination-change, deg); other laws: altitude.
std::string metric_for_law(const std::string& law);

/// One line of cases.jsonl (no newline) and back. The line is also what a remote worker sends
/// to the coordinator (apps/sailprop-mpi), so both record the very same text.
std::string case_json_line(const CaseResult& r);
CaseResult parse_case_line(const std::string& line);  ///< throws on a malformed line

/// Identifies a sweep's definition (its name, grid, the sweep and base-scenario texts, the case
/// id format): a results directory, or a remote rank, with another fingerprint belongs to a
/// different sweep.
std::string spec_fingerprint(const SweepSpec& spec);

/// The results of DIR/cases.jsonl for the cases of a grid.
struct CaseLog {
  std::vector<std::optional<CaseResult>> results;  ///< per case of the grid (same order); the last line wins
  std::size_t done = 0;                            ///< cases with a result
  std::size_t foreign_lines = 0;                   ///< valid lines whose id is not in the grid (ignored)
  std::size_t duplicate_lines = 0;                 ///< lines of a case already read (the later one is kept)
  std::size_t unreadable_lines = 0;                ///< malformed lines (a cut last line; ignored)
};
CaseLog read_case_log(const std::filesystem::path& dir, const std::vector<SweepCase>& cases);

/// A results directory made ready to run into, and what is left to run in it.
struct SweepPlan {
  std::vector<SweepCase> cases;       ///< expand_cases(spec): the index space every rank shares
  std::size_t done_before = 0;        ///< distinct cases of the grid already in cases.jsonl
  std::size_t foreign_lines = 0;      ///< lines of cases.jsonl not in the grid (kept, ignored)
  std::vector<std::size_t> todo;      ///< indices into `cases` not yet done: grid point by grid point, reference first
  std::shared_ptr<io::DirLock> lock;  ///< held on DIR for the life of the sweep
};

/// Creates DIR and locks it (io::DirLock: a second sweep into DIR fails at once, naming it);
/// refuses it if it holds results and !resume, or results of another sweep; writes sweep.json,
/// rewrites cases.jsonl without duplicate or cut lines and lists the cases to run. Call it only
/// after load_sweep() and composing the models succeeded: it is the first thing that writes.
SweepPlan prepare_sweep_dir(const SweepSpec& spec, const std::filesystem::path& dir, bool resume);

/// Runs single cases of a sweep. The models are composed once per law × model and shared by
/// every thread calling run() (force models are const and thread-safe): the gridded model loads
/// its twelve monthly maps once per process, not once per case.
class CaseRunner {
 public:
  CaseRunner(const SweepSpec& spec, const PluginRegistry& registry, std::shared_ptr<spdlog::logger> log,
             std::vector<std::filesystem::path> data_dirs);
  /// Composes every law × model the given cases need now, so a bad model table fails before
  /// any case runs (otherwise run() composes on first use). Errors name the sweep case.
  void compose_for(const std::vector<SweepCase>& cases);
  /// Propagates one case; std::nullopt when `stop` interrupted it (nothing to record). Throws
  /// when the case cannot be set up (scenario or model error).
  std::optional<CaseResult> run(const SweepCase& c, const std::atomic<bool>* stop);

 private:
  ComposedModels& models_for(const SweepCase& c);
  const SweepSpec& spec_;
  const PluginRegistry& registry_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<std::filesystem::path> data_dirs_;
  std::mutex mu_;
  std::map<std::string, ComposedModels> composed_;  ///< "law|model"; map nodes never move
};

/// Progress lines on stderr: a bar on a terminal, a line every 10 s otherwise. Thread-safe.
class SweepProgress {
 public:
  SweepProgress(bool on, std::size_t total, std::size_t done_before);
  ~SweepProgress();
  void finished(std::size_t done_now);

 private:
  using Clock = std::chrono::steady_clock;
  bool on_, tty_;
  std::size_t total_, before_;
  Clock::time_point start_, last_{};
  std::mutex mu_;
  bool drawn_ = false;
};

/// The recording side of a run, in one process: appends every finished case to DIR/cases.jsonl
/// (fsync'ed before record() returns, so it survives a kill at any later moment), counts the
/// failures and draws the progress. Thread-safe.
class SweepRecorder {
 public:
  SweepRecorder(const std::filesystem::path& dir, const SweepPlan& plan, bool progress);
  ~SweepRecorder();
  SweepRecorder(const SweepRecorder&) = delete;
  SweepRecorder& operator=(const SweepRecorder&) = delete;
  /// A finished case (any status: a diverged case is a result too); returns it parsed.
  CaseResult record(const std::string& json_line);
  /// A case that could not run (an exception): not logged, so --resume tries it again; the
  /// reports list it with status "error" and `what`.
  void failed(const std::string& case_id, const std::string& what);
  std::size_t done_now() const;
  std::size_t failures() const;
  std::string first_error() const;
  std::map<std::string, std::string> errors() const;  ///< case id → message, of failed()

 private:
  int fd_ = -1;
  SweepProgress progress_;
  mutable std::mutex mu_;
  std::size_t done_now_ = 0, failed_ = 0;
  std::string first_error_;
  std::map<std::string, std::string> errors_;
};

/// Worker threads are at most this many per hardware thread, and at most kMaxSweepJobs.
constexpr unsigned kSweepJobsPerCore = 4;
constexpr unsigned kMaxSweepJobs = 256;
/// The worker threads a sweep starts for `jobs` (>= 1) and `cases` to run: at most the cases, at
/// most kSweepJobsPerCore × std::thread::hardware_concurrency(), at most kMaxSweepJobs, at least 1.
unsigned sweep_worker_count(int jobs, std::size_t cases);

/// Starts up to `wanted` threads running `body`, stopping at the first one the system refuses
/// (a sweep then runs on fewer rather than not at all); `error` gets that refusal's message.
std::vector<std::thread> start_sweep_threads(unsigned wanted, const std::function<void()>& body, std::string& error);

struct SweepOptions {
  std::filesystem::path output_dir;
  int jobs = 1;  ///< >= 1 (run_sweep throws otherwise); bounded by sweep_worker_count()
  bool resume = false;
  bool progress = true;
  const std::atomic<bool>* stop = nullptr;
  std::vector<std::filesystem::path> data_dirs;
};

struct SweepOutcome {
  std::size_t total = 0, done_before = 0, done_now = 0, failed = 0;
  bool interrupted = false;
  double wall_time_s = 0;
  std::map<std::string, std::string> errors;  ///< cases that could not run now: id → message
  std::shared_ptr<io::DirLock> lock;          ///< the folder's lock, held until the reports are written
};

/// Composes every model, then locks and prepares DIR (nothing is written before), runs every
/// case not yet in DIR/cases.jsonl on a pool of workers (each finished case is appended and
/// fsync'ed as it ends) and returns; finish_sweep() then writes the reports. The returned outcome
/// holds the folder's lock: keep it until finish_sweep() has returned.
SweepOutcome run_sweep(const SweepSpec& spec, const PluginRegistry& registry,
                       const std::shared_ptr<spdlog::logger>& log, const SweepOptions& options);

/// Counts of a report: every case of the grid is completed, failed (a logged status other than
/// "completed", or an error now) or missing (no result).
struct SweepCounts {
  std::size_t total = 0, completed = 0, failed = 0, missing = 0;
};

/// Rebuilds cases.csv (every case of the grid, failed and missing ones with status and message),
/// errors.csv, summary.json and plots from the log; returns the printed table of maxima/minima
/// beside the paper's figures, with the failed and missing cases noted.
std::string write_sweep_reports(const SweepSpec& spec, const std::filesystem::path& dir, const CaseLog& log,
                                const std::map<std::string, std::string>& errors, double wall_time_s,
                                SweepCounts* counts = nullptr);

/// The end of a sweep run, whichever engine ran it (threads or MPI ranks): prints the counts to
/// `out`; unless interrupted, writes the reports from DIR/cases.jsonl and prints the table.
/// Returns the exit status: 0, 3 when any case failed or is missing, 130 when interrupted.
int finish_sweep(const SweepSpec& spec, const std::filesystem::path& dir, const SweepOutcome& outcome, std::FILE* out);

/// The outcome of a sweep run as a record (what the Python module's sweep() returns, with the
/// table): "name", "reference", "total", "done_before", "done_now", "failed", "interrupted",
/// "wall_time_s".
nlohmann::json sweep_outcome_json(const SweepSpec& spec, const SweepOutcome& outcome);

}  // namespace sailforce::host
