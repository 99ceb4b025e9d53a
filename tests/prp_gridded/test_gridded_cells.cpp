// The cell quadrature of the gridded PRP (GriddedScheme::kCells): Eq. 18 for a uniform Earth,
// the accuracy program on the shipped CERES maps against a converged evaluation (with the
// refinement study that shows it converged and the ring scheme as an independent check), and
// the cell-mean Earth ("cell") against an independent element sum.

#include <sailforce/constants.hpp>
#include <sailforce/earth/gridded_prp.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gridded_test_support.hpp"

namespace {

using namespace sailforce;
using namespace gridded_test;
using Eigen::Vector3d;

const earth::GriddedQuadrature& cells() {
  static const earth::GriddedQuadrature q({16, 32}, earth::GriddedScheme::kCells);
  return q;
}

// A uniform 1° OLR map (237.5 W/m²), the only source, and the ACS3 sail's response.
struct UniformEarth {
  earth::EarthMap olr = make_map("olr", 180, 360, 1, [](int, double, double) { return 237.5; });
  earth::PairedMonthMap polr{olr, earth::SpatialInterpolation::kBilinear};
  earth::GriddedExitance ex = exitance(polr);
  radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset("acs3"));
  UniformEarth() = default;
  UniformEarth(const UniformEarth&) = delete;  // ex points into this object
  UniformEarth& operator=(const UniformEarth&) = delete;

 private:
  static earth::GriddedExitance exitance(const earth::PairedMonthMap& m) {
    earth::GriddedExitance e;
    e.olr = &m;
    return e;
  }
};

// OLR 150–300 W/m² and albedo 0–0.7, every 1° cell drawn from rng: the maps' kinks (bilinear)
// or steps (cell means) at full contrast.
struct RandomMaps {
  earth::EarthMap olr, alb;
};
RandomMaps random_maps(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  earth::EarthMap olr = make_map("olr", 180, 360, 1, [&](int, double, double) { return 150 + 150 * u(rng); });
  earth::EarthMap alb = make_map("albedo", 180, 360, 1, [&](int, double, double) { return 0.7 * u(rng); });
  return {std::move(olr), std::move(alb)};
}

// (a) A uniform 1° OLR map: Eq. 18 with S = OLR at random positions and attitudes (both faces
// in), across the edge-on boundary α⊕ + φ = π/2, over the poles and with the cap's edge near a
// pole, at 715 km (the paper's altitude) to 2e-5 (measured worst 8e-6; 1.4e-4 with lat_order
// latitudes in every row band, at attitudes where the sail plane's trace runs nearly along the
// latitude lines under the sail: GriddedCellRule::special_rows, shallow_slope); from 300 to 5000 km to 1e-4 (the error
// grows as the altitude falls towards the cell size). The error is relative to |a|, or to 1e-3 of the nadir value where
// the faces nearly cancel. The ring scheme meets 1e-6 here (test_gridded_prp.cpp); the cell scheme is the one that is
// right on the real maps.
TEST(GriddedCells, UniformEarthReproducesEq18) {
  const UniformEarth uniform;
  const earth::GriddedExitance& ex = uniform.ex;
  const radiation::SailResponse& resp = uniform.resp;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> alt(300e3, 5000e3);
  double worst715 = 0.0, worst_any = 0.0;
  const auto check = [&](const Vector3d& r, const Vector3d& n, double bound, double& worst) {
    const Vector3d a = earth::gridded_prp(r, n, resp, kAc, ex, cells()).acceleration_mps2;
    const Vector3d b = radiation::spherical_prp(r, n, resp, 237.5, kAc).acceleration_mps2;
    // Relative to |b|, or to the nadir value where b nearly vanishes (edge-on, faces cancel).
    const double nadir = radiation::spherical_prp(r, r.normalized(), resp, 237.5, kAc).acceleration_mps2.norm();
    const double e = (a - b).norm() / std::max(b.norm(), 1e-3 * nadir);
    worst = std::max(worst, e);
    EXPECT_LT(e, bound) << "r " << r.transpose() << " n " << n.transpose();
  };
  double worst_polar = 0.0;
  const auto draw = [&]() { return random_unit(rng, g); };
  for (int i = 0; i < 200; ++i) {
    const Vector3d rh = draw(), n = draw();
    const bool polar = std::abs(rh.z()) > std::cos(6.0 * kDegToRad);
    check(kR715 * rh, n, 2e-5, polar ? worst_polar : worst715);
  }
  for (double lat : {84.0, 88.0, 90.0, -89.5})
    for (double dn : {-30.0, 0.0, 45.0})
      check(kR715 * unit_at(lat, 10), unit_at(lat - 30 + dn, 40 + dn), 2e-5, worst_polar);
  // Caps whose edge passes near a pole.
  const double gam = std::acos(kEarthRadius_m / kR715) / kDegToRad;
  for (double d : {-3.0, -0.3, 0.0, 0.3, 3.0})
    for (int k = 0; k < 4; ++k) check(kR715 * unit_at(90 - gam + d, 10 + 30 * k), draw(), 2e-5, worst_polar);
  const double phi = std::asin(kEarthRadius_m / kR715);
  const Vector3d rh = unit_at(20, 30), x = rh.unitOrthogonal();
  for (double p : {0.0, 0.5, kPi / 2 - phi - 1e-6, kPi / 2 - phi + 1e-6, kPi / 2, kPi / 2 + phi - 1e-6, 3.0})
    check(kR715 * rh, std::cos(p) * rh + std::sin(p) * x, 2e-5, worst715);
  for (int i = 0; i < 30; ++i) {
    const double h = alt(rng);
    const Vector3d u = draw(), n = draw();
    check((kEarthRadius_m + h) * u, n, 1e-4, worst_any);
  }
  RecordProperty("worst_715km", std::to_string(worst715));
  RecordProperty("worst_715km_polar", std::to_string(worst_polar));
  RecordProperty("worst_300_5000km", std::to_string(worst_any));
}

