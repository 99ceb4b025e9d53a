// Mean elements (astro::mean_elements_over / _one_period) on a propagated J2
// orbit, against theory written here: the energy identity for the short-period
// swing of a, the classical secular node rate, and no secular change of a and i
// under J2.
#include <sailforce/astro/mean_elements.hpp>
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "host_test_support.hpp"

namespace {

using namespace sailforce::test;
namespace astro = sailforce::astro;

constexpr double kRe_m = 6378.1363e3;
constexpr double kJ2 = 1.08263e-3;
constexpr double kA_m = 7093.1363e3;  // the paper's ACS3 orbit, circular, i = 98.249°
constexpr double kInc_rad = 98.2490 * kDeg;

class IdentityLaw final : public sailforce::host::AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::host::AttitudeInput&) const override {
    return Eigen::Matrix3d::Identity();
  }
  std::string name() const override { return "identity"; }
};

struct Track {
  std::vector<double> t;
  std::vector<astro::CartesianState> x;
};

// Point mass + J2 from the real `gravity` plugin, sampled every 60 s (as the
// shipped scenarios).
Track propagate_j2(double days) {
  sailforce::host::PluginRegistry registry;
  registry.load(sailforce::host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  ConfigNode cfg = ConfigNode::table();
  cfg.set("model", ConfigNode::string("gravity"));
  cfg.set("mu_km3_s2", ConfigNode::number(kMu_m3ps2 / 1e9));
  cfg.set("radius_km", ConfigNode::number(kRe_m / 1e3));
  cfg.set("j2", ConfigNode::number(kJ2));
  std::vector<sailforce::host::ForceTerm> forces(1);
  forces[0].model = "gravity";
  forces[0].instance = registry.create("gravity", ConfigView(&cfg, "forces[0] (gravity)"), sailforce::PluginContext{});
  IdentityLaw law;
  sailforce::host::EnvironmentSettings env;
  env.shadow = sailforce::host::Shadow::kNone;
  const double duration = days * kDay_s;
  sailforce::host::Dynamics dyn(forces, law, env, 727012869.184, 69.184, duration);
  sailforce::host::PropagationSettings s;
  s.rel_tol = 1e-12;
  s.abs_tol = 1e-9;
  s.duration_s = duration;
  s.output_step_s = 60.0;
  // Circular state at the ascending node (u = 0), Ω = 0.
  const double v = std::sqrt(kMu_m3ps2 / kA_m);
  const State x0{kA_m, 0.0, 0.0, 0.0, v * std::cos(kInc_rad), v * std::sin(kInc_rad)};
  Track tr;
  const auto res = sailforce::host::propagate(dyn, x0, s, [&](double tt, const State& x) {
    tr.t.push_back(tt);
    tr.x.push_back({Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Vector3d(x[3], x[4], x[5])});
  });
  EXPECT_EQ(res.status, sailforce::host::RunStatus::kCompleted) << res.message;
  return tr;
}

const Track& two_day_track() {
  static const Track tr = propagate_j2(2.0);
  return tr;
}

}  // namespace

// With total energy E + U conserved, a_osc = −μ/(2E) swings with the J2
// potential energy U = (μ J2 R²/r³)(3/2 sin²φ − 1/2). On a circular orbit sin²φ
// = sin²i (1 − cos 2u)/2, so to first order in J2 a_osc − ⟨a⟩ = (3/2)(J2 R²/a)
// sin²i cos 2u: +9.12 km at the node (u = 0).
TEST(MeanElements, ShortPeriodSwingOfAMatchesTheEnergyIdentity) {
  const Track& tr = two_day_track();
  const auto m = astro::mean_elements_one_period(tr.t, tr.x, false, kMu_m3ps2);
  ASSERT_TRUE(m);
  const double a0 = astro::cartesian_to_elements(tr.x.front(), kMu_m3ps2).semi_major_axis_m;
  const double expected = 1.5 * kJ2 * kRe_m * kRe_m / kA_m * std::sin(kInc_rad) * std::sin(kInc_rad);
  EXPECT_NEAR(expected, 9121.0,
              5.0);  // the number quoted above, from the formula
  EXPECT_NEAR((a0 - m->semi_major_axis_m) / expected, 1.0,
              3e-3);  // measured 2.9e-4
  RecordProperty("swing_over_theory_minus_1", std::to_string((a0 - m->semi_major_axis_m) / expected - 1.0));
}

