#include "solar_electric.hpp"

#include <cmath>

namespace solar_electric {

Settings parse_settings(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx) {
  cfg.allow_only({"model", "thrust_mN", "direction", "sunlit_only"});
  Settings s;
  const double thrust_mN = cfg.number_or("thrust_mN", 1.0);
  cfg.require(thrust_mN > 0.0 && thrust_mN <= 1e4, "thrust_mN", "must be in (0, 10000] mN");
  s.thrust_n = 1e-3 * thrust_mN;
  s.prograde = cfg.choice("direction", {"prograde", "retrograde"}, "prograde") == "prograde";
  s.sunlit_only = cfg.boolean_or("sunlit_only", true);

  // The mass comes from the spacecraft the host parsed and checked (> 0 when given). A
  // spacecraft described by its characteristic acceleration alone has none: say what to write.
  if (!ctx.craft.mass_kg)
    ctx.spacecraft.fail("mass_kg", "missing: thrust.solar-electric needs the spacecraft's mass_kg in [spacecraft]");
  s.mass_kg = *ctx.craft.mass_kg;
  return s;
}

Eigen::Vector3d thrust_acceleration_mps2(const Settings& s, const Eigen::Vector3d& v_mps, double shadow_factor) {
  const double speed = v_mps.norm();
  if (speed == 0.0) return Eigen::Vector3d::Zero();
  const double nu = s.sunlit_only ? shadow_factor : 1.0;
  return (s.prograde ? 1.0 : -1.0) * s.thrust_n / s.mass_kg * nu / speed * v_mps;
}

SolarElectricThrust::SolarElectricThrust(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx)
    : s_(parse_settings(cfg, ctx)) {
  // The logger is the host's (shared sinks and level); the PluginContext itself is not kept.
  if (ctx.logger)
    ctx.logger->debug("T = {} N, m = {} kg, {}, {}", s_.thrust_n, s_.mass_kg, s_.prograde ? "prograde" : "retrograde",
                      s_.sunlit_only ? "in sunlight only" : "in shadow too");
}

sailforce::EvalNeeds SolarElectricThrust::needs() const {
  return s_.sunlit_only ? sailforce::EvalNeeds::kShadowFactor : sailforce::EvalNeeds::kNone;
}

Eigen::Vector3d SolarElectricThrust::acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const {
  return thrust_acceleration_mps2(s_, ctx.v_gcrf_mps, ctx.shadow_factor);
}

void SolarElectricThrust::diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const {
  const double nu = s_.sunlit_only ? ctx.shadow_factor : 1.0;
  out.scalar("thrust_n", s_.thrust_n * nu);
  out.scalar("shadow_factor", ctx.shadow_factor);
  out.vector("a_thrust_gcrf_mps2", acceleration_gcrf_mps2(ctx));
}

}  // namespace solar_electric