// (a″) Grids other than 1°: the rule's thresholds are in columns (the corrections' clearance, the
// kink correction's Taylor radius), so a uniform Earth on a 2° and a 0.5° grid, at random
// positions and attitudes at 715 km (2°: the sail 3.2 columns up, the kinks under it by Gauss
// pieces; 0.5°: 12.8, all corrected) and over the poles: within 1e-4 and 5e-6 of Eq. 18.
TEST(GriddedCells, UniformEarthOnOtherGridsReproducesEq18) {
  for (const double cell_deg : {2.0, 0.5}) {
    const int nlat = static_cast<int>(180 / cell_deg), nlon = 2 * nlat;
    const earth::EarthMap olr = make_map("olr", nlat, nlon, 1, [](int, double, double) { return 237.5; });
    const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear);
    earth::GriddedExitance ex;
    ex.olr = &polr;
    const radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset("acs3"));
    std::mt19937_64 rng(17);
    std::normal_distribution<double> g;
    double worst = 0.0;
    for (int i = 0; i < 40; ++i) {
      const Vector3d rh = i < 36 ? random_unit(rng, g) : unit_at(i % 2 ? 88.0 : -89.5, 10.0 * i);
      const Vector3d n = random_unit(rng, g);
      const Vector3d a = earth::gridded_prp(kR715 * rh, n, resp, kAc, ex, cells()).acceleration_mps2;
      const Vector3d b = radiation::spherical_prp(kR715 * rh, n, resp, 237.5, kAc).acceleration_mps2;
      const double nadir = radiation::spherical_prp(kR715 * rh, rh, resp, 237.5, kAc).acceleration_mps2.norm();
      const double e = (a - b).norm() / std::max(b.norm(), 1e-3 * nadir);
      worst = std::max(worst, e);
      // Measured 6.6e-5 (2°: the stencil's h⁶ term 64× the 1° one's) and 9.5e-7 (0.5°).
      EXPECT_LT(e, cell_deg > 1.0 ? 1e-4 : 5e-6) << cell_deg << "° grid, geometry " << i;
    }
    RecordProperty(cell_deg > 1 ? "worst_2deg" : "worst_half_deg", std::to_string(worst));
  }
}

