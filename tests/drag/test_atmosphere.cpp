// The drag plugin's atmospheres against values computed by hand from the published tables
// (Vallado 2013, Table 8-4; Montenbruck & Gill 2000, Table 3.8), typed into this file, and the
// geodetic height against ERFA's eraGc2gd. No expected value here comes from the code.
#include "atmosphere.hpp"

#include <sailforce/earth/geodesy.hpp>

#include <erfa.h>
#include <erfam.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace sailforce::drag;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Relative comparison: |x − ref| ≤ tol |ref|.
#define EXPECT_REL(x, ref, tol) EXPECT_NEAR((x), (ref), (tol)*std::abs(ref))

// ρ₀ exp(−(h − h₀)/H) with the row's numbers written out.
double layer(double h, double h0, double rho0, double scale) { return rho0 * std::exp(-(h - h0) / scale); }

TEST(ExponentialAtmosphere, MatchesTableEightFourInsideLayers) {
  // (h, h₀, ρ₀, H) of Table 8-4
  EXPECT_REL(exponential_density_kg_m3(0.0), 1.225, 1e-15);
  EXPECT_REL(exponential_density_kg_m3(12.5), 0.21839827533236258, 1e-12);      // 1.225 e^(−12.5/7.249)
  EXPECT_REL(exponential_density_kg_m3(165.0), 1.0634972035514863e-09, 1e-12);  // 150 km row
  EXPECT_REL(exponential_density_kg_m3(400.0), 3.725e-12, 1e-15);
  EXPECT_REL(exponential_density_kg_m3(715.0), 3.0515293641852814e-14, 1e-12);  // 3.614e-14 e^(−15/88.667)
  EXPECT_REL(exponential_density_kg_m3(715.0), layer(715.0, 700.0, 3.614e-14, 88.667), 1e-14);
  EXPECT_REL(exponential_density_kg_m3(1000.0), 3.019e-15, 1e-15);
}

TEST(ExponentialAtmosphere, LastRowContinuesAboveOneThousandKm) {
  // Table 8-4's last row is "> 1000 km": H = 268 km.
  EXPECT_REL(exponential_density_kg_m3(1200.0), 1.4314057366131264e-15, 1e-12);
  EXPECT_REL(exponential_density_kg_m3(1500.0), layer(1500.0, 1000.0, 3.019e-15, 268.0), 1e-14);
}

TEST(ExponentialAtmosphere, LayerBoundariesShowThePublishedSmallJumps) {
  // Just below a base the lower layer's exponential holds, at the base the new ρ₀. The table is
  // continuous to < 2e-4 except at 25 km (+0.136 %): checked against the rows by hand.
  const double below25 = exponential_density_kg_m3(25.0 - 1e-9);
  EXPECT_REL(below25, 0.038936985035224865, 1e-9);  // 1.225 e^(−25/7.249)
  EXPECT_REL(exponential_density_kg_m3(25.0), 3.899e-2, 1e-15);
  EXPECT_NEAR(3.899e-2 / below25 - 1.0, 1.3615580335e-3, 1e-8);
  const double below180 = exponential_density_kg_m3(180.0 - 1e-9);
  EXPECT_REL(below180, 5.463895178559572e-10, 1e-9);
  EXPECT_REL(exponential_density_kg_m3(180.0), 5.464e-10, 1e-15);
  const double below700 = exponential_density_kg_m3(700.0 - 1e-9);
  EXPECT_REL(below700, layer(700.0, 600.0, 1.454e-13, 71.835), 1e-9);
  // Every base: the jump is below 0.14 % (and not zero everywhere: the layers restart).
  const auto table = vallado_table_8_4();
  ASSERT_EQ(table.size(), 28u);
  double max_jump = 0.0;
  for (std::size_t i = 1; i < table.size(); ++i) {
    const double h = table[i].base_altitude_km;
    const double jump = exponential_density_kg_m3(h) / exponential_density_kg_m3(h - 1e-9) - 1.0;
    max_jump = std::max(max_jump, std::abs(jump));
  }
  EXPECT_NEAR(max_jump, 1.36e-3, 1e-5);
}

