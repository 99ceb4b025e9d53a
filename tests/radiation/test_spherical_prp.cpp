// Spherical PRP, paper Eq. 18 (model.md §4.2) and the ideal model (§5), against a per-element
// numerical integral of the corrected integrand (§4.1) written here, and against limits.
//
// Reference: a = S/(π c σ) ∫_cap F(l̂) dΩ with S/(cσ) = (a_c/2)(S/S_sun), where F is re-derived
// below from §4.1 (not the library's flat_plate_response), integrated over the sail's sky.

#include "gauss_legendre.hpp"

#include <sailforce/constants.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

namespace rad = sailforce::radiation;
using Eigen::Vector3d;
using sailforce::kEarthRadius_m;
using sailforce::kPi;
using sailforce::kSolarFlux1Au_wpm2;
using sailforce::radiation::test::GaussLegendre;

constexpr double kAc = 4.5e-5;   // m/s²
constexpr double kFlux = 390.0;  // W/m²

// §11 presets {r̃, s, ε, B}, copied from the table.
struct Side {
  double r, s, eps, b;
};
struct Sail {
  Side front, back;
  const char* name;
};
constexpr Sail kAcs3{{0.90, 0.74, 0.03, 0.79}, {0.43, 0.23, 0.60, 0.67}, "acs3"};
constexpr Sail kAcs3Literal{{0.90, 0.74, 0.79, 0.03}, {0.43, 0.23, 0.67, 0.60}, "acs3-literal"};

// Per-element integrand of §4.1 (without the S/(π c σ) factor), for light propagating along l̂:
// the face lit is the one l̂ enters (front if l̂·n̂ > 0); n̂_ill points away from the source;
//   (1 + r̃ s) cos²θ n̂_ill + (1 − s) r̃ B cos θ n̂_ill + (1 − r̃) κ cos θ n̂
//   + (1 − r̃ s) cos θ sin θ δ̂,      sin θ δ̂ = l̂ − cos θ n̂_ill.
Vector3d element_integrand(const Sail& sail, const Vector3d& n, const Vector3d& l) {
  const double ln = l.dot(n);
  const bool front_lit = ln > 0;
  const Side& f = front_lit ? sail.front : sail.back;
  const Vector3d n_ill = front_lit ? n : Vector3d(-n);
  const double cos_theta = std::abs(ln);
  const double e = sail.front.eps + sail.back.eps;
  const double kappa = e > 0 ? (sail.front.eps * sail.front.b - sail.back.eps * sail.back.b) / e : 0;
  const Vector3d sin_theta_delta = l - cos_theta * n_ill;
  return (1 + f.r * f.s) * cos_theta * cos_theta * n_ill + (1 - f.s) * f.r * f.b * cos_theta * n_ill +
         (1 - f.r) * kappa * cos_theta * n + (1 - f.r * f.s) * cos_theta * sin_theta_delta;
}

