#pragma once
/// \file
/// Heights above the WGS-84 ellipsoid, for models indexed by altitude (atmospheric density).

#include <Eigen/Core>

namespace sailforce::earth {

/// WGS-84 equatorial radius [m] and flattening (NIMA TR8350.2).
inline constexpr double kWgs84SemiMajorAxis_m = 6378137.0;
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;

/// Geodetic latitude and height above the WGS-84 ellipsoid.
struct GeodeticPosition {
  double lat_rad = 0.0;   ///< geodetic latitude ∈ [−π/2, π/2]
  double height_m = 0.0;  ///< height along the ellipsoid normal
};

/// Geodetic latitude and height of an Earth-fixed position (z the rotation axis). Only the
/// distance from the axis and z enter, so any frame rotated about z gives the same result.
/// Fixed-point iteration on the latitude (contraction ≈ e² ≈ 0.0067 per step: 6 steps reach
/// round-off); the height is p cos φ + z sin φ − a √(1 − e² sin² φ), stable at the poles.
GeodeticPosition geodetic_from_earth_fixed(const Eigen::Vector3d& r_m);

}  // namespace sailforce::earth
