// [environment] shadow, the one shadow setting: each value's effect on the real srp.optical plugin
// through the host's right-hand side (Dynamics), in the umbra, the penumbra and full Sun. The
// expectations are computed here: an ideal sail facing the Sun feels a_c ŝ unshadowed (paper
// Eq. 6 defines a_c so), and the penumbra's visible fraction ν comes from the apparent disks of
// the Sun and the Earth as seen from the sail (Montenbruck & Gill §3.4.2), written out below.
#include <sailforce/constants.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/toml_reader.hpp>
#include <sailforce/radiation/optics.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built plugins"
#endif

namespace {
using namespace sailforce;
using host::Shadow;
using host::State;

constexpr double kPi = 3.14159265358979323846;
constexpr double kAc_mps2 = 4.5e-5;       // [spacecraft] characteristic_acceleration_mm_s2 = 0.045
constexpr double kTt0_s = 727012869.184;  // 2023-01-15T00:00:00 UTC as TT seconds since J2000
constexpr double kAltitude_m = 715e3;

// The sail normal along ŝ (front to the Sun, normal incidence).
class FaceTheSun final : public AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const AttitudeInput& in) const override {
    const Eigen::Vector3d z = in.s_hat_gcrf;
    const Eigen::Vector3d x = z.unitOrthogonal();
    Eigen::Matrix3d m;
    m << x, z.cross(x), z;
    return m;
  }
  std::string name() const override { return "face-the-sun"; }
};

// Visible fraction of the solar disk from r (Earth-centred) with the Sun at r_sun: the disks of
// apparent radii a (Sun) and b (Earth) at angular separation c overlap in a lens of area A.
double visible_fraction(const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun) {
  const Eigen::Vector3d to_sun = r_sun - r;
  const double a = std::asin(kSunRadius_m / to_sun.norm());
  const double b = std::asin(kEarthRadius_m / r.norm());
  // (clamped: exactly behind the Earth the rounded cosine may pass −1)
  const double c = std::acos(std::clamp((-r).dot(to_sun) / (r.norm() * to_sun.norm()), -1.0, 1.0));
  if (c >= a + b) return 1.0;
  if (c <= b - a) return 0.0;
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(a * a - x * x);
  const double lens = a * a * std::acos(x / a) + b * b * std::acos((c - x) / b) - c * y;
  return 1.0 - lens / (kPi * a * a);
}

class ShadowSetting : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<host::PluginRegistry>();
    registry_->load(host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { registry_.reset(); }

  void SetUp() override {
    ASSERT_TRUE(registry_->has_model("srp.optical"));
    spacecraft_ = ConfigNode::table();
    spacecraft_.set("characteristic_acceleration_mm_s2", ConfigNode::number(kAc_mps2 * 1e3));
    spacecraft_.set("optics", ConfigNode::string("ideal"));
    cfg_ = ConfigNode::table();
    cfg_.set("model", ConfigNode::string("srp.optical"));
    PluginContext ctx;
    ctx.spacecraft = ConfigView(&spacecraft_, "spacecraft");
    ctx.craft = radiation::parse_spacecraft(ctx.spacecraft);  // as the host does
    host::ForceTerm term;
    term.model = term.plugin = "srp.optical";
    term.instance = registry_->create("srp.optical", ConfigView(&cfg_, "forces[0] (srp.optical)"), ctx);
    forces_.push_back(std::move(term));
  }

  // SRP acceleration [m/s²] from the host's right-hand side at r (t = 0) with the given setting.
  Eigen::Vector3d srp(Shadow shadow, const Eigen::Vector3d& r) const {
    host::EnvironmentSettings env;
    env.shadow = shadow;
    const host::Dynamics dyn(forces_, law_, env, kTt0_s, 69.184, 86400.0);
    const Eigen::Vector3d v = r.cross(Eigen::Vector3d::UnitZ()).normalized() * 7.5e3;
    State dxdt{};
    dyn({r.x(), r.y(), r.z(), v.x(), v.y(), v.z()}, dxdt, 0.0);
    return {dxdt[3], dxdt[4], dxdt[5]};
  }
  Eigen::Vector3d sun() const {
    const host::Dynamics dyn(forces_, law_, {}, kTt0_s, 69.184, 86400.0);
    return dyn.sun_gcrf_m(0.0);
  }
  // On the circle of radius R⊕ + 715 km through the anti-Sun point, at angle θ from it.
  Eigen::Vector3d at(double theta) const {
    const Eigen::Vector3d u = sun().normalized();
    const Eigen::Vector3d e = u.unitOrthogonal();
    return (kEarthRadius_m + kAltitude_m) * (-std::cos(theta) * u + std::sin(theta) * e);
  }
  // The point of that circle where the independent disk geometry above gives ν = target
  // (bisection on θ: ν grows from 0 behind the Earth to 1 over the terminator).
  Eigen::Vector3d at_visible_fraction(double target) const {
    double lo = 0.0, hi = kPi / 2;
    for (int i = 0; i < 100; ++i) {
      const double m = 0.5 * (lo + hi);
      (visible_fraction(at(m), sun()) < target ? lo : hi) = m;
    }
    return at(0.5 * (lo + hi));
  }
  // The unshadowed acceleration: a_c along ŝ (Sun → sail) for the ideal sail facing the Sun.
  Eigen::Vector3d unshadowed(const Eigen::Vector3d& r) const { return kAc_mps2 * (r - sun()).normalized(); }

  static std::unique_ptr<host::PluginRegistry> registry_;
  ConfigNode spacecraft_, cfg_;
  std::vector<host::ForceTerm> forces_;
  FaceTheSun law_;
};
std::unique_ptr<host::PluginRegistry> ShadowSetting::registry_;

