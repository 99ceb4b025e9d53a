// sailforce-maps: build and inspect the gridded Earth radiation maps (share/maps/README.md).
//   sailforce-maps convert-ceres --input DIR --output DIR     CERES SYN1deg monthly climatology
//   sailforce-maps convert-basilisk --input FILE.csv --output FILE.sfmap.gz
//   sailforce-maps info FILE [--fit-degree N]
#include <sailforce/earth/map_import.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/earth/zonal_fit.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

namespace {

using namespace sailforce::earth;

const char* kMonthNames[12] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

MapEncoding encoding_from(const std::string& s) {
  return s == "float32" ? MapEncoding::kFloat32 : MapEncoding::kUint16;
}

int cmd_convert_ceres(const std::string& in, const std::string& out, double s0, double threshold,
                      const std::string& encoding) {
  CeresConversionOptions o;
  o.s0_wpm2 = s0;
  o.polar_night_threshold_wpm2 = threshold;
  const CeresMaps maps = convert_ceres_climatology(in, o);
  std::filesystem::create_directories(out);
  const auto olr_path = std::filesystem::path(out) / std::filesystem::path(kShippedOlrMap).filename();
  const auto alb_path = std::filesystem::path(out) / std::filesystem::path(kShippedAlbedoMap).filename();
  maps.olr.save(olr_path.string(), encoding_from(encoding));
  maps.albedo.save(alb_path.string(), encoding_from(encoding));
  // Read back what was written, so the table describes the shipped (quantised) files.
  const EarthMap olr = EarthMap::load(olr_path.string());
  const EarthMap alb = EarthMap::load(alb_path.string());
  std::printf("wrote %s (%ju bytes)\nwrote %s (%ju bytes)\n", olr_path.string().c_str(),
              static_cast<std::uintmax_t>(std::filesystem::file_size(olr_path)), alb_path.string().c_str(),
              static_cast<std::uintmax_t>(std::filesystem::file_size(alb_path)));
  std::printf("S0 = %.1f W/m^2, polar-night threshold Q < %.3g W/m^2\n\n", s0, threshold);
  std::printf(
      "| month | years | OLR W/m^2 | SW W/m^2 | Q W/m^2 | SW/Q | albedo (area) | albedo (Q-weighted) "
      "| polar-night rows | clamped > 1 |\n|---|---|---|---|---|---|---|---|---|---|\n");
  double s_olr = 0, s_sw = 0, s_q = 0, s_aa = 0, s_aq = 0, s_aqw = 0;
  for (int m = 0; m < 12; ++m) {
    const CeresMonthReport& r = maps.report[m];
    const double olr_mean = olr.global_mean(m), alb_mean = alb.global_mean(m);
    const double aq = insolation_weighted_mean(alb, m);
    std::printf("| %s | %d | %.2f | %.2f | %.2f | %.4f | %.4f | %.4f | %d | %d |\n", kMonthNames[m], r.year_count,
                olr_mean, r.sw_mean_wpm2, r.insolation_mean_wpm2, r.planetary_albedo, alb_mean, aq, r.polar_night_rows,
                r.clamped_high);
    s_olr += olr_mean / 12;
    s_sw += r.sw_mean_wpm2 / 12;
    s_q += r.insolation_mean_wpm2 / 12;
    s_aa += alb_mean / 12;
    s_aq += aq * r.insolation_mean_wpm2;
    s_aqw += r.insolation_mean_wpm2;
  }
  std::printf("| annual | | %.2f | %.2f | %.2f | %.4f | %.4f | %.4f | | |\n", s_olr, s_sw, s_q, s_sw / s_q, s_aa,
              s_aq / s_aqw);
  return 0;
}

int cmd_convert_basilisk(const std::string& in, const std::string& out, const std::string& encoding) {
  const EarthMap map = read_basilisk_albedo_csv(in);
  map.save(out, encoding_from(encoding));
  std::printf("wrote %s: %d x %d albedo map, area-weighted mean %.4f\n", out.c_str(), map.nlat(), map.nlon(),
              EarthMap::load(out).global_mean(0));
  return 0;
}

int cmd_info(const std::string& file, int fit_degree) {
  const EarthMap map = EarthMap::load(file);
  const MapHeader& h = map.header();
  std::printf("file        %s\nquantity    %s\nunits       %s\ndescription %s\n", file.c_str(), h.quantity.c_str(),
              h.units.c_str(), h.description.c_str());
  std::printf("grid        %d months x %d rows x %d columns\n", h.nmonths, h.nlat, h.nlon);
  std::printf("rows        lat0 = %.6g deg, dlat = %.6g deg\ncolumns     lon0 = %.6g deg, dlon = %.6g deg\n",
              h.lat0_deg, h.dlat_deg, h.lon0_deg, h.dlon_deg);
  const auto [lo, hi] = std::minmax_element(map.values().begin(), map.values().end());
  std::printf("range       %.6g .. %.6g %s\n\n", *lo, *hi, h.units.c_str());
  const bool albedo = map.quantity() == MapQuantity::kAlbedo;
  std::printf("month  area-weighted mean%s\n", albedo ? "   insolation-weighted mean" : "");
  double sum = 0.0;
  for (int m = 0; m < h.nmonths; ++m) {
    const double mean = map.global_mean(m);
    sum += mean;
    const char* name = h.nmonths == 12 ? kMonthNames[m] : "all";
    if (albedo)
      std::printf("%-5s  %18.4f   %24.4f\n", name, mean, insolation_weighted_mean(map, m));
    else
      std::printf("%-5s  %18.4f\n", name, mean);
  }
  if (h.nmonths > 1) std::printf("mean   %18.4f\n", sum / h.nmonths);
  if (fit_degree >= 0) {
    const ZonalFitSeries fit = fit_zonal_series(map, fit_degree);
    std::printf("\nzonal Legendre fit (cos-lat weighted), degree %d:\nmonth", fit_degree);
    for (int n = 0; n <= fit_degree; ++n) std::printf("  %10s", ("x" + std::to_string(n)).c_str());
    std::printf("  %10s\n", "rms resid");
    for (int m = 0; m < fit.nmonths(); ++m) {
      std::printf("%-5s", h.nmonths == 12 ? kMonthNames[m] : "all");
      for (double x : fit.coefficients(m)) std::printf("  %10.5f", x);
      std::printf("  %10.5f\n", fit.rms_residual(m));
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sailforce-maps: build and inspect gridded Earth radiation maps (OLR, albedo)"};
  app.require_subcommand(1);

  std::string input, output, encoding = "uint16";
  double s0 = 1361.0, threshold = CeresConversionOptions{}.polar_night_threshold_wpm2;
  auto* ceres =
      app.add_subcommand("convert-ceres",
                         "Convert the CERES SYN1deg Ed4A monthly climatology (toa_lw_all_olr_monthMM.grid[.gz], "
                         "toa_sw_all_reflected_monthMM.grid[.gz]) to 12-month OLR and albedo maps");
  ceres->add_option("--input", input, "Directory with the 24 CERES .grid[.gz] files")->required();
  ceres->add_option("--output", output, "Output directory")->required();
  ceres->add_option("--s0", s0, "Solar irradiance for the insolation Q [W/m^2]")->capture_default_str();
  ceres->add_option("--polar-night-threshold", threshold,
                    "Rows with monthly-mean Q below this [W/m^2] take the nearest valid row's zonal mean");
  ceres->add_option("--encoding", encoding, "uint16 (default) or float32")->check(CLI::IsMember({"uint16", "float32"}));

  auto* basilisk = app.add_subcommand(
      "convert-basilisk",
      "Convert a Basilisk CERES albedo CSV (row 0 = south pole, column 0 = 179.5 W) to a one-month map");
  basilisk->add_option("--input", input, "CSV file")->required();
  basilisk->add_option("--output", output, "Output map file (.sfmap.gz)")->required();
  basilisk->add_option("--encoding", encoding, "uint16 (default) or float32")
      ->check(CLI::IsMember({"uint16", "float32"}));

  std::string file;
  int fit_degree = -1;
  auto* info = app.add_subcommand("info", "Print a map's header and global means");
  info->add_option("file", file, "Map file")->required();
  info->add_option("--fit-degree", fit_degree, "Also print the zonal Legendre fit of this degree");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*ceres) return cmd_convert_ceres(input, output, s0, threshold, encoding);
    if (*basilisk) return cmd_convert_basilisk(input, output, encoding);
    if (*info) return cmd_info(file, fit_degree);
  } catch (const std::exception& e) {
    std::cerr << "sailforce-maps: error: " << e.what() << "\n";
    return 2;
  }
  return 1;
}
