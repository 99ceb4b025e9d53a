#include <erfa.h>
#include <erfam.h>

#include <cmath>
#include <sailforce/astro/moon.hpp>
#include <sailforce/constants.hpp>
#include <stdexcept>

namespace sailforce::astro {

Eigen::Vector3d moon_position_gcrf_m(double tt_s) {
  if (!std::isfinite(tt_s)) throw std::invalid_argument("moon_position_gcrf_m: non-finite TT epoch");
  double pv[2][3];
  // J2000 method (eraMoon98 note 1): the argument is handled internally as days from J2000.
  eraMoon98(kJulianDateJ2000, tt_s / kSecondsPerDay, pv);
  return Eigen::Vector3d(pv[0][0], pv[0][1], pv[0][2]) * ERFA_DAU;
}

}  // namespace sailforce::astro
