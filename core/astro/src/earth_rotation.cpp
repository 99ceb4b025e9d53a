#include <sailforce/astro/earth_rotation.hpp>

#include <sailforce/astro/elements.hpp>
#include <sailforce/astro/time.hpp>

#include "time_internal.hpp"

#include <erfa.h>

#include <sailforce/constants.hpp>

#include <cmath>
#include <stdexcept>

namespace sailforce::astro {
namespace {

struct Instants {
  Epoch tt;
  detail::UtcJd ut1;  // UT1 := UTC
};

Instants instants(double tt_s, const char* caller) {
  return Instants{epoch_from_tt_seconds(tt_s), detail::tt_seconds_to_utc_jd(tt_s, caller)};
}

double gmst_of(const Instants& t) { return eraGmst06(t.ut1.utc1, t.ut1.utc2, t.tt.jd1, t.tt.jd2); }

}  // namespace

double gmst_rad(double tt_s) { return wrap_two_pi(gmst_of(instants(tt_s, "gmst_rad"))); }

double gmst_rad_with_offset(double tt_s, double tt_minus_utc_s) {
  // ERFA's own split (eraTttai, eraTaiutc) keeps the whole days in the first part and moves the
  // offset into the second; doing the same keeps the UTC fraction exact to one rounding.
  const Epoch tt = epoch_from_tt_seconds(tt_s);
  const double ut1_2 = tt.jd2 - tt_minus_utc_s / kSecondsPerDay;
  return wrap_two_pi(eraGmst06(tt.jd1, ut1_2, tt.jd1, tt.jd2));
}

Eigen::Matrix3d rot_itrf_from_gcrf(double tt_s, EarthRotationModel model) {
  const Instants t = instants(tt_s, "rot_itrf_from_gcrf");
  switch (model) {
    case EarthRotationModel::kGmst: {
      const double g = gmst_of(t);
      const double c = std::cos(g);
      const double s = std::sin(g);
      Eigen::Matrix3d rot;
      rot << c, s, 0.0,  //
          -s, c, 0.0,    //
          0.0, 0.0, 1.0;
      return rot;
    }
    case EarthRotationModel::kIau2006: {
      double rc2t[3][3];
      eraC2t06a(t.tt.jd1, t.tt.jd2, t.ut1.utc1, t.ut1.utc2, 0.0, 0.0, rc2t);
      Eigen::Matrix3d rot;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) rot(i, j) = rc2t[i][j];
      }
      return rot;
    }
  }
  throw std::invalid_argument("rot_itrf_from_gcrf: unknown EarthRotationModel value");
}

LatLon lat_lon_from_itrf(const Eigen::Vector3d& r_itrf) {
  double lon = std::atan2(r_itrf.y(), r_itrf.x());
  if (lon <= -kPi) lon = kPi;  // atan2(−0, x < 0) = −π: keep the documented (−π, π]
  return LatLon{std::atan2(r_itrf.z(), std::hypot(r_itrf.x(), r_itrf.y())), lon};
}

}  // namespace sailforce::astro
