// Running a sweep in one process: the case runner (shared composed models), the progress line
// and the thread pool.
#include "sweep_internal.hpp"

#include <sailforce/constants.hpp>
#include <sailforce/host/scenario.hpp>

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace sailforce::host {
namespace fs = std::filesystem;

CaseRunner::CaseRunner(const SweepSpec& spec, const PluginRegistry& registry, std::shared_ptr<spdlog::logger> log,
                       std::vector<fs::path> data_dirs)
    : spec_(spec), registry_(registry), log_(std::move(log)), data_dirs_(std::move(data_dirs)) {}

ComposedModels& CaseRunner::models_for(const SweepCase& c) {
  const std::string key = c.law + "|" + c.model;
  // Composing under the lock: two threads needing the same model compose it once.
  std::lock_guard<std::mutex> lock(mu_);
  auto it = composed_.find(key);
  if (it == composed_.end()) {
    try {
      const Scenario sc = scenario_from_tree(detail::case_tree(spec_, c), spec_.base_scenario);
      it = composed_.emplace(key, compose(sc, registry_, log_, data_dirs_)).first;
    } catch (const ConfigError& e) {
      throw ConfigError(detail::case_context(spec_, c, e.what()));
    }
  }
  return it->second;
}

void CaseRunner::compose_for(const std::vector<SweepCase>& cases) {
  for (const auto& c : cases) (void)models_for(c);
}

std::optional<CaseResult> CaseRunner::run(const SweepCase& c, const std::atomic<bool>* stop) {
  Scenario sc = scenario_from_tree(detail::case_tree(spec_, c), spec_.base_scenario);
  sc.output.dependent = false;  // a case reads only the end state
  ComposedModels& models = models_for(c);
  RunOptions ro;
  ro.write_files = false;
  ro.keep_trajectory = false;
  ro.stop = stop;
  const RunResult r = run_scenario(sc, models, {}, ro);
  if (r.status == RunStatus::kInterrupted) return std::nullopt;  // in flight when stopped: not recorded
  CaseResult cr;
  cr.c = c;
  cr.status = std::string(to_string(r.status));
  cr.initial_altitude_km = r.initial.osculating.a_km - kEarthRadius_m / 1e3;
  cr.final_altitude_km = r.final.osculating.a_km - kEarthRadius_m / 1e3;
  cr.initial_inclination_deg = r.initial.osculating.i_deg;
  cr.final_inclination_deg = r.final.osculating.i_deg;
  cr.steps = r.steps;
  cr.evaluations = r.function_evaluations;
  cr.run_time_s = r.run_time_s;
  if (!r.completed()) cr.message = r.message;
  return cr;
}

SweepProgress::SweepProgress(bool on, std::size_t total, std::size_t before)
    : on_(on), tty_(::isatty(STDERR_FILENO)), total_(total), before_(before), start_(Clock::now()) {}

namespace {
std::string format_time(double s) {
  const long long t = static_cast<long long>(s);
  return fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}
}  // namespace

void SweepProgress::finished(std::size_t done_now) {
  if (!on_) return;
  std::lock_guard<std::mutex> lock(mu_);
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  const std::size_t done = before_ + done_now;
  if (since < (tty_ ? 0.2 : 10.0) && done < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = done_now / std::max(elapsed, 1e-9);
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  const double f = static_cast<double>(done) / total_;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(f * width);
    std::fprintf(stderr, "\r[%s%s] %zu/%zu cases  %.2f cases/s  ETA %s   ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done, total_, rate, format_time(eta).c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "sweep: %zu/%zu cases (%.1f %%), %.2f cases/s, ETA %s\n", done, total_, 100.0 * f, rate,
                 format_time(eta).c_str());
  }
  std::fflush(stderr);
}

SweepProgress::~SweepProgress() {
  if (drawn_) std::fprintf(stderr, "\n");
}

unsigned sweep_worker_count(int jobs, std::size_t cases) {
  if (jobs < 1) throw std::invalid_argument(fmt::format("sweep jobs = {}: must be at least 1", jobs));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::size_t n = static_cast<std::size_t>(jobs);
  n = std::min<std::size_t>(n, std::max<std::size_t>(1, cases));
  n = std::min<std::size_t>(n, std::size_t{kSweepJobsPerCore} * cores);
  n = std::min<std::size_t>(n, kMaxSweepJobs);
  return static_cast<unsigned>(std::max<std::size_t>(1, n));
}

std::vector<std::thread> start_sweep_threads(unsigned wanted, const std::function<void()>& body, std::string& error) {
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < wanted; ++k) {
    try {
      pool.emplace_back(body);
    } catch (const std::system_error& e) {
      error = e.what();
      break;
    }
  }
  return pool;
}

SweepOutcome run_sweep(const SweepSpec& spec, const PluginRegistry& registry,
                       const std::shared_ptr<spdlog::logger>& log, const SweepOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (opt.jobs < 1) throw std::invalid_argument(fmt::format("--jobs {}: must be at least 1", opt.jobs));
  // Every model of every law before the results directory is touched: a bad model table fails
  // here and leaves nothing behind.
  CaseRunner runner(spec, registry, log, opt.data_dirs);
  runner.compose_for(expand_cases(spec));
  const SweepPlan plan = prepare_sweep_dir(spec, opt.output_dir, opt.resume);
  if (plan.foreign_lines && log)
    log->warn("{}: {} line(s) of cases.jsonl name cases not in this sweep's grid: ignored", opt.output_dir.string(),
              plan.foreign_lines);
  SweepOutcome outcome;
  outcome.total = plan.cases.size();
  outcome.done_before = plan.done_before;
  outcome.lock = plan.lock;

  SweepRecorder recorder(opt.output_dir, plan, opt.progress);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    while (true) {
      if (opt.stop && opt.stop->load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= plan.todo.size()) return;
      const SweepCase& c = plan.cases[plan.todo[i]];
      try {
        const std::optional<CaseResult> r = runner.run(c, opt.stop);
        if (!r) return;
        recorder.record(case_json_line(*r));
      } catch (const std::exception& e) {
        recorder.failed(c.id, c.id + ": " + e.what());
      }
    }
  };
  const unsigned workers = sweep_worker_count(opt.jobs, plan.todo.size());
  if (log && workers < static_cast<unsigned>(opt.jobs))
    log->info("--jobs {}: running {} worker thread(s) (at most the {} case(s) to run, {} per hardware thread, {})",
              opt.jobs, workers, plan.todo.size(), kSweepJobsPerCore, kMaxSweepJobs);
  std::string start_error;
  std::vector<std::thread> pool = start_sweep_threads(workers, worker, start_error);
  if (pool.empty()) {
    throw std::runtime_error("cannot start a sweep worker thread: " + start_error +
                             "; finished cases are kept, rerun with --resume");
  }
  if (!start_error.empty() && log)
    log->warn("started {} of {} worker threads ({}); running with those", pool.size(), workers, start_error);
  for (auto& t : pool) t.join();
  outcome.done_now = recorder.done_now();
  outcome.failed = recorder.failures();
  outcome.errors = recorder.errors();
  outcome.interrupted = opt.stop && opt.stop->load();
  if (const std::string e = recorder.first_error(); !e.empty() && log) log->error("first failed case: {}", e);
  outcome.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return outcome;
}

}  // namespace sailforce::host