// J2 moves no mean a or i secularly, and turns the node at −(3/2) n J2 (R/p)²
// cos i (Vallado, Eq. 9-41) with the *mean* a. The osculating a swings by 18 km
// and i by 1e-4 rad meanwhile.
TEST(MeanElements, J2OrbitKeepsMeanAAndIAndTurnsTheNodeAtTheSecularRate) {
  const Track& tr = two_day_track();
  const auto first = astro::mean_elements_one_period(tr.t, tr.x, false, kMu_m3ps2);
  const auto last = astro::mean_elements_one_period(tr.t, tr.x, true, kMu_m3ps2);
  ASSERT_TRUE(first && last);
  double a_min = 1e300, a_max = -1e300;
  for (const auto& x : tr.x) {
    const double a = astro::cartesian_to_elements(x, kMu_m3ps2).semi_major_axis_m;
    a_min = std::min(a_min, a);
    a_max = std::max(a_max, a);
  }
  ASSERT_GT(a_max - a_min, 15e3) << "the osculating a must swing for this test to mean anything";
  EXPECT_NEAR(last->semi_major_axis_m, first->semi_major_axis_m, 20.0);
  EXPECT_NEAR(last->inclination_rad, first->inclination_rad, 2e-6);

  const double a = first->semi_major_axis_m;
  const double n = std::sqrt(kMu_m3ps2 / (a * a * a));
  const double rate = -1.5 * n * kJ2 * (kRe_m / a) * (kRe_m / a) * std::cos(first->inclination_rad);
  const double dt = 0.5 * (last->t_start_s + last->t_end_s) - 0.5 * (first->t_start_s + first->t_end_s);
  const double d_raan = std::remainder(last->raan_rad - first->raan_rad, 2 * kPi);
  EXPECT_NEAR(d_raan / (rate * dt), 1.0, 3e-3);  // measured -7.9e-4
  RecordProperty("node_rate_over_theory_minus_1", std::to_string(d_raan / (rate * dt) - 1.0));
  RecordProperty("mean_a_change_m", std::to_string(last->semi_major_axis_m - first->semi_major_axis_m));
  RecordProperty("mean_i_change_rad", std::to_string(last->inclination_rad - first->inclination_rad));
  // A sun-synchronous orbit: the mean eccentricity a circular start acquires
  // stays small.
  EXPECT_LT(first->eccentricity, 2e-3);
}

// The window ends are interpolated: a shift by a fraction of a sample changes
// the mean by far less than the short-period swing.
TEST(MeanElements, WindowEndsAreInterpolatedNotSnappedToSamples) {
  const Track& tr = two_day_track();
  const double period = astro::orbital_period_s(kA_m, kMu_m3ps2);
  const auto m0 = astro::mean_elements_over(tr.t, tr.x, 600.0, 600.0 + period, kMu_m3ps2);
  const auto m1 = astro::mean_elements_over(tr.t, tr.x, 630.0, 630.0 + period, kMu_m3ps2);
  ASSERT_TRUE(m0 && m1);
  EXPECT_NEAR(m1->semi_major_axis_m, m0->semi_major_axis_m, 10.0);
  EXPECT_FALSE(astro::mean_elements_over(tr.t, tr.x, -1.0, period, kMu_m3ps2));
  EXPECT_FALSE(astro::mean_elements_over(tr.t, tr.x, 0.0, 300.0,
                                         kMu_m3ps2));  // 6 samples: too few
}
