// Conical shadow (model.md §8) at hand-computed points, hard vs fractional factors, and the
// agreement of the Ortiz Longo & Rickman cones with the Montenbruck & Gill disk test.
//
// Geometry used throughout: Sun on +x at d = 1 AU = 1.495978707e11 m, R = 6.3781363e6 m,
// R_S = 6.957e8 m, sail in the x–y plane at x = −ξ (behind the Earth), y = η (off-axis).
//
// Hand derivation of the cones at ξ = 7093.1363 km (the paper's orbit radius):
//   penumbra apex between Earth and Sun: R/x_p = R_S/(d − x_p) → x_p = R d/(R_S + R)
//     = 6378.1363 · 149597870.7 / 702078.1363 km = 1 359 044.756 km;
//     sin χ_p = R/x_p = 4.693102e-3, tan χ_p = 4.693154e-3;
//     w_p = (x_p + ξ) tan χ_p = 1 366 137.892 km · 4.693154e-3 = 6411.496 km.
//   umbra apex behind the Earth: x_u = R d/(R_S − R) = 1 384 194.612 km;
//     sin χ_u = 4.607832e-3, tan χ_u = 4.607881e-3;
//     w_u = (x_u − ξ) tan χ_u = 1 377 101.475 km · 4.607881e-3 = 6345.520 km.
//   Small-angle check: w_p ≈ R + ξ (R_S + R)/d = 6378.136 + 33.289 = 6411.425 km and
//   w_u ≈ R − ξ (R_S − R)/d = 6378.136 − 32.684 = 6345.452 km (the 0.07 km differences are
//   R(sec χ − 1) ≈ R χ²/2 = 0.070 km and 0.068 km): the penumbra band is ≈ 66 km wide.
// Apparent radii there: a = asin(R_S/|s − r|) ≈ R_S/(d + ξ) = 4.6503e-3 rad (0.2664°),
// b = asin(R/|r|) with |r| = √(ξ² + η²).

#include <sailforce/constants.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

namespace rad = sailforce::radiation;
using Eigen::Vector3d;
using rad::ShadowState;
using sailforce::kAstronomicalUnit_m;
using sailforce::kEarthRadius_m;
using sailforce::kSunRadius_m;

const Vector3d kSun(kAstronomicalUnit_m, 0, 0);
constexpr double kXi = 7093.1363e3;
constexpr double kWp = 6411.4957e3;  // hand value above, ±0.1 m
constexpr double kWu = 6345.5197e3;

Vector3d behind(double xi, double eta) { return Vector3d(-xi, eta, 0); }

TEST(Shadow, PointsAboveTheTerminatorPlaneAreSunlit) {
  // Over the pole, r·ŝ = 0: sunlit by the proj ≥ 0 rule; M&G: c = angle(−r, s − r) ≈ 90° +
  // ξ/d, b = asin(6378.1/7093.1) = 64.05°, a = 0.27°, so a + b < c and ν = 1.
  const Vector3d r(0, 0, kXi);
  EXPECT_EQ(rad::conical_shadow_state(r, kSun), ShadowState::kSunlit);
  EXPECT_EQ(rad::fractional_shadow_factor(r, kSun), 1.0);
  // g = c − a − b ≈ 90.0° − 64.05° − 0.27° = 25.68° = 0.4482 rad.
  EXPECT_NEAR(rad::shadow_event_function(r, kSun), 0.4482, 1e-4);
  // Day side.
  EXPECT_EQ(rad::conical_shadow_state(Vector3d(kXi, 0, 0), kSun), ShadowState::kSunlit);
}

TEST(Shadow, PointOnTheAntiSunAxisIsInUmbra) {
  // η = 0 < w_u: umbra. M&G: c = 0 < b − a, ν = 0; g = −(a + b) = −(0.004650 + 1.117934) rad.
  const Vector3d r = behind(kXi, 0);
  EXPECT_EQ(rad::conical_shadow_state(r, kSun), ShadowState::kUmbra);
  EXPECT_EQ(rad::fractional_shadow_factor(r, kSun), 0.0);
  EXPECT_NEAR(rad::shadow_event_function(r, kSun), -1.122584, 1e-6);
}

TEST(Shadow, HandComputedConeRadiiSeparateTheThreeZones) {
  const double m = 1e3;  // 1 km margin, ≫ the 0.1 m uncertainty of the hand values
  EXPECT_EQ(rad::conical_shadow_state(behind(kXi, kWp + m), kSun), ShadowState::kSunlit);
  EXPECT_EQ(rad::conical_shadow_state(behind(kXi, kWp - m), kSun), ShadowState::kPenumbra);
  EXPECT_EQ(rad::conical_shadow_state(behind(kXi, kWu + m), kSun), ShadowState::kPenumbra);
  EXPECT_EQ(rad::conical_shadow_state(behind(kXi, kWu - m), kSun), ShadowState::kUmbra);
  // Same zones from the fractional factor.
  EXPECT_EQ(rad::fractional_shadow_factor(behind(kXi, kWp + m), kSun), 1.0);
  EXPECT_GT(rad::fractional_shadow_factor(behind(kXi, kWp - m), kSun), 0.9);
  EXPECT_LT(rad::fractional_shadow_factor(behind(kXi, kWp - m), kSun), 1.0);
  EXPECT_GT(rad::fractional_shadow_factor(behind(kXi, kWu + m), kSun), 0.0);
  EXPECT_LT(rad::fractional_shadow_factor(behind(kXi, kWu + m), kSun), 0.1);
  EXPECT_EQ(rad::fractional_shadow_factor(behind(kXi, kWu - m), kSun), 0.0);
}

