#pragma once
/// \file
/// The planetary flux S of model.md §6: Knocke (1988) zonal albedo and emissivity, averages over
/// the visible spherical cap (closed forms, plus solid-angle weighting and an exact 2-D cap
/// quadrature as options), and the flux provider planetary_flux() with the model variants
/// "knocke", "constant" and "map-zonal".
///
/// Geometry (model.md §2): r the sail position, H = R/r ∈ (0, 1), the visible cap has central
/// half-angle γm = acos H. "lat" is geocentric latitude on the sphere; lat_s that of the
/// sub-sail point. Ψ is the Sun–Earth–sail angle, cos Ψ = r̂·û_sun (û_sun: Earth → Sun).
///
/// Averaging weights over the cap:
///  - kArea: <f> = ∫ f dA / A_cap (the paper's "surface average"), closed forms of §6;
///  - kSolidAngle: <f> = ∫ f dΩ / Ω_cap with dΩ = cos ϑ dA / l² seen from the sail. Closed
///    forms (derived for this code, see cap_legendre_factor) for n ≤ 2 and for the fully lit
///    cap; a fixed Gauss–Legendre quadrature otherwise (documented per function).

#include <sailforce/constants.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/earth/zonal_fit.hpp>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string_view>
#include <vector>

namespace sailforce::earth {

/// Knocke, Ries & Tapley (1988) zonal model (model.md §6 table; Orekit, Tudat, ECSS-E-ST-10-04C
/// Annex F):  a(lat, t) = a0 + (c0 + c1 cos ωΔt + c2 sin ωΔt) P1(sin lat) + a2 P2(sin lat),
///            e(lat, t) = e0 + (k0 + k1 cos ωΔt + k2 sin ωΔt) P1(sin lat) + e2 P2(sin lat),
/// Δt = t − epoch, ω = 2π/period.
struct KnockeCoefficients {
  double a0 = 0.34, c0 = 0.0, c1 = 0.10, c2 = 0.0, a2 = 0.29;    ///< albedo
  double e0 = 0.68, k0 = 0.0, k1 = -0.07, k2 = 0.0, e2 = -0.18;  ///< emissivity
  double epoch_jd_utc = 2444960.5;                               ///< 1981-12-22 00:00 UTC
  double period_days = 365.25;
};

/// Legendre coefficients {x0, x1(t), x2} of Knocke's albedo at t_utc_s (UTC seconds since
/// 2000-01-01T12:00:00 UTC). seasonal = false drops the cos/sin terms (annual mean: x1 = c0).
std::array<double, 3> knocke_albedo_legendre(const KnockeCoefficients& k, double t_utc_s, bool seasonal = true);
/// Same for the emissivity {e0, e1(t), e2}.
std::array<double, 3> knocke_emissivity_legendre(const KnockeCoefficients& k, double t_utc_s, bool seasonal = true);
/// Knocke albedo a(lat, t) (dimensionless) at geocentric latitude lat_rad.
double knocke_albedo(const KnockeCoefficients& k, double lat_rad, double t_utc_s, bool seasonal = true);
/// Knocke emissivity e(lat, t) (dimensionless); the exitance is M_IR = e·E_sun/4.
double knocke_emissivity(const KnockeCoefficients& k, double lat_rad, double t_utc_s, bool seasonal = true);

/// How averages over the visible cap are weighted (file comment).
enum class CapWeighting { kArea, kSolidAngle };

/// Cap factor F_n(H) with <P_n(sin lat)>_cap = P_n(sin lat_s)·F_n(H) (Legendre addition
/// theorem; model.md §6), H ∈ (0, 1), n ≥ 0 (F_0 = 1).
///  - kArea: F_n = [P_{n−1}(H) − P_{n+1}(H)] / [(2n + 1)(1 − H)]; F_1 = (1 + H)/2,
///    F_2 = H(1 + H)/2.
///  - kSolidAngle (k = √(1 − H²)), derived with u = l/r, x = cos γ = (1 + H² − u²)/(2H):
///    F_n = J_n/J_0, J_n = ∫_{1−H}^{k} P_n(x(u)) (k² − u²)/(2H² u²) du, J_0 = (1 − k)/H²;
///    F_1 = [(1 + k) + H(2 + k)/(1 + k)]/3,
///    F_2 = (1 + k)[4H − k + 3(2 + k)/(1 + k)²]/10  (both cancellation-free; → 2/3 and 1/4 as
///    H → 0, → 1 as H → 1). n ≥ 3: J_n by 32-point Gauss–Legendre in ln u (integrand entire).
double cap_legendre_factor(int n, double H, CapWeighting weighting = CapWeighting::kArea);

/// <P1(sin lat)>_cap = sin lat_s · F_1(H)  (area: sin lat_s (1 + H)/2).
double cap_average_p1(double sin_lat_s, double H, CapWeighting weighting = CapWeighting::kArea);
/// <P2(sin lat)>_cap = P2(sin lat_s) · F_2(H)  (area: P2(sin lat_s) H(1 + H)/2).
double cap_average_p2(double sin_lat_s, double H, CapWeighting weighting = CapWeighting::kArea);
/// <P_n(sin lat)>_cap = P_n(sin lat_s) · F_n(H).
double cap_average_pn(int n, double sin_lat_s, double H, CapWeighting weighting = CapWeighting::kArea);
/// <Σ x_n P_n(sin lat)>_cap = Σ x_n P_n(sin lat_s) F_n(H).
double cap_average_legendre_series(const std::vector<double>& coefficients, double sin_lat_s, double H,
                                   CapWeighting weighting = CapWeighting::kArea);

/// <M_IR>_cap [W/m²] of Knocke's emissivity (model.md §6):
/// (E_sun/4)[e0 + e1(t) sin lat_s F_1(H) + e2 P2(sin lat_s) F_2(H)].
double knocke_cap_infrared_wpm2(const KnockeCoefficients& k, double sin_lat_s, double H, double t_utc_s,
                                double e_sun_wpm2, bool seasonal = true, CapWeighting weighting = CapWeighting::kArea);

/// C(Ψ, H) = <max(0, cos ζ)>_cap, the cap average of the clipped solar-zenith cosine
/// (model.md §6), Ψ ∈ [0, π] [rad], H ∈ (0, 1).
///  - kArea: the closed form of §6, three branches: fully lit (Ψ ≤ π/2 − γm) cos Ψ (1 + H)/2;
///    dark (Ψ ≥ π/2 + γm) 0; partial [π cΨ³·[Ψ < π/2] + Φs − Φ(H)] / [2π(1 − H)].
///  - kSolidAngle: fully lit cos Ψ · F_1(H) and dark 0 in closed form; partial: the azimuth
///    integral in closed form, (1/2π)∫max(0, A + B cos ψ)dψ = [A acos(−A/B) + √(B² − A²)]/π,
///    and 32-point Gauss–Legendre in the central angle, with x = sin Ψ − (sin Ψ − H)t² so the
///    (sin Ψ − x)^{3/2} terminator behaviour becomes polynomial (≈ 1e-13 relative).
double cap_sun_cosine_average(double psi_rad, double H, CapWeighting weighting = CapWeighting::kArea);
/// The same from cos Ψ and sin Ψ (a unit pair, sin Ψ ≥ 0): what planetary_flux() has at hand,
/// without the inverse and forward trigonometry of Ψ.
double cap_sun_cosine_average_cs(double cos_psi, double sin_psi, double H,
                                 CapWeighting weighting = CapWeighting::kArea);

/// Exact cap average <a(lat)·max(0, cos ζ)>_cap for a zonal albedo a = Σ x_n P_n(sin lat), by
/// 2-D quadrature (the option of model.md §6; the product <a>·C(Ψ, H) is off by up to ≈ 20 %
/// near the terminator). Radial: 32-point Gauss–Legendre per segment, split at the ring that
/// touches the terminator (cos γ = sin Ψ) with quadratic substitutions; azimuth: the lit arc
/// only, 16-point Gauss–Legendre (or the exact trapezoid rule on fully lit rings).
/// \param albedo_legendre x_0 … x_N (dimensionless)
/// \param r_hat           unit sail position
/// \param sun_hat         unit Earth → Sun direction
/// \param pole_hat        unit Earth rotation axis (latitude reference), same frame
double cap_albedo_cosine_average_exact(const std::vector<double>& albedo_legendre, const Eigen::Vector3d& r_hat,
                                       const Eigen::Vector3d& sun_hat, const Eigen::Vector3d& pole_hat, double H,
                                       CapWeighting weighting = CapWeighting::kArea);

/// Flux model variants.
enum class FluxModelKind {
  kKnocke,    ///< "knocke": Knocke (1988) zonal albedo and emissivity
  kConstant,  ///< "constant": the given albedo and infrared exitances, independent of geometry
  kMapZonal,  ///< "map-zonal": zonal Legendre fits of gridded OLR and albedo maps
};

/// "knocke" | "constant" | "map-zonal" (the [[forces]] `flux` names, for outputs).
const char* flux_model_kind_name(FluxModelKind kind);

/// How the albedo part averages a(lat)·max(0, cos ζ) over the cap.
enum class AlbedoCapIntegration {
  kProductOfAverages,  ///< <a>_cap · C(Ψ, H) (model.md §6 closed forms)
  kExactQuadrature,    ///< cap_albedo_cosine_average_exact
};

/// Settings of the planetary flux S = <M_IR>_cap + <M_alb>_cap (model.md §6).
struct FluxModel {
  FluxModelKind kind = FluxModelKind::kKnocke;
  bool albedo_enabled = true;    ///< reflected short-wave part
  bool infrared_enabled = true;  ///< emitted long-wave part
  CapWeighting weighting = CapWeighting::kArea;
  AlbedoCapIntegration albedo_integration = AlbedoCapIntegration::kProductOfAverages;
  /// E_sun: S_sun at 1 AU [W/m²] (paper 1367), optionally scaled by (1 AU/d)², d = |r_sun|.
  double solar_flux_1au_wpm2 = kSolarFlux1Au_wpm2;
  bool scale_sun_distance = false;
  // "knocke"
  KnockeCoefficients knocke;
  bool knocke_seasonal = true;  ///< false: annual mean (drop the c1, c2, k1, k2 terms)
  // "constant"
  double constant_albedo_wpm2 = 0.0;
  double constant_infrared_wpm2 = 0.0;
  // "map-zonal": fits of the OLR map (units W/m^2, used directly as exitance, never scaled
  // with the Sun distance) and of the albedo map (dimensionless, multiplies E_sun).
  std::shared_ptr<const ZonalFitSeries> zonal_olr;
  std::shared_ptr<const ZonalFitSeries> zonal_albedo;
  TimeInterpolation zonal_time_interpolation = TimeInterpolation::kLinear;
};

/// Throws std::invalid_argument for an unusable model (non-positive or non-finite solar flux,
/// negative or non-finite constants, a missing or mislabelled zonal fit for an enabled part).
void validate_flux_model(const FluxModel& model);

/// The two parts of the planetary exitance S [W/m²] to use over the visible cap.
struct FluxSplit {
  double albedo_wpm2 = 0.0;
  double infrared_wpm2 = 0.0;
  double total_wpm2() const { return albedo_wpm2 + infrared_wpm2; }
};

/// Planetary flux S for the cap seen from r (model.md §6). The zonal models need only the
/// latitude of the sub-sail point relative to the equator: sin lat_s = r̂·ẑ_pole with ẑ_pole the
/// GCRF z axis, or, when rot_itrf_from_gcrf is given, the Earth-fixed pole of date
/// (its third row). No Earth rotation angle is needed. Not multiplied by the shadow factor.
/// \param r_gcrf_m     sail position [m], |r| > R (else std::invalid_argument)
/// \param r_sun_gcrf_m Earth → Sun vector [m]
/// \param t_utc_s      UTC seconds since 2000-01-01T12:00:00 UTC (seasonal terms, months)
FluxSplit planetary_flux(const FluxModel& model, const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                         double t_utc_s, const Eigen::Matrix3d* rot_itrf_from_gcrf = nullptr);

}  // namespace sailforce::earth
