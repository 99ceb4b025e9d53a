#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sa = sailforce::astro;
using sailforce::kAstronomicalUnit_m;
using sailforce::kDegToRad;
using sailforce::kRadToDeg;

namespace {

constexpr double kDay = 86400.0;
constexpr double kSecondsPerCentury = 36525.0 * kDay;

double wrap180(double deg) { return std::remainder(deg, 360.0); }

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

// J2000 ecliptic longitude/latitude of a GCRF vector (obliquity ε0 = 84381.406″, IAU 2006).
void ecliptic_j2000_deg(const Eigen::Vector3d& r, double& lon, double& lat) {
  const double eps = 84381.406 / 3600.0 * kDegToRad;
  const double y = std::cos(eps) * r.y() + std::sin(eps) * r.z();
  const double z = -std::sin(eps) * r.y() + std::cos(eps) * r.z();
  lon = std::atan2(y, r.x()) * kRadToDeg;
  lat = std::atan2(z, std::hypot(r.x(), y)) * kRadToDeg;
}

double tt(const char* iso) { return sa::utc_iso_to_tt_seconds_j2000(iso); }

}  // namespace

TEST(SunEphemeris, DistanceStaysBetweenPerihelionAndAphelion2023) {
  // 2023: perihelion Jan 4 (0.98330 AU), aphelion Jul 6 (1.01668 AU) (USNO/IMCCE almanac dates).
  const double t0 = tt("2023-01-01");
  double d_min = 10, d_max = 0, t_min = 0, t_max = 0;
  for (int k = 0; k < 365 * 4; ++k) {
    const double t = t0 + k * 0.25 * kDay;
    const double d = sa::sun_position_gcrf_m(t).norm() / kAstronomicalUnit_m;
    EXPECT_GE(d, 0.983);
    EXPECT_LE(d, 1.017);
    if (d < d_min) d_min = d, t_min = t;
    if (d > d_max) d_max = d, t_max = t;
  }
  // Earth–Moon barycentre wobble moves the geocentric extremes by up to ~1 day.
  EXPECT_NEAR((t_min - tt("2023-01-04T16:17:00")) / kDay, 0.0, 1.5);
  EXPECT_NEAR((t_max - tt("2023-07-06T20:06:00")) / kDay, 0.0, 1.5);
}

TEST(SunEphemeris, EquinoxesAndSolsticesOf2023) {
  // Published instants (UTC, to the minute). At each the apparent longitude of date is k·90°.
  // Expected J2000-frame longitude: λ_J2000 ≈ λ_date − p_A, p_A = 5028.796″ T (IAU 2006
  // precession in longitude; ≈ 0.324° in 2023). The geometric direction leads the apparent one
  // by the aberration 20.5″ = 0.0057°, nutation Δψ ≤ 17″ = 0.005°, the ecliptic's own motion
  // (47″ T ≈ 0.003°) and the minute rounding (0.0007°): tolerance 0.015°.
  const struct {
    const char* iso;
    double lambda_date_deg;
  } events[] = {{"2023-03-20T21:24:00", 0.0},
                {"2023-06-21T14:57:00", 90.0},
                {"2023-09-23T06:50:00", 180.0},
                {"2023-12-22T03:27:00", 270.0}};
  for (const auto& ev : events) {
    SCOPED_TRACE(ev.iso);
    const double t = tt(ev.iso);
    const double p_a_deg = 5028.796 / 3600.0 * (t / kSecondsPerCentury);
    double lon = 0, lat = 0;
    ecliptic_j2000_deg(sa::sun_position_gcrf_m(t), lon, lat);
    EXPECT_NEAR(wrap180(lon + p_a_deg - ev.lambda_date_deg), 0.0, 0.015);
    EXPECT_NEAR(lat, 0.0, 0.005);
  }
}

