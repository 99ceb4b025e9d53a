// Tests of drag.exponential against independent values: numbers typed from Vallado's Table 8-4,
// hand computations (derivations in the comments), geometric identities. Only the installed
// sailforce API is used (ConfigNode/ConfigView to build settings in code, EvalContext).
#include "drag_exponential.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>  // cross()

#include <cmath>
#include <map>
#include <string>

namespace {
using drag_exponential::ExponentialDrag;
using sailforce::ConfigNode;
using sailforce::ConfigView;

constexpr double kR = 6378136.3;  // sphere of sailforce::kEarthRadius_m [m]

/// A [[forces]] table and a [spacecraft] table built in code, as the host would from TOML.
struct Tables {
  ConfigNode forces = ConfigNode::table();
  ConfigNode spacecraft = ConfigNode::table();
  Tables() {
    forces.set("model", ConfigNode::string("drag.exponential"));
    spacecraft.set("mass_kg", ConfigNode::number(16.0));
    spacecraft.set("sail_area_m2", ConfigNode::number(80.0));
  }
  ExponentialDrag make() const {
    sailforce::PluginContext ctx;
    ctx.spacecraft = ConfigView(&spacecraft, "spacecraft");
    // What the host parses from [spacecraft] before it creates a model: here the keys the model reads.
    if (const ConfigNode* m = spacecraft.find("mass_kg")) ctx.craft.mass_kg = m->as_number();
    if (const ConfigNode* a = spacecraft.find("sail_area_m2")) ctx.craft.sail_area_m2 = a->as_number();
    ctx.model_name = "drag.exponential";
    return ExponentialDrag(ConfigView(&forces, "forces[1] (drag.exponential)"), ctx);
  }
};

/// Attitude with body +z (the sail normal) along n.
Eigen::Matrix3d frame_with_normal(const Eigen::Vector3d& n) {
  const Eigen::Vector3d z = n.normalized();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = z.cross(x);
  m.col(2) = z;
  return m;
}

/// 400 km above the sphere on the GCRF x axis, 7669 m/s along +y, sail normal n.
sailforce::EvalContext leo_context(const Eigen::Vector3d& n) {
  sailforce::EvalContext ctx;
  ctx.r_gcrf_m = {kR + 400e3, 0.0, 0.0};
  ctx.v_gcrf_mps = {0.0, 7669.0, 0.0};
  ctx.rot_gcrf_from_body = frame_with_normal(n);
  return ctx;
}

TEST(ExponentialAtmosphere, TableDensityAtNodesEqualsVallado84) {
  // Values typed from Vallado (2013) Table 8-4, not read from the implementation.
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(0.0), 1.225);
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(100.0), 5.297e-7);
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(150.0), 2.070e-9);
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(350.0), 9.518e-12);
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(400.0), 3.725e-12);
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(700.0), 3.614e-14);
  EXPECT_DOUBLE_EQ(drag_exponential::density_kgpm3(1000.0), 3.019e-15);
  EXPECT_EQ(drag_exponential::vallado_table_8_4().size(), 28u);
}

TEST(ExponentialAtmosphere, ScaleHeightInterpolationWithinBands) {
  // ρ(375) = 9.518e-12 exp(−25/53.298) = 5.954361581660e-12 (350 km band, H = 53.298 km)
  EXPECT_NEAR(drag_exponential::density_kgpm3(375.0), 5.954361581660e-12, 1e-24);
  // ρ(425) = 3.725e-12 exp(−25/58.515) = 2.429841365233e-12 (400 km band, H = 58.515 km)
  EXPECT_NEAR(drag_exponential::density_kgpm3(425.0), 2.429841365233e-12, 1e-24);
  // Above the table the last band continues: ρ(1100) = 3.019e-15 exp(−100/268) = 2.078801077264e-15
  EXPECT_NEAR(drag_exponential::density_kgpm3(1100.0), 2.078801077264e-15, 1e-27);
  // One scale height above a base (inside the 500–600 km band, H = 63.822 km), ρ falls by e.
  EXPECT_NEAR(drag_exponential::density_kgpm3(500.0 + 63.822) * std::exp(1.0), 6.967e-13, 1e-25);
}