void expect_near(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LE((got - want).norm(), 1e-9 * kAc_mps2)
      << what << ": got [" << got.transpose() << "], want [" << want.transpose() << "]";
}

TEST_F(ShadowSetting, NoneGivesTheUnshadowedAccelerationInTheUmbra) {
  const Eigen::Vector3d r = at(0.0);  // behind the Earth: no part of the Sun visible
  ASSERT_EQ(visible_fraction(r, sun()), 0.0);
  expect_near(srp(Shadow::kNone, r), unshadowed(r), "none");
  expect_near(srp(Shadow::kConicalHard, r), Eigen::Vector3d::Zero(), "conical-hard");
  expect_near(srp(Shadow::kConical, r), Eigen::Vector3d::Zero(), "conical");
}

TEST_F(ShadowSetting, PenumbraIsZeroWhenHardAndTheVisibleFractionWhenConical) {
  const Eigen::Vector3d r = at_visible_fraction(0.5);
  const double nu = visible_fraction(r, sun());
  ASSERT_GT(nu, 0.4);
  ASSERT_LT(nu, 0.6);
  expect_near(srp(Shadow::kConicalHard, r), Eigen::Vector3d::Zero(), "conical-hard");
  expect_near(srp(Shadow::kConical, r), nu * unshadowed(r), "conical");
  expect_near(srp(Shadow::kNone, r), unshadowed(r), "none");
}

TEST_F(ShadowSetting, ContextKeepsTheGeometryAndAppliesTheSetting) {
  // In the penumbra the context reports the visible fraction (the geometry, for dependent.csv
  // and eval) whatever the setting, and hands the models the setting's factor.
  const Eigen::Vector3d r = at_visible_fraction(0.3);
  const double nu = visible_fraction(r, sun());
  ASSERT_GT(nu, 0.2);
  ASSERT_LT(nu, 0.4);
  const State x{r.x(), r.y(), r.z(), 0.0, 7.5e3, 0.0};
  const auto context = [&](Shadow shadow) {
    host::EnvironmentSettings env;
    env.shadow = shadow;
    return host::Dynamics(forces_, law_, env, kTt0_s, 69.184, 86400.0).context(0.0, x, EvalNeeds::kShadowFactor);
  };
  const EvalContext hard = context(Shadow::kConicalHard), soft = context(Shadow::kConical),
                    none = context(Shadow::kNone);
  EXPECT_NEAR(hard.sun_fraction, nu, 1e-9);
  EXPECT_FALSE(hard.sunlit);
  EXPECT_EQ(hard.shadow_factor, 0.0);
  EXPECT_NEAR(soft.sun_fraction, nu, 1e-9);
  EXPECT_NEAR(soft.shadow_factor, nu, 1e-9);
  EXPECT_EQ(none.sun_fraction, 1.0);
  EXPECT_TRUE(none.sunlit);
  EXPECT_EQ(none.shadow_factor, 1.0);
}

