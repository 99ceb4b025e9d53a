#include <sailforce/astro/time.hpp>

#include "time_internal.hpp"

#include <erfa.h>
#include <erfam.h>

#include <sailforce/constants.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sailforce::astro {
namespace {

constexpr int kFirstYear = 1960;  // UTC starts here (eraDat Note 1)
constexpr int kLastYear = 2100;   // policy: beyond, leap seconds are pure guesswork
// The range's ends as UTC Julian dates (1960-01-01T00:00 and 2101-01-01T00:00), and how far a
// TT → UTC conversion of an instant the UTC → TT conversion accepted may land outside them by
// rounding (TT seconds near ±1.3e9 s carry 2.4e-7 s per ulp): 1e-5 s.
constexpr double kFirstUtcJd = 2436934.5;
constexpr double kEndUtcJd = 2488434.5;
constexpr double kRangeEdgeDays = 1e-5 / 86400.0;

// ERFA (>= 2.0) fills its leap-second table lazily on the first eraDat call; force that
// first call under C++'s thread-safe static initialisation so concurrent first uses cannot race.
void prime_leap_second_table() {
  static const bool primed = [] {
    double delta_at = 0.0;
    (void)eraDat(2000, 1, 1, 0.0, &delta_at);
    return true;
  }();
  (void)primed;
}

std::string quoted(std::string_view text) {
  std::string q;
  q.reserve(text.size() + 2);
  q.push_back('"');
  q.append(text);
  q.push_back('"');
  return q;
}

[[noreturn]] void bad_time(std::string_view text, const std::string& fault) {
  throw std::invalid_argument("invalid UTC ISO-8601 time " + quoted(text) + ": " + fault);
}

std::string format_double(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Reads exactly n decimal digits at pos.
bool read_fixed_digits(std::string_view s, std::size_t& pos, std::size_t n, int& out) {
  if (pos + n > s.size()) return false;
  int v = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const char c = s[pos + k];
    if (c < '0' || c > '9') return false;
    v = 10 * v + (c - '0');
  }
  out = v;
  pos += n;
  return true;
}

void expect_char(std::string_view text, std::size_t& pos, char c, const char* field_after) {
  if (pos >= text.size() || text[pos] != c) {
    bad_time(text, std::string("expected '") + c + "' after the " + field_after + " at position " +
                       std::to_string(pos + 1) + " (forms: YYYY-MM-DD or YYYY-MM-DDThh:mm:ss[.fff][Z])");
  }
  ++pos;
}

// The calendar/clock checks shared by the ISO parser and the field interface: ERFA's own
// validation (eraDtf2d), with the status codes turned into messages.
Epoch utc_fields_to_tt(std::string_view text, int year, int month, int day, int hour, int minute, double second) {
  prime_leap_second_table();
  if (year < kFirstYear || year > kLastYear) {
    bad_time(text, "year " + std::to_string(year) + " outside the supported range " + std::to_string(kFirstYear) + "–" +
                       std::to_string(kLastYear) + " (UTC and its leap seconds are defined only there)");
  }
  if (!std::isfinite(second)) bad_time(text, "second is not a finite number");

  double utc1 = 0.0;
  double utc2 = 0.0;
  const int status = eraDtf2d("UTC", year, month, day, hour, minute, second, &utc1, &utc2);
  const std::string erfa = " (ERFA eraDtf2d status " + std::to_string(status) + ")";
  switch (status) {
    case 0:
    case 1:  // "dubious year": accepted inside the supported range (checked above)
      break;
    case -1:
      bad_time(text, "bad year " + std::to_string(year) + erfa);
    case -2:
      bad_time(text, "month " + std::to_string(month) + " outside 1–12" + erfa);
    case -3: {
      char ym[32];
      std::snprintf(ym, sizeof ym, "%04d-%02d", year, month);
      bad_time(text, "day " + std::to_string(day) + " does not exist in " + ym + erfa);
    }
    case -4:
      bad_time(text, "hour " + std::to_string(hour) + " outside 0–23" + erfa);
    case -5:
      bad_time(text, "minute " + std::to_string(minute) + " outside 0–59" + erfa);
    case -6:
      bad_time(text, "second " + format_double(second) + " is negative" + erfa);
    case 2:
    case 3:
      bad_time(text, "second " + format_double(second) +
                         " is past the end of the minute (must be < 60, or < 61 in the last "
                         "minute of a day ending in a leap second)" +
                         erfa);
    default:
      bad_time(text, "rejected by ERFA eraDtf2d" + erfa);
  }

  double tai1 = 0.0;
  double tai2 = 0.0;
  if (eraUtctai(utc1, utc2, &tai1, &tai2) < 0) bad_time(text, "ERFA eraUtctai rejected the date");
  Epoch tt;
  eraTaitt(tai1, tai2, &tt.jd1, &tt.jd2);
  return tt;
}

}  // namespace

