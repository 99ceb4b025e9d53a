// Tests of thrust.solar-electric against hand computations: the acceleration's size, direction
// and shadow gating, the settings and their errors, needs() and the diagnostics. Only the
// installed sailforce API is used (ConfigNode/ConfigView to build settings in code, EvalContext).
#include "solar_electric.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace {
using sailforce::ConfigNode;
using sailforce::ConfigView;
using solar_electric::SolarElectricThrust;

/// A [[forces]] table and a [spacecraft] table built in code, as the host would from TOML.
struct Tables {
  ConfigNode forces = ConfigNode::table();
  ConfigNode spacecraft = ConfigNode::table();
  Tables() {
    forces.set("model", ConfigNode::string("thrust.solar-electric"));
    forces.set("thrust_mN", ConfigNode::number(2.0));
    spacecraft.set("mass_kg", ConfigNode::number(16.0));
  }
  SolarElectricThrust make() const {
    sailforce::PluginContext ctx;
    ctx.spacecraft = ConfigView(&spacecraft, "spacecraft");
    // What the host parses from that table when the scenario loads.
    if (spacecraft.find("mass_kg")) ctx.craft.mass_kg = ConfigView(&spacecraft, "spacecraft").number("mass_kg");
    ctx.model_name = "thrust.solar-electric";
    return SolarElectricThrust(ConfigView(&forces, "forces[1] (thrust.solar-electric)"), ctx);
  }
};

/// 700 km above the Earth on the GCRF x axis, moving along +y and a little +z, shadow factor ν.
sailforce::EvalContext leo_context(double shadow_factor) {
  sailforce::EvalContext ctx;
  ctx.r_gcrf_m = {7078136.3, 0.0, 0.0};
  ctx.v_gcrf_mps = {0.0, 6000.0, 4500.0};  // 7500 m/s
  ctx.shadow_factor = shadow_factor;
  ctx.sunlit = shadow_factor > 0.0;
  return ctx;
}

TEST(SolarElectric, ProgradeThrustIsTOverMAlongTheVelocity) {
  const Eigen::Vector3d a = Tables().make().acceleration_gcrf_mps2(leo_context(1.0));
  // 2 mN / 16 kg = 1.25e-4 m/s², along (0, 0.8, 0.6).
  EXPECT_NEAR(a.x(), 0.0, 1e-20);
  EXPECT_NEAR(a.y(), 1.0e-4, 1e-18);
  EXPECT_NEAR(a.z(), 0.75e-4, 1e-18);
}

TEST(SolarElectric, RetrogradeThrustOpposesTheVelocity) {
  Tables s;
  s.forces.set("direction", ConfigNode::string("retrograde"));
  const Eigen::Vector3d a = s.make().acceleration_gcrf_mps2(leo_context(1.0));
  EXPECT_NEAR(a.y(), -1.0e-4, 1e-18);
  EXPECT_NEAR(a.z(), -0.75e-4, 1e-18);
}

TEST(SolarElectric, ThrustFollowsTheShadowFactorUnlessTold) {
  const SolarElectricThrust gated = Tables().make();
  EXPECT_EQ(gated.acceleration_gcrf_mps2(leo_context(0.0)).norm(), 0.0);  // umbra
  EXPECT_NEAR(gated.acceleration_gcrf_mps2(leo_context(0.4)).norm(), 0.4 * 1.25e-4, 1e-18);
  EXPECT_TRUE(sailforce::needs_any(gated.needs(), sailforce::EvalNeeds::kShadowFactor));

  Tables always;
  always.forces.set("sunlit_only", ConfigNode::boolean(false));
  const SolarElectricThrust ungated = always.make();
  EXPECT_NEAR(ungated.acceleration_gcrf_mps2(leo_context(0.0)).norm(), 1.25e-4, 1e-18);
  // It then reads nothing the host would compute for it: no Sun, shadow or attitude.
  EXPECT_EQ(ungated.needs(), sailforce::EvalNeeds::kNone);
}

TEST(SolarElectric, DefaultsAndUnits) {
  Tables s;
  s.forces = ConfigNode::table();
  s.forces.set("model", ConfigNode::string("thrust.solar-electric"));
  const solar_electric::Settings set = s.make().settings();
  EXPECT_DOUBLE_EQ(set.thrust_n, 1e-3);  // 1 mN
  EXPECT_TRUE(set.prograde);
  EXPECT_TRUE(set.sunlit_only);
  EXPECT_DOUBLE_EQ(set.mass_kg, 16.0);
  EXPECT_EQ(solar_electric::thrust_acceleration_mps2(set, Eigen::Vector3d::Zero(), 1.0).norm(), 0.0);
}

class MapSink final : public sailforce::DiagnosticSink {
 public:
  void scalar(std::string_view k, double v) override { scalars[std::string(k)] = v; }
  void vector(std::string_view k, const Eigen::Vector3d& v) override { vectors[std::string(k)] = v; }
  void text(std::string_view, std::string_view) override {}
  std::map<std::string, double> scalars;
  std::map<std::string, Eigen::Vector3d> vectors;
};

TEST(SolarElectric, DiagnosticsReportTheThrustInForce) {
  MapSink sink;
  Tables().make().diagnostics(leo_context(0.5), sink);
  EXPECT_DOUBLE_EQ(sink.scalars.at("thrust_n"), 1e-3);  // half of 2 mN in the penumbra
  EXPECT_DOUBLE_EQ(sink.scalars.at("shadow_factor"), 0.5);
  EXPECT_NEAR(sink.vectors.at("a_thrust_gcrf_mps2").norm(), 0.625e-4, 1e-18);
}

TEST(SolarElectric, BadSettingsThrowConfigErrorNamingTheKey) {
  auto message = [](const Tables& s) {
    try {
      (void)s.make();
    } catch (const sailforce::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  Tables zero;
  zero.forces.set("thrust_mN", ConfigNode::number(0.0));
  EXPECT_NE(message(zero).find("\"thrust_mN\" = 0: must be in (0, 10000] mN"), std::string::npos) << message(zero);

  Tables typo;
  typo.forces.set("thrust_mn", ConfigNode::number(2.0));
  EXPECT_NE(message(typo).find("did you mean \"thrust_mN\""), std::string::npos) << message(typo);

  Tables sideways;
  sideways.forces.set("direction", ConfigNode::string("radial"));
  EXPECT_NE(message(sideways).find("direction"), std::string::npos) << message(sideways);
  EXPECT_NE(message(sideways).find("prograde"), std::string::npos) << message(sideways);

  Tables no_mass;
  no_mass.spacecraft = ConfigNode::table();
  no_mass.spacecraft.set("characteristic_acceleration_mm_s2", ConfigNode::number(0.045));
  EXPECT_NE(message(no_mass).find("mass_kg"), std::string::npos) << message(no_mass);
  EXPECT_NE(message(no_mass).find("spacecraft"), std::string::npos) << message(no_mass);
}

}  // namespace
