// Knocke zonal model and the planetary flux provider (model.md §6).
#include <sailforce/earth/knocke.hpp>

#include "cap_quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

using namespace sailforce;
using namespace sailforce::earth;
using earth_test::cap_means;

constexpr double kDeg = kPi / 180.0;
constexpr double kAltitude_m = 715e3;
// 1981-12-22 00:00 UTC = JD 2444960.5, in UTC seconds since J2000 (JD 2451545.0).
constexpr double kKnockeEpoch_s = (2444960.5 - 2451545.0) * 86400.0;
// 2023-02-01T00:00 UTC: 23 years after 2000-01-01 (6 leap years: 2000 … 2020) = 8401 d, + 31 d
// of January, − 0.5 d because J2000 is at noon.
constexpr double kFeb1st2023_s = (8401.0 + 31.0 - 0.5) * 86400.0;

Eigen::Vector3d sail_at(double lat_deg, double lon_deg) {
  const double r = kEarthRadius_m + kAltitude_m;
  return r * Eigen::Vector3d(std::cos(lat_deg * kDeg) * std::cos(lon_deg * kDeg),
                             std::cos(lat_deg * kDeg) * std::sin(lon_deg * kDeg), std::sin(lat_deg * kDeg));
}

Eigen::Vector3d sun_at(double dec_deg, double ra_deg) {
  return kAstronomicalUnit_m * Eigen::Vector3d(std::cos(dec_deg * kDeg) * std::cos(ra_deg * kDeg),
                                               std::cos(dec_deg * kDeg) * std::sin(ra_deg * kDeg),
                                               std::sin(dec_deg * kDeg));
}

TEST(Knocke, ValuesAtTheEpochAreThoseQuotedInModelMd) {
  const KnockeCoefficients k;
  // At the epoch cos ωΔt = 1: a1 = c1 = 0.10, e1 = k1 = −0.07. P2(0) = −1/2, P2(±1) = 1.
  EXPECT_NEAR(knocke_albedo(k, 0.0, kKnockeEpoch_s), 0.34 - 0.145, 1e-12);            // 0.195
  EXPECT_NEAR(knocke_albedo(k, kPi / 2, kKnockeEpoch_s), 0.34 + 0.10 + 0.29, 1e-12);  // 0.73
  EXPECT_NEAR(knocke_albedo(k, -kPi / 2, kKnockeEpoch_s), 0.34 - 0.10 + 0.29, 1e-12);
  EXPECT_NEAR(knocke_emissivity(k, 0.0, kKnockeEpoch_s), 0.68 + 0.09, 1e-12);
  // IR exitance e E_sun/4 with E_sun = 1367: ≈ 263 at the equator, ≈ 171 mean at the poles.
  EXPECT_NEAR(knocke_emissivity(k, 0.0, kKnockeEpoch_s) * 1367.0 / 4, 263.15, 0.005);
  const double poles =
      0.5 * (knocke_emissivity(k, kPi / 2, kKnockeEpoch_s) + knocke_emissivity(k, -kPi / 2, kKnockeEpoch_s));
  EXPECT_NEAR(poles * 1367.0 / 4, 170.9, 0.05);
  // North (boreal winter) has the higher albedo and the lower emissivity in December.
  EXPECT_GT(knocke_albedo(k, 1.0, kKnockeEpoch_s), knocke_albedo(k, -1.0, kKnockeEpoch_s));
  EXPECT_LT(knocke_emissivity(k, 1.0, kKnockeEpoch_s), knocke_emissivity(k, -1.0, kKnockeEpoch_s));
}

TEST(Knocke, SeasonalTermsFollowTheEpochAndPeriod) {
  const KnockeCoefficients k;
  const double year_s = 365.25 * 86400.0;
  EXPECT_NEAR(knocke_albedo_legendre(k, kKnockeEpoch_s)[1], 0.10, 1e-12);
  EXPECT_NEAR(knocke_albedo_legendre(k, kKnockeEpoch_s + year_s / 4)[1], 0.0, 1e-12);
  EXPECT_NEAR(knocke_albedo_legendre(k, kKnockeEpoch_s + year_s / 2)[1], -0.10, 1e-12);
  EXPECT_NEAR(knocke_emissivity_legendre(k, kKnockeEpoch_s + year_s / 2)[1], 0.07, 1e-12);
  EXPECT_NEAR(knocke_albedo_legendre(k, kKnockeEpoch_s + 40 * year_s)[1], 0.10, 1e-9);
  // Annual mean: the P1 term is c0 = 0 at any date.
  EXPECT_EQ(knocke_albedo_legendre(k, kKnockeEpoch_s, false)[1], 0.0);
  EXPECT_EQ(knocke_emissivity_legendre(k, 1e8, false)[1], 0.0);
}

