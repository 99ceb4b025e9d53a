// TtUtcOffsets and gmst_rad_with_offset(): the per-run TT − UTC table agrees with the exact ERFA
// conversion wherever it answers, skips leap-second days, and the GMST it feeds stays within
// 1e-12 rad of astro::gmst_rad() (the direct ERFA computation) over 10-day spans.

#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/astro/utc_offsets.hpp>
#include <sailforce/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace sa = sailforce::astro;

namespace {

// Largest |GMST(table) − GMST(ERFA)| [rad] over a span sampled every `step_s`, counting how
// many samples the table answered.
struct SpanCheck {
  double max_gmst_error_rad = 0.0;
  int tabulated = 0, exact = 0;
};

SpanCheck check_span(double t0_tt_s, double duration_s, double step_s) {
  const sa::TtUtcOffsets table(t0_tt_s, t0_tt_s + duration_s);
  SpanCheck c;
  for (double t = t0_tt_s; t <= t0_tt_s + duration_s; t += step_s) {
    const double off = table.offset_s_or_negative(t);
    if (off < 0.0) {
      ++c.exact;
      continue;
    }
    ++c.tabulated;
    EXPECT_EQ(off, sa::tt_minus_utc_s(t)) << "t = " << t;
    const double d = std::remainder(sa::gmst_rad_with_offset(t, off) - sa::gmst_rad(t), 2.0 * sailforce::kPi);
    c.max_gmst_error_rad = std::max(c.max_gmst_error_rad, std::abs(d));
  }
  return c;
}

}  // namespace

TEST(TtUtcOffsets, TenDaysWithoutLeapSecondAreOneInterval) {
  const double t0 = sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00");
  const sa::TtUtcOffsets table(t0, t0 + 10 * 86400.0);
  EXPECT_EQ(table.interval_count(), 1);
  EXPECT_EQ(table.offset_s_or_negative(t0 + 5 * 86400.0), 69.184);
  const SpanCheck c = check_span(t0, 10 * 86400.0, 97.3);
  EXPECT_EQ(c.exact, 0);
  EXPECT_LT(c.max_gmst_error_rad, 1e-12);
}

TEST(TtUtcOffsets, LeapSecondDayIsLeftToTheExactPath) {
  // 2016-12-31 ends in a leap second (TT − UTC 68.184 s → 69.184 s).
  const double t0 = sa::utc_iso_to_tt_seconds_j2000("2016-12-26T00:00:00");
  const sa::TtUtcOffsets table(t0, t0 + 10 * 86400.0);
  EXPECT_EQ(table.interval_count(), 2);
  EXPECT_EQ(table.offset_s_or_negative(sa::utc_iso_to_tt_seconds_j2000("2016-12-30T12:00:00")), 68.184);
  EXPECT_LT(table.offset_s_or_negative(sa::utc_iso_to_tt_seconds_j2000("2016-12-31T12:00:00")), 0.0);
  EXPECT_LT(table.offset_s_or_negative(sa::utc_iso_to_tt_seconds_j2000("2016-12-31T23:59:60.5")), 0.0);
  EXPECT_EQ(table.offset_s_or_negative(sa::utc_iso_to_tt_seconds_j2000("2017-01-01T00:00:00")), 69.184);
  const SpanCheck c = check_span(t0, 10 * 86400.0, 61.7);
  EXPECT_GT(c.exact, 0);
  EXPECT_LT(c.max_gmst_error_rad, 1e-12);
}

TEST(TtUtcOffsets, OutsideTheSpanAndBefore1972AnswerNothing) {
  const double t0 = sa::utc_iso_to_tt_seconds_j2000("2023-01-15T00:00:00");
  const sa::TtUtcOffsets table(t0, t0 + 86400.0);
  EXPECT_LT(table.offset_s_or_negative(t0 - 2 * 86400.0), 0.0);
  EXPECT_LT(table.offset_s_or_negative(t0 + 3 * 86400.0), 0.0);
  const double t1965 = sa::utc_iso_to_tt_seconds_j2000("1965-06-01T00:00:00");
  EXPECT_EQ(sa::TtUtcOffsets(t1965, t1965 + 86400.0).interval_count(), 0);
  EXPECT_THROW(sa::TtUtcOffsets(-1.5e9, 0.0), std::out_of_range);  // 1952
}
