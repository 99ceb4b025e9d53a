// The grid of a sweep and what is computed on it: its cases and their ids, the scenario tree of
// one case, the sun-synchronous inclination of an altitude, and the statistics of the report
// (Eq. 32's relative error, the median).
#include "sweep_internal.hpp"

#include <sailforce/constants.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sailforce::host {

std::vector<SweepCase> expand_cases(const SweepSpec& spec) {
  std::vector<SweepCase> out;
  const bool has_alt = !spec.altitude_km.empty();
  const std::vector<double> alts = has_alt ? spec.altitude_km : std::vector<double>{0.0};
  for (const auto& m : spec.models)
    for (double h : alts)
      for (const auto& law : spec.laws)
        for (const auto& start : spec.start_utc)
          for (double l : spec.ltan_h) {
            SweepCase c;
            c.ltan_h = l;
            c.has_altitude = has_alt;
            c.altitude_km = h;
            c.start_utc = start;
            c.law = law;
            c.model = m.label;
            const std::string hours = exact_decimal(l);
            const std::string padded = (hours.find('.') == 1 || hours.size() == 1 ? "0" : "") + hours;
            c.id = (has_alt ? "alt=" + exact_decimal(h) + "|" : std::string()) + "ltan=" + padded + "|start=" + start +
                   "|law=" + law + "|model=" + m.label;
            out.push_back(std::move(c));
          }
  return out;
}

double sun_synchronous_inclination_deg(double altitude_km) {
  const double a = kEarthRadius_m + altitude_km * 1e3;
  const double node_rate = 2.0 * kPi / (365.2422 * 86400.0);  // rad/s: the mean Sun's
  const double cos_i = -(2.0 / 3.0) * node_rate * std::pow(a, 3.5) /
                       (kEarthJ2 * kEarthRadius_m * kEarthRadius_m * std::sqrt(kEarthMu_m3ps2));
  if (!(std::abs(cos_i) <= 1.0))
    throw ConfigError(
        fmt::format("no sun-synchronous circular orbit at {} km under J2 (cos i = {:.4f}); use "
                    "[grid] inclination = \"base\"",
                    exact_decimal(altitude_km), cos_i));
  return std::acos(cos_i) / kDegToRad;
}

double relative_error(double reference_final, double model_final, double initial) {
  const double den = std::abs(reference_final - initial);
  if (den == 0.0) return std::nan("");
  return std::abs(reference_final - model_final) / den;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string metric_for_law(const std::string& law) { return law == "inclination-change" ? "inclination" : "altitude"; }

namespace detail {

std::string case_context(const SweepSpec& spec, const SweepCase& c, const std::string& what) {
  return spec.file.string() + ": case " + c.id + ": " + what;
}

ConfigNode case_tree(const SweepSpec& spec, const SweepCase& c) {
  ConfigNode root = spec.base_root;
  root.set("name", ConfigNode::string(spec.name));
  SourcePosition start_pos;
  for (std::size_t i = 0; i < spec.start_utc.size() && i < spec.start_utc_pos.size(); ++i)
    if (spec.start_utc[i] == c.start_utc) start_pos = spec.start_utc_pos[i];
  ConfigNode epoch = ConfigNode::table(start_pos);
  epoch.set("utc", ConfigNode::string(c.start_utc, start_pos));
  root.set("epoch", epoch);
  if (ConfigNode* orbit = root.find("orbit")) {
    ConfigNode o = ConfigNode::table(orbit->position());
    for (const auto& [k, v] : orbit->entries()) {
      if (k == "raan_deg" || k == "ltan_h") continue;
      if (c.has_altitude && (k == "semi_major_axis_km" || k == "altitude_km")) continue;
      if (c.has_altitude && spec.sun_synchronous && k == "inclination_deg") continue;
      o.set(k, v);
    }
    o.set("ltan_h", ConfigNode::number(c.ltan_h));
    if (c.has_altitude) {
      o.set("altitude_km", ConfigNode::number(c.altitude_km));
      if (spec.sun_synchronous)
        o.set("inclination_deg", ConfigNode::number(sun_synchronous_inclination_deg(c.altitude_km)));
    }
    *orbit = o;
  }
  if (ConfigNode* att = root.find("attitude")) {
    att->set("law", ConfigNode::string(c.law));
    // Keys of another law (e.g. `direction`) would be rejected by this one.
    if (c.law != "inclination-change" && att->find("direction")) {
      ConfigNode a = ConfigNode::table(att->position());
      for (const auto& [k, v] : att->entries())
        if (k != "direction") a.set(k, v);
      *att = a;
    }
  }
  for (const auto& m : spec.models)
    if (m.label == c.model && (!m.forces.empty() || !m.replaces.empty())) {
      ConfigNode* forces = root.find("forces");
      if (!forces) forces = &root.set("forces", ConfigNode::array());
      ConfigNode kept = ConfigNode::array(forces->position());
      for (const auto& f : forces->items()) {
        const ConfigNode* name = f.find("model");
        const bool replaced = name && name->kind() == ConfigNode::Kind::kString &&
                              std::find(m.replaces.begin(), m.replaces.end(), name->as_string()) != m.replaces.end();
        if (!replaced) kept.push_back(f);
      }
      for (const auto& f : m.forces) kept.push_back(f);
      *forces = kept;
    }
  ConfigNode* prop = root.find("propagation");
  if (!prop && !spec.propagation_overrides.entries().empty()) prop = &root.set("propagation", ConfigNode::table());
  if (prop)
    for (const auto& [k, v] : spec.propagation_overrides.entries()) prop->set(k, v);
  ConfigNode out = ConfigNode::table();
  out.set("csv", ConfigNode::boolean(false));
  out.set("oem", ConfigNode::boolean(false));
  root.set("output", out);
  return root;
}

}  // namespace detail
}  // namespace sailforce::host
