#include "drag.hpp"

#include <sailforce/earth/geodesy.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace sailforce::drag {

Eigen::Vector3d corotating_relative_velocity_mps(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_mps,
                                                 double omega_radps) {
  // ω ẑ × r = ω (−y, x, 0)
  return v_mps - omega_radps * Eigen::Vector3d(-r_m.y(), r_m.x(), 0.0);
}

double projected_area_m2(double area_m2, const Eigen::Vector3d& n_hat, const Eigen::Vector3d& v_rel_mps) {
  const double speed = v_rel_mps.norm();
  return speed > 0.0 ? area_m2 * std::abs(n_hat.dot(v_rel_mps)) / speed : 0.0;
}

Eigen::Vector3d flat_plate_drag_mps2(double density_kg_m3, double drag_coefficient, double area_m2, double mass_kg,
                                     const Eigen::Vector3d& n_hat, const Eigen::Vector3d& v_rel_mps) {
  const double area_p = projected_area_m2(area_m2, n_hat, v_rel_mps);
  return -0.5 * density_kg_m3 * drag_coefficient * area_p / mass_kg * v_rel_mps.norm() * v_rel_mps;
}

DragSettings parse_drag_settings(const ConfigView& cfg, const PluginContext& ctx) {
  const ConfigView& spacecraft = ctx.spacecraft;
  cfg.allow_only(
      {"model", "atmosphere", "solar_activity", "harris_priester_exponent", "density_kg_m3", "rotating_atmosphere"});
  DragSettings s;
  s.atmosphere = cfg.choice("atmosphere",
                            {{"harris-priester", Atmosphere::kHarrisPriester},
                             {"exponential", Atmosphere::kExponential},
                             {"constant", Atmosphere::kConstant}},
                            Atmosphere::kHarrisPriester);
  // A key that the chosen atmosphere would ignore is an error, not a silent no-op.
  const auto only_with = [&](const char* key, Atmosphere a, const char* name) {
    if (cfg.has(key) && s.atmosphere != a) cfg.fail(key, std::string("applies only to atmosphere = \"") + name + "\"");
  };
  only_with("solar_activity", Atmosphere::kHarrisPriester, "harris-priester");
  only_with("harris_priester_exponent", Atmosphere::kHarrisPriester, "harris-priester");
  only_with("density_kg_m3", Atmosphere::kConstant, "constant");
  if (s.atmosphere == Atmosphere::kHarrisPriester) {
    s.activity =
        cfg.choice("solar_activity",
                   {{"low", SolarActivity::kLow}, {"mean", SolarActivity::kMean}, {"high", SolarActivity::kHigh}},
                   SolarActivity::kMean);
    s.hp_exponent = cfg.number_or("harris_priester_exponent", 6.0);
    cfg.require(s.hp_exponent >= 2.0 && s.hp_exponent <= 6.0, "harris_priester_exponent",
                "must be in [2, 6] (2: low-inclination orbits, 6: polar orbits)");
  }
  if (s.atmosphere == Atmosphere::kConstant) {
    s.constant_density_kg_m3 = cfg.number("density_kg_m3");
    cfg.require(s.constant_density_kg_m3 >= 0.0, "density_kg_m3", "must be >= 0");
  }
  s.rotating_atmosphere = cfg.boolean_or("rotating_atmosphere", true);

  // The spacecraft: C_D, area and mass. A spacecraft given by its characteristic acceleration
  // alone has no mass; a_c fixes only A/m for an ideal sail, and drag should not be derived from
  // an optical figure behind the user's back: ask for the mass instead.
  s.drag_coefficient = spacecraft.number_or("drag_coefficient", 2.2);
  spacecraft.require(s.drag_coefficient > 0.0 && s.drag_coefficient <= 10.0, "drag_coefficient",
                     "must be in (0, 10] (dimensionless; 2.2 is the usual flat-plate value)");
  // Mass and sail area as the host parsed them (each > 0 when given); drag_area_m2 is drag's own.
  if (!ctx.craft.mass_kg)
    spacecraft.fail("mass_kg",
                    "missing: the drag model needs the spacecraft mass [kg]; give mass_kg and "
                    "sail_area_m2 (they also define a_c) instead of characteristic_acceleration_mm_s2");
  s.mass_kg = *ctx.craft.mass_kg;
  if (spacecraft.has("drag_area_m2")) {
    s.area_m2 = spacecraft.number("drag_area_m2");
    spacecraft.require(s.area_m2 > 0.0, "drag_area_m2", "must be > 0");
  } else if (ctx.craft.sail_area_m2) {
    s.area_m2 = *ctx.craft.sail_area_m2;
  } else {
    spacecraft.fail("sail_area_m2",
                    "missing: the drag model needs the sail area [m^2] (sail_area_m2, or "
                    "drag_area_m2 for drag alone)");
  }
  return s;
}

DragState evaluate_drag(const DragSettings& s, const EvalContext& ctx) {
  DragState d;
  d.altitude_km = earth::geodetic_from_earth_fixed(ctx.rot_itrf_from_gcrf * ctx.r_gcrf_m).height_m / 1e3;
  switch (s.atmosphere) {
    case Atmosphere::kHarrisPriester:
      d.density_kg_m3 =
          harris_priester_density_kg_m3(d.altitude_km, ctx.r_gcrf_m, ctx.r_sun_gcrf_m, s.hp_exponent, s.activity);
      break;
    case Atmosphere::kExponential:
      d.density_kg_m3 = exponential_density_kg_m3(d.altitude_km);
      break;
    case Atmosphere::kConstant:
      d.density_kg_m3 = s.constant_density_kg_m3;
      break;
  }
  d.v_rel_mps = s.rotating_atmosphere
                    ? corotating_relative_velocity_mps(ctx.r_gcrf_m, ctx.v_gcrf_mps, kEarthRotationRate_radps)
                    : ctx.v_gcrf_mps;
  const Eigen::Vector3d n_hat = ctx.n_hat_gcrf();
  d.projected_area_m2 = projected_area_m2(s.area_m2, n_hat, d.v_rel_mps);
  d.acceleration_mps2 =
      flat_plate_drag_mps2(d.density_kg_m3, s.drag_coefficient, s.area_m2, s.mass_kg, n_hat, d.v_rel_mps);
  return d;
}

}  // namespace sailforce::drag
