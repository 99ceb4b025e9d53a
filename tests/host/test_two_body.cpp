// Two-body propagation through the real host: the `gravity` plugin loaded by the PluginRegistry
// from the build tree, Dynamics and propagate() with every integrator. Reference values are the
// two-body invariants (energy, angular momentum), the Keplerian period and an analytic Kepler
// solution written here (Newton on Kepler's equation), never the propagator's own output.
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "host_test_support.hpp"

namespace {

using namespace sailforce::test;

constexpr double kTt0_s = 727012869.184;  // 2023-01-15T00:00:00 UTC as TT s since J2000 (any epoch works)

// ---------------------------------------------------------------------------------------------
// Independent two-body mechanics.

struct Orbit {
  double a_m, e, i_rad, raan_rad, argp_rad, m0_rad;
};

// A moderately eccentric LEO (perigee 6650 km, apogee 7350 km), so that the phase along the
// orbit is not trivially uniform.
constexpr Orbit kLeo{7000e3, 0.05, 51.6 * kDeg, 30.0 * kDeg, 45.0 * kDeg, 10.0 * kDeg};

double period_s(const Orbit& o) { return 2.0 * kPi * std::sqrt(o.a_m * o.a_m * o.a_m / kMu_m3ps2); }

// Kepler state at t: M = M0 + n t, E − e sin E = M (Newton), perifocal r, v rotated by
// R3(−Ω) R1(−i) R3(−ω) (columns P̂, Q̂ written out).
State kepler_state(const Orbit& o, double t_s) {
  const double n = std::sqrt(kMu_m3ps2 / (o.a_m * o.a_m * o.a_m));
  const double m = std::fmod(o.m0_rad + n * t_s, 2.0 * kPi);
  double ea = m + o.e * std::sin(m);
  for (int k = 0; k < 50; ++k) {
    const double d = (ea - o.e * std::sin(ea) - m) / (1.0 - o.e * std::cos(ea));
    ea -= d;
    if (std::abs(d) < 1e-16) break;
  }
  const double ce = std::cos(ea), se = std::sin(ea), b = std::sqrt(1.0 - o.e * o.e);
  const double r = o.a_m * (1.0 - o.e * ce);
  const double xp = o.a_m * (ce - o.e), yp = o.a_m * b * se;
  const double k = std::sqrt(kMu_m3ps2 * o.a_m) / r;
  const double vxp = -k * se, vyp = k * b * ce;
  const double cO = std::cos(o.raan_rad), sO = std::sin(o.raan_rad), cw = std::cos(o.argp_rad),
               sw = std::sin(o.argp_rad), ci = std::cos(o.i_rad), si = std::sin(o.i_rad);
  const double P[3] = {cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si};
  const double Q[3] = {-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si};
  State x{};
  for (int j = 0; j < 3; ++j) {
    x[j] = xp * P[j] + yp * Q[j];
    x[j + 3] = vxp * P[j] + vyp * Q[j];
  }
  return x;
}

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

double energy(const State& x) {
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  return 0.5 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]) - kMu_m3ps2 / r;
}

std::array<double, 3> angular_momentum(const State& x) {
  return {x[1] * x[5] - x[2] * x[4], x[2] * x[3] - x[0] * x[5], x[0] * x[4] - x[1] * x[3]};
}

double position_error_m(const State& a, const State& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// ---------------------------------------------------------------------------------------------
// Host set-up: the real plugin through the registry.

// The attitude is irrelevant to gravity: a constant frame keeps the law out of the test.
class IdentityLaw final : public sailforce::host::AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::host::AttitudeInput&) const override {
    return Eigen::Matrix3d::Identity();
  }
  std::string name() const override { return "identity"; }
};

struct Trajectory {
  sailforce::host::PropagationResult result;
  std::vector<double> t_s;
  std::vector<State> x;
};

class TwoBody : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<sailforce::host::PluginRegistry>();
    const std::filesystem::path dir = SAILFORCE_TEST_PLUGIN_DIR;
    registry_->load(sailforce::host::SearchPath{{}, {dir}});
  }
  static void TearDownTestSuite() { registry_.reset(); }

  void SetUp() override {
    ASSERT_TRUE(registry_->has_model("gravity")) << "gravity plugin not found in " << SAILFORCE_TEST_PLUGIN_DIR;
    ConfigNode cfg = ConfigNode::table();
    cfg.set("model", ConfigNode::string("gravity"));
    cfg.set("mu_km3_s2", ConfigNode::number(kMu_m3ps2 / 1e9));
    sailforce::PluginContext ctx;
    ctx.model_name = "gravity";
    sailforce::host::ForceTerm term;
    term.model = "gravity";
    term.plugin = "gravity";
    term.instance = registry_->create("gravity", ConfigView(&cfg, "forces[0] (gravity)"), ctx);
    forces_.push_back(std::move(term));
  }

  Trajectory propagate(const State& x0, double duration_s, double output_step_s, const std::string& integrator,
                       bool shadow_events = false) {
    sailforce::host::EnvironmentSettings env;
    env.shadow = shadow_events ? sailforce::host::Shadow::kConicalHard : sailforce::host::Shadow::kNone;

    sailforce::host::Dynamics dyn(forces_, law_, env, kTt0_s, 69.184, duration_s);
    sailforce::host::PropagationSettings s;
    for (const auto& o : sailforce::host::integrator_options())
      if (o.name == integrator) s.integrator = o.value;
    EXPECT_EQ(sailforce::host::to_string(s.integrator), integrator);
    s.rel_tol = 1e-12;
    s.abs_tol = 1e-9;
    s.duration_s = duration_s;
    s.output_step_s = output_step_s;
    s.shadow_events = shadow_events;
    Trajectory tr;
    tr.result = sailforce::host::propagate(dyn, x0, s, [&](double t, const State& x) {
      tr.t_s.push_back(t);
      tr.x.push_back(x);
    });
    return tr;
  }

  static std::unique_ptr<sailforce::host::PluginRegistry> registry_;
  std::vector<sailforce::host::ForceTerm> forces_;
  IdentityLaw law_;
};

