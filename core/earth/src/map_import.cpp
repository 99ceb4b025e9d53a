#include <sailforce/earth/map_import.hpp>

#include <sailforce/earth/insolation.hpp>

#include "gz_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sailforce::earth {
namespace {

using detail::fail_file;
using detail::read_file_gz;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr int kCeresNlat = 180, kCeresNlon = 360;
// Source files are text (a 1 degree CERES grid is ~0.7 MB, a Basilisk CSV ~1
// MB): the text-input bound, on disk and once decompressed.
constexpr std::size_t kMaxSourceFileBytes = io::kMaxTextFileBytes;

// Parses one number at p (skipping blanks and, if allowed, one comma). Returns
// false at end of line. Keeps the parse strict: a token that is not a complete
// number is an error.
struct LineCursor {
  const char* p;
  const char* end;
};

bool next_number(LineCursor& c, double& out, const std::string& path, int line, int field, bool comma_separated) {
  while (c.p < c.end && (*c.p == ' ' || *c.p == '\t' || *c.p == '\r')) ++c.p;
  if (c.p >= c.end) return false;
  char* stop = nullptr;
  errno = 0;
  out = std::strtod(c.p, &stop);
  if (stop == c.p || errno == ERANGE) {
    std::ostringstream os;
    os << "line " << line << ", field " << field << ": not a number: \""
       << std::string(c.p, std::min<std::size_t>(20, static_cast<std::size_t>(c.end - c.p))) << "\"";
    fail_file(path, os.str());
  }
  c.p = stop;
  while (c.p < c.end && (*c.p == ' ' || *c.p == '\t' || *c.p == '\r')) ++c.p;
  if (comma_separated && c.p < c.end) {
    if (*c.p != ',') {
      std::ostringstream os;
      os << "line " << line << ", field " << field << ": expected ',' after the value";
      fail_file(path, os.str());
    }
    ++c.p;
  }
  return true;
}

// Splits text into lines, dropping a final empty line.
std::vector<std::pair<const char*, const char*>> split_lines(const std::string& text) {
  std::vector<std::pair<const char*, const char*>> lines;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* e = nl ? nl : end;
    lines.emplace_back(p, e);
    p = nl ? nl + 1 : end;
  }
  while (!lines.empty()) {
    const char* a = lines.back().first;
    const char* b = lines.back().second;
    while (a < b && (*a == ' ' || *a == '\r' || *a == '\t')) ++a;
    if (a != b) break;
    lines.pop_back();
  }
  return lines;
}

std::string month_file(const std::string& dir, const char* stem, int month) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%02d.grid", stem, month);
  const std::filesystem::path base = std::filesystem::path(dir) / name;
  const std::filesystem::path gz = std::filesystem::path(base.string() + ".gz");
  if (std::filesystem::exists(gz)) return gz.string();
  if (std::filesystem::exists(base)) return base.string();
  fail_file(gz.string(), "cannot open file: missing (nor is " + base.filename().string() + " there)");
}

// Years contributing to calendar month m in a climatology spanning (y0, m0) …
// (y1, m1).
void year_range(const CeresConversionOptions& o, int m, int& first, int& last) {
  first = m >= o.first_month ? o.first_year : o.first_year + 1;
  last = m <= o.last_month ? o.last_year : o.last_year - 1;
}

}  // namespace

