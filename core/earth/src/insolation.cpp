#include <sailforce/earth/insolation.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sailforce::earth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }
int days_in_month(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : kDays[m - 1];
}
// Days from 2000-01-01 to y-m-d (proleptic Gregorian).
long days_from_2000(int y, int m, int d) {
  const int yy = y - (m <= 2);
  const long era = (yy >= 0 ? yy : yy - 399) / 400;
  const long yoe = yy - era * 400;
  const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468 - 10957;
}

}  // namespace

SunDeclination low_precision_sun(double n) {
  const double L = (280.460 + 0.9856474 * n) * kDeg;
  const double g = (357.528 + 0.9856003 * n) * kDeg;
  const double lambda = L + (1.915 * std::sin(g) + 0.020 * std::sin(2 * g)) * kDeg;
  const double eps = (23.439 - 0.0000004 * n) * kDeg;
  SunDeclination s;
  s.declination_rad = std::asin(std::sin(eps) * std::sin(lambda));
  s.distance_au = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2 * g);
  return s;
}

double daily_mean_insolation_wpm2(double lat_rad, double dec_rad, double distance_au, double s0_wpm2) {
  const double sp = std::sin(lat_rad), cp = std::cos(lat_rad);
  const double sd = std::sin(dec_rad), cd = std::cos(dec_rad);
  // cos h0 = −tanφ tanδ written without the tangents so that φ = ±90° is exact.
  double h0;
  if (cp * cd <= 0.0)
    h0 = sp * sd > 0 ? kPi : 0.0;
  else
    h0 = std::acos(std::clamp(-(sp * sd) / (cp * cd), -1.0, 1.0));
  const double q = (s0_wpm2 / kPi) / (distance_au * distance_au) * (h0 * sp * sd + cp * cd * std::sin(h0));
  return std::max(0.0, q);
}

double monthly_mean_insolation_wpm2(double lat_south_rad, double lat_north_rad, int month, int first_year,
                                    int last_year, double s0_wpm2) {
  if (month < 1 || month > 12 || last_year < first_year)
    throw std::invalid_argument("monthly_mean_insolation: bad month " + std::to_string(month) + " or year range " +
                                std::to_string(first_year) + "-" + std::to_string(last_year));
  // 4-point Gauss–Legendre in sin(lat) = area weighting over the band.
  static constexpr double kX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static constexpr double kW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const double s_lo = std::sin(lat_south_rad), s_hi = std::sin(lat_north_rad);
  double lats[4];
  for (int k = 0; k < 4; ++k)
    lats[k] = std::asin(std::clamp(0.5 * (s_lo + s_hi) + 0.5 * (s_hi - s_lo) * kX[k], -1.0, 1.0));
  double sum = 0.0;
  long days = 0;
  for (int y = first_year; y <= last_year; ++y) {
    for (int d = 1; d <= days_in_month(y, month); ++d, ++days) {
      // 12:00 UTC of that day, in days since J2000.0.
      const SunDeclination sun = low_precision_sun(static_cast<double>(days_from_2000(y, month, d)));
      double q = 0.0;
      for (int k = 0; k < 4; ++k)
        q += 0.5 * kW[k] * daily_mean_insolation_wpm2(lats[k], sun.declination_rad, sun.distance_au, s0_wpm2);
      sum += q;
    }
  }
  return sum / static_cast<double>(days);
}

}  // namespace sailforce::earth
