// Earth maps in use: the global grid, the calendar that turns an epoch into a fractional month,
// the blend of two months, look-ups (nearest or bilinear) and area-weighted means. The file
// format and the checks of a map are in map_file.cpp.
#include <sailforce/earth/maps.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sailforce::earth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ---- calendar (proleptic Gregorian, days since 1970-01-01; H. Hinnant's
// algorithm) ----
void civil_from_days(std::int64_t z, std::int64_t& y, int& m, int& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  y = yoe + era * 400;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y += m <= 2;
}

bool is_leap(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(std::int64_t y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap(y) ? 29 : kDays[m - 1];
}

}  // namespace

MapQuantity map_quantity_from_name(std::string_view name) {
  if (name == "olr") return MapQuantity::kOutgoingLongwave;
  if (name == "albedo") return MapQuantity::kAlbedo;
  return MapQuantity::kOther;
}

MapHeader global_grid_header(std::string quantity, std::string units, int nlat, int nlon, int nmonths,
                             std::string description) {
  MapHeader h;
  h.quantity = std::move(quantity);
  h.units = std::move(units);
  h.description = std::move(description);
  h.nlat = nlat;
  h.nlon = nlon;
  h.nmonths = nmonths;
  h.dlat_deg = nlat > 0 ? 180.0 / nlat : 0.0;
  h.dlon_deg = nlon > 0 ? 360.0 / nlon : 0.0;
  h.lat0_deg = -90.0 + h.dlat_deg / 2;
  h.lon0_deg = -180.0 + h.dlon_deg / 2;
  return h;
}

double fractional_month_from_utc_seconds(double t_utc_s) {
  if (!std::isfinite(t_utc_s)) throw std::invalid_argument("fractional month: time not finite");
  // Days since 1970-01-01 00:00 UTC: J2000 (2000-01-01T12:00) is day 10957.5.
  const double days = t_utc_s / 86400.0 + 10957.5;
  const double day0 = std::floor(days);
  std::int64_t y;
  int m, d;
  civil_from_days(static_cast<std::int64_t>(day0), y, m, d);
  const double into_month = (d - 1) + (days - day0);
  return (m - 1) + into_month / days_in_month(y, m);
}

double fractional_month_from_day_of_year(int year, double day_of_year) {
  const double len = is_leap(year) ? 366.0 : 365.0;
  if (!(day_of_year >= 1.0 && day_of_year < len + 1.0))
    throw std::invalid_argument("day of year " + std::to_string(day_of_year) + " outside [1, " +
                                std::to_string(len + 1.0) + ") for year " + std::to_string(year));
  const double t = day_of_year - 1.0;  // days since 1 January 00:00
  int m = 1;
  double start = 0.0;
  while (m < 12 && t >= start + days_in_month(year, m)) start += days_in_month(year, m++);
  return (m - 1) + (t - start) / days_in_month(year, m);
}

