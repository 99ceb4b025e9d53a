// The typed [spacecraft] (PluginContext::craft): parsed and checked once by the host when the
// scenario loads, and handed to every model. tests/bad_plugins' test.spacecraft_probe, written
// against the plugin API only as an out-of-tree plugin is, reports what it was given and reads
// a [spacecraft] key of its own (`probe_gain`), which the host then accepts, while an unknown
// key is still refused with the nearest spelling. Expected values are the scenario's own
// numbers, the preset table of docs/model.md §11 and paper Eq. 6 written out here.
#include <sailforce/config.hpp>
#include <sailforce/diagnostics.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/toml_reader.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built plugins"
#endif
#ifndef SAILFORCE_PROBE_PLUGIN
#error "SAILFORCE_PROBE_PLUGIN must name the built test_spacecraft_probe plugin"
#endif

namespace {
namespace fs = std::filesystem;
using namespace sailforce;

#define EXPECT_CONTAINS(haystack, needle)                          \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
      << "message: " << (haystack) << "\nwanted: " << (needle)

struct Collect final : DiagnosticSink {
  std::map<std::string, double> scalars;
  std::map<std::string, std::string> texts;
  void scalar(std::string_view k, double v) override { scalars[std::string(k)] = v; }
  void vector(std::string_view, const Eigen::Vector3d&) override {}
  void text(std::string_view k, std::string_view v) override { texts[std::string(k)] = std::string(v); }
};

std::string scenario(const std::string& spacecraft, const std::string& forces) {
  return "[epoch]\nutc = \"2023-01-15T00:00:00\"\n[orbit]\naltitude_km = 715.0\ninclination_deg = 98.0\n"
         "raan_deg = 0.0\n[spacecraft]\n" +
         spacecraft + "[attitude]\nlaw = \"sun-pointing\"\n[[forces]]\nmodel = \"gravity\"\n" + forces +
         "[propagation]\nduration_days = 1.0\n";
}
const std::string kProbe = "[[forces]]\nmodel = \"test.spacecraft_probe\"\n";

class TypedSpacecraft : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<host::PluginRegistry>();
    registry_->load(host::SearchPath{{fs::path(SAILFORCE_PROBE_PLUGIN)}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { registry_.reset(); }

  static host::Scenario load(const std::string& text) {
    return host::scenario_from_tree(host::read_toml_text(text, "craft.toml"), "craft.toml");
  }
  // The probe's report of what the host handed it (a sink is not copyable: filled in place).
  static void probe(const std::string& text, Collect& out) {
    const host::Scenario sc = load(text);
    const host::ComposedModels models = host::compose(sc, *registry_, nullptr, {});
    models.forces.at(1).instance->diagnostics(EvalContext{}, out);
  }
  static std::string compose_error(const std::string& text) {
    try {
      const host::Scenario sc = load(text);
      (void)host::compose(sc, *registry_, nullptr, {});
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return {};
  }
  static std::unique_ptr<host::PluginRegistry> registry_;
};
std::unique_ptr<host::PluginRegistry> TypedSpacecraft::registry_;

TEST_F(TypedSpacecraft, MassAreaAndOpticsReachAPluginParsedOnce) {
  ASSERT_TRUE(registry_->has_model("test.spacecraft_probe"));
  Collect c;
  probe(scenario("mass_kg = 16.2127\nsail_area_m2 = 80.0\nprobe_gain = 2.5\n[spacecraft.optics]\npreset = \"acs3\"\n"
                 "[spacecraft.optics.front]\nreflectivity = 0.8\n",
                 kProbe),
        c);
  EXPECT_EQ(c.scalars.at("mass_kg"), 16.2127);
  EXPECT_EQ(c.scalars.at("sail_area_m2"), 80.0);
  // Eq. 6: a_c = 2 S⊕ A / (c m) with S⊕ = 1367 W/m² (the paper's), c = 299 792 458 m/s.
  EXPECT_NEAR(c.scalars.at("a_c_mps2"), 2.0 * 1367.0 * 80.0 / (299792458.0 * 16.2127), 1e-18);
  EXPECT_NEAR(c.scalars.at("a_c_mps2"), 4.5e-5, 1e-8);  // the paper's ACS3 value, 0.045 mm/s²
  EXPECT_EQ(c.scalars.at("front_reflectivity"), 0.8);   // the override
  EXPECT_EQ(c.scalars.at("back_emissivity"), 0.60);     // model.md §11: ACS3 back ε
  EXPECT_EQ(c.texts.at("optics_preset"), "acs3+custom");
  EXPECT_EQ(c.scalars.at("probe_gain"), 2.5);  // the plugin's own [spacecraft] key
}

TEST_F(TypedSpacecraft, CharacteristicAccelerationAloneLeavesMassAndAreaUnset) {
  Collect c;
  probe(scenario("characteristic_acceleration_mm_s2 = 0.045\noptics = \"ideal\"\n", kProbe), c);
  EXPECT_EQ(c.scalars.at("mass_kg"), -1.0);
  EXPECT_EQ(c.scalars.at("sail_area_m2"), -1.0);
  EXPECT_NEAR(c.scalars.at("a_c_mps2"), 0.045e-3, 1e-18);
  EXPECT_EQ(c.scalars.at("front_reflectivity"), 1.0);  // the ideal reflector
  EXPECT_EQ(c.texts.at("optics_preset"), "ideal");
  EXPECT_EQ(c.scalars.at("probe_gain"), 1.0);  // its default
}

TEST_F(TypedSpacecraft, APluginKeyIsRefusedWithoutItsModelAndMisspellingsAreNamed) {
  // Only gravity composed: nobody reads probe_gain.
  std::string msg = compose_error(scenario("characteristic_acceleration_mm_s2 = 0.045\nprobe_gain = 2.0\n", ""));
  EXPECT_CONTAINS(msg, "craft.toml:");
  EXPECT_CONTAINS(msg, "spacecraft: \"probe_gain\" = 2: unknown key");
  EXPECT_CONTAINS(msg, "a model's own keys are valid only with that model in [[forces]]");
  // With the probe composed, a typo is refused naming the key the probe read.
  msg = compose_error(scenario("characteristic_acceleration_mm_s2 = 0.045\nprobe_gian = 2.0\n", kProbe));
  EXPECT_CONTAINS(msg, "spacecraft: \"probe_gian\" = 2: unknown key (did you mean \"probe_gain\"?)");
  // The plugin's own check of its key reaches the user unchanged.
  msg = compose_error(scenario("characteristic_acceleration_mm_s2 = 0.045\nprobe_gain = -1.0\n", kProbe));
  EXPECT_CONTAINS(msg, "spacecraft: \"probe_gain\" = -1: must be > 0");
}

TEST_F(TypedSpacecraft, TheHostChecksTheSpacecraftBeforeAnyPluginIsCreated) {
  // load, not compose: the scenario fails before a model exists.
  const auto load_error = [](const std::string& text) {
    try {
      (void)load(text);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return std::string();
  };
  EXPECT_CONTAINS(load_error(scenario("mass_kg = -1.0\nsail_area_m2 = 80.0\n", kProbe)),
                  "craft.toml:8: spacecraft: \"mass_kg\" = -1: must be > 0");
  EXPECT_CONTAINS(load_error(scenario("characteristic_acceleration_mm_s2 = 0.045\nmass_kg = 16.0\n", kProbe)),
                  "\"characteristic_acceleration_mm_s2\" = 0.045: give either characteristic_acceleration_mm_s2 or "
                  "mass_kg and sail_area_m2, not both");
  EXPECT_CONTAINS(load_error(scenario("optics = \"mylar\"\n", kProbe)),
                  "spacecraft: \"optics\" = \"mylar\": unknown optics preset");
}

TEST_F(TypedSpacecraft, ARadiationModelNamesTheMissingHalfOfMassAndArea) {
  // Mass alone is a valid spacecraft (drag can use it with drag_area_m2), but gives no a_c.
  const std::string srp = "[[forces]]\nmodel = \"srp.optical\"\n";
  EXPECT_CONTAINS(compose_error(scenario("mass_kg = 16.0\n", srp)), "spacecraft: \"sail_area_m2\": missing");
  EXPECT_CONTAINS(compose_error(scenario("name = \"s\"\n", srp)),
                  "spacecraft: \"characteristic_acceleration_mm_s2\": missing: give "
                  "characteristic_acceleration_mm_s2, or mass_kg and sail_area_m2");
}

}  // namespace
