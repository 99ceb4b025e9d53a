#include "attitude_table.hpp"

#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/io/files.hpp>
#include <sailforce/io/names.hpp>
#include <sailforce/io/text.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace sailforce::attitude_laws {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail_at(const fs::path& file, int line, const std::string& what) {
  throw ConfigError(file.string() + ":" + std::to_string(line) + ": attitude table: " + what);
}

double number_at(const fs::path& file, int line, std::string_view column, std::string_view text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    fail_at(
        file, line,
        "column \"" + std::string(column) + "\" = \"" + io::clip_for_message(text, 60) + "\": must be a finite number");
  return v;
}

}  // namespace

Eigen::Vector3d AttitudeTable::at(double t) const {
  const auto hi_it = std::upper_bound(t_s.begin(), t_s.end(), t);
  if (hi_it == t_s.begin()) return values.front();
  if (hi_it == t_s.end()) return values.back();
  const auto hi = static_cast<std::size_t>(hi_it - t_s.begin()), lo = hi - 1;
  if (interpolation == Interpolation::kPrevious) return values[lo];
  const double f = (t - t_s[lo]) / (t_s[hi] - t_s[lo]);
  if (kind == Kind::kNormalGcrf) return (values[lo] + f * (values[hi] - values[lo])).normalized();
  const double cone = values[lo].x() + f * (values[hi].x() - values[lo].x());
  // The clock angle is periodic: 350° → 10° passes through 0°, not 180°.
  const double d_clock = std::remainder(values[hi].y() - values[lo].y(), kTwoPi);
  return {cone, values[lo].y() + f * d_clock, 0.0};
}

AttitudeTable read_attitude_table(const fs::path& file, double epoch_tt_s) {
  std::string text;
  try {
    text = io::read_regular_file(file, io::kMaxTextFileBytes, "attitude table");
  } catch (const io::FileError& e) {
    throw ConfigError(e.what());
  }
  AttitudeTable tab;
  tab.file = file;
  std::vector<std::string> header;
  bool utc_times = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    const std::string_view line =
        io::trim_blanks(std::string_view(text).substr(pos, nl == std::string::npos ? nl : nl - pos));
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const auto fields = io::split_commas(line);
    if (header.empty()) {
      for (auto f : fields) header.emplace_back(f);
      const auto cols = [&](std::initializer_list<const char*> want) {
        return std::equal(header.begin() + 1, header.end(), want.begin(), want.end());
      };
      utc_times = header[0] == "epoch_utc";
      if (header[0] != "t_s" && !utc_times)
        fail_at(file, line_no,
                "first column \"" + io::clip_for_message(header[0], 60) + "\": must be t_s or epoch_utc");
      if (cols({"cone_deg", "clock_deg"}))
        tab.kind = AttitudeTable::Kind::kConeClock;
      else if (cols({"nx", "ny", "nz"}))
        tab.kind = AttitudeTable::Kind::kNormalGcrf;
      else
        fail_at(file, line_no,
                "header \"" + io::clip_for_message(line, 80) +
                    "\": the columns after the time must be cone_deg,clock_deg "
                    "or nx,ny,nz");
      continue;
    }
    if (fields.size() != header.size())
      fail_at(file, line_no,
              std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    double t = 0.0;
    if (utc_times) {
      try {
        t = astro::utc_iso_to_tt_seconds_j2000(fields[0]) - epoch_tt_s;
      } catch (const std::exception& e) {
        fail_at(file, line_no, "epoch_utc \"" + io::clip_for_message(fields[0], 60) + "\": " + e.what());
      }
    } else {
      t = number_at(file, line_no, "t_s", fields[0]);
    }
    if (!tab.t_s.empty() && !(t > tab.t_s.back()))
      fail_at(file, line_no,
              "time " + std::to_string(t) + " s does not follow " + std::to_string(tab.t_s.back()) +
                  " s: rows must be in strictly increasing time");
    Eigen::Vector3d v;
    if (tab.kind == AttitudeTable::Kind::kConeClock) {
      const double cone = number_at(file, line_no, "cone_deg", fields[1]);
      const double clock = number_at(file, line_no, "clock_deg", fields[2]);
      if (cone < 0.0 || cone > 90.0)
        fail_at(file, line_no, "cone_deg = " + std::to_string(cone) + ": must be in [0, 90] (the front faces the Sun)");
      v = {cone * kDegToRad, clock * kDegToRad, 0.0};
    } else {
      v = {number_at(file, line_no, "nx", fields[1]), number_at(file, line_no, "ny", fields[2]),
           number_at(file, line_no, "nz", fields[3])};
      // Scale first: a normal written as [1e200, 0, 0] must not overflow to a
      // zero vector.
      const double m = v.cwiseAbs().maxCoeff();
      if (!(m > 0.0) || !std::isfinite((v / m).norm()))
        fail_at(file, line_no, "the normal (nx, ny, nz) must be a non-zero vector");
      v = (v / m).normalized();
    }
    tab.t_s.push_back(t);
    tab.values.push_back(v);
  }
  if (header.empty())
    fail_at(file, line_no,
            "no header row (t_s or epoch_utc, then cone_deg,clock_deg or "
            "nx,ny,nz)");
  if (tab.t_s.size() < 2)
    fail_at(file, line_no, "has " + std::to_string(tab.t_s.size()) + " row(s): at least two are needed to interpolate");
  return tab;
}

}  // namespace sailforce::attitude_laws
