#pragma once
// Shared by the gridded-PRP benchmark programs (bench_gridded, gridded_accuracy, gridded_uniform):
// the along-orbit workload and geometry helpers.

#include <sailforce/constants.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace gridded_bench {

// Unit vector at geocentric latitude/longitude [deg].
inline Eigen::Vector3d unit_at(double lat_deg, double lon_deg) {
  const double la = lat_deg * sailforce::kDegToRad, lo = lon_deg * sailforce::kDegToRad;
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}

// A random unit vector, its three normal draws in a fixed order (so the geometries do not depend
// on the compiler's argument-evaluation order).
inline Eigen::Vector3d random_unit(std::mt19937_64& rng, std::normal_distribution<double>& g) {
  const double x = g(rng), y = g(rng), z = g(rng);
  return Eigen::Vector3d(x, y, z).normalized();
}

// States 5 s apart along a 715 km circular polar orbit (several orbits for 4096 states), the
// normal along the velocity tilted 30° towards the zenith, one Sun direction: consecutive
// evaluations see neighbouring map regions, as in a propagation.
struct Orbit {
  std::vector<Eigen::Vector3d> r_m, n_hat;
  Eigen::Vector3d sun_hat;
};
inline Orbit bench_orbit(std::size_t states) {
  Orbit v;
  const double a = sailforce::kEarthRadius_m + 715e3, w = std::sqrt(sailforce::kEarthMu_m3ps2 / (a * a * a));
  for (std::size_t i = 0; i < states; ++i) {
    const double u = w * 5.0 * static_cast<double>(i);
    const Eigen::Vector3d rh(std::cos(u), 0.3 * std::sin(u), 0.954 * std::sin(u));
    const Eigen::Vector3d vh(-std::sin(u), 0.3 * std::cos(u), 0.954 * std::cos(u));
    v.r_m.push_back(a * rh.normalized());
    v.n_hat.push_back((std::cos(0.52) * vh + std::sin(0.52) * rh).normalized());
  }
  v.sun_hat = Eigen::Vector3d(0.5, 0.8, 0.33).normalized();
  return v;
}

}  // namespace gridded_bench
