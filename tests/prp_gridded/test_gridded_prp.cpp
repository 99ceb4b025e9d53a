// The gridded-map PRP (sailforce::earth::gridded_prp, model.md §7) against independent
// computations: Eq. 18 (radiation::spherical_prp) for a uniform exitance, and brute-force sums
// written here (a fine latitude × longitude midpoint sum over the whole sphere with a visibility
// test, the §4.1 integrand re-derived with n̂_ill and δ̂, map values from EarthMap::value_at);
// convergence with resolution; symmetries.

#include <sailforce/constants.hpp>
#include <sailforce/earth/gridded_prp.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "gridded_test_support.hpp"

namespace {

using namespace sailforce;
using namespace gridded_test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Fixture {
  radiation::OpticalSail sail = radiation::optical_preset("acs3");
  radiation::SailResponse response = radiation::sail_response(sail);
};

// (a) Uniform OLR, no albedo: Eq. 18 with S = OLR, for random positions and attitudes (both
// faces towards the Earth), both presets, plus attitudes on and next to the case boundary
// α⊕ + φ = π/2, at α⊕ = 0 and 90°, and at several altitudes.
TEST(GriddedPrp, UniformExitanceReproducesEq18) {
  const earth::EarthMap olr = make_map("olr", 4, 8, 1, [](int, double, double) { return 237.5; });
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature q(earth::GriddedResolution{});  // the default resolution
  earth::GriddedExitance ex;
  ex.olr = &polr;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> alt(300e3, 5000e3);
  for (const char* preset : {"acs3", "acs3-literal", "ideal"}) {
    const radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset(preset));
    double worst = 0.0;
    int back_in = 0;
    const auto check = [&](const Vector3d& r, const Vector3d& n) {
      const Vector3d a = earth::gridded_prp(r, n, resp, kAc, ex, q).acceleration_mps2;
      const Vector3d b = radiation::spherical_prp(r, n, resp, 237.5, kAc).acceleration_mps2;
      // Relative to |b|, or to the nadir value where b vanishes (ideal sail at α⊕ = 90°).
      const double nadir = radiation::spherical_prp(r, r.normalized(), resp, 237.5, kAc).acceleration_mps2.norm();
      const double e = (a - b).norm() / std::max(b.norm(), 1e-3 * nadir);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-6) << preset << " r " << r.transpose() << " n " << n.transpose();
      back_in += n.dot(r) < 0;
    };
    for (int i = 0; i < 300; ++i) {
      const Vector3d rh = Vector3d(g(rng), g(rng), g(rng)).normalized();
      check((kEarthRadius_m + alt(rng)) * rh, Vector3d(g(rng), g(rng), g(rng)).normalized());
    }
    // The boundary α⊕ + φ = π/2 at 715 km (φ = 64.05°) and either side of it, α⊕ = 0, 90°, and
    // the mirror attitudes (back face in).
    const double phi = std::asin(kEarthRadius_m / kR715);
    const Vector3d rh = unit_at(20, 30), x = rh.unitOrthogonal();
    for (double pca : {0.0, 1e-9, 0.3, 25.0, 89.0, 90.0, 91.0, 120.0, 180.0})
      for (double sign : {1.0, -1.0}) {
        const double p = pca * kDegToRad;
        check(kR715 * rh, sign * (std::cos(p) * rh + std::sin(p) * x));
      }
    for (double dp : {-1e-3, -1e-6, 0.0, 1e-6, 1e-3}) {
      const double p = kPi / 2 - phi + dp;
      check(kR715 * rh, std::cos(p) * rh + std::sin(p) * x);
      check(kR715 * rh, -(std::cos(p) * rh + std::sin(p) * x));
    }
    EXPECT_GT(back_in, 100);
    RecordProperty(std::string("worst_rel_") + preset, std::to_string(worst));
  }
}

