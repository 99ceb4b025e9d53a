#pragma once
/// \file
/// Sail attitudes of the locally optimal steering laws (model.md §9) and of fixed cone/clock
/// laws, and their target directions. Frame: any inertial frame (GCRF in the host); all vectors
/// in the same frame. ŝ is the direction of sunlight propagation (Sun → sail), n̂ the sail normal
/// with n̂·ŝ = cos α ≥ 0 (model.md §2).

#include <sailforce/steering/cone_angle.hpp>

#include <Eigen/Core>

#include <cmath>

namespace sailforce::steering {

/// Deterministic unit vector ⊥ u_hat (u_hat unit): the Gram–Schmidt projection of the coordinate
/// axis with the smallest |component| of u_hat (the lowest index on ties). Used wherever a
/// direction ⊥ ŝ or ⊥ n̂ is undetermined (α̃ = 0 or π, reference ∥ ŝ or ∥ n̂).
Eigen::Vector3d perpendicular_unit(const Eigen::Vector3d& u_hat);

/// Unit vector p̂ ⊥ ŝ towards q̂ in the (ŝ, q̂) plane, p̂ = (q̂ − (q̂·ŝ)ŝ)/|…| (model.md §9), with
/// cos α̃ = q̂·ŝ/|q̂| and sin α̃ = |q̂ − (q̂·ŝ)ŝ|/|q̂|. When sin α̃ ≤ 1e-12 (α̃ = 0 or π) p̂ is
/// perpendicular_unit(ŝ) and sin α̃ is returned as exactly 0. s_hat must be unit; q_hat need not
/// be (non-zero).
struct TargetFrame {
  Eigen::Vector3d p_hat;
  double cos_alpha_tilde;
  double sin_alpha_tilde;
};
TargetFrame target_frame(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& q_hat);

/// Normal of the ideal-sail locally optimal law: n̂ = cos α* ŝ + sin α* p̂ with α* from
/// ideal_optimal_cone_angle_rad(α̃) (model.md §9), computed without trigonometric calls.
/// n̂ = ŝ for q̂ ∥ ŝ; n̂ = p̂ (feathered) for q̂ ∥ −ŝ. s_hat unit, q_hat non-zero.
Eigen::Vector3d optimal_normal_ideal(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& q_hat);

/// The optical law's normal together with its cone-angle result (J in units of a_c/2 is the SRP
/// force along q̂/|q̂| at ν = 1; feathered ⇒ n̂ = p̂, zero SRP). n̂ and cos/sin α* come from
/// OpticalConeAngleOptimizer::optimal_cos_sin() (n̂ identical to optimal_normal_optical()), the
/// reported angle α* is atan2(sin α*, cos α*).
struct OpticalAttitude {
  Eigen::Vector3d n_hat;
  OpticalConeAngleOptimizer::Result cone;
};
OpticalAttitude optimal_attitude_optical(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                         const Eigen::Vector3d& q_hat);

/// Normal of the optical-sail locally optimal law (model.md §9, Eqs. 4–5):
/// n̂ = cos α* ŝ + sin α* p̂, {cos α*, sin α*} = optimizer.optimal_cos_sin(cos α̃, sin α̃): no
/// trigonometric call. s_hat unit, q_hat non-zero.
Eigen::Vector3d optimal_normal_optical(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                       const Eigen::Vector3d& q_hat);
/// The same on a given side of the feathering threshold (OpticalConeAngleOptimizer::FeatherSide:
/// what a law uses with its feathering switch frozen).
Eigen::Vector3d optimal_normal_optical(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                       const Eigen::Vector3d& q_hat, OpticalConeAngleOptimizer::FeatherSide side);
/// The feathering switch of the optical law as a function of the geometry (continuous; > 0 on
/// the interior side, α̃ < α̃_f): optimizer.feather_switching_function(cos α̃, sin α̃).
double feather_switching_function(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                  const Eigen::Vector3d& q_hat);

/// Normal of a fixed cone/clock law:
///   ê1 = (ref − (ref·ŝ)ŝ)/|…| (perpendicular_unit(ŝ) if ref ∥ ŝ), ê2 = ŝ × ê1,
///   n̂ = cos(cone) ŝ + sin(cone) [cos(clock) ê1 + sin(clock) ê2].
/// The cone angle is measured from ŝ; the clock angle is measured about ŝ, right-handed, from the
/// projection of the reference direction onto the plane ⊥ ŝ: clock = 0 tilts n̂ from ŝ towards
/// the reference (e.g. the orbit normal ĥ or the velocity v̂), clock = 90° towards ŝ × ê1.
/// \param s_hat          unit sunlight direction (Sun → sail)
/// \param reference_hat  reference direction (need not be unit, non-zero)
/// \param cone_rad       cone angle ∈ [0, π/2] (outside it n̂·ŝ < 0 breaks the n̂ convention)
/// \param clock_rad      clock angle [rad], any value
Eigen::Vector3d normal_from_cone_clock(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& reference_hat,
                                       double cone_rad, double clock_rad);

/// Body-to-inertial rotation rot_gcrf_from_body = [x̂ ŷ n̂] of a sail with normal n_hat (body
/// +z): x̂ = the projection of `reference` onto the plane ⊥ n̂, normalised
/// (perpendicular_unit(n̂) if reference ∥ n̂), ŷ = n̂ × x̂. Right-handed and orthonormal.
/// \param n_hat      unit sail normal
/// \param reference  direction fixing the body x axis (need not be unit)
Eigen::Matrix3d rotation_from_normal(const Eigen::Vector3d& n_hat, const Eigen::Vector3d& reference);

/// A body-to-inertial rotation [x̂ ŷ n̂] for a sail whose attitude about n̂ does not matter (an
/// axisymmetric sail given only its normal): the branchless orthonormal basis of Duff et al.
/// (JCGT 6(1), 2017), one division, no square root or branch. Column 2 is n_hat as given, bit
/// for bit; right-handed and orthonormal to rounding for |n̂| = 1. Cheaper than
/// rotation_from_normal() where no reference direction is wanted (Python's evaluate, per state;
/// inline there: a dozen flops).
inline Eigen::Matrix3d rotation_about_normal(const Eigen::Vector3d& n) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  Eigen::Matrix3d rot;
  rot.col(0) << 1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x();
  rot.col(1) << b, sign + n.y() * n.y() * a, -n.y();
  rot.col(2) = n;
  return rot;
}

