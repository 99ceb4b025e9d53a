// summary.json: the run's status, headline numbers, states, counts and provenance.
#include <sailforce/host/outputs.hpp>

namespace sailforce::host {
namespace {

nlohmann::json elements_json(const StateReport& r) {
  return {{"semi_major_axis_km", r.a_km},
          {"eccentricity", r.e},
          {"inclination_deg", r.i_deg},
          {"raan_deg", r.raan_deg},
          {"arg_perigee_deg", r.argp_deg},
          {"true_anomaly_deg", r.ta_deg},
          {"radial_altitude_km", r.radial_altitude_km}};
}

nlohmann::json mean_json(const std::optional<MeanElementsReport>& m) {
  if (!m) return nullptr;
  return {{"a_km", m->a_km},
          {"e", m->e},
          {"i_deg", m->i_deg},
          {"raan_deg", m->raan_deg},
          {"argp_deg", m->argp_deg},
          {"window_start_s", m->window_start_s},
          {"window_end_s", m->window_end_s}};
}

class SummaryWriter final : public RunWriter {
 public:
  std::string_view file_name() const override { return "summary.json"; }
  std::string end(const RunResult& r) override { return summary_json(r).dump(2) + "\n"; }
};

}  // namespace

nlohmann::json summary_json(const RunResult& r) {
  const RunInfo& info = r.info;
  nlohmann::json j;
  j["scenario"] = info.scenario;
  j["scenario_file"] = info.scenario_file;
  j["status"] = std::string(to_string(r.status));
  if (!r.message.empty()) j["message"] = r.message;
  j["epoch_utc"] = info.epoch_utc;
  j["final_epoch_utc"] = info.epoch_at(r.t_end_s);
  j["duration_requested_days"] = info.duration_requested_s / 86400.0;
  j["duration_done_days"] = r.t_end_s / 86400.0;
  j["initial"] = elements_json(r.initial.osculating);
  j["final"] = elements_json(r.final.osculating);
  j["altitude_change_km"] = r.altitude_change_km;
  j["semi_major_axis_change_km"] = r.semi_major_axis_change_km;
  j["inclination_change_deg"] = r.inclination_change_deg;
  nlohmann::json mean = {{"initial", mean_json(r.initial.mean)}, {"final", mean_json(r.final.mean)}};
  if (!r.initial.mean || !r.final.mean) mean["reason"] = r.mean_elements_reason;
  j["mean_elements"] = mean;
  j["mean_altitude_change_km"] =
      r.mean_altitude_change_km ? nlohmann::json(*r.mean_altitude_change_km) : nlohmann::json(nullptr);
  j["eclipses"] = {{"penumbra_entries", r.eclipses.penumbra_entries},
                   {"umbra_entries", r.eclipses.umbra_entries},
                   {"time_in_shadow_s", r.eclipses.time_in_shadow_s},
                   {"time_in_umbra_s", r.eclipses.time_in_umbra_s}};
  const State& x = r.final.x;
  j["final_state_gcrf"] = {{"position_km", {x[0] / 1e3, x[1] / 1e3, x[2] / 1e3}},
                           {"velocity_km_s", {x[3] / 1e3, x[4] / 1e3, x[5] / 1e3}}};
  j["integrator"] = {{"name", info.integrator.name},
                     {"rel_tol", info.integrator.rel_tol},
                     {"abs_tol_si", info.integrator.abs_tol_si},
                     {"shadow_events", info.integrator.shadow_events},
                     {"switch_events", info.integrator.switch_events}};
  j["steps"] = r.steps;
  j["function_evaluations"] = r.function_evaluations;
  j["events"] = r.integrator_events;
  j["run_time_s"] = r.run_time_s;
  j["attitude_law"] = info.attitude_law;
  j["optics_preset"] = info.optics_preset;
  nlohmann::json plugins = nlohmann::json::array();
  for (const RunInfo::Plugin& p : info.plugins)
    plugins.push_back(
        {{"model", p.model}, {"plugin", p.plugin}, {"version", p.version}, {"file", p.file}, {"build_id", p.build_id}});
  j["plugins"] = plugins;
  j["environment"] = {
      {"sun_ephemeris", info.sun_ephemeris}, {"earth_rotation", info.earth_rotation}, {"shadow", info.shadow}};
  j["created_utc"] = r.info.created_utc;
  j["sailforce_version"] = SAILFORCE_VERSION;
  return j;
}

std::unique_ptr<RunWriter> make_summary_writer() { return std::make_unique<SummaryWriter>(); }

}  // namespace sailforce::host