// (b) Uniform albedo and a Sun direction (no OLR) against the brute-force sphere sum, Sun over the
// cap, across it (terminator through the cap) and behind it (only the cap edge lit), with a
// rotated map frame.
TEST(GriddedPrp, UniformAlbedoMatchesBruteForceSphereSum) {
  Fixture f;
  const earth::EarthMap alb = make_map("albedo", 2, 4, 1, [](int, double, double) { return 0.3; });
  const earth::PairedMonthMap palb(alb, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature q(earth::GriddedResolution{});
  const Matrix3d rot = rot_z(0.7);
  const Vector3d rh = unit_at(35, -40), x = rh.unitOrthogonal(), y = rh.cross(x);
  for (double psi_deg : {30.0, 90.0, 105.0}) {
    const Vector3d sun = std::cos(psi_deg * kDegToRad) * rh + std::sin(psi_deg * kDegToRad) * (0.6 * x + 0.8 * y);
    for (double pca : {0.0, 45.0, 80.0, 120.0}) {
      const Vector3d n = std::cos(pca * kDegToRad) * rh + std::sin(pca * kDegToRad) * x;
      earth::GriddedExitance ex;
      ex.albedo = &palb;
      ex.sun_hat_gcrf = sun;
      ex.rot_itrf_from_gcrf = rot;
      const Vector3d a = earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q).acceleration_mps2;
      const Vector3d sun_itrf = rot * sun;
      const Vector3d b = brute_force(f.sail, kR715 * rh, n, rot, 0.05, [&](const Vector3d& p) {
        return 0.3 * kSolarFlux1Au_wpm2 * std::max(0.0, p.dot(sun_itrf));
      });
      EXPECT_LT(rel(a, b), 1e-4) << "Sun angle " << psi_deg << " deg, pca " << pca << " deg";
    }
  }
}

// (b') Non-uniform maps (coarse 10° grid, so the brute force resolves every cell), 12 months
// blended linearly, a rotated Earth, bilinear and nearest: the look-ups, the time blend and the
// frame rotation against EarthMap::value_at in the brute-force sum.
TEST(GriddedPrp, NonUniformMapsMatchBruteForceWithEarthMapLookups) {
  Fixture f;
  const auto olr_f = [](int m, double la, double lo) {
    return 230 + 40 * std::cos(2 * la * kDegToRad) + 20 * std::cos((lo - 30 * m) * kDegToRad) + 3 * m;
  };
  const auto alb_f = [](int m, double la, double lo) {
    return 0.25 + 0.2 * std::abs(std::sin(la * kDegToRad)) + 0.05 * std::sin((2 * lo + 15 * m) * kDegToRad);
  };
  const earth::EarthMap olr = make_map("olr", 18, 36, 12, olr_f);
  const earth::EarthMap alb = make_map("albedo", 18, 36, 12, alb_f);
  const earth::MonthBlend blend = earth::month_blend(4.2, 12, earth::TimeInterpolation::kLinear);
  ASSERT_GT(blend.weight1, 0.1);
  const Matrix3d rot = rot_z(-1.3) * Eigen::AngleAxisd(0.01, Vector3d::UnitX()).toRotationMatrix();
  const Vector3d rh = unit_at(50, 10), x = rh.unitOrthogonal();
  const Vector3d sun = (rh + 0.8 * rh.cross(x)).normalized();
  const Vector3d n = (std::cos(0.5) * rh + std::sin(0.5) * x).normalized();
  const Vector3d sun_itrf = rot * sun;
  for (auto space : {earth::SpatialInterpolation::kBilinear, earth::SpatialInterpolation::kNearest}) {
    const earth::PairedMonthMap polr(olr, space), palb(alb, space);
    earth::GriddedExitance ex;
    ex.olr = &polr;
    ex.olr_blend = blend;
    ex.albedo = &palb;
    ex.albedo_blend = blend;
    ex.sun_hat_gcrf = sun;
    ex.rot_itrf_from_gcrf = rot;
    // The nearest-cell field is discontinuous at every cell edge: a finer grid is needed.
    const earth::GriddedQuadrature q(space == earth::SpatialInterpolation::kBilinear
                                         ? earth::GriddedResolution{64, 128}
                                         : earth::GriddedResolution{200, 400});
    const Vector3d a = earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q).acceleration_mps2;
    const Vector3d b = brute_force(f.sail, kR715 * rh, n, rot, 0.05, [&](const Vector3d& p) {
      const double lat = std::asin(std::clamp(p.z(), -1.0, 1.0)), lon = std::atan2(p.y(), p.x());
      return olr.value_at(lat, lon, 4.2, space) +
             alb.value_at(lat, lon, 4.2, space) * kSolarFlux1Au_wpm2 * std::max(0.0, p.dot(sun_itrf));
    });
    EXPECT_LT(rel(a, b), space == earth::SpatialInterpolation::kBilinear ? 1e-4 : 1e-3)
        << (space == earth::SpatialInterpolation::kBilinear ? "bilinear" : "nearest");
  }
}

