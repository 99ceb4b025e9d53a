#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sa = sailforce::astro;
using sailforce::kDegToRad;
using sailforce::kRadToDeg;

namespace {

constexpr double kSecondsPerCentury = 36525.0 * 86400.0;

// Julian Date of a Gregorian calendar date at 0h (Fliegel & Van Flandern 1968), independent
// of ERFA.
double julian_date_0h(int y, int m, int d) {
  const long a = (14 - m) / 12;
  const long yy = y + 4800 - a;
  const long mm = m + 12 * a - 3;
  const long jdn = d + (153 * mm + 2) / 5 + 365 * yy + yy / 4 - yy / 100 + yy / 400 - 32045;
  return static_cast<double>(jdn) - 0.5;
}

// IAU 1982 GMST (Aoki et al. 1982) in degrees from JD(UT1):
// θ = 67310.54841 s + (876600 h + 8640184.812866 s) T + 0.093104 s T² − 6.2e-6 s T³.
double gmst82_deg(double jd_ut1) {
  const double t = (jd_ut1 - 2451545.0) / 36525.0;
  const double sec = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * t + 0.093104 * t * t - 6.2e-6 * t * t * t;
  return std::fmod(std::fmod(sec, 86400.0) / 240.0 + 360.0, 360.0);
}

double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() * kRadToDeg;
}

double tt(const char* iso) { return sa::utc_iso_to_tt_seconds_j2000(iso); }

}  // namespace

TEST(Gmst, MatchesTheIau1982FormulaAtKnownEpochs) {
  // At J2000 noon UT1 the IAU 1982 value is 67310.54841 s = 18h41m50.54841s = 280.46061837°;
  // IAU 2006 GMST differs from it by ≈ 0.015″ (4e-6°) near J2000, growing to ≈ 6e-5° by 2075
  // (different precession rates, and TT rather than UT1 in the polynomial).
  EXPECT_NEAR(gmst82_deg(2451545.0), 280.46061837, 1e-8);
  const struct {
    int y, m, d, hh, mm;
  } epochs[] = {{2000, 1, 1, 12, 0},
                {1992, 8, 20, 12, 14},  // Vallado Example 3-5
                {2023, 1, 15, 0, 0},
                {2023, 6, 21, 14, 57},
                {2075, 11, 30, 18, 5}};
  for (const auto& e : epochs) {
    SCOPED_TRACE(e.y);
    const double t = sa::utc_calendar_to_tt_seconds_j2000(e.y, e.m, e.d, e.hh, e.mm, 0.0);
    const double jd_ut1 = julian_date_0h(e.y, e.m, e.d) + (e.hh * 60.0 + e.mm) / 1440.0;
    EXPECT_NEAR(std::remainder(sa::gmst_rad(t) * kRadToDeg - gmst82_deg(jd_ut1), 360.0), 0.0, e.y < 2050 ? 2e-5 : 1e-4);
  }
  // Vallado, Fundamentals of Astrodynamics, Example 3-5: 1992-08-20 12:14 UT1 → 152.578788°.
  EXPECT_NEAR(sa::gmst_rad(sa::utc_calendar_to_tt_seconds_j2000(1992, 8, 20, 12, 14, 0.0)) * kRadToDeg, 152.578788,
              2e-5);
}

