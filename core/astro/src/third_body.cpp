#include <cmath>
#include <sailforce/astro/third_body.hpp>

namespace sailforce::astro {

double battin_f(double q) {
  const double p = (1.0 + q) * std::sqrt(1.0 + q);  // (1 + q)^{3/2}
  return q * (3.0 + q * (3.0 + q)) / (1.0 + p);
}

Eigen::Vector3d third_body_acceleration_mps2(const Eigen::Vector3d& r_m, const Eigen::Vector3d& s_m, double mu_m3ps2) {
  const Eigen::Vector3d d = r_m - s_m;  // body → spacecraft
  // q = r·(r − 2s)/s² is computed from r and s directly: no difference of two nearly equal numbers.
  const double q = r_m.dot(r_m - 2.0 * s_m) / s_m.squaredNorm();
  const double d2 = d.squaredNorm();
  return -mu_m3ps2 / (d2 * std::sqrt(d2)) * (r_m + battin_f(q) * s_m);
}

}  // namespace sailforce::astro
