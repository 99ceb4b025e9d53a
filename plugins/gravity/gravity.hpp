#pragma once
/// \file
/// Earth gravity: point mass plus optional zonal harmonics J2…J6 (unnormalised), GCRF treated as
/// the Earth's body frame for the zonal terms (z = rotation axis; precession since J2000 is
/// ignored, < 0.3° in the 2020s); or point mass plus a spherical-harmonic field (GGM03S, fully
/// normalised, degree/order ≤ 180) evaluated in the Earth-fixed frame (docs/model.md §12).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <sailforce/config.hpp>
#include <sailforce/geopotential/field.hpp>
#include <sailforce/plugin_context.hpp>
#include <string>

namespace sailforce::gravity {

struct GravitySettings {
  double mu_m3ps2 = 3.986004415e14;  ///< Earth GM (paper, Wertz & Larson)
  double radius_m = 6.3781363e6;     ///< reference radius of the zonal coefficients
  std::array<double, 7> j{};         ///< j[n] = J_n, n = 2..6 (j[0], j[1] unused, 0)
  int max_degree = 0;                ///< highest non-zero zonal degree (0: point mass)
  /// Spherical-harmonic field: "" (none: point mass + zonal terms above) or "ggm03s".
  std::string field;
  std::string field_file;                 ///< coefficient file, resolved via the data directories
  int field_degree = 0, field_order = 0;  ///< 0 ≤ order ≤ degree ≤ 180
};

/// The shipped GGM03S file (share/gravity/README.md), relative to a data directory.
inline constexpr const char* kShippedGgm03sFile = "gravity/ggm03s.txt.gz";

/// Keys: mu_km3_s2 (default 398600.4415), radius_km (6378.1363), j2 (bool or number: true uses
/// 1.08263e-3), zonal_degree (0 or 2..6: EGM/GGM03S-like J2..J6 values) and explicit j3..j6;
/// or field = "ggm03s" with degree (required), order (default degree) and field_file (default
/// kShippedGgm03sFile), which exclude radius_km, zonal_degree and j2..j6 (the field has its own).
GravitySettings parse_gravity_settings(const ConfigView& cfg);

/// Reads the field of `s` (s.field non-empty) through ctx.resolve_data. A missing or bad file is a
/// ConfigError naming the key (`field_file`, or `field` when the default file is used).
std::shared_ptr<const geopotential::SphericalHarmonicField> load_gravity_field(const ConfigView& cfg,
                                                                               const PluginContext& ctx,
                                                                               const GravitySettings& s);

/// Field acceleration [m/s²] in GCRF: r_itrf = R r_gcrf, a_gcrf = Rᵀ a_itrf(r_itrf), with
/// R = rot_itrf_from_gcrf (the host's Earth rotation, [environment] earth_rotation).
Eigen::Vector3d field_acceleration_gcrf_mps2(const geopotential::SphericalHarmonicField& field,
                                             const Eigen::Vector3d& r_gcrf_m,
                                             const Eigen::Matrix3d& rot_itrf_from_gcrf);

/// Point-mass acceleration −μ r/|r|³ [m/s²]. Inline: a few flops, on every right-hand side.
inline Eigen::Vector3d point_mass_acceleration_mps2(const Eigen::Vector3d& r_m, double mu_m3ps2) {
  const double r2 = r_m.squaredNorm();
  return -mu_m3ps2 / (r2 * std::sqrt(r2)) * r_m;
}

/// Zonal harmonic acceleration for J2..J_max [m/s²] (without the point mass), z the pole axis.
/// Uses the recursion on Legendre polynomials of sin(latitude) and their derivatives.
Eigen::Vector3d zonal_acceleration_mps2(const Eigen::Vector3d& r_m, const GravitySettings& s);

}  // namespace sailforce::gravity