TEST(EarthRotation, GmstModelIsARotationAboutTheZAxis) {
  const double t = tt("2023-01-15T06:00:00");
  const double g = sa::gmst_rad(t);
  const Eigen::Matrix3d rot = sa::rot_itrf_from_gcrf(t, sa::EarthRotationModel::kGmst);
  // The Greenwich meridian is at right ascension GMST: x̂_gcrf has Earth-fixed longitude −GMST.
  EXPECT_NEAR((rot * Eigen::Vector3d::UnitX() - Eigen::Vector3d(std::cos(g), -std::sin(g), 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((rot * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
}

TEST(EarthRotation, BothModelsAreProperRotations) {
  for (const char* iso : {"1985-03-01", "2000-01-01T12:00:00", "2023-01-15", "2099-07-01"}) {
    for (auto model : {sa::EarthRotationModel::kGmst, sa::EarthRotationModel::kIau2006}) {
      const Eigen::Matrix3d r = sa::rot_itrf_from_gcrf(tt(iso), model);
      EXPECT_NEAR((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14) << iso;
      EXPECT_NEAR(r.determinant(), 1.0, 1e-14) << iso;
    }
  }
}

TEST(EarthRotation, ModelsDifferByThePrecessionSinceJ2000) {
  // GMST-only ignores precession–nutation: the two rotations differ by the accumulated
  // precession (≈ 0.0139°/yr: 0.32–0.34° in 2023) plus nutation (< 0.006°). Documented bound 0.5°.
  for (int m = 1; m <= 12; ++m) {
    const double t = sa::utc_calendar_to_tt_seconds_j2000(2023, m, 15, 0, 0, 0.0);
    const double d = rotation_angle_deg(sa::rot_itrf_from_gcrf(t, sa::EarthRotationModel::kGmst),
                                        sa::rot_itrf_from_gcrf(t, sa::EarthRotationModel::kIau2006));
    EXPECT_LT(d, 0.5);
    EXPECT_GT(d, 0.3);
    EXPECT_LT(d, 0.35);
  }
  // At J2000 no precession has accumulated: only nutation and frame bias remain.
  const double t0 = tt("2000-01-01T11:58:55.816");
  EXPECT_LT(rotation_angle_deg(sa::rot_itrf_from_gcrf(t0, sa::EarthRotationModel::kGmst),
                               sa::rot_itrf_from_gcrf(t0, sa::EarthRotationModel::kIau2006)),
            0.01);
}

TEST(EarthRotation, Iau2006PoleIsThePrecessedPole) {
  // The Earth-fixed z axis seen in GCRF tilts from the J2000 pole by the precession angle
  // θ_A = 2004.191903″ T − 0.4294934″ T² (IAU 2006), plus nutation ≤ 9.2″ + 6.9″ (0.0045°).
  for (const char* iso : {"1985-03-01", "2023-01-15", "2023-09-01", "2060-01-01"}) {
    const double t = tt(iso);
    const double tc = t / kSecondsPerCentury;
    const Eigen::Matrix3d r = sa::rot_itrf_from_gcrf(t, sa::EarthRotationModel::kIau2006);
    const Eigen::Vector3d pole_gcrf = r.transpose() * Eigen::Vector3d::UnitZ();
    const double tilt = std::acos(pole_gcrf.z()) * kRadToDeg;
    const double theta_a = (2004.191903 * std::abs(tc) - 0.4294934 * tc * tc) / 3600.0;
    EXPECT_NEAR(tilt, theta_a, 0.005) << iso;
  }
}

TEST(EarthRotation, SubSolarLongitudeAtNoonUtcIsTheEquationOfTime) {
  // At 12:00 UTC the Sun is over Greenwich to within the equation of time (|E| ≤ 16.5 min =
  // 4.1°), UT1 − UTC (< 0.004°) and, for the GMST model, the 0.32° precession offset.
  for (auto model : {sa::EarthRotationModel::kGmst, sa::EarthRotationModel::kIau2006}) {
    for (int day = 0; day < 365; day += 3) {
      const double t = tt("2023-01-01T12:00:00") + day * 86400.0;
      const Eigen::Vector3d sun_itrf = sa::rot_itrf_from_gcrf(t, model) * sa::sun_position_gcrf_m(t);
      const sa::LatLon ll = sa::lat_lon_from_itrf(sun_itrf);
      EXPECT_LT(std::abs(ll.lon_rad) * kRadToDeg, 4.5) << day;
      EXPECT_LT(std::abs(ll.lat_rad) * kRadToDeg, 23.5) << day;
    }
  }
}

TEST(LatLon, GeocentricAnglesOfSimpleVectors) {
  auto check = [](const Eigen::Vector3d& r, double lat_deg, double lon_deg) {
    const sa::LatLon ll = sa::lat_lon_from_itrf(r);
    EXPECT_NEAR(ll.lat_rad * kRadToDeg, lat_deg, 1e-12) << r.transpose();
    EXPECT_NEAR(ll.lon_rad * kRadToDeg, lon_deg, 1e-12) << r.transpose();
  };
  check({7e6, 0, 0}, 0, 0);
  check({0, 7e6, 0}, 0, 90);
  check({0, -7e6, 0}, 0, -90);
  check({0, 0, 7e6}, 90, 0);
  check({0, 0, -7e6}, -90, 0);
  check({1, 1, std::sqrt(2.0)}, 45, 45);
  check({-1, 0, 0}, 0, 180);
  check({-1, -0.0, 0}, 0, 180);  // (−π, π]: never −180
  check({std::cos(30 * kDegToRad), -std::sin(30 * kDegToRad), -1.0}, -45, -30);
}

TEST(EarthRotation, InvalidTimesThrow) {
  EXPECT_THROW((void)sa::rot_itrf_from_gcrf(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW((void)sa::gmst_rad(-1.6e9), std::out_of_range);  // 1949
  EXPECT_THROW((void)sa::rot_itrf_from_gcrf(3.3e9, sa::EarthRotationModel::kIau2006),
               std::out_of_range);  // 2104
}
