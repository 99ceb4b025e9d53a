// Two-sided flat-plate response F(l̂) and the optical SRP (model.md §3, paper Eqs. 2–6) against
// hand-derived values, the literal §3 formula re-derived here, limits and symmetries.

#include <sailforce/constants.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/optics.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <utility>

namespace {

namespace rad = sailforce::radiation;
using Eigen::Vector3d;

// §11 presets, {r̃, s, ε, B} per face, copied from the table (not from the library).
struct Side {
  double r, s, eps, b;
};
struct Sail {
  Side front, back;
};
constexpr Sail kAcs3{{0.90, 0.74, 0.03, 0.79}, {0.43, 0.23, 0.60, 0.67}};
constexpr Sail kAcs3Literal{{0.90, 0.74, 0.79, 0.03}, {0.43, 0.23, 0.67, 0.60}};

double kappa_of(const Sail& s) {
  const double e = s.front.eps + s.back.eps;
  return e == 0 ? 0.0 : (s.front.eps * s.front.b - s.back.eps * s.back.b) / e;
}

// The §3 flat-plate response, literally: lit side from sign(l̂·n̂), n̂_ill the normal pointing away
// from the source, emission along n̂.
Vector3d literal_f(const Sail& sail, const Vector3d& n, const Vector3d& l) {
  const double ln = l.dot(n);
  if (ln == 0) return Vector3d::Zero();
  const Side& f = ln > 0 ? sail.front : sail.back;
  const Vector3d n_ill = ln > 0 ? n : Vector3d(-n);
  const double ct = std::abs(ln);
  return ((1 + f.r * f.s) * ct * ct + (1 - f.s) * f.r * f.b * ct) * n_ill + (1 - f.r) * kappa_of(sail) * ct * n +
         (1 - f.r * f.s) * ct * (l - ct * n_ill);
}

rad::OpticalSail to_library(const Sail& s) {
  rad::OpticalSail o;
  o.front = {s.front.r, s.front.s, s.front.eps, s.front.b};
  o.back = {s.back.r, s.back.s, s.back.eps, s.back.b};
  return o;
}

Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}

TEST(Optics, PresetsAreTheTableOfSection11) {
  for (const auto& [name, ref] : {std::pair{"acs3", kAcs3}, std::pair{"acs3-literal", kAcs3Literal}}) {
    const rad::OpticalSail o = rad::optical_preset(name);
    EXPECT_EQ(o.front.reflectivity, ref.front.r) << name;
    EXPECT_EQ(o.front.specular_fraction, ref.front.s) << name;
    EXPECT_EQ(o.front.emissivity, ref.front.eps) << name;
    EXPECT_EQ(o.front.non_lambertian, ref.front.b) << name;
    EXPECT_EQ(o.back.reflectivity, ref.back.r) << name;
    EXPECT_EQ(o.back.specular_fraction, ref.back.s) << name;
    EXPECT_EQ(o.back.emissivity, ref.back.eps) << name;
    EXPECT_EQ(o.back.non_lambertian, ref.back.b) << name;
  }
  // κ = (0.03·0.79 − 0.60·0.67)/0.63 = (0.0237 − 0.402)/0.63 = −0.60048;
  // literal: (0.79·0.03 − 0.67·0.60)/1.46 = (0.0237 − 0.402)/1.46 = −0.25911.
  EXPECT_NEAR(rad::kappa(rad::optical_preset("acs3")), -0.600476, 1e-6);
  EXPECT_NEAR(rad::kappa(rad::optical_preset("acs3-literal")), -0.259110, 1e-6);
  EXPECT_EQ(rad::kappa(rad::optical_preset("ideal")), 0.0);  // 0/0 guarded
}

TEST(FlatPlate, MatchesTheLiteralTwoSidedFormula) {
  std::mt19937_64 rng(7);
  for (const Sail& sail : {kAcs3, kAcs3Literal}) {
    const rad::SailResponse resp = rad::sail_response(to_library(sail));
    for (int i = 0; i < 2000; ++i) {
      const Vector3d n = random_unit(rng), l = random_unit(rng);
      const Vector3d ref = literal_f(sail, n, l);
      EXPECT_LE((rad::flat_plate_response(resp, n, l) - ref).norm(), 1e-15) << i;
      EXPECT_LE((rad::flat_plate_response(to_library(sail), n, l) - ref).norm(), 1e-15) << i;
    }
  }
}

TEST(FlatPlate, EdgeOnBeamGivesExactlyZero) {
  const rad::SailResponse resp = rad::sail_response(rad::optical_preset("acs3"));
  const Vector3d n(0, 0, 1);
  for (const Vector3d& l : {Vector3d(1, 0, 0), Vector3d(0, -1, 0), Vector3d(0.6, 0.8, 0)}) {
    const Vector3d f = rad::flat_plate_response(resp, n, l);
    EXPECT_EQ(f.x(), 0.0);
    EXPECT_EQ(f.y(), 0.0);
    EXPECT_EQ(f.z(), 0.0);
  }
}

TEST(FlatPlate, SwappingFacesAndFlippingTheNormalChangesNothing) {
  // The same physical plate described with n̂ → −n̂ has front ↔ back and κ → −κ; the emission
  // κ n̂ is then unchanged, so F must be identical for every beam.
  std::mt19937_64 rng(11);
  const rad::OpticalSail a = rad::optical_preset("acs3");
  rad::OpticalSail b = a;
  std::swap(b.front, b.back);
  for (int i = 0; i < 500; ++i) {
    const Vector3d n = random_unit(rng), l = random_unit(rng);
    EXPECT_LE((rad::flat_plate_response(a, n, l) - rad::flat_plate_response(b, -n, l)).norm(), 1e-15);
  }
}