// (a′) The same uniform Earth with the kinks on the map's seam: over the pole the latitude lines
// are full circles, and the sail plane's trace crosses them next to the first and last columns
// (lon0 = −179.5°, the seam at ±180°), where a line's band nodes wrap round (−1 ≡ nlon − 1).
// Stepping the sail's longitude by a fifth of a cell walks the kinks through the columns on both
// sides of the seam; each step must reproduce Eq. 18 as the random geometries do, and the same
// geometry turned 90° in longitude (no seam near the kinks).
TEST(GriddedCells, KinksAcrossTheMapSeamReproduceEq18) {
  const UniformEarth uniform;
  earth::GriddedExitance ex = uniform.ex;  // the albedo below joins it
  const radiation::SailResponse& resp = uniform.resp;
  const Eigen::AngleAxisd quarter(kPi / 2, Vector3d::UnitZ());
  for (double lat : {86.0, 89.0})
    for (double tilt : {35.0, 60.0})
      for (int step = -5; step <= 5; ++step) {
        const double lon = 180.0 + 0.2 * step;
        const Vector3d r = kR715 * unit_at(lat, lon), n = unit_at(lat - tilt, lon + 90.0);
        const Vector3d a = earth::gridded_prp(r, n, resp, kAc, ex, cells()).acceleration_mps2;
        const Vector3d b = radiation::spherical_prp(r, n, resp, 237.5, kAc).acceleration_mps2;
        const Vector3d a90 =
            quarter.inverse() * earth::gridded_prp(quarter * r, quarter * n, resp, kAc, ex, cells()).acceleration_mps2;
        EXPECT_LT((a - b).norm(), 2e-5 * b.norm()) << "lat " << lat << " tilt " << tilt << " lon " << lon;
        EXPECT_LT((a - a90).norm(), 2e-5 * b.norm()) << "lat " << lat << " tilt " << tilt << " lon " << lon;
      }
  // Two kinks of one full-circle line on either side of the seam, from the two ends of the
  // longitude range: the sail plane's trace, whose axis is at +180°, and the albedo terminator,
  // whose axis is at −90° + δ (its crossings at −180° + δ and δ); their band nodes overlap across
  // the seam (node −1 is node 359). Against every cell by Gauss pieces (no stencil, no band).
  const earth::EarthMap alb = make_map("albedo", 180, 360, 1, [](int, double, double) { return 0.3; });
  const earth::PairedMonthMap palb(alb, earth::SpatialInterpolation::kBilinear);
  ex.albedo = &palb;
  const earth::GriddedQuadrature all_gauss({16, 32}, earth::GriddedScheme::kCells, {4, 4, 6, false});
  for (double delta : {-1.3, -0.7, -0.2, 0.2, 0.7, 1.3})
    for (double lat_n : {-20.0, 0.0, 25.0}) {
      ex.sun_hat_gcrf = unit_at(0.0, -90.0 + delta);
      const Vector3d r = kR715 * unit_at(89.0, 180.0), n = unit_at(lat_n, 180.0);
      const Vector3d a = earth::gridded_prp(r, n, resp, kAc, ex, cells()).acceleration_mps2;
      const Vector3d c = earth::gridded_prp(r, n, resp, kAc, ex, all_gauss).acceleration_mps2;
      EXPECT_LT((a - c).norm(), 2e-5 * c.norm()) << "δ " << delta << ", normal's latitude " << lat_n;
    }
}

