// A 30-day propagation (real `gravity` and `third-body` plugins through the registry, Dynamics
// and propagate, as tests/host/test_j2.cpp does; point mass + one body, no sail) against the
// secular third-body theory for a circular orbit, for the Sun and the Moon separately.
//
// Theory. The body's quadrupole (tidal) field a = (μ_b/s³)(3(r·ŝ)ŝ − r) exerts the torque
// r × a = 3(μ_b/s³)(r·ŝ)(r × ŝ) on the orbit. Averaged over one circular orbit of radius a,
// ⟨(r·ŝ) r⟩ = (a²/2)(ŝ − (ŝ·ĥ)ĥ), and with h = n a² ĥ:
//     dĥ/dt = −(3/2) (μ_b / (s³ n)) (ŝ·ĥ) (ĥ × ŝ),                                  (T)
// the first-order orbit-averaged (Gauss/Milankovitch) form. Averaging (T) also over a circular
// body orbit with pole k̂ gives the classical precession about k̂,
// dĥ/dt = −(3/4)(μ_b/(s³ n)) cos J (k̂ × ĥ) (e.g. Vallado, *Fundamentals of Astrodynamics*,
// 4th ed., §9.6 "third-body" secular rates, with J the inclination to the body's orbit); over
// 30 days the Sun moves only 30° and the Moon one revolution, so that second average does not
// hold, and the test integrates (T) along the actual ephemerides (ERFA Sun as the host uses it,
// ERFA Moon): the bodies' orbital inclinations, eccentricities and motions enter exactly.
//
// Bound: 1 % of the 30-day change of ĥ. Neglected: the hexadecapole term (the octupole averages
// to 0 on a circular orbit), relative (a/s)² ≈ 3e-4 for the Moon; the osculating short-period
// wobble of ĥ, ≈ (μ_b/s³)/n² ≈ 1e-7 rad against a drift ≈ 1e-4 rad; the e ≈ 1e-5 the body
// excites (its effect is O(e²)). A wrong factor, sign, GM or Moon frame fails by far more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sailforce/astro/moon.hpp>
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/third_body.hpp>
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <string>
#include <vector>

#include "host_test_support.hpp"

namespace {

using namespace sailforce::test;
namespace astro = sailforce::astro;

constexpr double kA_m = 7093.1363e3;  // the paper's ACS3 orbit (715 km over the 6378.1363 km sphere)
constexpr double kInc_rad = 98.2490 * kDeg;
constexpr double kRaan_rad = 200.0 * kDeg;  // ≈ noon LTAN in mid-January
constexpr double kT0_tt_s = 727012869.184;  // 2023-01-15T00:00:00 UTC
constexpr double kDuration_s = 30.0 * kDay_s;

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", v);
  return buf;
}

class IdentityLaw final : public sailforce::host::AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::host::AttitudeInput&) const override {
    return Eigen::Matrix3d::Identity();
  }
  std::string name() const override { return "identity"; }
};

Eigen::Vector3d h_hat(const State& x) {
  const Eigen::Vector3d r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
  return r.cross(v).normalized();
}
double raan_of(const Eigen::Vector3d& h) { return std::atan2(h.x(), -h.y()); }
double inc_of(const Eigen::Vector3d& h) { return std::acos(h.z()); }

// ĥ at the start and the end of a 30-day propagation, as the mean over the first and last orbit
// (removes the short-period wobble).
struct Drift {
  Eigen::Vector3d h0, h1;
};

