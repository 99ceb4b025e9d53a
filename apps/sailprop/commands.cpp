#include "commands.hpp"

#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/sweep.hpp>

#include <algorithm>
#include <thread>

#include <nlohmann/json.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <utility>

namespace sailprop {
namespace fs = std::filesystem;
using namespace sailforce;
using namespace sailforce::host;

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

void load_plugins(const GlobalOptions& g, PluginRegistry& reg) {
  reg.load(default_search_path(g.plugin_files, g.plugin_dirs));
  for (const auto& e : reg.report()) {
    if (e.ok())
      g.logger->debug("{}", e.message);
    else
      g.logger->warn("{}", e.message);
  }
}

// Every entry of a load-report line with its kind, models first (the descriptor's order in each).
nlohmann::json entries_json(const LoadEntry& e) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : e.models) out.push_back({{"name", m}, {"kind", to_string(EntryKind::kForceModel)}});
  for (const auto& l : e.laws) out.push_back({{"name", l}, {"kind", to_string(EntryKind::kAttitudeLaw)}});
  return out;
}

class JsonSink final : public DiagnosticSink {
 public:
  explicit JsonSink(nlohmann::json& j) : j_(j) {}
  void scalar(std::string_view k, double v) override { j_[std::string(k)] = v; }
  void vector(std::string_view k, const Eigen::Vector3d& v) override { j_[std::string(k)] = {v.x(), v.y(), v.z()}; }
  void text(std::string_view k, std::string_view v) override { j_[std::string(k)] = std::string(v); }

 private:
  nlohmann::json& j_;
};

}  // namespace

namespace {

// The report of `sailprop run`, from the typed result (the same numbers summary.json holds).
void print_run_report(const RunResult& r, const fs::path& out) {
  std::printf("%s: %s\n", r.info.scenario.c_str(), std::string(to_string(r.status)).c_str());
  if (!r.message.empty()) std::printf("  %s\n", r.message.c_str());
  // The headline: h = a - R of the osculating elements (as the sweeps), and i (GCRF equator).
  std::printf("  altitude change (a - R): %+.3f km, inclination change: %+.5f deg\n", r.altitude_change_km,
              r.inclination_change_deg);
  if (r.initial.mean && r.final.mean) {
    std::printf("  mean elements (one-period averages, GCRF):\n");
    std::printf("    %-8s %12s %10s %11s %11s %11s\n", "", "a [km]", "e", "i [deg]", "RAAN [deg]", "argp [deg]");
    for (const auto& [which, m] : {std::pair{"initial", *r.initial.mean}, std::pair{"final", *r.final.mean}})
      std::printf("    %-8s %12.3f %10.7f %11.5f %11.5f %11.5f\n", which, m.a_km, m.e, m.i_deg, m.raan_deg, m.argp_deg);
    std::printf("  mean altitude change: %+.3f km\n", r.mean_altitude_change_km.value_or(0.0));
  } else {
    std::printf("  mean elements: none (%s)\n", r.mean_elements_reason.c_str());
  }
  std::printf("  eclipses: %d penumbra, %d umbra entries; %.1f s in shadow, %.1f s in umbra\n",
              r.eclipses.penumbra_entries, r.eclipses.umbra_entries, r.eclipses.time_in_shadow_s,
              r.eclipses.time_in_umbra_s);
  std::printf("  steps %lld, evaluations %lld, run time %.2f s\n", r.steps, r.function_evaluations, r.run_time_s);
  std::printf("  wrote %s\n", (out / "summary.json").string().c_str());
}

}  // namespace

