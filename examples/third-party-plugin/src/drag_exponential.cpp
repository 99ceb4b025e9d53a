#include "drag_exponential.hpp"

#include <Eigen/Geometry>  // cross(): the API headers include only Eigen/Core

#include <algorithm>
#include <array>
#include <cmath>

namespace drag_exponential {
namespace {

// Vallado (2013), Table 8-4: base altitude h₀ [km], nominal density ρ₀ [kg/m³], scale height H [km].
constexpr std::array<AtmosphereBand, 28> kTable84{{
    {0.0, 1.225, 7.249},        {25.0, 3.899e-2, 6.349},    {30.0, 1.774e-2, 6.682},    {40.0, 3.972e-3, 7.554},
    {50.0, 1.057e-3, 8.382},    {60.0, 3.206e-4, 7.714},    {70.0, 8.770e-5, 6.549},    {80.0, 1.905e-5, 5.799},
    {90.0, 3.396e-6, 5.382},    {100.0, 5.297e-7, 5.877},   {110.0, 9.661e-8, 7.263},   {120.0, 2.438e-8, 9.473},
    {130.0, 8.484e-9, 12.636},  {140.0, 3.845e-9, 16.149},  {150.0, 2.070e-9, 22.523},  {180.0, 5.464e-10, 29.740},
    {200.0, 2.789e-10, 37.105}, {250.0, 7.248e-11, 45.546}, {300.0, 2.418e-11, 53.628}, {350.0, 9.518e-12, 53.298},
    {400.0, 3.725e-12, 58.515}, {450.0, 1.585e-12, 60.828}, {500.0, 6.967e-13, 63.822}, {600.0, 1.454e-13, 71.835},
    {700.0, 3.614e-14, 88.667}, {800.0, 1.170e-14, 124.64}, {900.0, 5.245e-15, 181.05}, {1000.0, 3.019e-15, 268.00},
}};

}  // namespace

std::span<const AtmosphereBand> vallado_table_8_4() { return kTable84; }

double density_kgpm3(double altitude_km) {
  // Last band whose base is at or below h; the first band also covers h < 0 (only reached by a
  // trajectory already inside the Earth, which the host reports; the value stays finite).
  auto it = std::upper_bound(kTable84.begin(), kTable84.end(), altitude_km,
                             [](double h, const AtmosphereBand& b) { return h < b.base_altitude_km; });
  const AtmosphereBand& band = it == kTable84.begin() ? kTable84.front() : *(it - 1);
  return band.base_density_kgpm3 * std::exp(-(altitude_km - band.base_altitude_km) / band.scale_height_km);
}

double ellipsoidal_altitude_m(const Eigen::Vector3d& r_itrf_m) {
  const double r = r_itrf_m.norm();
  if (r == 0.0) return -kWgs84A_m;
  const double b = kWgs84A_m * (1.0 - kWgs84F);
  const double sin_lat = r_itrf_m.z() / r;  // geocentric latitude
  const double cos2 = 1.0 - sin_lat * sin_lat;
  // Ellipse x²/a² + z²/b² = 1 along the direction (cos φ, sin φ): R = a b / √(b² cos²φ + a² sin²φ).
  const double radius = kWgs84A_m * b / std::sqrt(b * b * cos2 + kWgs84A_m * kWgs84A_m * sin_lat * sin_lat);
  return r - radius;
}

Eigen::Vector3d relative_velocity_mps(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_mps,
                                      const Eigen::Vector3d& omega_radps) {
  return v_mps - omega_radps.cross(r_m);
}

Eigen::Vector3d flat_plate_drag_mps2(double density_kgpm3, double cd, double area_m2, double mass_kg,
                                     const Eigen::Vector3d& n_hat, const Eigen::Vector3d& v_rel_mps) {
  const double speed = v_rel_mps.norm();
  if (speed == 0.0) return Eigen::Vector3d::Zero();
  const double projected_area_m2 = area_m2 * std::abs(n_hat.dot(v_rel_mps / speed));
  return -0.5 * density_kgpm3 * cd * projected_area_m2 * speed / mass_kg * v_rel_mps;
}

Settings parse_settings(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx) {
  cfg.allow_only({"model", "cd", "density_scale", "rotating_atmosphere", "altitude"});
  Settings s;
  s.cd = cfg.number_or("cd", 2.2);
  cfg.require(s.cd > 0.0 && s.cd <= 10.0, "cd", "must be in (0, 10] (dimensionless; 2.2 is usual)");
  s.density_scale = cfg.number_or("density_scale", 1.0);
  cfg.require(s.density_scale >= 0.0, "density_scale", "must be >= 0");
  s.rotating_atmosphere = cfg.boolean_or("rotating_atmosphere", true);
  s.ellipsoidal = cfg.choice("altitude", {"ellipsoidal", "spherical"}, "ellipsoidal") == "ellipsoidal";

  // Mass and area as the host parsed them from [spacecraft] (each > 0 when given). A spacecraft
  // described by its characteristic acceleration alone has neither: say what to write instead,
  // through the table as written (the message then names its file and line).
  const char* hint =
      "missing: drag.exponential needs mass_kg and sail_area_m2 in [spacecraft] "
      "(instead of characteristic_acceleration_mm_s2)";
  if (!ctx.craft.mass_kg) ctx.spacecraft.fail("mass_kg", hint);
  if (!ctx.craft.sail_area_m2) ctx.spacecraft.fail("sail_area_m2", hint);
  s.mass_kg = *ctx.craft.mass_kg;
  s.area_m2 = *ctx.craft.sail_area_m2;
  return s;
}

ExponentialDrag::ExponentialDrag(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx)
    : s_(parse_settings(cfg, ctx)) {
  // The logger is the host's (shared sinks and level); the PluginContext itself is not kept.
  if (ctx.logger)
    ctx.logger->debug("C_D = {}, A = {} m^2, m = {} kg, density scale {}, {} atmosphere, {} altitude", s_.cd,
                      s_.area_m2, s_.mass_kg, s_.density_scale, s_.rotating_atmosphere ? "co-rotating" : "still",
                      s_.ellipsoidal ? "ellipsoidal" : "spherical");
}

double ExponentialDrag::altitude_km(const sailforce::EvalContext& ctx) const {
  if (!s_.ellipsoidal) return (ctx.r_gcrf_m.norm() - sailforce::kEarthRadius_m) / 1e3;
  return ellipsoidal_altitude_m(ctx.rot_itrf_from_gcrf * ctx.r_gcrf_m) / 1e3;
}

Eigen::Vector3d ExponentialDrag::relative_velocity_gcrf_mps(const sailforce::EvalContext& ctx) const {
  if (!s_.rotating_atmosphere) return ctx.v_gcrf_mps;
  // The Earth's rotation axis in GCRF is the ITRF z axis: the third row of rot_itrf_from_gcrf.
  const Eigen::Vector3d omega = kEarthRotation_radps * ctx.rot_itrf_from_gcrf.row(2).transpose();
  return relative_velocity_mps(ctx.r_gcrf_m, ctx.v_gcrf_mps, omega);
}

Eigen::Vector3d ExponentialDrag::acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const {
  const double rho = s_.density_scale * density_kgpm3(altitude_km(ctx));
  return flat_plate_drag_mps2(rho, s_.cd, s_.area_m2, s_.mass_kg, ctx.n_hat_gcrf(), relative_velocity_gcrf_mps(ctx));
}

void ExponentialDrag::diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const {
  const double h_km = altitude_km(ctx);
  const double rho = s_.density_scale * density_kgpm3(h_km);
  const Eigen::Vector3d v_rel = relative_velocity_gcrf_mps(ctx);
  const double speed = v_rel.norm();
  const double cos_incidence = speed > 0.0 ? std::abs(ctx.n_hat_gcrf().dot(v_rel / speed)) : 0.0;
  out.scalar("altitude_km", h_km);
  out.scalar("density_kgpm3", rho);
  out.scalar("v_rel_mps", speed);
  out.vector("v_rel_gcrf_mps", v_rel);
  out.scalar("cos_incidence", cos_incidence);
  out.scalar("projected_area_m2", s_.area_m2 * cos_incidence);
  out.scalar("dynamic_pressure_pa", 0.5 * rho * speed * speed);
  out.scalar("cd", s_.cd);
  out.vector("a_drag_gcrf_mps2", acceleration_gcrf_mps2(ctx));
}

}  // namespace drag_exponential
