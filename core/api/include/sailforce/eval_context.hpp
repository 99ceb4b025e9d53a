#pragma once
/// \file
/// The inputs of one force evaluation, filled by the host once per right-hand-side call.

#include <Eigen/Core>

namespace sailforce {

/// Everything a force model may depend on. Frames: GCRF (inertial, Earth-centred, treated as
/// J2000) unless named otherwise. SI units throughout.
struct EvalContext {
  double t_tt_s = 0.0;    ///< epoch, TT seconds since J2000.0 (2000-01-01T12:00:00 TT)
  double t_utc_s = 0.0;   ///< the same epoch as UTC seconds since 2000-01-01T12:00:00 UTC
                          ///< (for monthly maps; leap seconds are fixed over one run)
  Eigen::Vector3d r_gcrf_m = Eigen::Vector3d::Zero();     ///< spacecraft position
  Eigen::Vector3d v_gcrf_mps = Eigen::Vector3d::Zero();   ///< spacecraft velocity
  /// Attitude. Body +z is the sail normal n̂ (pointing from the front face to the back face,
  /// n̂·ŝ ≥ 0 when the steering law keeps the front towards the Sun).
  Eigen::Matrix3d rot_gcrf_from_body = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rot_itrf_from_gcrf = Eigen::Matrix3d::Identity();   ///< Earth rotation
  Eigen::Vector3d r_sun_gcrf_m = Eigen::Vector3d::Zero();   ///< Earth-to-Sun vector
  /// ν: fraction of the solar disk visible, conical Earth shadow (Montenbruck & Gill):
  /// 0 umbra … 1 full Sun.
  double sun_fraction = 1.0;
  /// True outside the penumbra cone (ν = 1). With shadow events on, the host holds it fixed
  /// over an integration segment and flips it exactly at the located entry/exit.
  bool sunlit = true;

  /// Sail normal n̂ in GCRF.
  Eigen::Vector3d n_hat_gcrf() const { return rot_gcrf_from_body.col(2); }
};

}  // namespace sailforce