TEST(PlanetaryFlux, ConstantModelReturnsTheGivenExitancesAndParts) {
  FluxModel m;
  m.kind = FluxModelKind::kConstant;
  m.constant_albedo_wpm2 = 120.0;
  m.constant_infrared_wpm2 = 230.0;
  FluxSplit f = planetary_flux(m, sail_at(10, 0), sun_at(0, 180), 0.0);
  EXPECT_EQ(f.albedo_wpm2, 120.0);
  EXPECT_EQ(f.infrared_wpm2, 230.0);
  EXPECT_EQ(f.total_wpm2(), 350.0);
  m.albedo_enabled = false;
  f = planetary_flux(m, sail_at(10, 0), sun_at(0, 0), 0.0);
  EXPECT_EQ(f.albedo_wpm2, 0.0);
  EXPECT_EQ(f.infrared_wpm2, 230.0);
}

class KnockeFlux : public ::testing::TestWithParam<CapWeighting> {};

TEST_P(KnockeFlux, InfraredAndAlbedoMatchCapQuadratureOfTheZonalFields) {
  const CapWeighting w = GetParam();
  const bool solid = w == CapWeighting::kSolidAngle;
  const KnockeCoefficients k;
  const double t = kKnockeEpoch_s + 100 * 86400.0;
  const Eigen::Vector3d r = sail_at(48.0, 30.0);
  const Eigen::Vector3d sun = sun_at(-15.0, 95.0);  // Ψ near the terminator
  const Eigen::Vector3d sun_hat = sun.normalized();
  const double H = kEarthRadius_m / r.norm();
  FluxModel m;
  m.weighting = w;
  const auto e_field = [&](const Eigen::Vector3d& P) { return knocke_emissivity(k, std::asin(P.z()), t) * 1367.0 / 4; };
  const auto a_field = [&](const Eigen::Vector3d& P) { return knocke_albedo(k, std::asin(P.z()), t); };
  const auto ir_q = cap_means(r.normalized(), H, e_field);
  const auto a_q = cap_means(r.normalized(), H, a_field);
  const auto c_q =
      cap_means(r.normalized(), H, [&](const Eigen::Vector3d& P) { return std::max(0.0, P.dot(sun_hat)); });
  const auto ac_q = cap_means(
      r.normalized(), H, [&](const Eigen::Vector3d& P) { return a_field(P) * std::max(0.0, P.dot(sun_hat)) * 1367.0; });
  const FluxSplit product = planetary_flux(m, r, sun, t);
  EXPECT_NEAR(product.infrared_wpm2, solid ? ir_q.solid_angle : ir_q.area, 1e-3);
  const double product_q = 1367.0 * (solid ? a_q.solid_angle * c_q.solid_angle : a_q.area * c_q.area);
  EXPECT_NEAR(product.albedo_wpm2, product_q, 1e-3);
  m.albedo_integration = AlbedoCapIntegration::kExactQuadrature;
  const FluxSplit exact = planetary_flux(m, r, sun, t);
  EXPECT_NEAR(exact.albedo_wpm2, solid ? ac_q.solid_angle : ac_q.area, 1e-3);
  EXPECT_EQ(exact.infrared_wpm2, product.infrared_wpm2);
}

INSTANTIATE_TEST_SUITE_P(Weights, KnockeFlux, ::testing::Values(CapWeighting::kArea, CapWeighting::kSolidAngle));

TEST(PlanetaryFlux, AlbedoVanishesWhenTheCapIsDarkButInfraredRemains) {
  FluxModel m;
  const FluxSplit f = planetary_flux(m, sail_at(0, 0), sun_at(0, 180), 0.0);  // Ψ = 180°
  EXPECT_EQ(f.albedo_wpm2, 0.0);
  EXPECT_GT(f.infrared_wpm2, 200.0);
  m.infrared_enabled = false;
  EXPECT_EQ(planetary_flux(m, sail_at(0, 0), sun_at(0, 0), 0.0).infrared_wpm2, 0.0);
}

TEST(PlanetaryFlux, SunDistanceScalingMultipliesBothKnockeParts) {
  FluxModel m;
  const Eigen::Vector3d r = sail_at(20, 0);
  const Eigen::Vector3d sun = 0.983 * sun_at(5, 10);
  const FluxSplit plain = planetary_flux(m, r, sun, 0.0);
  m.scale_sun_distance = true;
  const FluxSplit scaled = planetary_flux(m, r, sun, 0.0);
  const double factor = 1.0 / (0.983 * 0.983);
  EXPECT_NEAR(scaled.albedo_wpm2, plain.albedo_wpm2 * factor, 1e-9 * plain.albedo_wpm2);
  EXPECT_NEAR(scaled.infrared_wpm2, plain.infrared_wpm2 * factor, 1e-9 * plain.infrared_wpm2);
}