// ∫_cap integrand(l̂) dΩ over the sail's sky. Frame: e_z = r̂, e_x along the part of n̂ normal to
// r̂, so n̂ = n_x e_x + n_z e_z with n_x ≥ 0. A view direction v̂ = sin ζ cos ψ e_x + sin ζ sin ψ e_y
// − cos ζ e_z (ζ ≤ φ = asin H) sees light travelling along l̂ = −v̂, and
//   l̂·n̂ = n_z cos ζ − n_x sin ζ cos ψ,
// which changes sign at cos ψ0 = n_z cos ζ/(n_x sin ζ), on rings beyond ζ* = atan2(|n_z|, n_x).
// Split there (ψ0 in ψ, t² substitution beyond ζ*) so each piece is smooth.
template <class Integrand>
Vector3d cap_integral(const Vector3d& r_m, const Vector3d& n, double radius_m, int order, Integrand&& f) {
  const GaussLegendre gl(order);
  const double r = r_m.norm();
  const Vector3d ez = r_m / r;
  Vector3d ex = n - n.dot(ez) * ez;
  if (ex.norm() < 1e-14) ex = ez.unitOrthogonal();
  ex.normalize();
  const Vector3d ey = ez.cross(ex);
  const double nx = n.dot(ex), nz = n.dot(ez);
  const double h = radius_m / r;
  const double phi = std::atan2(h, std::sqrt((r - radius_m) * (r + radius_m)) / r);
  const double zeta_star = std::atan2(std::abs(nz), nx);

  Vector3d sum = Vector3d::Zero();
  auto ring = [&](double zeta, double wz, double a, double b) {
    const double sz = std::sin(zeta), cz = std::cos(zeta);
    for (int j = 0; j < order; ++j) {
      const double psi = 0.5 * (a + b) + 0.5 * (b - a) * gl.x[j];
      const Vector3d l = -(sz * std::cos(psi) * ex + sz * std::sin(psi) * ey - cz * ez);
      sum += (wz * 0.5 * (b - a) * gl.w[j] * sz) * f(l);
    }
  };
  const double z1 = std::min(zeta_star, phi);
  for (int i = 0; i < order; ++i) ring(0.5 * z1 * (1 + gl.x[i]), 0.5 * z1 * gl.w[i], 0, 2 * kPi);
  if (zeta_star < phi) {
    const double span = phi - zeta_star;
    for (int i = 0; i < order; ++i) {
      const double t = 0.5 * (1 + gl.x[i]);
      const double zeta = zeta_star + span * t * t;
      const double wz = gl.w[i] * span * t;
      const double cos_psi0 = nz * std::cos(zeta) / (nx * std::sin(zeta));
      const double psi0 = std::acos(std::clamp(cos_psi0, -1.0, 1.0));
      ring(zeta, wz, -psi0, psi0);
      ring(zeta, wz, psi0, 2 * kPi - psi0);
    }
  }
  return sum;
}

Vector3d reference_prp(const Sail& sail, const Vector3d& r_m, const Vector3d& n, int order = 40) {
  const double s_over_c_sigma = 0.5 * kAc * kFlux / kSolarFlux1Au_wpm2;
  return (s_over_c_sigma / kPi) *
         cap_integral(r_m, n, kEarthRadius_m, order, [&](const Vector3d& l) { return element_integrand(sail, n, l); });
}

Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}

double random_altitude_m(std::mt19937_64& rng) {
  // log-uniform over 1 m .. 400 000 km
  return std::pow(10.0, std::uniform_real_distribution<double>(0.0, std::log10(4e8))(rng));
}

TEST(SphericalPrp, Eq18MatchesPerElementIntegralForRandomGeometries) {
  std::mt19937_64 rng(42);
  double worst = 0;
  int cases = 0, front_in = 0, back_in = 0, case_b = 0;
  for (int i = 0; i < 40; ++i) {
    const double alt = i < 4 ? std::vector<double>{1.0, 715e3, 35786e3, 4e8}[i] : random_altitude_m(rng);
    const Vector3d r = (kEarthRadius_m + alt) * random_unit(rng);
    const Vector3d n0 = random_unit(rng);
    for (const Vector3d& n : {n0, Vector3d(-n0)}) {
      for (const Sail& sail : {kAcs3, kAcs3Literal}) {
        const rad::SphericalPrp got = rad::spherical_prp(r, n, rad::optical_preset(sail.name), kFlux, kAc);
        const Vector3d ref = reference_prp(sail, r, n);
        const double rel = (got.acceleration_mps2 - ref).norm() / ref.norm();
        worst = std::max(worst, rel);
        ++cases;
        (got.front_in ? front_in : back_in)++;
        if (got.factors.g_fns_out > 0) ++case_b;
        EXPECT_LE(rel, 1e-8) << sail.name << " altitude " << alt << " m, n·r̂ = " << n.dot(r.normalized()) << "\n got "
                             << got.acceleration_mps2.transpose() << "\n ref " << ref.transpose();
      }
    }
  }
  EXPECT_GT(front_in, 0);
  EXPECT_GT(back_in, 0);
  EXPECT_GT(case_b, 0);
  std::printf("[ Eq. 18 vs per-element integral ] %d cases (%d case b), max relative error %.3e\n", cases, case_b,
              worst);
}

