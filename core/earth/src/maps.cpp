#include <sailforce/earth/maps.hpp>

#include "gz_io.hpp"

#include <sailforce/io/files.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sailforce::earth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ---- shipped format (share/maps/README.md) ----
constexpr std::array<char, 8> kMagic = {'S', 'A', 'I', 'L', 'F', 'M', 'A', 'P'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kHeaderSize = 256;
constexpr std::uint32_t kEncodingFloat32 = 1;
constexpr std::uint32_t kEncodingUint16 = 2;
constexpr std::uint16_t kMissingCode = 0xFFFF;
constexpr std::size_t kQuantityLen = 32, kUnitsLen = 16, kDescriptionLen = 128;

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

std::string fmt_cell(const MapHeader& h, int month, int row, int col, double v) {
  std::ostringstream os;
  os.precision(10);
  os << "month " << month + 1 << " of " << h.nmonths << ", row " << row << ", column " << col << " (lat "
     << h.lat0_deg + row * h.dlat_deg << " deg, lon " << h.lon0_deg + col * h.dlon_deg << " deg): value " << v;
  return os.str();
}

// The same, for a flat storage index k.
std::string fmt_index(const MapHeader& h, std::size_t k, double v) {
  const std::size_t per_month = static_cast<std::size_t>(h.nlon) * h.nlat;
  return fmt_cell(h, static_cast<int>(k / per_month), static_cast<int>((k / h.nlon) % h.nlat),
                  static_cast<int>(k % h.nlon), v);
}

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw std::runtime_error(origin + ": " + what);
}

void validate_header(const MapHeader& h, const std::string& origin) {
  std::ostringstream os;
  if (h.nlat <= 0 || h.nlon <= 0) {
    os << "wrong dimensions: nlat = " << h.nlat << ", nlon = " << h.nlon << " (must be > 0)";
    fail(origin, os.str());
  }
  if (h.nmonths != 1 && h.nmonths != 12) {
    os << "wrong dimensions: nmonths = " << h.nmonths << " (must be 1, annual, or 12, monthly)";
    fail(origin, os.str());
  }
  const double tol = 1e-6;
  if (!(std::abs(std::abs(h.dlat_deg) * h.nlat - 180.0) < tol) ||
      !(std::abs(std::abs(h.lat0_deg) - (90.0 - std::abs(h.dlat_deg) / 2)) < tol) ||
      (h.nlat > 1 && (h.dlat_deg > 0) != (h.lat0_deg < 0))) {
    os << "wrong dimensions: nlat = " << h.nlat << ", lat0 = " << h.lat0_deg << " deg, dlat = " << h.dlat_deg
       << " deg is not a cell-centred global grid (need nlat*|dlat| = 180, "
          "first centre at "
          "-+(90 - |dlat|/2))";
    fail(origin, os.str());
  }
  if (!(h.dlon_deg > 0) || !(std::abs(h.dlon_deg * h.nlon - 360.0) < tol) || !std::isfinite(h.lon0_deg)) {
    os << "wrong dimensions: nlon = " << h.nlon << ", dlon = " << h.dlon_deg
       << " deg does not cover 360 deg of longitude";
    fail(origin, os.str());
  }
  // A first column far outside one turn would make the look-up's index
  // arithmetic lose all precision (found by the map fuzzer: lon0 = 1e87 gave an
  // out-of-range int conversion).
  if (!(std::abs(h.lon0_deg) <= 360.0)) {
    os << "first column at lon0 = " << h.lon0_deg << " deg: must be within [-360, 360] deg";
    fail(origin, os.str());
  }
  if (h.quantity.empty() || h.quantity.size() >= kQuantityLen)
    fail(origin, "quantity name \"" + h.quantity + "\" must have 1-31 characters");
  if (h.units.size() >= kUnitsLen) fail(origin, "units \"" + h.units + "\" longer than 15");
  if (h.description.size() >= kDescriptionLen) fail(origin, "description longer than 127");
  const MapQuantity q = map_quantity_from_name(h.quantity);
  if (q == MapQuantity::kOutgoingLongwave && h.units != "W/m^2")
    fail(origin, "quantity \"olr\" needs units \"W/m^2\", got \"" + h.units + "\"");
  if (q == MapQuantity::kAlbedo && h.units != "1")
    fail(origin, "quantity \"albedo\" needs units \"1\" (dimensionless), got \"" + h.units + "\"");
}

