#pragma once
/// \file
/// Earth rotation: GCRF → Earth-fixed (ITRF-like) rotation, for map look-ups (model.md §7).
/// UT1 ≈ UTC throughout (no IERS data: |UT1 − UTC| < 0.9 s ⇒ < 0.004° of Earth rotation) and no
/// polar motion (< 0.5″). Time argument: TT seconds since J2000.0. Thread-safe, no state.

#include <Eigen/Core>

namespace sailforce::astro {

/// Earth rotation models.
enum class EarthRotationModel {
  /// Rotation about z by GMST (IAU 2006, ERFA eraGmst06): r_itrf = R3(GMST) r_gcrf. Ignores
  /// precession–nutation (and frame bias), so it is off by their accumulated rotation, ≈ 0.32°
  /// in 2023 (≈ 0.0139° per year from J2000, plus < 0.006° nutation). Fast; adequate for maps
  /// (model.md §7).
  kGmst,
  /// Full IAU 2006/2000A CIO-based chain (ERFA eraC2t06a) with x_p = y_p = 0.
  kIau2006,
};

/// Rotation r_itrf = rot · r_gcrf at the TT instant (orthonormal, det +1).
/// Throws std::invalid_argument for a non-finite tt_s, std::out_of_range outside UTC years
/// 1960–2100 (UT1 is taken from UTC).
Eigen::Matrix3d rot_itrf_from_gcrf(double tt_s, EarthRotationModel model = EarthRotationModel::kGmst);

/// Greenwich mean sidereal time [rad] ∈ [0, 2π), IAU 2006 (eraGmst06), UT1 ≈ UTC.
/// Same exceptions as rot_itrf_from_gcrf().
double gmst_rad(double tt_s);

/// GMST [rad] ∈ [0, 2π) as gmst_rad(), with UT1 ≈ UTC = TT − tt_minus_utc_s given by the
/// caller (a TtUtcOffsets value): no calendar or leap-second look-up, for per-evaluation use.
/// Agrees with gmst_rad(tt_s) to < 1e-12 rad where the offset is the exact TT − UTC (tested).
double gmst_rad_with_offset(double tt_s, double tt_minus_utc_s);

/// Geocentric latitude and longitude on the sphere.
struct LatLon {
  double lat_rad = 0.0;  ///< geocentric latitude ∈ [−π/2, π/2]
  double lon_rad = 0.0;  ///< east longitude ∈ (−π, π]
};

/// Geocentric latitude atan2(z, √(x² + y²)) and longitude atan2(y, x) of an Earth-fixed vector
/// (any length; the origin maps to (0, 0)).
LatLon lat_lon_from_itrf(const Eigen::Vector3d& r_itrf);

}  // namespace sailforce::astro
