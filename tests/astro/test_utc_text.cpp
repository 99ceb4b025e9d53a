// UtcMillisecondText against tt_seconds_to_utc_iso(tt_s, 3), character for character: random
// epochs of 1972–2099, a run's output grid, the seconds around leap seconds and UTC midnights,
// epochs next to half-millisecond ties (where it hands over to ERFA) and before 1972.
#include <sailforce/astro/time.hpp>
#include <sailforce/astro/utc_text.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace {

using sailforce::astro::tt_seconds_to_utc_iso;
using sailforce::astro::UtcMillisecondText;

double tt_of(const std::string& utc) { return sailforce::astro::utc_iso_to_tt_seconds_j2000(utc); }

}  // namespace

TEST(UtcText, EqualsErfaOnRandomEpochs) {
  UtcMillisecondText text;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(tt_of("1972-01-02T00:00:00"), tt_of("2099-12-30T00:00:00"));
  for (int i = 0; i < 30000; ++i) {
    const double t = u(rng);
    ASSERT_EQ(text.at(t), tt_seconds_to_utc_iso(t, 3)) << "tt_s " << t;
  }
}

TEST(UtcText, EqualsErfaOnAnOutputGrid) {
  UtcMillisecondText text;
  const double t0 = tt_of("2023-01-15T00:00:00");
  for (int k = 0; k <= 14400; ++k) ASSERT_EQ(text.at(t0 + 60.0 * k), tt_seconds_to_utc_iso(t0 + 60.0 * k, 3)) << k;
}

TEST(UtcText, EqualsErfaAroundLeapSecondsAndMidnights) {
  UtcMillisecondText text;
  for (const char* day : {"2016-12-31T23:59:00", "2015-06-30T23:59:00", "1972-06-30T23:59:00", "2023-03-31T23:59:00"}) {
    const double t0 = tt_of(day);
    for (double dt = 0.0; dt <= 120.0; dt += 0.0137) ASSERT_EQ(text.at(t0 + dt), tt_seconds_to_utc_iso(t0 + dt, 3));
  }
}

TEST(UtcText, EqualsErfaNextToHalfMillisecondTies) {
  UtcMillisecondText text;
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> second(0, 86399);
  const double day0 = tt_of("2024-02-28T00:00:00");
  for (int i = 0; i < 2000; ++i) {
    double t = day0 + second(rng) + 0.0005 + 0.001 * (i % 7);
    for (int k = 0; k < 8; ++k) t = std::nextafter(t, 0.0);
    for (int k = 0; k < 16; ++k, t = std::nextafter(t, 1e300)) ASSERT_EQ(text.at(t), tt_seconds_to_utc_iso(t, 3));
  }
}

TEST(UtcText, BeforeTheTableItIsTheExactConversion) {
  UtcMillisecondText text;
  const double t = tt_of("1965-05-05T05:05:05.5");
  EXPECT_EQ(text.at(t), tt_seconds_to_utc_iso(t, 3));
  EXPECT_THROW(text.at(tt_of("2100-06-01T00:00:00") + 300.0 * 86400.0), std::out_of_range);
}
