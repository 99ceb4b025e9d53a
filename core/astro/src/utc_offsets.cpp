#include <sailforce/astro/time.hpp>
#include <sailforce/astro/utc_offsets.hpp>

#include "time_internal.hpp"

#include <erfa.h>
#include <erfam.h>

#include <sailforce/constants.hpp>

#include <cmath>

namespace sailforce::astro {
namespace {

// ΔAT = TAI − UTC [s] at 0h UTC of the day starting at JD day0 (a .5 value), or NaN for days
// ERFA rejects or that precede 1972 (no constant ΔAT within a day before then).
double delta_at_at_0h_s(double day0_jd) {
  int iy = 0, im = 0, id = 0;
  double fd = 0.0;
  if (eraJd2cal(day0_jd, 0.0, &iy, &im, &id, &fd) != 0 || iy < 1972) return std::nan("");
  double delta_at = 0.0;
  if (eraDat(iy, im, id, 0.0, &delta_at) < 0) return std::nan("");
  return delta_at;
}

}  // namespace

TtUtcOffsets::TtUtcOffsets(double t_begin_tt_s, double t_end_tt_s) {
  // The range checks (and their messages) of the exact conversion, once per span.
  const detail::UtcJd first = detail::tt_seconds_to_utc_jd(t_begin_tt_s, "TtUtcOffsets");
  const detail::UtcJd last = detail::tt_seconds_to_utc_jd(t_end_tt_s, "TtUtcOffsets");
  // Whole UTC days (JD at 0h ends in .5) from the one containing the start to the one
  // containing the end.
  const double day_first = std::floor(first.utc1 + first.utc2 - 0.5) + 0.5;
  const double day_last = std::floor(last.utc1 + last.utc2 - 0.5) + 0.5;
  double next_dat = delta_at_at_0h_s(day_first);
  for (double day = day_first; day <= day_last; day += 1.0) {
    const double dat = next_dat;
    next_dat = delta_at_at_0h_s(day + 1.0);
    // A leap-second day (ΔAT changes at its end) or an untabulated one: exact path there.
    if (std::isnan(dat) || !(next_dat == dat)) continue;
    const double offset = dat + ERFA_TTMTAI;
    const double begin = (day - kJulianDateJ2000) * kSecondsPerDay + offset;
    const double end = begin + kSecondsPerDay;
    if (!intervals_.empty() && intervals_.back().tt_end_s == begin && intervals_.back().tt_minus_utc_s == offset) {
      intervals_.back().tt_end_s = end;
    } else {
      intervals_.push_back({begin, end, offset});
    }
  }
}

}  // namespace sailforce::astro
