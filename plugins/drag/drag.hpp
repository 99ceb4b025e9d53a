#pragma once
/// \file
/// Atmospheric drag on the flat sail (docs/model.md §14):
///   v_rel = v − ω⊕ ẑ × r                      (atmosphere co-rotating with the Earth)
///   A_p   = A |n̂ · v̂_rel|                      (projected area; both faces alike)
///   a     = −½ ρ C_D (A_p / m) |v_rel| v_rel
/// with ẑ the GCRF z axis taken as the Earth's pole (its tilt from the true pole, ≈ 0.3° of
/// precession since J2000, turns ω⊕ × r by 0.3°: < 3 m/s in v_rel, 4e-4 of the speed, far below
/// the density's uncertainty).

#include "atmosphere.hpp"

#include <sailforce/config.hpp>
#include <sailforce/eval_context.hpp>
#include <sailforce/plugin_context.hpp>

#include <Eigen/Core>

namespace sailforce::drag {

/// Earth rotation rate ω⊕ [rad/s] (Vallado 2013; WGS-84 7.292115e-5).
inline constexpr double kEarthRotationRate_radps = 7.292115e-5;

/// v − ω ẑ × r [m/s]: the velocity relative to an atmosphere rotating at ω about GCRF z.
Eigen::Vector3d corotating_relative_velocity_mps(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_mps,
                                                 double omega_radps);

/// A |n̂ · v̂_rel| [m²]; 0 when v_rel = 0.
double projected_area_m2(double area_m2, const Eigen::Vector3d& n_hat, const Eigen::Vector3d& v_rel_mps);

/// −½ ρ C_D (A_p / m) |v_rel| v_rel [m/s²] with A_p the projected area of `area_m2`.
Eigen::Vector3d flat_plate_drag_mps2(double density_kg_m3, double drag_coefficient, double area_m2, double mass_kg,
                                     const Eigen::Vector3d& n_hat, const Eigen::Vector3d& v_rel_mps);

enum class Atmosphere { kHarrisPriester, kExponential, kConstant };

/// The settings of one `[[forces]] model = "drag"` table and the spacecraft keys it reads.
struct DragSettings {
  Atmosphere atmosphere = Atmosphere::kHarrisPriester;  ///< `atmosphere`
  SolarActivity activity = SolarActivity::kMean;        ///< `solar_activity` (harris-priester)
  double hp_exponent = 6.0;                             ///< `harris_priester_exponent` n
  double constant_density_kg_m3 = 0.0;                  ///< `density_kg_m3` (constant)
  bool rotating_atmosphere = true;                      ///< `rotating_atmosphere`
  double drag_coefficient = 2.2;                        ///< [spacecraft] drag_coefficient
  double area_m2 = 0.0;                                 ///< [spacecraft] drag_area_m2 or sail_area_m2
  double mass_kg = 0.0;                                 ///< [spacecraft] mass_kg
};

/// Reads and checks the settings; ConfigError names file:line, key, value and rule.
/// Mass and sail area from ctx.craft; drag_coefficient and drag_area_m2 from ctx.spacecraft.
DragSettings parse_drag_settings(const ConfigView& cfg, const PluginContext& ctx);

/// What the model evaluates at one state (shared by the acceleration and the diagnostics).
struct DragState {
  double altitude_km = 0.0;  ///< height above the WGS-84 ellipsoid
  double density_kg_m3 = 0.0;
  Eigen::Vector3d v_rel_mps = Eigen::Vector3d::Zero();
  double projected_area_m2 = 0.0;
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
};

/// Density, relative velocity and acceleration at ctx. The height uses ctx.rot_itrf_from_gcrf.
DragState evaluate_drag(const DragSettings& s, const EvalContext& ctx);

}  // namespace sailforce::drag
