#pragma once
/// \file
/// Physical constants (model.md §1), SI. Header-only: part of the plugin SDK.

namespace sailforce {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline constexpr double kEarthMu_m3ps2 = 3.986004415e14;       ///< Earth GM (Wertz & Larson)
inline constexpr double kEarthRadius_m = 6.3781363e6;          ///< Earth radius, also the PRP sphere
inline constexpr double kEarthJ2 = 1.08263e-3;                 ///< used to check SSO inclination
inline constexpr double kSpeedOfLight_mps = 2.99792458e8;      ///< CODATA 2018
inline constexpr double kSolarFlux1Au_wpm2 = 1367.0;           ///< solar flux at 1 AU (paper)
inline constexpr double kAstronomicalUnit_m = 1.495978707e11;  ///< IAU 2012
inline constexpr double kSunRadius_m = 6.957e8;                ///< IAU nominal solar radius
inline constexpr double kSecondsPerDay = 86400.0;
inline constexpr double kJulianDateJ2000 = 2451545.0;  ///< JD of J2000.0

}  // namespace sailforce
