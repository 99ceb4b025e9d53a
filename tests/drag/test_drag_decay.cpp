// Orbit decay under the `drag` plugin, propagated by the host (registry, Dynamics, propagate())
// with the `gravity` plugin, against the secular rate of a circular orbit under tangential drag.
//
// Energy: da/dt = (2 a²/μ) v⃗ · a⃗_drag (the force's power). With the sail face-on
// to the flow, a⃗_drag = −½ ρ C_D (A/m) |v_rel| v⃗_rel, and on a circular orbit v = √(μ/a):
//   non-rotating atmosphere: da/dt = −ρ C_D (A/m) √(μ a)
//   co-rotating atmosphere:  da/dt = −ρ C_D (A/m) √(μ a) · f,
//     f = ⟨ |v_rel| (v − ω a cos i) ⟩_u / v²,  |v_rel|² = v² − 2 ω a v cos i + ω² a² (1 − sin² i sin² u)
//     (≈ (1 − ω a cos i / v)², 1.9 % above 1 for the retrograde 98.25° orbit; here averaged over
//     the argument of latitude u by the trapezoid rule, exact for this periodic integrand).
// With ρ constant, √a falls linearly: √a(t) = √a₀ − ½ ρ C_D (A/m) √μ f t.
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/radiation/optics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built drag and gravity plugins"
#endif

namespace {

using sailforce::ConfigNode;
using sailforce::ConfigView;
using sailforce::host::State;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 398600.4415e9;   // m³/s², given to the gravity model explicitly
constexpr double kOmega = 7.292115e-5;  // rad/s
constexpr double kRho = 1.0e-13, kCd = 2.2, kArea = 80.0, kMass = 16.0;
constexpr double kA0 = 7093.1363e3;  // the paper's ACS3 orbit
constexpr double kInc = 98.249 * kPi / 180.0;
constexpr double kTt0 = 727012869.184;  // 2023-01-15T00:00:00 UTC

// Sail normal along the flow: v̂ (non-rotating) or v̂_rel = (v − ω ẑ × r)/|·| (co-rotating).
class FaceOnLaw final : public sailforce::host::AttitudeLaw {
 public:
  explicit FaceOnLaw(double omega) : omega_(omega) {}
  Eigen::Matrix3d rot_gcrf_from_body(const sailforce::host::AttitudeInput& in) const override {
    const Eigen::Vector3d& r = in.r_gcrf_m;
    const Eigen::Vector3d z = (in.v_gcrf_mps - omega_ * Eigen::Vector3d(-r.y(), r.x(), 0.0)).normalized();
    const Eigen::Vector3d x = r.normalized().cross(z).normalized();
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = z.cross(x);
    m.col(2) = z;
    return m;
  }
  std::string name() const override { return "face-on"; }

 private:
  double omega_;
};

double semi_major_axis_m(const State& x) {  // vis-viva
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  const double v2 = x[3] * x[3] + x[4] * x[4] + x[5] * x[5];
  return 1.0 / (2.0 / r - v2 / kMu);
}

// f of the header comment, by the trapezoid rule over u.
double corotation_factor(double a, double inc) {
  const double v = std::sqrt(kMu / a);
  const int n = 720;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double su = std::sin(2.0 * kPi * k / n);
    const double vrel2 = v * v - 2.0 * kOmega * a * v * std::cos(inc) +
                         kOmega * kOmega * a * a * (1.0 - std::sin(inc) * std::sin(inc) * su * su);
    sum += std::sqrt(vrel2) * (v - kOmega * a * std::cos(inc));
  }
  return sum / n / (v * v);
}

