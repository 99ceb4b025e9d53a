// Zonal Legendre fits of gridded maps (model.md §6 option 3).
#include <sailforce/earth/zonal_fit.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace sailforce::earth;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Map whose month m is x0 + x1 P1 + x2 P2 (+ x3 P3 + x4 P4) of sin(lat) at the cell centres,
// plus a longitude wave that averages to zero along every row.
EarthMap synthetic(const std::vector<std::vector<double>>& coeffs, int nlat, int nlon) {
  const int nm = static_cast<int>(coeffs.size());
  MapHeader h = global_grid_header("test", "", nlat, nlon, nm);
  std::vector<double> v(static_cast<std::size_t>(nm) * nlat * nlon);
  for (int m = 0; m < nm; ++m)
    for (int i = 0; i < nlat; ++i) {
      const double s = std::sin((h.lat0_deg + i * h.dlat_deg) * kDeg);
      const double p[5] = {1, s, (3 * s * s - 1) / 2, (5 * s * s * s - 3 * s) / 2,
                           (35 * s * s * s * s - 30 * s * s + 3) / 8};
      double z = 0;
      for (std::size_t n = 0; n < coeffs[m].size(); ++n) z += coeffs[m][n] * p[n];
      for (int j = 0; j < nlon; ++j)
        v[(static_cast<std::size_t>(m) * nlat + i) * nlon + j] =
            z + 5.0 * std::cos((h.lon0_deg + j * h.dlon_deg) * kDeg);
    }
  return EarthMap(std::move(h), std::move(v));
}

TEST(ZonalFit, FitOfAnExactP0P1P2MapRecoversTheCoefficients) {
  std::vector<std::vector<double>> c(12);
  for (int m = 0; m < 12; ++m) c[m] = {240.0 + m, -14.0 + 3.0 * m, -55.0 + 0.5 * m};
  const ZonalFitSeries fit = fit_zonal_series(synthetic(c, 180, 360), 2);
  ASSERT_EQ(fit.nmonths(), 12);
  ASSERT_EQ(fit.degree(), 2);
  for (int m = 0; m < 12; ++m) {
    for (int n = 0; n <= 2; ++n) EXPECT_NEAR(fit.coefficients(m)[n], c[m][n], 1e-9) << m << " " << n;
    EXPECT_LT(fit.rms_residual(m), 1e-9);
  }
}

TEST(ZonalFit, HigherDegreeFitRecoversP4AndLowDegreeFitIsTheWeightedProjection) {
  const std::vector<std::vector<double>> c = {{0.3, 0.05, 0.25, 0.02, -0.04}};
  const EarthMap map = synthetic(c, 36, 72);
  const ZonalFitSeries fit4 = fit_zonal_series(map, 4);
  for (int n = 0; n <= 4; ++n) EXPECT_NEAR(fit4.coefficients(0)[n], c[0][n], 1e-12);
  // Degree 2 leaves a residual: the P3, P4 parts are not representable.
  EXPECT_GT(fit_zonal_series(map, 2).rms_residual(0), 1e-3);
}

TEST(ZonalFit, CoefficientsAreBlendedBetweenMonthsLikeTheMaps) {
  std::vector<std::vector<double>> c(12, {1.0, 0.0});
  c[11] = {3.0, 2.0};
  const ZonalFitSeries s("albedo", "1", 1, c);
  // Mid-December: December's coefficients; 1 January 00:00 (f = 0 ≡ 12): halfway between the
  // centres of December and January (both 31 d), so the mean.
  const auto mid_dec = s.coefficients_at(11.5);
  EXPECT_DOUBLE_EQ(mid_dec[0], 3.0);
  const auto jan1 = s.coefficients_at(0.0);
  EXPECT_NEAR(jan1[0], 2.0, 1e-12);
  EXPECT_NEAR(jan1[1], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.coefficients_at(0.0, TimeInterpolation::kNearest)[0], 1.0);
  EXPECT_NEAR(s.evaluate(11, 0.5), 3.0 + 2.0 * 0.5, 1e-15);
}

TEST(ZonalFit, LegendreHelpersMatchExplicitPolynomials) {
  for (double x : {-0.9, -0.2, 0.0, 0.4, 1.0}) {
    EXPECT_NEAR(legendre_p(3, x), (5 * x * x * x - 3 * x) / 2, 1e-15);
    EXPECT_NEAR(legendre_series({1.0, 2.0, 3.0}, x), 1 + 2 * x + 3 * (3 * x * x - 1) / 2, 1e-14);
  }
}

TEST(ZonalFit, BadInputsAreRefused) {
  EXPECT_THROW(fit_legendre({0.1, 0.2}, {1.0, 2.0}, {1.0, 1.0}, 2), std::invalid_argument);
  EXPECT_THROW(fit_legendre({0.1}, {1.0, 2.0}, {1.0}, 0), std::invalid_argument);
  EXPECT_THROW(ZonalFitSeries("olr", "W/m^2", 2, std::vector<std::vector<double>>(12, {1.0})), std::invalid_argument);
  EXPECT_THROW(ZonalFitSeries("olr", "W/m^2", 0, std::vector<std::vector<double>>(5, {1.0})), std::invalid_argument);
}

}  // namespace
