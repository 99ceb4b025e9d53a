#include "engine.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <sailforce/astro/time.hpp>
#include <sailforce/host/sweep.hpp>
#include <thread>

namespace sailforce::python {
namespace py = pybind11;

std::string SearchDirs::key() const {
  std::string k;
  for (const auto& d : plugin_dirs) k += d.string() + '\n';
  return k;
}

std::shared_ptr<spdlog::logger> logger() {
  static const std::shared_ptr<spdlog::logger> log = [] {
    auto l = std::make_shared<spdlog::logger>("sailforce", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
    l->set_level(spdlog::level::warn);
    l->set_pattern("[%l] %n: %v");
    return l;
  }();
  return log;
}

void set_log_level(const std::string& level) {
  const auto l = spdlog::level::from_str(level);
  // from_str maps any unknown word to "off": refuse it instead of silencing
  // everything.
  if (l == spdlog::level::off && level != "off")
    throw py::value_error(
        "log level must be one of trace, debug, info, warn, "
        "error, critical, off");
  logger()->set_level(l);
}

std::shared_ptr<host::PluginRegistry> registry_for(const SearchDirs& dirs) {
  // Loaded once per search path: dlopen and the checks cost milliseconds per
  // file, and the libraries stay mapped anyway while any model made from them
  // lives.
  static std::map<std::string, std::shared_ptr<host::PluginRegistry>> cache;
  auto& reg = cache[dirs.key()];
  if (!reg) {
    reg = std::make_shared<host::PluginRegistry>();
    host::SearchPath sp;
    sp.dirs = dirs.plugin_dirs;
    reg->load(sp);
    for (const auto& e : reg->report())
      if (!e.ok()) logger()->warn("{}", e.message);
  }
  return reg;
}

std::shared_ptr<host::ComposedModels> composed_for(PyScenario& s, const SearchDirs& dirs) {
  auto& slot = s.composed[dirs.key()];
  if (!slot) {
    const auto reg = registry_for(dirs);
    py::gil_scoped_release nogil;  // composing may read maps; it touches no Python object
    slot = std::make_shared<host::ComposedModels>(host::compose(*s.sc, *reg, logger(), dirs.data_dirs));
  }
  return slot;
}

void run_interruptible(const std::function<void(const std::atomic<bool>& stop)>& work) {
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      work(stop);
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu);
    done = true;
    cv.notify_all();
  });
  bool interrupted = false;
  for (;;) {
    {
      py::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(mu);
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    // Signal handlers run only on the main thread; elsewhere this returns 0 and
    // the loop waits.
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;  // the Python error (KeyboardInterrupt) stays set
                           // until we raise it
      stop.store(true);
      break;
    }
  }
  {
    py::gil_scoped_release nogil;
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
}

