// cos_sin_rad (core/earth/src/cos_sin.hpp) against libm's cos and sin: within 1 ulp over a dense
// scan of the Knocke phase's range and beyond, next to every multiple of π/2 (where the
// reduction cancels most) and at the fallback's edge; and the Knocke series through it.
#include "cos_sin.hpp"

#include <sailforce/earth/knocke.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using sailforce::earth::detail::cos_sin_rad;

// |a − b| in units of the ulp of the exact value (libm's, correctly rounded in glibc).
double ulps(double a, double exact) {
  const double ulp = std::nextafter(std::fabs(exact), INFINITY) - std::fabs(exact);
  return std::fabs(a - exact) / ulp;
}

void expect_close(double x, double& worst) {
  const auto cs = cos_sin_rad(x);
  const double ec = ulps(cs.cos, std::cos(x)), es = ulps(cs.sin, std::sin(x));
  worst = std::max({worst, ec, es});
  ASSERT_LE(ec, 1.0) << "cos at x = " << x;
  ASSERT_LE(es, 1.0) << "sin at x = " << x;
}

}  // namespace

TEST(CosSin, WithinOneUlpOfLibmOverADenseScan) {
  double worst = 0.0;
  std::mt19937_64 rng(3);
  for (const double span : {1.0, 10.0, 400.0, 1e5}) {
    std::uniform_real_distribution<double> u(-span, span);
    for (int i = 0; i < 200000; ++i) expect_close(u(rng), worst);
  }
  for (double x = -7.0; x <= 7.0; x += 1e-4) expect_close(x, worst);
  RecordProperty("worst_ulps", std::to_string(worst));
}

TEST(CosSin, WithinOneUlpNextToMultiplesOfHalfPi) {
  double worst = 0.0;
  for (long n = -63662; n <= 63662; n += (std::labs(n) < 2000 ? 1 : 37)) {
    double x = static_cast<double>(n) * (M_PI / 2.0);
    for (int k = 0; k < 6; ++k) x = std::nextafter(x, -INFINITY);
    for (int k = 0; k < 12; ++k, x = std::nextafter(x, INFINITY)) expect_close(x, worst);
  }
  for (const double x : {0.0, -0.0, 1e-300, 5e-324, M_PI / 4, -M_PI / 4, 1e5, -1e5, 1.0000001e5, 1e300})
    expect_close(x, worst);
  RecordProperty("worst_ulps", std::to_string(worst));
}

TEST(CosSin, KnockeSeriesUsesThePhaseOfLibmToTheLastBits) {
  const sailforce::earth::KnockeCoefficients k;
  for (double t = -1e9; t <= 3e9; t += 3.7e5) {
    const double jd = sailforce::kJulianDateJ2000 + t / sailforce::kSecondsPerDay;
    const double w = sailforce::kTwoPi * (jd - k.epoch_jd_utc) / k.period_days;
    const auto a = sailforce::earth::knocke_albedo_legendre(k, t);
    const double exact = k.c0 + k.c1 * std::cos(w) + k.c2 * std::sin(w);
    ASSERT_NEAR(a[1], exact, 4e-16 * (std::fabs(k.c0) + std::fabs(k.c1) + std::fabs(k.c2))) << t;
  }
}
