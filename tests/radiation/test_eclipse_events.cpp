// Eclipse events on an analytic circular orbit: located times against a
// brute-force scan of the exact orbit, counts and durations against the
// cylindrical-shadow geometry (Vallado §5.3).
#include <sailforce/radiation/eclipse_events.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using Eigen::Vector3d;
using sailforce::radiation::EclipseEventKind;
using sailforce::radiation::EclipseLocator;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 398600.4415e9;
constexpr double kRe = 6378.1363e3;  // the radius the shadow functions use by default
constexpr double kAu = 1.495978707e11;

// Circular orbit of radius a in the x–y plane; the Sun at elevation beta above
// that plane.
struct Orbit {
  double a, n;
  Vector3d r(double t) const { return a * Vector3d(std::cos(n * t), std::sin(n * t), 0); }
  Vector3d v(double t) const { return a * n * Vector3d(-std::sin(n * t), std::cos(n * t), 0); }
};
Orbit circular(double a) { return {a, std::sqrt(kMu / (a * a * a))}; }
Vector3d sun(double beta_rad) { return kAu * Vector3d(std::cos(beta_rad), 0, std::sin(beta_rad)); }

std::vector<sailforce::radiation::EclipseEvent> locate(const Orbit& o, double beta, double span_s, double step_s) {
  EclipseLocator loc([&](double) { return sun(beta); });
  for (double t = 0; t <= span_s + 1e-9; t += step_s) loc.add_sample(t, o.r(t), o.v(t));
  return loc.events();
}

// Sign changes of g along the exact orbit, every 0.01 s.
std::vector<double> brute_force_crossings(const Orbit& o, double beta, double span_s, bool umbra) {
  auto g = [&](double t) {
    return umbra ? sailforce::radiation::umbra_event_function(o.r(t), sun(beta))
                 : sailforce::radiation::shadow_event_function(o.r(t), sun(beta));
  };
  std::vector<double> out;
  double prev = g(0);
  for (double t = 0.01; t <= span_s; t += 0.01) {
    const double cur = g(t);
    if ((cur > 0) != (prev > 0)) out.push_back(t - 0.005);
    prev = cur;
  }
  return out;
}

}  // namespace

TEST(EclipseEvents, LocatedTimesMatchABruteForceScanOfTheExactOrbit) {
  const Orbit o = circular(7093.1363e3);
  const double beta = 0.3, span = 4 * 2 * kPi / o.n;  // four revolutions
  const auto ev = locate(o, beta, span, 60.0);
  std::vector<double> pen, umb;
  for (const auto& e : ev)
    (e.kind == EclipseEventKind::kPenumbraEntry || e.kind == EclipseEventKind::kPenumbraExit ? pen : umb)
        .push_back(e.t_s);
  const auto pen_ref = brute_force_crossings(o, beta, span, false);
  const auto umb_ref = brute_force_crossings(o, beta, span, true);
  ASSERT_EQ(pen.size(), pen_ref.size());
  ASSERT_EQ(umb.size(), umb_ref.size());
  ASSERT_EQ(pen.size(), 8u);
  for (std::size_t k = 0; k < pen.size(); ++k) EXPECT_NEAR(pen[k], pen_ref[k], 0.01) << k;
  for (std::size_t k = 0; k < umb.size(); ++k) EXPECT_NEAR(umb[k], umb_ref[k], 0.01) << k;
  // Order within an eclipse: penumbra entry, umbra entry, umbra exit, penumbra
  // exit.
  for (std::size_t k = 1; k < ev.size(); ++k) EXPECT_LT(ev[k - 1].t_s, ev[k].t_s);
}

// A circular orbit of radius r with the Sun β out of its plane crosses the
// cylindrical shadow once per revolution for |β| < asin(R/r), for a time T/π ·
// acos(√(1 − (R/r)²)/cos β). The conical umbra is shorter, the penumbra-bounded
// shadow longer, each by a few seconds at each end.
TEST(EclipseEvents, CountsAndDurationsFollowTheCylindricalGeometry) {
  const Orbit o = circular(7093.1363e3);
  const double T = 2 * kPi / o.n;
  for (double beta : {0.0, 0.3, 0.6}) {
    const double span = 20 * T;  // starts at u = 0, sunlit (the Sun is towards +x)
    EclipseLocator loc([&](double) { return sun(beta); });
    for (double t = 0; t <= span + 1e-9; t += 60.0) loc.add_sample(t, o.r(t), o.v(t));
    const auto tot = loc.totals();
    EXPECT_EQ(tot.penumbra_entries, 20) << beta;
    EXPECT_EQ(tot.umbra_entries, 20) << beta;
    const double cyl = T / kPi * std::acos(std::sqrt(1 - (kRe / o.a) * (kRe / o.a)) / std::cos(beta));
    const double umbra_each = tot.time_in_umbra_s / 20, shadow_each = tot.time_in_shadow_s / 20;
    EXPECT_LT(umbra_each, cyl) << beta;
    EXPECT_GT(shadow_each, cyl) << beta;
    EXPECT_NEAR(umbra_each, cyl, 20.0) << beta;
    EXPECT_NEAR(shadow_each, cyl, 20.0) << beta;
  }
}

TEST(EclipseEvents, NoEclipseAboveTheCriticalBeta) {
  const Orbit o = circular(7093.1363e3);
  const double beta_crit = std::asin(kRe / o.a);
  EXPECT_TRUE(locate(o, beta_crit + 0.02, 86400.0, 60.0).empty());
  EXPECT_FALSE(locate(o, beta_crit - 0.05, 86400.0, 60.0).empty());
}

// A run that starts in shadow counts the time from its start; coarse samples
// (300 s, longer than a penumbra) still find every boundary.
TEST(EclipseEvents, StartInShadowAndCoarseSamples) {
  const Orbit o = circular(7093.1363e3);
  EclipseLocator loc([&](double) { return Vector3d(-kAu, 0, 0); });  // the orbit starts behind the Earth
  const double T = 2 * kPi / o.n;
  for (double t = 0; t <= T + 1e-9; t += T / 20) loc.add_sample(t, o.r(t), o.v(t));
  const auto tot = loc.totals();
  EXPECT_EQ(tot.penumbra_entries, 1);  // the one at the end of the revolution
  const double cyl = T / kPi * std::acos(std::sqrt(1 - (kRe / o.a) * (kRe / o.a)));
  EXPECT_NEAR(tot.time_in_shadow_s, cyl, 30.0);
  ASSERT_FALSE(loc.events().empty());
  EXPECT_EQ(loc.events().front().kind, EclipseEventKind::kUmbraExit);
}

TEST(EclipseEvents, HermiteInterpolantIsExactForCubics) {
  // r(t) = c0 + c1 t + c2 t² + c3 t³ is reproduced from its ends' values and
  // derivatives.
  const Vector3d c0(1, 2, 3), c1(-4, 5, 0.5), c2(0.25, -1, 2), c3(0.1, 0.2, -0.3);
  auto r = [&](double t) -> Vector3d { return c0 + c1 * t + c2 * t * t + c3 * t * t * t; };
  auto v = [&](double t) -> Vector3d { return c1 + 2 * c2 * t + 3 * c3 * t * t; };
  const double t0 = 1.5, t1 = 4.0;
  for (double t : {1.5, 2.0, 3.3, 4.0})
    EXPECT_LT((sailforce::radiation::hermite_position_m(t0, r(t0), v(t0), t1, r(t1), v(t1), t) - r(t)).norm(), 1e-12);
}