namespace detail {

void require_finite_tt(double tt_s, const char* caller) {
  if (!std::isfinite(tt_s)) {
    throw std::invalid_argument(std::string(caller) + ": tt_s = " + format_double(tt_s) + " is not finite");
  }
}

UtcJd tt_seconds_to_utc_jd(double tt_s, const char* caller) {
  require_finite_tt(tt_s, caller);
  prime_leap_second_table();
  const Epoch tt = epoch_from_tt_seconds(tt_s);
  double tai1 = 0.0;
  double tai2 = 0.0;
  eraTttai(tt.jd1, tt.jd2, &tai1, &tai2);
  UtcJd utc{0.0, 0.0};
  const int status = eraTaiutc(tai1, tai2, &utc.utc1, &utc.utc2);
  // The ends of the range themselves (the first instant of 1960, the last of 2100) come back a
  // rounding error outside it: pinned to the end, so that what the UTC → TT conversion accepted
  // converts back.
  if (status >= 0) {
    const double below_first = kFirstUtcJd - utc.utc1 - utc.utc2, above_end = utc.utc1 - kEndUtcJd + utc.utc2;
    if (below_first > 0.0 && below_first <= kRangeEdgeDays) utc = {kFirstUtcJd, 0.0};
    if (above_end >= 0.0 && above_end <= kRangeEdgeDays) utc = {kEndUtcJd, -kRangeEdgeDays};
  }
  int iy = 0;
  int im = 0;
  int id = 0;
  double fd = 0.0;
  const int cal = eraJd2cal(utc.utc1, utc.utc2, &iy, &im, &id, &fd);
  if (status < 0 || cal != 0 || iy < kFirstYear || iy > kLastYear) {
    throw std::out_of_range(std::string(caller) + ": tt_s = " + format_double(tt_s) + " s is outside the UTC range " +
                            std::to_string(kFirstYear) + "–" + std::to_string(kLastYear) +
                            " supported by the time-scale conversions");
  }
  return utc;
}

}  // namespace detail

Epoch epoch_from_tt_seconds(double tt_s) {
  const double days = std::floor(tt_s / kSecondsPerDay);
  return Epoch{kJulianDateJ2000 + days, (tt_s - days * kSecondsPerDay) / kSecondsPerDay};
}

double tt_seconds_j2000(const Epoch& epoch) {
  // Subtract J2000 from the larger part first, so the fraction keeps its full precision.
  if (std::abs(epoch.jd1) >= std::abs(epoch.jd2)) {
    return (epoch.jd1 - kJulianDateJ2000) * kSecondsPerDay + epoch.jd2 * kSecondsPerDay;
  }
  return (epoch.jd2 - kJulianDateJ2000) * kSecondsPerDay + epoch.jd1 * kSecondsPerDay;
}

Epoch utc_iso_to_tt_epoch(std::string_view text) {
  if (text.empty()) bad_time(text, "empty string");
  std::size_t pos = 0;
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;  // the fields ISO 8601 spells
  double second = 0.0;
  if (!read_fixed_digits(text, pos, 4, year)) bad_time(text, "the year must be 4 digits");
  expect_char(text, pos, '-', "year");
  if (!read_fixed_digits(text, pos, 2, month)) bad_time(text, "the month must be 2 digits");
  expect_char(text, pos, '-', "month");
  if (!read_fixed_digits(text, pos, 2, day)) bad_time(text, "the day must be 2 digits");
  if (pos < text.size()) {
    expect_char(text, pos, 'T', "date");
    if (!read_fixed_digits(text, pos, 2, hour)) bad_time(text, "the hour must be 2 digits");
    expect_char(text, pos, ':', "hour");
    if (!read_fixed_digits(text, pos, 2, minute)) bad_time(text, "the minute must be 2 digits");
    expect_char(text, pos, ':', "minute");
    const std::size_t sec_begin = pos;
    int whole = 0;
    if (!read_fixed_digits(text, pos, 2, whole)) bad_time(text, "the second must be 2 digits");
    if (pos < text.size() && text[pos] == '.') {
      ++pos;
      const std::size_t frac_begin = pos;
      while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') ++pos;
      if (pos == frac_begin) bad_time(text, "no digits after the decimal point of the seconds");
    }
    const char* first = text.data() + sec_begin;
    const char* last = text.data() + pos;
    const auto [end, ec] = std::from_chars(first, last, second, std::chars_format::fixed);
    if (ec != std::errc() || end != last) bad_time(text, "unreadable seconds field");
    if (pos < text.size() && text[pos] == 'Z') ++pos;
  }
  if (pos != text.size()) {
    bad_time(text, "unexpected text " + quoted(text.substr(pos)) + " at position " + std::to_string(pos + 1) +
                       " (no time-zone offsets or blanks allowed)");
  }
  return utc_fields_to_tt(text, year, month, day, hour, minute, second);
}

