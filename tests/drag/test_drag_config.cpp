// Configuration of the `drag` plugin and the host's [spacecraft] key mechanism: scenario files
// written here, loaded and composed by the host; each error names file:line, key, value, rule.
#include <sailforce/config_key_recorder.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built drag and gravity plugins"
#endif

namespace {
namespace fs = std::filesystem;
using sailforce::ConfigError;
using sailforce::ConfigKeyRecorder;
using sailforce::ConfigNode;
using sailforce::ConfigView;

struct Toml {
  std::string spacecraft = "[spacecraft]\nname = \"sail\"\nmass_kg = 16.0\nsail_area_m2 = 80.0\n";
  std::string forces = "[[forces]]\nmodel = \"gravity\"\n\n[[forces]]\nmodel = \"drag\"\n";
  std::string text() const {
    return "name = \"drag-config\"\n\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n\n[orbit]\naltitude_km = 715.0\n"
           "inclination_deg = 98.249\nraan_deg = 0.0\n\n" +
           spacecraft + "\n[attitude]\nlaw = \"sun-pointing\"\n\n" + forces + "\n[propagation]\nduration_days = 1.0\n";
  }
};

int line_of(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l == line) return n;
  ADD_FAILURE() << "line not in the test's own text: " << line;
  return -1;
}

#define EXPECT_CONTAINS(haystack, needle)                          \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
      << "message: " << (haystack) << "\nwanted: " << (needle)

