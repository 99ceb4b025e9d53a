// The choice of writers ([output] formats), replay of a finished result, and what the writers share.
#include <sailforce/host/outputs.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/utc_text.hpp>
#include <sailforce/constants.hpp>

#include <algorithm>
#include <limits>

namespace sailforce::host {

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

std::string RunInfo::epoch_at(double t_s) const {
  // Each output row asks for its epoch once per writer (CSV, then OEM), one after the other: the
  // last text is kept, so a row's epoch is converted once whatever the number of writers, and
  // through a TT − UTC table rather than ERFA's calendar routines (astro/utc_text.hpp: the same
  // characters). Per thread: sweeps run cases side by side.
  struct Last {
    double tt_s = std::numeric_limits<double>::quiet_NaN();
    std::string text;
    astro::UtcMillisecondText converter;
  };
  thread_local Last last;
  const double tt_s = t0_tt_s + t_s;
  if (!(tt_s == last.tt_s)) {
    last.text = last.converter.at(tt_s);
    last.tt_s = tt_s;
  }
  return last.text;
}

std::vector<std::unique_ptr<RunWriter>> make_writers(const Scenario::Output& output) {
  std::vector<std::unique_ptr<RunWriter>> w;
  if (output.events) w.push_back(make_events_writer());
  if (output.csv) w.push_back(make_trajectory_csv_writer());
  if (output.oem) w.push_back(make_oem_writer());
  if (output.dependent && output.write_dependent) w.push_back(make_dependent_writer());
  w.push_back(make_summary_writer());  // last: a summary on disk means every other file is
  return w;
}

std::string replay(const RunResult& r, RunWriter& w) {
  w.begin(r.info);
  for (const RunSample& s : r.trajectory) w.sample(s);
  w.dependent_columns(r.dependent.columns);
  for (std::size_t k = 0; k < r.dependent.t_s.size(); ++k) w.dependent(r.dependent.t_s[k], r.dependent.rows[k]);
  for (const radiation::EclipseEvent& e : r.eclipse_events) w.event(e);
  std::string text = w.end(r);
  for (const TextPatch& p : w.patches()) text.replace(p.offset, p.bytes.size(), p.bytes);
  return text;
}

}  // namespace sailforce::host
