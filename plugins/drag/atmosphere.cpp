#include "atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sailforce::drag {
namespace {

// Vallado, D. A. (2013), Fundamentals of Astrodynamics and Applications, 4th ed., Microcosm
// Press, Table 8-4 "Exponential atmospheric model" (after CIRA-72 / US Standard Atmosphere 1976):
// base altitude h₀ [km], nominal density ρ₀ [kg/m³], scale height H [km].
constexpr std::array<ExponentialLayer, 28> kVallado84{{
    {0.0, 1.225, 7.249},        {25.0, 3.899e-2, 6.349},    {30.0, 1.774e-2, 6.682},    {40.0, 3.972e-3, 7.554},
    {50.0, 1.057e-3, 8.382},    {60.0, 3.206e-4, 7.714},    {70.0, 8.770e-5, 6.549},    {80.0, 1.905e-5, 5.799},
    {90.0, 3.396e-6, 5.382},    {100.0, 5.297e-7, 5.877},   {110.0, 9.661e-8, 7.263},   {120.0, 2.438e-8, 9.473},
    {130.0, 8.484e-9, 12.636},  {140.0, 3.845e-9, 16.149},  {150.0, 2.070e-9, 22.523},  {180.0, 5.464e-10, 29.740},
    {200.0, 2.789e-10, 37.105}, {250.0, 7.248e-11, 45.546}, {300.0, 2.418e-11, 53.628}, {350.0, 9.518e-12, 53.298},
    {400.0, 3.725e-12, 58.515}, {450.0, 1.585e-12, 60.828}, {500.0, 6.967e-13, 63.822}, {600.0, 1.454e-13, 71.835},
    {700.0, 3.614e-14, 88.667}, {800.0, 1.170e-14, 124.64}, {900.0, 5.245e-15, 181.05}, {1000.0, 3.019e-15, 268.00},
}};

// Montenbruck, O., Gill, E. (2000), Satellite Orbits, Springer, Table 3.8 "Harris–Priester
// density parameters for mean solar activity": height [km], ρ_min and ρ_max [g/km³ = 1e-12 kg/m³]
// (the same coefficients as their Density_HP routine).
constexpr double kGPerKm3 = 1e-12;  // kg/m³
constexpr std::array<double, 50> kHpAltitude_km = {
    100.0, 120.0, 130.0, 140.0, 150.0, 160.0, 170.0, 180.0, 190.0, 200.0, 210.0, 220.0, 230.0,
    240.0, 250.0, 260.0, 270.0, 280.0, 290.0, 300.0, 320.0, 340.0, 360.0, 380.0, 400.0, 420.0,
    440.0, 460.0, 480.0, 500.0, 520.0, 540.0, 560.0, 580.0, 600.0, 620.0, 640.0, 660.0, 680.0,
    700.0, 720.0, 740.0, 760.0, 780.0, 800.0, 840.0, 880.0, 920.0, 960.0, 1000.0};
constexpr std::array<double, 50> kHpMin_g_km3 = {
    4.974e+05, 2.490e+04, 8.377e+03, 3.899e+03, 2.122e+03, 1.263e+03, 8.008e+02, 5.283e+02, 3.617e+02, 2.557e+02,
    1.839e+02, 1.341e+02, 9.949e+01, 7.488e+01, 5.709e+01, 4.403e+01, 3.430e+01, 2.697e+01, 2.139e+01, 1.708e+01,
    1.099e+01, 7.214e+00, 4.824e+00, 3.274e+00, 2.249e+00, 1.558e+00, 1.091e+00, 7.701e-01, 5.474e-01, 3.916e-01,
    2.819e-01, 2.042e-01, 1.488e-01, 1.092e-01, 8.070e-02, 6.012e-02, 4.519e-02, 3.430e-02, 2.632e-02, 2.043e-02,
    1.607e-02, 1.281e-02, 1.036e-02, 8.496e-03, 7.069e-03, 4.680e-03, 3.200e-03, 2.210e-03, 1.560e-03, 1.150e-03};
constexpr std::array<double, 50> kHpMax_g_km3 = {
    4.974e+05, 2.490e+04, 8.710e+03, 4.059e+03, 2.215e+03, 1.344e+03, 8.758e+02, 6.010e+02, 4.297e+02, 3.162e+02,
    2.396e+02, 1.853e+02, 1.455e+02, 1.157e+02, 9.308e+01, 7.555e+01, 6.182e+01, 5.095e+01, 4.226e+01, 3.526e+01,
    2.511e+01, 1.819e+01, 1.337e+01, 9.955e+00, 7.492e+00, 5.684e+00, 4.355e+00, 3.362e+00, 2.612e+00, 2.042e+00,
    1.605e+00, 1.267e+00, 1.005e+00, 7.997e-01, 6.390e-01, 5.123e-01, 4.121e-01, 3.325e-01, 2.691e-01, 2.185e-01,
    1.779e-01, 1.452e-01, 1.190e-01, 9.776e-02, 8.059e-02, 5.741e-02, 4.210e-02, 3.130e-02, 2.360e-02, 1.810e-02};

constexpr std::array<HarrisPriesterNode, 50> make_hp_table() {
  std::array<HarrisPriesterNode, 50> t{};
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = {kHpAltitude_km[i], kHpMin_g_km3[i] * kGPerKm3, kHpMax_g_km3[i] * kGPerKm3};
  return t;
}
constexpr std::array<HarrisPriesterNode, 50> kHarrisPriester = make_hp_table();

// ρ at h by the exponential through (h0, ρ0) and (h1, ρ1): ρ0 (ρ1/ρ0)^((h − h0)/(h1 − h0)).
double log_interpolate(double h, double h0, double rho0, double h1, double rho1) {
  return rho0 * std::exp((h - h0) / (h1 - h0) * std::log(rho1 / rho0));
}

// Below the surface (a trajectory that has hit the Earth, which the host reports as an impact)
// both models hold their 0 km density: finite wherever the integrator probes, even at r = 0.
double at_or_above_surface_km(double altitude_km) { return std::max(altitude_km, 0.0); }

}  // namespace

