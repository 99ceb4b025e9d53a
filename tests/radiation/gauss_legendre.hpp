#pragma once
// Gauss–Legendre nodes and weights for the reference quadratures of the radiation tests
// (Newton iteration on P_n from the Chebyshev-like initial guess; accurate to a few ulp).

#include <cmath>
#include <cstddef>
#include <vector>

namespace sailforce::radiation::test {

struct GaussLegendre {
  std::vector<double> x;  // nodes on [-1, 1]
  std::vector<double> w;  // weights, sum 2

  explicit GaussLegendre(std::size_t n) : x(n), w(n) {
    const double pi = std::acos(-1.0);
    for (std::size_t i = 0; i < n; ++i) {
      double z = std::cos(pi * (static_cast<double>(i) + 0.75) / (static_cast<double>(n) + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (std::size_t k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / static_cast<double>(k);
          p0 = p1;
          p1 = p2;
        }
        // p1 = P_n(z), p0 = P_{n-1}(z)
        dp = static_cast<double>(n) * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }

  // ∫_a^b f(t) dt
  template <class F>
  auto integrate(double a, double b, F&& f) const -> decltype(f(0.0)) {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    decltype(f(0.0)) sum = f(mid + half * x[0]) * w[0];
    for (std::size_t i = 1; i < x.size(); ++i) sum += f(mid + half * x[i]) * w[i];
    return sum * half;
  }
};

}  // namespace sailforce::radiation::test
