#pragma once
// Independent helpers of the gridded-PRP tests: synthetic maps, the §4.1 integrand re-derived
// from the n̂_ill / δ̂ form, and a brute-force midpoint sum over the sphere.

#include <sailforce/constants.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/radiation/optics.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace gridded_test {

using namespace sailforce;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kAc = 4.5e-5;                    // m/s²
constexpr double kR715 = kEarthRadius_m + 715e3;  // m

inline Vector3d unit_at(double lat_deg, double lon_deg) {
  const double la = lat_deg * kDegToRad, lo = lon_deg * kDegToRad;
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}

// A random unit vector, its three normal draws in a fixed order (the geometries must not depend
// on the compiler's argument-evaluation order).
inline Vector3d random_unit(std::mt19937_64& rng, std::normal_distribution<double>& g) {
  const double x = g(rng), y = g(rng), z = g(rng);
  return Vector3d(x, y, z).normalized();
}

// A map from a function of (lat, lon) [deg], sampled at the cell centres of an nlat × nlon grid.
inline earth::EarthMap make_map(const std::string& quantity, int nlat, int nlon, int nmonths,
                                const std::function<double(int month, double lat_deg, double lon_deg)>& f) {
  const earth::MapHeader h =
      earth::global_grid_header(quantity, quantity == "olr" ? "W/m^2" : "1", nlat, nlon, nmonths);
  std::vector<double> v;
  for (int m = 0; m < nmonths; ++m)
    for (int i = 0; i < nlat; ++i)
      for (int j = 0; j < nlon; ++j) v.push_back(f(m, h.lat0_deg + i * h.dlat_deg, h.lon0_deg + j * h.dlon_deg));
  return earth::EarthMap(h, v);
}

// §4.1 integrand F(l̂) (without S/(π c σ)), written from the n̂_ill / δ̂ form, not flat_plate.hpp.
inline Vector3d integrand(const radiation::OpticalSail& sail, const Vector3d& n, const Vector3d& l) {
  const double ln = l.dot(n);
  if (ln == 0.0) return Vector3d::Zero();
  const bool front = ln > 0;
  const radiation::OpticalSide& f = front ? sail.front : sail.back;
  const Vector3d n_ill = front ? n : Vector3d(-n);
  const double ct = std::abs(ln);
  const double e = sail.front.emissivity + sail.back.emissivity;
  const double kappa =
      e > 0 ? (sail.front.emissivity * sail.front.non_lambertian - sail.back.emissivity * sail.back.non_lambertian) / e
            : 0.0;
  return (1 + f.reflectivity * f.specular_fraction) * ct * ct * n_ill +
         (1 - f.specular_fraction) * f.reflectivity * f.non_lambertian * ct * n_ill +
         (1 - f.reflectivity) * kappa * ct * n + (1 - f.reflectivity * f.specular_fraction) * ct * (l - ct * n_ill);
}

// Brute force: midpoint sum over a step_deg latitude × longitude grid of the whole sphere (the map
// frame = GCRF rotated by rot), every element with cos ϑ > 0 seen from r. Rows and columns whose
// cell centres cannot be visible (central angle to the sub-sail point ≥ acos H) are skipped
// without evaluating them; that only saves time, the visibility test decides.
// exitance(P_itrf_hat) [W/m²].
inline Vector3d brute_force(const radiation::OpticalSail& sail, const Vector3d& r, const Vector3d& n,
                            const Matrix3d& rot_itrf_from_gcrf, double step_deg,
                            const std::function<double(const Vector3d& p_itrf_hat)>& exitance) {
  const double R = kEarthRadius_m, d = step_deg * kDegToRad;
  const Vector3d r_itrf = rot_itrf_from_gcrf * r, n_itrf = rot_itrf_from_gcrf * n;
  const double H = R / r.norm();
  const double lat_r = std::asin(r_itrf.z() / r.norm()), lon_r = std::atan2(r_itrf.y(), r_itrf.x());
  Vector3d sum = Vector3d::Zero();
  const int nlat = static_cast<int>(std::lround(180.0 / step_deg)), nlon = 2 * nlat;
  for (int i = 0; i < nlat; ++i) {
    const double lat = -kPi / 2 + (i + 0.5) * d;
    const double cl = std::cos(lat), sl = std::sin(lat);
    if (std::cos(lat - lat_r) <= H - 1e-9) continue;
    // Longitudes with P̂·r̂ > H: |Δlon| < acos((H − sin lat sin lat_r)/(cos lat cos lat_r)).
    const double x = (H - sl * std::sin(lat_r)) / (cl * std::cos(lat_r));
    int j0 = 0, count = nlon;
    if (x > -1.0) {
      const double dl = std::acos(std::min(1.0, x));
      j0 = static_cast<int>(std::floor((lon_r - dl + kPi) / d)) - 2;
      count = std::min(nlon, static_cast<int>(std::ceil(2 * dl / d)) + 5);
    }
    for (int jj = 0; jj < count; ++jj) {
      const int j = ((j0 + jj) % nlon + nlon) % nlon;
      const double lon = -kPi + (j + 0.5) * d;
      const Vector3d p(cl * std::cos(lon), cl * std::sin(lon), sl);
      const Vector3d lv = r_itrf - R * p;  // element → sail
      const double l = lv.norm();
      const double cos_v = p.dot(lv) / l;
      if (cos_v <= 0.0) continue;
      const double m = exitance(p);
      if (m == 0.0) continue;
      const double d_omega = cos_v * R * R * cl * d * d / (l * l);
      sum += m * d_omega * integrand(sail, n_itrf, lv / l);
    }
  }
  return rot_itrf_from_gcrf.transpose() * (kAc / (2.0 * kSolarFlux1Au_wpm2 * kPi) * sum);
}

inline double rel(const Vector3d& a, const Vector3d& b) { return (a - b).norm() / b.norm(); }

inline Matrix3d rot_z(double angle_rad) { return Eigen::AngleAxisd(angle_rad, Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace gridded_test