// PairedMonthMap::value against EarthMap::value_at (float storage of exactly representable data).
TEST(GriddedPrp, PairedMapLookupEqualsEarthMap) {
  const earth::EarthMap m = make_map("olr", 18, 36, 12, [](int mo, double la, double lo) {
    return std::ldexp(std::round((200 + la + 0.3 * lo + 7 * mo) * 128), -7);  // 2^-7 steps
  });
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> lat(-90, 90), lon(-400, 400), fm(0, 12);
  for (auto space : {earth::SpatialInterpolation::kBilinear, earth::SpatialInterpolation::kNearest}) {
    const earth::PairedMonthMap p(m, space);
    for (auto time : {earth::TimeInterpolation::kLinear, earth::TimeInterpolation::kNearest})
      for (int i = 0; i < 2000; ++i) {
        const double la = lat(rng), lo = lon(rng), f = fm(rng);
        const double expected = m.value_at(la * kDegToRad, lo * kDegToRad, f, space, time);
        EXPECT_NEAR(p.value(la, lo, earth::month_blend(f, 12, time)), expected, 1e-9 * std::abs(expected));
      }
  }
}

// (c) Convergence. With smooth fields on a 1° grid the error against a fine grid falls with the
// resolution and the default meets 1e-4; the coarse grids are clearly worse (the test would catch
// a default that silently stopped converging).
TEST(GriddedPrp, ErrorDecreasesWithResolutionAndDefaultMeets1e4OnSmoothMaps) {
  Fixture f;
  const earth::EarthMap olr = make_map("olr", 180, 360, 1, [](int, double la, double lo) {
    return 240 + 40 * std::cos(2 * la * kDegToRad) + 15 * std::sin(la * kDegToRad) * std::cos(lo * kDegToRad - 0.5);
  });
  const earth::EarthMap alb = make_map("albedo", 180, 360, 1, [](int, double la, double lo) {
    return 0.3 + 0.2 * std::pow(std::sin(la * kDegToRad), 2) +
           0.05 * std::cos(3 * lo * kDegToRad) * std::cos(la * kDegToRad);
  });
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear),
      palb(alb, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature fine({300, 600}), def(earth::GriddedResolution{}), coarse({4, 8});
  double worst_default = 0.0, worst_coarse = 0.0;
  for (double lat : {0.0, 60.0})
    for (double pca : {0.0, 30.0, 89.0, 90.0, 135.0})
      for (double psi : {20.0, 90.0, 110.0}) {
        const Vector3d rh = unit_at(lat, 25), x = rh.unitOrthogonal();
        earth::GriddedExitance ex;
        ex.olr = &polr;
        ex.albedo = &palb;
        ex.sun_hat_gcrf = std::cos(psi * kDegToRad) * rh + std::sin(psi * kDegToRad) * rh.cross(x);
        const Vector3d n = std::cos(pca * kDegToRad) * rh + std::sin(pca * kDegToRad) * x;
        const Vector3d ref = earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, fine).acceleration_mps2;
        const auto err = [&](const earth::GriddedQuadrature& q) {
          return std::abs(earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q).acceleration_mps2.norm() -
                          ref.norm()) /
                 ref.norm();
        };
        worst_default = std::max(worst_default, err(def));
        worst_coarse = std::max(worst_coarse, err(coarse));
      }
  EXPECT_LT(worst_default, 1e-4);
  EXPECT_GT(worst_coarse, 3.0 * worst_default);
  RecordProperty("worst_default", std::to_string(worst_default));
}