std::unique_ptr<sailforce::host::PluginRegistry> TwoBody::registry_;

// Energy E = v²/2 − μ/r and h = r × v are constants of the two-body motion. Checked at every
// integrator step (output_step_s = 0) and at the final state, over 10 days (≈ 148 orbits).
TEST_P(TwoBody, EnergyAndAngularMomentumConservedOverTenDays) {
  const State x0 = kepler_state(kLeo, 0.0);
  const Trajectory tr = propagate(x0, 10.0 * kDay_s, 0.0, GetParam());
  ASSERT_EQ(tr.result.status, sailforce::host::RunStatus::kCompleted) << tr.result.message;
  EXPECT_DOUBLE_EQ(tr.result.t_end_s, 10.0 * kDay_s);
  ASSERT_GT(tr.x.size(), 1000u);
  const double e0 = energy(x0);
  const auto h0 = angular_momentum(x0);
  const double h0n = std::sqrt(h0[0] * h0[0] + h0[1] * h0[1] + h0[2] * h0[2]);
  double max_de = 0.0, max_dh = 0.0;
  auto check = [&](const State& x) {
    max_de = std::max(max_de, std::abs(energy(x) - e0) / std::abs(e0));
    const auto h = angular_momentum(x);
    const double dh =
        std::sqrt((h[0] - h0[0]) * (h[0] - h0[0]) + (h[1] - h0[1]) * (h[1] - h0[1]) + (h[2] - h0[2]) * (h[2] - h0[2]));
    max_dh = std::max(max_dh, dh / h0n);
  };
  for (const auto& x : tr.x) check(x);
  check(tr.result.x_end);  // the end state: a real step to t_end, not the interpolant
  // Observed (a = 7000 km, e = 0.05, ~148 orbits): rkf78 3.8e-11 (energy), 1.9e-11 (h) in 9.0e3
  // steps; dp54 1.12e-10 and 5.6e-11 in 8.8e4 steps. dp54's energy error grows linearly,
  // ≈ 1.3e-15 per step, whatever the eccentricity (1.15e-10 at e = 0): a local error three orders
  // of magnitude inside its 1e-12 tolerance, so not a defect, but 1e-10 is reached after ≈ 8.7
  // days. Its bound is therefore 2e-10 (still two orders of magnitude below what a 1e-10
  // tolerance gives, 8e-9, so a loosened controller fails this test).
  const double energy_bound = GetParam() == "dp54" ? 2e-10 : 1e-10;
  EXPECT_LE(max_de, energy_bound) << GetParam();
  EXPECT_LE(max_dh, 1e-10) << GetParam();
  RecordProperty("max_rel_energy_drift", sci(max_de));
  RecordProperty("max_rel_angular_momentum_drift", sci(max_dh));
}

// With shadow events on, the integration restarts at every located shadow entry and exit (the
// host freezes the sunlit flag per segment). Gravity ignores the flag, so the restarts must not
// change the two-body invariants: the restart state has to be as accurate as a step.
TEST_P(TwoBody, EnergyConservedAcrossShadowEventRestarts) {
  const State x0 = kepler_state(kLeo, 0.0);
  const Trajectory tr = propagate(x0, 3.0 * kDay_s, 60.0, GetParam(), /*shadow_events=*/true);
  ASSERT_EQ(tr.result.status, sailforce::host::RunStatus::kCompleted) << tr.result.message;
  // 2023-01-15, i = 51.6°, Ω = 30°: the orbit is eclipsed every revolution, entry and exit.
  EXPECT_GT(tr.result.events, 80);
  const double de = std::abs(energy(tr.result.x_end) - energy(x0)) / std::abs(energy(x0));
  EXPECT_LE(de, 1e-10) << GetParam() << ", " << tr.result.events << " events";
  RecordProperty("rel_energy_drift_with_events", sci(de));
}