double utc_iso_to_tt_seconds_j2000(std::string_view iso_utc) { return tt_seconds_j2000(utc_iso_to_tt_epoch(iso_utc)); }

double utc_calendar_to_tt_seconds_j2000(int year, int month, int day, int hour, int minute, double second) {
  char text[96];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%s", year, month, day, hour, minute,
                format_double(second).c_str());
  return tt_seconds_j2000(utc_fields_to_tt(text, year, month, day, hour, minute, second));
}

double utc_julian_date_to_tt_seconds_j2000(double jd_utc) {
  if (!std::isfinite(jd_utc)) {
    throw std::invalid_argument("utc_julian_date_to_tt_seconds_j2000: JD " + format_double(jd_utc) + " is not finite");
  }
  prime_leap_second_table();
  // Split at midnight so the UTC day ERFA sees is the calendar day.
  const double utc1 = std::floor(jd_utc - 0.5) + 0.5;
  const double utc2 = jd_utc - utc1;
  int iy = 0, im = 0, id = 0;  // the calendar date, only to check its year
  double fd = 0.0, tai1 = 0.0, tai2 = 0.0;
  if (eraJd2cal(utc1, utc2, &iy, &im, &id, &fd) != 0 || iy < kFirstYear || iy > kLastYear ||
      eraUtctai(utc1, utc2, &tai1, &tai2) < 0) {
    throw std::out_of_range("utc_julian_date_to_tt_seconds_j2000: JD " + format_double(jd_utc) +
                            " is outside the UTC range " + std::to_string(kFirstYear) + "–" +
                            std::to_string(kLastYear));
  }
  Epoch tt;
  eraTaitt(tai1, tai2, &tt.jd1, &tt.jd2);
  return tt_seconds_j2000(tt);
}

double tt_minus_utc_s(double tt_s) {
  const detail::UtcJd utc = detail::tt_seconds_to_utc_jd(tt_s, "tt_minus_utc_s");
  int iy = 0;
  int im = 0;
  int id = 0;
  double fd = 0.0;
  eraJd2cal(utc.utc1, utc.utc2, &iy, &im, &id, &fd);
  double delta_at = 0.0;
  if (eraDat(iy, im, id, fd, &delta_at) < 0) {
    throw std::out_of_range("tt_minus_utc_s: ERFA eraDat rejected the date of tt_s = " + format_double(tt_s));
  }
  return delta_at + ERFA_TTMTAI;
}

double tdb_minus_tt_s(double tt_s) {
  detail::require_finite_tt(tt_s, "tdb_minus_tt_s");
  const Epoch tt = epoch_from_tt_seconds(tt_s);
  // Geocentre: u = v = 0, so the UT1 and longitude arguments (topocentric terms only) drop out.
  // The series wants TDB; using TT for it changes the result by < 1e-12 s.
  return eraDtdb(tt.jd1, tt.jd2, 0.0, 0.0, 0.0, 0.0);
}

std::string tt_seconds_to_utc_iso(double tt_s, int decimals) {
  if (decimals < 0 || decimals > 9) {
    throw std::invalid_argument("tt_seconds_to_utc_iso: decimals = " + std::to_string(decimals) + " must be in [0, 9]");
  }
  const detail::UtcJd utc = detail::tt_seconds_to_utc_jd(tt_s, "tt_seconds_to_utc_iso");
  int iy = 0;
  int im = 0;
  int id = 0;
  int ihmsf[4] = {0, 0, 0, 0};
  if (eraD2dtf("UTC", decimals, utc.utc1, utc.utc2, &iy, &im, &id, ihmsf) < 0) {
    throw std::out_of_range("tt_seconds_to_utc_iso: ERFA eraD2dtf rejected tt_s = " + format_double(tt_s));
  }
  // "%04d-%02d-%02dT%02d:%02d:%02d.%0*dZ" digit by digit: every field is a non-negative integer
  // of known width (the year is 1960–2100, checked above), and snprintf's format parsing cost
  // half of each output row's epoch.
  char buf[32];
  char* p = buf;
  const auto put = [&p](int value, int width) {
    for (int k = width - 1; k >= 0; --k, value /= 10) p[k] = static_cast<char>('0' + value % 10);
    p += width;
  };
  put(iy, 4);
  *p++ = '-';
  put(im, 2);
  *p++ = '-';
  put(id, 2);
  *p++ = 'T';
  put(ihmsf[0], 2);
  *p++ = ':';
  put(ihmsf[1], 2);
  *p++ = ':';
  put(ihmsf[2], 2);
  if (decimals > 0) {
    *p++ = '.';
    put(ihmsf[3], decimals);
  }
  *p++ = 'Z';
  return std::string(buf, p);
}

double tt_seconds_to_julian_date_utc(double tt_s) {
  const detail::UtcJd utc = detail::tt_seconds_to_utc_jd(tt_s, "tt_seconds_to_julian_date_utc");
  return utc.utc1 + utc.utc2;
}

}  // namespace sailforce::astro
