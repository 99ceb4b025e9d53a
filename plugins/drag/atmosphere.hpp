#pragma once
/// \file
/// Atmospheric density models of the `drag` plugin (docs/model.md §14): the piecewise
/// exponential table of Vallado and the Harris–Priester model of Montenbruck & Gill. Altitudes
/// are heights above the WGS-84 ellipsoid [km], densities kg/m³.

#include <Eigen/Core>

#include <span>

namespace sailforce::drag {

/// One layer of an exponential table: ρ = ρ₀ exp(−(h − h₀)/H) from h₀ up to the next layer.
struct ExponentialLayer {
  double base_altitude_km;
  double base_density_kg_m3;
  double scale_height_km;
};

/// Vallado (2013), Table 8-4, 28 layers from 0 km; the 1000 km layer continues above 1000 km.
/// Below 0 km (inside the Earth) both models hold their 0 km density.
std::span<const ExponentialLayer> vallado_table_8_4();

/// ρ [kg/m³] of Table 8-4 at h [km]. Not continuous: each layer restarts at its own ρ₀ (jumps
/// of up to a few per cent at the layer bases, as published).
double exponential_density_kg_m3(double altitude_km);

/// One node of the Harris–Priester table: density at the bulge's antapex (min) and apex (max).
struct HarrisPriesterNode {
  double altitude_km;
  double min_density_kg_m3;
  double max_density_kg_m3;
};

/// Montenbruck & Gill (2000), Table 3.8: 50 nodes, 100–1000 km, mean solar activity.
std::span<const HarrisPriesterNode> harris_priester_table();

/// ρ_min(h) and ρ_max(h) [kg/m³]: exponential interpolation between the two nodes around h,
/// each with its own scale height H = (h_{i+1} − h_i) / ln(ρ_i / ρ_{i+1}). Below 100 km (down to
/// 0 km) and above 1000 km the first and last interval's exponential is extrapolated (continuous).
struct MinMaxDensity {
  double min_kg_m3;
  double max_kg_m3;
};
MinMaxDensity harris_priester_min_max_kg_m3(double altitude_km);

/// The lag of the diurnal bulge (M&G §3.5.2): its apex is 30° east of the Sun in right
/// ascension, so the density peaks near 14 h local solar time.
inline constexpr double kHarrisPriesterApexLag_rad = 30.0 * 3.14159265358979323846 / 180.0;

/// Unit vector to the bulge apex: the Sun's declination, its right ascension + 30°, about the
/// GCRF z axis (taken as the pole; docs/model.md §14).
Eigen::Vector3d harris_priester_apex_direction(const Eigen::Vector3d& r_sun_gcrf_m);

/// cos^n(ψ/2) = ((1 + cos ψ)/2)^(n/2), ψ the angle between the position and the apex.
double harris_priester_bulge_factor(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                    double exponent_n);

/// `solar_activity`: which part of the mean-activity table is used (docs/model.md §14).
enum class SolarActivity {
  kLow,   ///< ρ_min everywhere (the antapex density: the table's lower bound)
  kMean,  ///< the Harris–Priester formula ρ_min + (ρ_max − ρ_min) cos^n(ψ/2)
  kHigh,  ///< ρ_max everywhere (the apex density: the table's upper bound)
};

/// Harris–Priester density [kg/m³] at height h [km] and GCRF position r, Sun at r_sun.
double harris_priester_density_kg_m3(double altitude_km, const Eigen::Vector3d& r_gcrf_m,
                                     const Eigen::Vector3d& r_sun_gcrf_m, double exponent_n, SolarActivity activity);

}  // namespace sailforce::drag