int cmd_run(const GlobalOptions& g, const fs::path& scenario_file, const fs::path& output_dir) {
  // The scenario is validated completely (load, models, law) before anything is touched. If that
  // fails, an earlier summary.json of this run's folder must not claim success: --output DIR is
  // known at once, the default results/<name> once the name has been read and checked.
  fs::path out = output_dir;
  Scenario sc;
  PluginRegistry reg;
  ComposedModels models;
  try {
    sc = load_scenario(scenario_file);
    if (out.empty()) out = fs::path("results") / sc.name;
    load_plugins(g, reg);
    models = compose(sc, reg, g.logger, default_data_dirs());
  } catch (...) {
    if (out.empty())
      if (const auto name = scenario_output_name(scenario_file)) out = fs::path("results") / *name;
    if (!out.empty()) remove_stale_summary(out);
    throw;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  RunOptions opt;
  opt.progress = true;
  opt.stop = &g_stop;
  opt.keep_trajectory = false;  // the files have it: memory stays flat however long the run
  g.logger->info("{}: {} model(s), law {}, {} days, {} at rel_tol {}", sc.name, models.forces.size(),
                 models.law->name(), sc.propagation.duration_s / 86400.0, to_string(sc.propagation.integrator),
                 sc.propagation.rel_tol);
  const RunResult r = run_scenario(sc, models, out, opt);
  print_run_report(r, out);
  return r.completed() ? 0 : 3;
}

int cmd_eval(const GlobalOptions& g, const fs::path& scenario_file, bool json) {
  const Scenario sc = load_scenario(scenario_file);
  PluginRegistry reg;
  load_plugins(g, reg);
  ComposedModels models = compose(sc, reg, g.logger, default_data_dirs());
  Dynamics dyn(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s, 3600.0);
  const EvalContext ctx = dyn.context(0.0, sc.orbit.state);
  nlohmann::json out;
  out["scenario"] = sc.name;
  out["epoch_utc"] = sc.epoch_utc;
  out["position_gcrf_km"] = {ctx.r_gcrf_m.x() / 1e3, ctx.r_gcrf_m.y() / 1e3, ctx.r_gcrf_m.z() / 1e3};
  out["velocity_gcrf_km_s"] = {ctx.v_gcrf_mps.x() / 1e3, ctx.v_gcrf_mps.y() / 1e3, ctx.v_gcrf_mps.z() / 1e3};
  const Eigen::Vector3d n = ctx.n_hat_gcrf();
  out["sail_normal_gcrf"] = {n.x(), n.y(), n.z()};
  out["attitude_law"] = models.law->name();
  out["sun_fraction"] = ctx.sun_fraction;
  out["shadow_factor"] = ctx.shadow_factor;
  out["sunlit"] = ctx.sunlit;
  out["models"] = nlohmann::json::array();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& f : models.forces) {
    Eigen::Vector3d a;
    nlohmann::json d = nlohmann::json::object();
    JsonSink sink(d);
    try {  // a faulty plugin must be named, and a non-std exception must not abort
      a = f.instance->acceleration_gcrf_mps2(ctx);
      f.instance->diagnostics(ctx, sink);
    } catch (const std::exception& e) {
      throw std::runtime_error("model \"" + f.model + "\" (plugin " + f.plugin + ") threw: " + e.what());
    } catch (...) {
      throw std::runtime_error("model \"" + f.model + "\" (plugin " + f.plugin + ") threw an unknown exception");
    }
    total += a;
    nlohmann::json m;
    m["model"] = f.model;
    m["plugin"] = f.plugin;
    m["version"] = f.plugin_version;
    m["acceleration_gcrf_mps2"] = {a.x(), a.y(), a.z()};
    m["magnitude_mps2"] = a.norm();
    m["diagnostics"] = d;
    out["models"].push_back(m);
    if (!json)
      std::printf("%-24s a = [% .9e, % .9e, % .9e] m/s^2   |a| = %.9e m/s^2\n", f.model.c_str(), a.x(), a.y(), a.z(),
                  a.norm());
  }
  out["total_acceleration_gcrf_mps2"] = {total.x(), total.y(), total.z()};
  if (json)
    std::cout << out.dump(2) << "\n";
  else
    std::printf("%-24s a = [% .9e, % .9e, % .9e] m/s^2   |a| = %.9e m/s^2\n", "total", total.x(), total.y(), total.z(),
                total.norm());
  return 0;
}

