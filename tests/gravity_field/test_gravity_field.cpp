// The spherical-harmonic gravity field (core/geopotential, the `gravity` plugin's field = "ggm03s"):
// its acceleration against the numerical gradient of an independently summed long-double
// potential (independent_potential.hpp) for 20×20 and 180×180, the high-degree part alone, the
// degree-2 field against the zonal J2 term, the test's own Legendre functions against explicit
// low-degree formulas, and the shipped coefficient file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sailforce/geopotential/field.hpp>
#include <sailforce/geopotential/legendre.hpp>
#include <string>
#include <vector>

#include "gravity.hpp"
#include "independent_potential.hpp"

namespace {

using sailforce::geopotential::FieldCoefficients;
using sailforce::geopotential::read_field_coefficients;
using sailforce::geopotential::SphericalHarmonicField;
using sailforce::geopotential::tri_index;
using namespace sailforce::test;

const std::string kShipped = std::string(SAILFORCE_SOURCE_DIR) + "/share/gravity/ggm03s.txt.gz";
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

// The coefficients with the degrees below n_min zeroed, for the code and for the reference.
FieldCoefficients without_low_degrees(FieldCoefficients c, int n_min) {
  for (int n = 0; n < n_min; ++n)
    for (int m = 0; m <= n; ++m) c.c[tri_index(n, m)] = c.s[tri_index(n, m)] = 0.0;
  return c;
}

LdField reference_of(const FieldCoefficients& c, int n_min) {
  LdField f;
  f.radius_m = c.radius_m;
  f.gm_m3ps2 = c.gm_m3ps2;
  f.degree = c.max_degree;
  f.order = c.max_order;
  f.n_min = n_min;
  const int size = ld_index(c.max_degree, c.max_degree) + 1;
  f.c.resize(size);
  f.s.resize(size);
  f.norm.resize(size);
  for (int n = 0; n <= c.max_degree; ++n)
    for (int m = 0; m <= n; ++m) {
      const int i = ld_index(n, m);
      f.c[i] = c.c[tri_index(n, m)];
      f.s[i] = c.s[tri_index(n, m)];
      f.norm[i] = normalization(n, m);
    }
  return f;
}

// Radii 6700 … 42 000 km; latitudes from the south to the north pole (±89.9°), longitudes in
// all four quadrants.
std::vector<Eigen::Vector3d> test_points() {
  std::vector<Eigen::Vector3d> out;
  const double radii_km[] = {6700.0, 7093.1363, 12000.0, 26560.0, 42000.0};
  const double lats[] = {-89.9, -61.0, -17.5, 0.0, 3.2, 44.0, 78.0, 89.5};
  const double lons[] = {-151.0, 12.5, 97.0};
  int k = 0;
  for (double r : radii_km)
    for (double lat : lats) {
      const double lon = lons[k++ % 3];
      out.emplace_back(r * 1e3 * std::cos(lat * kDeg) * std::cos(lon * kDeg),
                       r * 1e3 * std::cos(lat * kDeg) * std::sin(lon * kDeg), r * 1e3 * std::sin(lat * kDeg));
    }
  return out;
}

// Largest |a − ∇U| / |∇U| over the points; fails a point above `bound`.
double worst_against_gradient(const FieldCoefficients& c, int n_min, double bound) {
  const SphericalHarmonicField field(without_low_degrees(c, n_min));
  const LdField ref = reference_of(c, n_min);
  double worst = 0.0;
  for (const Eigen::Vector3d& r : test_points()) {
    const double p[3] = {r.x(), r.y(), r.z()};
    long double g[3];
    ld_gradient(ref, p, g);
    const Eigen::Vector3d grad(static_cast<double>(g[0]), static_cast<double>(g[1]), static_cast<double>(g[2]));
    const Eigen::Vector3d a = field.acceleration_body_mps2(r);
    EXPECT_GT(grad.norm(), 0.0);
    const double rel = (a - grad).norm() / grad.norm();
    worst = std::max(worst, rel);
    EXPECT_LE(rel, bound) << c.max_degree << "x" << c.max_order << " n >= " << n_min << " at |r| = " << r.norm() / 1e3
                          << " km, lat " << std::asin(r.z() / r.norm()) / kDeg << " deg: a = [" << a.transpose()
                          << "], grad U = [" << grad.transpose() << "]";
  }
  return worst;
}

TEST(GravityField, TestLegendreRecursionMatchesExplicitLowDegreeFormulas) {
  // Unnormalised, no Condon–Shortley phase (e.g. Montenbruck & Gill Table 3.1 … written out):
  for (long double t : {-0.97L, -0.3L, 0.0L, 0.41L, 0.999L}) {
    const long double u = std::sqrt(1 - t * t);
    const auto p = unnormalized_legendre(4, t, u);
    const long double expected[][3] = {{2, 0, (3 * t * t - 1) / 2},
                                       {2, 1, 3 * t * u},
                                       {2, 2, 3 * u * u},
                                       {3, 0, t * (5 * t * t - 3) / 2},
                                       {3, 1, 1.5L * u * (5 * t * t - 1)},
                                       {3, 2, 15 * t * u * u},
                                       {3, 3, 15 * u * u * u},
                                       {4, 0, (35 * t * t * t * t - 30 * t * t + 3) / 8},
                                       {4, 1, 2.5L * u * t * (7 * t * t - 3)},
                                       {4, 2, 7.5L * u * u * (7 * t * t - 1)},
                                       {4, 3, 105 * t * u * u * u},
                                       {4, 4, 105 * u * u * u * u}};
    for (const auto& e : expected) {
      const long double v = p[ld_index(static_cast<int>(e[0]), static_cast<int>(e[1]))];
      EXPECT_NEAR(static_cast<double>(v), static_cast<double>(e[2]), 1e-15 * (1 + std::fabs(static_cast<double>(e[2]))))
          << "P_" << e[0] << e[1] << "(" << static_cast<double>(t) << ")";
    }
  }
  // N_22 = √(2·5·0!/4!) = √(5/12); N_10 = √3.
  EXPECT_NEAR(static_cast<double>(normalization(2, 2)), std::sqrt(5.0 / 12.0), 1e-16);
  EXPECT_NEAR(static_cast<double>(normalization(1, 0)), std::sqrt(3.0), 1e-15);
}

TEST(GravityField, CoreNormalizedLegendreMatchesTheTestsUnnormalizedTimesNormalization) {
  const sailforce::geopotential::LegendreFactors f(180);
  double worst = 0.0;
  for (double t : {-0.999, -0.5, 0.0, 0.3, 0.87}) {
    std::vector<double> pbar;
    sailforce::geopotential::fully_normalized_legendre(f, t, pbar);
    const auto p = unnormalized_legendre(180, t, std::sqrt((1.0L - t) * (1.0L + t)));
    for (int n = 0; n <= 180; ++n)
      for (int m = 0; m <= n; ++m) {
        const long double ref = normalization(n, m) * p[ld_index(n, m)];
        // Relative to the root-mean-square size of P̄_nm (1 over the sphere, ≤ ~√(2n+1) pointwise).
        const double err = std::fabs(pbar[tri_index(n, m)] - static_cast<double>(ref)) / std::sqrt(2.0 * n + 1.0);
        worst = std::max(worst, err);
      }
  }
  EXPECT_LE(worst, 1e-12);
  RecordProperty("worst_abs_error_over_sqrt_2n_plus_1", sci(worst));
}

TEST(GravityField, ShippedFileHeaderAndLowCoefficients) {
  const FieldCoefficients c = read_field_coefficients(kShipped, 180, 180);
  EXPECT_EQ(c.radius_m, 6378136.3);
  EXPECT_EQ(c.gm_m3ps2, 3.986004415e14);
  // Values typed from the source file (share/gravity/README.md): C̄20, C̄22, S̄22, C̄/S̄(180,180).
  EXPECT_EQ(c.c[tri_index(2, 0)], -4.841692638330E-04);
  EXPECT_EQ(c.c[tri_index(2, 2)], 2.439350113369E-06);
  EXPECT_EQ(c.s[tri_index(2, 2)], -1.400296540441E-06);
  EXPECT_EQ(c.c[tri_index(180, 180)], 1.526195665166E-09);
  EXPECT_EQ(c.s[tri_index(180, 180)], -1.992132347325E-09);
  // The unnormalised J2 = −√5 C̄20 equals the value the zonal model already uses (gravity.cpp).
  EXPECT_NEAR(-std::sqrt(5.0) * c.c[tri_index(2, 0)], 1.0826353865e-3, 1e-13);
}

TEST(GravityField, Degree20x20MatchesNumericalGradientOfIndependentPotential) {
  const FieldCoefficients c = read_field_coefficients(kShipped, 20, 20);
  const double all = worst_against_gradient(c, 2, 5e-12);
  const double no_j2 = worst_against_gradient(c, 3, 5e-12);  // J2 hidden: the rest at full weight
  RecordProperty("worst_rel_error_20x20", sci(all));
  RecordProperty("worst_rel_error_20x20_n_ge_3", sci(no_j2));
}

TEST(GravityField, Degree180x180MatchesNumericalGradientOfIndependentPotential) {
  const FieldCoefficients c = read_field_coefficients(kShipped, 180, 180);
  const double all = worst_against_gradient(c, 2, 5e-12);
  const double high = worst_against_gradient(c, 100, 1e-10);  // degrees 100..180 alone
  RecordProperty("worst_rel_error_180x180", sci(all));
  RecordProperty("worst_rel_error_180x180_n_ge_100", sci(high));
}

TEST(GravityField, OrderBelowDegreeMatchesReferenceWithSameTruncation) {
  const FieldCoefficients c = read_field_coefficients(kShipped, 30, 7);
  EXPECT_EQ(c.c[tri_index(30, 8)], 0.0);  // orders above 7 are not kept
  RecordProperty("worst_rel_error_30x7", sci(worst_against_gradient(c, 2, 5e-12)));
}

// Degree 2, order 0 is the zonal J2 term with J2 = −√5 C̄20 (C_n0 = √(2n+1) C̄_n0, J_n = −C_n0).
TEST(GravityField, Degree2Order0EqualsZonalJ2) {
  const FieldCoefficients c = read_field_coefficients(kShipped, 2, 0);
  const SphericalHarmonicField field(c);
  sailforce::gravity::GravitySettings s;
  s.mu_m3ps2 = c.gm_m3ps2;
  s.radius_m = c.radius_m;
  s.j[2] = -std::sqrt(5.0) * c.c[tri_index(2, 0)];
  s.max_degree = 2;
  double worst = 0.0;
  for (const Eigen::Vector3d& r : test_points()) {
    const Eigen::Vector3d a = field.acceleration_body_mps2(r);
    const Eigen::Vector3d z = sailforce::gravity::zonal_acceleration_mps2(r, s);
    const double rel = (a - z).norm() / z.norm();
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-13) << "r = [" << r.transpose() << "]";
  }
  RecordProperty("worst_rel_error_vs_zonal_j2", sci(worst));
}

