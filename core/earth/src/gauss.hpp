#pragma once
// Internal: fixed Gauss–Legendre rules on [−1, 1], computed once (Newton on P_n) and immutable.

#include <array>
#include <cmath>

namespace sailforce::earth::detail {

/// Gauss–Legendre nodes x (ascending) and weights w of order n ≥ 1 on [−1, 1]: Newton on P_n
/// from the usual cosine guess, converged to 1e-16.
inline void gauss_legendre(int n, double* x, double* w) {
  constexpr double kPi = 3.14159265358979323846;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      // p1 = P_n(z), p0 = P_{n−1}(z); for n = 1 the first step lands on the root z = 0.
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

template <int N>
struct GaussRule {
  std::array<double, N> x{};
  std::array<double, N> w{};
  GaussRule() { gauss_legendre(N, x.data(), w.data()); }
};

/// The rule of order N (thread-safe static initialisation, read-only afterwards).
template <int N>
const GaussRule<N>& gauss_rule() {
  static const GaussRule<N> rule;
  return rule;
}

}  // namespace sailforce::earth::detail
