#include <sailforce/host/run.hpp>
#include <sailforce/io/files.hpp>
#include <sailforce/io/folders.hpp>
#include <sailforce/io/names.hpp>
#include <sailforce/host/spacecraft_keys.hpp>
#include <sailforce/host/dependent.hpp>
#include <sailforce/host/run_plots.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/config_key_recorder.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/radiation/optics.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>

namespace sailforce::host {
namespace fs = std::filesystem;

ComposedModels compose(const Scenario& sc, const PluginRegistry& registry, const std::shared_ptr<spdlog::logger>& log,
                       const std::vector<fs::path>& data_dirs) {
  ComposedModels out;
  // [spacecraft] keys the models look up while created are theirs (host/spacecraft_keys.hpp).
  const ConfigKeyRecorder spacecraft_reads(sc.spacecraft().node());
  for (const ConfigView& f : sc.forces()) {
    const std::string model = f.text("model");
    PluginContext ctx;
    ctx.logger = log ? log->clone(model) : nullptr;
    ctx.data_dirs = data_dirs;
    ctx.spacecraft = sc.spacecraft();
    ctx.model_name = model;
    ctx.scenario_dir = sc.file.parent_path();
    ForceTerm term;
    term.model = model;
    term.instance = registry.create(model, f, ctx);
    if (const LoadEntry* e = registry.provider(model)) {
      term.plugin = e->plugin_name;
      term.plugin_version = e->plugin_version;
      term.file = e->file.string();
      term.build_id = e->build_id;
    }
    out.forces.push_back(std::move(term));
  }
  out.law = builtin_attitude_laws().create(sc.attitude(), sc.spacecraft(),
                                          AttitudeRunInfo{sc.t0_tt_s, sc.propagation.duration_s});
  // Unknown keys: the host's own plus those a composed model read, even if no radiation model reads them.
  check_spacecraft_keys(sc.spacecraft(), spacecraft_reads.keys());
  return out;
}

StateReport report_state(const State& x) {
  astro::CartesianState cs{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}};
  const astro::KeplerElements el = astro::cartesian_to_elements(cs, kEarthMu_m3ps2);
  return {el.semi_major_axis_m / 1e3, el.eccentricity,          el.inclination_rad * kRadToDeg,
          el.raan_rad * kRadToDeg,    el.arg_perigee_rad * kRadToDeg, el.true_anomaly_rad * kRadToDeg,
          (cs.r_m.norm() - kEarthRadius_m) / 1e3};
}

void write_file_atomic(const fs::path& file, const std::string& text) { io::write_file_atomic(file, text); }

const std::vector<std::string>& run_output_files() {
  static const std::vector<std::string> files = {"summary.json", "trajectory.csv", "trajectory.oem"};
  return files;
}

void prepare_run_folder(const fs::path& out_dir) {
  io::ensure_writable_dir(out_dir);
  // Whatever this run does not write (csv = false, ...) must not survive from an earlier run
  // beside the new summary; summary.json goes first, so a run stopped half-way leaves none.
  for (const std::string& f : run_output_files()) io::remove_if_exists(out_dir / f);
  io::remove_if_exists(out_dir / "dependent.csv");
  for (const std::string& f : run_plot_files()) io::remove_if_exists(out_dir / f);
}

void remove_stale_summary(const fs::path& out_dir) noexcept {
  try {
    io::remove_if_exists(out_dir / "summary.json");
  } catch (const std::exception&) {
    // Best effort on a path that already failed: the caller reports the first error.
  }
}

namespace {

nlohmann::json elements_json(const State& x) {
  const StateReport r = report_state(x);
  return {{"semi_major_axis_km", r.a_km}, {"eccentricity", r.e},       {"inclination_deg", r.i_deg},
          {"raan_deg", r.raan_deg},       {"arg_perigee_deg", r.argp_deg}, {"true_anomaly_deg", r.ta_deg},
          {"altitude_km", r.altitude_km}};
}

// OBJECT_NAME/OBJECT_ID of the OEM. Loaded scenarios have a checked object_name
// (scenario.cpp); one built in code falls back to its name, and a value that would break the
// header (empty, several lines) is refused rather than written.
std::string oem_object_name(const Scenario& sc) {
  const std::string& name = sc.object_name.empty() ? sc.name : sc.object_name;
  if (name.empty()) throw std::invalid_argument("OEM OBJECT_NAME: the spacecraft and the scenario have no name");
  if (const auto problem = io::single_line_problem(name))
    throw std::invalid_argument("OEM OBJECT_NAME \"" + io::clip_for_message(name) + "\": " + *problem);
  if (const auto problem = io::single_line_problem(sc.name))
    throw std::invalid_argument("OEM COMMENT: scenario name \"" + io::clip_for_message(sc.name) + "\": " + *problem);
  return name;
}

std::string now_utc_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return buf;
}

