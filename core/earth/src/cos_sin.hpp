#pragma once
// cos x and sin x together for the seasonal phase of the Knocke flux (one call per right-hand
// side evaluation): glibc's sincos costs ≈ 140 instructions (its argument reduction covers any
// double and it rounds correctly); for |x| ≤ 1e5 rad the Cody–Waite reduction by π/2 in three
// parts (fdlibm's __ieee754_rem_pio2, medium arguments) and fdlibm's kernels on [−π/4, π/4]
// give both within 1 ulp of libm's for a third of that (tests/earth/test_cos_sin.cpp: a dense scan
// and the multiples of π/2 up to 1e5 rad). Larger arguments go to libm.
#include <cmath>

namespace sailforce::earth::detail {

struct CosSin {
  double cos, sin;
};

inline CosSin cos_sin_rad(double x) {
  if (!(std::fabs(x) <= 1e5)) return {std::cos(x), std::sin(x)};
  // π/2 = kPio2_1 + kPio2_2 + kPio2_2t: kPio2_1 and kPio2_2 have 33 significant bits, so
  // n·kPio2_1 and n·kPio2_2 are exact for |n| < 2^20 (|x| ≤ 1e5 gives |n| ≤ 63 662).
  constexpr double kInvPio2 = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00;
  constexpr double kPio2_2 = 6.07710050630396597660e-11;
  constexpr double kPio2_2t = 2.02226624879595063154e-21;
  const double n = std::nearbyint(x * kInvPio2);
  const double r1 = x - n * kPio2_1;  // exact (Sterbenz; n·kPio2_1 exact)
  const double w = n * kPio2_2;
  const double r = r1 - w;
  const double tail = n * kPio2_2t - ((r1 - r) - w);
  const double y = r - tail;  // x − n·π/2 to ≈ 2^-100 relative, |y| ≤ π/4 + ε

  // fdlibm k_sin.c and k_cos.c (FreeBSD msun), the tail of y dropped (< ½ ulp of y).
  const double z = y * y;
  const double s = y + y * z *
                           (-1.66666666666666324348e-01 +
                            z * (8.33333333332248946124e-03 +
                                 z * (-1.98412698298579493134e-04 +
                                      z * (2.75573137070700676789e-06 +
                                           z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double zz = z * z;
  const double rc =
      z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05)) +
      zz * zz * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
  const double hz = 0.5 * z;
  const double one_minus_hz = 1.0 - hz;
  const double c = one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * rc);

  switch (static_cast<long long>(n) & 3) {
    case 0:
      return {c, s};
    case 1:
      return {-s, c};
    case 2:
      return {-c, -s};
    default:
      return {s, -c};
  }
}

}  // namespace sailforce::earth::detail