// The field's potential (fully_normalized_legendre route) against the independent long-double sum.
TEST(GravityField, PotentialMatchesIndependentSum) {
  const FieldCoefficients c = read_field_coefficients(kShipped, 180, 180);
  const SphericalHarmonicField field(c);
  const LdField ref = reference_of(c, 2);
  double worst = 0.0;
  for (const Eigen::Vector3d& r : test_points()) {
    const long double p[3] = {r.x(), r.y(), r.z()};
    const double u_ref = static_cast<double>(ld_potential(ref, p));
    const double rel = std::fabs(field.potential_m2ps2(r) - u_ref) / std::fabs(u_ref);
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-12);
  }
  RecordProperty("worst_rel_error_potential_180", sci(worst));
}

// The plugin's frame handling: a_gcrf = Rᵀ a_itrf(R r_gcrf) for a rotation about z by θ equals
// the body-frame acceleration at the point rotated by hand.
TEST(GravityField, RotationToTheEarthFixedFrameAndBack) {
  const SphericalHarmonicField field(read_field_coefficients(kShipped, 8, 8));
  const double th = 1.234;
  Eigen::Matrix3d rot;  // ITRF ← GCRF for an Earth turned by θ
  rot << std::cos(th), std::sin(th), 0, -std::sin(th), std::cos(th), 0, 0, 0, 1;
  const Eigen::Vector3d r_gcrf(5.1e6, -3.3e6, 3.0e6);
  const Eigen::Vector3d r_itrf(std::cos(th) * r_gcrf.x() + std::sin(th) * r_gcrf.y(),
                               -std::sin(th) * r_gcrf.x() + std::cos(th) * r_gcrf.y(), r_gcrf.z());
  const Eigen::Vector3d a_itrf = field.acceleration_body_mps2(r_itrf);
  const Eigen::Vector3d expected(std::cos(th) * a_itrf.x() - std::sin(th) * a_itrf.y(),
                                 std::sin(th) * a_itrf.x() + std::cos(th) * a_itrf.y(), a_itrf.z());
  const Eigen::Vector3d a = sailforce::gravity::field_acceleration_gcrf_mps2(field, r_gcrf, rot);
  EXPECT_LE((a - expected).norm(), 1e-15 * expected.norm() + 1e-20);
  // A field with sectoral terms is not rotation invariant: turning the Earth changes a.
  EXPECT_GT((a - field.acceleration_body_mps2(r_gcrf)).norm(), 1e-4 * a.norm());
}

}  // namespace