TEST_F(ShadowSetting, AFrozenHardShadowFollowsTheSegmentAndKeepsTheGeometryForWhoAsks) {
  // With shadow events the host holds `sunlit` per segment. In the penumbra, a segment frozen lit
  // gives the unshadowed SRP and one frozen dark none, without the cone geometry; the visible
  // fraction is still there for kSunFraction and for the full context (diagnostics, eval).
  const Eigen::Vector3d r = at_visible_fraction(0.5);
  const double nu = visible_fraction(r, sun());
  ASSERT_GT(nu, 0.4);
  ASSERT_LT(nu, 0.6);
  const Eigen::Vector3d v = r.cross(Eigen::Vector3d::UnitZ()).normalized() * 7.5e3;
  const State x{r.x(), r.y(), r.z(), v.x(), v.y(), v.z()};
  host::Dynamics dyn(forces_, law_, {}, kTt0_s, 69.184, 86400.0);  // conical-hard, the default
  for (const int frozen : {1, 0}) {
    dyn.freeze_sunlit(frozen);
    State dxdt{};
    dyn(x, dxdt, 0.0);
    expect_near({dxdt[3], dxdt[4], dxdt[5]}, frozen ? unshadowed(r) : Eigen::Vector3d::Zero(), "frozen");
    const EvalContext factor = dyn.context(0.0, x, EvalNeeds::kShadowFactor);
    EXPECT_EQ(factor.sunlit, frozen == 1);
    EXPECT_EQ(factor.shadow_factor, frozen ? 1.0 : 0.0);
    EXPECT_NEAR(dyn.context(0.0, x, EvalNeeds::kShadowFactor | EvalNeeds::kSunFraction).sun_fraction, nu, 1e-9);
    const EvalContext all = dyn.context(0.0, x);
    EXPECT_NEAR(all.sun_fraction, nu, 1e-9);
    EXPECT_EQ(all.sunlit, frozen == 1);
    EXPECT_EQ(all.shadow_factor, factor.shadow_factor);
  }
}

TEST_F(ShadowSetting, FullSunIsUnshadowedWithEverySetting) {
  const Eigen::Vector3d r = at(kPi / 2);  // over the terminator, well outside the shadow cones
  ASSERT_EQ(visible_fraction(r, sun()), 1.0);
  for (const Shadow s : {Shadow::kConicalHard, Shadow::kConical, Shadow::kNone})
    expect_near(srp(s, r), unshadowed(r), std::string(host::to_string(s)).c_str());
}

TEST(ShadowSettingScenario, ReadsEachNameAndDefaultsToTheHardShadow) {
  const std::string base =
      "[epoch]\nutc = \"2023-01-15T00:00:00\"\n[orbit]\naltitude_km = 715.0\ninclination_deg = 98.0\n"
      "raan_deg = 0.0\n[spacecraft]\ncharacteristic_acceleration_mm_s2 = 0.045\n[attitude]\nlaw = "
      "\"sun-pointing\"\n[[forces]]\nmodel = \"srp.optical\"\n[propagation]\nduration_days = 1.0\n";
  const auto load = [&](const std::string& extra) {
    return host::scenario_from_tree(host::read_toml_text(base + extra, "shadow.toml"), "shadow.toml");
  };
  EXPECT_EQ(load("").environment.shadow, Shadow::kConicalHard);
  EXPECT_EQ(load("[environment]\nshadow = \"conical-hard\"\n").environment.shadow, Shadow::kConicalHard);
  EXPECT_EQ(load("[environment]\nshadow = \"conical\"\n").environment.shadow, Shadow::kConical);
  EXPECT_EQ(load("[environment]\nshadow = \"none\"\n").environment.shadow, Shadow::kNone);
  EXPECT_EQ(host::to_string(Shadow::kConicalHard), "conical-hard");
  EXPECT_EQ(host::to_string(Shadow::kConical), "conical");
  EXPECT_EQ(host::to_string(Shadow::kNone), "none");
}

}  // namespace
