// Scenario errors: every kind of bad input gives a ConfigError of the form
// "FILE:LINE: path: "key" = value: rule" (malformed TOML: "FILE:LINE:COL: malformed TOML: ...").
// Each case writes a TOML file into a temporary directory; the expected line is found in the text
// the test itself wrote, the expected key, value and rule are the ones the test put there.
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built gravity plugin"
#endif

namespace {
namespace fs = std::filesystem;
using sailforce::ConfigError;
using sailforce::host::load_scenario;

// A valid scenario, section by section; a test replaces one section.
struct Toml {
  std::string top = "name = \"errors\"\n";
  std::string epoch = "[epoch]\nutc = \"2023-01-15T00:00:00\"\n";
  std::string orbit =
      "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.001\ninclination_deg = 51.6\nraan_deg = 30.0\n"
      "arg_perigee_deg = 45.0\ntrue_anomaly_deg = 0.0\n";
  std::string spacecraft = "[spacecraft]\nname = \"sail\"\n";
  std::string attitude = "[attitude]\nlaw = \"sun-pointing\"\n";
  std::string forces = "[[forces]]\nmodel = \"gravity\"\n";
  std::string propagation = "[propagation]\nduration_days = 1.0\nrel_tol = 1e-12\n";
  std::string text() const {
    return top + "\n" + epoch + "\n" + orbit + "\n" + spacecraft + "\n" + attitude + "\n" + forces + "\n" +
           propagation;
  }
};

// 1-based line of the first line of `text` that equals `line`.
int line_of(const std::string& text, const std::string& line) {
  std::istringstream in(text);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n)
    if (l == line) return n;
  ADD_FAILURE() << "line not in the test's own text: " << line;
  return -1;
}

class ScenarioErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new sailforce::host::PluginRegistry();
    registry_->load(sailforce::host::SearchPath{{}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() {
    delete registry_;
    registry_ = nullptr;
  }
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("sailforce-scenario-errors-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text, const std::string& name = "case.toml") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    last_text_ = text;
    return p;
  }
  // The ConfigError message of load_scenario() on `text` (a failure if it does not throw one).
  std::string load_error(const std::string& text) {
    file_ = write(text);
    try {
      (void)load_scenario(file_);
    } catch (const ConfigError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ConfigError: " << e.what();
      return {};
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return {};
  }
  // The same through compose() (models and law created by name), with a scenario that loads.
  std::string compose_error(const std::string& text) {
    file_ = write(text);
    try {
      const auto sc = load_scenario(file_);
      (void)sailforce::host::compose(sc, *registry_, nullptr, {});
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return {};
  }
  // "FILE:LINE: " of the given line of the last text.
  std::string at(const std::string& line) const { return file_.string() + ":" + std::to_string(line_of(last_text_, line)) + ": "; }

  static sailforce::host::PluginRegistry* registry_;
  fs::path dir_, file_;
  std::string last_text_;
};

sailforce::host::PluginRegistry* ScenarioErrors::registry_ = nullptr;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack) << "\nwanted: " << (needle)
#define EXPECT_STARTS_WITH(haystack, prefix) \
  EXPECT_EQ(std::string(haystack).rfind(prefix, 0), 0u) << "message: " << (haystack) << "\nwanted prefix: " << (prefix)

TEST_F(ScenarioErrors, ValidBaseScenarioLoadsAndComposes) {
  // The base text is valid: every error below comes from the one change each test makes.
  const fs::path p = write(Toml{}.text());
  const auto sc = load_scenario(p);
  EXPECT_EQ(sc.name, "errors");
  ASSERT_TRUE(registry_->has_model("gravity"));
  const auto models = sailforce::host::compose(sc, *registry_, nullptr, {});
  EXPECT_EQ(models.forces.size(), 1u);
}

TEST_F(ScenarioErrors, MalformedTomlGivesLineAndColumn) {
  Toml t;
  t.propagation = "[propagation]\nduration_days = @\n";
  const std::string msg = load_error(t.text());
  const std::string bad = "duration_days = @";
  const int col = static_cast<int>(bad.find('@')) + 1;  // 17
  EXPECT_STARTS_WITH(msg, file_.string() + ":" + std::to_string(line_of(last_text_, bad)) + ":" + std::to_string(col) +
                              ": malformed TOML");
}

TEST_F(ScenarioErrors, UnknownKeySuggestsNearestSpelling) {
  Toml t;
  t.propagation = "[propagation]\nduration_days = 1.0\nrel_tl = 1e-12\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("rel_tl = 1e-12") + "propagation: \"rel_tl\" = 1e-12: unknown key");
  EXPECT_CONTAINS(msg, "did you mean \"rel_tol\"?");
  EXPECT_CONTAINS(msg, "valid keys: duration_days, integrator, rel_tol");
}

TEST_F(ScenarioErrors, UnknownTableSuggestsNearestSpelling) {
  Toml t;
  t.propagation = "[propagaton]\nduration_days = 1.0\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("[propagaton]") + "\"propagaton\"");
  EXPECT_CONTAINS(msg, "unknown key (did you mean \"propagation\"?)");
}

