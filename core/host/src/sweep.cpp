#include <sailforce/host/sweep.hpp>

#include <sailforce/constants.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/toml_reader.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace sailforce::host {
namespace fs = std::filesystem;
using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Spec

namespace {

std::vector<double> read_ltans(const ConfigView& grid) {
  const ConfigNode* n = grid.node()->find("ltan_h");
  if (!n) grid.fail("ltan_h", "missing: an array of hours, or {start, step, count}");
  std::vector<double> out;
  if (n->kind() == ConfigNode::Kind::kTable) {
    const ConfigView t = grid.child("ltan_h");
    t.allow_only({"start", "step", "count"});
    const double start = t.number("start"), step = t.number("step");
    const long long count = t.integer("count");
    t.require(count > 0 && count <= 10000, "count", "must be in [1, 10000]");
    t.require(step > 0.0, "step", "must be > 0");
    for (long long i = 0; i < count; ++i) out.push_back(start + i * step);
  } else {
    out = grid.numbers("ltan_h");
  }
  for (double l : out) grid.require(l >= 0.0 && l < 24.0, "ltan_h", "every LTAN must be in [0, 24) hours");
  grid.require(!out.empty(), "ltan_h", "must not be empty");
  return out;
}

std::vector<std::string> read_strings(const ConfigView& t, std::string_view key) {
  const ConfigNode* n = t.node()->find(key);
  if (!n) t.fail(key, "missing: an array of strings");
  if (n->kind() != ConfigNode::Kind::kArray) t.fail(key, "must be an array of strings");
  std::vector<std::string> out;
  for (const auto& item : n->items()) {
    if (item.kind() != ConfigNode::Kind::kString) t.fail(key, "must be an array of strings");
    out.push_back(item.as_string());
  }
  if (out.empty()) t.fail(key, "must not be empty");
  std::set<std::string> unique(out.begin(), out.end());
  if (unique.size() != out.size()) t.fail(key, "contains duplicates");
  return out;
}

std::string ltan_label(double h) {
  const int minutes = static_cast<int>(std::lround(h * 60.0));
  return fmt::format("{:02d}.{:02d}", minutes / 60, minutes % 60);
}

}  // namespace

SweepSpec load_sweep(const fs::path& file) {
  SweepSpec spec;
  spec.file = file;
  ConfigNode root = read_toml_file(file);
  const ConfigView top(&root, "");
  top.allow_only({"name", "description", "base_scenario", "reference", "grid", "models", "propagation"});
  spec.name = top.text_or("name", file.stem().string());
  const fs::path base = top.text("base_scenario");
  spec.base_scenario = base.is_absolute() ? base : file.parent_path() / base;
  try {
    spec.base_root = read_toml_file(spec.base_scenario);
  } catch (const ConfigError& e) {
    top.fail("base_scenario", e.what());
  }
  const ConfigView grid = top.child("grid");
  if (!grid.valid()) top.fail("grid", "missing table [grid] with ltan_h, start_utc, laws");
  grid.allow_only({"ltan_h", "start_utc", "laws"});
  spec.ltan_h = read_ltans(grid);
  spec.start_utc = read_strings(grid, "start_utc");
  spec.laws = read_strings(grid, "laws");
  const ConfigView models = top.child("models");
  if (!models.valid() || models.keys().empty())
    top.fail("models", "missing: one [models.<label>] table per PRP model (an empty table: PRP neglected)");
  for (const auto& [label, node] : models.node()->entries()) {
    const ConfigView m = models.child(label);
    SweepModel sm;
    sm.label = label;
    sm.has_force = m.has("model");
    if (sm.has_force) {
      (void)m.text("model");
      sm.force = node;
    }
    spec.models.push_back(std::move(sm));
  }
  spec.reference = top.text_or("reference", spec.models.front().label);
  bool found = false;
  for (const auto& m : spec.models) found = found || m.label == spec.reference;
  if (!found) top.fail("reference", "must name one of the [models.<label>] tables");
  if (const ConfigView p = top.child("propagation"); p.valid()) spec.propagation_overrides = *p.node();
  // Validate one case now, so a bad base scenario or override fails before anything runs.
  return spec;
}

