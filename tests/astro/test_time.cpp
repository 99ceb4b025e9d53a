#include <sailforce/astro/time.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sa = sailforce::astro;

namespace {

// 2023-01-15T00:00:00 UTC by hand:
//   JD(2000-01-01T00:00 UTC) = 2451544.5. From 2000-01-01 to 2023-01-01: 23 years, leap days
//   2000, 04, 08, 12, 16, 20 → 23·365 + 6 = 8401 days; +14 days → 8415 days, JD 2459959.5.
//   Days since J2000.0 (JD 2451545.0): 8414.5 → 8414.5 · 86400 = 727012800 s of UTC.
//   TAI − UTC = 37 s since 2017-01-01 (last leap second 2016-12-31), TT − TAI = 32.184 s,
//   so TT − UTC = 69.184 s and TT seconds since J2000 = 727012800 + 69.184 = 727012869.184.
constexpr double kTt20230115 = 727012869.184;

// Expects std::invalid_argument whose message quotes the input and mentions `fault`.
void expect_rejected(const std::string& text, const std::string& fault) {
  try {
    (void)sa::utc_iso_to_tt_seconds_j2000(text);
    ADD_FAILURE() << "accepted \"" << text << "\"";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("\"" + text + "\""), std::string::npos) << msg;
    EXPECT_NE(msg.find(fault), std::string::npos) << "expected '" << fault << "' in: " << msg;
  }
}

}  // namespace

