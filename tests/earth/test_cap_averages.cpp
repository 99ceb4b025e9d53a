// Cap averages of model.md §6 against brute-force 2-D quadrature over the cap (cap_quadrature.hpp).
#include <sailforce/earth/knocke.hpp>

#include "cap_quadrature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace {

using namespace sailforce;
using namespace sailforce::earth;
using earth_test::cap_means;

constexpr double kDeg = kPi / 180.0;
const double kH715 = 6378.1363 / (6378.1363 + 715.0);

// Legendre P_n by the explicit polynomials (independent of the library's recurrence).
double p_explicit(int n, double x) {
  switch (n) {
    case 0:
      return 1;
    case 1:
      return x;
    case 2:
      return (3 * x * x - 1) / 2;
    case 3:
      return (5 * x * x * x - 3 * x) / 2;
    case 4:
      return (35 * std::pow(x, 4) - 30 * x * x + 3) / 8;
    case 5:
      return (63 * std::pow(x, 5) - 70 * std::pow(x, 3) + 15 * x) / 8;
    case 6:
      return (231 * std::pow(x, 6) - 315 * std::pow(x, 4) + 105 * x * x - 5) / 16;
  }
  return NAN;
}

Eigen::Vector3d unit_from_lat_lon(double lat_deg, double lon_deg) {
  return {std::cos(lat_deg * kDeg) * std::cos(lon_deg * kDeg), std::cos(lat_deg * kDeg) * std::sin(lon_deg * kDeg),
          std::sin(lat_deg * kDeg)};
}

TEST(CapAverages, AnchorValuesAt715KmFromModelMd) {
  // model.md §6 anchors (6 decimals, so ±5e-7).
  EXPECT_NEAR(cap_legendre_factor(1, kH715), 0.949599, 5e-7);
  EXPECT_NEAR(cap_legendre_factor(2, kH715), 0.853878, 5e-7);
  EXPECT_NEAR(cap_sun_cosine_average(90 * kDeg, kH715), 0.093827, 5e-7);
  EXPECT_NEAR(cap_sun_cosine_average(105 * kDeg, kH715), 0.012188, 5e-7);
  EXPECT_NEAR(cap_sun_cosine_average(115 * kDeg, kH715), 0.000029, 5e-7);
}

TEST(CapAverages, AreaFactorsAreTheClosedFormsOfModelMd) {
  // (1 + H)/2 and H(1 + H)/2 by hand at H = 0.5: 0.75 and 0.375.
  EXPECT_DOUBLE_EQ(cap_legendre_factor(1, 0.5), 0.75);
  EXPECT_DOUBLE_EQ(cap_legendre_factor(2, 0.5), 0.375);
  EXPECT_DOUBLE_EQ(cap_legendre_factor(0, 0.5, CapWeighting::kSolidAngle), 1.0);
  // General-n area formula, by hand for n = 3 at H = 0.5: (1/(1 − H))∫_H^1 P3 dx with
  // ∫ (5x³ − 3x)/2 dx = [5x⁴/8 − 3x²/4] from 0.5 to 1 = (5/8 − 3/4) − (5/128 − 3/16) = 3/128;
  // divided by 0.5: 3/64.
  EXPECT_NEAR(cap_legendre_factor(3, 0.5), 3.0 / 64.0, 1e-15);
}