// (b) The accuracy program's hard geometries on the shipped January maps: the default against a
// converged evaluation (every cell by 6-node Gauss pieces, 4 × 4 Gauss latitudes per row band),
// which a coarser all-Gauss rule (3 × 2, 4 nodes) reproduces to 1e-7, and which the ring
// scheme at 400 × 800 confirms to its own (slower) convergence.
TEST(GriddedCells, AccuracyProgramWithin1e4OfConverged) {
  const std::string share = std::string(SAILFORCE_SOURCE_DIR) + "/share/";
  const earth::EarthMap olr = earth::EarthMap::load(share + earth::kShippedOlrMap);
  const earth::EarthMap alb = earth::EarthMap::load(share + earth::kShippedAlbedoMap);
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear),
      palb(alb, earth::SpatialInterpolation::kBilinear);
  const earth::GriddedQuadrature conv({16, 32}, earth::GriddedScheme::kCells, {4, 4, 6, false});
  const earth::GriddedQuadrature half({16, 32}, earth::GriddedScheme::kCells, {3, 2, 4, false});
  const earth::GriddedQuadrature rings({400, 800});
  const radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset("acs3"));
  earth::GriddedExitance ex;
  ex.olr = &polr;
  ex.albedo = &palb;
  ex.olr_blend = ex.albedo_blend =
      earth::month_blend(earth::fractional_month_from_utc_seconds(727012800.0), 12, earth::TimeInterpolation::kLinear);
  double worst = 0.0, worst_half = 0.0, worst_rings = 0.0;
  const double subs[3][2] = {{45.0, 100.0}, {0.0, 0.0}, {-70.0, -60.0}};
  for (const auto& sp : subs) {
    const Vector3d rh = unit_at(sp[0], sp[1]);
    const Vector3d x = (std::abs(rh.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).cross(rh).normalized();
    const Vector3d y = rh.cross(x);
    for (double pca : {1.0, 25.9, 26.0, 70.0, 89.0, 90.0, 154.1, 179.0})
      for (double psi : {20.0, 90.0, 125.0}) {
        const Vector3d n = (std::cos(pca * kDegToRad) * rh + std::sin(pca * kDegToRad) * (0.6 * x + 0.8 * y));
        ex.sun_hat_gcrf = std::cos(psi * kDegToRad) * rh + std::sin(psi * kDegToRad) * x;
        const auto a = [&](const earth::GriddedQuadrature& q) {
          return earth::gridded_prp(kR715 * rh, n.normalized(), resp, kAc, ex, q).acceleration_mps2;
        };
        const Vector3d ref = a(conv);
        const double e = rel(a(cells()), ref);
        worst = std::max(worst, e);
        worst_half = std::max(worst_half, rel(a(half), ref));
        worst_rings = std::max(worst_rings, rel(a(rings), ref));
        EXPECT_LT(e, 1e-4) << "sub-sail " << sp[0] << "/" << sp[1] << ", pca " << pca << ", Sun angle " << psi;
      }
  }
  // Random positions, attitudes and Sun directions (the grid above misses the attitudes where
  // the sail plane's trace runs along a latitude line under the sail).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> nd;
  const auto draw = [&]() { return random_unit(rng, nd); };
  for (int i = 0; i < 30; ++i) {
    const Vector3d rh = draw(), n = draw();
    ex.sun_hat_gcrf = draw();
    const auto a = [&](const earth::GriddedQuadrature& q) {
      return earth::gridded_prp(kR715 * rh, n, resp, kAc, ex, q).acceleration_mps2;
    };
    const Vector3d ref = a(conv);
    const double e = rel(a(cells()), ref);
    worst = std::max(worst, e);
    worst_half = std::max(worst_half, rel(a(half), ref));
    EXPECT_LT(e, 1e-4) << "random geometry " << i << ": r̂ " << rh.transpose() << ", n̂ " << n.transpose();
  }
  EXPECT_LT(worst_half, 1e-6);   // the reference has converged
  EXPECT_LT(worst_rings, 5e-5);  // an independent scheme agrees
  RecordProperty("worst", std::to_string(worst));
  RecordProperty("worst_half", std::to_string(worst_half));
  RecordProperty("worst_rings", std::to_string(worst_rings));
}

