#include "srp_optical.hpp"

#include <sailforce/constants.hpp>

namespace sailforce::srp_optical {

SrpSettings parse_srp_settings(const ConfigView& cfg, const PluginContext& ctx) {
  // The shadow is the scenario's, one setting for every model: a key per model would let two
  // models of one run see different shadows.
  if (cfg.has("shadow"))
    cfg.fail("shadow",
             "has moved to [environment] shadow, the one shadow setting for every model (\"conical-hard\", the "
             "default, \"conical\" or \"none\"): set it there and remove it here");
  cfg.allow_only({"model", "scale_sun_distance"});
  SrpSettings s;
  s.sail = ctx.craft.optics;
  s.a_c_mps2 = radiation::characteristic_acceleration_mps2(ctx.craft, ctx.spacecraft);
  s.scale_sun_distance = cfg.boolean_or("scale_sun_distance", false);
  return s;
}

double sun_distance_scale(const SrpSettings& s, const EvalContext& ctx) {
  if (!s.scale_sun_distance) return 1.0;
  const double d2 = (ctx.r_gcrf_m - ctx.r_sun_gcrf_m).squaredNorm();
  return kAstronomicalUnit_m * kAstronomicalUnit_m / d2;
}

Eigen::Vector3d srp_acceleration_gcrf_mps2(const SrpSettings& s, const radiation::SailResponse& response,
                                           const EvalContext& ctx) {
  const double nu = ctx.shadow_factor;
  if (nu == 0.0) return Eigen::Vector3d::Zero();
  return radiation::srp_acceleration_mps2(response, s.a_c_mps2, ctx.n_hat_gcrf(), ctx.s_hat_gcrf, nu,
                                          sun_distance_scale(s, ctx));
}

}  // namespace sailforce::srp_optical