std::vector<double> read_ceres_grid(const std::string& path) {
  const std::string text = read_file_gz(path, kMaxSourceFileBytes);
  const auto lines = split_lines(text);
  if (lines.size() != static_cast<std::size_t>(kCeresNlon)) {
    std::ostringstream os;
    os << "wrong dimensions: " << lines.size() << " lines, expected " << kCeresNlon
       << " (one per longitude 0.5..359.5 E)";
    fail_file(path, os.str());
  }
  std::vector<double> out(static_cast<std::size_t>(kCeresNlat) * kCeresNlon);
  for (int r = 0; r < kCeresNlon; ++r) {
    LineCursor c{lines[r].first, lines[r].second};
    // Line r is longitude r + 0.5 °E; the shipped column j is longitude −179.5
    // + j.
    const int col = (r + 180) % kCeresNlon;
    int k = 0;
    double v;
    while (next_number(c, v, path, r + 1, k + 1, false)) {
      if (k >= kCeresNlat) {
        std::ostringstream os;
        os << "wrong dimensions: line " << r + 1 << " has more than " << kCeresNlat << " values";
        fail_file(path, os.str());
      }
      if (!std::isfinite(v) || v < 0.0) {
        std::ostringstream os;
        os << "line " << r + 1 << " (lon " << r + 0.5 << " E), field " << k + 1 << " (lat " << -89.5 + k << "): value "
           << v << " is " << (std::isfinite(v) ? "negative" : "not finite") << " (a flux must be finite and >= 0)";
        fail_file(path, os.str());
      }
      out[static_cast<std::size_t>(k) * kCeresNlon + col] = v;
      ++k;
    }
    if (k != kCeresNlat) {
      std::ostringstream os;
      os << "wrong dimensions: line " << r + 1 << " has " << k << " values, expected " << kCeresNlat;
      fail_file(path, os.str());
    }
  }
  return out;
}

EarthMap read_basilisk_albedo_csv(const std::string& path) {
  const std::string text = read_file_gz(path, kMaxSourceFileBytes);
  const auto lines = split_lines(text);
  const int nlat = static_cast<int>(lines.size());
  if (nlat < 2 || 180 % nlat != 0) {
    std::ostringstream os;
    os << "wrong dimensions: " << nlat << " rows (need 180/k rows, row 0 = south pole)";
    fail_file(path, os.str());
  }
  const int nlon = 2 * nlat;
  MapHeader h = global_grid_header("albedo", "1", nlat, nlon, 1,
                                   "Basilisk CERES albedo CSV " + std::filesystem::path(path).filename().string());
  if (h.description.size() > 127) h.description.resize(127);
  std::vector<double> v(static_cast<std::size_t>(nlat) * nlon);
  for (int r = 0; r < nlat; ++r) {
    LineCursor c{lines[r].first, lines[r].second};
    int k = 0;
    double x;
    while (next_number(c, x, path, r + 1, k + 1, true)) {
      if (k >= nlon) {
        std::ostringstream os;
        os << "wrong dimensions: line " << r + 1 << " has more than " << nlon << " values";
        fail_file(path, os.str());
      }
      v[static_cast<std::size_t>(r) * nlon + k] = x;
      ++k;
    }
    if (k != nlon) {
      std::ostringstream os;
      os << "wrong dimensions: line " << r + 1 << " has " << k << " values, expected " << nlon << " (= 2 x " << nlat
         << " rows)";
      fail_file(path, os.str());
    }
  }
  return EarthMap(std::move(h), std::move(v), path);  // checks finite and [0, 1]
}