/// Target of the locally optimal orbit-raising law (maximise dE/dt = v·a): q̂ = v̂, the inertial
/// velocity direction (model.md §9). r [m], v [m/s] inertial; v ≠ 0. Inline: a normalisation, once
/// per right-hand side.
inline Eigen::Vector3d orbit_raising_target(const Eigen::Vector3d& /*r*/, const Eigen::Vector3d& v) {
  return v.normalized();
}

/// cos u, u the argument of latitude, without elements (model.md §9): ĥ = (r × v)/|r × v|,
/// N̂ = (ẑ × ĥ)/|ẑ × ĥ| (ascending node), cos u = r̂·N̂. For an equatorial orbit (|ẑ × ĥ| ≤ 1e-12)
/// N̂ := x̂. Continuous in the state: usable as the event function of the inclination law's
/// switch at u = ±90°. r [m], v [m/s] inertial, z the frame's pole.
double cos_argument_of_latitude(const Eigen::Vector3d& r, const Eigen::Vector3d& v);

/// Target of the locally optimal inclination law (di/dt = r cos u a·ĥ/h, model.md §9):
/// q̂ = +sign(cos u) ĥ to increase i, −sign(cos u) ĥ to decrease it, with sign(0) := +1.
/// Discontinuous at cos u = 0.
Eigen::Vector3d inclination_change_target(const Eigen::Vector3d& r, const Eigen::Vector3d& v, bool increase);

}  // namespace sailforce::steering
