#pragma once
/// \file
/// Readers for the public source maps and the CERES → shipped-map conversion used by the
/// `sailforce-maps` tool (share/maps/README.md). Both readers throw std::runtime_error naming
/// the file and the first bad line/field.

#include <sailforce/earth/maps.hpp>

#include <array>
#include <string>
#include <vector>

namespace sailforce::earth {

/// One CERES `.grid` file of the SYN1deg Ed4A monthly climatology (gzip or plain ASCII;
/// 360 lines = longitudes 0.5…359.5 °E, 180 values per line = latitudes −89.5…89.5).
/// Returns 180 × 360 values in the shipped layout (row 0 = 89.5°S, column 0 = 179.5°W,
/// global_grid_header(…, 180, 360, …)). Values must be finite and ≥ 0.
std::vector<double> read_ceres_grid(const std::string& path);

/// A Basilisk CERES albedo CSV (`earth_albedo_ceres2018_*_basilisk.csv`): no header, nlat rows
/// (row 0 = south pole), nlon comma-separated columns (column 0 = 179.5°W at 1°), any
/// resolution with nlon = 2·nlat. Returns a one-month ("annual") albedo map.
EarthMap read_basilisk_albedo_csv(const std::string& path);

/// Options of the CERES conversion.
struct CeresConversionOptions {
  double s0_wpm2 = 1361.0;  ///< total solar irradiance for Q (CERES Ed4 normalisation)
  /// Rows whose monthly-mean insolation Q is below this are polar night: albedo undefined,
  /// filled from the nearest valid row of the same month (its zonal mean).
  double polar_night_threshold_wpm2 = 0.1;
  /// Data span of the climatology (months averaged per calendar month): Mar 2000 – Aug 2017.
  int first_year = 2000, first_month = 3, last_year = 2017, last_month = 8;
};

/// Per-month diagnostics of the conversion.
struct CeresMonthReport {
  double olr_mean_wpm2 = 0;               ///< area-weighted global mean OLR
  double sw_mean_wpm2 = 0;                ///< area-weighted global mean reflected SW
  double insolation_mean_wpm2 = 0;        ///< area-weighted global mean Q
  double albedo_area_mean = 0;            ///< area-weighted global mean of the shipped albedo
  double albedo_insolation_weighted = 0;  ///< Σ a Q cos lat / Σ Q cos lat (shipped albedo)
  double planetary_albedo = 0;            ///< Σ SW cos lat / Σ Q cos lat (source data)
  int polar_night_rows = 0;               ///< rows filled
  int clamped_high = 0;                   ///< cells with SW/Q > 1 set to 1
  int year_count = 0;                     ///< years averaged into Q for this month
};

/// Result of the conversion: 12-month OLR (W/m²) and albedo maps in the shipped layout.
struct CeresMaps {
  EarthMap olr;
  EarthMap albedo;
  std::array<CeresMonthReport, 12> report;
};

/// Reads `toa_lw_all_olr_monthMM.grid[.gz]` and `toa_sw_all_reflected_monthMM.grid[.gz]`
/// (MM = 01…12) from input_dir: OLR is used directly; albedo = SW / Q with Q the monthly mean
/// (over the days of that month in the years the climatology covers) of the daily-mean TOA
/// insolation averaged over the cell's latitude band, clamped to [0, 1]; polar-night rows per
/// options.
CeresMaps convert_ceres_climatology(const std::string& input_dir, const CeresConversionOptions& options = {});

/// Insolation-weighted global mean Σ a Q cos lat / Σ Q cos lat of one month of an albedo map
/// (Q: monthly_mean_insolation_wpm2 for calendar month month_index + 1 over years
/// first_year … last_year, S0 irrelevant).
double insolation_weighted_mean(const EarthMap& albedo, int month_index, int first_year = 2000, int last_year = 2017);

}  // namespace sailforce::earth