TEST(Shadow, MidPenumbraSeesAboutHalfTheSun) {
  // Half-way across the band the Earth's limb passes close to the solar-disk centre: ν ≈ 1/2
  // (the limb curvature, b ≈ 42° ≫ a, shifts it by only ~ a/b ≈ 0.6 %).
  const Vector3d r = behind(kXi, 0.5 * (kWp + kWu));
  EXPECT_EQ(rad::conical_shadow_state(r, kSun), ShadowState::kPenumbra);
  EXPECT_EQ(rad::hard_shadow_factor(rad::conical_shadow_state(r, kSun)), 0.0);
  EXPECT_NEAR(rad::fractional_shadow_factor(r, kSun), 0.5, 0.01);
  EXPECT_LT(rad::shadow_event_function(r, kSun), 0.0);
}

TEST(Shadow, BeyondTheUmbraApexTheEarthTransitsTheSun) {
  // ξ = 2e9 m > x_u = 1.384e9 m on the axis: the Earth's disk (b = asin(R/ξ) = 3.18907e-3) lies
  // inside the Sun's (a = asin(R_S/(d + ξ)) = 4.58913e-3): annular, ν = 1 − b²/a² = 0.51709.
  // The cone geometry calls it penumbra (w_u < 0).
  const Vector3d r = behind(2e9, 0);
  const double b = std::asin(kEarthRadius_m / 2e9);
  const double a = std::asin(kSunRadius_m / (kAstronomicalUnit_m + 2e9));
  EXPECT_NEAR(rad::fractional_shadow_factor(r, kSun), 1 - b * b / (a * a), 1e-12);
  EXPECT_NEAR(rad::fractional_shadow_factor(r, kSun), 0.51709, 1e-5);
  EXPECT_EQ(rad::conical_shadow_state(r, kSun), ShadowState::kPenumbra);
}

TEST(Shadow, OrtizConeAndMontenbruckGillBoundaryCoincide) {
  // Points constructed on the penumbra cone by similar triangles (apex at x_p on the Sun side,
  // half-angle χ_p, sin χ_p = R/x_p): there a + b = c, so the event function vanishes, and 1 cm
  // either side the cone test and the sign of g agree. Along several ξ and directions.
  const double d = kAstronomicalUnit_m;
  const double x_p = kEarthRadius_m * d / (kSunRadius_m + kEarthRadius_m);
  const double tan_p = kEarthRadius_m / std::sqrt(x_p * x_p - kEarthRadius_m * kEarthRadius_m);
  for (double xi : {1e5, 1e6, 7093.1363e3, 4.2e7, 3.84e8, 1.3e9}) {
    for (double ang : {0.0, 1.0, 2.5, 4.0}) {
      const double w = (x_p + xi) * tan_p;
      const Vector3d off(0, std::cos(ang), std::sin(ang));
      const Vector3d on = Vector3d(-xi, 0, 0) + w * off;
      EXPECT_NEAR(rad::shadow_event_function(on, kSun), 0.0, 1e-14) << xi;
      const Vector3d out = on + 0.01 * off, in = on - 0.01 * off;
      EXPECT_EQ(rad::conical_shadow_state(out, kSun), ShadowState::kSunlit) << xi;
      EXPECT_GT(rad::shadow_event_function(out, kSun), 0.0) << xi;
      EXPECT_EQ(rad::conical_shadow_state(in, kSun), ShadowState::kPenumbra) << xi;
      EXPECT_LT(rad::shadow_event_function(in, kSun), 0.0) << xi;
      // The disk-overlap area of ν grows like (depth)^{3/2} and its formula cancels terms of
      // size b², so ν resolves the boundary only to ~1e-5 |r| (1 cm gives 1 − ν ≈ 1e-13).
      const double m = 1e-5 * on.norm();
      EXPECT_EQ(rad::fractional_shadow_factor(on + m * off, kSun), 1.0) << xi;
      EXPECT_LT(rad::fractional_shadow_factor(on - m * off, kSun), 1.0) << xi;
    }
  }
}

