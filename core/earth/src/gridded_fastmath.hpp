#pragma once
// Internal: branch-light polynomial forms of atan2, acos and sincos for the gridded quadratures'
// vector loops, and small helpers shared by them.

#include <sailforce/constants.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

// The vector passes are also compiled for x86-64-v3 (AVX2 + FMA) and x86-64-v4 (AVX-512) on
// x86-64 GCC builds; the loader picks the widest clone the CPU has (ifunc), other builds use the
// baseline ISA. -DSAILFORCE_NO_AVX512_CLONES leaves the x86-64-v4 clones out: on an AVX-512 CPU
// such a build runs what a CPU with AVX2 only runs (`BENCH_AVX2=1 scripts/bench.sh` times it).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && \
    !defined(SAILFORCE_NO_SIMD_CLONES)
#if defined(SAILFORCE_NO_AVX512_CLONES)
#define SAILFORCE_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SAILFORCE_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#else
#define SAILFORCE_SIMD_CLONES
#endif

// For a lambda inside a function with SAILFORCE_SIMD_CLONES that GCC would keep out of line: an
// out-of-line lambda is compiled once, for the baseline ISA, and called from every clone (the
// line's map look-ups cost 7 % of a cell evaluation that way).
#if defined(__GNUC__)
#define SAILFORCE_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SAILFORCE_INLINE_LAMBDA
#endif

// Hand-vectorised kernels for x86-64 CPUs with AVX2 and FMA, picked at run time, beside a
// portable loop for every other CPU (GCC and Clang on x86-64).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(SAILFORCE_NO_SIMD_CLONES)
#define SAILFORCE_X86_KERNELS 1
#include <immintrin.h>
#else
#define SAILFORCE_X86_KERNELS 0
#endif

namespace sailforce::earth::detail {

constexpr double kHalfPi = 0.5 * kPi;
constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kTan15 = 0.2679491924311228;  // tan(π/12)

// The inner loop needs atan2 twice per element (latitude, longitude) and sin/cos of the azimuth
// nodes of cut rings. libm calls cost 15–40 ns each and block vectorisation; these branch-light
// polynomial forms are accurate to ≈ 2e-10 rad (atan2) and 1e-14 (sin, cos, for |x| ≤ 4), far
// below what a 1° map can resolve (tests/prp_gridded/test_gridded_fastmath.cpp).

// c[0] x^(N−1) + … + c[N−1] by Horner's rule, highest power first (a fixed order of operations:
// the compiler unrolls it, the results are those of the written-out recurrence).
template <std::size_t N>
inline double horner(double x, const double (&c)[N]) {
  double p = c[0];
  for (std::size_t k = 1; k < N; ++k) p = p * x + c[k];
  return p;
}

// atan z for |z| ≤ tan(π/12): Taylor series to z^13 (truncation < 2e-10 rad = 1e-8°, a millionth
// of the maps' 1° cell).
inline double atan_small(double z) {
  constexpr double kCoefficients[] = {1.0 / 13, -1.0 / 11, 1.0 / 9, -1.0 / 7, 1.0 / 5, -1.0 / 3, 1.0};
  return z * horner(z * z, kCoefficients);
}

// atan2 by octant reduction to t = lo/hi ∈ [0, 1], then atan t = π/6 + atan((√3 t − 1)/(√3 + t))
// for t > tan(π/12); both forms as one division of lo and hi (the test t > tan(π/12) needs none).
// For arguments of unit scale (√3·hi overflows above ≈ 1e308).
inline double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const bool swap = ay > ax;
  const double hi = swap ? ay : ax, lo = swap ? ax : ay;
  const bool big = lo > kTan15 * hi;
  const double num = big ? kSqrt3 * lo - hi : lo, den = big ? kSqrt3 * hi + lo : hi;
  const double z = den > 0.0 ? num / den : 0.0;
  double a = atan_small(z) + (big ? kPi / 6.0 : 0.0);
  if (swap) a = kHalfPi - a;
  if (x < 0.0) a = kPi - a;
  return y < 0.0 ? -a : a;
}

inline double fast_acos(double x) {
  x = std::clamp(x, -1.0, 1.0);
  return fast_atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

// sin and cos of |x| ≤ ≈ 4: Taylor series of x/4 (|x/4| ≤ 1, truncation < 1e-15 at π/4), then
// two angle doublings.
inline void fast_sincos(double x, double& s, double& c) {
  const double y = 0.25 * x, y2 = y * y;
  constexpr double kSin[] = {-1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0, 1.0 / 362880.0,
                             -1.0 / 5040.0,          1.0 / 120.0,        -1.0 / 6.0,        1.0};  // −1/15! … 1
  constexpr double kCos[] = {1.0 / 20922789888000.0,
                             -1.0 / 87178291200.0,
                             1.0 / 479001600.0,
                             -1.0 / 3628800.0,
                             1.0 / 40320.0,
                             -1.0 / 720.0,
                             1.0 / 24.0,
                             -0.5,
                             1.0};  // 1/16! … 1
  double sn = y * horner(y2, kSin), cs = horner(y2, kCos);
  for (int k = 0; k < 2; ++k) {
    const double s2 = 2.0 * sn * cs;
    cs = (cs - sn) * (cs + sn);
    sn = s2;
  }
  s = sn;
  c = cs;
}

// Ascending insertion sort of a[0..n) (n ≤ 4 here; std::sort trips -Warray-bounds on such arrays).
template <std::size_t N>
inline void sort_small(std::array<double, N>& a, int first, int n) {
  for (int i = first + 1; i < n; ++i)
    for (int j = i; j > first && a[j - 1] > a[j]; --j) std::swap(a[j - 1], a[j]);
}

// Angle reduced to [−π, π].
inline double wrap_pi(double a) { return a - kTwoPi * std::nearbyint(a / kTwoPi); }

}  // namespace sailforce::earth::detail
