// The integrators of the stepper table on their own (no plugin, no propagation loop): a Kepler
// orbit under a point mass written here, checked against an analytic Kepler solution (Newton on
// Kepler's equation), never against another run of the integrator.
#include <sailforce/host/stepper.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using sailforce::host::Integrator;
using sailforce::host::Stepper;
using sailforce::host::StepperRhs;
using sailforce::host::StepperState;
using sailforce::host::StepperTolerances;

// The method of the table row called `name` (the tests are named by the scenario's spellings).
std::unique_ptr<Stepper> make_stepper(const std::string& name, const StepperTolerances& tol) {
  for (const auto& m : sailforce::host::stepper_methods())
    if (m.name == name) return sailforce::host::make_stepper(m.id, tol);
  ADD_FAILURE() << "no method " << name;
  return nullptr;
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu_m3ps2 = 398600.4415e9;  // the gravity plugin's default, any value works here
constexpr double kDay_s = 86400.0;

// e = 0.1 (perigee 6300 km, apogee 7700 km): the step sizes vary along the orbit.
constexpr double kA_m = 7000e3, kE = 0.1, kM0 = 0.3;
const double kN = std::sqrt(kMu_m3ps2 / (kA_m * kA_m * kA_m));

// In-plane Kepler state at t (the plane is z = 0, perigee on x; a plane tilt adds nothing here).
StepperState kepler(double t_s) {
  const double m = kM0 + kN * t_s;
  double ea = m + kE * std::sin(m);
  for (int k = 0; k < 60; ++k) {
    const double d = (ea - kE * std::sin(ea) - m) / (1.0 - kE * std::cos(ea));
    ea -= d;
    if (std::abs(d) < 1e-16) break;
  }
  const double b = std::sqrt(1.0 - kE * kE), r = kA_m * (1.0 - kE * std::cos(ea));
  const double k = std::sqrt(kMu_m3ps2 * kA_m) / r;
  return {kA_m * (std::cos(ea) - kE), kA_m * b * std::sin(ea), 0.0, -k * std::sin(ea), k * b * std::cos(ea), 0.0};
}

const StepperRhs kTwoBody = [](const StepperState& x, StepperState& dx, double) {
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const double g = -kMu_m3ps2 / (r * r * r);
  dx = {x[3], x[4], x[5], g * x[0], g * x[1], g * x[2]};
};

double pos_err(const StepperState& a, const StepperState& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
double vel_err(const StepperState& a, const StepperState& b) {
  return std::sqrt((a[3] - b[3]) * (a[3] - b[3]) + (a[4] - b[4]) * (a[4] - b[4]) + (a[5] - b[5]) * (a[5] - b[5]));
}
std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

TEST(StepperTable, HoldsTheThreeMethodsSortedByName) {
  const auto& table = sailforce::host::stepper_methods();
  ASSERT_EQ(table.size(), 3u);
  const std::vector<std::pair<std::string, Integrator>> expected = {
      {"dp54", Integrator::kDp54}, {"rk8pd", Integrator::kRk8pd}, {"rkf78", Integrator::kRkf78}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(table[i].name, expected[i].first);
    EXPECT_EQ(table[i].id, expected[i].second) << expected[i].first;
    EXPECT_FALSE(table[i].description.empty()) << table[i].name;
    EXPECT_NE(sailforce::host::make_stepper(table[i].id, {}), nullptr) << table[i].name;
    // The scenario reads the names (integrator_options) and the summary writes them (to_string).
    EXPECT_EQ(sailforce::host::to_string(expected[i].second), expected[i].first);
    EXPECT_EQ(sailforce::host::integrator_options().at(i).name, expected[i].first);
    EXPECT_EQ(sailforce::host::integrator_options().at(i).value, expected[i].second);
  }
  // A value from outside the enum is a bug, never silently another method.
  EXPECT_THROW((void)sailforce::host::make_stepper(static_cast<Integrator>(99), {}), std::invalid_argument);
}

class Method : public ::testing::TestWithParam<std::string> {};

// One day (≈ 15 orbits) at the default tolerances: the end state (a real step to t_end) against
// Kepler. Observed: dp54 9.1e-3 m, rkf78 2.6e-3 m, rk8pd 9.3e-4 m.
TEST_P(Method, KeplerOrbitOverOneDay) {
  auto st = make_stepper(GetParam(), StepperTolerances{1e-9, 1e-12});
  const double t_end = kDay_s;
  st->initialize(kepler(0.0), 0.0, 10.0);
  while (st->current_time() < t_end) ASSERT_TRUE(st->do_step(kTwoBody, 1e-7));
  StepperState x;
  st->exact_state(kTwoBody, t_end, x);
  const double err = pos_err(x, kepler(t_end));
  EXPECT_LE(err, GetParam() == "dp54" ? 0.05 : 0.01) << GetParam();
  EXPECT_LE(vel_err(x, kepler(t_end)), 1e-4) << GetParam();
  RecordProperty("final_position_error_m", sci(err));
}

// Dense output inside every step of one day (7 points per step) against Kepler: no worse than the
// error the steps themselves have at their ends, up to a small factor.
TEST_P(Method, DenseOutputBetweenStepsMatchesKepler) {
  auto st = make_stepper(GetParam(), StepperTolerances{1e-9, 1e-12});
  st->initialize(kepler(0.0), 0.0, 10.0);
  double node_err = 0.0, dense_err = 0.0, dense_verr = 0.0;
  while (st->current_time() < kDay_s) {
    ASSERT_TRUE(st->do_step(kTwoBody, 1e-7));
    const double t0 = st->previous_time(), t1 = st->current_time();
    node_err = std::max(node_err, pos_err(st->current_state(), kepler(t1)));
    for (int j = 1; j <= 7; ++j) {
      const double t = t0 + (t1 - t0) * j / 8.0;
      StepperState x;
      st->calc_state(t, x);
      dense_err = std::max(dense_err, pos_err(x, kepler(t)));
      dense_verr = std::max(dense_verr, vel_err(x, kepler(t)));
    }
  }
  EXPECT_LE(dense_err, 2.0 * node_err + 1e-6) << GetParam() << ": at the step ends " << node_err;
  EXPECT_LE(dense_verr, 1e-4) << GetParam();
  RecordProperty("max_node_error_m", sci(node_err));
  RecordProperty("max_dense_error_m", sci(dense_err));
}

// An event located on the dense output, as propagate() locates shadow and switch events: the time
// the orbit crosses r = a outbound (E = π/2, M = π/2 − e), by bisection within the step.
TEST_P(Method, EventTimeOnTheDenseOutputMatchesKepler) {
  auto st = make_stepper(GetParam(), StepperTolerances{1e-9, 1e-12});
  const double t_cross = (kPi / 2 - kE - kM0) / kN;
  ASSERT_GT(t_cross, 100.0);
  st->initialize(kepler(0.0), 0.0, 10.0);
  auto g = [](const StepperState& x) { return std::sqrt(x[0] * x[0] + x[1] * x[1]) - kA_m; };
  double found = -1.0;
  while (found < 0.0) {
    const double g0 = g(st->current_state());
    ASSERT_TRUE(st->do_step(kTwoBody, 1e-7));
    if ((g0 > 0) == (g(st->current_state()) > 0)) continue;
    double a = st->previous_time(), b = st->current_time();
    for (int it = 0; it < 200 && b - a > 1e-10; ++it) {
      const double m = 0.5 * (a + b);
      StepperState x;
      st->calc_state(m, x);
      ((g(x) > 0) == (g0 > 0) ? a : b) = m;
    }
    found = 0.5 * (a + b);
  }
  // dr/dt ≈ e·v ≈ 750 m/s here: 1e-6 s is 0.75 mm along r.
  EXPECT_NEAR(found, t_cross, 1e-6) << GetParam();
  RecordProperty("event_time_error_s", sci(std::abs(found - t_cross)));
}

INSTANTIATE_TEST_SUITE_P(Steppers, Method, ::testing::Values("dp54", "rkf78", "rk8pd"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// rk8pd's interpolant is of the method's order: over one step of length h its position error (to
// the exact solution from the step's start) falls as h⁹. Tolerances so loose that every trial
// step is accepted fix h; the first step after initialize() uses the midpoint node, the second the
// node of the step before (GSL then grows the step by its maximum, 5, at both scales). Halving h
// must divide the error by more than 2⁸ = 256 (observed ≈ 2⁹); a quintic Hermite gives 2⁶.
TEST(Rk8pdDenseOutput, ErrorFallsWithTheNinthPowerOfTheStep) {
  auto max_interp_error = [](double h, int step) {
    auto st = make_stepper("rk8pd", StepperTolerances{1e6, 0.5});
    st->initialize(kepler(0.0), 0.0, h);
    for (int k = 0; k < step; ++k) EXPECT_TRUE(st->do_step(kTwoBody, 1e-7));
    const double t0 = st->previous_time(), t1 = st->current_time();
    EXPECT_NEAR(t1 - t0, step == 1 ? h : 5.0 * h, 1e-9 * h);
    double err = 0.0;
    for (int j = 1; j < 16; ++j) {
      const double t = t0 + (t1 - t0) * j / 16.0;
      StepperState x;
      st->calc_state(t, x);
      // The start of step 1 is exact; that of step 2 carries step 1's error, also O(h⁹).
      err = std::max(err, pos_err(x, kepler(t)));
    }
    return err;
  };
  // Steps of 800 and 400 s (step 1), 1000 and 500 s (step 2) on the 5820 s orbit: errors from
  // ~1e-3 m down, far above the rounding of |r| ~ 7e6 m.
  for (int step : {1, 2}) {
    const double h = step == 1 ? 800.0 : 200.0;
    const double e_h = max_interp_error(h, step), e_h2 = max_interp_error(0.5 * h, step);
    EXPECT_GT(e_h / e_h2, 256.0) << "step " << step << ": " << e_h << " m at h, " << e_h2 << " m at h/2";
    RecordProperty("ratio_step" + std::to_string(step), sci(e_h / e_h2));
  }
}

}  // namespace
