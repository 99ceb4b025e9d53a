#pragma once
/// \file
/// Gridded Earth radiation maps (model.md §7): a stack of 1 (annual) or 12
/// (monthly) global latitude × longitude grids of one quantity, the shipped
/// file format (share/maps/README.md), spatial and time interpolation, and the
/// UTC → fractional-month helpers.
///
/// Grid convention: cell-centred global grid. Row i has latitude lat0 + i·dlat
/// (dlat may be negative for north-to-south files), column j has longitude lon0
/// + j·dlon (dlon > 0, east), both in degrees, geocentric latitude on a sphere.
/// nlat·|dlat| = 180°, nlon·dlon = 360°. Storage is month-major:
/// values()[(month·nlat + row)·nlon + column].

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::earth {

/// What a map holds; decides the value check on load.
enum class MapQuantity {
  kOutgoingLongwave,  ///< name "olr", units "W/m^2": exitance, finite and ≥ 0
  kAlbedo,            ///< name "albedo", units "1": albedo coefficient, finite and in [0,
                      ///< 1]
  kOther,             ///< any other name: finite values only
};

/// Quantity of a header name: "olr" → kOutgoingLongwave, "albedo" → kAlbedo,
/// else kOther.
MapQuantity map_quantity_from_name(std::string_view name);

/// Self-description of a map (the header of the shipped format).
struct MapHeader {
  std::string quantity;     ///< "olr", "albedo" or another name (≤ 31 ASCII characters)
  std::string units;        ///< "W/m^2" for olr, "1" for albedo (≤ 15 characters)
  std::string description;  ///< free provenance text (≤ 127 characters)
  int nlat = 0;             ///< rows
  int nlon = 0;             ///< columns
  int nmonths = 0;          ///< 1 (annual map) or 12 (January … December)
  double lat0_deg = 0.0;    ///< latitude of the centre of row 0 [deg]
  double dlat_deg = 0.0;    ///< latitude step between rows [deg], ±180/nlat
  double lon0_deg = 0.0;    ///< longitude of the centre of column 0 [deg, east]
  double dlon_deg = 0.0;    ///< longitude step between columns [deg], 360/nlon
};

/// Header of a cell-centred global grid: rows south → north from −90 + Δlat/2,
/// columns east from −180 + Δlon/2 (the shipped and Basilisk layout).
MapHeader global_grid_header(std::string quantity, std::string units, int nlat, int nlon, int nmonths,
                             std::string description = {});

/// Payload encodings of the shipped format (share/maps/README.md).
enum class MapEncoding {
  kFloat32,  ///< IEEE float32 little-endian
  kUint16,   ///< little-endian uint16 code q, value = offset + step·q; q = 65535
             ///< marks a missing cell (refused on load). Step: 2^-15 for albedo,
             ///< 2^-7 W/m² for olr, (max − min)/65534 otherwise; quantisation
             ///< error ≤ step/2.
};

/// Spatial interpolation.
enum class SpatialInterpolation {
  kBilinear,  ///< bilinear between the 4 surrounding cell centres; wraps in
              ///< longitude, clamps at the first/last row in latitude (constant
              ///< poleward of the outer centres)
  kNearest,   ///< value of the cell containing the point
};

/// Time interpolation between the months of a 12-month stack.
enum class TimeInterpolation {
  kLinear,   ///< linear in time between month centres (mid-month instants, month
             ///< lengths of a mean year: February 28.25 d), wrapping December ↔
             ///< January
  kNearest,  ///< the calendar month containing the date
};

/// Two months and the weight of the second: value = (1 − w)·map[month0] +
/// w·map[month1].
struct MonthBlend {
  int month0 = 0;      ///< 0-based month index
  int month1 = 0;      ///< 0-based month index
  double weight1 = 0;  ///< w ∈ [0, 1]
};

/// Fractional month f ∈ [0, 12) of a UTC epoch: f = (m − 1) + (time since the
/// 1st of month m, 00:00) / (length of month m), so the centre of January is f
/// = 0.5. \param t_utc_s UTC seconds since 2000-01-01T12:00:00 UTC, days of
/// 86400 s (leap seconds are
///                ignored: ≤ 1 s, irrelevant for monthly maps). Valid for years
///                1600–2400.
double fractional_month_from_utc_seconds(double t_utc_s);

/// Fractional month of a calendar day of year: day_of_year = 1.0 at 1 January
/// 00:00 UTC, 1.5 at 1 January noon; valid range [1, 366) (common years) or [1,
/// 367) (leap years); throws std::invalid_argument outside.
double fractional_month_from_day_of_year(int year, double day_of_year);

/// Months to blend for fractional month f (any real, taken modulo 12) in a
/// stack of nmonths (1 → always month 0; 12 → monthly; other counts throw
/// std::invalid_argument). kLinear: month0 is the month whose centre last
/// passed, weight1 = days since that centre / days between the two centres;
/// kNearest: the month containing f, weight1 = 0.
MonthBlend month_blend(double fractional_month, int nmonths, TimeInterpolation mode);

/// Area-weighted mean of one month of a grid given row latitudes: Σ v cos(lat)
/// / Σ cos(lat) (the exact band-area weight for equal-height rows).
double area_weighted_mean(const double* month_values, int nlat, int nlon, double lat0_deg, double dlat_deg);

/// Largest grid EarthMap::load accepts: 2^24 cells (16.8 million; a 0.25 deg
/// monthly map has 12.4 million, the shipped 1 deg maps 0.78 million), i.e. at
/// most 64 MiB of payload and 128 MiB of values in memory.
inline constexpr std::size_t kMaxMapCells = std::size_t{1} << 24;
/// Largest map file EarthMap::load opens (its size on disk, gzip-compressed or
/// not): the largest payload stored uncompressed, plus header and gzip framing,
/// with room to spare.
inline constexpr std::uint64_t kMaxMapFileBytes = std::uint64_t{80} << 20;

/// A validated map. Construction (from memory or file) refuses bad data with
/// std::runtime_error naming the source and the first bad cell (month, row,
/// column, lat, lon, value); nothing is silently replaced. Immutable and
/// thread-safe afterwards.
class EarthMap {
 public:
  /// Validates the header (grid, dimensions, units) and every value for the
  /// quantity. \param origin name used in messages (the file name when loaded).
  EarthMap(MapHeader header, std::vector<double> values, std::string origin = "<memory>");

  /// Loads the shipped format, gzip-compressed or not (share/maps/README.md).
  /// Throws std::runtime_error naming the file for a missing/unreadable file,
  /// one that is not a regular file (a FIFO, a device or a directory: refused
  /// without blocking), a file over kMaxMapFileBytes, a bad magic/version, a
  /// grid over kMaxMapCells, a truncated or corrupt gzip stream, a payload size
  /// that does not match the header (decompression stops one byte past the size
  /// the header implies, so a gzip bomb costs no memory), or a bad value.
  static EarthMap load(const std::string& path);

  /// Writes the shipped format, gzip-compressed (level 9), atomically: to a
  /// temporary created exclusively in the target folder, then renamed, so a
  /// failed write (full disk, ...) leaves an existing file unchanged. A value
  /// that the encoding cannot hold (uint16 range, float32 overflow) throws
  /// std::runtime_error (no clipping), as does a failed write.
  void save(const std::string& path, MapEncoding encoding = MapEncoding::kUint16) const;

  const MapHeader& header() const { return header_; }
  MapQuantity quantity() const { return quantity_; }
  const std::string& origin() const { return origin_; }
  int nlat() const { return header_.nlat; }
  int nlon() const { return header_.nlon; }
  int nmonths() const { return header_.nmonths; }
  /// Latitude / longitude of a row / column centre [deg].
  double latitude_deg(int row) const { return header_.lat0_deg + row * header_.dlat_deg; }
  double longitude_deg(int column) const { return header_.lon0_deg + column * header_.dlon_deg; }

  /// Raw values, month-major then row then column (see file comment).
  const std::vector<double>& values() const { return values_; }
  /// Start of one month's nlat × nlon block.
  const double* month_data(int month) const {
    return values_.data() + static_cast<std::size_t>(month) * header_.nlat * header_.nlon;
  }
  std::size_t index(int month, int row, int column) const {
    return (static_cast<std::size_t>(month) * header_.nlat + row) * header_.nlon + column;
  }
  double cell(int month, int row, int column) const { return values_[index(month, row, column)]; }

  /// Value of one month at geocentric latitude lat_rad ∈ [−π/2, π/2] and east
  /// longitude lon_rad (any real, wrapped). Non-finite angles throw
  /// std::invalid_argument, a month index outside [0, nmonths)
  /// std::out_of_range.
  double value(double lat_rad, double lon_rad, int month,
               SpatialInterpolation mode = SpatialInterpolation::kBilinear) const;
  /// Value at fractional month f (fractional_month_from_utc_seconds), blended
  /// per `time`.
  double value_at(double lat_rad, double lon_rad, double fractional_month,
                  SpatialInterpolation space = SpatialInterpolation::kBilinear,
                  TimeInterpolation time = TimeInterpolation::kLinear) const;
  /// Value at a UTC epoch (UTC seconds since 2000-01-01T12:00:00 UTC).
  double value_at_utc(double lat_rad, double lon_rad, double t_utc_s,
                      SpatialInterpolation space = SpatialInterpolation::kBilinear,
                      TimeInterpolation time = TimeInterpolation::kLinear) const;

  /// Area-weighted (cos lat) global mean of one month.
  double global_mean(int month) const;

 private:
  MapHeader header_;
  MapQuantity quantity_;
  std::vector<double> values_;
  std::string origin_;
};

/// File names of the shipped maps, relative to the data directory (share/ in
/// the source tree, <prefix>/share/sailforce/ when installed).
inline constexpr const char* kShippedOlrMap = "maps/ceres_syn1deg_ed4a_olr_monthly_1deg.sfmap.gz";
inline constexpr const char* kShippedAlbedoMap = "maps/ceres_syn1deg_ed4a_albedo_monthly_1deg.sfmap.gz";

}  // namespace sailforce::earth
