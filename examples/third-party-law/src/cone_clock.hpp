#pragma once
/// \file
/// user.cone-clock: the sail normal at a fixed cone angle from the Sun line and a fixed clock angle
/// about it, the clock measured from a reference direction of the orbit (its normal ĥ or the
/// velocity v̂) projected onto the plane ⊥ ŝ.

#include <sailforce/attitude_law.hpp>
#include <sailforce/config.hpp>

#include <Eigen/Core>

#include <string>

namespace cone_clock {

enum class Reference { kOrbitNormal, kVelocity };

struct Settings {
  double cone_rad = 0.0;   ///< from ŝ, in [0, π/2] (the front faces the Sun)
  double clock_rad = 0.0;  ///< about ŝ, right-handed, from the reference's projection
  Reference reference = Reference::kOrbitNormal;
};

/// Reads the `[attitude]` keys: cone_deg (required, [0, 90]), clock_deg (default 0), reference
/// ("orbit-normal" default, or "velocity"). Throws sailforce::ConfigError naming the key.
Settings parse_settings(const sailforce::ConfigView& cfg);

/// n̂ = cos(cone) ŝ + sin(cone) [cos(clock) ê1 + sin(clock) ŝ × ê1], ê1 the unit projection of
/// `reference` onto the plane ⊥ ŝ. s_hat unit; reference not parallel to ŝ.
Eigen::Vector3d normal(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& reference, double cone_rad,
                       double clock_rad);

/// The law: body +z along n̂, body x along the position's projection onto the sail plane.
class ConeClockLaw final : public sailforce::AttitudeLaw {
 public:
  ConeClockLaw(const sailforce::ConfigView& cfg, const sailforce::LawContext& ctx);
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::AttitudeInput& in) const override;
  std::string name() const override { return "user.cone-clock"; }

 private:
  Settings s_;  // set once; evaluations only read
};

}  // namespace cone_clock
