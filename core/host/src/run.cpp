#include <sailforce/host/dependent.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/run_plots.hpp>
#include <sailforce/host/spacecraft_keys.hpp>
#include <sailforce/io/files.hpp>
#include <sailforce/io/folders.hpp>
#include <sailforce/io/names.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/mean_elements.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/config_key_recorder.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/radiation/eclipse_events.hpp>
#include <sailforce/radiation/optics.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <deque>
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
  out.law = create_attitude_law(sc, registry, log, data_dirs);
  // Unknown keys: the host's own plus those a composed model read, even if no radiation model reads them.
  check_spacecraft_keys(sc.spacecraft(), spacecraft_reads.keys());
  return out;
}

StateReport report_state(const State& x) {
  astro::CartesianState cs{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}};
  const astro::KeplerElements el = astro::cartesian_to_elements(cs, kEarthMu_m3ps2);
  return {el.semi_major_axis_m / 1e3,
          el.eccentricity,
          el.inclination_rad * kRadToDeg,
          el.raan_rad * kRadToDeg,
          el.arg_perigee_rad * kRadToDeg,
          el.true_anomaly_rad * kRadToDeg,
          (cs.r_m.norm() - kEarthRadius_m) / 1e3};
}

void write_file_atomic(const fs::path& file, const std::string& text) { io::write_file_atomic(file, text); }

const std::vector<std::string>& run_output_files() {
  static const std::vector<std::string> files = {"summary.json", "trajectory.csv", "trajectory.oem", "events.csv"};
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
  return {{"semi_major_axis_km", r.a_km},
          {"eccentricity", r.e},
          {"inclination_deg", r.i_deg},
          {"raan_deg", r.raan_deg},
          {"arg_perigee_deg", r.argp_deg},
          {"true_anomaly_deg", r.ta_deg},
          {"radial_altitude_km", r.radial_altitude_km}};
}

// The samples the mean elements need, in bounded memory: every sample of the first two
// Keplerian periods (of the first sample's osculating a) and a sliding window of the last two
// periods (of the latest sample's a). The averaging window is one period of the mean a, which
// differs from the osculating period by O(J2) and the sail's drift over one orbit: two periods
// hold it with a wide margin.
class MeanElementSamples {
 public:
  void add(double t, const State& x) {
    const astro::CartesianState cs{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}};
    const double a = astro::cartesian_to_elements(cs, kEarthMu_m3ps2).semi_major_axis_m;
    const double period = a > 0.0 && std::isfinite(a) ? astro::orbital_period_s(a, kEarthMu_m3ps2) : 0.0;
    if (head_t_.empty()) head_span_s_ = 2.0 * period;
    if (t - (head_t_.empty() ? t : head_t_.front()) <= head_span_s_) {
      head_t_.push_back(t);
      head_x_.push_back(cs);
    }
    tail_.push_back({t, cs});
    if (period > 0.0)
      while (tail_.size() > 2 && t - tail_[1].first >= 2.0 * period) tail_.pop_front();
  }
  std::optional<astro::MeanElements> initial() const {
    return astro::mean_elements_one_period(head_t_, head_x_, false, kEarthMu_m3ps2);
  }
  std::optional<astro::MeanElements> last() const {
    std::vector<double> t;
    std::vector<astro::CartesianState> x;
    for (const auto& [ti, xi] : tail_) {
      t.push_back(ti);
      x.push_back(xi);
    }
    return astro::mean_elements_one_period(t, x, true, kEarthMu_m3ps2);
  }
  /// Why there are no mean elements (the checks of mean_elements_over, named for the user).
  std::string reason(double output_step_s) const {
    if (head_t_.empty()) return "no output samples";
    const astro::CartesianState& x0 = head_x_.front();
    const double a = astro::cartesian_to_elements(x0, kEarthMu_m3ps2).semi_major_axis_m;
    if (!(a > 0.0) || !std::isfinite(a)) return "the initial osculating orbit is not an ellipse";
    const double period = astro::orbital_period_s(a, kEarthMu_m3ps2);
    const double span = tail_.back().first - head_t_.front();
    if (span < period)
      return fmt::format("the run ({:.1f} s) is shorter than one orbital period ({:.1f} s)", span, period);
    const auto in_period =
        std::count_if(head_t_.begin(), head_t_.end(), [&](double t) { return t <= head_t_.front() + period; });
    if (in_period < 8)
      return fmt::format(
          "{} output samples in one orbital period ({:.1f} s), at least 8 needed "
          "([propagation] output_step_s = {} s; at most {:.1f} s)",
          in_period, period, output_step_s, period / 8.0);
    return "the osculating orbit is not an ellipse over the averaging window";
  }

 private:
  std::vector<double> head_t_;
  std::vector<astro::CartesianState> head_x_;
  double head_span_s_ = 0.0;
  std::deque<std::pair<double, astro::CartesianState>> tail_;
};

