// The map file (share/maps/README.md): building an EarthMap, checked, and reading and writing it
// (a 256-byte little-endian header, float32 or uint16-quantised values, optionally gzip). Every
// check is here, so a map in memory is always one that could have been loaded.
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

// ---- shipped format (share/maps/README.md) ----
constexpr std::array<char, 8> kMagic = {'S', 'A', 'I', 'L', 'F', 'M', 'A', 'P'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kHeaderSize = 256;
constexpr std::uint32_t kEncodingFloat32 = 1;
constexpr std::uint32_t kEncodingUint16 = 2;
constexpr std::uint16_t kMissingCode = 0xFFFF;
constexpr std::size_t kQuantityLen = 32, kUnitsLen = 16, kDescriptionLen = 128;

// Where a bad value is, for the error message.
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

}  // namespace sailforce::earth
