#pragma once
/// \file
/// Point-mass third-body perturbation relative to the Earth, in Battin's cancellation-free form.

#include <Eigen/Core>

namespace sailforce::astro {

/// Gravitational parameters of JPL's DE440 (Park, Folkner, Williams & Boggs 2021, "The JPL
/// Planetary and Lunar Ephemerides DE440 and DE441", AJ 161:105, Table 7):
/// GM_sun = 132 712 440 041.279419 km³/s², GM_moon = 4 902.800118 km³/s².
inline constexpr double kSunMuDe440_m3ps2 = 1.32712440041279419e20;
inline constexpr double kMoonMuDe440_m3ps2 = 4.902800118e12;

/// Battin's f(q) = (1 + q)^{3/2} − 1 written without cancellation for small q
/// (Battin, *An Introduction to the Mathematics and Methods of Astrodynamics*, rev. ed. 1999,
/// §8.4, Eq. 8.60): f(q) = q (3 + 3q + q²) / (1 + (1 + q)^{3/2}). Requires q > −1.
double battin_f(double q);

/// Acceleration of a spacecraft at r (from the Earth's centre) due to a point mass μ at s (from
/// the Earth's centre), minus the acceleration that body gives the Earth (the indirect term):
///   a = −μ [ (r − s)/|r − s|³ + s/|s|³ ].
/// Evaluated as Battin's Eq. 8.61: with d = r − s and q = r·(r − 2s)/(s·s) (so that
/// |d|²/|s|² = 1 + q), a = −(μ/|d|³) [ r + f(q) s ]. The two terms of the direct form are each
/// ≈ μ/|s|² and cancel to ≈ μ|r|/|s|³, losing log10(|s|/|r|) digits (≈ 1.7 for the Moon, 4.3 for
/// the Sun at 715 km); this form loses none. Units: r, s in m, μ in m³/s², result in m/s².
Eigen::Vector3d third_body_acceleration_mps2(const Eigen::Vector3d& r_m, const Eigen::Vector3d& s_m, double mu_m3ps2);

}  // namespace sailforce::astro