void validate_values(const MapHeader& h, const std::vector<double>& v, const std::string& origin) {
  const std::size_t n = static_cast<std::size_t>(h.nlat) * h.nlon * h.nmonths;
  if (v.size() != n) {
    std::ostringstream os;
    os << "wrong dimensions: " << v.size() << " values for nmonths x nlat x nlon = " << h.nmonths << " x " << h.nlat
       << " x " << h.nlon << " = " << n;
    fail(origin, os.str());
  }
  const MapQuantity q = map_quantity_from_name(h.quantity);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = v[k];
    const char* rule = nullptr;
    if (!std::isfinite(x))
      rule = " is not finite (NaN, infinite or a missing-cell code)";
    else if (q != MapQuantity::kOther && x < 0.0)
      rule = q == MapQuantity::kAlbedo ? " is negative (albedo must be in [0, 1])" : " is negative (olr must be >= 0)";
    else if (q == MapQuantity::kAlbedo && x > 1.0)
      rule = " is > 1 (albedo must be in [0, 1])";
    if (rule) fail(origin, "bad cell: " + fmt_index(h, k, x) + rule);
  }
}

// ---- little-endian byte helpers ----
void put_u32(std::string& b, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((x >> (8 * i)) & 0xFF));
}
void put_f64(std::string& b, double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<char>((u >> (8 * i)) & 0xFF));
}
void put_text(std::string& b, const std::string& s, std::size_t len) {
  std::string f = s;
  f.resize(len, '\0');
  b += f;
}
std::uint32_t get_u32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}
double get_f64(const unsigned char* p) {
  std::uint64_t u = 0;
  for (int i = 7; i >= 0; --i) u = (u << 8) | p[i];
  double x;
  std::memcpy(&x, &u, 8);
  return x;
}
std::string get_text(const unsigned char* p, std::size_t len) {
  std::size_t n = 0;
  while (n < len && p[n] != 0) ++n;
  return std::string(reinterpret_cast<const char*>(p), n);
}

double uint16_step(const MapHeader& h, const std::vector<double>& v, double& offset) {
  switch (map_quantity_from_name(h.quantity)) {
    case MapQuantity::kAlbedo:
      offset = 0.0;
      return std::ldexp(1.0, -15);
    case MapQuantity::kOutgoingLongwave:
      offset = 0.0;
      return std::ldexp(1.0, -7);
    case MapQuantity::kOther:
      break;
  }
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  offset = *lo;
  return *hi > *lo ? (*hi - *lo) / 65534.0 : 1.0;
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

EarthMap::EarthMap(MapHeader header, std::vector<double> values, std::string origin)
    : header_(std::move(header)),
      quantity_(map_quantity_from_name(header_.quantity)),
      values_(std::move(values)),
      origin_(std::move(origin)) {
  validate_header(header_, origin_);
  validate_values(header_, values_, origin_);
}

EarthMap EarthMap::load(const std::string& path) {
  // The header first, then exactly the payload it implies: a gzip bomb (a small
  // grid followed by gigabytes of zeros) is inflated one byte past that size,
  // never further.
  detail::GzInput in(path, kMaxMapFileBytes);
  std::array<unsigned char, kHeaderSize> header_bytes{};
  const std::size_t got = in.read(reinterpret_cast<char*>(header_bytes.data()), kHeaderSize);
  const unsigned char* p = header_bytes.data();
  if (got < kHeaderSize)
    fail(path, "file too short for the 256-byte header (" + std::to_string(got) + " bytes after decompression)");
  if (std::memcmp(p, kMagic.data(), kMagic.size()) != 0) fail(path, "not a sailforce map (magic \"SAILFMAP\" missing)");
  const std::uint32_t version = get_u32(p + 8);
  if (version != kVersion) fail(path, "unsupported map format version " + std::to_string(version) + " (expected 1)");
  const std::uint32_t header_size = get_u32(p + 12);
  if (header_size != kHeaderSize) fail(path, "bad header size " + std::to_string(header_size));
  MapHeader h;
  const std::uint32_t nlat = get_u32(p + 16), nlon = get_u32(p + 20), nmonths = get_u32(p + 24);
  const std::uint32_t encoding = get_u32(p + 28);
  if (nlat > 100000 || nlon > 100000 || nmonths > 1000)
    fail(path, "wrong dimensions: nlat = " + std::to_string(nlat) + ", nlon = " + std::to_string(nlon) +
                   ", nmonths = " + std::to_string(nmonths));
  h.nlat = static_cast<int>(nlat);
  h.nlon = static_cast<int>(nlon);
  h.nmonths = static_cast<int>(nmonths);
  h.lat0_deg = get_f64(p + 32);
  h.dlat_deg = get_f64(p + 40);
  h.lon0_deg = get_f64(p + 48);
  h.dlon_deg = get_f64(p + 56);
  const double step = get_f64(p + 64), offset = get_f64(p + 72);
  h.quantity = get_text(p + 80, kQuantityLen);
  h.units = get_text(p + 80 + kQuantityLen, kUnitsLen);
  h.description = get_text(p + 80 + kQuantityLen + kUnitsLen, kDescriptionLen);
  validate_header(h, path);

  const std::size_t n = static_cast<std::size_t>(nlat) * nlon * nmonths;
  if (n > kMaxMapCells) {
    std::ostringstream os;
    os << "grid too large: nmonths x nlat x nlon = " << nmonths << " x " << nlat << " x " << nlon << " = " << n
       << " cells; the limit is " << kMaxMapCells << " cells";
    fail(path, os.str());
  }
  std::size_t bytes_per = 0;
  if (encoding == kEncodingFloat32)
    bytes_per = 4;
  else if (encoding == kEncodingUint16)
    bytes_per = 2;
  else
    fail(path, "unknown payload encoding " + std::to_string(encoding));
  const std::size_t expected = n * bytes_per;
  std::string raw(expected, '\0');
  const std::size_t payload = in.read(raw.data(), expected);
  if (payload != expected || in.more_follows()) {
    std::ostringstream os;
    os << "wrong dimensions: payload has ";
    if (payload == expected)
      os << "more than " << expected << " bytes (decompression stopped there)";
    else
      os << payload << " bytes";
    os << ", header nmonths x nlat x nlon = " << nmonths << " x " << nlat << " x " << nlon << " needs " << expected;
    fail(path, os.str());
  }
  if (encoding == kEncodingUint16 && !(std::isfinite(step) && step > 0 && std::isfinite(offset)))
    fail(path, "bad uint16 step/offset in header");
  std::vector<double> v(n);
  const auto* q = reinterpret_cast<const unsigned char*>(raw.data());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < n; ++k) {
    if (encoding == kEncodingFloat32) {
      const std::uint32_t u = get_u32(q + 4 * k);
      float f;
      std::memcpy(&f, &u, 4);
      v[k] = f;
    } else {
      const std::uint16_t c = static_cast<std::uint16_t>(q[2 * k] | (q[2 * k + 1] << 8));
      v[k] = c == kMissingCode ? nan : offset + step * c;
    }
  }
  return EarthMap(std::move(h), std::move(v), path);
}

