#pragma once
/// \file
/// The inputs of one force evaluation, filled by the host once per right-hand-side call.

#include <Eigen/Core>

#include <cstdint>

namespace sailforce {

/// The EvalContext members a force model reads (ForceModel::needs()), beyond those the host
/// always fills: t_tt_s, t_utc_s, r_gcrf_m, v_gcrf_mps. A bit set; combine with `|`. The host
/// computes the union over the composed models at every right-hand-side call and leaves the
/// other members at their defaults (identity, zero, ν = 1, sunlit), so that a run pays only for
/// what its models use. Diagnostics (output steps, `sailprop eval`) always get everything.
enum class EvalNeeds : std::uint32_t {
  kNone = 0,
  kAttitude = 1u << 0,       ///< rot_gcrf_from_body (n_hat_gcrf())
  kSun = 1u << 1,            ///< r_sun_gcrf_m and s_hat_gcrf
  kSunlit = 1u << 2,         ///< sunlit
  kSunFraction = 1u << 3,    ///< sun_fraction
  kEarthPole = 1u << 4,      ///< only rot_itrf_from_gcrf.row(2), the Earth's spin axis in GCRF
  kEarthRotation = 1u << 5,  ///< rot_itrf_from_gcrf, every row
  kShadowFactor = 1u << 6,   ///< shadow_factor and sunlit (sun_fraction: ask for kSunFraction)
  /// Only rot_gcrf_from_body.col(2), the sail normal n̂ (n_hat_gcrf()), from
  /// AttitudeLaw::normal_gcrf(): the law's body x and y axes are not computed (columns 0 and 1
  /// keep the identity's). All a model of an axisymmetric sail reads.
  kSailNormal = 1u << 7,
  kAll = 0xffffffffu,  ///< everything, including members added later (the default)
};

constexpr EvalNeeds operator|(EvalNeeds a, EvalNeeds b) {
  return static_cast<EvalNeeds>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
/// True if `set` contains any of `flags`.
constexpr bool needs_any(EvalNeeds set, EvalNeeds flags) {
  return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(flags)) != 0;
}

/// Everything a force model may depend on. Frames: GCRF (inertial, Earth-centred, treated as
/// J2000) unless named otherwise. SI units throughout.
struct EvalContext {
  double t_tt_s = 0.0;                                 ///< epoch, TT seconds since J2000.0 (2000-01-01T12:00:00 TT)
  double t_utc_s = 0.0;                                ///< the same epoch as UTC seconds since 2000-01-01T12:00:00 UTC
                                                       ///< (for monthly maps; leap seconds are fixed over one run)
  Eigen::Vector3d r_gcrf_m = Eigen::Vector3d::Zero();  ///< spacecraft position
  Eigen::Vector3d v_gcrf_mps = Eigen::Vector3d::Zero();  ///< spacecraft velocity
  /// Attitude. Body +z is the sail normal n̂ (pointing from the front face to the back face,
  /// n̂·ŝ ≥ 0 when the steering law keeps the front towards the Sun).
  Eigen::Matrix3d rot_gcrf_from_body = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rot_itrf_from_gcrf = Eigen::Matrix3d::Identity();  ///< Earth rotation
  Eigen::Vector3d r_sun_gcrf_m = Eigen::Vector3d::Zero();            ///< Earth-to-Sun vector
  /// Sunlight direction ŝ = (r − r_sun)/|r − r_sun| (Sun → sail, unit), computed once per call.
  Eigen::Vector3d s_hat_gcrf = Eigen::Vector3d::UnitX();
  /// Fraction of the solar disk visible, conical Earth shadow (Montenbruck & Gill): 0 umbra …
  /// 1 full Sun; 1 with `[environment] shadow = "none"`. The geometry, for reports.
  double sun_fraction = 1.0;
  /// True outside the penumbra cone (sun_fraction = 1). With shadow events on, the host holds it
  /// fixed over an integration segment and flips it exactly at the located entry/exit.
  bool sunlit = true;
  /// ν, the shadow factor every model that scales with sunlight multiplies by: the scenario's
  /// one `[environment] shadow` setting: "conical-hard" 1 if sunlit else 0, "conical"
  /// sun_fraction, "none" 1. Apply this one; never a shadow setting of a model's own.
  double shadow_factor = 1.0;

  /// Sail normal n̂ in GCRF.
  Eigen::Vector3d n_hat_gcrf() const { return rot_gcrf_from_body.col(2); }
};

}  // namespace sailforce
