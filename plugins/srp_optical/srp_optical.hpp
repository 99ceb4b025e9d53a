#pragma once
/// \file
/// `srp.optical`: optical solar radiation pressure on a two-sided flat sail (model.md §3, paper
/// Eqs. 2–6), with the Earth's conical shadow.

#include <sailforce/config.hpp>
#include <sailforce/eval_context.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/optics.hpp>

#include <Eigen/Core>

#include <string>

namespace sailforce::srp_optical {

enum class ShadowUse {
  kConicalHard,  ///< ν = 0 in umbra and penumbra (the paper's choice; default)
  kConical,      ///< ν = visible fraction of the solar disk (penumbra fractional)
  kNone,         ///< ν = 1 always
};

struct SrpSettings {
  radiation::OpticalSail sail;
  double a_c_mps2 = 4.5e-5;  ///< characteristic acceleration at 1 AU
  ShadowUse shadow = ShadowUse::kConicalHard;
  bool scale_sun_distance = false;  ///< multiply by (1 AU / d)² (off in the paper)
};

/// Keys of the [[forces]] table: shadow ("conical-hard" | "conical" | "none"), scale_sun_distance
/// (bool). Optics and a_c come from [spacecraft].
SrpSettings parse_srp_settings(const ConfigView& cfg, const ConfigView& spacecraft);

/// The shadow factor ν this model applies at ctx.
double shadow_factor(const SrpSettings& s, const EvalContext& ctx);

/// (1 AU / d)² for the Sun–sail distance d, or 1 when scaling is off.
double sun_distance_scale(const SrpSettings& s, const EvalContext& ctx);

/// a_SRP = ν (a_c/2) F(ŝ) [m/s²], GCRF. Zero when the Sun is behind the sail (n̂·ŝ < 0 lights
/// the back face, which F handles with the back's coefficients).
Eigen::Vector3d srp_acceleration_gcrf_mps2(const SrpSettings& s, const radiation::SailResponse& response,
                                           const EvalContext& ctx);

}  // namespace sailforce::srp_optical