// The default cell scheme against the same rule with one correction off (`off_rule`: Gauss
// pieces where the default corrects) and against every cell by Gauss pieces, on maps whose every
// cell is random (RandomMaps), at the geometries a test gives: the worst of either difference,
// and the kernel evaluations of both.
class AgainstGaussPieces {
 public:
  AgainstGaussPieces(unsigned seed, const earth::GriddedCellRule& off_rule)
      : rng(seed), maps_(random_maps(rng)), pieces_({16, 32}, earth::GriddedScheme::kCells, off_rule) {
    ex.olr = &polr_;
    ex.albedo = &palb_;
  }
  Vector3d draw() { return random_unit(rng, nd_); }
  // The corrected evaluation's difference to the one without the correction.
  double pair(const Vector3d& r, const Vector3d& n) {
    const earth::GriddedPrp on = earth::gridded_prp(r, n, resp_, kAc, ex, cells());
    const earth::GriddedPrp off = earth::gridded_prp(r, n, resp_, kAc, ex, pieces_);
    elements_on += on.elements;
    elements_off += off.elements;
    return rel(on.acceleration_mps2, off.acceleration_mps2);
  }
  // pair() within pair_bound and the corrected evaluation within 1e-4 of all Gauss pieces.
  void check(const Vector3d& r, const Vector3d& n, double pair_bound, const std::string& what) {
    const double p = pair(r, n);
    const Vector3d on = earth::gridded_prp(r, n, resp_, kAc, ex, cells()).acceleration_mps2;
    const double e = rel(on, earth::gridded_prp(r, n, resp_, kAc, ex, all_gauss_).acceleration_mps2);
    worst_pair = std::max(worst_pair, p);
    worst_ref = std::max(worst_ref, e);
    EXPECT_LT(p, pair_bound) << what;
    EXPECT_LT(e, 1e-4) << what;
  }
  // Random positions, attitudes and Sun directions from 300 to 5000 km (caps of 17° to 70°).
  void check_random(int count, double pair_bound) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < count; ++i) {
      const double altitude_m = 300e3 * std::pow(5000.0 / 300.0, u(rng));
      const Vector3d r = (kEarthRadius_m + altitude_m) * draw(), n = draw();
      ex.sun_hat_gcrf = draw();
      check(r, n, pair_bound, "geometry " + std::to_string(i) + " at " + std::to_string(altitude_m / 1e3) + " km");
    }
  }

  std::mt19937_64 rng;
  earth::GriddedExitance ex;
  double worst_pair = 0.0, worst_ref = 0.0;
  long elements_on = 0, elements_off = 0;

 private:
  RandomMaps maps_;
  earth::PairedMonthMap polr_{maps_.olr, earth::SpatialInterpolation::kBilinear};
  earth::PairedMonthMap palb_{maps_.alb, earth::SpatialInterpolation::kBilinear};
  earth::GriddedQuadrature pieces_;
  earth::GriddedQuadrature all_gauss_{{16, 32}, earth::GriddedScheme::kCells, {3, 2, 4, false}};
  radiation::SailResponse resp_ = radiation::sail_response(radiation::optical_preset("acs3"));
  std::normal_distribution<double> nd_;
};

// (b′) The horizon end correction (GriddedCellRule::horizon_ends) against the Gauss pieces it
// replaces, on maps whose every cell is random (OLR 150–300 W/m², albedo 0–0.7: the bilinear
// kinks at full contrast right at the horizon), at random positions, attitudes and Sun
// directions from 300 to 5000 km (caps of 17° to 70°): the two treatments of the same crossings
// agree to 3e-7 of |a| (measured 6e-8), the corrected one is within 1e-4 of every cell by Gauss
// pieces (as the uniform Earth's from 300 km: the scheme's own error grows as the altitude falls
// towards the cell size), and the correction takes fewer kernel evaluations (it is in use).
TEST(GriddedCells, HorizonEndCorrectionAgreesWithGaussPiecesAtTheHorizon) {
  earth::GriddedCellRule gauss_ends;
  gauss_ends.horizon_ends = false;
  AgainstGaussPieces t(23, gauss_ends);
  t.check_random(24, 3e-7);
  EXPECT_LT(t.elements_on, t.elements_off);
  std::ostringstream os;
  os << std::scientific << t.worst_pair << " " << t.worst_ref;
  RecordProperty("worst_pair_ref", os.str());
}

