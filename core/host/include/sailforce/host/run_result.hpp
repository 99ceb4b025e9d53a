#pragma once
/// \file
/// The typed result of one run (run_scenario): what the output writers (host/outputs.hpp), the
/// `sailprop run` report and the Python module read, so that none of them parses a file the run
/// wrote. Units are in the names; states are GCRF, SI.

#include <sailforce/host/propagator.hpp>
#include <sailforce/radiation/eclipse_events.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::host {

/// Osculating elements (GCRF-referenced: i against the GCRF equator) and the radial altitude
/// |r| − R⊕ of a state, for outputs. The altitude of the headline is a − R⊕, not this one.
struct StateReport {
  double a_km, e, i_deg, raan_deg, argp_deg, ta_deg, radial_altitude_km;
};
StateReport report_state(const State& x);

/// One-period averages of the osculating elements (astro::mean_elements_one_period).
struct MeanElementsReport {
  double a_km, e, i_deg, raan_deg, argp_deg;
  double window_start_s, window_end_s;  ///< s from the start
};

/// The state at the start or the end of a run.
struct StateAt {
  double t_s = 0.0;
  State x{};
  StateReport osculating{};
  std::optional<MeanElementsReport> mean;  ///< over the first or the last orbital period
};

/// One output sample (t = 0, each output step, the end; a repeated end time once).
struct RunSample {
  double t_s;
  State x;
};

/// Dependent variables (`[output] dependent = true`, host/dependent.hpp): one row per sampled instant.
struct DependentSamples {
  std::vector<std::string> columns;  ///< the names after epoch_utc,t_s (dependent_columns())
  std::vector<double> t_s;
  std::vector<std::vector<double>> rows;  ///< rows[k][c]: column c at t_s[k]
};

/// What is fixed before the propagation starts: the scenario and the models composed for it.
struct RunInfo {
  std::string scenario;       ///< the scenario's name
  std::string scenario_file;  ///< its file name (no folder)
  std::string object_name;    ///< OEM OBJECT_NAME: [spacecraft] name, else the scenario name
  std::string object_id = "UNKNOWN";
  std::string epoch_utc;  ///< as written in the scenario
  double t0_tt_s = 0.0;   ///< TT seconds since J2000 of t = 0
  double duration_requested_s = 0.0;
  double output_step_s = 0.0;  ///< [propagation] output_step_s (0: not set)
  struct Integrator {
    std::string name;
    double rel_tol = 0.0, abs_tol_si = 0.0;
    bool shadow_events = false, switch_events = false;
  } integrator;
  std::string attitude_law, optics_preset;
  struct Plugin {
    std::string model, plugin, version, file, build_id;  ///< file: name only
  };
  std::vector<Plugin> plugins;
  std::string sun_ephemeris, earth_rotation, shadow;
  /// When the run started, UTC "YYYY-MM-DDTHH:MM:SS" (summary created_utc, OEM CREATION_DATE).
  std::string created_utc;

  /// ISO-8601 UTC (ms) of t_s seconds from the start.
  std::string epoch_at(double t_s) const;
};

struct RunResult {
  RunInfo info;
  RunStatus status = RunStatus::kCompleted;
  std::string message;  ///< why a run ended early (empty when completed)
  double t_end_s = 0.0;
  StateAt initial, final;

  // The headline: h = a − R⊕ of the osculating elements (as the sweeps), i against the GCRF equator.
  double altitude_change_km = 0.0;  ///< Δ(a − R⊕)
  double semi_major_axis_change_km = 0.0;
  double inclination_change_deg = 0.0;
  std::optional<double> mean_altitude_change_km;  ///< Δ of the mean a; none without both mean states
  std::string mean_elements_reason;               ///< why there are none (empty when both exist)

  long long steps = 0, function_evaluations = 0, integrator_events = 0;
  double run_time_s = 0.0;

  std::vector<radiation::EclipseEvent> eclipse_events;  ///< in time order
  radiation::EclipseTotals eclipses;

  std::vector<RunSample> trajectory;  ///< every output sample (RunOptions::keep_trajectory)
  DependentSamples dependent;         ///< empty unless [output] dependent

  bool completed() const { return status == RunStatus::kCompleted; }
};

/// What summary.json holds.
nlohmann::json summary_json(const RunResult& r);

}  // namespace sailforce::host
