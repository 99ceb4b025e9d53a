#include <sailforce/radiation/shadow.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace sailforce::radiation {

namespace {

struct Disks {
  double a = 0.0;  // apparent solar radius [rad]
  double b = 0.0;  // apparent Earth radius [rad]
  double c = 0.0;  // angular separation of the disk centres [rad]
};

inline double asin_clamped(double x) { return std::asin(x > 1.0 ? 1.0 : x); }

// c from atan2(|r × s|, −r·(s − r)): the acos form of M&G loses half the digits when the Sun and
// the Earth's centre are nearly aligned, which is exactly deep in the shadow.
inline Disks apparent_disks(const Eigen::Vector3d& r, const Eigen::Vector3d& s, double re, double rs) {
  const Eigen::Vector3d sail_to_sun = s - r;
  const double r_norm = r.norm();
  Disks d;
  d.a = asin_clamped(rs / sail_to_sun.norm());
  d.b = asin_clamped(re / r_norm);
  d.c = std::atan2(r.cross(s).norm(), -r.dot(sail_to_sun));
  return d;
}

}  // namespace

ShadowState conical_shadow_state(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                 double earth_radius_m, double sun_radius_m) {
  const double d = r_sun_gcrf_m.norm();
  const Eigen::Vector3d u_sun = r_sun_gcrf_m / d;
  const double proj = r_gcrf_m.dot(u_sun);
  if (proj >= 0.0) return ShadowState::kSunlit;
  const double xi = -proj;
  const double eta = r_gcrf_m.cross(u_sun).norm();
  const double re = earth_radius_m;
  // tan χ = R/√(x² − R²) from sin χ = R/x, without trigonometric calls.
  const double x_p = re * d / (sun_radius_m + re);
  const double w_p = (x_p + xi) * re / std::sqrt((x_p - re) * (x_p + re));
  if (eta > w_p) return ShadowState::kSunlit;
  const double x_u = re * d / (sun_radius_m - re);
  const double w_u = (x_u - xi) * re / std::sqrt((x_u - re) * (x_u + re));
  if (eta < w_u) return ShadowState::kUmbra;
  return ShadowState::kPenumbra;
}

namespace {

// ν from the apparent disks (the body of fractional_shadow_factor()).
double fraction_of(const Disks& k) {
  const double a = k.a, b = k.b, c = k.c;
  if (a + b <= c) return 1.0;
  if (c <= b - a) return 0.0;
  if (c <= a - b) return 1.0 - (b * b) / (a * a);
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y2 = a * a - x * x;
  const double y = y2 > 0.0 ? std::sqrt(y2) : 0.0;
  const auto acos_clamped = [](double v) { return std::acos(v < -1.0 ? -1.0 : (v > 1.0 ? 1.0 : v)); };
  const double area = a * a * acos_clamped(x / a) + b * b * acos_clamped((c - x) / b) - c * y;
  const double nu = 1.0 - area / (kPi * a * a);
  return nu < 0.0 ? 0.0 : (nu > 1.0 ? 1.0 : nu);
}

}  // namespace

double fractional_shadow_factor(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                double earth_radius_m, double sun_radius_m) {
  return fraction_of(apparent_disks(r_gcrf_m, r_sun_gcrf_m, earth_radius_m, sun_radius_m));
}

double shadow_event_function(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                             double earth_radius_m, double sun_radius_m) {
  const Disks k = apparent_disks(r_gcrf_m, r_sun_gcrf_m, earth_radius_m, sun_radius_m);
  return k.c - (k.a + k.b);
}

double umbra_event_function(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m, double earth_radius_m,
                            double sun_radius_m) {
  const Disks k = apparent_disks(r_gcrf_m, r_sun_gcrf_m, earth_radius_m, sun_radius_m);
  return k.c - (k.b - k.a);
}

ShadowEventValues shadow_event_values(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                      double earth_radius_m, double sun_radius_m) {
  const Disks k = apparent_disks(r_gcrf_m, r_sun_gcrf_m, earth_radius_m, sun_radius_m);
  return {k.c - (k.a + k.b), k.c - (k.b - k.a)};
}

ShadowSample conical_shadow_sample(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                   double earth_radius_m, double sun_radius_m) {
  const Eigen::Vector3d sun_to_sail = r_gcrf_m - r_sun_gcrf_m;
  return conical_shadow_sample(r_gcrf_m, r_sun_gcrf_m, sun_to_sail, sun_to_sail.norm(), earth_radius_m, sun_radius_m);
}

ShadowSample conical_shadow_sample(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                   const Eigen::Vector3d& sun_to_sail_m, double sun_distance_m, double earth_radius_m,
                                   double sun_radius_m) {
  const double r = r_gcrf_m.norm();
  const double d = sun_distance_m;
  const double sin_a = sun_radius_m / d;
  const double sin_b = earth_radius_m / r;
  if (sin_a < 1.0 && sin_b < 1.0) {
    const double cos_a = std::sqrt((1.0 - sin_a) * (1.0 + sin_a));
    const double cos_b = std::sqrt((1.0 - sin_b) * (1.0 + sin_b));
    // r·(r − r_sun) is −r·(r_sun − r) exactly: IEEE rounding is symmetric under negation.
    const double cos_c = r_gcrf_m.dot(sun_to_sail_m) / (r * d);
    constexpr double kMargin = 1e-12;  // in cosine, ≥ 1e-12 rad in angle: far beyond rounding
    if (cos_c < (cos_a * cos_b - sin_a * sin_b) - kMargin) return {1.0, true};                    // c > a + b
    if (sin_b > sin_a && cos_c > (cos_a * cos_b + sin_a * sin_b) + kMargin) return {0.0, false};  // c < b − a
  }
  const Disks k = apparent_disks(r_gcrf_m, r_sun_gcrf_m, earth_radius_m, sun_radius_m);
  return {fraction_of(k), k.c - (k.a + k.b) > 0.0};
}

}  // namespace sailforce::radiation
