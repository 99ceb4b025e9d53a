#include <sailforce/host/dependent.hpp>
#include <sailforce/host/outputs.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/run_plots.hpp>
#include <sailforce/host/spacecraft_keys.hpp>
#include <sailforce/io/files.hpp>
#include <sailforce/io/folders.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/mean_elements.hpp>
#include <sailforce/config_key_recorder.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/radiation/eclipse_events.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <deque>
#include <optional>

namespace sailforce::host {
namespace fs = std::filesystem;

ComposedModels compose(const Scenario& sc, const PluginRegistry& registry, const std::shared_ptr<spdlog::logger>& log,
                       const std::vector<fs::path>& data_dirs) {
  ComposedModels out;
  // [spacecraft] keys the models look up while created are theirs (host/spacecraft_keys.hpp).
  const ConfigKeyRecorder spacecraft_reads(sc.spacecraft().node());
  for (const ConfigView& f : sc.forces()) {
    const std::string model = f.text("model");
    const PluginContext ctx = plugin_context_for(sc, model, log, data_dirs);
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

void write_file_atomic(const fs::path& file, const std::string& text) { io::write_file_atomic(file, text); }

const std::vector<std::string>& run_output_files() {
  static const std::vector<std::string> files = {"summary.json", "trajectory.csv", "trajectory.oem", "events.csv"};
  return files;
}

std::unique_ptr<io::DirLock> prepare_run_folder(const fs::path& out_dir) {
  io::ensure_writable_dir(out_dir);
  // The folder is the run's alone while it runs: its files are temporaries there until the end.
  auto lock = std::make_unique<io::DirLock>(out_dir, true);
  // Whatever this run does not write (csv = false, ...) must not survive from an earlier run
  // beside the new summary; summary.json goes first, so a run stopped half-way leaves none. A
  // run killed half-way leaves its temporaries beside these names: they go too.
  std::vector<std::string> names = run_output_files();
  names.emplace_back("dependent.csv");
  for (const std::string& f : run_plot_files()) names.push_back(f);
  for (const std::string& f : names) io::remove_if_exists(out_dir / f);
  io::remove_stale_temporaries(out_dir, names);
  return lock;
}

void remove_stale_summary(const fs::path& out_dir) noexcept {
  try {
    io::remove_if_exists(out_dir / "summary.json");
  } catch (const std::exception&) {
    // Best effort on a path that already failed: the caller reports the first error.
  }
}

namespace {

// A writer's pending text goes to its file once it holds this many bytes.
constexpr std::size_t kStreamBytes = 64 * 1024;

// The samples the mean elements need, in bounded memory: every sample of the first two
// Keplerian periods (of the first sample's osculating a) and a sliding window of the last two
// periods (of the latest sample's a). The averaging window is one period of the mean a, which
// differs from the osculating period by O(J2) and the sail's drift over one orbit: two periods
// hold it with a wide margin.
class MeanElementSamples {
 public:
  void add(double t, const State& x) {
    const astro::CartesianState cs{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}};
    const double a = astro::osculating_semi_major_axis_m(cs, kEarthMu_m3ps2);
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

MeanElementsReport mean_report(const astro::MeanElements& m) {
  return {m.semi_major_axis_m / 1e3,
          m.eccentricity,
          m.inclination_rad * kRadToDeg,
          m.raan_rad * kRadToDeg,
          m.arg_perigee_rad * kRadToDeg,
          m.t_start_s,
          m.t_end_s};
}

StateAt state_at(double t_s, const State& x, const std::optional<astro::MeanElements>& mean) {
  StateAt s;
  s.t_s = t_s;
  s.x = x;
  s.osculating = report_state(x);
  if (mean) s.mean = mean_report(*mean);
  return s;
}

std::string now_utc_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return buf;
}

RunInfo make_run_info(const Scenario& sc, const ComposedModels& models) {
  RunInfo info;
  info.scenario = sc.name;
  info.scenario_file = sc.file.filename().string();
  // Scenarios built in code may leave the OEM names empty: the scenario name and UNKNOWN then.
  info.object_name = sc.object_name.empty() ? sc.name : sc.object_name;
  info.object_id = sc.object_id.empty() ? "UNKNOWN" : sc.object_id;
  info.epoch_utc = sc.epoch_utc;
  info.t0_tt_s = sc.t0_tt_s;
  info.duration_requested_s = sc.propagation.duration_s;
  info.output_step_s = sc.propagation.output_step_s;
  info.integrator = {std::string(to_string(sc.propagation.integrator)), sc.propagation.rel_tol, sc.propagation.abs_tol,
                     sc.propagation.shadow_events, sc.propagation.switch_events};
  info.attitude_law = models.law->name();
  info.optics_preset = sc.craft.optics.preset;
  for (const auto& f : models.forces)
    info.plugins.push_back({f.model, f.plugin, f.plugin_version, fs::path(f.file).filename().string(), f.build_id});
  info.created_utc = now_utc_iso();
  info.sun_ephemeris = to_string(sc.environment.sun_ephemeris);
  info.earth_rotation = to_string(sc.environment.earth_rotation);
  info.shadow = to_string(sc.environment.shadow);
  return info;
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

RunResult run_scenario(const Scenario& sc, ComposedModels& models, const fs::path& out_dir, const RunOptions& opt) {
  RunResult res;
  res.info = make_run_info(sc, models);
  // The writers check what they will write, and the output folder is checked (and emptied of
  // earlier outputs), before the propagation: a long run is never lost because its results
  // cannot be written.
  std::vector<std::unique_ptr<RunWriter>> writers;
  if (opt.write_files) writers = make_writers(sc.output);
  for (const auto& w : writers) w->begin(res.info);
  if (opt.write_files && sc.output.plots) require_gnuplot();
  std::unique_ptr<io::DirLock> lock;  // held until the files are in place
  if (opt.write_files) lock = prepare_run_folder(out_dir);
  // Each writer's file as a temporary beside its final name from the start: its text goes out in
  // pieces of kStreamBytes as the run makes it (bounded memory, and a buffer whose pages are
  // touched once: on the machines we measure a fresh page costs more than formatting its text).
  std::vector<std::unique_ptr<io::AtomicFile>> files;
  for (const auto& w : writers) files.push_back(std::make_unique<io::AtomicFile>(out_dir / w->file_name()));
  const auto stream_pending = [&] {
    for (std::size_t k = 0; k < writers.size(); ++k) {
      std::string& text = writers[k]->pending();
      if (text.size() < kStreamBytes) continue;
      files[k]->append(text);
      text.clear();
    }
  };
  Dynamics dyn(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s, sc.propagation.duration_s);
  std::optional<DependentRecorder> dependent;
  if (sc.output.dependent)
    dependent.emplace(dyn, sc.output.dependent_step_s > 0 ? sc.output.dependent_step_s : sc.propagation.output_step_s,
                      res.dependent);
  for (const auto& w : writers) w->dependent_columns(res.dependent.columns);
  std::size_t rows_sent = 0, events_sent = 0;
  const auto send_dependent_rows = [&] {
    for (; rows_sent < res.dependent.t_s.size(); ++rows_sent)
      for (const auto& w : writers) w->dependent(res.dependent.t_s[rows_sent], res.dependent.rows[rows_sent]);
    stream_pending();
    if (opt.keep_trajectory) return;
    // Sent and not kept: the files have them (memory flat in the run's length).
    res.dependent.t_s.clear();
    res.dependent.rows.clear();
    rows_sent = 0;
  };
  // Every output sample feeds the eclipse search (geometry of the run's Sun ephemeris, whatever
  // the shadow model) and the mean elements.
  radiation::EclipseLocator eclipses([&dyn](double t) { return dyn.sun_gcrf_m(t); });
  MeanElementSamples samples;
  double last_sample_t = -1.0;
  ProgressBar bar(opt.progress, sc.propagation.duration_s);
  const auto on_output = [&](double t, const State& x) {
    bar.update(t);
    if (opt.on_output) opt.on_output(t, x);
    if (dependent) {
      dependent->sample(t, x);
      send_dependent_rows();
    }
    if (t == last_sample_t) return;  // the end may come twice
    last_sample_t = t;
    eclipses.add_sample(t, {x[0], x[1], x[2]}, {x[3], x[4], x[5]});
    for (; events_sent < eclipses.events().size(); ++events_sent)
      for (const auto& w : writers) w->event(eclipses.events()[events_sent]);
    samples.add(t, x);
    const RunSample s{t, x};
    for (const auto& w : writers) w->sample(s);
    stream_pending();
    if (opt.keep_trajectory) res.trajectory.push_back(s);
  };
  const PropagationResult p = propagate(dyn, sc.orbit.state, sc.propagation, on_output, opt.stop);
  if (dependent) {
    dependent->finish();
    send_dependent_rows();
  }

  res.status = p.status;
  res.message = p.message;
  res.t_end_s = p.t_end_s;
  const auto m0 = samples.initial(), m1 = samples.last();
  res.initial = state_at(0.0, sc.orbit.state, m0);
  res.final = state_at(p.t_end_s, p.x_end, m1);
  // The altitude of the headline (and of the sweeps) is h = a − R⊕ of the osculating a: its change
  // is the change of a. The radial altitude |r| − R⊕ swings with e over an orbit.
  const double h0_km = res.initial.osculating.a_km - kEarthRadius_m / 1e3;
  const double h1_km = res.final.osculating.a_km - kEarthRadius_m / 1e3;
  res.altitude_change_km = h1_km - h0_km;
  res.semi_major_axis_change_km = res.final.osculating.a_km - res.initial.osculating.a_km;
  res.inclination_change_deg = res.final.osculating.i_deg - res.initial.osculating.i_deg;
  if (m0 && m1) res.mean_altitude_change_km = (m1->semi_major_axis_m - m0->semi_major_axis_m) / 1e3;
  if (!m0 || !m1) res.mean_elements_reason = samples.reason(sc.propagation.output_step_s);
  res.steps = p.steps;
  res.function_evaluations = p.evaluations;
  res.integrator_events = p.events;
  res.run_time_s = p.wall_time_s;
  res.eclipse_events = eclipses.events();
  res.eclipses = eclipses.totals();

  // Every file finished before any is put in place (a write that failed mid-run, or fails now,
  // leaves none of this run's files), then in the writers' order, summary.json last: a summary
  // on disk means every other file is.
  for (std::size_t k = 0; k < writers.size(); ++k) {
    files[k]->append(writers[k]->end(res));
    for (const TextPatch& p : writers[k]->patches()) files[k]->overwrite(p.offset, p.bytes);
  }
  for (const auto& f : files) f->commit();
  if (opt.write_files && sc.output.plots) write_run_plots(out_dir);
  return res;
}

}  // namespace sailforce::host