// (d) Symmetries. A zonal map, with r̂ and the Sun in the x–z (meridian) plane: mirroring the
// attitude about that plane mirrors the acceleration. Rotating the whole configuration about the
// pole (positions, attitude, Sun, and the Earth with it) rotates the acceleration, for any map.
TEST(GriddedPrp, MirrorAndRotationSymmetries) {
  Fixture f;
  const earth::EarthMap olr = make_map("olr", 36, 72, 1, [](int, double la, double) { return 200 + la; });
  const earth::EarthMap alb = make_map("albedo", 36, 72, 1, [](int, double la, double) { return 0.3 + 0.002 * la; });
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear),
      palb(alb, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature q(earth::GriddedResolution{});
  earth::GriddedExitance ex;
  ex.olr = &polr;
  ex.albedo = &palb;
  const Vector3d r = kR715 * unit_at(40, 60);
  ex.sun_hat_gcrf = unit_at(-20, 240);  // in the meridian plane of r (longitudes 60° and 240°)
  const Vector3d pole = Vector3d::UnitZ();
  const Vector3d m_hat = pole.cross(r).normalized();  // normal of the meridian plane
  const Matrix3d mirror = Matrix3d::Identity() - 2.0 * m_hat * m_hat.transpose();
  const Vector3d n = Vector3d(0.3, -0.5, 0.8).normalized();
  const Vector3d a = earth::gridded_prp(r, n, f.response, kAc, ex, q).acceleration_mps2;
  const Vector3d am = earth::gridded_prp(r, mirror * n, f.response, kAc, ex, q).acceleration_mps2;
  EXPECT_LT(rel(mirror * am, a), 1e-12);

  // Rotation about the pole, non-zonal map: positions, attitude and Sun turned by Rz(θ) in GCRF,
  // and the Earth turned with them (rot_itrf_from_gcrf · Rz(θ)ᵀ), gives Rz(θ) a.
  const earth::EarthMap olr2 =
      make_map("olr", 36, 72, 1, [](int, double la, double lo) { return 200 + la + 30 * std::sin(lo * kDegToRad); });
  const earth::PairedMonthMap polr2(olr2, earth::SpatialInterpolation::kBilinear);
  const Matrix3d earth0 = rot_z(0.4);
  const Matrix3d turn = rot_z(1.1);
  earth::GriddedExitance e0 = ex, e1 = ex;
  e0.olr = e1.olr = &polr2;
  e0.rot_itrf_from_gcrf = earth0;
  e1.rot_itrf_from_gcrf = earth0 * turn.transpose();
  e1.sun_hat_gcrf = turn * ex.sun_hat_gcrf;
  const Vector3d a0 = earth::gridded_prp(r, n, f.response, kAc, e0, q).acceleration_mps2;
  const Vector3d a1 = earth::gridded_prp(turn * r, turn * n, f.response, kAc, e1, q).acceleration_mps2;
  EXPECT_LT(rel(turn.transpose() * a1, a0), 1e-6);  // the grid itself turns, so only to quadrature error
}