// The acceleration-only entry point (the plugins' right-hand side): against the per-element
// integral like spherical_prp(), and equal to spherical_prp()'s total bit for bit, front and back
// in, both cases, from 1 m to 400 000 km.
TEST(SphericalPrp, AccelerationOnlyPathMatchesTheIntegralAndTheFullResult) {
  std::mt19937_64 rng(7);
  int case_b = 0;
  for (int i = 0; i < 400; ++i) {
    const Vector3d r = (kEarthRadius_m + random_altitude_m(rng)) * random_unit(rng);
    const Vector3d n = random_unit(rng);
    const rad::SailResponse response = rad::sail_response(rad::optical_preset("acs3"));
    const Vector3d got = rad::spherical_prp_mps2(r, n, response, kFlux, kAc);
    const rad::SphericalPrp full = rad::spherical_prp(r, n, response, kFlux, kAc);
    ASSERT_EQ(got, full.acceleration_mps2) << "state " << i;
    if (full.factors.g_fns_out > 0) ++case_b;
    if (i % 10 == 0) {  // the integral is slow: every tenth state
      const Vector3d ref = reference_prp(kAcs3, r, n);
      EXPECT_LE((got - ref).norm() / ref.norm(), 1e-8) << "state " << i;
    }
  }
  EXPECT_GT(case_b, 0);
}

TEST(SphericalPrp, Eq18MatchesPerElementIntegralAtSpecialAttitudes) {
  // Nadir, anti-nadir, edge-on (α⊕ = 90°) and the case boundary α⊕ + φ = π/2 (both sides).
  const Vector3d r = (kEarthRadius_m + 715e3) * Vector3d(0.2, -0.7, 0.4).normalized();
  const Vector3d rh = r.normalized();
  const Vector3d p = rh.unitOrthogonal();
  const double h = kEarthRadius_m / r.norm();
  const double boundary = kPi / 2 - std::asin(h);
  for (double alpha : {0.0, kPi / 2, boundary - 1e-9, boundary + 1e-9, 1e-7}) {
    for (double sign : {1.0, -1.0}) {
      const Vector3d n = sign * (std::cos(alpha) * rh + std::sin(alpha) * p);
      for (const Sail& sail : {kAcs3, kAcs3Literal}) {
        const Vector3d got = rad::spherical_prp(r, n, rad::optical_preset(sail.name), kFlux, kAc).acceleration_mps2;
        const Vector3d ref = reference_prp(sail, r, n);
        EXPECT_LE((got - ref).norm() / ref.norm(), 1e-8) << sail.name << " α⊕ " << alpha;
      }
    }
  }
}

TEST(SphericalPrp, PartsPointAlongTheirDirectionsAndSumToTheTotal) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 50; ++i) {
    const Vector3d r = (kEarthRadius_m + 1e6) * random_unit(rng);
    const Vector3d n = random_unit(rng);
    const rad::SphericalPrp a = rad::spherical_prp(r, n, rad::optical_preset("acs3"), kFlux, kAc);
    const Vector3d rh = r.normalized();
    const Vector3d n_out = n.dot(rh) >= 0 ? n : Vector3d(-n);
    EXPECT_EQ(a.front_in, n.dot(rh) >= 0);
    EXPECT_LE((a.n_out_hat - n_out).norm(), 0.0);
    EXPECT_LE(a.normal_mps2.cross(n_out).norm(), 1e-15 * kAc);
    EXPECT_LE(a.emission_mps2.cross(n).norm(), 1e-15 * kAc);
    EXPECT_LE(std::abs(a.transversal_mps2.dot(n)), 1e-15 * kAc);
    EXPECT_LE(std::abs(a.transversal_mps2.dot(rh.cross(n))), 1e-15 * kAc);
    EXPECT_GE(a.transversal_mps2.dot(rh), 0.0);  // along +d̂, the in-plane part of r̂
    EXPECT_LE((a.normal_mps2 + a.emission_mps2 + a.transversal_mps2 - a.acceleration_mps2).norm(), 1e-15 * kAc);
    EXPECT_NEAR(a.pca_rad(), std::acos(std::abs(n.dot(rh))), 1e-7);
    EXPECT_NEAR(a.view_angle_rad(), std::asin(kEarthRadius_m / r.norm()), 1e-14);
  }
}