std::vector<SweepCase> expand_cases(const SweepSpec& spec) {
  std::vector<SweepCase> out;
  for (const auto& m : spec.models)
    for (const auto& law : spec.laws)
      for (const auto& start : spec.start_utc)
        for (double l : spec.ltan_h) {
          SweepCase c;
          c.ltan_h = l;
          c.start_utc = start;
          c.law = law;
          c.model = m.label;
          c.id = "ltan=" + ltan_label(l) + "|start=" + start + "|law=" + law + "|model=" + m.label;
          out.push_back(std::move(c));
        }
  return out;
}

double relative_error(double reference_final, double model_final, double initial) {
  const double den = std::abs(reference_final - initial);
  if (den == 0.0) return std::nan("");
  return std::abs(reference_final - model_final) / den;
}

std::string metric_for_law(const std::string& law) {
  return law == "inclination-change" ? "inclination" : "altitude";
}

// ---------------------------------------------------------------------------------------------
// Case trees

namespace {

ConfigNode case_tree(const SweepSpec& spec, const SweepCase& c) {
  ConfigNode root = spec.base_root;
  root.set("name", ConfigNode::string(spec.name));
  ConfigNode epoch = ConfigNode::table();
  epoch.set("utc", ConfigNode::string(c.start_utc));
  root.set("epoch", epoch);
  if (ConfigNode* orbit = root.find("orbit")) {
    ConfigNode o = ConfigNode::table(orbit->position());
    for (const auto& [k, v] : orbit->entries())
      if (k != "raan_deg" && k != "ltan_h") o.set(k, v);
    o.set("ltan_h", ConfigNode::number(c.ltan_h));
    *orbit = o;
  }
  if (ConfigNode* att = root.find("attitude")) {
    att->set("law", ConfigNode::string(c.law));
    // Keys of another law (e.g. `direction`) would be rejected by this one.
    if (c.law != "inclination-change" && att->find("direction")) {
      ConfigNode a = ConfigNode::table(att->position());
      for (const auto& [k, v] : att->entries())
        if (k != "direction") a.set(k, v);
      *att = a;
    }
  }
  for (const auto& m : spec.models)
    if (m.label == c.model && m.has_force) {
      ConfigNode* forces = root.find("forces");
      if (forces) forces->push_back(m.force);
    }
  if (ConfigNode* prop = root.find("propagation"))
    for (const auto& [k, v] : spec.propagation_overrides.entries()) prop->set(k, v);
  ConfigNode out = ConfigNode::table();
  out.set("csv", ConfigNode::boolean(false));
  out.set("oem", ConfigNode::boolean(false));
  root.set("output", out);
  return root;
}

json case_json(const CaseResult& r) {
  json j = {{"id", r.c.id},
            {"ltan_h", r.c.ltan_h},
            {"start_utc", r.c.start_utc},
            {"law", r.c.law},
            {"model", r.c.model},
            {"status", r.status},
            {"initial_altitude_km", r.initial_altitude_km},
            {"final_altitude_km", r.final_altitude_km},
            {"initial_inclination_deg", r.initial_inclination_deg},
            {"final_inclination_deg", r.final_inclination_deg},
            {"steps", r.steps},
            {"evaluations", r.evaluations},
            {"run_time_s", r.run_time_s}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

CaseResult case_from_json(const json& j) {
  CaseResult r;
  r.c.id = j.at("id");
  r.c.ltan_h = j.at("ltan_h");
  r.c.start_utc = j.at("start_utc");
  r.c.law = j.at("law");
  r.c.model = j.at("model");
  r.status = j.at("status");
  r.initial_altitude_km = j.at("initial_altitude_km");
  r.final_altitude_km = j.at("final_altitude_km");
  r.initial_inclination_deg = j.at("initial_inclination_deg");
  r.final_inclination_deg = j.at("final_inclination_deg");
  r.steps = j.at("steps");
  r.evaluations = j.at("evaluations");
  r.run_time_s = j.at("run_time_s");
  r.message = j.value("message", "");
  return r;
}

}  // namespace

std::string case_json_line(const CaseResult& r) { return case_json(r).dump(); }

CaseResult parse_case_line(const std::string& line) { return case_from_json(json::parse(line)); }

std::string spec_fingerprint(const SweepSpec& spec) {
  std::string s = spec.name + "|" + std::to_string(expand_cases(spec).size());
  for (const auto& m : spec.models) s += "|" + m.label;
  for (const auto& l : spec.laws) s += "|" + l;
  std::ifstream a(spec.file), b(spec.base_scenario);
  std::stringstream buf;
  buf << a.rdbuf() << b.rdbuf();
  s += "|" + std::to_string(std::hash<std::string>{}(buf.str()));
  return s;
}

std::vector<CaseResult> read_case_results(const fs::path& dir) {
  std::vector<CaseResult> out;
  std::ifstream in(dir / "cases.jsonl");
  std::string line;
  std::set<std::string> seen;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      CaseResult r = parse_case_line(line);
      if (seen.insert(r.c.id).second) out.push_back(std::move(r));
    } catch (const std::exception&) {
      // A line cut by a kill mid-write: that case is simply run again.
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Running

SweepPlan prepare_sweep_dir(const SweepSpec& spec, const fs::path& dir, bool resume) {
  fs::create_directories(dir);
  const std::string fingerprint = spec_fingerprint(spec);
  const fs::path marker = dir / "sweep.json";
  if (fs::exists(dir / "cases.jsonl") || fs::exists(marker)) {
    if (!resume)
      throw std::runtime_error(dir.string() + " already holds sweep results; use --resume to complete them or "
                                              "choose another --output");
    std::ifstream in(marker);
    json m;
    try {
      in >> m;
    } catch (const std::exception&) {
    }
    if (m.value("fingerprint", "") != fingerprint)
      throw std::runtime_error(dir.string() + " holds results of another sweep (or the sweep or its base scenario "
                                              "changed); refusing to mix them");
  }
  write_file_atomic(marker, json{{"sweep", spec.name}, {"fingerprint", fingerprint}}.dump(2) + "\n");

  SweepPlan plan;
  plan.cases = expand_cases(spec);
  const std::vector<CaseResult> results = read_case_results(dir);
  std::set<std::string> done_ids;
  for (const auto& r : results) done_ids.insert(r.c.id);
  plan.done_before = done_ids.size();
  // Rewrite the log without duplicate or cut lines, so appends start on a clean line.
  {
    std::string text;
    for (const auto& r : results) text += case_json_line(r) + "\n";
    write_file_atomic(dir / "cases.jsonl", text);
  }
  for (std::size_t i = 0; i < plan.cases.size(); ++i)
    if (!done_ids.count(plan.cases[i].id)) plan.todo.push_back(i);
  // Expensive models first (the reference is usually the gridded model): better load balance.
  std::stable_partition(plan.todo.begin(), plan.todo.end(),
                        [&](std::size_t i) { return plan.cases[i].model == spec.reference; });
  return plan;
}

CaseRunner::CaseRunner(const SweepSpec& spec, const PluginRegistry& registry, std::shared_ptr<spdlog::logger> log,
                       std::vector<fs::path> data_dirs)
    : spec_(spec), registry_(registry), log_(std::move(log)), data_dirs_(std::move(data_dirs)) {}

ComposedModels& CaseRunner::models_for(const SweepCase& c) {
  const std::string key = c.law + "|" + c.model;
  // Composing under the lock: two threads needing the same model compose it once.
  std::lock_guard<std::mutex> lock(mu_);
  auto it = composed_.find(key);
  if (it == composed_.end()) {
    const Scenario sc = scenario_from_tree(case_tree(spec_, c), spec_.base_scenario);
    it = composed_.emplace(key, compose(sc, registry_, log_, data_dirs_)).first;
  }
  return it->second;
}

void CaseRunner::compose_for(const std::vector<SweepCase>& cases) {
  for (const auto& c : cases) (void)models_for(c);
}

std::optional<CaseResult> CaseRunner::run(const SweepCase& c, const std::atomic<bool>* stop) {
  const Scenario sc = scenario_from_tree(case_tree(spec_, c), spec_.base_scenario);
  ComposedModels& models = models_for(c);
  RunOptions ro;
  ro.write_files = false;
  ro.stop = stop;
  const RunOutcome r = run_scenario(sc, models, {}, ro);
  if (r.result.status == "interrupted") return std::nullopt;  // in flight when stopped: not recorded
  CaseResult cr;
  cr.c = c;
  cr.status = r.result.status;
  cr.initial_altitude_km = r.summary["initial"]["semi_major_axis_km"].get<double>() - kEarthRadius_m / 1e3;
  cr.final_altitude_km = r.summary["final"]["semi_major_axis_km"].get<double>() - kEarthRadius_m / 1e3;
  cr.initial_inclination_deg = r.summary["initial"]["inclination_deg"];
  cr.final_inclination_deg = r.summary["final"]["inclination_deg"];
  cr.steps = r.result.steps;
  cr.evaluations = r.result.evaluations;
  cr.run_time_s = r.result.wall_time_s;
  if (cr.status != "completed") cr.message = r.result.message;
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

SweepRecorder::SweepRecorder(const fs::path& dir, const SweepPlan& plan, bool progress)
    : progress_(progress, plan.cases.size(), plan.done_before) {
  const fs::path file = dir / "cases.jsonl";
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(file.string() + ": cannot open for appending");
}

SweepRecorder::~SweepRecorder() {
  if (fd_ >= 0) ::close(fd_);
}

CaseResult SweepRecorder::record(const std::string& json_line) {
  CaseResult r = parse_case_line(json_line);  // a malformed line (from a remote rank) never reaches the log
  std::lock_guard<std::mutex> lock(mu_);
  const std::string text = json_line + "\n";
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + off, text.size() - off);
    if (n < 0) throw std::runtime_error("cases.jsonl: write failed");
    off += static_cast<std::size_t>(n);
  }
  ::fsync(fd_);
  if (r.status != "completed") {
    ++failed_;
    if (first_error_.empty()) first_error_ = r.c.id + ": " + r.status + ": " + r.message;
  }
  progress_.finished(++done_now_);
  return r;
}

void SweepRecorder::failed(const std::string& what) {
  std::lock_guard<std::mutex> lock(mu_);
  ++failed_;
  if (first_error_.empty()) first_error_ = what;
}

std::size_t SweepRecorder::done_now() const {
  std::lock_guard<std::mutex> lock(mu_);
  return done_now_;
}

std::size_t SweepRecorder::failures() const {
  std::lock_guard<std::mutex> lock(mu_);
  return failed_;
}

std::string SweepRecorder::first_error() const {
  std::lock_guard<std::mutex> lock(mu_);
  return first_error_;
}

SweepOutcome run_sweep(const SweepSpec& spec, const PluginRegistry& registry, const std::shared_ptr<spdlog::logger>& log,
                       const SweepOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const SweepPlan plan = prepare_sweep_dir(spec, opt.output_dir, opt.resume);
  SweepOutcome outcome;
  outcome.total = plan.cases.size();
  outcome.done_before = plan.done_before;

  CaseRunner runner(spec, registry, log, opt.data_dirs);
  {
    std::vector<SweepCase> todo;
    for (std::size_t i : plan.todo) todo.push_back(plan.cases[i]);
    runner.compose_for(todo);
  }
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
        recorder.failed(c.id + ": " + e.what());
      }
    }
  };
  const int jobs = std::max(1, opt.jobs);
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  outcome.done_now = recorder.done_now();
  outcome.failed = recorder.failures();
  outcome.interrupted = opt.stop && opt.stop->load();
  if (const std::string e = recorder.first_error(); !e.empty() && log) log->error("first failed case: {}", e);
  outcome.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return outcome;
}