// Continuity where the faces swap (α⊕ through 90°, n̂·r̂ changes sign): the node positions follow
// n̂ continuously (x̂ from n̂, not n̂_out, which would turn the grid by π) and the two arcs of a cut
// ring, which swap lengths about π there, keep equal node counts; so on a rough map the
// acceleration changes by O(ε), not by the quadrature error.
TEST(GriddedPrp, ContinuousWhenTheSailTurnsEdgeOn) {
  Fixture f;
  const earth::EarthMap olr = make_map("olr", 180, 360, 1, [](int, double la, double lo) {
    return 200 + la + 40 * std::sin(7 * lo * kDegToRad) * std::cos(5 * la * kDegToRad);
  });
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature q(earth::GriddedResolution{});
  earth::GriddedExitance ex;
  ex.olr = &polr;
  const Vector3d rh = unit_at(-30, 75), x = rh.unitOrthogonal();
  for (double alt_m : {715e3, 5000e3}) {
    const Vector3d r = (kEarthRadius_m + alt_m) * rh;
    const auto a_at = [&](double pca) {
      return earth::gridded_prp(r, std::cos(pca) * rh + std::sin(pca) * x, f.response, kAc, ex, q).acceleration_mps2;
    };
    const Vector3d below = a_at(kPi / 2 - 1e-9), above = a_at(kPi / 2 + 1e-9);
    // A jump below the quadrature's own error at this resolution (4.9e-5 worst case on smooth
    // fields, README) cannot be told from discretisation error. Release builds measure ~1e-9,
    // the -O2 sanitizer build 6e-6: the node layout on the two sides differs in rounding only.
    EXPECT_LT(rel(above, below), 2e-5) << alt_m;
  }
}

// The interleaved store (InterleavedMonthMaps) changes how the maps are read, not the sum: the
// same acceleration and irradiances as the two maps read apart, at random geometries (lit, dark
// and terminator caps), with other month weights for the albedo; a store of other maps, or month
// pairs that differ, is not used.
TEST(GriddedPrp, InterleavedMapsGiveTheSameSumAsTheMapsApart) {
  Fixture f;
  const auto olr_f = [](int m, double la, double lo) {
    return 230 + 40 * std::cos(2 * la * kDegToRad) + 20 * std::sin(3 * lo * kDegToRad) + 6 * std::sin(la * lo) + m;
  };
  const auto alb_f = [](int m, double la, double lo) {
    return 0.3 + 0.2 * std::sin(la * kDegToRad) * std::cos(lo * kDegToRad) + 0.05 * std::cos(0.7 * la * lo) + 0.01 * m;
  };
  const earth::EarthMap olr = make_map("olr", 180, 360, 12, olr_f), alb = make_map("albedo", 180, 360, 12, alb_f);
  const earth::PairedMonthMap po(olr, earth::SpatialInterpolation::kBilinear, false),
      pa(alb, earth::SpatialInterpolation::kBilinear, false);
  const earth::InterleavedMonthMaps both(po, pa), swapped(pa, po);
  const earth::GriddedQuadrature q({8, 16});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> alt(300e3, 3000e3);
  for (int i = 0; i < 200; ++i) {
    const Vector3d rh = random_unit(rng, g), n = random_unit(rng, g), sun = random_unit(rng, g);
    const double r = kEarthRadius_m + alt(rng);
    earth::GriddedExitance ex;
    ex.olr = &po;
    ex.albedo = &pa;
    ex.olr_blend = {i % 12, (i + 1) % 12, 0.3};
    ex.albedo_blend = {i % 12, (i + 1) % 12, 0.7};
    ex.sun_hat_gcrf = sun;
    ex.rot_itrf_from_gcrf = rot_z(0.1 * i);
    const earth::GriddedPrp apart = earth::gridded_prp(r * rh, n, f.response, kAc, ex, q);
    ex.interleaved = &both;
    const earth::GriddedPrp joint = earth::gridded_prp(r * rh, n, f.response, kAc, ex, q);
    EXPECT_LT(rel(joint.acceleration_mps2, apart.acceleration_mps2), 1e-13) << i;
    EXPECT_NEAR(joint.irradiance_infrared_wpm2, apart.irradiance_infrared_wpm2, 1e-13 * apart.irradiance_infrared_wpm2);
    EXPECT_NEAR(joint.irradiance_albedo_wpm2, apart.irradiance_albedo_wpm2, 1e-13 * apart.irradiance_infrared_wpm2);
    EXPECT_EQ(joint.elements, apart.elements);
    // Not these maps (OLR and albedo swapped), or the albedo from another month pair: read apart.
    ex.interleaved = &swapped;
    EXPECT_EQ(earth::gridded_prp(r * rh, n, f.response, kAc, ex, q).acceleration_mps2, apart.acceleration_mps2) << i;
    ex.albedo_blend = {(i + 1) % 12, (i + 2) % 12, 0.7};
    ex.interleaved = nullptr;
    const earth::GriddedPrp other_month = earth::gridded_prp(r * rh, n, f.response, kAc, ex, q);
    ex.interleaved = &both;
    // (With the cap dark the albedo is off and the store serves the OLR: equal to rounding.)
    EXPECT_LT(
        rel(earth::gridded_prp(r * rh, n, f.response, kAc, ex, q).acceleration_mps2, other_month.acceleration_mps2),
        1e-13)
        << i;
  }
  // Maps prepared without the cell weights refuse the cell scheme.
  earth::GriddedExitance ex;
  ex.olr = &po;
  const earth::GriddedQuadrature cells({16, 32}, earth::GriddedScheme::kCells);
  EXPECT_THROW(earth::gridded_prp(kR715 * Vector3d::UnitX(), Vector3d::UnitX(), f.response, kAc, ex, cells),
               std::invalid_argument);
}