class DragConfig : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<sailforce::host::PluginRegistry>();
    registry_->load(sailforce::host::SearchPath{{}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { registry_.reset(); }
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("sailforce-drag-config-" + std::to_string(::getpid()) + "-" + info->name());
    fs::create_directories(dir_);
    file_ = dir_ / "case.toml";
  }
  void TearDown() override { fs::remove_all(dir_); }

  sailforce::host::ComposedModels compose(const Toml& t) {
    text_ = t.text();
    std::ofstream(file_) << text_;
    const auto sc = sailforce::host::load_scenario(file_);
    return sailforce::host::compose(sc, *registry_, nullptr, {});
  }
  std::string compose_error(const Toml& t) {
    try {
      (void)compose(t);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text_;
    return {};
  }
  // "FILE:LINE: " of `line` in the last text.
  std::string at(const std::string& line) const {
    return file_.string() + ":" + std::to_string(line_of(text_, line)) + ": ";
  }

  static std::unique_ptr<sailforce::host::PluginRegistry> registry_;
  fs::path dir_, file_;
  std::string text_;
};
std::unique_ptr<sailforce::host::PluginRegistry> DragConfig::registry_;

TEST_F(DragConfig, DragComposesWithItsSpacecraftKeys) {
  ASSERT_TRUE(registry_->has_model("drag"));
  Toml t;
  t.spacecraft += "drag_coefficient = 2.4\ndrag_area_m2 = 60.0\n";
  const auto models = compose(t);
  ASSERT_EQ(models.forces.size(), 2u);
  EXPECT_EQ(models.forces[1].model, "drag");
  EXPECT_EQ(models.forces[1].plugin, "drag");
}

TEST_F(DragConfig, SpacecraftKeyOfAModelNotComposedIsRefused) {
  Toml t;
  t.forces = "[[forces]]\nmodel = \"gravity\"\n";
  t.spacecraft += "drag_coefficient = 2.2\n";
  const std::string msg = compose_error(t);
  EXPECT_EQ(msg.rfind(at("drag_coefficient = 2.2") + "spacecraft: \"drag_coefficient\" = 2.2: unknown key", 0), 0u)
      << msg;
  EXPECT_CONTAINS(msg,
                  "valid keys: name, object_id, optics, characteristic_acceleration_mm_s2, mass_kg, sail_area_m2;");
}

TEST_F(DragConfig, MisspeltSpacecraftKeySuggestsTheKeyAModelRead) {
  Toml t;
  t.spacecraft += "drag_coeficient = 2.2\n";
  const std::string msg = compose_error(t);
  EXPECT_EQ(msg.rfind(at("drag_coeficient = 2.2") + "spacecraft: \"drag_coeficient\" = 2.2: unknown key "
                                                    "(did you mean \"drag_coefficient\"?)",
                      0),
            0u)
      << msg;
  // ... and a base key is still suggested without any model reading it.
  Toml u;
  u.forces = "[[forces]]\nmodel = \"gravity\"\n";
  u.spacecraft += "optic = \"acs3\"\n";
  EXPECT_CONTAINS(compose_error(u), "\"optic\" = \"acs3\": unknown key (did you mean \"optics\"?)");
}

TEST_F(DragConfig, BadAtmosphereNameListsTheValidOnes) {
  Toml t;
  t.forces += "atmosphere = \"harris-priestr\"\n";
  const std::string msg = compose_error(t);
  EXPECT_EQ(msg.rfind(at("atmosphere = \"harris-priestr\"") + "forces[1] (drag): \"atmosphere\" = \"harris-priestr\": "
                                                              "must be one of: harris-priester, exponential, constant "
                                                              "(did you mean \"harris-priester\"?)",
                      0),
            0u)
      << msg;
}

TEST_F(DragConfig, NegativeOrNonFiniteDragCoefficientIsRefused) {
  Toml t;
  t.spacecraft += "drag_coefficient = -1.0\n";
  std::string msg = compose_error(t);
  EXPECT_EQ(msg.rfind(at("drag_coefficient = -1.0") + "spacecraft: \"drag_coefficient\" = -1: must be in (0, 10]", 0),
            0u)
      << msg;
  Toml u;
  u.spacecraft += "drag_coefficient = nan\n";
  msg = compose_error(u);
  EXPECT_CONTAINS(msg,
                  at("drag_coefficient = nan") + "spacecraft: \"drag_coefficient\" = nan: must be a finite number");
  Toml w;
  w.forces += "atmosphere = \"constant\"\ndensity_kg_m3 = inf\n";
  msg = compose_error(w);
  EXPECT_CONTAINS(msg,
                  at("density_kg_m3 = inf") + "forces[1] (drag): \"density_kg_m3\" = inf: must be a finite number");
  Toml z;
  z.spacecraft += "drag_area_m2 = 0.0\n";
  EXPECT_CONTAINS(compose_error(z), at("drag_area_m2 = 0.0") + "spacecraft: \"drag_area_m2\" = 0: must be > 0");
}

TEST_F(DragConfig, MissingMassNamesTheKeyNeeded) {
  Toml t;
  t.spacecraft = "[spacecraft]\nname = \"sail\"\ncharacteristic_acceleration_mm_s2 = 0.045\n";
  const std::string msg = compose_error(t);
  // The key is absent: the position is the [spacecraft] table's header.
  EXPECT_EQ(
      msg.rfind(at("[spacecraft]") + "spacecraft: \"mass_kg\": missing: the drag model needs the spacecraft mass", 0),
      0u)
      << msg;
  EXPECT_CONTAINS(msg, "instead of characteristic_acceleration_mm_s2");
}

TEST_F(DragConfig, KeysOfAnotherAtmosphereAndOutOfRangeExponentAreRefused) {
  Toml t;
  t.forces += "atmosphere = \"exponential\"\nsolar_activity = \"high\"\n";
  EXPECT_CONTAINS(compose_error(t), at("solar_activity = \"high\"") +
                                        "forces[1] (drag): \"solar_activity\" = \"high\": "
                                        "applies only to atmosphere = \"harris-priester\"");
  Toml u;
  u.forces += "harris_priester_exponent = 8\n";
  EXPECT_CONTAINS(compose_error(u), at("harris_priester_exponent = 8") +
                                        "forces[1] (drag): \"harris_priester_exponent\" "
                                        "= 8: must be in [2, 6]");
  Toml w;
  w.forces += "solar_activity = \"medium\"\n";
  EXPECT_CONTAINS(compose_error(w), "\"solar_activity\" = \"medium\": must be one of: low, mean, high");
  Toml z;
  z.forces += "atmosphere = \"constant\"\n";
  EXPECT_CONTAINS(compose_error(z), "forces[1] (drag): \"density_kg_m3\": missing (required key)");
}

TEST(ConfigKeyRecorder, RecordsLookupsOfItsTableOnlyWhileAlive) {
  ConfigNode sc = ConfigNode::table();
  sc.set("mass_kg", ConfigNode::number(16.0));
  ConfigNode other = ConfigNode::table();
  other.set("x", ConfigNode::number(1.0));
  const ConfigView view(&sc, "spacecraft"), other_view(&other, "other");
  {
    const ConfigKeyRecorder rec(&sc);
    (void)view.number("mass_kg");
    (void)view.number_or("drag_coefficient", 2.2);  // absent: a lookup all the same
    (void)view.has("mass_kg");                      // once in the list
    (void)other_view.number("x");                   // another table: not recorded
    {
      const ConfigKeyRecorder inner(&other);
      (void)view.has("drag_area_m2");  // the outer recorder still sees its table
      (void)other_view.has("y");
      EXPECT_EQ(inner.keys(), std::vector<std::string>({"y"}));
    }
    EXPECT_EQ(rec.keys(), std::vector<std::string>({"mass_kg", "drag_coefficient", "drag_area_m2"}));
  }
  // No recorder left: lookups are not recorded anywhere (and do not crash).
  const ConfigKeyRecorder later(&sc);
  EXPECT_TRUE(later.keys().empty());
}

}  // namespace
