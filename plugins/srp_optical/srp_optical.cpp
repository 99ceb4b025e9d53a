#include "srp_optical.hpp"

#include <sailforce/constants.hpp>

namespace sailforce::srp_optical {

SrpSettings parse_srp_settings(const ConfigView& cfg, const ConfigView& spacecraft) {
  cfg.allow_only({"model", "shadow", "scale_sun_distance"});
  SrpSettings s;
  s.sail = radiation::parse_optical_sail(spacecraft);
  s.a_c_mps2 = radiation::parse_characteristic_acceleration_mps2(spacecraft);
  const std::string shadow = cfg.choice("shadow", {"conical-hard", "conical", "none"}, "conical-hard");
  s.shadow = shadow == "conical" ? ShadowUse::kConical : shadow == "none" ? ShadowUse::kNone : ShadowUse::kConicalHard;
  s.scale_sun_distance = cfg.boolean_or("scale_sun_distance", false);
  return s;
}

double shadow_factor(const SrpSettings& s, const EvalContext& ctx) {
  switch (s.shadow) {
    case ShadowUse::kConicalHard:
      return ctx.sunlit ? 1.0 : 0.0;
    case ShadowUse::kConical:
      return ctx.sun_fraction;
    case ShadowUse::kNone:
      return 1.0;
  }
  return 1.0;
}

double sun_distance_scale(const SrpSettings& s, const EvalContext& ctx) {
  if (!s.scale_sun_distance) return 1.0;
  const double d2 = (ctx.r_gcrf_m - ctx.r_sun_gcrf_m).squaredNorm();
  return kAstronomicalUnit_m * kAstronomicalUnit_m / d2;
}

Eigen::Vector3d srp_acceleration_gcrf_mps2(const SrpSettings& s, const radiation::SailResponse& response,
                                           const EvalContext& ctx) {
  const double nu = shadow_factor(s, ctx);
  if (nu == 0.0) return Eigen::Vector3d::Zero();
  return radiation::srp_acceleration_mps2(response, s.a_c_mps2, ctx.n_hat_gcrf(), ctx.s_hat_gcrf, nu,
                                          sun_distance_scale(s, ctx));
}

}  // namespace sailforce::srp_optical