TEST(Atmospheres, BelowTheSurfaceHoldTheirSeaLevelValue) {
  // A probe inside the Earth (even r = 0, h ≈ −6378 km) stays finite: the 0 km density.
  EXPECT_EQ(exponential_density_kg_m3(-6378.0), 1.225);
  // Harris–Priester's 100–120 km exponential extrapolated to 0 km: 4.974e-7 · (4.974e5/2.490e4)^5.
  const double hp0 = 4.974e-7 * std::pow(4.974e5 / 2.490e4, 5.0);
  EXPECT_REL(harris_priester_min_max_kg_m3(0.0).min_kg_m3, hp0, 1e-12);
  EXPECT_REL(harris_priester_min_max_kg_m3(-6378.0).max_kg_m3, hp0, 1e-12);
}

TEST(HarrisPriester, NodesAreTheTableValues) {
  // Table 3.8 in g/km³ = 1e-12 kg/m³.
  struct Node {
    double h, min, max;
  };
  for (const Node n : {Node{100.0, 4.974e-7, 4.974e-7}, Node{400.0, 2.249e-12, 7.492e-12},
                       Node{700.0, 2.043e-14, 2.185e-13}, Node{1000.0, 1.150e-15, 1.810e-14}}) {
    const MinMaxDensity d = harris_priester_min_max_kg_m3(n.h);
    EXPECT_REL(d.min_kg_m3, n.min, 1e-13) << n.h;
    EXPECT_REL(d.max_kg_m3, n.max, 1e-13) << n.h;
  }
  EXPECT_EQ(harris_priester_table().size(), 50u);
}

TEST(HarrisPriester, ExponentialBetweenNodesAndExtrapolatedOutside) {
  // 715 km: between 700 and 720 km, ρ₇₀₀ (ρ₇₂₀/ρ₇₀₀)^(15/20).
  const MinMaxDensity d = harris_priester_min_max_kg_m3(715.0);
  EXPECT_REL(d.min_kg_m3, 1.7063927577984897e-14, 1e-12);
  EXPECT_REL(d.max_kg_m3, 1.8728147510832007e-13, 1e-12);
  // Above 1000 km: the 960–1000 km scale height continues (H_min = 131.18 km).
  const MinMaxDensity hi = harris_priester_min_max_kg_m3(1100.0);
  EXPECT_REL(hi.min_kg_m3, 5.365756314814576e-16, 1e-12);
  EXPECT_REL(hi.max_kg_m3, 9.323844129186568e-15, 1e-12);
  // Below 100 km: the 100–120 km exponential continues downwards.
  EXPECT_REL(harris_priester_min_max_kg_m3(90.0).min_kg_m3, 2.223099995799852e-06, 1e-12);
  // Continuous at the top node.
  EXPECT_REL(harris_priester_min_max_kg_m3(1000.0 + 1e-9).min_kg_m3, 1.150e-15, 1e-9);
}

// A Sun direction at RA 40°, Dec 15° (any will do): the apex is at RA 70°, Dec 15°.
Eigen::Vector3d unit(double ra_deg, double dec_deg) {
  return {std::cos(dec_deg * kDeg) * std::cos(ra_deg * kDeg), std::cos(dec_deg * kDeg) * std::sin(ra_deg * kDeg),
          std::sin(dec_deg * kDeg)};
}
const Eigen::Vector3d kSun = 1.496e11 * unit(40.0, 15.0);

TEST(HarrisPriester, MaximumAtTheApexMinimumAtTheAntapex) {
  const double r = 6378.137e3 + 715e3;
  const Eigen::Vector3d apex = r * unit(70.0, 15.0);
  const Eigen::Vector3d antapex = -apex;
  const double h = 715.0;
  EXPECT_REL(harris_priester_density_kg_m3(h, apex, kSun, 6.0, SolarActivity::kMean), 1.8728147510832007e-13, 1e-12);
  EXPECT_REL(harris_priester_density_kg_m3(h, antapex, kSun, 6.0, SolarActivity::kMean), 1.7063927577984897e-14, 1e-12);
  // Under the Sun (30° of right ascension west of the apex, same declination δ = 15°):
  // cos ψ = cos²δ cos 30° + sin²δ (spherical law of cosines), ((1 + cos ψ)/2)³ of the way up.
  const double cd = std::cos(15.0 * kDeg), sd = std::sin(15.0 * kDeg);
  const double c6 = std::pow(0.5 * (1.0 + cd * cd * std::cos(30.0 * kDeg) + sd * sd), 3);
  EXPECT_REL(harris_priester_density_kg_m3(h, r * unit(40.0, 15.0), kSun, 6.0, SolarActivity::kMean),
             1.7063927577984897e-14 + (1.8728147510832007e-13 - 1.7063927577984897e-14) * c6, 1e-12);
}