// The terminator through the sub-sail point (Sun angle Ψ = 90°, cos Ψ at rounding level) cuts
// no ring segment: the albedo sum is continuous with the Sun angles just off 90°, where the cut
// η_t (≈ H |cos Ψ|/(1 − H)) is a tiny real segment, and equals the brute-force sphere sum.
TEST(GriddedPrp, TerminatorThroughTheSubSailPointCutsNoSegment) {
  Fixture f;
  const earth::EarthMap alb = make_map("albedo", 2, 4, 1, [](int, double, double) { return 0.3; });
  const earth::PairedMonthMap palb(alb, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature q({8, 16});
  const Vector3d rh = unit_at(20, 50), x = rh.unitOrthogonal(), y = rh.cross(x);
  earth::GriddedExitance ex;
  ex.albedo = &palb;
  for (double pca_deg : {0.0, 70.0, 100.0}) {
    const Vector3d n = std::cos(pca_deg * kDegToRad) * rh + std::sin(pca_deg * kDegToRad) * y;
    const auto at = [&](double d_psi) {
      ex.sun_hat_gcrf = (std::cos(kPi / 2 + d_psi) * rh + std::sin(kPi / 2 + d_psi) * x).normalized();
      return earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q);
    };
    const earth::GriddedPrp mid = at(0.0), plane_only = at(0.3);  // Ψ = 90° + 17°: η_t well inside
    EXPECT_EQ(mid.beta_segments, plane_only.beta_segments - 1) << pca_deg;
    for (double d : {-1e-9, 1e-9})
      EXPECT_LT(rel(at(d).acceleration_mps2, mid.acceleration_mps2), 1e-6) << pca_deg << " " << d;
    const Vector3d b = brute_force(f.sail, kR715 * rh, n, Matrix3d::Identity(), 0.05, [&](const Vector3d& p) {
      return 0.3 * kSolarFlux1Au_wpm2 * std::max(0.0, p.dot(x));
    });
    EXPECT_LT(rel(mid.acceleration_mps2, b), 2e-3) << pca_deg;
  }
}