TEST(SunEphemeris, AlmanacSeriesAgreesWithErfaToTwoHundredthsOfADegree) {
  const double t0 = tt("2023-01-01");
  for (int k = 0; k < 365; ++k) {
    const double t = t0 + (k + 0.3) * kDay;
    const Eigen::Vector3d erfa = sa::sun_position_gcrf_m(t);
    const Eigen::Vector3d alm = sa::sun_position_gcrf_m(t, sa::SunEphemeris::kAlmanac);
    EXPECT_LT(angle_deg(erfa, alm), 0.02);
    EXPECT_NEAR(alm.norm() / erfa.norm(), 1.0, 2e-4);
  }
}

TEST(SunEphemeris, MontenbruckGillSeriesIsAccurateNearJ2000AndDriftsAfter) {
  // The M&G series has a fixed perihelion and the anomalistic mean motion, so in the J2000 frame
  // its longitude lags by (35999.373 − 35999.049)°/cy = 0.324°/cy (derivation in sun.hpp).
  for (int year : {2000, 2023}) {
    SCOPED_TRACE(year);
    const double t0 = sa::utc_calendar_to_tt_seconds_j2000(year, 1, 1, 0, 0, 0.0);
    double mean_dlon = 0.0;
    double max_angle = 0.0;
    for (int k = 0; k < 365; ++k) {
      const double t = t0 + (k + 0.3) * kDay;
      const Eigen::Vector3d erfa = sa::sun_position_gcrf_m(t);
      const Eigen::Vector3d mg = sa::sun_position_gcrf_m(t, sa::SunEphemeris::kMontenbruckGill);
      double lon_e = 0, lat_e = 0, lon_m = 0, lat_m = 0;
      ecliptic_j2000_deg(erfa, lon_e, lat_e);
      ecliptic_j2000_deg(mg, lon_m, lat_m);
      mean_dlon += wrap180(lon_m - lon_e) / 365.0;
      max_angle = std::max(max_angle, angle_deg(erfa, mg));
      EXPECT_NEAR(mg.norm() / erfa.norm(), 1.0, 3e-4);
    }
    const double t_mid_cy = (t0 + 182.5 * kDay) / kSecondsPerCentury;
    EXPECT_NEAR(mean_dlon, -0.324 * t_mid_cy, 0.01);
    EXPECT_LT(max_angle, year == 2000 ? 0.01 : 0.1);
  }
}

