#include <sailforce/astro/sun.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/time.hpp>

#include "time_internal.hpp"

#include <erfa.h>

#include <sailforce/constants.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sailforce::astro {

// rbpᵀ · v: eraPmat06 gives v_date = rbp · v_gcrf.
Eigen::Vector3d mean_of_date_to_gcrf(const Eigen::Vector3d& v_date, double tt_s) {
  const Epoch tt = epoch_from_tt_seconds(tt_s);
  double rbp[3][3];
  eraPmat06(tt.jd1, tt.jd2, rbp);
  Eigen::Vector3d v_gcrf = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) v_gcrf(i) += rbp[j][i] * v_date(j);
  }
  return v_gcrf;
}

namespace {

constexpr double kArcsecToRad = kDegToRad / 3600.0;
constexpr double kSecondsPerJulianCentury = 36525.0 * kSecondsPerDay;

// Days of UTC since JD 2451545.0, the argument n of the Almanac formulae (see sun.hpp).
double almanac_days_utc(double tt_s, const char* caller) {
  const detail::UtcJd utc = detail::tt_seconds_to_utc_jd(tt_s, caller);
  return (utc.utc1 - kJulianDateJ2000) + utc.utc2;
}

double mean_longitude_deg(double n_days) { return 280.460 + 0.9856474 * n_days; }

double apparent_ra_from_days(double n) {
  const double l_deg = mean_longitude_deg(n);
  const double g = (357.528 + 0.9856003 * n) * kDegToRad;
  const double lambda = (l_deg + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g)) * kDegToRad;
  const double eps = (23.439 - 4.0e-7 * n) * kDegToRad;
  return wrap_two_pi(std::atan2(std::cos(eps) * std::sin(lambda), std::cos(lambda)));
}

Eigen::Vector3d sun_erfa(double tt_s) {
  const Epoch tt = epoch_from_tt_seconds(tt_s);
  double pvh[2][3];
  double pvb[2][3];
  // Status +1 (date outside 1900–2100) only flags reduced accuracy: the series still applies.
  (void)eraEpv00(tt.jd1, tt.jd2, pvh, pvb);
  return -kAstronomicalUnit_m * Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]);
}

Eigen::Vector3d sun_montenbruck_gill(double tt_s) {
  const double t = tt_s / kSecondsPerJulianCentury;
  const double m = std::fmod(357.5256 + 35999.049 * t, 360.0) * kDegToRad;
  const double lambda = 282.9400 * kDegToRad + m + (6892.0 * std::sin(m) + 72.0 * std::sin(2.0 * m)) * kArcsecToRad;
  const double r = (149.619 - 2.499 * std::cos(m) - 0.021 * std::cos(2.0 * m)) * 1e9;
  constexpr double kEps = 23.43929111 * kDegToRad;
  return Eigen::Vector3d(r * std::cos(lambda), r * std::sin(lambda) * std::cos(kEps),
                         r * std::sin(lambda) * std::sin(kEps));
}

Eigen::Vector3d sun_almanac(double tt_s) {
  const double n = tt_s / kSecondsPerDay;
  const double g = std::fmod(357.528 + 0.9856003 * n, 360.0) * kDegToRad;
  const double lambda =
      (std::fmod(mean_longitude_deg(n), 360.0) + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g)) * kDegToRad +
      20.496 * kArcsecToRad;
  const double r_au = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2.0 * g);
  const double eps = (23.439 - 4.0e-7 * n) * kDegToRad;
  const double r = r_au * kAstronomicalUnit_m;
  const Eigen::Vector3d v_date(r * std::cos(lambda), r * std::sin(lambda) * std::cos(eps),
                               r * std::sin(lambda) * std::sin(eps));
  return mean_of_date_to_gcrf(v_date, tt_s);
}

}  // namespace

Eigen::Vector3d sun_position_gcrf_m(double tt_s, SunEphemeris model) {
  detail::require_finite_tt(tt_s, "sun_position_gcrf_m");
  switch (model) {
    case SunEphemeris::kErfaEpv00:
      return sun_erfa(tt_s);
    case SunEphemeris::kMontenbruckGill:
      return sun_montenbruck_gill(tt_s);
    case SunEphemeris::kAlmanac:
      return sun_almanac(tt_s);
  }
  throw std::invalid_argument("sun_position_gcrf_m: unknown SunEphemeris value");
}

double mean_sun_longitude_rad(double tt_s) {
  const double n = almanac_days_utc(tt_s, "mean_sun_longitude_rad");
  // Reduce in degrees first: 0.9856474 n reaches ~1e4° and the reduction is then exact.
  return wrap_two_pi(std::fmod(mean_longitude_deg(n), 360.0) * kDegToRad);
}

double apparent_sun_right_ascension_rad(double tt_s) {
  return apparent_ra_from_days(almanac_days_utc(tt_s, "apparent_sun_right_ascension_rad"));
}

double ltan_to_raan_rad(double ltan_hours, double tt_s, LtanSun sun, LtanFrame frame) {
  if (!std::isfinite(ltan_hours)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", ltan_hours);
    throw std::invalid_argument(std::string("ltan_to_raan_rad: LTAN = ") + buf + " h is not finite");
  }
  double alpha = 0.0;
  switch (sun) {
    case LtanSun::kMean:
      alpha = mean_sun_longitude_rad(tt_s);
      break;
    case LtanSun::kApparent:
      alpha = apparent_sun_right_ascension_rad(tt_s);
      break;
  }
  double raan = alpha + 15.0 * kDegToRad * (ltan_hours - 12.0);
  if (frame == LtanFrame::kJ2000) {
    const Eigen::Vector3d n_gcrf = mean_of_date_to_gcrf(Eigen::Vector3d(std::cos(raan), std::sin(raan), 0.0), tt_s);
    raan = std::atan2(n_gcrf.y(), n_gcrf.x());
  }
  return wrap_two_pi(raan);
}

}  // namespace sailforce::astro