std::span<const ExponentialLayer> vallado_table_8_4() { return kVallado84; }
std::span<const HarrisPriesterNode> harris_priester_table() { return kHarrisPriester; }

double exponential_density_kg_m3(double altitude_km) {
  altitude_km = at_or_above_surface_km(altitude_km);
  // The last layer whose base is at or below h.
  auto it = std::upper_bound(kVallado84.begin(), kVallado84.end(), altitude_km,
                             [](double h, const ExponentialLayer& l) { return h < l.base_altitude_km; });
  const ExponentialLayer& l = it == kVallado84.begin() ? kVallado84.front() : *(it - 1);
  return l.base_density_kg_m3 * std::exp(-(altitude_km - l.base_altitude_km) / l.scale_height_km);
}

MinMaxDensity harris_priester_min_max_kg_m3(double altitude_km) {
  altitude_km = at_or_above_surface_km(altitude_km);
  // Interval i with h_i ≤ h < h_{i+1}, clamped to the first and last interval (extrapolation).
  auto it = std::upper_bound(kHarrisPriester.begin(), kHarrisPriester.end(), altitude_km,
                             [](double h, const HarrisPriesterNode& n) { return h < n.altitude_km; });
  std::size_t i = it == kHarrisPriester.begin() ? 0 : static_cast<std::size_t>(it - kHarrisPriester.begin()) - 1;
  i = std::min(i, kHarrisPriester.size() - 2);
  const HarrisPriesterNode& a = kHarrisPriester[i];
  const HarrisPriesterNode& b = kHarrisPriester[i + 1];
  return {log_interpolate(altitude_km, a.altitude_km, a.min_density_kg_m3, b.altitude_km, b.min_density_kg_m3),
          log_interpolate(altitude_km, a.altitude_km, a.max_density_kg_m3, b.altitude_km, b.max_density_kg_m3)};
}

Eigen::Vector3d harris_priester_apex_direction(const Eigen::Vector3d& r_sun_gcrf_m) {
  const double ra = std::atan2(r_sun_gcrf_m.y(), r_sun_gcrf_m.x()) + kHarrisPriesterApexLag_rad;
  const double dec = std::atan2(r_sun_gcrf_m.z(), std::hypot(r_sun_gcrf_m.x(), r_sun_gcrf_m.y()));
  return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

double harris_priester_bulge_factor(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                    double exponent_n) {
  const double cos_psi = harris_priester_apex_direction(r_sun_gcrf_m).dot(r_gcrf_m.normalized());
  // cos²(ψ/2) = (1 + cos ψ)/2, clamped against round-off at the antapex.
  const double cos2_half = std::max(0.0, 0.5 * (1.0 + cos_psi));
  return std::pow(cos2_half, 0.5 * exponent_n);
}

double harris_priester_density_kg_m3(double altitude_km, const Eigen::Vector3d& r_gcrf_m,
                                     const Eigen::Vector3d& r_sun_gcrf_m, double exponent_n, SolarActivity activity) {
  const MinMaxDensity d = harris_priester_min_max_kg_m3(altitude_km);
  switch (activity) {
    case SolarActivity::kLow:
      return d.min_kg_m3;
    case SolarActivity::kHigh:
      return d.max_kg_m3;
    case SolarActivity::kMean:
      break;
  }
  return d.min_kg_m3 + (d.max_kg_m3 - d.min_kg_m3) * harris_priester_bulge_factor(r_gcrf_m, r_sun_gcrf_m, exponent_n);
}

}  // namespace sailforce::drag
