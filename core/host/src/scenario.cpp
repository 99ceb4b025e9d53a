#include <sailforce/host/scenario.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/host/stepper.hpp>
#include <sailforce/host/toml_reader.hpp>
#include <sailforce/io/names.hpp>
#include <sailforce/radiation/optics.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace sailforce::host {

ConfigView Scenario::spacecraft() const { return root_view().child("spacecraft"); }
ConfigView Scenario::attitude() const { return root_view().child("attitude"); }

std::vector<ConfigView> Scenario::forces() const {
  std::vector<ConfigView> out;
  const ConfigNode* arr = root.find("forces");
  if (!arr) return out;
  for (std::size_t i = 0; i < arr->items().size(); ++i) {
    const ConfigNode& t = arr->items()[i];
    const ConfigNode* m = t.find("model");
    const std::string model = (m && m->kind() == ConfigNode::Kind::kString) ? m->as_string() : "?";
    out.emplace_back(&t, "forces[" + std::to_string(i) + "] (" + model + ")");
  }
  return out;
}

std::vector<std::string> Scenario::force_model_names() const {
  std::vector<std::string> out;
  for (const auto& f : forces()) out.push_back(f.text("model"));
  return out;
}

namespace {

constexpr double kMaxOrbitRadius_m = 1e11;  // 1e8 km
constexpr double kSpeedOfLight_mps = 299792458.0;

void parse_epoch(Scenario& sc, const ConfigView& epoch) {
  if (!epoch.valid()) sc.root_view().fail("epoch", "missing table [epoch] with utc = \"YYYY-MM-DDThh:mm:ss\"");
  epoch.allow_only({"utc"});
  sc.epoch_utc = epoch.text("utc");
  try {
    sc.t0_tt_s = astro::utc_iso_to_tt_seconds_j2000(sc.epoch_utc);
    sc.tt_minus_utc_s = astro::tt_minus_utc_s(sc.t0_tt_s);
  } catch (const std::exception& e) {
    epoch.fail("utc", e.what());
  }
}

void parse_orbit(Scenario& sc, const ConfigView& orbit) {
  if (!orbit.valid()) sc.root_view().fail("orbit", "missing table [orbit]");
  InitialOrbit& o = sc.orbit;
  if (orbit.has("position_km") || orbit.has("velocity_km_s")) {
    orbit.allow_only({"position_km", "velocity_km_s"});
    const Eigen::Vector3d r = orbit.vector3("position_km") * 1e3;
    const Eigen::Vector3d v = orbit.vector3("velocity_km_s") * 1e3;
    orbit.require(r.norm() > kEarthRadius_m, "position_km", "must be above the Earth's surface (|r| > 6378.1363 km)");
    // Bounds that keep the state finite and meaningful (1e8 km: 65 times the Earth's Hill sphere).
    orbit.require(r.norm() < kMaxOrbitRadius_m, "position_km", "must be within 1e8 km of the Earth (|r| < 1e8 km)");
    orbit.require(v.norm() < kSpeedOfLight_mps, "velocity_km_s", "must be below the speed of light");
    // The summary reports osculating elements of the start and the end: a state that has none
    // (v = 0, v parallel to r) must be refused here, not after the whole propagation.
    try {
      (void)astro::cartesian_to_elements({r, v}, kEarthMu_m3ps2);
    } catch (const std::exception& e) {
      orbit.fail("velocity_km_s", std::string("the state gives no orbit: ") + e.what());
    }
    o.from_elements = false;
    o.state = {r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
    return;
  }
  orbit.allow_only({"semi_major_axis_km", "altitude_km", "eccentricity", "inclination_deg", "raan_deg", "ltan_h",
                    "ltan_frame", "arg_perigee_deg", "true_anomaly_deg"});
  if (orbit.has("semi_major_axis_km") == orbit.has("altitude_km"))
    orbit.fail("semi_major_axis_km",
               "give exactly one of semi_major_axis_km or altitude_km (circular-orbit altitude "
               "above the 6378.1363 km sphere)");
  o.semi_major_axis_m = orbit.has("semi_major_axis_km") ? orbit.number("semi_major_axis_km") * 1e3
                                                        : kEarthRadius_m + orbit.number("altitude_km") * 1e3;
  orbit.require(o.semi_major_axis_m < kMaxOrbitRadius_m,
                orbit.has("semi_major_axis_km") ? "semi_major_axis_km" : "altitude_km",
                "must give an orbit within 1e8 km of the Earth (a < 1e8 km)");
  o.eccentricity = orbit.number_or("eccentricity", 0.0);
  orbit.require(o.eccentricity >= 0.0 && o.eccentricity < 1.0, "eccentricity", "must be in [0, 1) (elliptic orbits)");
  orbit.require(o.semi_major_axis_m * (1.0 - o.eccentricity) > kEarthRadius_m,
                orbit.has("semi_major_axis_km") ? "semi_major_axis_km" : "altitude_km",
                "perigee must be above the Earth's surface (a (1 - e) > 6378.1363 km)");
  const double inc = orbit.number("inclination_deg");
  orbit.require(inc >= 0.0 && inc <= 180.0, "inclination_deg", "must be in [0, 180]");
  o.inclination_rad = inc * kDegToRad;
  if (orbit.has("raan_deg") == orbit.has("ltan_h"))
    orbit.fail("raan_deg", "give exactly one of raan_deg or ltan_h (local time of the ascending node, hours)");
  if (orbit.has("ltan_h")) {
    o.ltan_h = orbit.number("ltan_h");
    orbit.require(o.ltan_h >= 0.0 && o.ltan_h < 24.0, "ltan_h", "must be in [0, 24)");
    o.raan_from_ltan = true;
    o.raan_rad = astro::ltan_to_raan_rad(o.ltan_h, sc.t0_tt_s);
    // "j2000": the same frame as "gcrf" here (GCRF is treated as J2000 throughout).
    o.ltan_frame = orbit.choice(
        "ltan_frame", {{"gcrf", LtanFrame::kGcrf}, {"j2000", LtanFrame::kGcrf}, {"of-date", LtanFrame::kOfDate}},
        LtanFrame::kGcrf);
  } else {
    if (orbit.has("ltan_frame"))
      orbit.fail("ltan_frame", "applies to an orbit given by ltan_h only (raan_deg is a GCRF node)");
    o.raan_rad = orbit.number("raan_deg") * kDegToRad;
  }
  o.arg_perigee_rad = orbit.number_or("arg_perigee_deg", 0.0) * kDegToRad;
  o.true_anomaly_rad = orbit.number_or("true_anomaly_deg", 0.0) * kDegToRad;
  const char* a_key = orbit.has("semi_major_axis_km") ? "semi_major_axis_km" : "altitude_km";
  astro::KeplerElements el{o.semi_major_axis_m, o.eccentricity,    o.inclination_rad,
                           o.raan_rad,          o.arg_perigee_rad, o.true_anomaly_rad};
  astro::CartesianState cs;
  try {
    cs = astro::elements_to_cartesian(el, kEarthMu_m3ps2);
  } catch (const std::exception& e) {
    orbit.fail(a_key, std::string("the elements give no valid state: ") + e.what());
  }
  if (o.ltan_frame == LtanFrame::kOfDate) {
    // The elements are of the mean equator and equinox of date: the node sits at the LTAN from the
    // mean Sun and the inclination is to the equator of date; the propagation frame is GCRF.
    cs.r_m = astro::mean_of_date_to_gcrf(cs.r_m, sc.t0_tt_s);
    cs.v_mps = astro::mean_of_date_to_gcrf(cs.v_mps, sc.t0_tt_s);
  }
  o.state = {cs.r_m.x(), cs.r_m.y(), cs.r_m.z(), cs.v_mps.x(), cs.v_mps.y(), cs.v_mps.z()};
  const double r0 = cs.r_m.norm();
  orbit.require(r0 > kEarthRadius_m, "true_anomaly_deg", "initial position is below the Earth's surface");
}

void parse_propagation(Scenario& sc, const ConfigView& p) {
  if (!p.valid()) sc.root_view().fail("propagation", "missing table [propagation] (duration_days is required)");
  p.allow_only({"duration_days", "integrator", "rel_tol", "abs_tol", "output_step_s", "initial_step_s", "shadow_events",
                "switch_events", "max_steps", "min_step_s", "min_altitude_km"});
  PropagationSettings& s = sc.propagation;
  const double days = p.number("duration_days");
  p.require(days > 0.0 && days <= 3650.0, "duration_days", "must be in (0, 3650]");
  s.duration_s = days * kSecondsPerDay;
  // UTC, leap seconds and the Earth rotation cover UTC years 1960-2100: so must the whole arc,
  // with a day's margin for the last step's overshoot (else the run would fail half-way).
  try {
    (void)astro::tt_seconds_to_utc_iso(sc.t0_tt_s + s.duration_s + kSecondsPerDay, 0);
  } catch (const std::exception&) {
    p.fail("duration_days", "the run from " + sc.epoch_utc +
                                " would end after 2100-12-30, outside the UTC years 1960-2100 that the time scales "
                                "and the Earth rotation cover");
  }
  s.integrator = p.choice("integrator", integrator_options(), Integrator::kDp54);
  s.rel_tol = p.number_or("rel_tol", 1e-12);
  p.require(s.rel_tol > 0.0 && s.rel_tol < 1.0, "rel_tol", "must be in (0, 1)");
  s.abs_tol = p.number_or("abs_tol", 1e-9);
  p.require(s.abs_tol > 0.0, "abs_tol", "must be > 0 (SI: m and m/s)");
  s.output_step_s = p.number_or("output_step_s", 60.0);
  p.require(s.output_step_s >= 0.0, "output_step_s", "must be >= 0 (0: every integrator step)");
  s.initial_step_s = p.number_or("initial_step_s", 10.0);
  p.require(s.initial_step_s > 0.0, "initial_step_s", "must be > 0");
  s.shadow_events = p.boolean_or("shadow_events", false);
  s.switch_events = p.boolean_or("switch_events", false);
  s.max_steps = p.integer_or("max_steps", s.max_steps);
  p.require(s.max_steps > 0, "max_steps", "must be > 0");
  s.min_step_s = p.number_or("min_step_s", s.min_step_s);
  p.require(s.min_step_s > 0.0, "min_step_s", "must be > 0");
  s.min_altitude_m = p.number_or("min_altitude_km", 0.0) * 1e3;
  p.require(s.min_altitude_m >= 0.0, "min_altitude_km", "must be >= 0");
}

void parse_environment(Scenario& sc, const ConfigView& e) {
  if (!e.valid()) return;
  e.allow_only({"sun_ephemeris", "earth_rotation", "shadow"});
  EnvironmentSettings& env = sc.environment;
  env.sun_ephemeris = e.choice("sun_ephemeris", sun_ephemeris_options(), astro::SunEphemeris::kErfaEpv00);
  env.earth_rotation = e.choice("earth_rotation", earth_rotation_options(), astro::EarthRotationModel::kGmst);
  env.shadow = e.choice("shadow", shadow_options(), Shadow::kConicalHard);
}

// The scenario name is the default output folder (results/<name>): one path component, so that
// "..", "../x", "a/b" or "" can never write outside results/.
void parse_name(Scenario& sc, const ConfigView& top, const std::filesystem::path& file) {
  sc.name = top.text_or("name", file.stem().string());
  if (const auto problem = io::file_component_problem(sc.name)) {
    const std::string rule = "cannot be the output folder name results/<name>: " + *problem +
                             " (one path component of 1-200 bytes: no '/', '\\', control character, "
                             "not \".\" or \"..\")";
    top.fail("name", top.has("name") ? rule : "missing, and the file stem " + rule);
  }
}

// The OEM's OBJECT_NAME and OBJECT_ID: one line (a newline would inject header lines such as a
// second REF_FRAME), and not empty (CCSDS requires a value).
void parse_object_name(Scenario& sc, const ConfigView& spacecraft) {
  sc.object_name = spacecraft.text_or("name", sc.name);
  if (sc.object_name.empty()) spacecraft.fail("name", "must not be empty (it is the OEM OBJECT_NAME)");
  if (const auto problem = io::single_line_problem(sc.object_name))
    spacecraft.fail("name", "cannot be the OEM OBJECT_NAME: " + *problem + " (one line of 1-200 bytes)");
  sc.object_id = spacecraft.text_or("object_id", "UNKNOWN");
  if (sc.object_id.empty()) spacecraft.fail("object_id", "must not be empty (it is the OEM OBJECT_ID)");
  if (const auto problem = io::single_line_problem(sc.object_id))
    spacecraft.fail("object_id", "cannot be the OEM OBJECT_ID: " + *problem + " (one line of 1-200 bytes)");
}

// Every [[forces]] table is one term of the sum of accelerations: the same model in two tables
// would add its force twice, which no scenario means (combine the keys in one table).
void check_forces(const ConfigView& top, const ConfigNode& forces) {
  std::map<std::string, const ConfigNode*> seen;  // model name -> its `model` value
  for (std::size_t i = 0; i < forces.items().size(); ++i) {
    const ConfigNode& t = forces.items()[i];
    const ConfigView v(&t, "forces[" + std::to_string(i) + "]");
    if (t.kind() != ConfigNode::Kind::kTable) top.fail("forces", "must be an array of tables: write [[forces]]");
    const std::string model = v.text("model");
    if (const auto problem = io::single_line_problem(model)) v.fail("model", "is not a model name: " + *problem);
    const ConfigNode* node = t.find("model");
    const auto [it, fresh] = seen.emplace(model, node);
    if (!fresh) {
      const SourcePosition& first = it->second->position();
      v.fail("model", "listed twice: also in an earlier [[forces]] table" +
                          (first.line > 0 ? " at " + first.file + ":" + std::to_string(first.line) : std::string()) +
                          "; each table adds its force to the sum, so the force would count twice (put all of the "
                          "model's keys in one table)");
    }
  }
}

// [output] dependent_step_s: dependent.csv is sampled from the run's output samples, so its step
// is a whole multiple of output_step_s (with output_step_s = 0, every sample: the key must be absent).
void parse_dependent_step(Scenario& sc, const ConfigView& out) {
  const double out_step = sc.propagation.output_step_s;
  sc.output.dependent_step_s = out.number_or("dependent_step_s", out_step);
  const double d = sc.output.dependent_step_s;
  if (out.has("dependent_step_s") && out_step == 0.0)
    out.fail("dependent_step_s", "needs [propagation] output_step_s > 0 (with 0 every output sample is written)");
  if (!out.has("dependent_step_s")) return;
  out.require(std::isfinite(d) && d > 0.0, "dependent_step_s", "must be > 0 s");
  const double q = d / out_step;
  out.require(q >= 1.0 - 1e-9 && std::abs(q - std::round(q)) <= 1e-9 * q, "dependent_step_s",
              fmt::format("must be a whole multiple of [propagation] output_step_s = {} s", out_step));
}

// An error about one element of an array (its own line where the reader knows it), in the
// style of ConfigView::fail: `file:line: table: "key"[i] = value: rule`.
[[noreturn]] void fail_element(const ConfigView& table, std::string_view key, std::size_t i, const ConfigNode& item,
                               std::string_view rule) {
  const ConfigNode* array = table.node()->find(key);
  SourcePosition pos = item.position();
  if (pos.file.empty() || pos.line <= 0) pos = array->position().file.empty() ? table.position() : array->position();
  std::string msg = pos.file.empty() ? std::string()
                    : pos.line > 0   ? fmt::format("{}:{}: ", pos.file, pos.line)
                                     : pos.file + ": ";
  if (!table.path().empty()) msg += table.path() + ": ";
  msg += fmt::format("\"{}\"[{}] = {}: {}", key, i, io::clip_for_message(item.to_display()), rule);
  throw ConfigError(msg);
}

// [output] formats: the files written beside summary.json (always written, so not listed).
// Without the key: the older switches csv and oem (default true), events.csv, and dependent.csv
// when dependent = true: what every run wrote before the key existed.
void parse_output_formats(Scenario::Output& o, const ConfigView& out) {
  if (!out.has("formats")) {
    o.csv = out.boolean_or("csv", true);
    o.oem = out.boolean_or("oem", true);
    o.dependent = out.boolean_or("dependent", false);
    return;
  }
  for (const char* k : {"csv", "oem"})
    if (out.has(k))
      out.fail(k, fmt::format("cannot be given with formats: list \"{}\" in formats (or leave it out) instead", k));
  const ConfigNode& n = *out.node()->find("formats");
  if (n.kind() != ConfigNode::Kind::kArray) out.fail("formats", "must be an array of strings, e.g. [\"csv\", \"oem\"]");
  static const std::vector<std::string> kAllowed = {"csv", "oem", "events", "dependent"};
  const std::string allowed = "must be one of: csv, oem, events, dependent";
  std::vector<std::string> listed;
  for (std::size_t i = 0; i < n.items().size(); ++i) {
    const ConfigNode& item = n.items()[i];
    if (item.kind() != ConfigNode::Kind::kString) fail_element(out, "formats", i, item, "must be a string: " + allowed);
    const std::string& v = item.as_string();
    if (v == "summary")
      fail_element(out, "formats", i, item, "summary.json is always written: leave \"summary\" out (" + allowed + ")");
    if (std::find(kAllowed.begin(), kAllowed.end(), v) == kAllowed.end()) {
      const std::string near = nearest_spelling(v, kAllowed);
      fail_element(out, "formats", i, item, allowed + (near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
    }
    if (const auto it = std::find(listed.begin(), listed.end(), v); it != listed.end())
      fail_element(out, "formats", i, item,
                   fmt::format("listed twice (also formats[{}]); each format may appear once", it - listed.begin()));
    listed.push_back(v);
  }
  const auto has = [&](const char* f) { return std::find(listed.begin(), listed.end(), f) != listed.end(); };
  o.csv = has("csv");
  o.oem = has("oem");
  o.events = has("events");
  o.write_dependent = has("dependent");
  // Listing "dependent" asks for the variables; dependent = true without it computes them for
  // the result (Python's RunResult.dependent) and writes no file.
  o.dependent = out.boolean_or("dependent", o.write_dependent);
  if (o.write_dependent && !o.dependent)
    out.fail("dependent",
             "is false, but formats lists \"dependent\" (dependent.csv holds the dependent variables): drop one");
}

}  // namespace

Scenario scenario_from_tree(ConfigNode root, const std::filesystem::path& file) {
  Scenario sc;
  sc.file = file;
  sc.root = std::move(root);
  const ConfigView top = sc.root_view();
  top.allow_only({"name", "description", "epoch", "orbit", "spacecraft", "attitude", "forces", "propagation",
                  "environment", "output"});
  parse_name(sc, top, file);
  (void)top.text_or("description", "");  // free text, written nowhere: only its type is checked
  parse_epoch(sc, top.child("epoch"));
  parse_orbit(sc, top.child("orbit"));
  if (!top.has("spacecraft")) top.fail("spacecraft", "missing table [spacecraft]");
  parse_object_name(sc, top.child("spacecraft"));
  sc.craft = radiation::parse_spacecraft(top.child("spacecraft"));
  if (!top.has("attitude")) top.fail("attitude", "missing table [attitude] with law = \"...\"");
  (void)top.child("attitude");
  const ConfigNode* forces = sc.root.find("forces");
  if (!forces) top.fail("forces", "missing: add at least one [[forces]] table with model = \"...\"");
  if (forces->kind() != ConfigNode::Kind::kArray) top.fail("forces", "must be an array of tables: write [[forces]]");
  if (forces->items().empty()) top.fail("forces", "must contain at least one [[forces]] table");
  check_forces(top, *forces);
  parse_propagation(sc, top.child("propagation"));
  parse_environment(sc, top.child("environment"));
  if (const ConfigView out = top.child("output"); out.valid()) {
    out.allow_only({"csv", "oem", "dependent", "dependent_step_s", "plots", "formats"});
    parse_output_formats(sc.output, out);
    sc.output.plots = out.boolean_or("plots", false);
    parse_dependent_step(sc, out);
    if (sc.output.plots && !sc.output.csv)
      out.fail("plots", out.has("formats") ? "needs \"csv\" in formats (the plots read trajectory.csv)"
                                           : "needs csv = true (the plots read trajectory.csv)");
  }
  return sc;
}

Scenario load_scenario(const std::filesystem::path& file) { return scenario_from_tree(read_toml_file(file), file); }

}  // namespace sailforce::host

namespace sailforce::host {

std::optional<std::string> scenario_output_name(const std::filesystem::path& file) noexcept {
  try {
    const ConfigNode root = read_toml_file(file);
    const ConfigNode* name = root.find("name");
    std::string out = file.stem().string();
    if (name) {
      if (name->kind() != ConfigNode::Kind::kString) return std::nullopt;
      out = name->as_string();
    }
    if (io::file_component_problem(out)) return std::nullopt;
    return out;
  } catch (...) {
    return std::nullopt;  // unreadable or malformed: the name is not known
  }
}

}  // namespace sailforce::host