void EarthMap::save(const std::string& path, MapEncoding encoding) const {
  std::string b;
  b.reserve(kHeaderSize + values_.size() * 4);
  b.append(kMagic.data(), kMagic.size());
  put_u32(b, kVersion);
  put_u32(b, kHeaderSize);
  put_u32(b, static_cast<std::uint32_t>(header_.nlat));
  put_u32(b, static_cast<std::uint32_t>(header_.nlon));
  put_u32(b, static_cast<std::uint32_t>(header_.nmonths));
  put_u32(b, encoding == MapEncoding::kFloat32 ? kEncodingFloat32 : kEncodingUint16);
  put_f64(b, header_.lat0_deg);
  put_f64(b, header_.dlat_deg);
  put_f64(b, header_.lon0_deg);
  put_f64(b, header_.dlon_deg);
  double offset = 0.0, step = 0.0;
  if (encoding == MapEncoding::kUint16) step = uint16_step(header_, values_, offset);
  put_f64(b, step);
  put_f64(b, offset);
  put_text(b, header_.quantity, kQuantityLen);
  put_text(b, header_.units, kUnitsLen);
  put_text(b, header_.description, kDescriptionLen);
  b.resize(kHeaderSize, '\0');
  for (std::size_t k = 0; k < values_.size(); ++k) {
    if (encoding == MapEncoding::kFloat32) {
      const float f = static_cast<float>(values_[k]);
      if (!std::isfinite(f)) fail(path, "cannot encode as float32: " + fmt_index(header_, k, values_[k]));
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      put_u32(b, u);
    } else {
      const double c = std::nearbyint((values_[k] - offset) / step);
      if (!(c >= 0 && c <= 65534))
        fail(path, "cannot encode as uint16 (step " + std::to_string(step) + "): " + fmt_index(header_, k, values_[k]));
      const auto u = static_cast<std::uint16_t>(c);
      b.push_back(static_cast<char>(u & 0xFF));
      b.push_back(static_cast<char>(u >> 8));
    }
  }
  // Compressed in memory, then written to a temporary in the target folder and
  // renamed: a full disk or a failed write leaves an existing map as it was
  // (and no temporary behind).
  try {
    io::write_file_atomic(path, detail::gzip_compress(b));
  } catch (const io::FileError& e) {
    fail(path, "cannot write the map: " + e.reason());
  }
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