CeresMaps convert_ceres_climatology(const std::string& input_dir, const CeresConversionOptions& o) {
  const int nlat = kCeresNlat, nlon = kCeresNlon;
  const std::size_t per = static_cast<std::size_t>(nlat) * nlon;
  std::vector<double> olr(12 * per), alb(12 * per);
  std::array<CeresMonthReport, 12> rep{};
  const MapHeader grid = global_grid_header("olr", "W/m^2", nlat, nlon, 12);

  for (int m = 1; m <= 12; ++m) {
    CeresMonthReport& R = rep[m - 1];
    const std::vector<double> lw = read_ceres_grid(month_file(input_dir, "toa_lw_all_olr_month", m));
    const std::vector<double> sw = read_ceres_grid(month_file(input_dir, "toa_sw_all_reflected_month", m));
    std::copy(lw.begin(), lw.end(), olr.begin() + static_cast<std::ptrdiff_t>((m - 1) * per));
    int y0, y1;
    year_range(o, m, y0, y1);
    R.year_count = y1 - y0 + 1;

    std::vector<double> q(nlat);
    std::vector<bool> valid(nlat);
    double* a = alb.data() + (m - 1) * per;
    for (int i = 0; i < nlat; ++i) {
      const double lat = grid.lat0_deg + i * grid.dlat_deg;
      q[i] = monthly_mean_insolation_wpm2((lat - 0.5) * kDeg, (lat + 0.5) * kDeg, m, y0, y1, o.s0_wpm2);
      valid[i] = q[i] > 0.0 && q[i] >= o.polar_night_threshold_wpm2;
      for (int j = 0; j < nlon; ++j) {
        const std::size_t k = static_cast<std::size_t>(i) * nlon + j;
        if (!valid[i]) {
          a[k] = std::numeric_limits<double>::quiet_NaN();
          continue;
        }
        double x = sw[k] / q[i];
        if (x > 1.0) x = 1.0, ++R.clamped_high;
        a[k] = x;
      }
    }
    // Polar night: the nearest valid row's zonal mean (ties cannot occur: polar
    // night is a contiguous run from one pole).
    for (int i = 0; i < nlat; ++i) {
      if (valid[i]) continue;
      ++R.polar_night_rows;
      int best = -1;
      for (int d = 1; d < nlat && best < 0; ++d) {
        if (i - d >= 0 && valid[i - d])
          best = i - d;
        else if (i + d < nlat && valid[i + d])
          best = i + d;
      }
      if (best < 0) fail_file(input_dir, "month " + std::to_string(m) + ": no sunlit row at all");
      double zm = 0.0;
      for (int j = 0; j < nlon; ++j) zm += a[static_cast<std::size_t>(best) * nlon + j];
      zm /= nlon;
      for (int j = 0; j < nlon; ++j) a[static_cast<std::size_t>(i) * nlon + j] = zm;
    }
    double sw_w = 0, q_w = 0, aq_w = 0, w_sum = 0, olr_w = 0, a_w = 0;
    for (int i = 0; i < nlat; ++i) {
      const double w = std::cos((grid.lat0_deg + i * grid.dlat_deg) * kDeg);
      for (int j = 0; j < nlon; ++j) {
        const std::size_t k = static_cast<std::size_t>(i) * nlon + j;
        sw_w += w * sw[k];
        olr_w += w * lw[k];
        a_w += w * a[k];
        aq_w += w * a[k] * q[i];
        q_w += w * q[i];
        w_sum += w;
      }
    }
    R.olr_mean_wpm2 = olr_w / w_sum;
    R.sw_mean_wpm2 = sw_w / w_sum;
    R.insolation_mean_wpm2 = q_w / w_sum;
    R.albedo_area_mean = a_w / w_sum;
    R.albedo_insolation_weighted = aq_w / q_w;
    R.planetary_albedo = sw_w / q_w;
  }

  char span[64];
  std::snprintf(span, sizeof span, "%04d-%02d..%04d-%02d", o.first_year, o.first_month, o.last_year, o.last_month);
  char s0[32];
  std::snprintf(s0, sizeof s0, "%.1f", o.s0_wpm2);
  const std::string desc = std::string("CERES SYN1deg Ed4A TOA all-sky monthly climatology ") + span;
  MapHeader ho = global_grid_header("olr", "W/m^2", nlat, nlon, 12, desc + " OLR");
  MapHeader ha = global_grid_header("albedo", "1", nlat, nlon, 12, desc + "; albedo = SW/Q, S0 = " + s0 + " W/m^2");
  return CeresMaps{EarthMap(std::move(ho), std::move(olr), input_dir),
                   EarthMap(std::move(ha), std::move(alb), input_dir), rep};
}

double insolation_weighted_mean(const EarthMap& albedo, int month_index, int first_year, int last_year) {
  const MapHeader& h = albedo.header();
  double num = 0.0, den = 0.0;
  for (int i = 0; i < h.nlat; ++i) {
    const double lat = albedo.latitude_deg(i);
    const double half = std::abs(h.dlat_deg) / 2;
    double q = 0.0;
    if (h.nmonths == 12) {
      q = monthly_mean_insolation_wpm2((lat - half) * kDeg, (lat + half) * kDeg, month_index + 1, first_year, last_year,
                                       1.0);
    } else {
      for (int m = 1; m <= 12; ++m)
        q += monthly_mean_insolation_wpm2((lat - half) * kDeg, (lat + half) * kDeg, m, first_year, last_year, 1.0) /
             12.0;
    }
    const double w = std::cos(lat * kDeg) * q;
    const double* row = albedo.month_data(month_index) + static_cast<std::size_t>(i) * h.nlon;
    for (int j = 0; j < h.nlon; ++j) num += w * row[j];
    den += w * h.nlon;
  }
  return num / den;
}

}  // namespace sailforce::earth