// Nothing radiates, nothing is evaluated: an albedo-only exitance under a wholly dark cap (Sun
// angle beyond 90° + γm) and no maps at all give a zero acceleration from zero elements; an albedo
// cap half lit evaluates only its lit part's rings (fewer elements than the OLR over the cap).
TEST(GriddedPrp, NoSourceOnTheCapEvaluatesNoElement) {
  Fixture f;
  const earth::EarthMap alb = make_map("albedo", 2, 4, 1, [](int, double, double) { return 0.3; });
  const earth::EarthMap olr = make_map("olr", 2, 4, 1, [](int, double, double) { return 240.0; });
  const earth::PairedMonthMap palb(alb, earth::SpatialInterpolation::kBilinear),
      polr(olr, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature q({8, 16});
  const Vector3d rh = unit_at(-10, 120), x = rh.unitOrthogonal();
  const Vector3d n = std::cos(0.4) * rh + std::sin(0.4) * x;
  earth::GriddedExitance ex;
  ex.albedo = &palb;
  for (double psi_deg : {120.0, 150.0, 180.0}) {  // γm = 25.9° at 715 km: all dark
    ex.sun_hat_gcrf = std::cos(psi_deg * kDegToRad) * rh + std::sin(psi_deg * kDegToRad) * x;
    const earth::GriddedPrp p = earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q);
    EXPECT_EQ(p.elements, 0) << psi_deg;
    EXPECT_EQ(p.acceleration_mps2, Vector3d::Zero()) << psi_deg;
  }
  earth::GriddedExitance none;
  const earth::GriddedPrp p0 = earth::gridded_prp(kR715 * rh, n, f.response, kAc, none, q);
  EXPECT_EQ(p0.elements, 0);
  EXPECT_EQ(p0.acceleration_mps2, Vector3d::Zero());
  ex.sun_hat_gcrf = std::cos(100 * kDegToRad) * rh + std::sin(100 * kDegToRad) * x;
  const earth::GriddedPrp part = earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q);
  ex.albedo = nullptr;
  ex.olr = &polr;
  const earth::GriddedPrp whole = earth::gridded_prp(kR715 * rh, n, f.response, kAc, ex, q);
  EXPECT_GT(part.elements, 0);
  EXPECT_LT(part.elements, whole.elements);
}

TEST(GriddedPrp, RejectsPositionInsideTheEarthAndBadResolutions) {
  Fixture f;
  const earth::GriddedQuadrature q(earth::GriddedResolution{});
  earth::GriddedExitance ex;
  EXPECT_THROW(earth::gridded_prp(Vector3d(1e6, 0, 0), Vector3d::UnitZ(), f.response, kAc, ex, q), std::domain_error);
  EXPECT_THROW(earth::GriddedQuadrature({0, 32}), std::invalid_argument);
  EXPECT_THROW(earth::GriddedQuadrature({16, 2}), std::invalid_argument);
  // The cell rule: orders, split, special rows and the shallow slope out of range.
  const auto cells = [](auto&& edit) {
    earth::GriddedCellRule rule;
    edit(rule);
    return earth::GriddedQuadrature({16, 32}, earth::GriddedScheme::kCells, rule);
  };
  EXPECT_THROW(cells([](earth::GriddedCellRule& r) { r.lat_order = 0; }), std::invalid_argument);
  EXPECT_THROW(cells([](earth::GriddedCellRule& r) { r.special_order = 9; }), std::invalid_argument);
  EXPECT_THROW(cells([](earth::GriddedCellRule& r) { r.special_rows = -1; }), std::invalid_argument);
  EXPECT_THROW(cells([](earth::GriddedCellRule& r) { r.shallow_slope = -1.0; }), std::invalid_argument);
  EXPECT_THROW(cells([](earth::GriddedCellRule& r) { r.shallow_slope = std::nan(""); }), std::invalid_argument);
  EXPECT_NO_THROW(cells([](earth::GriddedCellRule& r) { r.shallow_slope = 0.0; }));
  // A finer lat_order than special_order keeps the finer rule in the hard bands too.
  EXPECT_EQ(cells([](earth::GriddedCellRule& r) { r.lat_order = 6; }).cell_special_rule().t.size(), 6u);
  // No source at all: zero, not NaN.
  const Vector3d a =
      earth::gridded_prp(Vector3d(kR715, 0, 0), Vector3d::UnitX(), f.response, kAc, ex, q).acceleration_mps2;
  EXPECT_EQ(a, Vector3d::Zero());
}

}  // namespace