TEST(SphericalPrp, IdealPathEqualsOpticalPathWithIdealPreset) {
  std::mt19937_64 rng(9);
  const rad::OpticalSail ideal = rad::optical_preset("ideal");
  for (int i = 0; i < 500; ++i) {
    const Vector3d r = (kEarthRadius_m + random_altitude_m(rng)) * random_unit(rng);
    const Vector3d n = random_unit(rng);
    const Vector3d a = rad::spherical_prp(r, n, ideal, kFlux, kAc).acceleration_mps2;
    const Vector3d b = rad::ideal_spherical_prp_mps2(r, n, kFlux, kAc);
    // Rounding scale: the pressure S/(cσ) (a is a difference of two G_FNS, so can be ≪ it).
    EXPECT_LE((a - b).norm(), 2e-15 * 0.5 * kAc * kFlux / kSolarFlux1Au_wpm2) << i;
    EXPECT_TRUE(a.allFinite());
  }
}

TEST(SphericalPrp, IdealNadirSailReproducesTheFiniteDiskResult) {
  // model.md §5: α⊕ = 0, a = (4/3)(S/cσ)[1 − (1 − H²)^{3/2}] r̂ for either face towards the Earth;
  // = point-source 2 S H²/(cσ) × finite-disk factor (2/3)[1 − (1 − H²)^{3/2}]/H² → 1 as H → 0.
  const double p = 0.5 * kAc * kFlux / kSolarFlux1Au_wpm2;
  for (double alt : {1.0, 300e3, 715e3, 2e7, 4e8}) {
    const Vector3d rh = Vector3d(1, 1, 1).normalized();
    const Vector3d r = (kEarthRadius_m + alt) * rh;
    const double h = kEarthRadius_m / r.norm();
    // 1 − (1 − H²)^{3/2} = −expm1(1.5 log1p(−H²)), free of cancellation as H → 0.
    const double expected = (4.0 / 3.0) * p * -std::expm1(1.5 * std::log1p(-h * h));
    for (double sign : {1.0, -1.0}) {
      const Vector3d a = rad::ideal_spherical_prp_mps2(r, sign * rh, kFlux, kAc);
      EXPECT_NEAR(a.dot(rh) / expected, 1.0, 1e-13) << alt;
      EXPECT_LE(a.cross(rh).norm(), 1e-15 * a.norm());
      const rad::SphericalPrp o = rad::spherical_prp(r, sign * rh, rad::optical_preset("ideal"), kFlux, kAc);
      EXPECT_NEAR(o.acceleration_mps2.dot(rh) / expected, 1.0, 1e-13) << alt;
      EXPECT_TRUE(o.transversal_mps2.isZero(0.0));  // d̂ undefined at α⊕ = 0: term skipped
    }
  }
}