TEST(Srp, NormalIncidenceOnAcs3GivesTheAnchorValue) {
  // N(0) = (1 + r̃f sf) + (1 − sf) r̃f Bf + (1 − r̃f) κ
  //      = (1 + 0.666) + 0.26·0.9·0.79 + 0.1·(−0.600476) = 1.666 + 0.18486 − 0.0600476 = 1.7908124,
  // so |a| = (a_c/2) N(0) = 0.8954062 a_c, along n̂ (model.md §3 anchor: 1.7908, 0.8954 a_c).
  const double ac = 4.5e-5;
  const Vector3d n = Vector3d(1, 2, -2).normalized();
  const Vector3d a = rad::srp_acceleration_mps2(rad::optical_preset("acs3"), ac, n, n);
  EXPECT_NEAR(a.norm() / ac, 0.8954062, 1e-7);
  EXPECT_NEAR(a.normalized().dot(n), 1.0, 1e-15);
  const double n0 = 1.666 + 0.26 * 0.9 * 0.79 + 0.1 * ((0.03 * 0.79 - 0.60 * 0.67) / 0.63);
  EXPECT_NEAR(a.norm(), 0.5 * ac * n0, 1e-15 * ac);
  EXPECT_NEAR(2 * a.norm() / ac, 1.7908, 5e-5);
}

TEST(Srp, EdgeOnSailFeelsNoForce) {
  const Vector3d n(0, 1, 0), s(1, 0, 0);
  const Vector3d a = rad::srp_acceleration_mps2(rad::optical_preset("acs3"), 4.5e-5, n, s);
  EXPECT_EQ(a.norm(), 0.0);
}

TEST(Srp, NormalAndTransversalComponentsFollowEqs4And5) {
  // Pitch α between n̂ and ŝ, with ŝ = cos α n̂ + sin α t̂ (t̂ ⊥ n̂ in the (n̂, ŝ) plane):
  // a·n̂ = (a_c/2) N(α), a·t̂ = (a_c/2) T(α), a·(n̂ × t̂) = 0, with N, T of Eqs. 4–5 (front lit).
  const Sail sail = kAcs3;
  const double kap = kappa_of(sail);
  const double ac = 4.5e-5;
  const Vector3d n = Vector3d(0.3, -0.4, 0.5).normalized();
  const Vector3d t = n.cross(Vector3d(1, 0, 0)).normalized();
  for (double deg = 0; deg <= 90; deg += 7.5) {
    const double al = deg * sailforce::kDegToRad;
    const Vector3d s = std::cos(al) * n + std::sin(al) * t;
    const Vector3d a = rad::srp_acceleration_mps2(to_library(sail), ac, n, s);
    const auto& f = sail.front;
    const double c = std::cos(al);
    const double nn = (1 + f.r * f.s) * c * c + (1 - f.s) * f.r * f.b * c + (1 - f.r) * kap * c;
    const double tt = (1 - f.r * f.s) * c * std::sin(al);
    EXPECT_NEAR(a.dot(n), 0.5 * ac * nn, 1e-15 * ac) << deg;
    EXPECT_NEAR(a.dot(t), 0.5 * ac * tt, 1e-15 * ac) << deg;
    EXPECT_NEAR(a.dot(n.cross(t)), 0.0, 1e-15 * ac) << deg;
    // Lead's Eq. 4–5 coefficients agree (a different code path of the same equations).
    EXPECT_NEAR(rad::srp_normal_coefficient(to_library(sail), al), nn, 1e-14);
    EXPECT_NEAR(rad::srp_transversal_coefficient(to_library(sail), al), tt, 1e-14);
  }
}

TEST(Srp, IdealSailPushesAlongTheNormalWithTwoCosSquared) {
  const Vector3d n(0, 0, 1);
  for (double deg : {0.0, 20.0, 45.0, 80.0}) {
    const double al = deg * sailforce::kDegToRad;
    const Vector3d s(std::sin(al), 0, std::cos(al));
    const Vector3d a = rad::srp_acceleration_mps2(rad::optical_preset("ideal"), 2.0, n, s);
    EXPECT_NEAR((a - 2 * std::cos(al) * std::cos(al) * n).norm(), 0.0, 1e-15) << deg;
  }
}

TEST(Srp, IsRotationInvariantAndLinearInShadowAndDistanceScale) {
  std::mt19937_64 rng(3);
  const rad::SailResponse resp = rad::sail_response(rad::optical_preset("acs3-literal"));
  for (int i = 0; i < 200; ++i) {
    const Vector3d n = random_unit(rng);
    Vector3d s = random_unit(rng);
    if (s.dot(n) < 0) s = -s;
    const Eigen::Matrix3d q =
        Eigen::AngleAxisd(3.0 * std::uniform_real_distribution<double>(0, 1)(rng), random_unit(rng)).toRotationMatrix();
    const Vector3d a = rad::srp_acceleration_mps2(resp, 4.5e-5, n, s);
    const Vector3d b = rad::srp_acceleration_mps2(resp, 4.5e-5, q * n, q * s);
    EXPECT_LE((q * a - b).norm(), 5e-15 * 4.5e-5);
    const Vector3d c = rad::srp_acceleration_mps2(resp, 4.5e-5, n, s, 0.25, 1.03);
    EXPECT_LE((c - 0.25 * 1.03 * a).norm(), 1e-15 * 4.5e-5);
  }
}

}  // namespace
