#include "prp_spherical_settings.hpp"

#include "flux_config.hpp"

namespace sailforce::prp_spherical {

SphericalPrpSettings parse_spherical_prp_settings(const ConfigView& cfg, const PluginContext& ctx) {
  std::vector<std::string> keys = flux_config_keys();
  keys.emplace_back("model");
  cfg.allow_only(keys);
  SphericalPrpSettings s;
  s.sail = ctx.craft.optics;
  s.a_c_mps2 = radiation::characteristic_acceleration_mps2(ctx.craft, ctx.spacecraft);
  s.flux = parse_flux_model(cfg, ctx);
  return s;
}

earth::FluxSplit flux_at(const earth::FluxModel& flux, const EvalContext& ctx) {
  return earth::planetary_flux(flux, ctx.r_gcrf_m, ctx.r_sun_gcrf_m, ctx.t_utc_s, &ctx.rot_itrf_from_gcrf);
}

void report_flux(const earth::FluxModel& flux, const earth::FluxSplit& s, DiagnosticSink& out) {
  out.text("flux_model", earth::flux_model_kind_name(flux.kind));
  out.scalar("flux_albedo_wpm2", s.albedo_wpm2);
  out.scalar("flux_infrared_wpm2", s.infrared_wpm2);
  out.scalar("flux_total_wpm2", s.total_wpm2());
}

}  // namespace sailforce::prp_spherical