// (b″) The kink correction (GriddedCellRule::kink_ends) against the Gauss pieces it replaces where
// a line crosses the sail plane or the terminator, on the random maps of (b′), at random
// geometries from 300 to 5000 km and with the sail plane through the sub-sail point (where the
// kernel changes on the scale of the altitude, and the jump across the plane is largest) at 400
// and 715 km, each with the Sun at 60° and 95° from the zenith (the terminator across the cap):
// within 1e-4 of every cell by Gauss pieces (as (b′)), within 3e-5 of the Gauss pieces (measured
// 1.1e-5 at 400 km, where both are ≈ 5e-5 from a converged evaluation, the corrected one mostly
// the closer; 2e-4 when the correction is also used where the jump's Taylor series converges
// slowly, kKinkEndMinRadius = 0), and fewer kernel evaluations.
TEST(GriddedCells, KinkCorrectionAgreesWithGaussPiecesAtTheSailPlaneAndTerminator) {
  earth::GriddedCellRule gauss_kinks;
  gauss_kinks.kink_ends = false;
  AgainstGaussPieces t(29, gauss_kinks);
  t.check_random(24, 3e-5);
  for (const double altitude_m : {400e3, 715e3})
    for (const double pca : {80.0, 86.0, 89.0, 90.0})
      for (const double sun_deg : {60.0, 95.0}) {
        const Vector3d rh = unit_at(-1.2 + pca / 10, 40 + pca), x = rh.unitOrthogonal(), y = rh.cross(x);
        const double a = pca * kDegToRad, s = sun_deg * kDegToRad;
        t.ex.sun_hat_gcrf = std::cos(s) * rh + std::sin(s) * (0.6 * x + 0.8 * y);
        t.check((kEarthRadius_m + altitude_m) * rh, std::cos(a) * rh + std::sin(a) * x, 3e-5,
                "plane under the sail, α⊕ " + std::to_string(pca) + "° at " + std::to_string(altitude_m / 1e3) +
                    " km, Sun at " + std::to_string(sun_deg) + "°");
      }
  // The terminator alone across the cap (the sail plane clear of it, α⊕ = 0), lit on either
  // side, where the albedo kernel vanishes linearly and the correction is small: the two
  // treatments agree closely.
  double worst_terminator = 0.0;
  for (const double sun_deg : {70.0, 85.0, 90.0, 95.0, 110.0})
    for (const double east : {1.0, -1.0}) {  // the lit side west or east of the terminator
      const Vector3d rh = unit_at(35, 130), north = (Vector3d::UnitZ() - rh.z() * rh).normalized();
      const double s = sun_deg * kDegToRad;
      t.ex.sun_hat_gcrf = std::cos(s) * rh + std::sin(s) * (0.6 * north + 0.8 * east * rh.cross(north).normalized());
      worst_terminator = std::max(worst_terminator, t.pair(kR715 * rh, rh));
    }
  EXPECT_LT(worst_terminator, 3e-6);  // measured 9.3e-7; 1.6e-5 with the dark side's sign flipped
  EXPECT_LT(t.elements_on, t.elements_off);
  std::ostringstream os;
  os << std::scientific << t.worst_pair << " " << t.worst_ref << " " << worst_terminator;
  RecordProperty("worst_pair_ref_terminator", os.str());
}

// (c) The cell-mean Earth: each 1° cell a uniform emitter (a rough random field, OLR and albedo,
// a rotated Earth), against a brute-force 0.05° midpoint sum whose elements never straddle a
// cell edge, with the map values from EarthMap::value_at (nearest cell).
TEST(GriddedCells, CellMeanEarthMatchesElementSum) {
  std::mt19937_64 rng(5);
  const RandomMaps maps = random_maps(rng);
  const earth::EarthMap &olr = maps.olr, &alb = maps.alb;
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kNearest),
      palb(alb, earth::SpatialInterpolation::kNearest);
  const radiation::OpticalSail sail = radiation::optical_preset("acs3");
  const radiation::SailResponse resp = radiation::sail_response(sail);
  const Eigen::Matrix3d rot = rot_z(0.3);
  for (const auto& [lat, pca, psi] : {std::array<double, 3>{35.0, 40.0, 60.0}, {-10.0, 80.0, 95.0}}) {
    const Vector3d rh = unit_at(lat, 20), x = rh.unitOrthogonal();
    const Vector3d n = std::cos(pca * kDegToRad) * rh + std::sin(pca * kDegToRad) * x;
    const Vector3d sun = std::cos(psi * kDegToRad) * rh + std::sin(psi * kDegToRad) * rh.cross(x);
    earth::GriddedExitance ex;
    ex.olr = &polr;
    ex.albedo = &palb;
    ex.sun_hat_gcrf = sun;
    ex.rot_itrf_from_gcrf = rot;
    const Vector3d a = earth::gridded_prp(kR715 * rh, n, resp, kAc, ex, cells()).acceleration_mps2;
    const Vector3d sun_itrf = rot * sun;
    const Vector3d b = brute_force(sail, kR715 * rh, n, rot, 0.05, [&](const Vector3d& p) {
      const double la = std::asin(std::clamp(p.z(), -1.0, 1.0)), lo = std::atan2(p.y(), p.x());
      const auto nearest = earth::SpatialInterpolation::kNearest;
      return olr.value_at(la, lo, 0.0, nearest) +
             alb.value_at(la, lo, 0.0, nearest) * kSolarFlux1Au_wpm2 * std::max(0.0, p.dot(sun_itrf));
    });
    EXPECT_LT(rel(a, b), 1e-4) << "sub-sail lat " << lat << ", pca " << pca;
    RecordProperty("err_lat_" + std::to_string(static_cast<int>(lat)), std::to_string(rel(a, b)));
  }
}

}  // namespace
