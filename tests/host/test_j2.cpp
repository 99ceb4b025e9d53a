// J2: the secular node drift of a propagated orbit (real `gravity` plugin through the registry,
// Dynamics, propagate) against the classical rate, the paper's sun-synchronous orbit, and the
// zonal acceleration J2..J6 against a numerical gradient of the zonal potential written here.
#include "gravity.hpp"

#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "host_test_support.hpp"

namespace {

using namespace sailforce::test;

constexpr double kRe_m = 6378.1363e3;
constexpr double kJ2 = 1.08263e-3;  // the paper's J2 (model.md §1)

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", v);
  return buf;
}

// The paper's ACS3 orbit: a = 7093.1363 km (700 km above the 6378.1363 km sphere), e = 0,
// i = 98.2490°. Ω = 0, argument of latitude 0 at t = 0.
constexpr double kA_m = 7093.1363e3;
constexpr double kInc_rad = 98.2490 * kDeg;

// Circular orbit state at the ascending node: r = a N̂, v = √(μ/a) (ĥ × N̂), N̂ = (cos Ω, sin Ω, 0).
State circular_state_at_node(double a_m, double inc_rad, double raan_rad) {
  const double v = std::sqrt(kMu_m3ps2 / a_m);
  const double cO = std::cos(raan_rad), sO = std::sin(raan_rad), ci = std::cos(inc_rad), si = std::sin(inc_rad);
  return {a_m * cO, a_m * sO, 0.0, -v * sO * ci, v * cO * ci, v * si};
}

// Right ascension of the ascending node from h = r × v: N = ẑ × h = (−h_y, h_x, 0).
double raan_rad(const State& x) {
  const double hx = x[1] * x[5] - x[2] * x[4], hy = x[2] * x[3] - x[0] * x[5];
  return std::atan2(hx, -hy);
}
double inclination_rad(const State& x) {
  const double hx = x[1] * x[5] - x[2] * x[4], hy = x[2] * x[3] - x[0] * x[5], hz = x[0] * x[4] - x[1] * x[3];
  return std::atan2(std::hypot(hx, hy), hz);
}

// Classical secular node rate (Vallado, Eq. 9-41): dΩ/dt = −(3/2) n J2 (R/p)² cos i.
double raan_rate_radps(double a_m, double e, double inc_rad, double j2) {
  const double n = std::sqrt(kMu_m3ps2 / (a_m * a_m * a_m));
  const double p = a_m * (1.0 - e * e);
  return -1.5 * n * j2 * (kRe_m / p) * (kRe_m / p) * std::cos(inc_rad);
}

class IdentityLaw final : public sailforce::host::AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::host::AttitudeInput&) const override {
    return Eigen::Matrix3d::Identity();
  }
  std::string name() const override { return "identity"; }
};

// The Sun-synchronous rate: one revolution of the node per tropical year, 360°/365.2422 d.
TEST(J2, PaperOrbitIsSunSynchronousByTheClassicalRate) {
  const double rate_deg_day = raan_rate_radps(kA_m, 0.0, kInc_rad, kJ2) / kDeg * kDay_s;
  EXPECT_NEAR(rate_deg_day, 0.9856, 0.01 * 0.9856);
  EXPECT_NEAR(rate_deg_day, 360.0 / 365.2422, 0.01 * 0.9856);
  RecordProperty("analytic_rate_deg_per_day", sci(rate_deg_day));
}

