#include <sailforce/astro/time.hpp>
#include <sailforce/astro/utc_text.hpp>

#include <sailforce/constants.hpp>

#include <cmath>
#include <stdexcept>

namespace sailforce::astro {
namespace {

// Year, month, day of the civil (proleptic Gregorian) date `days` after 2000-01-01: H. Hinnant's
// days_from_civil inverse, exact integer arithmetic for any date of the tables.
struct CivilDate {
  long long year;
  int month, day;
};
CivilDate civil_from_days_since_2000(long long days) {
  const long long z = days + 10957 + 719468;  // days since 0000-03-01
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  const int d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {yoe + era * 400 + (m <= 2 ? 1 : 0), m, d};
}

void put(char*& p, long long value, int width) {
  for (int k = width - 1; k >= 0; --k, value /= 10) p[k] = static_cast<char>('0' + value % 10);
  p += width;
}

}  // namespace

std::string UtcMillisecondText::at(double tt_s) {
  if (!(tt_s >= span_begin_s_ && tt_s < span_end_s_) && std::isfinite(tt_s)) {
    // A table over the next month of epochs (runs advance): one ERFA pass per day there. Its
    // days without an interval (leap seconds, before 1972) stay with the exact path.
    span_begin_s_ = tt_s - kSecondsPerDay;
    span_end_s_ = tt_s + 31.0 * kSecondsPerDay;
    try {
      offsets_ = TtUtcOffsets(span_begin_s_, span_end_s_);
    } catch (const std::exception&) {
      offsets_ = TtUtcOffsets();  // a span end outside 1960–2100: the exact path, which reports it
    }
  }
  const double offset_s = offsets_.offset_s_or_negative(tt_s);
  if (offset_s < 0.0) return tt_seconds_to_utc_iso(tt_s, 3);

  // TT days since J2000 (noon) and the seconds into that day: t − 86400·⌊t/86400⌋ is exact (a
  // multiple of ulp(t) below 86400). From the UTC midnight starting civil day `day` after
  // 2000-01-01 the UTC seconds are then rem + (43200 − offset), both terms below 1.3e5.
  long long day = static_cast<long long>(std::floor(tt_s / kSecondsPerDay));
  double sod = (tt_s - static_cast<double>(day) * kSecondsPerDay) + (43200.0 - offset_s);
  if (sod >= kSecondsPerDay) {
    sod -= kSecondsPerDay;
    ++day;
  } else if (sod < 0.0) {
    sod += kSecondsPerDay;
    --day;
  }
  const double ms = sod * 1000.0;
  const double whole = std::floor(ms);
  const double frac = ms - whole;
  // 1e-6 ms = 1e-9 s: far above this sum's error (3e-8 ms) and ERFA's (≈ 1e-8 ms).
  if (std::fabs(frac - 0.5) < 1e-6) return tt_seconds_to_utc_iso(tt_s, 3);
  long long msd = static_cast<long long>(whole) + (frac > 0.5 ? 1 : 0);
  if (msd >= 86400000) {  // rounded up to the next midnight, as eraD2dtf does
    msd -= 86400000;
    ++day;
  }
  const CivilDate date = civil_from_days_since_2000(day);
  char buf[32];
  char* p = buf;
  put(p, date.year, 4);
  *p++ = '-';
  put(p, date.month, 2);
  *p++ = '-';
  put(p, date.day, 2);
  *p++ = 'T';
  put(p, msd / 3600000, 2);
  *p++ = ':';
  put(p, msd / 60000 % 60, 2);
  *p++ = ':';
  put(p, msd / 1000 % 60, 2);
  *p++ = '.';
  put(p, msd % 1000, 3);
  *p++ = 'Z';
  return std::string(buf, p);
}

}  // namespace sailforce::astro