TEST_F(ScenarioErrors, DuplicatedKeyNamesTheKeyAtItsSecondLine) {
  Toml t;
  t.propagation = "[propagation]\nduration_days = 1.0\nrel_tol = 1e-12\nrel_tol = 1e-11\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, file_.string() + ":" + std::to_string(line_of(last_text_, "rel_tol = 1e-11")) + ":");
  EXPECT_CONTAINS(msg, "malformed TOML");
  EXPECT_CONTAINS(msg, "rel_tol");
}

TEST_F(ScenarioErrors, MissingEpochUtc) {
  Toml t;
  t.epoch = "[epoch]\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("[epoch]") + "epoch: \"utc\": missing (required key)");
}

TEST_F(ScenarioErrors, MissingEpochTable) {
  Toml t;
  t.epoch = "";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, file_.string() + ":");
  EXPECT_CONTAINS(msg, "\"epoch\": missing table [epoch]");
}

TEST_F(ScenarioErrors, MissingDurationDays) {
  Toml t;
  t.propagation = "[propagation]\nrel_tol = 1e-12\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("[propagation]") + "propagation: \"duration_days\": missing (required key)");
}

TEST_F(ScenarioErrors, MissingForceModel) {
  Toml t;
  t.forces = "[[forces]]\nmodel = \"gravity\"\n\n[[forces]]\nj2 = true\n";
  const std::string msg = load_error(t.text());
  // The second [[forces]] table (index 1) is the one without a model.
  const std::string text = t.text();
  const std::size_t second = text.find("[[forces]]", text.find("[[forces]]") + 1);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(second), '\n'));
  EXPECT_STARTS_WITH(msg, file_.string() + ":" + std::to_string(line) + ": forces[1]: \"model\": missing (required key)");
}

TEST_F(ScenarioErrors, StringWhereNumberExpected) {
  Toml t;
  t.propagation = "[propagation]\nduration_days = \"ten\"\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("duration_days = \"ten\"") +
                              "propagation: \"duration_days\" = \"ten\": must be a number, found a string");
}

TEST_F(ScenarioErrors, NegativeRelTol) {
  Toml t;
  t.propagation = "[propagation]\nduration_days = 1.0\nrel_tol = -1e-12\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("rel_tol = -1e-12") + "propagation: \"rel_tol\" = -1e-12: must be in (0, 1)");
}

TEST_F(ScenarioErrors, NonPositiveDuration) {
  for (const std::string v : {"0", "-2.5"}) {
    Toml t;
    t.propagation = "[propagation]\nduration_days = " + v + "\n";
    const std::string msg = load_error(t.text());
    EXPECT_STARTS_WITH(msg, at("duration_days = " + v) + "propagation: \"duration_days\" = " + v +
                                ": must be in (0, 3650]");
  }
}