TEST(CapAverages, SolidAngleFactorsHaveTheHemisphereAndGrazingLimits) {
  // H → 0: the cap is a hemisphere seen from afar, dΩ ∝ cos γ dA:
  // F_1 = ∫x² dx / ∫x dx = 2/3, F_2 = 2∫x P2(x) dx = 1/4 (x = cos γ ∈ [0, 1]).
  EXPECT_NEAR(cap_legendre_factor(1, 1e-6, CapWeighting::kSolidAngle), 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(cap_legendre_factor(2, 1e-6, CapWeighting::kSolidAngle), 0.25, 1e-6);
  // F_3 = 2∫x P3 dx = 2∫(5x⁴ − 3x²)/2 dx = 1 − 1 = 0.
  EXPECT_NEAR(cap_legendre_factor(3, 1e-6, CapWeighting::kSolidAngle), 0.0, 1e-5);
  // H → 1: the cap shrinks to the sub-sail point, every factor → 1.
  for (int n = 1; n <= 5; ++n) EXPECT_NEAR(cap_legendre_factor(n, 1 - 1e-9, CapWeighting::kSolidAngle), 1.0, 1e-6) << n;
}

class CapLegendre : public ::testing::TestWithParam<double> {};

TEST_P(CapLegendre, PnAveragesMatchQuadratureForBothWeights) {
  const double H = GetParam();
  const double lat_s = 37.0;
  const Eigen::Vector3d r_hat = unit_from_lat_lon(lat_s, 20.0);
  const Eigen::Vector3d pole = Eigen::Vector3d::UnitZ();
  for (int n = 0; n <= 6; ++n) {
    const auto q = cap_means(
        r_hat, H, [&](const Eigen::Vector3d& P) { return p_explicit(n, P.dot(pole)); }, 600, 600);
    const double s = std::sin(lat_s * kDeg);
    EXPECT_NEAR(cap_average_pn(n, s, H, CapWeighting::kArea), q.area, 2e-6) << "n = " << n;
    EXPECT_NEAR(cap_average_pn(n, s, H, CapWeighting::kSolidAngle), q.solid_angle, 2e-6) << "n = " << n;
    if (n == 1) {
      EXPECT_NEAR(cap_average_p1(s, H), q.area, 2e-6);
      EXPECT_NEAR(cap_average_p1(s, H, CapWeighting::kSolidAngle), q.solid_angle, 2e-6);
    }
    if (n == 2) {
      EXPECT_NEAR(cap_average_p2(s, H), q.area, 2e-6);
      EXPECT_NEAR(cap_average_p2(s, H, CapWeighting::kSolidAngle), q.solid_angle, 2e-6);
      // The quadrature's solid angle itself: Ω_cap = 2π(1 − √(1 − H²)) (model.md §2).
      EXPECT_NEAR(q.solid_angle_sr / (kTwoPi * (1 - std::sqrt(1 - H * H))), 1.0, 5e-5);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Heights, CapLegendre, ::testing::Values(0.3, 0.75, kH715, 0.98));

struct SunCase {
  double H;
  double psi_deg;
};

class SunCosine : public ::testing::TestWithParam<SunCase> {};

TEST_P(SunCosine, ClippedZenithCosineMatchesQuadratureInEveryBranch) {
  const auto [H, psi_deg] = GetParam();
  const Eigen::Vector3d r_hat = unit_from_lat_lon(-12.0, 75.0);
  // Sun direction at angle Ψ from r̂ (rotate r̂ about an axis ⊥ r̂).
  const Eigen::Vector3d axis = r_hat.unitOrthogonal();
  const Eigen::Vector3d sun = Eigen::AngleAxisd(psi_deg * kDeg, axis) * r_hat;
  const auto q = cap_means(r_hat, H, [&](const Eigen::Vector3d& P) { return std::max(0.0, P.dot(sun)); });
  EXPECT_NEAR(cap_sun_cosine_average(psi_deg * kDeg, H, CapWeighting::kArea), q.area, 2e-6);
  EXPECT_NEAR(cap_sun_cosine_average(psi_deg * kDeg, H, CapWeighting::kSolidAngle), q.solid_angle, 2e-6);
}

// For each H: fully lit (Ψ ≤ 90° − γm), partial, dark (Ψ ≥ 90° + γm). γm = 60°, 25.95°, 11.48°.
INSTANTIATE_TEST_SUITE_P(Branches, SunCosine,
                         ::testing::Values(SunCase{0.5, 0}, SunCase{0.5, 20}, SunCase{0.5, 45}, SunCase{0.5, 90},
                                           SunCase{0.5, 140}, SunCase{0.5, 151}, SunCase{0.5, 180}, SunCase{kH715, 0},
                                           SunCase{kH715, 10}, SunCase{kH715, 25}, SunCase{kH715, 30},
                                           SunCase{kH715, 60}, SunCase{kH715, 90}, SunCase{kH715, 105},
                                           SunCase{kH715, 115}, SunCase{kH715, 116}, SunCase{kH715, 170},
                                           SunCase{0.98, 70}, SunCase{0.98, 85}, SunCase{0.98, 95}, SunCase{0.98, 101},
                                           SunCase{0.98, 102}));

TEST(CapAverages, SunCosineIsContinuousAcrossBranchBoundaries) {
  for (double H : {0.5, kH715, 0.98}) {
    const double gm = std::acos(H);
    for (CapWeighting w : {CapWeighting::kArea, CapWeighting::kSolidAngle}) {
      const double lit_edge = 0.5 * kPi - gm, dark_edge = 0.5 * kPi + gm;
      EXPECT_NEAR(cap_sun_cosine_average(lit_edge - 1e-9, H, w), cap_sun_cosine_average(lit_edge + 1e-9, H, w), 1e-8);
      EXPECT_NEAR(cap_sun_cosine_average(dark_edge - 1e-9, H, w), 0.0, 1e-8);
      EXPECT_EQ(cap_sun_cosine_average(dark_edge + 1e-9, H, w), 0.0);
    }
  }
}

// The area-weighted partial branch evaluates model.md §6's φ(H) with two first-quadrant
// arctangents of root = √(sΨ² − H²). Reference: the printed three-function form in long double at
// the exact Ψ; the function gets (cos Ψ, sin Ψ) rounded and normalised as planetary_flux passes
// them. Over the whole partial range of Ψ (root → 0 at both ends) the two-arctangent form is
// within 2e-12 of the reference from 200 km up, where the printed form in double, whose asin and
// acos arguments reach ±1 there, is off by up to 2.5e-8 (715 km).
TEST(CapAverages, AreaPartialBranchMatchesTheExactForm) {
  const auto exact = [](long double psi, long double H) {
    const long double pi = 3.14159265358979323846264338327950288L;
    const long double cP = cosl(psi), sP = sinl(psi), acP = fabsl(cP);
    const long double root = sqrtl(std::max(0.0L, (sP - H) * (sP + H)));
    const long double phi = H * root + asinl(std::min(1.0L, H / sP)) +
                            cP * H * H * acosl(std::clamp(-H * cP / (sP * sqrtl(1.0L - H * H)), -1.0L, 1.0L)) -
                            acP * atan2l(H * acP, root);
    const long double phi_s = 0.5L * pi + (cP > 0 ? pi * cP * sP * sP : 0.0L) - acP * 0.5L * pi;
    const long double lit_core = cP > 0.0L ? pi * cP * cP * cP : 0.0L;
    return static_cast<double>((lit_core + phi_s - phi) / (2.0L * pi * (1.0L - H)));
  };
  for (const double H : {6378.1363 / (6378.1363 + 200.0), kH715, 0.5, 0.2}) {
    const double k = std::sqrt((1.0 - H) * (1.0 + H));
    double worst = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double psi = std::acos(k) + (std::acos(-k) - std::acos(k)) * i / 20000.0;
      const double c = std::cos(psi), s = std::sin(psi), n = std::sqrt(c * c + s * s);
      if (!(c / n < k && c / n > -k)) continue;
      worst =
          std::max(worst, std::abs(cap_sun_cosine_average_cs(c / n, s / n, H, CapWeighting::kArea) - exact(psi, H)));
    }
    EXPECT_LT(worst, 2e-12) << "H " << H;
  }
}

TEST(CapAverages, ExactQuadratureWithConstantAlbedoIsTheClosedFormC) {
  // Two independent routes to the same number: the 2-D Gauss quadrature with a ≡ 1 and the
  // closed form of §6.
  const Eigen::Vector3d pole = Eigen::Vector3d::UnitZ();
  for (double H : {0.4, kH715, 0.97}) {
    for (double psi_deg : {0.0, 15.0, 40.0, 80.0, 90.0, 100.0, 112.0, 160.0}) {
      const Eigen::Vector3d r_hat = unit_from_lat_lon(50.0, 10.0);
      const Eigen::Vector3d sun = Eigen::AngleAxisd(psi_deg * kDeg, r_hat.unitOrthogonal()) * r_hat;
      for (CapWeighting w : {CapWeighting::kArea, CapWeighting::kSolidAngle})
        EXPECT_NEAR(cap_albedo_cosine_average_exact({1.0}, r_hat, sun, pole, H, w),
                    cap_sun_cosine_average(psi_deg * kDeg, H, w), 1e-11)
            << "H " << H << " psi " << psi_deg;
    }
  }
}

struct AlbedoCase {
  double lat_s_deg;
  double sun_dec_deg;
  double sun_lon_deg;
};

class ExactAlbedo : public ::testing::TestWithParam<AlbedoCase> {};

TEST_P(ExactAlbedo, LatitudeDependentAlbedoMatchesQuadrature) {
  const auto [lat_s, dec, slon] = GetParam();
  const Eigen::Vector3d r_hat = unit_from_lat_lon(lat_s, 0.0);
  const Eigen::Vector3d sun = unit_from_lat_lon(dec, slon);
  const Eigen::Vector3d pole = Eigen::Vector3d::UnitZ();
  // Knocke-like albedo with a strong hemispheric term: 0.34 + 0.10 P1 + 0.29 P2.
  const std::vector<double> a = {0.34, 0.10, 0.29};
  const auto albedo = [&](double s) { return 0.34 + 0.10 * s + 0.29 * (3 * s * s - 1) / 2; };
  const auto q = cap_means(r_hat, kH715,
                           [&](const Eigen::Vector3d& P) { return albedo(P.dot(pole)) * std::max(0.0, P.dot(sun)); });
  EXPECT_NEAR(cap_albedo_cosine_average_exact(a, r_hat, sun, pole, kH715, CapWeighting::kArea), q.area, 2e-6);
  EXPECT_NEAR(cap_albedo_cosine_average_exact(a, r_hat, sun, pole, kH715, CapWeighting::kSolidAngle), q.solid_angle,
              2e-6);
}

// Sub-sail latitude, Sun declination and longitude (sail at longitude 0): lit, terminator
// (Ψ ≈ 90°), almost dark, Sun along r̂.
INSTANTIATE_TEST_SUITE_P(Geometries, ExactAlbedo,
                         ::testing::Values(AlbedoCase{0, 0, 0}, AlbedoCase{60, 23, 40}, AlbedoCase{70, -23, 90},
                                           AlbedoCase{-55, 10, 95}, AlbedoCase{80, 20, 180}, AlbedoCase{30, -5, 110},
                                           AlbedoCase{-89, -23, 60}));

TEST(CapAverages, BadHeightIsRefused) {
  EXPECT_THROW(cap_legendre_factor(1, 1.0), std::invalid_argument);
  EXPECT_THROW(cap_legendre_factor(1, 0.0), std::invalid_argument);
  EXPECT_THROW(cap_sun_cosine_average(1.0, 1.2), std::invalid_argument);
}

}  // namespace
