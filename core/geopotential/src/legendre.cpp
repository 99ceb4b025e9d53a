#include <cmath>
#include <sailforce/geopotential/legendre.hpp>
#include <stdexcept>

namespace sailforce::geopotential {

LegendreFactors::LegendreFactors(int n_max) : max_degree(n_max) {
  if (n_max < 0) throw std::invalid_argument("LegendreFactors: negative degree");
  const int size = tri_index(n_max, n_max) + 1;
  a.assign(size, 0.0);
  b.assign(size, 0.0);
  sectoral.assign(n_max + 1, 0.0);
  for (int m = 1; m <= n_max; ++m) sectoral[m] = m == 1 ? std::sqrt(3.0) : std::sqrt((2.0 * m + 1.0) / (2.0 * m));
  for (int n = 1; n <= n_max; ++n)
    for (int m = 0; m < n; ++m) {
      const double nn = n, mm = m;
      a[tri_index(n, m)] = std::sqrt((2 * nn - 1) * (2 * nn + 1) / ((nn - mm) * (nn + mm)));
      // b vanishes for n = m + 1 (no P̄_{n−2,m} term); guard the 2n − 3 = −1 case n = 1.
      b[tri_index(n, m)] =
          n >= m + 2 ? std::sqrt((2 * nn + 1) * (nn + mm - 1) * (nn - mm - 1) / ((2 * nn - 3) * (nn + mm) * (nn - mm)))
                     : 0.0;
    }
}

void fully_normalized_legendre(const LegendreFactors& f, double t, std::vector<double>& out) {
  const int n_max = f.max_degree;
  out.assign(tri_index(n_max, n_max) + 1, 0.0);
  const double u = std::sqrt(std::max(0.0, (1.0 - t) * (1.0 + t)));
  double diag = 1.0;  // P̄_mm
  for (int m = 0; m <= n_max; ++m) {
    if (m > 0) diag *= f.sectoral[m] * u;
    out[tri_index(m, m)] = diag;
    double p2 = 0.0, p1 = diag;  // P̄_{n−2,m}, P̄_{n−1,m}
    for (int n = m + 1; n <= n_max; ++n) {
      const double p = f.a[tri_index(n, m)] * t * p1 - f.b[tri_index(n, m)] * p2;
      out[tri_index(n, m)] = p;
      p2 = p1;
      p1 = p;
    }
  }
}

}  // namespace sailforce::geopotential