TEST(SunEphemeris, NonFiniteTimeThrows) {
  EXPECT_THROW((void)sa::sun_position_gcrf_m(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(LtanToRaan, NoonLtanReproducesTheModelCheckValues) {
  // model.md §10: 00:00 UTC on the 15th of each month of 2023, LTAN 12:00 → Ω = L (deg).
  const double expected[12] = {294.190, 324.745, 352.343, 22.898,  52.468,  83.023,
                               112.592, 143.147, 173.702, 203.272, 233.827, 263.396};
  for (int m = 1; m <= 12; ++m) {
    SCOPED_TRACE(m);
    const double t = sa::utc_calendar_to_tt_seconds_j2000(2023, m, 15, 0, 0, 0.0);
    EXPECT_NEAR(wrap180(sa::ltan_to_raan_rad(12.0, t) * kRadToDeg - expected[m - 1]), 0.0, 1e-3);
    EXPECT_NEAR(wrap180(sa::mean_sun_longitude_rad(t) * kRadToDeg - expected[m - 1]), 0.0, 1e-3);
  }
}

TEST(LtanToRaan, HandComputedOffNoonCases) {
  // 2023-07-15T00:00 UTC: JD 2460140.5, n = 8595.5 d; 0.9856474° · 8595.5 = 8472.1322267°;
  // L = 280.460° + 8472.1322267° = 8752.5922267° ≡ 112.5922267°.
  // LTAN 06:30: Ω = L + 15°·(6.5 − 12) = 112.5922267° − 82.5° = 30.0922267°.
  const double t_jul = sa::utc_iso_to_tt_seconds_j2000("2023-07-15");
  EXPECT_NEAR(sa::ltan_to_raan_rad(6.5, t_jul) * kRadToDeg, 30.0922267, 1e-6);
  // 2023-01-15T00:00 UTC: n = 8414.5 d, L = 280.460° + 8293.7300473° ≡ 294.1900473°.
  // LTAN 22:45: Ω = 294.1900473° + 15°·10.75 = 455.4400473° ≡ 95.4400473°.
  const double t_jan = sa::utc_iso_to_tt_seconds_j2000("2023-01-15");
  EXPECT_NEAR(sa::ltan_to_raan_rad(22.75, t_jan) * kRadToDeg, 95.4400473, 1e-6);
  // LTAN 00:00 and 24:00 are the same node (wrapped), 180° from noon.
  EXPECT_NEAR(sa::ltan_to_raan_rad(0.0, t_jan), sa::ltan_to_raan_rad(24.0, t_jan), 1e-12);
  EXPECT_NEAR(sa::ltan_to_raan_rad(0.0, t_jan) * kRadToDeg, 294.1900473 - 180.0, 1e-6);
  EXPECT_THROW((void)sa::ltan_to_raan_rad(std::nan(""), t_jan), std::invalid_argument);
}

TEST(LtanToRaan, ApparentSunAddsTheEquationOfTime) {
  // Equation of time E = apparent − mean solar time = (L − α)/15°·h. Almanac extremes:
  // ≈ −14 min 14 s around Feb 11–12, ≈ +16 min 26 s around Nov 3; ≈ 0 around Apr 15–16 and
  // Dec 24–25. In degrees: −3.56°, +4.11°, 0.
  const struct {
    const char* iso;
    double eot_deg;
    double tol_deg;
  } cases[] = {{"2023-02-11T12:00:00", -14.233 / 4.0, 0.03},
               {"2023-11-03T12:00:00", 16.433 / 4.0, 0.03},
               {"2023-04-15T12:00:00", 0.0, 0.1},
               {"2023-12-25T00:00:00", 0.0, 0.15}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.iso);
    const double t = tt(c.iso);
    const double mean = sa::ltan_to_raan_rad(10.0, t, sa::LtanSun::kMean);
    const double app = sa::ltan_to_raan_rad(10.0, t, sa::LtanSun::kApparent);
    EXPECT_NEAR(wrap180((mean - app) * kRadToDeg), c.eot_deg, c.tol_deg);
    // LTAN 10:00 puts the node 30° west of the Sun.
    EXPECT_NEAR(wrap180((sa::apparent_sun_right_ascension_rad(t) - app) * kRadToDeg), 30.0, 1e-9);
  }
}

TEST(LtanToRaan, RotationToJ2000RemovesThePrecessionInRightAscension) {
  // A point on the mean equator of date moves in J2000 right ascension by −(ζ_A + z_A) ≈
  // −4612.16″ T (IAU 2006; 1.28116° per century), whatever its right ascension (to ≈ θ_A²/4).
  for (const char* iso : {"2023-01-15", "2023-06-15", "2023-12-15", "2000-01-01T11:58:55.816"}) {
    SCOPED_TRACE(iso);
    const double t = tt(iso);
    for (double ltan : {0.0, 6.0, 10.5, 18.0}) {
      const double of_date = sa::ltan_to_raan_rad(ltan, t);
      const double j2000 = sa::ltan_to_raan_rad(ltan, t, sa::LtanSun::kMean, sa::LtanFrame::kJ2000);
      EXPECT_NEAR(wrap180((of_date - j2000) * kRadToDeg), 1.28116 * t / kSecondsPerCentury, 1e-3);
    }
  }
  // In 2023 that is ≈ 0.30°, the offset the default (unrotated) convention accepts.
  const double t = tt("2023-06-15");
  const double off =
      wrap180((sa::ltan_to_raan_rad(12, t) - sa::ltan_to_raan_rad(12, t, sa::LtanSun::kMean, sa::LtanFrame::kJ2000)) *
              kRadToDeg);
  EXPECT_GT(off, 0.29);
  EXPECT_LT(off, 0.31);
}