nlohmann::json mean_json(const astro::MeanElements& m) {
  return {{"a_km", m.semi_major_axis_m / 1e3},
          {"e", m.eccentricity},
          {"i_deg", m.inclination_rad * kRadToDeg},
          {"raan_deg", m.raan_rad * kRadToDeg},
          {"argp_deg", m.arg_perigee_rad * kRadToDeg},
          {"window_start_s", m.t_start_s},
          {"window_end_s", m.t_end_s}};
}

// OEM INTERPOLATION_DEGREE: Hermite on position and velocity at n consecutive samples has degree
// 2n − 1; three samples (degree 5) is what the file recommends, fewer when it has fewer.
int oem_hermite_degree(std::size_t samples) {
  return static_cast<int>(std::clamp<std::size_t>(2 * std::max<std::size_t>(samples, 1) - 1, 1, 5));
}

// OBJECT_NAME/OBJECT_ID of the OEM. Loaded scenarios have a checked object_name
// (scenario.cpp); one built in code falls back to its name, and a value that would break the
// header (empty, several lines) is refused rather than written.
std::string oem_object_name(const Scenario& sc) {
  const std::string& name = sc.object_name.empty() ? sc.name : sc.object_name;
  const std::string id = sc.object_id.empty() ? "UNKNOWN" : sc.object_id;
  if (const auto problem = io::single_line_problem(id))
    throw std::invalid_argument("OEM OBJECT_ID \"" + io::clip_for_message(id) + "\": " + *problem);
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

void append_without_negative_zeros(std::string& out, std::string_view row) {
  std::size_t i = 0;
  while (i < row.size()) {
    std::size_t end = row.find_first_of(", \n", i);
    if (end == std::string_view::npos) end = row.size();
    std::string_view word = row.substr(i, end - i);
    if (word.size() > 1 && word[0] == '-') {
      const std::string_view mantissa = word.substr(1, word.find_first_of("eE") - 1);
      const bool zero =
          mantissa.find_first_not_of("0.") == std::string_view::npos && mantissa.find('0') != std::string_view::npos;
      if (zero) word.remove_prefix(1);
    }
    out.append(word);
    if (end < row.size()) out.push_back(row[end]);
    i = end + 1;
  }
}

RunOutcome run_scenario(const Scenario& sc, ComposedModels& models, const fs::path& out_dir, const RunOptions& opt) {
  // The output folder is checked (and emptied of earlier outputs) before the propagation, so a
  // long run is never lost because its results cannot be written.
  const std::string object = opt.write_files && sc.output.oem ? oem_object_name(sc) : std::string();
  if (opt.write_files && sc.output.plots) require_gnuplot();  // before the run, not after it
  const std::string object_id = sc.object_id.empty() ? "UNKNOWN" : sc.object_id;
  if (opt.write_files) prepare_run_folder(out_dir);
  Dynamics dyn(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s, sc.propagation.duration_s);
  std::optional<DependentRecorder> dependent;
  if (opt.write_files && sc.output.dependent)
    dependent.emplace(dyn, sc.output.dependent_step_s > 0 ? sc.output.dependent_step_s : sc.propagation.output_step_s,
                      sc.t0_tt_s);
  std::string csv, oem_lines;
  std::size_t oem_samples = 0;
  // Every output sample feeds the eclipse search (geometry of the run's Sun ephemeris, whatever
  // the shadow model) and the mean elements.
  radiation::EclipseLocator eclipses([&dyn](double t) { return dyn.sun_gcrf_m(t); });
  MeanElementSamples samples;
  double last_sample_t = -1.0;
  if (opt.write_files) {
    csv.reserve(1 << 20);
    csv +=
        "epoch_utc,t_s,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s,a_km,e,i_deg,raan_deg,argp_deg,ta_deg,radial_altitude_"
        "km\n";
  }
  ProgressBar bar(opt.progress, sc.propagation.duration_s);
  double last_t = -1.0;
  fmt::memory_buffer row;
  const auto on_output = [&](double t, const State& x) {
    bar.update(t);
    if (opt.on_output) opt.on_output(t, x);
    if (dependent) dependent->sample(t, x);
    if (t != last_sample_t) {  // the end may come twice
      last_sample_t = t;
      eclipses.add_sample(t, {x[0], x[1], x[2]}, {x[3], x[4], x[5]});
      samples.add(t, x);
    }
    if (!opt.write_files || t == last_t) return;
    last_t = t;
    const std::string epoch = astro::tt_seconds_to_utc_iso(sc.t0_tt_s + t, 3);
    const StateReport r = report_state(x);
    if (sc.output.csv) {
      // Format into one reused buffer (no temporary string, no per-character appends to the
      // string through an iterator), then append the row: same format, same digits.
      row.clear();
      fmt::format_to(
          fmt::appender(row),
          "{},{:.3f},{:.9f},{:.9f},{:.9f},{:.12f},{:.12f},{:.12f},{:.9f},{:.10e},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f}\n",
          epoch, t, x[0] / 1e3, x[1] / 1e3, x[2] / 1e3, x[3] / 1e3, x[4] / 1e3, x[5] / 1e3, r.a_km, r.e, r.i_deg,
          r.raan_deg, r.argp_deg, r.ta_deg, r.radial_altitude_km);
      append_without_negative_zeros(csv, std::string_view(row.data(), row.size()));
    }
    if (sc.output.oem) {
      row.clear();
      fmt::format_to(fmt::appender(row), "{} {:.9f} {:.9f} {:.9f} {:.12f} {:.12f} {:.12f}\n", epoch, x[0] / 1e3,
                     x[1] / 1e3, x[2] / 1e3, x[3] / 1e3, x[4] / 1e3, x[5] / 1e3);
      append_without_negative_zeros(oem_lines, std::string_view(row.data(), row.size()));
      ++oem_samples;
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
  // The altitude of the headline (and of the sweeps) is h = a − R⊕ of the osculating a: its change
  // is the change of a. The radial altitude |r| − R⊕ swings with e over an orbit.
  const double h0_km = j["initial"]["semi_major_axis_km"].get<double>() - kEarthRadius_m / 1e3;
  const double h1_km = j["final"]["semi_major_axis_km"].get<double>() - kEarthRadius_m / 1e3;
  j["altitude_change_km"] = h1_km - h0_km;
  j["semi_major_axis_change_km"] =
      j["final"]["semi_major_axis_km"].get<double>() - j["initial"]["semi_major_axis_km"].get<double>();
  j["inclination_change_deg"] =
      j["final"]["inclination_deg"].get<double>() - j["initial"]["inclination_deg"].get<double>();
  {
    const auto m0 = samples.initial(), m1 = samples.last();
    nlohmann::json mean = {{"initial", m0 ? mean_json(*m0) : nlohmann::json(nullptr)},
                           {"final", m1 ? mean_json(*m1) : nlohmann::json(nullptr)}};
    if (!m0 || !m1) mean["reason"] = samples.reason(sc.propagation.output_step_s);
    j["mean_elements"] = mean;
    j["mean_altitude_change_km"] =
        m0 && m1 ? nlohmann::json((m1->semi_major_axis_m - m0->semi_major_axis_m) / 1e3) : nlohmann::json(nullptr);
  }
  {
    const radiation::EclipseTotals e = eclipses.totals();
    j["eclipses"] = {{"penumbra_entries", e.penumbra_entries},
                     {"umbra_entries", e.umbra_entries},
                     {"time_in_shadow_s", e.time_in_shadow_s},
                     {"time_in_umbra_s", e.time_in_umbra_s}};
  }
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
  j["sailforce_version"] = SAILFORCE_VERSION;
  out.summary = j;

  if (opt.write_files) {
    std::string events = "epoch_utc,t_s,event\n";
    for (const radiation::EclipseEvent& e : eclipses.events())
      events += fmt::format("{},{:.3f},{}\n", astro::tt_seconds_to_utc_iso(sc.t0_tt_s + e.t_s, 3), e.t_s,
                            radiation::to_string(e.kind));
    write_file_atomic(out_dir / "events.csv", events);
    if (sc.output.csv) write_file_atomic(out_dir / "trajectory.csv", csv);
    if (sc.output.oem) {
      std::string oem;
      oem += "CCSDS_OEM_VERS = 2.0\n";
      oem += "CREATION_DATE = " + now_utc_iso() + "\n";
      oem += "ORIGINATOR = sailforce\n\n";
      oem += "META_START\n";
      oem += "OBJECT_NAME = " + object + "\n";
      oem += "OBJECT_ID = " + object_id + "\n";
      oem += "CENTER_NAME = EARTH\n";
      oem += "REF_FRAME = GCRF\n";
      oem += "TIME_SYSTEM = UTC\n";
      oem += "START_TIME = " + astro::tt_seconds_to_utc_iso(sc.t0_tt_s, 3) + "\n";
      oem += "STOP_TIME = " + astro::tt_seconds_to_utc_iso(sc.t0_tt_s + res.t_end_s, 3) + "\n";
      oem += "INTERPOLATION = HERMITE\n";
      oem += "INTERPOLATION_DEGREE = " + std::to_string(oem_hermite_degree(oem_samples)) + "\n";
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
