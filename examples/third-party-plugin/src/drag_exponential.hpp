#pragma once
/// \file
/// `drag.exponential`: aerodynamic drag on a flat sail in an exponential, co-rotating atmosphere.
///
/// Uses only the installed plugin API (<sailforce/...>); nothing here is sailforce-internal.
///
/// Model:
///   ρ(h)   = ρ₀ᵢ exp(−(h − h₀ᵢ)/Hᵢ) for h₀ᵢ ≤ h < h₀ᵢ₊₁, from Vallado's Table 8-4 (below)
///   v_rel  = v − ω⊕ × r                         (atmosphere rotating rigidly with the Earth)
///   a_drag = −½ ρ C_D (A |n̂·v̂_rel|) |v_rel| v_rel / m
/// with A and m the spacecraft's sail_area_m2 and mass_kg, n̂ the sail normal. A flat plate
/// presents its projected area A |n̂·v̂_rel| to the flow; both faces are treated alike.

#include <sailforce/config.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/diagnostics.hpp>
#include <sailforce/eval_context.hpp>
#include <sailforce/force_model.hpp>
#include <sailforce/plugin_context.hpp>

#include <Eigen/Core>

#include <span>

namespace drag_exponential {

/// Earth rotation rate ω⊕ [rad/s] (Vallado 2013, §8.6.2, also the WGS-84 value).
inline constexpr double kEarthRotation_radps = 7.292115e-5;
/// WGS-84 equatorial radius [m] and flattening: Table 8-4 is indexed by height above the ellipsoid.
inline constexpr double kWgs84A_m = 6378137.0;
inline constexpr double kWgs84F = 1.0 / 298.257223563;

/// One row of the table: valid from base_altitude_km up to the next row's base.
struct AtmosphereBand {
  double base_altitude_km;
  double base_density_kgpm3;
  double scale_height_km;
};

/// Vallado, D. A. (2013), Fundamentals of Astrodynamics and Applications, 4th ed., Microcosm
/// Press, Table 8-4 "Exponential Atmospheric Model" (p. 567; after CIRA-72), 28 rows from 0 to
/// 1000 km; the last row (1000 km, H = 268 km) is used above 1000 km, the first below 0 km.
std::span<const AtmosphereBand> vallado_table_8_4();

/// ρ [kg/m³] at altitude h [km] from Table 8-4.
double density_kgpm3(double altitude_km);

/// Height above the WGS-84 ellipsoid [m] of an Earth-fixed position, measured along the radius
/// (|r| minus the ellipsoid's radius at the geocentric latitude). Differs from the geodetic
/// height by < 5 m below 1000 km (checked against Bowring's iteration), < 0.01 % in density.
double ellipsoidal_altitude_m(const Eigen::Vector3d& r_itrf_m);

/// Velocity relative to an atmosphere co-rotating with angular velocity omega [rad/s]:
/// v_rel = v − ω × r (all GCRF).
Eigen::Vector3d relative_velocity_mps(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_mps,
                                      const Eigen::Vector3d& omega_radps);

/// Flat-plate drag [m/s²]: −½ ρ C_D (A |n̂·v̂_rel|) |v_rel| v_rel / m. Zero when v_rel = 0.
Eigen::Vector3d flat_plate_drag_mps2(double density_kgpm3, double cd, double area_m2, double mass_kg,
                                     const Eigen::Vector3d& n_hat, const Eigen::Vector3d& v_rel_mps);

/// The settings of one `[[forces]]` table with model = "drag.exponential".
struct Settings {
  double cd = 2.2;                  ///< `cd`: drag coefficient (dimensionless)
  double density_scale = 1.0;       ///< `density_scale`: multiplies ρ (solar activity, margins)
  bool rotating_atmosphere = true;  ///< `rotating_atmosphere`: v_rel = v − ω⊕×r, else v_rel = v
  bool ellipsoidal = true;          ///< `altitude` = "ellipsoidal" (WGS-84) or "spherical" (above
                                    ///< sailforce::kEarthRadius_m, like sailprop altitude_km)
  double area_m2 = 0.0;             ///< [spacecraft] sail_area_m2
  double mass_kg = 0.0;             ///< [spacecraft] mass_kg
};

/// Reads and checks the settings; throws sailforce::ConfigError (via cfg.fail) naming the key.
/// Mass and area are the host's typed spacecraft's (ctx.craft).
Settings parse_settings(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx);

/// The force model the plugin exports.
class ExponentialDrag final : public sailforce::ForceModel {
 public:
  ExponentialDrag(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx);
  explicit ExponentialDrag(const Settings& s) : s_(s) {}

  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override;
  void diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const override;

  const Settings& settings() const { return s_; }
  /// The altitude [km] the table is read at (ellipsoidal or spherical, per settings).
  double altitude_km(const sailforce::EvalContext& ctx) const;
  /// v_rel [m/s] in GCRF (co-rotating or not, per settings).
  Eigen::Vector3d relative_velocity_gcrf_mps(const sailforce::EvalContext& ctx) const;

 private:
  Settings s_;  // const after construction: evaluations may run concurrently
};

}  // namespace drag_exponential