TEST_F(ScenarioErrors, EccentricityOfOneOrMore) {
  for (const std::string v : {"1.0", "1.5"}) {
    Toml t;
    t.orbit = "[orbit]\nsemi_major_axis_km = 70000.0\neccentricity = " + v + "\ninclination_deg = 51.6\nraan_deg = 30.0\n";
    const std::string msg = load_error(t.text());
    const std::string shown = v == "1.0" ? "1" : v;  // 1.0 is the double 1
    EXPECT_STARTS_WITH(msg, at("eccentricity = " + v) + "orbit: \"eccentricity\" = " + shown + ": must be in [0, 1)");
  }
}

TEST_F(ScenarioErrors, PerigeeBelowTheSurface) {
  // a (1 − e) = 7000 km · 0.9 = 6300 km < 6378.1363 km.
  Toml t;
  t.orbit = "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.1\ninclination_deg = 51.6\nraan_deg = 30.0\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("semi_major_axis_km = 7000.0") + "orbit: \"semi_major_axis_km\" = 7000: perigee must be above");
}

TEST_F(ScenarioErrors, InclinationAbove180) {
  Toml t;
  t.orbit = "[orbit]\nsemi_major_axis_km = 7000.0\ninclination_deg = 180.5\nraan_deg = 30.0\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("inclination_deg = 180.5") + "orbit: \"inclination_deg\" = 180.5: must be in [0, 180]");
}

TEST_F(ScenarioErrors, BothRaanAndLtan) {
  Toml t;
  t.orbit = "[orbit]\nsemi_major_axis_km = 7000.0\ninclination_deg = 98.0\nraan_deg = 30.0\nltan_h = 12.0\n";
  const std::string msg = load_error(t.text());
  EXPECT_STARTS_WITH(msg, at("raan_deg = 30.0") + "orbit: \"raan_deg\" = 30: give exactly one of raan_deg or ltan_h");
}

TEST_F(ScenarioErrors, BadEpochString) {
  for (const std::string v : {"2023-02-30T00:00:00", "15 January 2023"}) {
    Toml t;
    t.epoch = "[epoch]\nutc = \"" + v + "\"\n";
    const std::string msg = load_error(t.text());
    EXPECT_STARTS_WITH(msg, at("utc = \"" + v + "\"") + "epoch: \"utc\" = \"" + v + "\": ");
  }
}

TEST_F(ScenarioErrors, UnknownAttitudeLawListsValidNames) {
  Toml t;
  t.attitude = "[attitude]\nlaw = \"sun-pointin\"\n";
  const std::string msg = compose_error(t.text());
  EXPECT_STARTS_WITH(msg, at("law = \"sun-pointin\"") + "attitude: \"law\" = \"sun-pointin\": unknown attitude law");
  for (const char* name : {"fixed-inertial", "sun-pointing", "fixed-pitch", "orbit-raising", "inclination-change"})
    EXPECT_CONTAINS(msg, name);
  EXPECT_CONTAINS(msg, "did you mean \"sun-pointing\"?");
}

TEST_F(ScenarioErrors, UnknownModelListsAvailableAndSuggestsNearest) {
  Toml t;
  t.forces = "[[forces]]\nmodel = \"gravty\"\n";
  const std::string msg = compose_error(t.text());
  EXPECT_STARTS_WITH(msg, at("model = \"gravty\"") + "forces[0] (gravty): \"model\" = \"gravty\": unknown model; available: ");
  EXPECT_CONTAINS(msg, "gravity");
  EXPECT_CONTAINS(msg, "(did you mean \"gravity\"?)");
}

TEST_F(ScenarioErrors, MissingFileIsNamed) {
  const fs::path p = dir_ / "no-such.toml";
  try {
    (void)load_scenario(p);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STARTS_WITH(std::string(e.what()), p.string() + ": cannot read");
  }
}

}  // namespace
