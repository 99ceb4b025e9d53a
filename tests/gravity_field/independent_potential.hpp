#pragma once
// An independent gravity-field potential for the tests: unnormalised associated Legendre
// functions P_nm(sin φ) by the classical recursions in long double (its range, 1e±4932, holds
// P_mm ~ (2m−1)!! ≈ 1e381 at m = 180, which overflows a double), the normalisation
// N_nm = √((2−δ_m0)(2n+1)(n−m)!/(n+m)!) from lgammal, and the potential summed directly in
// spherical coordinates:
//   U = (GM/r) Σ_{n≥2} (R/r)^n Σ_m N_nm P_nm(sin φ) (C̄_nm cos mλ + S̄_nm sin mλ).
// Nothing here is shared with the code under test (which uses normalised V/W recursions in
// Cartesian coordinates).
#include <cmath>
#include <vector>

namespace sailforce::test {

struct LdField {
  long double radius_m = 0, gm_m3ps2 = 0;
  int degree = 0, order = 0;
  int n_min = 2;                        // terms below this degree are left out (to test the high-degree part alone)
  std::vector<long double> c, s, norm;  // index n(n+1)/2 + m
};

inline int ld_index(int n, int m) { return n * (n + 1) / 2 + m; }

// Unnormalised P_nm(t), no Condon–Shortley phase: P_mm = (2m−1)!! u^m, P_{m+1,m} = (2m+1) t P_mm,
// (n−m) P_nm = (2n−1) t P_{n−1,m} − (n+m−1) P_{n−2,m}.
// u = cos φ is passed in: near the poles √(1 − t²) would lose digits that the numerical gradient
// then amplifies (u from √(x² + y²)/r does not).
inline std::vector<long double> unnormalized_legendre(int n_max, long double t, long double u) {
  std::vector<long double> p(ld_index(n_max, n_max) + 1, 0.0L);
  long double pmm = 1.0L;
  for (int m = 0; m <= n_max; ++m) {
    if (m > 0) pmm *= (2.0L * m - 1.0L) * u;
    p[ld_index(m, m)] = pmm;
    if (m + 1 <= n_max) p[ld_index(m + 1, m)] = (2.0L * m + 1.0L) * t * pmm;
    for (int n = m + 2; n <= n_max; ++n)
      p[ld_index(n, m)] =
          ((2.0L * n - 1.0L) * t * p[ld_index(n - 1, m)] - (n + m - 1.0L) * p[ld_index(n - 2, m)]) / (n - m);
  }
  return p;
}

inline long double normalization(int n, int m) {
  const long double log_ratio =
      std::lgamma(static_cast<long double>(n - m + 1)) - std::lgamma(static_cast<long double>(n + m + 1));
  return std::sqrt((m == 0 ? 1.0L : 2.0L) * (2.0L * n + 1.0L) * std::exp(log_ratio));
}

inline long double ld_potential(const LdField& f, const long double r[3]) {
  const long double rr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const long double t = r[2] / rr, u = std::sqrt(r[0] * r[0] + r[1] * r[1]) / rr;
  const long double lambda = std::atan2(r[1], r[0]);
  const std::vector<long double> p = unnormalized_legendre(f.degree, t, u);
  std::vector<long double> cm(f.order + 1), sm(f.order + 1);
  for (int m = 0; m <= f.order; ++m) {
    cm[m] = std::cos(m * lambda);
    sm[m] = std::sin(m * lambda);
  }
  long double sum = 0.0L;
  for (int n = f.degree; n >= f.n_min; --n) {
    long double inner = 0.0L;
    for (int m = 0; m <= std::min(n, f.order); ++m) {
      const int i = ld_index(n, m);
      inner += f.norm[i] * p[i] * (f.c[i] * cm[m] + f.s[i] * sm[m]);
    }
    sum += std::pow(f.radius_m / rr, static_cast<long double>(n)) * inner;
  }
  return f.gm_m3ps2 / rr * sum;
}

// ∇U by the 4th-order central difference [−U(2h) + 8U(h) − 8U(−h) + U(−2h)] / 12h per axis.
// With h = 10 m: truncation ~ (n h / r)⁴ / 30 < 1e-15 up to degree 180 at 6700 km; rounding
// ~ ε_ld |U| / (h |∇U|) ~ 1e-19 · r / (n h) < 1e-13.
inline void ld_gradient(const LdField& f, const double r[3], long double g[3], long double h = 10.0L) {
  for (int k = 0; k < 3; ++k) {
    auto at = [&](long double d) {
      long double p[3] = {r[0], r[1], r[2]};
      p[k] += d;
      return ld_potential(f, p);
    };
    g[k] = (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12 * h);
  }
}

}  // namespace sailforce::test