TEST(ExponentialAtmosphere, BandsJoinAtTheNextBaseAltitude) {
  // Each band extrapolated to the next base reproduces that base's density within 0.2 %
  // (Table 8-4 is built that way): a typo in a density or a scale height breaks this.
  const auto table = drag_exponential::vallado_table_8_4();
  for (std::size_t i = 0; i + 1 < table.size(); ++i) {
    const auto& b = table[i];
    const auto& next = table[i + 1];
    const double extrapolated =
        b.base_density_kgpm3 * std::exp(-(next.base_altitude_km - b.base_altitude_km) / b.scale_height_km);
    EXPECT_NEAR(extrapolated / next.base_density_kgpm3, 1.0, 2e-3) << "band " << b.base_altitude_km << " km";
    EXPECT_LT(b.base_altitude_km, next.base_altitude_km);
  }
}

TEST(ExponentialAtmosphere, EllipsoidalAltitudeAtEquatorAndPole) {
  // Equator: |r| − a = 6778136.3 − 6378137 = 399999.3 m.
  EXPECT_NEAR(drag_exponential::ellipsoidal_altitude_m({kR + 400e3, 0.0, 0.0}), 399999.3, 1e-6);
  // Pole: |r| − b, b = a (1 − f) = 6356752.314245 m → 421383.985755 m.
  EXPECT_NEAR(drag_exponential::ellipsoidal_altitude_m({0.0, 0.0, kR + 400e3}), 421383.985755, 1e-5);
}

TEST(DragExponential, DragIsAntiParallelToRelativeVelocity) {
  Tables s;
  const ExponentialDrag m = s.make();
  sailforce::EvalContext ctx = leo_context(Eigen::Vector3d(0.3, 1.0, 0.5));
  ctx.r_gcrf_m = {5.0e6, 3.0e6, 3.5e6};  // inclined, off-axis: ω×r has all components
  ctx.v_gcrf_mps = {-4000.0, 5500.0, 2000.0};
  // v_rel = v − ω×r with ω = 7.292115e-5 ẑ rad/s, written out: ω×r = ω (−r_y, r_x, 0).
  const double w = 7.292115e-5;
  const Eigen::Vector3d v_rel = ctx.v_gcrf_mps - Eigen::Vector3d(-w * ctx.r_gcrf_m.y(), w * ctx.r_gcrf_m.x(), 0.0);
  const Eigen::Vector3d a = m.acceleration_gcrf_mps2(ctx);
  ASSERT_GT(a.norm(), 0.0);
  EXPECT_NEAR(a.normalized().dot(v_rel.normalized()), -1.0, 1e-12);
  EXPECT_LT(a.cross(v_rel).norm() / (a.norm() * v_rel.norm()), 1e-12);
}

TEST(DragExponential, EdgeOnSailFeelsNoDrag) {
  Tables s;
  s.forces.set("rotating_atmosphere", ConfigNode::boolean(false));
  // Still atmosphere: v_rel = v = 7669 ŷ; a normal along x̂ (radial) or ẑ is edge-on.
  EXPECT_EQ(s.make().acceleration_gcrf_mps2(leo_context(Eigen::Vector3d::UnitX())).norm(), 0.0);
  EXPECT_EQ(s.make().acceleration_gcrf_mps2(leo_context(Eigen::Vector3d::UnitZ())).norm(), 0.0);
  // Co-rotating atmosphere: ω×r is along ŷ here too, so v_rel stays along ŷ and x̂ is edge-on.
  Tables rot;
  EXPECT_NEAR(rot.make().acceleration_gcrf_mps2(leo_context(Eigen::Vector3d::UnitX())).norm(), 0.0, 1e-18);
}

