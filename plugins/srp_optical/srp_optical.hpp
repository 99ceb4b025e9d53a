#pragma once
/// \file
/// `srp.optical`: optical solar radiation pressure on a two-sided flat sail (model.md §3, paper
/// Eqs. 2–6), scaled by the host's shadow factor ν (EvalContext::shadow_factor, [environment] shadow).

#include <sailforce/config.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/eval_context.hpp>
#include <sailforce/plugin_context.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/optics.hpp>

#include <Eigen/Core>

namespace sailforce::srp_optical {

struct SrpSettings {
  radiation::OpticalSail sail;
  double a_c_mps2 = 4.5e-5;         ///< characteristic acceleration at 1 AU
  bool scale_sun_distance = false;  ///< multiply by (1 AU / d)² (off in the paper)
};

/// Keys of the [[forces]] table: scale_sun_distance (bool). Optics and a_c come from the typed
/// spacecraft (ctx.craft). The former `shadow` key is refused, naming [environment] shadow.
SrpSettings parse_srp_settings(const ConfigView& cfg, const PluginContext& ctx);

/// (1 AU / d)² for the Sun–sail distance d, or 1 when scaling is off.
inline double sun_distance_scale(const SrpSettings& s, const EvalContext& ctx) {
  if (!s.scale_sun_distance) return 1.0;
  const double d2 = (ctx.r_gcrf_m - ctx.r_sun_gcrf_m).squaredNorm();
  return kAstronomicalUnit_m * kAstronomicalUnit_m / d2;
}

/// a_SRP = ν (a_c/2) F(ŝ) [m/s²], GCRF, ν = ctx.shadow_factor. Zero when the Sun is behind the sail (n̂·ŝ < 0 lights
/// the back face, which F handles with the back's coefficients). Inline into the model's right-hand
/// side: a dozen flops, less than the call.
[[gnu::always_inline]] inline Eigen::Vector3d srp_acceleration_gcrf_mps2(const SrpSettings& s,
                                                                         const radiation::SailResponse& response,
                                                                         const EvalContext& ctx) {
  const double nu = ctx.shadow_factor;
  if (nu == 0.0) return Eigen::Vector3d::Zero();
  return radiation::srp_acceleration_mps2(response, s.a_c_mps2, ctx.n_hat_gcrf(), ctx.s_hat_gcrf, nu,
                                          sun_distance_scale(s, ctx));
}

}  // namespace sailforce::srp_optical
