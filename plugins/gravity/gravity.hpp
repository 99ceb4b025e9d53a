#pragma once
/// \file
/// Earth gravity: point mass plus optional zonal harmonics J2…J6 (unnormalised), GCRF treated as
/// the Earth's body frame for the zonal terms (z = rotation axis; precession since J2000 is
/// ignored, < 0.3° in the 2020s).

#include <sailforce/config.hpp>

#include <Eigen/Core>

#include <array>

namespace sailforce::gravity {

struct GravitySettings {
  double mu_m3ps2 = 3.986004415e14;       ///< Earth GM (paper, Wertz & Larson)
  double radius_m = 6.3781363e6;          ///< reference radius of the zonal coefficients
  std::array<double, 7> j{};              ///< j[n] = J_n, n = 2..6 (j[0], j[1] unused, 0)
  int max_degree = 0;                     ///< highest non-zero zonal degree (0: point mass)
};

/// Keys: mu_km3_s2 (default 398600.4415), radius_km (6378.1363), j2 (bool or number: true uses
/// 1.08263e-3), zonal_degree (0 or 2..6: EGM/GGM03S-like J2..J6 values) and explicit j3..j6.
GravitySettings parse_gravity_settings(const ConfigView& cfg);

/// Point-mass acceleration −μ r/|r|³ [m/s²].
Eigen::Vector3d point_mass_acceleration_mps2(const Eigen::Vector3d& r_m, double mu_m3ps2);

/// Zonal harmonic acceleration for J2..J_max [m/s²] (without the point mass), z the pole axis.
/// Uses the recursion on Legendre polynomials of sin(latitude) and their derivatives.
Eigen::Vector3d zonal_acceleration_mps2(const Eigen::Vector3d& r_m, const GravitySettings& s);

}  // namespace sailforce::gravity
