#pragma once
/// \file
/// atan2(y, x) in the first quadrant without libm, for the view factors of case b and the Knocke
/// cap average (inline: two or three calls per right-hand side).

namespace sailforce::radiation {

/// atan2(y, x) for x ≥ 0, y ≥ 0 (0 for x = y = 0): one division to |r| ≤ tan(π/8) about 0, π/4
/// or π/2 and an odd polynomial (Chebyshev fit, error 2.3e-18). Within 1 ulp (2.2e-16) of
/// std::atan2 (tests/radiation/test_view_factors.cpp); about a quarter of its instructions
/// (glibc's atan2 carries correct-rounding checks and every quadrant).
inline double atan2_first_quadrant(double y, double x) {
  constexpr double kTanPi8 = 0.41421356237309504880;
  // π/4 and π/2 as hi + lo (lo = the rounding error of hi).
  constexpr double kPi4Hi = 0.78539816339744827900, kPi4Lo = 3.0616169978683787039e-17;
  constexpr double kPi2Hi = 1.57079632679489655800, kPi2Lo = 6.1232339957367574077e-17;
  double num, den, base_hi = 0.0, base_lo = 0.0;
  if (y <= kTanPi8 * x) {
    num = y;
    den = x;
  } else if (x <= kTanPi8 * y) {
    num = -x;  // π/2 − atan(x/y)
    den = y;
    base_hi = kPi2Hi;
    base_lo = kPi2Lo;
  } else {
    num = y - x;  // π/4 + atan((y − x)/(y + x)); y − x is exact next to the diagonal
    den = y + x;
    base_hi = kPi4Hi;
    base_lo = kPi4Lo;
  }
  if (!(den > 0.0)) return 0.0;  // atan2(0, 0)
  const double r = num / den;
  const double z = r * r;
  double p = -0.019176887119062258989;
  p = p * z + 0.039231658295587191303;
  p = p * z - 0.050854497379402598613;
  p = p * z + 0.058581489128022098816;
  p = p * z - 0.066645114473819480001;
  p = p * z + 0.076921831908260865637;
  p = p * z - 0.090909045781239018905;
  p = p * z + 0.11111111015256361727;
  p = p * z - 0.14285714284666542922;
  p = p * z + 0.19999999999995520678;
  p = p * z - 0.3333333333333333016;
  return base_hi + (r + (r * z * p + base_lo));
}

}  // namespace sailforce::radiation
