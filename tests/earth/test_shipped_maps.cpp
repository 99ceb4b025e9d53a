// The shipped CERES maps (share/maps/README.md) against the CERES values quoted there.
#include <sailforce/earth/maps.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace {

using namespace sailforce::earth;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string shipped(const char* rel) { return std::string(SAILFORCE_SOURCE_DIR) + "/share/" + rel; }

const EarthMap& olr() {
  static const EarthMap m = EarthMap::load(shipped(kShippedOlrMap));
  return m;
}
const EarthMap& albedo() {
  static const EarthMap m = EarthMap::load(shipped(kShippedAlbedoMap));
  return m;
}

// Monthly-mean daily insolation written for the test (textbook approximations, independent of
// the converter's low-precision Sun): Cooper's declination δ = 23.45° sin(2π(284 + n)/365),
// eccentricity factor 1 + 0.033 cos(2πn/365), days n = 1…365 of a common year.
std::array<std::array<double, 180>, 12> monthly_insolation(double s0) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  std::array<std::array<double, 180>, 12> q{};
  int n = 0;
  for (int m = 0; m < 12; ++m) {
    for (int d = 0; d < kDays[m]; ++d) {
      ++n;
      const double dec = 23.45 * kDeg * std::sin(2 * kPi * (284 + n) / 365.0);
      const double e = 1 + 0.033 * std::cos(2 * kPi * n / 365.0);
      for (int i = 0; i < 180; ++i) {
        const double lat = (-89.5 + i) * kDeg;
        const double c = -std::tan(lat) * std::tan(dec);
        const double h0 = c <= -1 ? kPi : c >= 1 ? 0.0 : std::acos(c);
        q[m][i] += s0 / kPi * e * (h0 * std::sin(lat) * std::sin(dec) + std::cos(lat) * std::cos(dec) * std::sin(h0)) /
                   kDays[m];
      }
    }
  }
  return q;
}

TEST(ShippedMaps, GridAndHeadersAreTheDocumentedOnes) {
  for (const EarthMap* m : {&olr(), &albedo()}) {
    EXPECT_EQ(m->nmonths(), 12);
    EXPECT_EQ(m->nlat(), 180);
    EXPECT_EQ(m->nlon(), 360);
    EXPECT_DOUBLE_EQ(m->latitude_deg(0), -89.5);
    EXPECT_DOUBLE_EQ(m->longitude_deg(0), -179.5);
  }
  EXPECT_EQ(olr().quantity(), MapQuantity::kOutgoingLongwave);
  EXPECT_EQ(albedo().quantity(), MapQuantity::kAlbedo);
}

TEST(ShippedMaps, OlrGlobalMeansMatchTheCeresValuesWithin2Percent) {
  // data README / share/maps/README.md: cos-lat weighted global means of the CERES SYN1deg
  // Ed4A climatology, Jan … Dec, and the annual mean.
  const double ceres[12] = {235.9, 236.4, 236.7, 237.4, 239.2, 241.4, 242.8, 242.8, 241.2, 238.8, 236.5, 235.5};
  double annual = 0.0;
  for (int m = 0; m < 12; ++m) {
    const double mean = olr().global_mean(m);
    EXPECT_NEAR(mean, ceres[m], 0.02 * ceres[m]) << "month " << m + 1;
    // Tighter: only the 0.1 W/m² rounding of the quoted values and the 2^-8 W/m² quantisation.
    EXPECT_NEAR(mean, ceres[m], 0.055) << "month " << m + 1;
    annual += mean / 12;
  }
  EXPECT_NEAR(annual, 238.7, 0.02 * 238.7);
  EXPECT_NEAR(annual, 238.7, 0.055);
  // Geography: the July Sahara (23.5°N, 10.5°E) is hot and clear, the Jan. Amazon cloudy.
  EXPECT_GT(olr().value(23.5 * kDeg, 10.5 * kDeg, 6), 290.0);
  EXPECT_LT(olr().value(-5.5 * kDeg, -59.5 * kDeg, 0), 215.0);
}

TEST(ShippedMaps, InsolationWeightedAlbedoMatchesCeresWithin2Percent) {
  // CERES (data README): annual reflected SW 97.4 W/m² = 0.286 of the 340.2 W/m² mean
  // insolation (S0 = 1361). Compared: Σ_months Σ_cells a·Q·cos lat / Σ Q·cos lat, i.e. the
  // planetary albedo the shipped albedo maps give back, with the test's own Q.
  const auto q = monthly_insolation(1361.0);
  double num = 0, den = 0;
  for (int m = 0; m < 12; ++m) {
    double nm = 0, dm = 0;
    for (int i = 0; i < 180; ++i) {
      const double w = std::cos(albedo().latitude_deg(i) * kDeg) * q[m][i];
      for (int j = 0; j < 360; ++j) nm += w * albedo().cell(m, i, j);
      dm += w * 360;
    }
    // Each month a plausible planetary albedo (CERES: ≈ 0.27–0.30 over the year).
    EXPECT_GT(nm / dm, 0.265) << "month " << m + 1;
    EXPECT_LT(nm / dm, 0.31) << "month " << m + 1;
    num += nm;
    den += dm;
  }
  EXPECT_NEAR(num / den, 97.4 / 340.2, 0.02 * 97.4 / 340.2);
}

TEST(ShippedMaps, AlbedoIsBoundedAndPolarNightIsFilledNotZero) {
  double lo = 1, hi = 0;
  for (double v : albedo().values()) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_GT(lo, 0.05);
  EXPECT_LE(hi, 1.0);
  // December north pole (polar night): filled with a zonal value, constant along the row.
  const double a = albedo().cell(11, 179, 0);
  EXPECT_GT(a, 0.4);
  for (int j = 0; j < 360; ++j) EXPECT_EQ(albedo().cell(11, 179, j), a);
}

}  // namespace