// After exactly one Keplerian period T = 2π√(a³/μ) the orbit closes on itself.
TEST_P(TwoBody, ReturnsToStartAfterOneKeplerianPeriod) {
  const State x0 = kepler_state(kLeo, 0.0);
  const double t = period_s(kLeo);
  const Trajectory tr = propagate(x0, t, 60.0, GetParam());
  ASSERT_EQ(tr.result.status, sailforce::host::RunStatus::kCompleted) << tr.result.message;
  EXPECT_EQ(tr.result.t_end_s, t);
  EXPECT_LE(position_error_m(tr.result.x_end, x0), 1.0) << GetParam();
  RecordProperty("closure_error_m", sci(position_error_m(tr.result.x_end, x0)));
  // The last output is the end state.
  ASSERT_FALSE(tr.x.empty());
  EXPECT_EQ(tr.t_s.back(), t);
  EXPECT_LE(position_error_m(tr.x.back(), x0), 1.0);
  // Sanity of the comparison itself: a quarter of a period away the spacecraft is far from x0.
  EXPECT_GT(position_error_m(kepler_state(kLeo, 0.25 * t), x0), 1e6);
}

// Dense output (Dormand–Prince's continuous extension; Hermite for rkf78) at the 60 s grid
// matches the analytic Kepler position over one day.
TEST_P(TwoBody, DenseOutputMatchesAnalyticKeplerOverOneDay) {
  const State x0 = kepler_state(kLeo, 0.0);
  const Trajectory tr = propagate(x0, kDay_s, 60.0, GetParam());
  ASSERT_EQ(tr.result.status, sailforce::host::RunStatus::kCompleted) << tr.result.message;
  ASSERT_EQ(tr.x.size(), 1441u);
  double max_err = 0.0, max_verr = 0.0;
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    const State ref = kepler_state(kLeo, tr.t_s[k]);
    max_err = std::max(max_err, position_error_m(tr.x[k], ref));
    const double dv =
        std::sqrt((tr.x[k][3] - ref[3]) * (tr.x[k][3] - ref[3]) + (tr.x[k][4] - ref[4]) * (tr.x[k][4] - ref[4]) +
                  (tr.x[k][5] - ref[5]) * (tr.x[k][5] - ref[5]));
    max_verr = std::max(max_verr, dv);
  }
  EXPECT_LE(max_err, 1.0) << GetParam();
  EXPECT_LE(max_verr, 1e-3) << GetParam();  // 1 m over ~7.5 km/s·s: a consistent velocity bound
  RecordProperty("max_position_error_m", sci(max_err));
}

// Output times are exactly k·Δt (plus the end time) and the steps never depend on the output
// grid: the integrator is not clamped to output times. 7 s does not divide one day and is below
// the typical step, 60 s divides it.
TEST_P(TwoBody, OutputGridIsExactAndStepsDoNotDependOnIt) {
  const State x0 = kepler_state(kLeo, 0.0);
  const double duration = kDay_s;
  const Trajectory tr60 = propagate(x0, duration, 60.0, GetParam());
  const Trajectory tr7 = propagate(x0, duration, 7.0, GetParam());
  const Trajectory tr_steps = propagate(x0, duration, 0.0, GetParam());
  ASSERT_EQ(tr60.result.status, sailforce::host::RunStatus::kCompleted);
  ASSERT_EQ(tr7.result.status, sailforce::host::RunStatus::kCompleted);
  ASSERT_EQ(tr_steps.result.status, sailforce::host::RunStatus::kCompleted);

  // 60 s: 0, 60, ..., 86400 → 1441 outputs, all exactly on the grid.
  ASSERT_EQ(tr60.t_s.size(), 1441u);
  for (std::size_t k = 0; k < tr60.t_s.size(); ++k) ASSERT_EQ(tr60.t_s[k], 60.0 * static_cast<double>(k)) << k;
  // 7 s: 0, 7, ..., 7·12342 = 86394, then the end 86400 → 12344 outputs.
  ASSERT_EQ(tr7.t_s.size(), 12344u);
  for (std::size_t k = 0; k + 1 < tr7.t_s.size(); ++k) ASSERT_EQ(tr7.t_s[k], 7.0 * static_cast<double>(k)) << k;
  EXPECT_EQ(tr7.t_s.back(), duration);

  EXPECT_EQ(tr60.result.steps, tr7.result.steps);
  EXPECT_EQ(tr60.result.steps, tr_steps.result.steps);
  EXPECT_EQ(tr60.result.evaluations, tr7.result.evaluations);
  // Same steps, same interpolation to the end: bit-identical final states.
  EXPECT_EQ(tr60.result.x_end, tr7.result.x_end);
  // Fewer steps than 7 s outputs: the steps really are longer than the output spacing.
  EXPECT_LT(tr7.result.steps, static_cast<long long>(tr7.t_s.size()));
  // With output_step_s = 0 the outputs are the step ends: t = 0, one per step, and the end.
  EXPECT_EQ(static_cast<long long>(tr_steps.t_s.size()), tr_steps.result.steps + 1);
  EXPECT_TRUE(std::is_sorted(tr_steps.t_s.begin(), tr_steps.t_s.end()));
  RecordProperty("steps", std::to_string(tr60.result.steps));
}

INSTANTIATE_TEST_SUITE_P(Integrators, TwoBody, ::testing::Values("dp54", "rkf78", "rk8pd"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