class ProgressBar {
 public:
  ProgressBar(bool on, double total_s) : on_(on && ::isatty(STDERR_FILENO)), total_(total_s) {}
  void update(double t_s) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && t_s < total_) return;
    last_ = now;
    const double f = std::clamp(t_s / total_, 0.0, 1.0);
    const int width = 40, filled = static_cast<int>(f * width);
    std::fprintf(stderr, "\r[%s%s] %5.1f %%  day %.2f of %.2f", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), 100.0 * f, t_s / 86400.0, total_ / 86400.0);
    std::fflush(stderr);
    drawn_ = true;
  }
  ~ProgressBar() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  double total_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

RunOutcome run_scenario(const Scenario& sc, ComposedModels& models, const fs::path& out_dir, const RunOptions& opt) {
  // The output folder is checked (and emptied of earlier outputs) before the propagation, so a
  // long run is never lost because its results cannot be written.
  const std::string object = opt.write_files && sc.output.oem ? oem_object_name(sc) : std::string();
  if (opt.write_files && sc.output.plots) require_gnuplot();  // before the run, not after it
  if (opt.write_files) prepare_run_folder(out_dir);
  Dynamics dyn(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s, sc.propagation.duration_s);
  std::optional<DependentRecorder> dependent;
  if (opt.write_files && sc.output.dependent)
    dependent.emplace(dyn, sc.output.dependent_step_s > 0 ? sc.output.dependent_step_s : sc.propagation.output_step_s,
                      sc.t0_tt_s);
  std::string csv, oem_lines;
  if (opt.write_files) {
    csv.reserve(1 << 20);
    csv += "epoch_utc,t_s,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s,a_km,e,i_deg,raan_deg,argp_deg,ta_deg,altitude_km\n";
  }
  ProgressBar bar(opt.progress, sc.propagation.duration_s);
  double last_t = -1.0;
  fmt::memory_buffer row;
  const auto on_output = [&](double t, const State& x) {
    bar.update(t);
    if (opt.on_output) opt.on_output(t, x);
    if (dependent) dependent->sample(t, x);
    if (!opt.write_files || t == last_t) return;
    last_t = t;
    const std::string epoch = astro::tt_seconds_to_utc_iso(sc.t0_tt_s + t, 3);
    const StateReport r = report_state(x);
    if (sc.output.csv) {
      // Format into one reused buffer (no temporary string, no per-character appends to the
      // string through an iterator), then append the row: same format, same digits.
      row.clear();
      fmt::format_to(fmt::appender(row), "{},{:.3f},{:.9f},{:.9f},{:.9f},{:.12f},{:.12f},{:.12f},{:.9f},{:.10e},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f}\n",
                     epoch, t, x[0] / 1e3, x[1] / 1e3, x[2] / 1e3, x[3] / 1e3, x[4] / 1e3, x[5] / 1e3, r.a_km, r.e,
                     r.i_deg, r.raan_deg, r.argp_deg, r.ta_deg, r.altitude_km);
      csv.append(row.data(), row.size());
    }
    if (sc.output.oem) {
      row.clear();
      fmt::format_to(fmt::appender(row), "{} {:.9f} {:.9f} {:.9f} {:.12f} {:.12f} {:.12f}\n", epoch, x[0] / 1e3, x[1] / 1e3,
                     x[2] / 1e3, x[3] / 1e3, x[4] / 1e3, x[5] / 1e3);
      oem_lines.append(row.data(), row.size());
    }
  };
  RunOutcome out;
  out.result = propagate(dyn, sc.orbit.state, sc.propagation, on_output, opt.stop);
  const PropagationResult& res = out.result;

  nlohmann::json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.file.filename().string();
  j["status"] = res.status;
  if (!res.message.empty()) j["message"] = res.message;
  j["epoch_utc"] = sc.epoch_utc;
  j["final_epoch_utc"] = astro::tt_seconds_to_utc_iso(sc.t0_tt_s + res.t_end_s, 3);
  j["duration_requested_days"] = sc.propagation.duration_s / 86400.0;
  j["duration_done_days"] = res.t_end_s / 86400.0;
  j["initial"] = elements_json(sc.orbit.state);
  j["final"] = elements_json(res.x_end);
  j["altitude_change_km"] = j["final"]["altitude_km"].get<double>() - j["initial"]["altitude_km"].get<double>();
  j["semi_major_axis_change_km"] =
      j["final"]["semi_major_axis_km"].get<double>() - j["initial"]["semi_major_axis_km"].get<double>();
  j["inclination_change_deg"] =
      j["final"]["inclination_deg"].get<double>() - j["initial"]["inclination_deg"].get<double>();
  j["final_state_gcrf"] = {{"position_km", {res.x_end[0] / 1e3, res.x_end[1] / 1e3, res.x_end[2] / 1e3}},
                           {"velocity_km_s", {res.x_end[3] / 1e3, res.x_end[4] / 1e3, res.x_end[5] / 1e3}}};
  j["integrator"] = {{"name", sc.propagation.integrator},
                     {"rel_tol", sc.propagation.rel_tol},
                     {"abs_tol_si", sc.propagation.abs_tol},
                     {"shadow_events", sc.propagation.shadow_events},
                     {"switch_events", sc.propagation.switch_events}};
  j["steps"] = res.steps;
  j["function_evaluations"] = res.evaluations;
  j["events"] = res.events;
  j["run_time_s"] = res.wall_time_s;
  j["attitude_law"] = models.law->name();
  j["optics_preset"] = radiation::parse_optical_sail(sc.spacecraft()).preset;
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& f : models.forces)
    plugins.push_back({{"model", f.model},
                       {"plugin", f.plugin},
                       {"version", f.plugin_version},
                       {"file", fs::path(f.file).filename().string()},
                       {"build_id", f.build_id}});
  j["plugins"] = plugins;
  j["environment"] = {{"sun_ephemeris", sc.environment.sun_ephemeris},
                      {"earth_rotation", sc.environment.earth_rotation},
                      {"shadow", sc.environment.shadow}};
  j["created_utc"] = now_utc_iso();
  j["sailforce_version"] = "0.1.0";
  out.summary = j;

  if (opt.write_files) {
    if (sc.output.csv) write_file_atomic(out_dir / "trajectory.csv", csv);
    if (sc.output.oem) {
      std::string oem;
      oem += "CCSDS_OEM_VERS = 2.0\n";
      oem += "CREATION_DATE = " + now_utc_iso() + "\n";
      oem += "ORIGINATOR = sailforce\n\n";
      oem += "META_START\n";
      oem += "OBJECT_NAME = " + object + "\n";
      oem += "OBJECT_ID = " + object + "\n";
      oem += "CENTER_NAME = EARTH\n";
      oem += "REF_FRAME = GCRF\n";
      oem += "TIME_SYSTEM = UTC\n";
      oem += "START_TIME = " + astro::tt_seconds_to_utc_iso(sc.t0_tt_s, 3) + "\n";
      oem += "STOP_TIME = " + astro::tt_seconds_to_utc_iso(sc.t0_tt_s + res.t_end_s, 3) + "\n";
      oem += "META_STOP\n\n";
      oem += "COMMENT position km, velocity km/s; propagated by sailprop (scenario " + sc.name + ")\n";
      oem += oem_lines;
      write_file_atomic(out_dir / "trajectory.oem", oem);
    }
    if (dependent) write_file_atomic(out_dir / "dependent.csv", dependent->finish());
    write_file_atomic(out_dir / "summary.json", j.dump(2) + "\n");
    if (sc.output.plots) write_run_plots(out_dir);
  }
  return out;
}

}  // namespace sailforce::host
