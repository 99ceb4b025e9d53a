// The gridded quadratures' polynomial atan2, acos and sincos (core/earth/src/gridded_fastmath.hpp,
// a private header) against libm: every octant and the octant and π/12 boundaries of atan2, the
// clamped ends of acos, and sincos over the range the quadratures use (|x| ≤ 4).

#include "gridded_fastmath.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace sailforce::earth::detail;
using sailforce::kPi;

TEST(GriddedFastMath, Atan2WithinAQuarterNanoradianEverywhere) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ang(-kPi, kPi), mag(-6.0, 3.0);
  double worst = 0.0;
  const auto check = [&](double y, double x) {
    const double e = std::abs(fast_atan2(y, x) - std::atan2(y, x));
    worst = std::max(worst, e);
    EXPECT_LT(e, 2.5e-10) << "y " << y << " x " << x;
  };
  for (int i = 0; i < 200000; ++i) {
    const double a = ang(rng), r = std::pow(10.0, mag(rng));
    check(r * std::sin(a), r * std::cos(a));
  }
  // Octant edges (|y| = |x|), the axes and the π/12 switch of the reduction, from both sides.
  for (double a : {0.0, kPi / 12, kPi / 4, 5 * kPi / 12, kPi / 2, 3 * kPi / 4, kPi})
    for (double d : {-1e-12, 0.0, 1e-12})
      for (double s : {1.0, -1.0}) check(s * std::sin(a + d), std::cos(a + d));
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(fast_atan2(0.0, -1.0), kPi);
  RecordProperty("worst_rad", std::to_string(worst));
}

TEST(GriddedFastMath, AcosAndSincosMatchLibm) {
  for (int i = -10000; i <= 10000; ++i) {
    const double x = i / 10000.0;
    EXPECT_LT(std::abs(fast_acos(x) - std::acos(x)), 2.5e-10) << x;
  }
  EXPECT_DOUBLE_EQ(fast_acos(1.5), 0.0);  // clamped
  EXPECT_DOUBLE_EQ(fast_acos(-1.5), kPi);
  for (int i = -4000; i <= 4000; ++i) {
    const double x = i / 1000.0;
    double s, c;
    fast_sincos(x, s, c);
    EXPECT_LT(std::abs(s - std::sin(x)), 2e-14) << x;  // rounding through the two doublings
    EXPECT_LT(std::abs(c - std::cos(x)), 2e-14) << x;
  }
}

}  // namespace