Drift propagate_with(const std::string& body) {
  static sailforce::host::PluginRegistry registry;
  static bool loaded = false;
  if (!loaded) {
    registry.load(sailforce::host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
    loaded = true;
  }
  EXPECT_TRUE(registry.has_model("third-body"));
  ConfigNode grav = ConfigNode::table();
  grav.set("model", ConfigNode::string("gravity"));
  grav.set("mu_km3_s2", ConfigNode::number(kMu_m3ps2 / 1e9));
  ConfigNode tb = ConfigNode::table();
  tb.set("model", ConfigNode::string("third-body"));
  ConfigNode bodies = ConfigNode::array();
  bodies.push_back(ConfigNode::string(body));
  tb.set("bodies", bodies);
  std::vector<sailforce::host::ForceTerm> forces(2);
  forces[0].model = "gravity";
  forces[0].instance = registry.create("gravity", ConfigView(&grav, "forces[0] (gravity)"), sailforce::PluginContext{});
  forces[1].model = "third-body";
  forces[1].instance =
      registry.create("third-body", ConfigView(&tb, "forces[1] (third-body)"), sailforce::PluginContext{});

  IdentityLaw law;
  sailforce::host::EnvironmentSettings env;  // Sun: ERFA eraEpv00 (the default)
  env.shadow = sailforce::host::Shadow::kNone;
  sailforce::host::Dynamics dyn(forces, law, env, kT0_tt_s, 69.184, kDuration_s);
  sailforce::host::PropagationSettings s;
  s.integrator = sailforce::host::Integrator::kRkf78;
  s.rel_tol = 1e-12;
  s.abs_tol = 1e-9;
  s.duration_s = kDuration_s;
  s.output_step_s = 60.0;
  const double v = std::sqrt(kMu_m3ps2 / kA_m);
  const double cO = std::cos(kRaan_rad), sO = std::sin(kRaan_rad), ci = std::cos(kInc_rad), si = std::sin(kInc_rad);
  const State x0 = {kA_m * cO, kA_m * sO, 0.0, -v * sO * ci, v * cO * ci, v * si};
  const double period = 2 * kPi * std::sqrt(kA_m * kA_m * kA_m / kMu_m3ps2);
  Drift d{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int n0 = 0, n1 = 0;
  const auto res = sailforce::host::propagate(dyn, x0, s, [&](double t, const State& x) {
    if (t <= period) d.h0 += h_hat(x), ++n0;
    if (t >= kDuration_s - period) d.h1 += h_hat(x), ++n1;
  });
  EXPECT_EQ(res.status, sailforce::host::RunStatus::kCompleted) << res.message;
  d.h0 /= n0;
  d.h1 /= n1;
  return d;
}

// (T) integrated by RK4 with 10-minute steps (the body direction changes by < 0.1° per step);
// the result is averaged over the same first and last orbit as the propagation.
Drift theory(const std::function<Eigen::Vector3d(double)>& body_m, double mu_b) {
  const double n = std::sqrt(kMu_m3ps2 / (kA_m * kA_m * kA_m));
  const double period = 2 * kPi / n;
  auto rate = [&](double t, const Eigen::Vector3d& h) -> Eigen::Vector3d {
    const Eigen::Vector3d s = body_m(kT0_tt_s + t);
    const Eigen::Vector3d sh = s.normalized();
    return -1.5 * mu_b / (std::pow(s.norm(), 3) * n) * sh.dot(h) * h.cross(sh);
  };
  Eigen::Vector3d h(std::sin(kInc_rad) * std::sin(kRaan_rad), -std::sin(kInc_rad) * std::cos(kRaan_rad),
                    std::cos(kInc_rad));
  Drift d{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const double dt = 600.0;
  int n0 = 0, n1 = 0;
  for (double t = 0.0; t <= kDuration_s + 1e-6; t += dt) {
    if (t <= period) d.h0 += h, ++n0;
    if (t >= kDuration_s - period) d.h1 += h, ++n1;
    const Eigen::Vector3d k1 = rate(t, h), k2 = rate(t + dt / 2, h + dt / 2 * k1),
                          k3 = rate(t + dt / 2, h + dt / 2 * k2), k4 = rate(t + dt, h + dt * k3);
    h += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  d.h0 /= n0;
  d.h1 /= n1;
  return d;
}

void compare(const std::string& body, const Drift& prop, const Drift& th) {
  const Eigen::Vector3d dp = prop.h1 - prop.h0, dt = th.h1 - th.h0;
  const double rel = (dp - dt).norm() / dt.norm();
  EXPECT_LE(rel, 0.01) << body << ": propagated Δĥ = [" << dp.transpose() << "], theory [" << dt.transpose() << "]";
  const double dO_p = raan_of(prop.h1) - raan_of(prop.h0), dO_t = raan_of(th.h1) - raan_of(th.h0);
  const double di_p = inc_of(prop.h1) - inc_of(prop.h0), di_t = inc_of(th.h1) - inc_of(th.h0);
  // Each element's change within 1 % of |Δĥ| (= √(Δi² + sin²i ΔΩ²) to first order).
  EXPECT_NEAR(std::sin(kInc_rad) * dO_p, std::sin(kInc_rad) * dO_t, 0.01 * dt.norm()) << body;
  EXPECT_NEAR(di_p, di_t, 0.01 * dt.norm()) << body;
  ::testing::Test::RecordProperty(body + "_dRAAN_30d_deg_propagated", sci(dO_p / kDeg));
  ::testing::Test::RecordProperty(body + "_dRAAN_30d_deg_theory", sci(dO_t / kDeg));
  ::testing::Test::RecordProperty(body + "_di_30d_deg_propagated", sci(di_p / kDeg));
  ::testing::Test::RecordProperty(body + "_di_30d_deg_theory", sci(di_t / kDeg));
  ::testing::Test::RecordProperty(body + "_rel_error_dh", sci(rel));
  std::printf("%s: dRAAN %.6e deg (theory %.6e), di %.6e deg (theory %.6e), |dh| rel error %.3e\n", body.c_str(),
              dO_p / kDeg, dO_t / kDeg, di_p / kDeg, di_t / kDeg, rel);
}

TEST(ThirdBodySecular, SunNodeAndInclinationDriftOver30DaysMatchOrbitAveragedTheory) {
  const Drift prop = propagate_with("sun");
  const Drift th = theory([](double t) { return astro::sun_position_gcrf_m(t); }, astro::kSunMuDe440_m3ps2);
  compare("sun", prop, th);
}

TEST(ThirdBodySecular, MoonNodeAndInclinationDriftOver30DaysMatchOrbitAveragedTheory) {
  const Drift prop = propagate_with("moon");
  const Drift th = theory([](double t) { return astro::moon_position_gcrf_m(t); }, astro::kMoonMuDe440_m3ps2);
  compare("moon", prop, th);
}

}  // namespace
