#pragma once
/// \file
/// Conical Earth shadow (model.md §8): the Ortiz Longo & Rickman cone geometry (NASA TP-3547),
/// the Montenbruck & Gill fractional shadow factor (Satellite Orbits §3.4.2) and a continuous
/// shadow event function for integrator event location.
///
/// All three take, in one inertial frame (GCRF for the plugins), the sail position r_gcrf_m and
/// the Earth → Sun vector r_sun_gcrf_m [m] (|r_sun| ≫ R_sun + R_earth), and the radii [m] with
/// sun_radius_m > earth_radius_m. The sail must be above the Earth's surface (|r| > R_earth).
///
/// Boundaries: the cone surfaces of (a) are exactly the loci a + b = c (penumbra cone) and
/// c = b − a (umbra cone) of (b) and (c) behind the circles where the cones touch the Earth, i.e.
/// for every sail more than ≈ 70 m above the surface. Within ≈ R χ²/2 ≈ 70 m of the surface near
/// the terminator plane (χ ≈ 4.7 mrad, the cone half-angles) the cone test of (a) — with its
/// "r·ŝ_sun ≥ 0 → sunlit" rule, as in TP-3547 — and the disk test of (b) can differ (e.g. 60 m up
/// and 1 m sunward of the terminator plane, (a) says sunlit, (b) a grazing partial eclipse).

#include <sailforce/constants.hpp>

#include <Eigen/Core>

namespace sailforce::radiation {

/// Illumination state from the cone geometry.
enum class ShadowState { kSunlit, kPenumbra, kUmbra };

/// Ortiz Longo & Rickman conical shadow (model.md §8):
///   proj = r·ŝ_sun; proj ≥ 0 → sunlit; ξ = −proj, η = |r × ŝ_sun|;
///   penumbra cone x_p = R d/(R_S + R), w_p = (x_p + ξ) tan χ_p, sin χ_p = R/x_p;
///   umbra cone    x_u = R d/(R_S − R), w_u = (x_u − ξ) tan χ_u, sin χ_u = R/x_u;
///   η > w_p → kSunlit, η < w_u → kUmbra, else kPenumbra (antumbra beyond the umbra apex counts as
///   penumbra). Points exactly on the penumbra cone (η = w_p) are kPenumbra.
ShadowState conical_shadow_state(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                 double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);

/// The paper's hard shadow factor ν ∈ {0, 1} (model.md §8): 0 in umbra and in penumbra.
inline double hard_shadow_factor(ShadowState state) { return state == ShadowState::kSunlit ? 1.0 : 0.0; }

/// Montenbruck & Gill fractional shadow factor ν ∈ [0, 1] (model.md §8): the visible fraction of
/// the solar disk, from the apparent radii a = asin(R_S/|r_sun − r|), b = asin(R/|r|) and their
/// separation c = angle(−r, r_sun − r), with the planar disk-overlap area in the partial case.
/// 1 for a + b ≤ c, 0 for c ≤ b − a, 1 − b²/a² (annular) for c ≤ a − b.
double fractional_shadow_factor(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);

/// Shadow event function g = c − (a + b) [rad] (symbols of fractional_shadow_factor()): smooth in r,
/// > 0 when fully sunlit, = 0 exactly on the outer (penumbra) cone a + b = c, < 0 in penumbra and
/// umbra. Its zeros are the shadow entry/exit events of the paper's hard switch (ν = 0 ⇔ g ≤ 0).
double shadow_event_function(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                             double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);

/// Umbra event function g_u = c − (b − a) [rad]: > 0 outside the umbra, = 0 on the inner (umbra)
/// cone c = b − a, < 0 in umbra. With shadow_event_function() it splits an eclipse into penumbra
/// entry (g: + → −), umbra entry (g_u: + → −), umbra exit and penumbra exit.
double umbra_event_function(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                            double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);
/// shadow_event_function() and umbra_event_function() at one state, bit for bit, from one set of
/// apparent disks (the eclipse search evaluates both at every point it tries).
struct ShadowEventValues {
  double penumbra = 0.0;  ///< g = c − (a + b)
  double umbra = 0.0;     ///< g_u = c − (b − a)
};
ShadowEventValues shadow_event_values(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                      double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);

/// Both shadow quantities the host puts in every evaluation context, from one geometry.
struct ShadowSample {
  double sun_fraction = 1.0;  ///< fractional_shadow_factor()
  bool sunlit = true;         ///< shadow_event_function() > 0
};

/// fractional_shadow_factor() and the sign of shadow_event_function() at once, equal to them bit
/// for bit (tested). Away from the cones it decides from cosines without inverse trigonometry
/// (c > a + b ⇔ cos c < cos(a + b) on [0, π]; the 1e-12 margin dwarfs the rounding of either
/// form), which covers the whole sunlit arc and the deep umbra; near the cones it calls the
/// exact functions' common code.
ShadowSample conical_shadow_sample(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                   double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);

/// The same sample, bit for bit, given the Sun → sail vector r − r_sun and its length, which a
/// caller that has computed ŝ already holds (the host's right-hand side).
ShadowSample conical_shadow_sample(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                                   const Eigen::Vector3d& sun_to_sail_m, double sun_distance_m,
                                   double earth_radius_m = kEarthRadius_m, double sun_radius_m = kSunRadius_m);

}  // namespace sailforce::radiation
