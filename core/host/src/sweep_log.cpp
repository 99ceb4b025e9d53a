// The durable side of a sweep: cases.jsonl (one JSON line per finished case, appended and
// fsync'ed), reading it back against the grid, and the results directory (lock, fingerprint).
#include "sweep_internal.hpp"

#include <sailforce/io/files.hpp>
#include <sailforce/io/names.hpp>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace sailforce::host {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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
  if (r.c.has_altitude) j["altitude_km"] = r.c.altitude_km;  // informative: read back from the grid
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

/// A log is at most this large (a 10 000-LTAN grid of every law and model stays far below).
constexpr std::size_t kMaxLogBytes = std::size_t{1} << 30;

/// Reads DIR/cases.jsonl against the grid; the text of foreign lines goes to `foreign` if given.
CaseLog scan_log(const fs::path& dir, const std::vector<SweepCase>& cases, std::vector<std::string>* foreign) {
  CaseLog log;
  log.results.resize(cases.size());
  const fs::path file = dir / "cases.jsonl";
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return log;
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < cases.size(); ++i) index.emplace(cases[i].id, i);
  std::istringstream in(io::read_regular_file(file, kMaxLogBytes, "sweep log"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    CaseResult r;
    try {
      r = parse_case_line(line);
    } catch (const std::exception&) {
      ++log.unreadable_lines;  // a line cut by a kill mid-write: that case is simply run again
      continue;
    }
    const auto it = index.find(r.c.id);
    if (it == index.end()) {
      ++log.foreign_lines;
      if (foreign) foreign->push_back(line);
      continue;
    }
    r.c = cases[it->second];  // the grid's own values, whatever the line says besides the id
    auto& slot = log.results[it->second];
    if (slot)
      ++log.duplicate_lines;
    else
      ++log.done;
    slot = std::move(r);  // the last line of a case wins
  }
  return log;
}

}  // namespace

std::string case_json_line(const CaseResult& r) { return case_json(r).dump(); }

CaseResult parse_case_line(const std::string& line) { return case_from_json(json::parse(line)); }

std::string spec_fingerprint(const SweepSpec& spec) {
  // "ids-2": case ids with the exact LTAN (results of older versions keyed LTANs by the minute).
  std::string s = "ids-2|";
  s += spec.name;
  s += '|';
  s += std::to_string(expand_cases(spec).size());
  for (const auto& m : spec.models) s += "|" + m.label;
  for (const auto& l : spec.laws) s += "|" + l;
  for (double h : spec.altitude_km) s += "|alt=" + exact_decimal(h);
  // Both files were validated when the spec was loaded; read them again as bounded regular files
  // (one swapped for a FIFO since then must not hang the sweep).
  const std::string text = io::read_regular_file(spec.file, io::kMaxTextFileBytes, "sweep") +
                           io::read_regular_file(spec.base_scenario, io::kMaxTextFileBytes, "base scenario");
  s += '|';  // not "|" + std::to_string(…): GCC 12 warns falsely (-Wrestrict) on that operator+
  s += std::to_string(std::hash<std::string>{}(text));
  return s;
}

CaseLog read_case_log(const fs::path& dir, const std::vector<SweepCase>& cases) {
  return scan_log(dir, cases, nullptr);
}

SweepPlan prepare_sweep_dir(const SweepSpec& spec, const fs::path& dir, bool resume) {
  fs::create_directories(dir);
  SweepPlan plan;
  plan.lock = std::make_shared<io::DirLock>(dir);  // before anything in DIR is read or written
  const std::string fingerprint = spec_fingerprint(spec);
  const fs::path marker = dir / "sweep.json";
  const std::string where = io::clip_for_message(dir.string());
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir / "cases.jsonl", ec)) || fs::exists(fs::symlink_status(marker, ec))) {
    if (!resume)
      throw std::runtime_error(where +
                               " already holds sweep results; use --resume to complete them or "
                               "choose another --output");
    json m;
    try {
      m = json::parse(io::read_regular_file(marker, io::kMaxTextFileBytes, "sweep marker"));
    } catch (const std::exception&) {
    }
    if (!m.is_object() || m.value("fingerprint", "") != fingerprint)
      throw std::runtime_error(where +
                               " holds results of another sweep (or the sweep or its base scenario "
                               "changed, or an older sailprop wrote them); refusing to mix them");
  }
  io::write_file_atomic(marker, json{{"sweep", spec.name}, {"fingerprint", fingerprint}}.dump(2) + "\n");

  plan.cases = expand_cases(spec);
  std::vector<std::string> foreign;
  const CaseLog log = scan_log(dir, plan.cases, &foreign);
  plan.done_before = log.done;
  plan.foreign_lines = log.foreign_lines;
  // Rewrite the log without duplicate or cut lines, so appends start on a clean line. Lines of
  // cases not in the grid are kept as they were (they are not ours to delete) and ignored.
  {
    std::string text;
    for (const auto& r : log.results)
      if (r) text += case_json_line(*r) + "\n";
    for (const auto& line : foreign) text += line + "\n";
    io::write_file_atomic(dir / "cases.jsonl", text);
  }
  for (std::size_t i = 0; i < plan.cases.size(); ++i)
    if (!log.results[i]) plan.todo.push_back(i);
  // Grid point by grid point (expand_cases is label-major: case i is grid point i % per_label of
  // label i / per_label), each point's labels together, the reference first (usually the
  // gridded model, the dearest): the rate of the first minutes, and so the ETA, is the whole
  // grid's, and a worker's last case is at most one reference case.
  const std::size_t per_label = plan.cases.size() / std::max<std::size_t>(1, spec.models.size());
  const auto key = [&](std::size_t i) {
    const std::size_t label = plan.cases[i].model == spec.reference ? 0 : 1 + i / per_label;
    return std::pair<std::size_t, std::size_t>(i % per_label, label);
  };
  std::sort(plan.todo.begin(), plan.todo.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return plan;
}

SweepRecorder::SweepRecorder(const fs::path& dir, const SweepPlan& plan, bool progress)
    : progress_(progress, plan.cases.size(), plan.done_before) {
  const fs::path file = dir / "cases.jsonl";
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw std::runtime_error(file.string() + ": cannot open for appending: " + std::strerror(errno));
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
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(std::string("cases.jsonl: write failed: ") + std::strerror(errno));
    off += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw std::runtime_error(std::string("cases.jsonl: fsync failed: ") + std::strerror(errno));
  if (r.status != "completed") {
    ++failed_;
    if (first_error_.empty()) first_error_ = r.c.id + ": " + r.status + ": " + r.message;
  }
  progress_.finished(++done_now_);
  return r;
}

void SweepRecorder::failed(const std::string& case_id, const std::string& what) {
  std::lock_guard<std::mutex> lock(mu_);
  ++failed_;
  errors_[case_id] = what;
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

std::map<std::string, std::string> SweepRecorder::errors() const {
  std::lock_guard<std::mutex> lock(mu_);
  return errors_;
}

}  // namespace sailforce::host
