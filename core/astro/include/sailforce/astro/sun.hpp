#pragma once
/// \file
/// Sun ephemeris (model.md §8) and the LTAN → RAAN conversion (model.md §10).
/// Time argument: TT seconds since J2000.0 (time.hpp). Thread-safe, no state.

#include <Eigen/Core>

namespace sailforce::astro {

/// Sun ephemeris models.
enum class SunEphemeris {
  /// ERFA eraEpv00 (VSOP2000-fit heliocentric Earth in the BCRS, negated): geometric
  /// Earth → Sun vector in GCRF/ICRS axes, error ≈ a few km (≈ 1e-8 rad). Fitted for 1900–2100,
  /// degrades slowly outside. TT is used for TDB (|TDB − TT| < 1.7 ms ⇒ < 60 m).
  kErfaEpv00,
  /// Montenbruck & Gill, *Satellite Orbits* §3.3.2: M = 357.5256° + 35999.049° T,
  /// λ = 282.9400° + M + 6892″ sin M + 72″ sin 2M, r = (149.619 − 2.499 cos M − 0.021 cos 2M)·1e9 m,
  /// in the J2000 ecliptic and equinox, rotated by ε = 23.43929111° to the J2000 equator;
  /// T = Julian centuries of TT since J2000. ≈ 0.1 % in distance. **Drifts in longitude by
  /// −0.0032°/year from J2000** (its mean motion is the anomalistic 35999.049°/cy with the
  /// perihelion fixed, while the J2000-frame rate is 35999.373°/cy): ≈ 0.004° in 2000 but
  /// ≈ 0.08° in 2023 and 0.17° in 2050 against kErfaEpv00.
  kMontenbruckGill,
  /// Astronomical Almanac low-precision Sun (as in Vallado, Alg. 29), n = JD(TT) − 2451545.0:
  /// g = 357.528° + 0.9856003° n, λ = 280.460° + 0.9856474° n + 1.915° sin g + 0.020° sin 2g
  /// + 20.496″ (the Almanac's λ is aberrated; the constant restores the geometric direction),
  /// r = (1.00014 − 0.01671 cos g − 0.00014 cos 2g) AU, ε = 23.439° − 4e-7° n; mean ecliptic and
  /// equinox of date, rotated to GCRF by the IAU 2006 precession (ERFA eraPmat06). ≈ 0.01°.
  kAlmanac,
};

/// Earth → Sun position [m], GCRF (≈ J2000 mean equator and equinox), geometric (no light time,
/// no aberration). Throws std::invalid_argument for a non-finite tt_s.
Eigen::Vector3d sun_position_gcrf_m(double tt_s, SunEphemeris model = SunEphemeris::kErfaEpv00);

/// Mean longitude of the Sun [rad] ∈ [0, 2π), mean equinox of date (model.md §10, Astronomical
/// Almanac low-precision formulae): L = 280.460° + 0.9856474° (JD − 2451545.0).
/// JD is the UTC Julian date (UT1 ≈ UTC, |UT1 − UTC| < 0.9 s ⇒ < 1e-5°). Using JD(TT) instead
/// would shift L by 69.184 s × 0.9856474°/day ≈ 0.0008° in 2023; the model.md §10 check values
/// are reproduced with JD(UTC). Throws std::out_of_range outside UTC years 1960–2100.
double mean_sun_longitude_rad(double tt_s);

/// Apparent right ascension of the Sun [rad] ∈ [0, 2π), true equator and equinox of date
/// (Astronomical Almanac low-precision formulae, ≈ 0.01°, JD = UTC Julian date as above):
/// n = JD − 2451545.0, g = 357.528° + 0.9856003° n, λ = L + 1.915° sin g + 0.020° sin 2g,
/// ε = 23.439° − 4e-7° n, α = atan2(cos ε sin λ, cos λ).
/// L − α is the equation of time (|·| ≤ 4.3° ≈ 17 min).
double apparent_sun_right_ascension_rad(double tt_s);

/// A vector of the mean equator and equinox of date rotated to GCRF (IAU 2006 frame bias and
/// precession, ERFA eraPmat06).
Eigen::Vector3d mean_of_date_to_gcrf(const Eigen::Vector3d& v_date, double tt_s);

/// Which Sun fixes the local time of the ascending node.
enum class LtanSun {
  kMean,      ///< mean Sun, α = L (model.md §10 default)
  kApparent,  ///< apparent Sun, α = apparent_sun_right_ascension_rad() (adds the equation of time)
};

/// Frame of the returned RAAN.
enum class LtanFrame {
  /// Default: the of-date right ascension is used as the RAAN in the propagation (GCRF) frame
  /// without rotation, as in the paper. Because the equinox regresses, right ascensions of date
  /// exceed J2000 ones by (ζ_A + z_A) ≈ 1.2812° per century: the node then sits ≈ 0.295–0.307°
  /// east of the true mean-Sun-relative direction during 2023 (model.md §2 quotes ≈ 0.32°, the
  /// precession in ecliptic longitude).
  kOfDateUnrotated,
  /// The node direction (cos α, sin α, 0) of the mean equator of date is rotated to GCRF/J2000
  /// by the IAU 2006 frame bias and precession (ERFA eraPmat06) and its right ascension returned.
  /// (That direction is then ≈ ±0.13° off the J2000 equator; only its right ascension is used.)
  kJ2000,
};

/// RAAN [rad] ∈ [0, 2π) for a local time of the ascending node (model.md §10):
/// Ω = α_Sun(t) + 15°/h · (LTAN − 12 h). `ltan_hours` is any finite number (wrapped through the
/// angle), e.g. 6.5 for 06:30. Throws std::invalid_argument for a non-finite LTAN,
/// std::out_of_range outside UTC years 1960–2100.
double ltan_to_raan_rad(double ltan_hours, double tt_s, LtanSun sun = LtanSun::kMean,
                        LtanFrame frame = LtanFrame::kOfDateUnrotated);

}  // namespace sailforce::astro