namespace {

py::object json_to_python(const nlohmann::json& j) {
  // Through the text: the same shortest round-trip digits as summary.json, so
  // values compare equal.
  return py::module_::import("json").attr("loads")(j.dump());
}

py::array_t<double> column(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace

py::dict run(PyScenario& s, const fs::path& output_dir, bool write_files, const SearchDirs& dirs, bool progress) {
  const auto models = composed_for(s, dirs);
  const host::Scenario& sc = *s.sc;
  host::RunResult r;
  run_interruptible([&](const std::atomic<bool>& stop) {
    host::RunOptions opt;
    opt.write_files = write_files;
    opt.progress = progress;
    opt.stop = &stop;
    r = host::run_scenario(sc, *models, output_dir, opt);
  });

  // The columns of trajectory.csv, in its units, computed as its writer computes
  // them (no rounding).
  const std::size_t n = r.trajectory.size();
  static const char* kNames[] = {"x_km", "y_km",  "z_km",     "vx_km_s",  "vy_km_s", "vz_km_s",           "a_km",
                                 "e",    "i_deg", "raan_deg", "argp_deg", "ta_deg",  "radial_altitude_km"};
  std::vector<std::vector<double>> cols(std::size(kNames), std::vector<double>(n));
  std::vector<double> t_s(n);
  py::list epochs;
  for (std::size_t k = 0; k < n; ++k) {
    const host::State& x = r.trajectory[k].x;
    const host::StateReport rep = host::report_state(x);
    const double v[] = {x[0] / 1e3,
                        x[1] / 1e3,
                        x[2] / 1e3,
                        x[3] / 1e3,
                        x[4] / 1e3,
                        x[5] / 1e3,
                        rep.a_km,
                        rep.e,
                        rep.i_deg,
                        rep.raan_deg,
                        rep.argp_deg,
                        rep.ta_deg,
                        rep.radial_altitude_km};
    for (std::size_t c = 0; c < std::size(kNames); ++c) cols[c][k] = v[c];
    t_s[k] = r.trajectory[k].t_s;
    epochs.append(r.info.epoch_at(t_s[k]));
  }
  py::dict traj;
  traj["epoch_utc"] = epochs;
  traj["t_s"] = column(t_s);
  for (std::size_t c = 0; c < std::size(kNames); ++c) traj[kNames[c]] = column(cols[c]);

  // dependent.csv's and events.csv's columns, by their names; empty dicts when there are none.
  py::dict dependent;
  if (!r.dependent.columns.empty()) {
    py::list dep_epochs;
    for (const double t : r.dependent.t_s) dep_epochs.append(r.info.epoch_at(t));
    dependent["epoch_utc"] = dep_epochs;
    dependent["t_s"] = column(r.dependent.t_s);
    for (std::size_t c = 0; c < r.dependent.columns.size(); ++c) {
      std::vector<double> v(r.dependent.rows.size());
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = r.dependent.rows[k][c];
      dependent[py::str(r.dependent.columns[c])] = column(v);
    }
  }
  py::dict events;
  {
    py::list ev_epochs, kinds;
    std::vector<double> ev_t;
    for (const radiation::EclipseEvent& e : r.eclipse_events) {
      ev_epochs.append(r.info.epoch_at(e.t_s));
      ev_t.push_back(e.t_s);
      kinds.append(std::string(radiation::to_string(e.kind)));
    }
    events["epoch_utc"] = ev_epochs;
    events["t_s"] = column(ev_t);
    events["event"] = kinds;
  }

  py::dict out;
  out["status"] = std::string(host::to_string(r.status));
  out["message"] = r.message;
  out["summary"] = json_to_python(host::summary_json(r));
  out["trajectory"] = traj;
  out["dependent"] = dependent;
  out["events"] = events;
  return out;
}

py::dict sweep(const fs::path& sweep_file, const fs::path& output_dir, int jobs, bool resume, bool progress,
               const SearchDirs& dirs) {
  const host::SweepSpec spec = host::load_sweep(sweep_file);
  const auto reg = registry_for(dirs);
  host::SweepOutcome o;
  std::string table;
  run_interruptible([&](const std::atomic<bool>& stop) {
    host::SweepOptions opt;
    opt.output_dir = output_dir;
    opt.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    opt.resume = resume;
    opt.progress = progress;
    opt.stop = &stop;
    opt.data_dirs = dirs.data_dirs;
    o = host::run_sweep(spec, *reg, logger(), opt);
    // As `sailprop sweep` (finish_sweep) does, minus the printing: reports from
    // cases.jsonl.
    if (!o.interrupted)
      table = host::write_sweep_reports(spec, output_dir, host::read_case_log(output_dir, host::expand_cases(spec)),
                                        o.errors, o.wall_time_s);
  });
  py::dict out = json_to_python(host::sweep_outcome_json(spec, o));
  out["table"] = table;
  return out;
}

py::dict plugins(const SearchDirs& dirs) {
  // The fields of `sailprop plugins --json` (apps/sailprop/commands.cpp), one
  // dict per file.
  const auto reg = registry_for(dirs);
  py::dict out;
  out["host_build_id"] = host::host_build_id();
  out["abi_version"] = SAILFORCE_FORCE_PLUGIN_ABI;
  py::list search;
  for (const auto& d : dirs.plugin_dirs) search.append(d.string());
  out["search_dirs"] = search;
  py::list files;
  for (const auto& e : reg->report()) {
    py::dict f;
    f["file"] = e.file.string();
    f["status"] = e.ok() ? "loaded" : "refused";
    f["stage"] = host::to_string(e.stage);
    f["plugin"] = e.plugin_name;
    f["version"] = e.plugin_version;
    f["abi_version"] = SAILFORCE_FORCE_PLUGIN_ABI;
    f["models"] = e.models;
    f["laws"] = e.laws;
    py::list entries;  // every entry with its kind, models first (as the CLI's "entries")
    for (const auto& m : e.models) entries.append(py::dict(py::arg("name") = m, py::arg("kind") = "force model"));
    for (const auto& l : e.laws) entries.append(py::dict(py::arg("name") = l, py::arg("kind") = "attitude law"));
    f["entries"] = entries;
    f["expected"] = e.expected;
    f["found"] = e.found;
    f["message"] = e.message;
    files.append(f);
  }
  out["files"] = files;
  return out;
}

}  // namespace sailforce::python