// ---------------------------------------------------------------------------------------------
// Reports

namespace {

struct PaperFigure {
  const char* law;
  const char* model;
  const char* text;
};
// The paper's headline maxima of ε_rel (its §3, Fig. 3).
constexpr PaperFigure kPaper[] = {
    {"orbit-raising", "optical", "0.2-1.1 %"},  {"orbit-raising", "ideal", "<= 5 %"},
    {"orbit-raising", "none", "<= 12 %"},       {"inclination-change", "optical", "<= 3.4 %"},
    {"inclination-change", "ideal", "<= 19.2 %"}, {"inclination-change", "none", "<= 55 %"},
};

std::string paper_text(const std::string& law, const std::string& model) {
  for (const auto& p : kPaper)
    if (law == p.law && model == p.model) return p.text;
  return "-";
}

double quantity(const CaseResult& r, const std::string& metric, bool final_value) {
  if (metric == "inclination") return final_value ? r.final_inclination_deg : r.initial_inclination_deg;
  return final_value ? r.final_altitude_km : r.initial_altitude_km;
}

std::string plot_script(const SweepSpec& spec) {
  std::string gp;
  gp += "# ε_rel against LTAN: min-max band over the start dates, one panel per law (paper Fig. 3)\n";
  gp += "set datafile separator ','\n";
  gp += "set key outside right top\nset grid\nset xrange [0:24]\nset xtics 0,3,24\n";
  gp += "set xlabel 'LTAN (h)'\nset ylabel 'relative error (%)'\n";
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::string body;
  body += fmt::format("set multiplot layout {},1\n", spec.laws.size());
  for (const auto& law : spec.laws) {
    body += fmt::format("set title '{}: {} vs reference {}'\n", spec.name, law, spec.reference);
    std::string plot = "plot ";
    int k = 0;
    for (const auto& m : spec.models) {
      if (m.label == spec.reference) continue;
      const std::string file = fmt::format("band_{}_{}.csv", law, m.label);
      const char* col = colors[k++ % 6];
      plot += fmt::format("'{}' using 1:2:3 with filledcurves fc rgb '{}' fs transparent solid 0.3 notitle, ", file, col);
      plot += fmt::format("'{}' using 1:4 with lines lc rgb '{}' lw 2 title '{} (median)', ", file, col, m.label);
    }
    if (plot.size() > 5) plot.resize(plot.size() - 2);
    body += plot + "\n";
  }
  body += "unset multiplot\n";
  const double height = 360.0 * spec.laws.size();
  gp += fmt::format("set terminal svg size 900,{} dynamic enhanced font 'Helvetica,12'\nset output 'fig3.svg'\n", height);
  gp += body;
  gp += fmt::format("set terminal pngcairo size 900,{} enhanced font 'Helvetica,11'\nset output 'fig3.png'\n", height);
  gp += body;
  gp += "set output\n";
  return gp;
}

}  // namespace