// Propagates the paper's orbit for 10 days with point mass + J2 and measures the secular node
// drift. Method: the osculating Ω (from r × v) is sampled at every 60 s output, unwrapped, and a
// least-squares line is fitted through all 14 401 samples. The short-period terms (period T/2,
// amplitude ~ (3/4) J2 (R/p)² |cos i| ≈ 1e-4 rad) average out over ~143 orbits to < 1e-6 of the
// 0.17 rad drift. What remains is the mean-vs-osculating difference (the initial state's mean a
// differs from the osculating 7093 km by O(J2 R²/a) ≈ km), a few 1e-3 relative: inside 1 %.
TEST(J2, SecularRaanDriftMatchesClassicalRateOverTenDays) {
  sailforce::host::PluginRegistry registry;
  registry.load(sailforce::host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  ASSERT_TRUE(registry.has_model("gravity"));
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
  const double duration = 10.0 * kDay_s;
  sailforce::host::Dynamics dyn(forces, law, env, 727012869.184, 69.184, duration);
  sailforce::host::PropagationSettings s;
  s.integrator = sailforce::host::Integrator::kDp54;
  s.rel_tol = 1e-12;
  s.abs_tol = 1e-9;
  s.duration_s = duration;
  s.output_step_s = 60.0;
  std::vector<double> t, raan, inc;
  double prev = 0.0, turns = 0.0;
  const State x0 = circular_state_at_node(kA_m, kInc_rad, 0.0);
  const auto res = sailforce::host::propagate(dyn, x0, s, [&](double tt, const State& x) {
    double w = raan_rad(x);
    if (!raan.empty()) {  // unwrap
      if (w + turns - prev > kPi) turns -= 2 * kPi;
      if (w + turns - prev < -kPi) turns += 2 * kPi;
    }
    w += turns;
    prev = w;
    t.push_back(tt);
    raan.push_back(w);
    inc.push_back(inclination_rad(x));
  });
  ASSERT_EQ(res.status, sailforce::host::RunStatus::kCompleted) << res.message;
  ASSERT_EQ(t.size(), 14401u);

  // Least-squares slope.
  double st = 0, sw = 0, stt = 0, stw = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    sw += raan[k];
    stt += t[k] * t[k];
    stw += t[k] * raan[k];
  }
  const double slope = (n * stw - st * sw) / (n * stt - st * st);
  const double expected = raan_rate_radps(kA_m, 0.0, kInc_rad, kJ2);
  EXPECT_GT(slope, 0.0) << "a retrograde orbit's node must move east";
  EXPECT_NEAR(slope / expected, 1.0, 0.01);
  EXPECT_NEAR(slope / kDeg * kDay_s, 0.9856, 0.01 * 0.9856);
  RecordProperty("fitted_rate_deg_per_day", sci(slope / kDeg * kDay_s));
  RecordProperty("fitted_over_analytic_minus_1", sci(slope / expected - 1.0));

  // J2 has no secular effect on i: its mean over the first and the last day agree.
  double i_first = 0, i_last = 0;
  const std::size_t per_day = 1440;
  for (std::size_t k = 0; k < per_day; ++k) {
    i_first += inc[k] / per_day;
    i_last += inc[t.size() - 1 - k] / per_day;
  }
  EXPECT_NEAR(i_last, i_first, 1e-5);
  RecordProperty("mean_inclination_change_rad", sci(i_last - i_first));
}

// ---------------------------------------------------------------------------------------------
// Zonal acceleration vs the gradient of U = −(μ/r) Σ J_n (R/r)^n P_n(sin φ), the zonal part of
// the gravitational potential V (a = +∇V; V = μ/r + U). Legendre polynomials written out
// explicitly (no recursion), evaluated in long double; gradient by the 4th-order central
// difference [−f(2h) + 8 f(h) − 8 f(−h) + f(−2h)] / 12h with h = 20 m: truncation ~(h/r)⁴ ≈ 1e-23,
// rounding ~ ε_ld r / h ≈ 1e-13 relative.

long double legendre(int n, long double x) {
  const long double x2 = x * x;
  switch (n) {
    case 2:
      return (3 * x2 - 1) / 2;
    case 3:
      return x * (5 * x2 - 3) / 2;
    case 4:
      return (35 * x2 * x2 - 30 * x2 + 3) / 8;
    case 5:
      return x * (63 * x2 * x2 - 70 * x2 + 15) / 8;
    case 6:
      return (231 * x2 * x2 * x2 - 315 * x2 * x2 + 105 * x2 - 5) / 16;
  }
  return 0;
}

long double zonal_potential(const long double r[3], const sailforce::gravity::GravitySettings& s) {
  const long double rr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const long double sin_lat = r[2] / rr;
  long double sum = 0;
  for (int n = 2; n <= 6; ++n)
    sum += static_cast<long double>(s.j[n]) * std::pow(static_cast<long double>(s.radius_m) / rr, n) *
           legendre(n, sin_lat);
  return -static_cast<long double>(s.mu_m3ps2) / rr * sum;
}

Eigen::Vector3d numerical_gradient(const Eigen::Vector3d& r, const sailforce::gravity::GravitySettings& s) {
  const long double h = 20.0L;
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) {
    auto f = [&](long double d) {
      long double p[3] = {r.x(), r.y(), r.z()};
      p[k] += d;
      return zonal_potential(p, s);
    };
    g[k] = static_cast<double>((-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h));
  }
  return g;
}

sailforce::gravity::GravitySettings only_degree(int n, double jn) {
  sailforce::gravity::GravitySettings s;
  s.mu_m3ps2 = kMu_m3ps2;
  s.radius_m = kRe_m;
  s.j[n] = jn;
  s.max_degree = n;
  return s;
}