TEST(SphericalPrp, FarFieldTendsToPointSourceWithH2Corrections) {
  // As H → 0 the Earth is a point source of irradiance S H² along l̂ = r̂:
  // a → (S H²/(cσ)) F(r̂). For α⊕ well inside case a, the finite-size correction is O(H²)
  // (e.g. (2/3)G_FNS,in = H²[c² − H²/4 + s²H²/2 + O(H⁴)]), so the error must drop 100× per
  // decade of H.
  const double p = 0.5 * kAc * kFlux / kSolarFlux1Au_wpm2;
  std::mt19937_64 rng(13);
  for (int i = 0; i < 20; ++i) {
    const Vector3d rh = random_unit(rng);
    Vector3d n = random_unit(rng);
    if (std::abs(n.dot(rh)) < 0.3) continue;
    double prev = 0;
    for (double h : {1e-2, 1e-3}) {
      const Vector3d r = (kEarthRadius_m / h) * rh;
      const Vector3d a = rad::spherical_prp(r, n, rad::optical_preset("acs3"), kFlux, kAc).acceleration_mps2;
      const Vector3d point = p * h * h * element_integrand(kAcs3, n, rh);
      const double rel = (a - point).norm() / point.norm();
      EXPECT_LE(rel, 2 * h * h / (n.dot(rh) * n.dot(rh))) << h;
      if (prev > 0) {
        EXPECT_NEAR(prev / rel, 100.0, 5.0);
      }
      prev = rel;
    }
  }
}

TEST(SphericalPrp, EdgeOnLabelsGiveTheSameAcceleration) {
  // At n̂·r̂ = 0 both labellings are valid (model.md §2); the result must be continuous across
  // the switch of the in/out mapping.
  const Vector3d r = (kEarthRadius_m + 715e3) * Vector3d(0, 0, 1);
  for (double eps : {1e-9, 1e-12}) {
    const Vector3d n_plus = Vector3d(1, 0, eps).normalized();
    const Vector3d n_minus = Vector3d(1, 0, -eps).normalized();
    const Vector3d n0(1, 0, 0);
    const auto sail = rad::optical_preset("acs3");
    const Vector3d a0 = rad::spherical_prp(r, n0, sail, kFlux, kAc).acceleration_mps2;
    const Vector3d ap = rad::spherical_prp(r, n_plus, sail, kFlux, kAc).acceleration_mps2;
    const Vector3d am = rad::spherical_prp(r, n_minus, sail, kFlux, kAc).acceleration_mps2;
    EXPECT_LE((ap - a0).norm(), 10 * eps * a0.norm());
    EXPECT_LE((am - a0).norm(), 10 * eps * a0.norm());
  }
}

TEST(SphericalPrp, IsRotationInvariant) {
  std::mt19937_64 rng(17);
  const auto sail = rad::optical_preset("acs3-literal");
  for (int i = 0; i < 100; ++i) {
    const Vector3d r = (kEarthRadius_m + 2e6) * random_unit(rng);
    const Vector3d n = random_unit(rng);
    const Eigen::Matrix3d q = Eigen::AngleAxisd(2.0, random_unit(rng)).toRotationMatrix();
    const Vector3d a = rad::spherical_prp(r, n, sail, kFlux, kAc).acceleration_mps2;
    const Vector3d b = rad::spherical_prp(q * r, q * n, sail, kFlux, kAc).acceleration_mps2;
    EXPECT_LE((q * a - b).norm(), 1e-13 * a.norm());
  }
}

TEST(SphericalPrp, RejectsPositionsOnOrBelowTheSurface) {
  const auto sail = rad::optical_preset("acs3");
  const Vector3d n(0, 0, 1);
  EXPECT_THROW(rad::spherical_prp(Vector3d(kEarthRadius_m, 0, 0), n, sail, kFlux, kAc), std::domain_error);
  EXPECT_THROW(rad::spherical_prp(Vector3d(0, 0, 1e6), n, sail, kFlux, kAc), std::domain_error);
  EXPECT_THROW(rad::ideal_spherical_prp_mps2(Vector3d::Zero(), n, kFlux, kAc), std::domain_error);
}

}  // namespace