TEST(PlanetaryFlux, EarthFixedPoleOptionEqualsRotatingTheGeometry) {
  // With the pole of rot_itrf_from_gcrf, the flux at (r, sun) is the GCRF-pole flux at (R r, R sun).
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d r = sail_at(40, 25), sun = sun_at(-10, 70);
  for (auto integ : {AlbedoCapIntegration::kProductOfAverages, AlbedoCapIntegration::kExactQuadrature}) {
    FluxModel m;
    m.albedo_integration = integ;
    const FluxSplit a = planetary_flux(m, r, sun, 1e7, &R);
    const FluxSplit b = planetary_flux(m, R * r, R * sun, 1e7);
    EXPECT_NEAR(a.albedo_wpm2, b.albedo_wpm2, 1e-9);
    EXPECT_NEAR(a.infrared_wpm2, b.infrared_wpm2, 1e-9);
    EXPECT_GT(std::abs(a.infrared_wpm2 - planetary_flux(m, r, sun, 1e7).infrared_wpm2), 0.1);
  }
}

TEST(PlanetaryFlux, MapZonalUsesTheFitsBlendedBetweenMonths) {
  // OLR fit 240 W/m² every month except February (300); albedo fit 0.3 + 0.1 P1.
  std::vector<std::vector<double>> olr(12, {240.0, 0.0, 0.0}), alb(12, {0.3, 0.1, 0.0});
  olr[1] = {300.0, 0.0, 0.0};
  FluxModel m;
  m.kind = FluxModelKind::kMapZonal;
  m.zonal_olr = std::make_shared<ZonalFitSeries>("olr", "W/m^2", 2, olr);
  m.zonal_albedo = std::make_shared<ZonalFitSeries>("albedo", "1", 2, alb);
  validate_flux_model(m);
  const Eigen::Vector3d r = sail_at(35, 0), sun = sun_at(10, 20);
  // 1 February 00:00: 15.5 d after the centre of January, whose centre is 29.625 d before
  // February's (mean-year lengths 31 and 28.25 d).
  const FluxSplit f = planetary_flux(m, r, sun, kFeb1st2023_s);
  EXPECT_NEAR(f.infrared_wpm2, 240.0 + 60.0 * 15.5 / 29.625, 1e-9);
  m.zonal_time_interpolation = TimeInterpolation::kNearest;
  EXPECT_NEAR(planetary_flux(m, r, sun, kFeb1st2023_s).infrared_wpm2, 300.0, 1e-9);
  // Albedo: E_sun <a> C with <0.3 + 0.1 P1> = 0.3 + 0.1 sin lat_s (1 + H)/2 (by quadrature).
  const double H = kEarthRadius_m / r.norm();
  const Eigen::Vector3d sun_hat = sun.normalized();
  const auto aq = cap_means(r.normalized(), H, [](const Eigen::Vector3d& P) { return 0.3 + 0.1 * P.z(); });
  const auto cq = cap_means(r.normalized(), H, [&](const Eigen::Vector3d& P) { return std::max(0.0, P.dot(sun_hat)); });
  EXPECT_NEAR(f.albedo_wpm2, 1367.0 * aq.area * cq.area, 2e-3);
}

TEST(PlanetaryFlux, BadModelsAndPositionsAreRefused) {
  FluxModel m;
  m.kind = FluxModelKind::kMapZonal;
  EXPECT_THROW(validate_flux_model(m), std::invalid_argument);
  EXPECT_THROW(planetary_flux(m, sail_at(0, 0), sun_at(0, 0), 0.0), std::invalid_argument);
  m.zonal_olr = std::make_shared<ZonalFitSeries>("olr", "1", 0, std::vector<std::vector<double>>{{1.0}});
  m.albedo_enabled = false;
  EXPECT_THROW(validate_flux_model(m), std::invalid_argument);  // OLR fit not in W/m^2
  FluxModel k;
  EXPECT_THROW(planetary_flux(k, Eigen::Vector3d(6.0e6, 0, 0), sun_at(0, 0), 0.0), std::invalid_argument);
  k.solar_flux_1au_wpm2 = -1;
  EXPECT_THROW(validate_flux_model(k), std::invalid_argument);
  EXPECT_STREQ(flux_model_kind_name(FluxModelKind::kKnocke), "knocke");
}

}  // namespace