std::vector<Eigen::Vector3d> test_positions() {
  // Various radii, latitudes (both hemispheres, near-equatorial, near-polar) and longitudes.
  std::vector<Eigen::Vector3d> out;
  const double radii[] = {6578e3, 7093.1363e3, 12000e3};
  const double lats[] = {-87.0, -55.0, -20.0, 0.3, 33.0, 71.0, 89.5};
  const double lons[] = {15.0, 200.0};
  for (double r : radii)
    for (double lat : lats)
      for (double lon : lons)
        out.emplace_back(r * std::cos(lat * kDeg) * std::cos(lon * kDeg),
                         r * std::cos(lat * kDeg) * std::sin(lon * kDeg), r * std::sin(lat * kDeg));
  return out;
}

// GGM03S-like magnitudes (J2 1.08e-3, J3 −2.5e-6, J4 −1.6e-6, J5 −2.3e-7, J6 5.4e-7), typed here.
constexpr double kJn[7] = {0, 0, 1.0826e-3, -2.5e-6, -1.6e-6, -2.3e-7, 5.4e-7};

TEST(ZonalAcceleration, EachDegreeMatchesNumericalGradientOfItsPotential) {
  for (int n = 2; n <= 6; ++n) {
    const auto s = only_degree(n, kJn[n]);
    double worst = 0.0;
    for (const auto& r : test_positions()) {
      const Eigen::Vector3d a = sailforce::gravity::zonal_acceleration_mps2(r, s);
      const Eigen::Vector3d g = numerical_gradient(r, s);
      ASSERT_GT(g.norm(), 0.0);
      const double rel = (a - g).norm() / g.norm();
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-9) << "J" << n << " at r = [" << r.transpose() << "] m: a = [" << a.transpose()
                           << "], grad U = [" << g.transpose() << "]";
    }
    RecordProperty("worst_rel_error_J" + std::to_string(n), sci(worst));
  }
}

TEST(ZonalAcceleration, AllDegreesTogetherMatchNumericalGradient) {
  sailforce::gravity::GravitySettings s;
  s.mu_m3ps2 = kMu_m3ps2;
  s.radius_m = kRe_m;
  for (int n = 2; n <= 6; ++n) s.j[n] = kJn[n];
  s.max_degree = 6;
  double worst = 0.0;
  for (const auto& r : test_positions()) {
    const Eigen::Vector3d a = sailforce::gravity::zonal_acceleration_mps2(r, s);
    const Eigen::Vector3d g = numerical_gradient(r, s);
    const double rel = (a - g).norm() / g.norm();
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 1e-9) << "r = [" << r.transpose() << "]";
  }
  RecordProperty("worst_rel_error_J2_J6", sci(worst));
}

// Hand-derived J2 limits: on the equator P2(0) = −1/2, so U = μ J2 R²/(2 r³) and the
// acceleration is purely radial, ∂U/∂r = −(3/2) μ J2 R²/r⁴ (the bulge pulls inward); over the
// pole P2(1) = 1, U = −μ J2 R²/r³, a = +3 μ J2 R²/r⁴ ẑ (outward: less attraction than a sphere).
TEST(ZonalAcceleration, J2EquatorAndPoleClosedForms) {
  const auto s = only_degree(2, kJ2);
  const double r = 7000e3;
  const double k = kMu_m3ps2 * kJ2 * kRe_m * kRe_m / (r * r * r * r);
  const Eigen::Vector3d a_eq = sailforce::gravity::zonal_acceleration_mps2(Eigen::Vector3d(0.0, r, 0.0), s);
  EXPECT_NEAR(a_eq.y(), -1.5 * k, 1e-12 * k);
  EXPECT_NEAR(a_eq.x(), 0.0, 1e-12 * k);
  EXPECT_NEAR(a_eq.z(), 0.0, 1e-12 * k);
  const Eigen::Vector3d a_pole = sailforce::gravity::zonal_acceleration_mps2(Eigen::Vector3d(0.0, 0.0, r), s);
  EXPECT_NEAR(a_pole.z(), 3.0 * k, 1e-12 * k);
  EXPECT_NEAR(a_pole.x(), 0.0, 1e-12 * k);
  EXPECT_NEAR(a_pole.y(), 0.0, 1e-12 * k);
  // Point mass only when no zonal term is set.
  EXPECT_EQ(sailforce::gravity::zonal_acceleration_mps2(Eigen::Vector3d(1e7, 2e6, 3e6),
                                                        sailforce::gravity::GravitySettings{}),
            Eigen::Vector3d::Zero());
}

}  // namespace