MonthBlend month_blend(double fractional_month, int nmonths, TimeInterpolation mode) {
  MonthBlend b;
  if (nmonths <= 1) return b;
  if (nmonths != 12) throw std::invalid_argument("month_blend: need 1 or 12 months");
  if (!std::isfinite(fractional_month)) throw std::invalid_argument("month_blend: f not finite");
  const double f = fractional_month - 12.0 * std::floor(fractional_month / 12.0);  // [0, 12)
  const int m = std::min(11, static_cast<int>(f));
  if (mode == TimeInterpolation::kNearest) {
    b.month0 = b.month1 = m;
    return b;
  }
  // Linear in time between mid-month instants, with the month lengths of a mean
  // year.
  static constexpr double kLen[12] = {31, 28.25, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const double frac = f - m;
  double elapsed;  // days since the centre of month0
  if (frac >= 0.5) {
    b.month0 = m;
    elapsed = (frac - 0.5) * kLen[m];
  } else {
    b.month0 = (m + 11) % 12;
    elapsed = 0.5 * kLen[b.month0] + frac * kLen[m];
  }
  b.month1 = (b.month0 + 1) % 12;
  b.weight1 = std::clamp(elapsed / (0.5 * (kLen[b.month0] + kLen[b.month1])), 0.0, 1.0);
  return b;
}

double area_weighted_mean(const double* v, int nlat, int nlon, double lat0_deg, double dlat_deg) {
  double sw = 0.0, s = 0.0;
  for (int i = 0; i < nlat; ++i) {
    const double w = std::cos((lat0_deg + i * dlat_deg) * kDeg);
    double row = 0.0;
    for (int j = 0; j < nlon; ++j) row += v[static_cast<std::size_t>(i) * nlon + j];
    s += w * row;
    sw += w * nlon;
  }
  return s / sw;
}
double EarthMap::value(double lat_rad, double lon_rad, int month, SpatialInterpolation mode) const {
  const MapHeader& h = header_;
  if (!std::isfinite(lat_rad) || !std::isfinite(lon_rad))
    throw std::invalid_argument(origin_ + ": map look-up at a non-finite latitude/longitude");
  if (month < 0 || month >= h.nmonths)
    throw std::out_of_range(origin_ + ": month index " + std::to_string(month) + " of " + std::to_string(h.nmonths));
  const double lat_deg = lat_rad / kDeg;
  const double lon_deg = lon_rad / kDeg;
  // Fractional indices: row r at lat0 + r·dlat, column c at lon0 + c·dlon.
  double fr = std::clamp((lat_deg - h.lat0_deg) / h.dlat_deg, -1.0, static_cast<double>(h.nlat));
  double fc = (lon_deg - h.lon0_deg) / h.dlon_deg;
  fc -= h.nlon * std::floor(fc / h.nlon);  // [0, nlon) up to rounding
  fc = std::clamp(fc, 0.0, static_cast<double>(h.nlon));
  const double* m = month_data(month);
  if (mode == SpatialInterpolation::kNearest) {
    const int r = std::clamp(static_cast<int>(std::lround(fr)), 0, h.nlat - 1);
    int c = static_cast<int>(std::lround(fc));
    if (c >= h.nlon) c -= h.nlon;
    return m[static_cast<std::size_t>(r) * h.nlon + c];
  }
  fr = std::clamp(fr, 0.0, static_cast<double>(h.nlat - 1));
  int r0 = static_cast<int>(std::floor(fr));
  if (r0 >= h.nlat - 1) r0 = std::max(0, h.nlat - 2);
  const int r1 = std::min(r0 + 1, h.nlat - 1);
  const double wr = h.nlat > 1 ? fr - r0 : 0.0;
  int c0 = static_cast<int>(std::floor(fc));
  if (c0 >= h.nlon) c0 = h.nlon - 1;
  const int c1 = (c0 + 1) % h.nlon;
  const double wc = fc - c0;
  const auto at = [&](int r, int c) { return m[static_cast<std::size_t>(r) * h.nlon + c]; };
  return (1 - wr) * ((1 - wc) * at(r0, c0) + wc * at(r0, c1)) + wr * ((1 - wc) * at(r1, c0) + wc * at(r1, c1));
}

double EarthMap::value_at(double lat_rad, double lon_rad, double fractional_month, SpatialInterpolation space,
                          TimeInterpolation time) const {
  const MonthBlend b = month_blend(fractional_month, header_.nmonths, time);
  const double v0 = value(lat_rad, lon_rad, b.month0, space);
  if (b.weight1 == 0.0) return v0;
  return (1 - b.weight1) * v0 + b.weight1 * value(lat_rad, lon_rad, b.month1, space);
}

double EarthMap::value_at_utc(double lat_rad, double lon_rad, double t_utc_s, SpatialInterpolation space,
                              TimeInterpolation time) const {
  return value_at(lat_rad, lon_rad, fractional_month_from_utc_seconds(t_utc_s), space, time);
}

double EarthMap::global_mean(int month) const {
  return area_weighted_mean(month_data(month), header_.nlat, header_.nlon, header_.lat0_deg, header_.dlat_deg);
}

}  // namespace sailforce::earth