std::string write_sweep_reports(const SweepSpec& spec, const fs::path& dir, const std::vector<CaseResult>& results_in,
                                double wall_time_s) {
  std::vector<CaseResult> results = results_in;
  std::sort(results.begin(), results.end(), [](const CaseResult& a, const CaseResult& b) { return a.c.id < b.c.id; });
  // cases.csv
  std::string csv =
      "case_id,ltan_h,start_utc,law,model,status,initial_altitude_km,final_altitude_km,altitude_change_km,"
      "initial_inclination_deg,final_inclination_deg,inclination_change_deg,steps,evaluations,run_time_s\n";
  for (const auto& r : results)
    csv += fmt::format("{},{:.4f},{},{},{},{},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f},{:.9e},{},{},{:.3f}\n", r.c.id,
                       r.c.ltan_h, r.c.start_utc, r.c.law, r.c.model, r.status, r.initial_altitude_km,
                       r.final_altitude_km, r.final_altitude_km - r.initial_altitude_km, r.initial_inclination_deg,
                       r.final_inclination_deg, r.final_inclination_deg - r.initial_inclination_deg, r.steps,
                       r.evaluations, r.run_time_s);
  write_file_atomic(dir / "cases.csv", csv);

  // errors.csv: every (LTAN, date, law) with a completed reference, every model.
  std::map<std::string, const CaseResult*> by_key;  // "ltan|start|law|model"
  for (const auto& r : results)
    if (r.status == "completed")
      by_key[fmt::format("{:.6f}|{}|{}|{}", r.c.ltan_h, r.c.start_utc, r.c.law, r.c.model)] = &r;
  std::string err = "ltan_h,start_utc,law,model,metric,initial,reference_final,model_final,eps_rel,eps_rel_percent\n";
  // law → model → ltan → list of eps
  std::map<std::string, std::map<std::string, std::map<double, std::vector<double>>>> eps;
  for (const auto& law : spec.laws) {
    const std::string metric = metric_for_law(law);
    for (const auto& start : spec.start_utc)
      for (double l : spec.ltan_h) {
        const auto ref = by_key.find(fmt::format("{:.6f}|{}|{}|{}", l, start, law, spec.reference));
        if (ref == by_key.end()) continue;
        for (const auto& m : spec.models) {
          const auto it = by_key.find(fmt::format("{:.6f}|{}|{}|{}", l, start, law, m.label));
          if (it == by_key.end()) continue;
          const double q0 = quantity(*ref->second, metric, false);
          const double qr = quantity(*ref->second, metric, true);
          const double qm = quantity(*it->second, metric, true);
          const double e = relative_error(qr, qm, q0);
          err += fmt::format("{:.4f},{},{},{},{},{:.9f},{:.9f},{:.9f},{:.9e},{:.6f}\n", l, start, law, m.label, metric,
                             q0, qr, qm, e, 100.0 * e);
          eps[law][m.label][l].push_back(100.0 * e);
        }
      }
  }
  write_file_atomic(dir / "errors.csv", err);

  // Bands per LTAN (min, max, median over dates) for the plots, and the summary.
  json summary;
  summary["sweep"] = spec.name;
  summary["reference_model"] = spec.reference;
  summary["cases_total"] = expand_cases(spec).size();
  summary["cases_done"] = results.size();
  std::size_t failed = 0;
  for (const auto& r : results) failed += r.status == "completed" ? 0 : 1;
  summary["cases_failed"] = failed;
  summary["wall_time_s"] = wall_time_s;
  std::string table = fmt::format("{:<20} {:<10} {:>12} {:>12} {:>12}   {}\n", "law", "model", "min eps %",
                                  "median %", "max eps %", "paper (max)");
  for (const auto& law : spec.laws) {
    for (const auto& m : spec.models) {
      std::vector<double> all;
      std::string band = "ltan_h,min_percent,max_percent,median_percent\n";
      for (const auto& [l, v] : eps[law][m.label]) {
        std::vector<double> s = v;
        std::sort(s.begin(), s.end());
        all.insert(all.end(), s.begin(), s.end());
        band += fmt::format("{:.4f},{:.6f},{:.6f},{:.6f}\n", l, s.front(), s.back(), s[s.size() / 2]);
      }
      if (m.label != spec.reference) write_file_atomic(dir / fmt::format("band_{}_{}.csv", law, m.label), band);
      std::sort(all.begin(), all.end());
      json jm;
      jm["n"] = all.size();
      if (!all.empty()) {
        jm["min_percent"] = all.front();
        jm["max_percent"] = all.back();
        jm["median_percent"] = all[all.size() / 2];
      }
      jm["paper_max"] = paper_text(law, m.label);
      // Per-case cost of this model.
      double t = 0;
      long long ev = 0;
      std::size_t n = 0;
      for (const auto& r : results)
        if (r.c.law == law && r.c.model == m.label) {
          t += r.run_time_s;
          ev += r.evaluations;
          ++n;
        }
      if (n) {
        jm["mean_run_time_s"] = t / n;
        jm["mean_evaluations"] = static_cast<double>(ev) / n;
      }
      summary["errors"][law][m.label] = jm;
      if (!all.empty())
        table += fmt::format("{:<20} {:<10} {:>12.4f} {:>12.4f} {:>12.4f}   {}\n", law, m.label, all.front(),
                             all[all.size() / 2], all.back(), paper_text(law, m.label));
    }
  }
  summary["table"] = table;
  write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  write_file_atomic(dir / "fig3.gp", plot_script(spec));
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot fig3.gp > gnuplot.log 2>&1";
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    if (std::system(cmd.c_str()) != 0) table += "(gnuplot failed: see gnuplot.log)\n";
  } else {
    table += "(gnuplot not installed: plots not drawn; fig3.gp and band_*.csv are written)\n";
  }
  return table;
}

int finish_sweep(const SweepSpec& spec, const fs::path& dir, const SweepOutcome& o, std::FILE* out) {
  const auto results = read_case_results(dir);
  std::fprintf(out, "%s: %zu of %zu cases done (%zu before, %zu now, %zu failed) in %.1f s\n", spec.name.c_str(),
               results.size(), o.total, o.done_before, o.done_now, o.failed, o.wall_time_s);
  if (o.interrupted) {
    std::fprintf(out, "interrupted: finished cases are saved; complete with --resume\n");
    return 130;
  }
  const std::string table = write_sweep_reports(spec, dir, results, o.wall_time_s);
  std::fprintf(out, "\nrelative error of each model against %s (Eq. 32), over all LTANs and dates:\n%s",
               spec.reference.c_str(), table.c_str());
  std::fprintf(out, "wrote %s/{cases.csv,errors.csv,summary.json,fig3.svg,fig3.png}\n", dir.string().c_str());
  return o.failed == 0 ? 0 : 3;
}

}  // namespace sailforce::host
