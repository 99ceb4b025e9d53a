// The `drag` plugin, loaded by name through the host's registry, against the closed form
// a = −½ ρ C_D (A |n̂·v̂_rel|/m) |v_rel| v_rel evaluated here by hand at chosen states: face-on,
// edge-on, 45°, the co-rotation of the atmosphere, and its diagnostics.
#include <sailforce/host/registry.hpp>
#include <sailforce/radiation/optics.hpp>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built drag plugin"
#endif

namespace {

using sailforce::ConfigNode;
using sailforce::ConfigView;

constexpr double kRho = 1.0e-13;  // kg/m³, the constant atmosphere of these tests
constexpr double kCd = 2.2;
constexpr double kArea = 80.0;          // m²
constexpr double kMass = 16.0;          // kg
constexpr double kOmega = 7.292115e-5;  // rad/s, written here, not taken from the plugin

class Sink final : public sailforce::DiagnosticSink {
 public:
  void scalar(std::string_view k, double v) override { scalars[std::string(k)] = v; }
  void vector(std::string_view k, const Eigen::Vector3d& v) override { vectors[std::string(k)] = v; }
  void text(std::string_view k, std::string_view v) override { texts[std::string(k)] = std::string(v); }
  std::map<std::string, double> scalars;
  std::map<std::string, Eigen::Vector3d> vectors;
  std::map<std::string, std::string> texts;
};

class DragAcceleration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<sailforce::host::PluginRegistry>();
    registry_->load(sailforce::host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { registry_.reset(); }

  // A drag model with a constant atmosphere (rotating or not) and the test's spacecraft.
  sailforce::host::ModelPtr make(bool rotating) {
    ConfigNode cfg = ConfigNode::table();
    cfg.set("model", ConfigNode::string("drag"));
    cfg.set("atmosphere", ConfigNode::string("constant"));
    cfg.set("density_kg_m3", ConfigNode::number(kRho));
    cfg.set("rotating_atmosphere", ConfigNode::boolean(rotating));
    ConfigNode sc = ConfigNode::table();
    sc.set("mass_kg", ConfigNode::number(kMass));
    sc.set("sail_area_m2", ConfigNode::number(kArea));
    sc.set("drag_coefficient", ConfigNode::number(kCd));
    sailforce::PluginContext ctx;
    ctx.model_name = "drag";
    ctx.spacecraft = ConfigView(&sc, "spacecraft");
    ctx.craft = sailforce::radiation::parse_spacecraft(ctx.spacecraft);
    ctx.craft = sailforce::radiation::parse_spacecraft(ctx.spacecraft);  // as the host does
    return registry_->create("drag", ConfigView(&cfg, "forces[0] (drag)"), ctx);
  }

  // An attitude whose body +z (the sail normal) is n.
  static sailforce::EvalContext context(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
    sailforce::EvalContext c;
    c.r_gcrf_m = r;
    c.v_gcrf_mps = v;
    const Eigen::Vector3d z = n.normalized();
    const Eigen::Vector3d x = (std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
    const Eigen::Vector3d xo = (x - x.dot(z) * z).normalized();
    c.rot_gcrf_from_body.col(0) = xo;
    c.rot_gcrf_from_body.col(1) = z.cross(xo);
    c.rot_gcrf_from_body.col(2) = z;
    c.r_sun_gcrf_m = Eigen::Vector3d(1.496e11, 0.0, 0.0);
    return c;
  }

  static std::unique_ptr<sailforce::host::PluginRegistry> registry_;
};
std::unique_ptr<sailforce::host::PluginRegistry> DragAcceleration::registry_;

// An equatorial-plane state: r along x, v along y (so ω ẑ × r is along v).
const Eigen::Vector3d kR(7000e3, 0.0, 0.0);
const Eigen::Vector3d kV(0.0, 7500.0, 0.0);

TEST_F(DragAcceleration, FaceOnIsHalfRhoCdAOverMTimesVSquaredAgainstV) {
  ASSERT_TRUE(registry_->has_model("drag"));
  const auto m = make(false);
  const Eigen::Vector3d a = m->acceleration_gcrf_mps2(context(kR, kV, kV));
  // ½ · 1e-13 · 2.2 · 80/16 · 7500² = 3.09375e-5 m/s², along −ŷ.
  EXPECT_NEAR(a.y(), -3.09375e-5, 1e-18);
  EXPECT_EQ(a.x(), 0.0);
  EXPECT_EQ(a.z(), 0.0);
  // The back face towards the flow: the same (both faces alike).
  EXPECT_NEAR(m->acceleration_gcrf_mps2(context(kR, kV, -kV)).y(), -3.09375e-5, 1e-18);
}

TEST_F(DragAcceleration, EdgeOnIsZeroAndFortyFiveDegreesIsCosineScaled) {
  const auto m = make(false);
  EXPECT_LT(m->acceleration_gcrf_mps2(context(kR, kV, Eigen::Vector3d::UnitZ())).norm(), 1e-25);
  EXPECT_LT(m->acceleration_gcrf_mps2(context(kR, kV, Eigen::Vector3d::UnitX())).norm(), 1e-25);
  // n̂ at 45° from v̂: A_p = A cos 45°, the force still along −v̂ (no lift in this model).
  const Eigen::Vector3d a = m->acceleration_gcrf_mps2(context(kR, kV, Eigen::Vector3d(0.0, 1.0, 1.0)));
  EXPECT_NEAR(a.y(), -3.09375e-5 * std::sqrt(0.5), 1e-18);
  EXPECT_NEAR(a.z(), 0.0, 1e-20);
  EXPECT_NEAR(a.x(), 0.0, 1e-20);
}

TEST_F(DragAcceleration, CorotatingAtmosphereSlowsTheRelativeFlow) {
  const auto m = make(true);
  // ω r = 7.292115e-5 · 7e6 = 510.44805 m/s along +ŷ: v_rel = 6989.55195 m/s.
  const double v_rel = 7500.0 - kOmega * 7000e3;
  ASSERT_NEAR(v_rel, 6989.55195, 1e-9);
  const Eigen::Vector3d a = m->acceleration_gcrf_mps2(context(kR, kV, kV));
  EXPECT_NEAR(a.y(), -0.5 * kRho * kCd * kArea / kMass * v_rel * v_rel, 1e-18);
  // A general state: v_rel = v − ω ẑ × r written component by component; the force along −v̂_rel.
  const Eigen::Vector3d r(4000e3, -3000e3, 5000e3), v(-2000.0, 5000.0, 4500.0);
  const Eigen::Vector3d vr(v.x() + kOmega * r.y(), v.y() - kOmega * r.x(), v.z());
  const Eigen::Vector3d n(0.3, 0.5, -0.81);
  const double cos_inc = std::abs(n.normalized().dot(vr.normalized()));
  const Eigen::Vector3d want = -0.5 * kRho * kCd * kArea * cos_inc / kMass * vr.norm() * vr;
  const Eigen::Vector3d got = m->acceleration_gcrf_mps2(context(r, v, n));
  EXPECT_LE((got - want).norm(), 1e-13 * want.norm());
  EXPECT_NEAR(got.normalized().dot(-vr.normalized()), 1.0, 1e-15);  // opposite v_rel
  // Not opposite the inertial velocity: the co-rotation turns the flow by ~ω r / v.
  EXPECT_LT(got.normalized().dot(-v.normalized()), 1.0 - 1e-4);
}

TEST_F(DragAcceleration, DegenerateStatesGiveFiniteAccelerations) {
  // The integrator may probe anything: at rest in the flow (v_rel = 0), the Earth's centre, far out.
  for (const bool rotating : {false, true}) {
    const auto m = make(rotating);
    const Eigen::Vector3d at_rest = m->acceleration_gcrf_mps2(context(kR, Eigen::Vector3d::Zero(), kV));
    if (rotating)
      EXPECT_TRUE(at_rest.allFinite());  // the wind −ω ẑ × r still blows
    else
      EXPECT_EQ(at_rest.norm(), 0.0);  // v_rel = 0: no flow, no force
    EXPECT_TRUE(m->acceleration_gcrf_mps2(context(Eigen::Vector3d::Zero(), kV, kV)).allFinite());
    EXPECT_TRUE(m->acceleration_gcrf_mps2(context(Eigen::Vector3d(1e11, 0.0, 0.0), kV, kV)).allFinite());
  }
  // The same for the tabled atmospheres, via a model whose table is read (harris-priester default).
  ConfigNode cfg = ConfigNode::table();
  cfg.set("model", ConfigNode::string("drag"));
  ConfigNode sc = ConfigNode::table();
  sc.set("mass_kg", ConfigNode::number(kMass));
  sc.set("sail_area_m2", ConfigNode::number(kArea));
  sailforce::PluginContext ctx;
  ctx.spacecraft = ConfigView(&sc, "spacecraft");
  ctx.craft = sailforce::radiation::parse_spacecraft(ctx.spacecraft);
  for (const char* atm : {"harris-priester", "exponential"}) {
    cfg.set("atmosphere", ConfigNode::string(atm));
    const auto m = registry_->create("drag", ConfigView(&cfg, "forces[0] (drag)"), ctx);
    for (const Eigen::Vector3d& r :
         {Eigen::Vector3d::Zero().eval(), Eigen::Vector3d(0.0, 0.0, 6.0e6), Eigen::Vector3d(1e11, 0.0, 0.0)}) {
      const Eigen::Vector3d a = m->acceleration_gcrf_mps2(context(r, kV, kV));
      EXPECT_TRUE(a.allFinite()) << atm << " at |r| = " << r.norm();
    }
  }
}

TEST_F(DragAcceleration, DiagnosticsReportDensitySpeedAndProjectedArea) {
  const auto m = make(true);
  Sink s;
  m->diagnostics(context(kR, kV, Eigen::Vector3d(0.0, 1.0, 1.0)), s);
  EXPECT_EQ(s.scalars.at("density_kg_m3"), kRho);
  EXPECT_NEAR(s.scalars.at("v_rel_mps"), 6989.55195, 1e-9);
  EXPECT_NEAR(s.scalars.at("projected_area_m2"), 80.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.scalars.at("geodetic_altitude_km"), 7000.0 - 6378.137, 1e-9);  // on the equator
  EXPECT_EQ(s.texts.at("atmosphere"), "constant");
}

}  // namespace