class DragDecay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<sailforce::host::PluginRegistry>();
    registry_->load(sailforce::host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { registry_.reset(); }

  // Δa [m] after `days` of point-mass gravity + constant-density drag, face-on.
  double propagate_delta_a(bool rotating, double days) {
    std::vector<sailforce::host::ForceTerm> forces;
    ConfigNode grav = ConfigNode::table();
    grav.set("model", ConfigNode::string("gravity"));
    grav.set("mu_km3_s2", ConfigNode::number(kMu / 1e9));
    ConfigNode drag = ConfigNode::table();
    drag.set("model", ConfigNode::string("drag"));
    drag.set("atmosphere", ConfigNode::string("constant"));
    drag.set("density_kg_m3", ConfigNode::number(kRho));
    drag.set("rotating_atmosphere", ConfigNode::boolean(rotating));
    ConfigNode sc = ConfigNode::table();
    sc.set("mass_kg", ConfigNode::number(kMass));
    sc.set("sail_area_m2", ConfigNode::number(kArea));
    sc.set("drag_coefficient", ConfigNode::number(kCd));
    for (auto* cfg : {&grav, &drag}) {
      sailforce::PluginContext ctx;
      ctx.spacecraft = ConfigView(&sc, "spacecraft");
      ctx.craft = sailforce::radiation::parse_spacecraft(ctx.spacecraft);  // as the host does
      sailforce::host::ForceTerm t;
      t.model = cfg->find("model")->as_string();
      ctx.model_name = t.model;
      t.instance = registry_->create(t.model, ConfigView(cfg, "forces (" + t.model + ")"), ctx);
      forces.push_back(std::move(t));
    }
    const FaceOnLaw law(rotating ? kOmega : 0.0);
    sailforce::host::EnvironmentSettings env;
    env.shadow = sailforce::host::Shadow::kNone;
    const double duration = days * 86400.0;
    sailforce::host::Dynamics dyn(forces, law, env, kTt0, 69.184, duration);
    sailforce::host::PropagationSettings s;
    s.integrator = sailforce::host::Integrator::kDp54;
    s.rel_tol = 1e-12;
    s.abs_tol = 1e-9;
    s.duration_s = duration;
    s.output_step_s = 0.0;
    // Circular, ascending node on +x: r = a x̂, v = v (0, cos i, sin i).
    const double v = std::sqrt(kMu / kA0);
    const State x0{kA0, 0.0, 0.0, 0.0, v * std::cos(kInc), v * std::sin(kInc)};
    const auto res = sailforce::host::propagate(dyn, x0, s, [](double, const State&) {});
    EXPECT_EQ(res.status, sailforce::host::RunStatus::kCompleted) << res.message;
    return semi_major_axis_m(res.x_end) - semi_major_axis_m(x0);
  }

  static double predicted_delta_a(double f, double days) {
    const double sqrt_a = std::sqrt(kA0) - 0.5 * kRho * kCd * kArea / kMass * std::sqrt(kMu) * f * days * 86400.0;
    return sqrt_a * sqrt_a - kA0;
  }

  static std::unique_ptr<sailforce::host::PluginRegistry> registry_;
};
std::unique_ptr<sailforce::host::PluginRegistry> DragDecay::registry_;

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

TEST_F(DragDecay, NonRotatingAtmosphereMatchesSecularRate) {
  // ≈ −5.06 km in one day (da/dt = −0.0585 m/s).
  const double got = propagate_delta_a(false, 1.0);
  const double want = predicted_delta_a(1.0, 1.0);
  ASSERT_LT(want, -5000.0);
  const double rel = std::abs(got / want - 1.0);
  // Observed 5.3e-7: the osculating a of the end state against the secular rate.
  EXPECT_LE(rel, 1e-4) << "got " << got << " m, want " << want << " m";
  RecordProperty("rel_error_delta_a", sci(rel));
}

TEST_F(DragDecay, CorotatingAtmosphereAddsTheRelativeWindFactor) {
  const double f = corotation_factor(kA0, kInc);
  // (1 − ω a cos i / v)² = 1.0193 for i = 98.25°; the cross-track wind adds ~0.1 %.
  const double w = kOmega * kA0 / std::sqrt(kMu / kA0);
  EXPECT_NEAR(f, std::pow(1.0 - w * std::cos(kInc), 2), 3e-3);
  const double got = propagate_delta_a(true, 1.0);
  const double want = predicted_delta_a(f, 1.0);
  const double rel = std::abs(got / want - 1.0);
  // Observed 1.0e-5: the cross-track wind varies twice per revolution, so a oscillates by
  // ~3 cm about its secular decline and the end state samples one phase of it. Leaving out the
  // cross-track term of f (0.12 %) or the co-rotation (1.9 %) fails this bound.
  EXPECT_LE(rel, 1e-4) << "got " << got << " m, want " << want << " m";
  // The co-rotation is really in: the non-rotating prediction is 1.9 % off.
  EXPECT_GT(std::abs(got / predicted_delta_a(1.0, 1.0) - 1.0), 0.01);
  RecordProperty("rel_error_delta_a", sci(rel));
}

}  // namespace
