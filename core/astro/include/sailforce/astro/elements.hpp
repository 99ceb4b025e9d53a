#pragma once
/// \file
/// Classical (Keplerian) orbital elements ↔ inertial Cartesian state, two-body, any inertial frame
/// with z along the reference pole (GCRF here, model.md §2).
///
/// **Conventions for the undefined angles.** The node vector is N̂ = ẑ × ĥ/|ẑ × ĥ| and
/// P̂ = ĥ × N̂ (90° ahead of N̂ in the direction of motion); ω is measured from N̂ towards P̂ to the
/// eccentricity vector, u = ω + ν from N̂ towards P̂ to r.
/// - Circular (e < kCircularEccentricity): ω := 0, ν := argument of latitude u.
/// - Equatorial (sin i < kEquatorialSinInclination, i = 0 or π): Ω := 0 and N̂ := x̂, so ω is the
///   longitude of periapsis (for i = π measured in the direction of motion, i.e. clockwise seen
///   from +z) and u the true longitude.
/// - Both: Ω := ω := 0, ν = true longitude.
/// All angles are wrapped to [0, 2π); i ∈ [0, π].

#include <Eigen/Core>

namespace sailforce::astro {

/// Osculating elements. For hyperbolic orbits (from cartesian_to_elements only) a < 0 and e > 1;
/// for a parabola a = ±inf.
struct KeplerElements {
  double semi_major_axis_m = 0.0;  ///< a = 1/(2/r − v²/μ)
  double eccentricity = 0.0;       ///< e ≥ 0
  double inclination_rad = 0.0;    ///< i ∈ [0, π]
  double raan_rad = 0.0;           ///< Ω ∈ [0, 2π)
  double arg_perigee_rad = 0.0;    ///< ω ∈ [0, 2π)
  double true_anomaly_rad = 0.0;   ///< ν ∈ [0, 2π)
};

/// Inertial position and velocity.
struct CartesianState {
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();
};

/// Below this eccentricity the orbit is treated as circular (ω := 0; e itself is reported as
/// computed, so a round trip moves the state by ≤ 2 a e ≈ 1e-4 m at GEO). Well above the
/// rounding floor of e computed from a state (≈ 1e-15).
inline constexpr double kCircularEccentricity = 1e-12;
/// Below this sin i the orbit is treated as equatorial (Ω := 0; round-trip shift ≤ 2 r sin i).
inline constexpr double kEquatorialSinInclination = 1e-12;

/// Elliptic elements → state: p = a(1 − e²), r = p/(1 + e cos ν),
/// r_pf = r (cos ν, sin ν, 0), v_pf = √(μ/p) (−sin ν, e + cos ν, 0), rotated by R3(−Ω) R1(−i) R3(−ω).
/// Requires a > 0, 0 ≤ e < 1, μ > 0, all finite; throws std::invalid_argument otherwise.
CartesianState elements_to_cartesian(const KeplerElements& el, double mu_m3ps2);

/// State → osculating elements (any conic; conventions above). Throws std::invalid_argument for a
/// non-finite state, r = 0, μ ≤ 0 or a rectilinear orbit (|r × v| = 0), where the plane is undefined.
KeplerElements cartesian_to_elements(const CartesianState& state, double mu_m3ps2);

/// The osculating semi-major axis alone, a = 1/(2/r − v²/μ) [m]: the value (bit for bit) and the
/// exceptions of cartesian_to_elements(state, μ).semi_major_axis_m without the angles' arctangents
/// (a run's mean-element samples need only a, for the period).
double osculating_semi_major_axis_m(const CartesianState& state, double mu_m3ps2);

/// Argument of latitude u = ω + ν ∈ [0, 2π) from N̂ towards P̂ (true longitude when equatorial).
/// Well defined for circular orbits. Throws std::invalid_argument like cartesian_to_elements().
double argument_of_latitude_rad(const CartesianState& state);

/// Wraps an angle to [0, 2π).
double wrap_two_pi(double angle_rad);

}  // namespace sailforce::astro