TEST(UtcToTt, HandComputedEpoch2023Jan15) {
  EXPECT_NEAR(sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00"), kTt20230115, 1e-6);
  EXPECT_NEAR(sa::tt_minus_utc_s(kTt20230115), 69.184, 1e-9);
}

TEST(UtcToTt, J2000IsNoonTtNotNoonUtc) {
  // J2000.0 = 2000-01-01T12:00:00 TT = 11:58:55.816 UTC (TT − UTC = 32 + 32.184 s in 2000).
  EXPECT_NEAR(sa::utc_iso_to_tt_seconds_j2000("2000-01-01T11:58:55.816"), 0.0, 1e-6);
  EXPECT_NEAR(sa::utc_iso_to_tt_seconds_j2000("2000-01-01T12:00:00"), 64.184, 1e-6);
}

TEST(UtcToTt, DateOnlyAndTrailingZMeanMidnightUtc) {
  const double t = sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00");
  EXPECT_EQ(sa::utc_iso_to_tt_seconds_j2000("2023-01-15"), t);
  EXPECT_EQ(sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00Z"), t);
  EXPECT_EQ(sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00.000Z"), t);
}

TEST(UtcToTt, FractionalSecondsKeepMicroseconds) {
  const double t0 = sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00");
  // Spacing of doubles near 7.3e8 s is 1.2e-7 s.
  EXPECT_NEAR(sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00.000001") - t0, 1e-6, 2.5e-7);
  EXPECT_NEAR(sa::utc_iso_to_tt_seconds_j2000("2023-01-15T13:45:07.25") - t0, 13 * 3600.0 + 45 * 60.0 + 7.25, 2.5e-7);
}

TEST(UtcToTt, LeapSecondHistoryFromTheIersTable) {
  // TAI − UTC: 10 s from 1972-01-01, 32 s from 1999-01-01, 36 s from 2015-07-01, 37 s from
  // 2017-01-01 (IERS Bulletin C); TT − UTC adds 32.184 s.
  EXPECT_NEAR(sa::tt_minus_utc_s(sa::utc_iso_to_tt_seconds_j2000("1972-01-01T00:00:00")), 42.184, 1e-9);
  EXPECT_NEAR(sa::tt_minus_utc_s(sa::utc_iso_to_tt_seconds_j2000("1999-01-01T00:00:00")), 64.184, 1e-9);
  EXPECT_NEAR(sa::tt_minus_utc_s(sa::utc_iso_to_tt_seconds_j2000("2016-12-31T12:00:00")), 68.184, 1e-9);
  EXPECT_NEAR(sa::tt_minus_utc_s(sa::utc_iso_to_tt_seconds_j2000("2017-01-01T00:00:00")), 69.184, 1e-9);
}

TEST(UtcToTt, LeapSecondDayHas86401Seconds) {
  const double before = sa::utc_iso_to_tt_seconds_j2000("2016-12-31T23:59:59");
  const double leap = sa::utc_iso_to_tt_seconds_j2000("2016-12-31T23:59:60");
  const double after = sa::utc_iso_to_tt_seconds_j2000("2017-01-01T00:00:00");
  EXPECT_NEAR(leap - before, 1.0, 1e-6);
  EXPECT_NEAR(after - leap, 1.0, 1e-6);
  EXPECT_EQ(sa::tt_seconds_to_utc_iso(leap + 0.5, 3), "2016-12-31T23:59:60.500Z");
  // :60 is legal only in the last minute of a leap-second day.
  expect_rejected("2023-01-15T23:59:60", "second");
  expect_rejected("2016-12-31T23:58:60", "second");
}

TEST(TtToUtc, IsoRoundTrips) {
  for (const char* iso : {"2023-01-15T00:00:00.000Z", "2023-07-04T13:45:12.345Z", "1999-12-31T23:59:59.999Z",
                          "2100-12-31T23:59:59.000Z", "1960-01-01T00:00:01.000Z", "2024-02-29T06:30:00.000Z"}) {
    EXPECT_EQ(sa::tt_seconds_to_utc_iso(sa::utc_iso_to_tt_seconds_j2000(iso), 3), iso);
  }
  const double t = sa::utc_iso_to_tt_seconds_j2000("2023-07-04T13:45:12.345678");
  EXPECT_EQ(sa::tt_seconds_to_utc_iso(t, 6), "2023-07-04T13:45:12.345678Z");
  EXPECT_EQ(sa::tt_seconds_to_utc_iso(t, 0), "2023-07-04T13:45:12Z");
  EXPECT_EQ(sa::tt_seconds_to_utc_iso(t, 1), "2023-07-04T13:45:12.3Z");
}

TEST(TtToUtc, RoundingCarriesIntoTheNextDay) {
  const double t = sa::utc_iso_to_tt_seconds_j2000("2023-01-15T23:59:59.9996");
  EXPECT_EQ(sa::tt_seconds_to_utc_iso(t, 3), "2023-01-16T00:00:00.000Z");
}

TEST(TtToUtc, JulianDateUtc) {
  EXPECT_NEAR(sa::tt_seconds_to_julian_date_utc(kTt20230115), 2459959.5, 1e-9);
  EXPECT_NEAR(sa::tt_seconds_to_julian_date_utc(kTt20230115 + 0.25 * 86400.0), 2459959.75, 1e-9);
  EXPECT_NEAR(sa::utc_julian_date_to_tt_seconds_j2000(2459959.5), kTt20230115, 1e-4);
}

TEST(TtEpoch, SplitsWholeDaysAndFraction) {
  const sa::Epoch e = sa::epoch_from_tt_seconds(kTt20230115);
  // 727012869.184 s = 8414 days + 43269.184 s → jd1 = 2451545 + 8414, jd2 = 43269.184/86400.
  EXPECT_EQ(e.jd1, 2459959.0);
  EXPECT_NEAR(e.jd2, 43269.184 / 86400.0, 1e-12);  // tt_s itself carries ≈ 6e-8 s of rounding
  EXPECT_NEAR(sa::tt_seconds_j2000(e), kTt20230115, 1e-7);
  EXPECT_NEAR(sa::tt_seconds_j2000(sa::Epoch{2400000.5, 59959.0 + 69.184 / 86400.0}), kTt20230115, 1e-6);
  const sa::Epoch before = sa::epoch_from_tt_seconds(-1.0);
  EXPECT_EQ(before.jd1, 2451544.0);
  EXPECT_NEAR(before.jd2, 1.0 - 1.0 / 86400.0, 1e-14);
}

TEST(UtcToTt, CalendarFieldsMatchIso) {
  EXPECT_EQ(sa::utc_calendar_to_tt_seconds_j2000(2023, 1, 15, 0, 0, 0.0),
            sa::utc_iso_to_tt_seconds_j2000("2023-01-15"));
  EXPECT_THROW((void)sa::utc_calendar_to_tt_seconds_j2000(2023, 2, 29, 0, 0, 0.0), std::invalid_argument);
  EXPECT_THROW((void)sa::utc_calendar_to_tt_seconds_j2000(2023, 1, 1, 0, 0, std::nan("")), std::invalid_argument);
}

TEST(UtcToTt, BadStringsAreRejectedWithTheReason) {
  expect_rejected("", "empty");
  expect_rejected("garbage", "year");
  expect_rejected("2023-13-01", "month 13");
  expect_rejected("2023-00-10", "month 0");
  expect_rejected("2023-02-30", "day 30");
  expect_rejected("2023-02-29", "day 29");
  expect_rejected("2023-04-31", "day 31");
  expect_rejected("2023-01-15T24:00:00", "hour 24");
  expect_rejected("2023-01-15T12:60:00", "minute 60");
  expect_rejected("2023-01-15T12:00:61", "second");
  expect_rejected("2023-1-15", "month");
  expect_rejected("2023-01-15T12:00", "expected ':'");
  expect_rejected("2023-01-15T12:00:00.", "decimal point");
  expect_rejected("2023-01-15 12:00:00", "expected 'T'");
  expect_rejected("2023-01-15T12:00:00+01:00", "unexpected text");
  expect_rejected("2023-01-15T12:00:00ZZ", "unexpected text");
  expect_rejected(" 2023-01-15", "year");
  expect_rejected("1959-12-31", "1960");
  expect_rejected("2101-01-01", "2100");
}

// The range's first and last instants convert back (TT seconds near ±1.3e9 s round the round
// trip a fraction of a microsecond outside the range) and give their TT − UTC; an instant
// clearly outside stays refused.
TEST(TtToUtc, TheRangesEndsConvertBack) {
  const double first = sa::utc_iso_to_tt_seconds_j2000("1960-01-01T00:00:00");
  EXPECT_EQ(sa::tt_seconds_to_utc_iso(first, 3), "1960-01-01T00:00:00.000Z");
  // TAI − UTC on 1960-01-01 (MJD 36934): 1.4178180 s + (MJD − 37300) × 0.0012960 s (eraDat's table).
  EXPECT_NEAR(sa::tt_minus_utc_s(first), 32.184 + 1.4178180 + (36934 - 37300) * 0.0012960, 1e-9);
  const double last = sa::utc_iso_to_tt_seconds_j2000("2100-12-31T23:59:59.9999999");
  EXPECT_NO_THROW((void)sa::tt_minus_utc_s(last));
  EXPECT_EQ(sa::tt_minus_utc_s(last), sa::tt_minus_utc_s(last - 1.0));  // no jump at the end
  EXPECT_THROW((void)sa::tt_minus_utc_s(first - 1e-3), std::out_of_range);
  EXPECT_THROW((void)sa::tt_minus_utc_s(last + 1e-3), std::out_of_range);
}

TEST(UtcToTt, ValidityRangeEndsAreAccepted) {
  EXPECT_NO_THROW((void)sa::utc_iso_to_tt_seconds_j2000("1960-01-01"));
  EXPECT_NO_THROW((void)sa::utc_iso_to_tt_seconds_j2000("2100-12-31T23:59:59.9"));
  // Well past any ERFA release's "dubious year" horizon, still accepted.
  EXPECT_NO_THROW((void)sa::utc_iso_to_tt_seconds_j2000("2090-06-01"));
}

TEST(TimeScales, OutOfRangeAndNonFiniteInputsThrow) {
  const double t1950 = -50.0 * 365.25 * 86400.0;
  EXPECT_THROW((void)sa::tt_minus_utc_s(t1950), std::out_of_range);
  EXPECT_THROW((void)sa::tt_seconds_to_utc_iso(t1950, 3), std::out_of_range);
  EXPECT_THROW((void)sa::tt_seconds_to_julian_date_utc(-t1950 * 2.1), std::out_of_range);
  EXPECT_THROW((void)sa::tt_minus_utc_s(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW((void)sa::tdb_minus_tt_s(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW((void)sa::tt_seconds_to_utc_iso(0.0, 10), std::invalid_argument);
  EXPECT_THROW((void)sa::tt_seconds_to_utc_iso(0.0, -1), std::invalid_argument);
}

TEST(TdbMinusTt, MatchesTheTwoTermApproximation) {
  // USNO Circular 179 Eq. 2.6: TDB − TT ≈ 0.001657 sin g + 0.000014 sin 2g [s],
  // g = 357.53° + 0.98560028° (JD − 2451545.0); good to ≈ 30 μs (omitted planetary terms).
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (int k = 0; k < 40; ++k) {
    const double tt_s = -8.0e8 + k * 4.1e7;  // 1974 … 2050
    const double d = tt_s / 86400.0;
    const double g = (357.53 + 0.98560028 * d) * kDeg;
    const double approx = 0.001657 * std::sin(g) + 0.000014 * std::sin(2.0 * g);
    EXPECT_NEAR(sa::tdb_minus_tt_s(tt_s), approx, 5e-5) << "tt_s = " << tt_s;
  }
}