TEST(DragExponential, MagnitudeMatchesHandComputation) {
  Tables s;
  s.forces.set("altitude", ConfigNode::string("spherical"));
  s.forces.set("rotating_atmosphere", ConfigNode::boolean(false));
  // Face-on at 400 km above the sphere: ρ = 3.725e-12 kg/m³, |v_rel| = 7669 m/s,
  // |a| = ½ ρ C_D A v² / m = 0.5 · 3.725e-12 · 2.2 · 80 · 7669² / 16 = 1.2049428309875e-3 m/s².
  const Eigen::Vector3d a = s.make().acceleration_gcrf_mps2(leo_context(Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(a.norm(), 1.2049428309875e-3, 1e-15);
  EXPECT_NEAR(a.y(), -1.2049428309875e-3, 1e-15);

  // Co-rotating: ω⊕ r = 7.292115e-5 · 6778136.3 = 494.269494 m/s along ŷ, so
  // |v_rel| = 7174.730506 m/s and |a| = 2.04875e-11 · 7174.730506² = 1.05463007616e-3 m/s².
  Tables rot;
  rot.forces.set("altitude", ConfigNode::string("spherical"));
  EXPECT_NEAR(rot.make().acceleration_gcrf_mps2(leo_context(Eigen::Vector3d::UnitY())).norm(), 1.05463007616e-3, 1e-14);
  // Tilted 45° from the flow: projected area A/√2 → 7.45736078497e-4 m/s².
  EXPECT_NEAR(rot.make().acceleration_gcrf_mps2(leo_context(Eigen::Vector3d(1.0, 1.0, 0.0))).norm(), 7.45736078497e-4,
              1e-14);
  // The back face sees the same flow: the normal's sign does not matter.
  EXPECT_NEAR(rot.make().acceleration_gcrf_mps2(leo_context(-Eigen::Vector3d::UnitY())).norm(), 1.05463007616e-3,
              1e-14);
}

TEST(DragExponential, CdAndDensityScaleMultiplyTheAcceleration) {
  Tables base;
  Tables scaled;
  scaled.forces.set("cd", ConfigNode::number(1.1));             // half of the default 2.2
  scaled.forces.set("density_scale", ConfigNode::number(3.0));  // three times the table
  const auto ctx = leo_context(Eigen::Vector3d(0.2, 1.0, 0.1));
  EXPECT_NEAR(scaled.make().acceleration_gcrf_mps2(ctx).norm() / base.make().acceleration_gcrf_mps2(ctx).norm(), 1.5,
              1e-12);
  EXPECT_DOUBLE_EQ(base.make().settings().cd, 2.2);
}

class MapSink final : public sailforce::DiagnosticSink {
 public:
  void scalar(std::string_view k, double v) override { scalars[std::string(k)] = v; }
  void vector(std::string_view k, const Eigen::Vector3d& v) override { vectors[std::string(k)] = v; }
  void text(std::string_view, std::string_view) override {}
  std::map<std::string, double> scalars;
  std::map<std::string, Eigen::Vector3d> vectors;
};

TEST(DragExponential, DiagnosticsReportDensityAndRelativeVelocity) {
  Tables s;
  s.forces.set("altitude", ConfigNode::string("spherical"));
  const auto ctx = leo_context(Eigen::Vector3d::UnitY());
  MapSink sink;
  s.make().diagnostics(ctx, sink);
  EXPECT_NEAR(sink.scalars.at("altitude_km"), 400.0, 1e-9);
  EXPECT_DOUBLE_EQ(sink.scalars.at("density_kgpm3"), 3.725e-12);
  EXPECT_NEAR(sink.scalars.at("v_rel_mps"), 7174.730506, 1e-6);
  EXPECT_NEAR(sink.vectors.at("v_rel_gcrf_mps").y(), 7174.730506, 1e-6);
  EXPECT_NEAR(sink.scalars.at("cos_incidence"), 1.0, 1e-15);
  EXPECT_NEAR(sink.vectors.at("a_drag_gcrf_mps2").norm(), 1.05463007616e-3, 1e-14);
}

TEST(DragExponential, BadSettingsThrowConfigErrorNamingTheKey) {
  auto message = [](const Tables& s) {
    try {
      (void)s.make();
    } catch (const sailforce::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  Tables bad_cd;
  bad_cd.forces.set("cd", ConfigNode::number(-1.0));
  EXPECT_NE(message(bad_cd).find("\"cd\" = -1: must be in (0, 10]"), std::string::npos) << message(bad_cd);

  Tables typo;
  typo.forces.set("c_d", ConfigNode::number(2.0));
  EXPECT_NE(message(typo).find("did you mean \"cd\""), std::string::npos) << message(typo);

  Tables no_mass;
  no_mass.spacecraft = ConfigNode::table();
  no_mass.spacecraft.set("characteristic_acceleration_mm_s2", ConfigNode::number(0.045));
  EXPECT_NE(message(no_mass).find("mass_kg"), std::string::npos) << message(no_mass);
  EXPECT_NE(message(no_mass).find("spacecraft"), std::string::npos) << message(no_mass);
}

}  // namespace
