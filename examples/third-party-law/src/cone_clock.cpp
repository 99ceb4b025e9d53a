#include "cone_clock.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace cone_clock {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

Settings parse_settings(const sailforce::ConfigView& cfg) {
  cfg.allow_only({"law", "cone_deg", "clock_deg", "reference"});  // "law" too: it names this law
  Settings s;
  const double cone = cfg.number("cone_deg");
  cfg.require(cone >= 0.0 && cone <= 90.0, "cone_deg", "must be in [0, 90] (the front faces the Sun)");
  s.cone_rad = cone * kDeg;
  s.clock_rad = cfg.number_or("clock_deg", 0.0) * kDeg;
  s.reference = cfg.choice("reference", {"orbit-normal", "velocity"}, "orbit-normal") == "velocity"
                    ? Reference::kVelocity
                    : Reference::kOrbitNormal;
  return s;
}

Eigen::Vector3d normal(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& reference, double cone_rad,
                       double clock_rad) {
  const Eigen::Vector3d e1 = (reference - reference.dot(s_hat) * s_hat).normalized();
  const Eigen::Vector3d e2 = s_hat.cross(e1);
  return std::cos(cone_rad) * s_hat + std::sin(cone_rad) * (std::cos(clock_rad) * e1 + std::sin(clock_rad) * e2);
}

ConeClockLaw::ConeClockLaw(const sailforce::ConfigView& cfg, const sailforce::LawContext& ctx)
    : s_(parse_settings(cfg)) {
  if (ctx.logger)
    ctx.logger->debug("cone {} deg, clock {} deg from the {}", s_.cone_rad / kDeg, s_.clock_rad / kDeg,
                      s_.reference == Reference::kVelocity ? "velocity" : "orbit normal");
}

Eigen::Matrix3d ConeClockLaw::rot_gcrf_from_body(const sailforce::AttitudeInput& in) const {
  const Eigen::Vector3d ref =
      s_.reference == Reference::kVelocity ? in.v_gcrf_mps : Eigen::Vector3d(in.r_gcrf_m.cross(in.v_gcrf_mps));
  const Eigen::Vector3d n = normal(in.s_hat_gcrf, ref, s_.cone_rad, s_.clock_rad);
  Eigen::Matrix3d rot;
  // Any body x ⊥ n̂ will do for the forces (they read n̂); the position's projection keeps it
  // continuous, and a radial normal falls back to Eigen's own perpendicular.
  const Eigen::Vector3d x = in.r_gcrf_m - in.r_gcrf_m.dot(n) * n;
  rot.col(0) = x.norm() > 1e-12 * in.r_gcrf_m.norm() ? Eigen::Vector3d(x.normalized()) : n.unitOrthogonal();
  rot.col(1) = n.cross(rot.col(0));
  rot.col(2) = n;
  return rot;
}

}  // namespace cone_clock