int cmd_plugins(const GlobalOptions& g, bool json) {
  PluginRegistry reg;
  load_plugins(g, reg);
  const SearchPath sp = default_search_path(g.plugin_files, g.plugin_dirs);
  if (json) {
    nlohmann::json out;
    out["host_build_id"] = host_build_id();
    out["abi_version"] = SAILFORCE_FORCE_PLUGIN_ABI;
    out["search_dirs"] = nlohmann::json::array();
    for (const auto& d : sp.dirs) out["search_dirs"].push_back(d.string());
    out["files"] = nlohmann::json::array();
    for (const auto& e : reg.report())
      out["files"].push_back({{"file", e.file.string()},
                              {"status", e.ok() ? "loaded" : "refused"},
                              {"stage", to_string(e.stage)},
                              {"plugin", e.plugin_name},
                              {"version", e.plugin_version},
                              {"abi_version", SAILFORCE_FORCE_PLUGIN_ABI},
                              {"models", e.models},
                              {"laws", e.laws},
                              {"entries", entries_json(e)},
                              {"expected", e.expected},
                              {"found", e.found},
                              {"message", e.message}});
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("plugin ABI %d, host build id %s\n", SAILFORCE_FORCE_PLUGIN_ABI, host_build_id().c_str());
  std::printf("search path:\n");
  for (const auto& d : sp.dirs) std::printf("  %s\n", d.string().c_str());
  for (const auto& e : reg.report()) {
    if (e.ok()) {
      // One line per kind of entry the file provides, each list under its kind.
      std::string kinds;
      auto add = [&](const std::vector<std::string>& names, EntryKind kind) {
        if (names.empty()) return;
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        kinds += std::string(kinds.empty() ? "" : "\n" + std::string(48, ' ')) + to_string(kind) + "s: " + list;
      };
      add(e.models, EntryKind::kForceModel);
      add(e.laws, EntryKind::kAttitudeLaw);
      std::printf("loaded   %-22s %-8s ABI %d  %s\n          %s\n", e.plugin_name.c_str(), e.plugin_version.c_str(),
                  SAILFORCE_FORCE_PLUGIN_ABI, kinds.c_str(), e.file.string().c_str());
    } else {
      std::printf("refused  %s\n", e.message.c_str());
    }
  }
  if (reg.report().empty()) std::printf("no plugin files found\n");
  return 0;
}

int cmd_sweep(const GlobalOptions& g, const fs::path& sweep_file, const fs::path& output_dir, int jobs, bool resume) {
  // Everything is checked (the sweep, every case's scenario, every model) before the output
  // folder is created or locked; jobs: 0 = one per core (CLI default), else >= 1.
  if (jobs < 0) throw std::invalid_argument("--jobs " + std::to_string(jobs) + ": must be at least 1");
  const SweepSpec spec = load_sweep(sweep_file);
  PluginRegistry reg;
  load_plugins(g, reg);
  SweepOptions opt;
  opt.output_dir = output_dir.empty() ? fs::path("results") / spec.name : output_dir;
  opt.jobs = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.resume = resume;
  opt.stop = &g_stop;
  opt.data_dirs = default_data_dirs();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto cases = expand_cases(spec);
  g.logger->info("{}: {} cases ({} altitudes x {} LTANs x {} dates x {} laws x {} models), {} jobs, output {}",
                 spec.name, cases.size(), std::max<std::size_t>(1, spec.altitude_km.size()), spec.ltan_h.size(),
                 spec.start_utc.size(), spec.laws.size(), spec.models.size(),
                 sweep_worker_count(opt.jobs, cases.size()), opt.output_dir.string());
  const SweepOutcome o = run_sweep(spec, reg, g.logger, opt);  // holds the folder's lock until the reports are out
  return finish_sweep(spec, opt.output_dir, o, stdout);
}

}  // namespace sailprop
