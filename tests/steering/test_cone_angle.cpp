// Cone-angle optimisers (model.md §9) against independent computations: brute-force scans,
// a bisection on the hand-derived stationarity condition, and the anchor table of §9.

#include "steering_test_support.hpp"

#include <sailforce/radiation/optics.hpp>
#include <sailforce/steering/cone_angle.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using sailforce::radiation::optical_preset;
using sailforce::steering::ideal_optimal_cone_angle_rad;
using sailforce::steering::OpticalConeAngleOptimizer;
using namespace steering_test;

// Ideal objective in units of a_c/2: 2 cos²α cos(α̃ − α).
double ideal_j(double a, double at) { return 2.0 * std::cos(a) * std::cos(a) * std::cos(at - a); }

// Ideal optimum by brute force: scan of cos²α cos(α̃ − α), then bisection of its derivative's
// non-trivial factor, d/dα[cos²α cos(α̃ − α)] = cos α [cos α sin(α̃ − α) − 2 sin α cos(α̃ − α)],
// which changes sign once in (0, π/2) for α̃ ∈ (0, π): + at 0 (sin α̃), − at π/2 (−2 sin α̃).
double ideal_brute_force(double at) {
  const int scan = 2000;
  int best = 0;
  for (int k = 1; k <= scan; ++k) {
    if (ideal_j(0.5 * kPi * k / scan, at) > ideal_j(0.5 * kPi * best / scan, at)) best = k;
  }
  if (at == 0.0) return 0.0;
  auto h = [at](double a) { return std::cos(a) * std::sin(at - a) - 2.0 * std::sin(a) * std::cos(at - a); };
  double lo = 0.5 * kPi * std::max(best - 1, 0) / scan;
  double hi = 0.5 * kPi * std::min(best + 1, scan) / scan;
  EXPECT_GE(h(lo), 0.0);
  EXPECT_LE(h(hi), 0.0);
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    (h(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(IdealConeAngle, ClosedFormMatchesBruteForceOverAllTargetAngles) {
  for (int i = 0; i <= 1800; ++i) {
    const double at = kPi * i / 1800.0;
    const double expected = i == 1800 ? 0.5 * kPi : ideal_brute_force(at);
    EXPECT_NEAR(ideal_optimal_cone_angle_rad(at), expected, 1e-7) << "alpha_tilde deg " << at / kDeg;
  }
}

TEST(IdealConeAngle, LimitsAndExactValueAtNinetyDegrees) {
  EXPECT_EQ(ideal_optimal_cone_angle_rad(0.0), 0.0);
  EXPECT_EQ(ideal_optimal_cone_angle_rad(-0.1), 0.0);  // clamped
  EXPECT_DOUBLE_EQ(ideal_optimal_cone_angle_rad(kPi), 0.5 * kPi);
  // tan α* = 1/√2 at α̃ = 90° (model.md §9).
  EXPECT_NEAR(ideal_optimal_cone_angle_rad(0.5 * kPi), std::atan(1.0 / std::sqrt(2.0)), 1e-15);
  // Near α̃ = π, tan α* ≈ 6/(4 sin α̃): α* ≈ π/2 − (2/3)(π − α̃).
  const double e = 1e-6;
  EXPECT_NEAR(ideal_optimal_cone_angle_rad(kPi - e), 0.5 * kPi - 2.0 / 3.0 * e, 1e-12);
  // Small α̃: tan α* ≈ 2 sin α̃/6 → α* ≈ α̃/3.
  EXPECT_NEAR(ideal_optimal_cone_angle_rad(1e-8), 1e-8 / 3.0, 1e-20);
}

struct Anchor {
  double alpha_tilde_deg, ideal_alpha_deg, ideal_j, acs3_alpha_deg, acs3_j;
};
// model.md §9 anchor table (J in units of a_c/2). Tolerances: half the last printed digit, plus
// 0.001° on the ACS3 angles: the table was evidently computed with κ rounded to −0.600 (at
// α̃ = 45° that gives 15.2151°, printed 15.22; the exact κ = −0.60048 gives 15.2149°).
constexpr double kAnchorAngleTolDeg = 0.006;
const Anchor kAnchors[] = {
    {0, 0, 2.000, 0, 1.791},           {45, 15.68, 1.616, 15.22, 1.409},  {90, 35.26, 0.770, 35.99, 0.572},
    {120, 51.61, 0.284, 55.70, 0.120}, {135, 60.68, 0.130, 69.43, 0.003},
};

TEST(IdealConeAngle, AnchorTableOfModelSection9) {
  for (const Anchor& a : kAnchors) {
    const double at = a.alpha_tilde_deg * kDeg;
    const double alpha = ideal_optimal_cone_angle_rad(at);
    EXPECT_NEAR(alpha / kDeg, a.ideal_alpha_deg, 0.005) << a.alpha_tilde_deg;
    EXPECT_NEAR(ideal_j(alpha, at), a.ideal_j, 0.0005) << a.alpha_tilde_deg;
  }
}

TEST(OpticalConeAngle, Acs3AnchorTableOfModelSection9) {
  const OpticalConeAngleOptimizer opt(optical_preset("acs3"));
  for (const Anchor& a : kAnchors) {
    const auto r = opt.optimal(a.alpha_tilde_deg * kDeg);
    EXPECT_FALSE(r.feathered) << a.alpha_tilde_deg;
    EXPECT_NEAR(r.cone_angle_rad / kDeg, a.acs3_alpha_deg, kAnchorAngleTolDeg) << a.alpha_tilde_deg;
    EXPECT_NEAR(r.objective, a.acs3_j, 0.0005) << a.alpha_tilde_deg;
  }
}

TEST(OpticalConeAngle, Acs3FeathersBeyondAbout135Point7Degrees) {
  const auto sail = optical_preset("acs3");
  const OpticalConeAngleOptimizer opt(sail);
  const FrontOptics o = front_optics(sail);
  // Brute force: positive optimum at 135.6°, none at 135.8°.
  EXPECT_FALSE(brute_force_optimum(o, 135.6 * kDeg).feathered);
  EXPECT_TRUE(brute_force_optimum(o, 135.8 * kDeg).feathered);
  EXPECT_GT(opt.feather_threshold_rad(), 135.6 * kDeg);
  EXPECT_LT(opt.feather_threshold_rad(), 135.8 * kDeg);
  EXPECT_FALSE(opt.optimal(135.6 * kDeg).feathered);
  for (double deg : {135.8, 140.0, 150.0, 170.0, 180.0}) {
    const auto r = opt.optimal(deg * kDeg);
    EXPECT_TRUE(r.feathered) << deg;
    EXPECT_EQ(r.cone_angle_rad, 0.5 * kPi);
    EXPECT_EQ(r.objective, 0.0);
    EXPECT_EQ(r.cos_cone, 0.0);
    EXPECT_EQ(r.sin_cone, 1.0);
  }
  // At the threshold the interior maximum is J = 0 to rounding: J there is tiny and the
  // brute-force maximum just below it is positive.
  const double thr = opt.feather_threshold_rad();
  EXPECT_GT(brute_force_optimum(o, thr - 1e-6).j, 0.0);
  EXPECT_LE(brute_force_optimum(o, thr + 1e-6).j, 1e-15);
}

// Optimiser vs brute force (dense scan + golden section) on a dense, irregular α̃ sample that
// includes the neighbourhood of the feathering threshold.
void check_against_brute_force(const std::string& preset) {
  const auto sail = optical_preset(preset);
  const OpticalConeAngleOptimizer opt(sail);
  const FrontOptics o = front_optics(sail);
  std::vector<double> targets;
  for (int i = 0; i <= 1500; ++i) targets.push_back(kPi * (i + 0.37 * std::sin(1.0 * i)) / 1500.0);
  const double thr = opt.feather_threshold_rad();
  for (double e : {1e-3, 1e-5, 1e-7, 1e-9}) {
    targets.push_back(thr - e);
    targets.push_back(std::min(kPi, thr + e));
  }
  int flat = 0;
  for (double at : targets) {
    at = std::min(kPi, std::max(0.0, at));
    const auto r = opt.optimal(at);
    const BruteForce bf = brute_force_optimum(o, at);
    SCOPED_TRACE(preset + " alpha_tilde deg " + std::to_string(at / kDeg));
    // The optimiser is never beaten (up to rounding) and reports its own J correctly.
    EXPECT_GE(r.objective, bf.j - 1e-12);
    if (!r.feathered) {
      EXPECT_NEAR(r.objective, objective(o, r.cone_angle_rad, at), 1e-13);
      EXPECT_NEAR(r.cos_cone, std::cos(r.cone_angle_rad), 1e-15);
      EXPECT_NEAR(r.sin_cone, std::sin(r.cone_angle_rad), 1e-15);
    }
    if (bf.feathered || r.feathered) {
      // Either both feather or the maximum is zero to rounding (at the threshold).
      if (bf.feathered != r.feathered) {
        EXPECT_NEAR(r.objective, bf.j, 1e-12);
        ++flat;
      }
      continue;
    }
    if (std::abs(r.cone_angle_rad - bf.alpha) > 1e-6) {
      // Flat maximum (J″ → 0, e.g. the ideal sail near α̃ = π): compare J instead.
      EXPECT_NEAR(r.objective, bf.j, 1e-12);
      ++flat;
    }
  }
  // The flat cases are the exception, not the rule.
  EXPECT_LT(flat, 20) << preset;
}

TEST(OpticalConeAngle, MatchesBruteForceAcs3) { check_against_brute_force("acs3"); }
TEST(OpticalConeAngle, MatchesBruteForceAcs3Literal) { check_against_brute_force("acs3-literal"); }
TEST(OpticalConeAngle, MatchesBruteForceIdeal) { check_against_brute_force("ideal"); }

TEST(OpticalConeAngle, IdealPresetReproducesIdealClosedForm) {
  // With r̃f = sf = 1: N = 2 cos²α, T = 0, so the optical optimum is the ideal one.
  const OpticalConeAngleOptimizer opt(optical_preset("ideal"));
  for (int i = 0; i < 1790; ++i) {
    const double at = kPi * i / 1800.0;
    const auto r = opt.optimal(at);
    EXPECT_FALSE(r.feathered);
    EXPECT_NEAR(r.cone_angle_rad, ideal_optimal_cone_angle_rad(at), 1e-9) << i;
    EXPECT_NEAR(r.objective, ideal_j(r.cone_angle_rad, at), 1e-14);
  }
}

TEST(OpticalConeAngle, SunPointingAtZeroTargetAngle) {
  // α̃ = 0: J = N(α) cos α + T(α) sin α, the force along ŝ, maximal face-on: J = N(0).
  for (const char* p : {"acs3", "acs3-literal", "ideal"}) {
    const auto sail = optical_preset(p);
    const OpticalConeAngleOptimizer opt(sail);
    const auto r = opt.optimal(0.0);
    EXPECT_NEAR(r.cone_angle_rad, 0.0, 1e-9) << p;
    EXPECT_NEAR(r.objective, normal_coefficient(front_optics(sail), 0.0), 1e-14) << p;
  }
}

TEST(OpticalConeAngle, TableAgreesWithConstructionSearchAndCoarseTable) {
  // A coarse table (64 nodes) plus the Newton step still meets the 1e-6 rad target where J is
  // well curved; the by-search path gives the same optimum.
  const auto sail = optical_preset("acs3");
  const OpticalConeAngleOptimizer fine(sail);
  const OpticalConeAngleOptimizer coarse(sail, 64);
  const FrontOptics o = front_optics(sail);
  for (int i = 0; i < 400; ++i) {
    const double at = fine.feather_threshold_rad() * (i + 0.5) / 400.0;
    const BruteForce bf = brute_force_optimum(o, at);
    EXPECT_NEAR(fine.optimal_by_search(at).cone_angle_rad, bf.alpha, 1e-6) << i;
    EXPECT_NEAR(coarse.optimal(at).cone_angle_rad, bf.alpha, 1e-6) << i;
  }
}

// optimal_cos_sin() (no trig: table in tan(α̃/2) of cos α*, sin α*, renormalised, one Newton
// rotation) against the table-free robust search and the brute-force scan of the test support,
// over the whole α̃ range including the feathering threshold and, for "ideal", the fallback
// beyond 0.8π. Bound: 2e-15 in cos α* and sin α* where J is curved (4e-16 measured); where it is
// flat (the ideal sail near α̃ = π) J to 1e-12.
void check_cos_sin_path(const std::string& preset) {
  const auto sail = optical_preset(preset);
  const OpticalConeAngleOptimizer opt(sail);
  const FrontOptics o = front_optics(sail);
  std::vector<double> targets;
  for (int i = 0; i <= 3000; ++i) targets.push_back(kPi * (i + 0.37 * std::sin(1.0 * i)) / 3000.0);
  const double thr = opt.feather_threshold_rad();
  for (double e : {1e-3, 1e-5, 1e-7, 1e-9}) {
    targets.push_back(thr - e);
    targets.push_back(std::min(kPi, thr + e));
  }
  double worst = 0.0;
  int flat = 0;
  for (double at : targets) {
    at = std::min(kPi, std::max(0.0, at));
    const double ca = std::cos(at), sa = at == kPi ? 0.0 : std::sin(at);
    const auto r = opt.optimal_cos_sin(ca, sa);
    const auto ref = opt.optimal_by_search(at);
    const BruteForce bf = brute_force_optimum(o, at);
    SCOPED_TRACE(preset + " alpha_tilde deg " + std::to_string(at / kDeg));
    EXPECT_GE(r.objective, bf.j - 1e-12);
    if (r.feathered || ref.feathered) {
      if (r.feathered != ref.feathered) {
        EXPECT_NEAR(r.objective, ref.objective, 1e-12);
        ++flat;
      } else {
        EXPECT_EQ(r.cos_cone, 0.0);
        EXPECT_EQ(r.sin_cone, 1.0);
      }
      continue;
    }
    EXPECT_NEAR(r.cos_cone * r.cos_cone + r.sin_cone * r.sin_cone, 1.0, 1e-15);
    EXPECT_NEAR(r.objective, objective(o, std::atan2(r.sin_cone, r.cos_cone), at), 1e-13);
    const double err = std::max(std::abs(r.cos_cone - ref.cos_cone), std::abs(r.sin_cone - ref.sin_cone));
    if (std::abs(ref.cone_angle_rad - bf.alpha) > 1e-6 || err > 1e-9) {
      // Flat maximum (J″ → 0): the search itself is only good to J.
      EXPECT_NEAR(r.objective, ref.objective, 1e-12);
      ++flat;
      continue;
    }
    worst = std::max(worst, err);
  }
  EXPECT_LT(flat, 20) << preset;
  EXPECT_LE(worst, 2e-15) << preset;
  std::printf("%s: optimal_cos_sin vs search: max %.3g, flat cases %d\n", preset.c_str(), worst, flat);
}

TEST(OpticalConeAngle, CosSinPathMatchesSearchAcs3) { check_cos_sin_path("acs3"); }
TEST(OpticalConeAngle, CosSinPathMatchesSearchAcs3Literal) { check_cos_sin_path("acs3-literal"); }
TEST(OpticalConeAngle, CosSinPathMatchesSearchIdeal) { check_cos_sin_path("ideal"); }

TEST(OpticalConeAngle, RejectsTinyTable) {
  EXPECT_THROW(OpticalConeAngleOptimizer(optical_preset("acs3"), 8), std::invalid_argument);
}

TEST(OpticalConeAngle, NanTargetGivesNan) {
  const OpticalConeAngleOptimizer opt(optical_preset("acs3"));
  EXPECT_TRUE(std::isnan(opt.optimal(std::nan("")).cone_angle_rad));
  EXPECT_TRUE(std::isnan(ideal_optimal_cone_angle_rad(std::nan(""))));
}

// The feathering switch (a law's frozen side). Past the threshold the interior side must be the
// continued local maximum: checked on the test's own McInnes objective (steering_test_support),
// dJ/dα ≈ 0 by a central difference and a maximum by its neighbours, not against the optimiser.
using Side = OpticalConeAngleOptimizer::FeatherSide;

OpticalConeAngleOptimizer::ConeCosSin at_side(const OpticalConeAngleOptimizer& opt, double at, Side side) {
  return opt.optimal_cos_sin(std::cos(at), std::sin(at), side);
}

void check_interior_continuation(const std::string& preset) {
  const auto sail = optical_preset(preset);
  const OpticalConeAngleOptimizer opt(sail);
  const FrontOptics o = front_optics(sail);
  ASSERT_TRUE(opt.has_feather_switch()) << preset;
  const double thr = opt.feather_threshold_rad();
  // Below the threshold every side but "feathered" is the global optimum, bit for bit.
  for (int k = 0; k < 400; ++k) {
    const double at = thr * (k + 0.5) / 400.0;
    const auto d = opt.optimal_cos_sin(std::cos(at), std::sin(at));
    const auto in = at_side(opt, at, Side::kInterior);
    EXPECT_EQ(in.cos_cone, d.cos_cone) << preset << " " << at;
    EXPECT_EQ(in.sin_cone, d.sin_cone) << preset << " " << at;
    EXPECT_FALSE(in.feathered);
  }
  // Past it: a regular local maximum with J < 0 (up to 2.3°, short of where the maximum merges
  // with a minimum, ≈ 3.4° past α̃_f for "acs3"), then continuous everywhere: no jump between
  // samples 0.086° apart (near the fold α* moves like the square root of the distance to it).
  const double h = 1e-5;
  const auto alpha_at = [&](double at) {
    const auto r = at_side(opt, at, Side::kInterior);
    EXPECT_FALSE(r.feathered) << preset << " " << at / kDeg;
    return std::atan2(r.sin_cone, r.cos_cone);
  };
  double prev_alpha = alpha_at(thr - 1e-9);
  for (int k = 1; k <= 400; ++k) {
    const double at = thr + 0.6 * k / 400.0;
    const double alpha = alpha_at(at);
    if (at < thr + 0.04) {
      const double j0 = objective(o, alpha, at), jm = objective(o, alpha - h, at), jp = objective(o, alpha + h, at);
      EXPECT_NEAR((jp - jm) / (2 * h), 0.0, 1e-9) << preset << " α̃ = " << at / kDeg;
      EXPECT_GT(j0, jm) << preset << " " << at / kDeg;
      EXPECT_GT(j0, jp) << preset << " " << at / kDeg;
      EXPECT_LT(j0, 0.0) << preset << " " << at / kDeg;
      EXPECT_NEAR(at_side(opt, at, Side::kInterior).objective, j0, 1e-12);
    }
    EXPECT_LT(std::abs(alpha - prev_alpha), 0.05) << preset << " " << at / kDeg;
    prev_alpha = alpha;
  }
  // Feathered side: edge-on to the light whatever α̃.
  for (double at : {thr - 0.2, thr, thr + 0.2}) {
    const auto f = at_side(opt, at, Side::kFeathered);
    EXPECT_TRUE(f.feathered);
    EXPECT_EQ(f.cos_cone, 0.0);
    EXPECT_EQ(f.sin_cone, 1.0);
  }
}

TEST(FeatherSwitch, InteriorSideContinuesTheMaximumAcs3) { check_interior_continuation("acs3"); }
TEST(FeatherSwitch, InteriorSideContinuesTheMaximumAcs3Literal) { check_interior_continuation("acs3-literal"); }

TEST(FeatherSwitch, SwitchingFunctionChangesSignWhereTheOptimumFeathers) {
  for (const char* preset : {"acs3", "acs3-literal"}) {
    const OpticalConeAngleOptimizer opt(optical_preset(preset));
    const double thr = opt.feather_threshold_rad();
    EXPECT_NEAR(opt.feather_switching_function(std::cos(thr), std::sin(thr)), 0.0, 1e-14) << preset;
    for (int k = 0; k <= 2000; ++k) {
      const double at = kPi * k / 2000.0;
      if (std::abs(at - thr) < 1e-9) continue;
      const double g = opt.feather_switching_function(std::cos(at), std::sin(at));
      EXPECT_EQ(g > 0.0, at < thr) << preset << " " << at / kDeg;
      EXPECT_EQ(opt.optimal_cos_sin(std::cos(at), std::sin(at)).feathered, !(g > 0.0)) << preset << " " << at / kDeg;
    }
  }
}

TEST(FeatherSwitch, IdealOpticsHaveNone) {
  const OpticalConeAngleOptimizer opt(optical_preset("ideal"));
  EXPECT_FALSE(opt.has_feather_switch());
  // Every side is then the global optimum.
  for (double deg : {30.0, 120.0, 170.0}) {
    const auto d = opt.optimal_cos_sin(std::cos(deg * kDeg), std::sin(deg * kDeg));
    const auto f = at_side(opt, deg * kDeg, Side::kFeathered);
    EXPECT_EQ(f.cos_cone, d.cos_cone);
    EXPECT_EQ(f.sin_cone, d.sin_cone);
  }
}

}  // namespace