TEST(HarrisPriester, BulgeFollowsCosineToThePowerN) {
  // ψ = 90° from the apex (over the pole on the apex's meridian): cos^n(45°).
  const Eigen::Vector3d p = 7.0e6 * unit(70.0 + 180.0, 90.0 - 15.0);  // 90° from (70°, 15°)
  ASSERT_NEAR(p.normalized().dot(unit(70.0, 15.0)), 0.0, 1e-15);
  EXPECT_NEAR(harris_priester_bulge_factor(p, kSun, 2.0), 0.5, 1e-14);
  EXPECT_NEAR(harris_priester_bulge_factor(p, kSun, 6.0), 0.125, 1e-14);
  // ψ = 60° on the great circle from the apex through p → cos^n(30°).
  const Eigen::Vector3d a = unit(70.0, 15.0);
  const Eigen::Vector3d b = p.normalized();
  const Eigen::Vector3d q = std::cos(60.0 * kDeg) * a + std::sin(60.0 * kDeg) * b;
  EXPECT_NEAR(harris_priester_bulge_factor(7.0e6 * q, kSun, 6.0), std::pow(std::cos(30.0 * kDeg), 6), 1e-14);
  EXPECT_NEAR(harris_priester_bulge_factor(7.0e6 * q, kSun, 4.0), std::pow(std::cos(30.0 * kDeg), 4), 1e-14);
  // Low and high activity: the table's minimum and maximum, wherever the bulge is.
  EXPECT_REL(harris_priester_density_kg_m3(715.0, 7.0e6 * q, kSun, 6.0, SolarActivity::kLow), 1.7063927577984897e-14,
             1e-12);
  EXPECT_REL(harris_priester_density_kg_m3(715.0, 7.0e6 * q, kSun, 6.0, SolarActivity::kHigh), 1.8728147510832007e-13,
             1e-12);
}

TEST(Geodesy, HeightAndLatitudeMatchErfa) {
  double max_dh = 0.0, max_dlat = 0.0;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 7.5) {
    for (double h_km : {0.0, 200.0, 715.0, 1500.0, 36000.0}) {
      // A point built by ERFA from geodetic coordinates, read back by ours.
      double xyz[3];
      ASSERT_EQ(eraGd2gc(ERFA_WGS84, 0.3, lat_deg * kDeg, h_km * 1e3, xyz), 0);
      const auto g = sailforce::earth::geodetic_from_earth_fixed({xyz[0], xyz[1], xyz[2]});
      max_dh = std::max(max_dh, std::abs(g.height_m - h_km * 1e3));
      max_dlat = std::max(max_dlat, std::abs(g.lat_rad - lat_deg * kDeg));
      // ... and against ERFA's inverse of the same point.
      double elong, phi, height;
      ASSERT_EQ(eraGc2gd(ERFA_WGS84, xyz, &elong, &phi, &height), 0);
      EXPECT_NEAR(g.height_m, height, 1e-6) << lat_deg << " " << h_km;
    }
  }
  EXPECT_LE(max_dh, 1e-6);
  EXPECT_LE(max_dlat, 1e-12);
  // The ellipsoid is 21.4 km flatter at the pole: a polar point 7093.1363 km out is that much higher.
  const double polar = sailforce::earth::geodetic_from_earth_fixed({0.0, 0.0, 7093.1363e3}).height_m;
  EXPECT_NEAR(polar, 7093.1363e3 - 6356752.314245, 1e-6);
}

}  // namespace
