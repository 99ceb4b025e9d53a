#include <sailforce/earth/geodesy.hpp>

#include <cmath>

namespace sailforce::earth {

GeodeticPosition geodetic_from_earth_fixed(const Eigen::Vector3d& r_m) {
  constexpr double a = kWgs84SemiMajorAxis_m;
  constexpr double e2 = kWgs84Flattening * (2.0 - kWgs84Flattening);
  const double p = std::hypot(r_m.x(), r_m.y());
  const double z = r_m.z();
  // Start from the latitude of the point's projection onto the ellipsoid (exact at h = 0), then
  // tan φ = (z + e² N sin φ) / p, N = a / √(1 − e² sin² φ) the prime-vertical radius.
  double lat = std::atan2(z, p * (1.0 - e2));
  for (int k = 0; k < 6; ++k) {
    const double s = std::sin(lat);
    const double n = a / std::sqrt(1.0 - e2 * s * s);
    lat = std::atan2(z + e2 * n * s, p);
  }
  const double s = std::sin(lat), c = std::cos(lat);
  return {lat, p * c + z * s - a * std::sqrt(1.0 - e2 * s * s)};
}

}  // namespace sailforce::earth