TEST(Shadow, HardAndFractionalFactorsAgreeAwayFromBoundaries) {
  // Random sails from 100 km to 400 000 km altitude, random Sun directions. Skips points within
  // 1e-9 rad of a boundary (rounding).
  std::mt19937_64 rng(99);
  std::normal_distribution<double> g;
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 200000; ++i) {
    const Vector3d sun = kAstronomicalUnit_m * Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Vector3d dir = Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double alt = std::pow(10.0, std::uniform_real_distribution<double>(5, 8.6)(rng));
    // Bias half of the samples into the shadow cylinder.
    Vector3d r = (kEarthRadius_m + alt) * dir;
    if (i % 2) {
      const Vector3d u = -sun.normalized();
      const Vector3d p = (dir - dir.dot(u) * u).normalized();
      r = (kEarthRadius_m + alt) * u + std::uniform_real_distribution<double>(0, 1.1)(rng) * kEarthRadius_m * p;
    }
    const ShadowState st = rad::conical_shadow_state(r, sun);
    const double nu = rad::fractional_shadow_factor(r, sun);
    const double ev = rad::shadow_event_function(r, sun);
    if (std::abs(ev) < 1e-9) continue;
    ++counts[static_cast<int>(st)];
    EXPECT_EQ(rad::hard_shadow_factor(st) == 1.0, nu == 1.0) << r.transpose();
    EXPECT_EQ(ev > 0, st == ShadowState::kSunlit) << r.transpose();
    if (st == ShadowState::kPenumbra) {
      EXPECT_LT(nu, 1.0);
    }
    if (st == ShadowState::kUmbra) {
      EXPECT_LE(nu, 1e-6);
    }
  }
  EXPECT_GT(counts[0], 1000);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 1000);
}

TEST(Shadow, EventFunctionIsContinuousAcrossEntry) {
  // Along a circular 715 km orbit in the ecliptic, g changes sign once at entry and once at exit,
  // with no jumps larger than its local slope × step.
  const double r0 = kEarthRadius_m + 715e3;
  int sign_changes = 0;
  double prev = rad::shadow_event_function(Vector3d(r0, 0, 0), kSun);
  const int n = 20000;
  for (int i = 1; i <= n; ++i) {
    const double u = 2 * M_PI * i / n;
    const double gval = rad::shadow_event_function(Vector3d(r0 * std::cos(u), r0 * std::sin(u), 0), kSun);
    EXPECT_LT(std::abs(gval - prev), 2.5 * 2 * M_PI / n);  // |dg/du| ≤ 1 + db/du… ≤ 2.5
    if ((gval > 0) != (prev > 0)) ++sign_changes;
    prev = gval;
  }
  EXPECT_EQ(sign_changes, 2);
}

}  // namespace

// conical_shadow_sample(), in both forms, is the exact pair (fractional_shadow_factor(), event > 0) bit for bit:
// random sails from 200 km to GEO, with extra samples crowded around both cones.
// The sample and both event functions at once (the eclipse search) equal the single functions.
TEST(Shadow, SampleEqualsTheExactFunctions) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int fast_lit = 0, fast_umbra = 0, near_cone = 0;
  for (int i = 0; i < 200000; ++i) {
    const double radius = kEarthRadius_m + 2e5 + (i % 4 == 0 ? 3.6e7 : 2e6) * (0.5 + 0.5 * u(rng));
    Vector3d r;
    if (i % 2 == 0) {
      r = Vector3d(u(rng), u(rng), u(rng)).normalized() * radius;
    } else {  // behind the Earth, η within ±2 % of either cone radius
      const double w = (i % 4 == 1 ? kWp : kWu) * (1.0 + 0.02 * u(rng));
      const double xi = std::sqrt(std::max(radius * radius - w * w, 1.0));
      r = Vector3d(-xi, w * std::cos(3.0 * u(rng)), w * std::sin(3.0 * u(rng)));
      ++near_cone;
    }
    const rad::ShadowSample s = rad::conical_shadow_sample(r, kSun);
    ASSERT_EQ(s.sun_fraction, rad::fractional_shadow_factor(r, kSun)) << r.transpose();
    ASSERT_EQ(s.sunlit, rad::shadow_event_function(r, kSun) > 0.0) << r.transpose();
    // The form given r − r_sun and its length (the right-hand side's, from ŝ): the same pair.
    const Vector3d sun_to_sail = r - kSun;
    const rad::ShadowSample given = rad::conical_shadow_sample(r, kSun, sun_to_sail, sun_to_sail.norm());
    ASSERT_EQ(given.sun_fraction, rad::fractional_shadow_factor(r, kSun)) << r.transpose();
    ASSERT_EQ(given.sunlit, rad::shadow_event_function(r, kSun) > 0.0) << r.transpose();
    const rad::ShadowEventValues g = rad::shadow_event_values(r, kSun);
    ASSERT_EQ(g.penumbra, rad::shadow_event_function(r, kSun)) << r.transpose();
    ASSERT_EQ(g.umbra, rad::umbra_event_function(r, kSun)) << r.transpose();
    fast_lit += s.sunlit && s.sun_fraction == 1.0;
    fast_umbra += s.sun_fraction == 0.0;
  }
  EXPECT_GT(fast_lit, 1000);
  EXPECT_GT(fast_umbra, 1000);
  EXPECT_GT(near_cone, 1000);
}
