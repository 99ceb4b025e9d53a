// Scenario errors: every kind of bad input gives a ConfigError of the form
// "FILE:LINE: path: "key" = value: rule" (malformed TOML: "FILE:LINE:COL: malformed TOML: ...").
// Each case writes a TOML file into a temporary directory; the expected line is found in the text
// the test itself wrote, the expected key, value and rule are the ones the test put there.
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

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
    return top + "\n" + epoch + "\n" + orbit + "\n" + spacecraft + "\n" + attitude + "\n" + forces + "\n" + propagation;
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
  std::string at(const std::string& line) const {
    return file_.string() + ":" + std::to_string(line_of(last_text_, line)) + ": ";
  }

  static sailforce::host::PluginRegistry* registry_;
  fs::path dir_, file_;
  std::string last_text_;
};

sailforce::host::PluginRegistry* ScenarioErrors::registry_ = nullptr;

#define EXPECT_CONTAINS(haystack, needle)                          \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
      << "message: " << (haystack) << "\nwanted: " << (needle)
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
  EXPECT_STARTS_WITH(msg,
                     file_.string() + ":" + std::to_string(line) + ": forces[1]: \"model\": missing (required key)");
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
    EXPECT_STARTS_WITH(msg,
                       at("duration_days = " + v) + "propagation: \"duration_days\" = " + v + ": must be in (0, 3650]");
  }
}

TEST_F(ScenarioErrors, EccentricityOfOneOrMore) {
  for (const std::string v : {"1.0", "1.5"}) {
    Toml t;
    t.orbit =
        "[orbit]\nsemi_major_axis_km = 70000.0\neccentricity = " + v + "\ninclination_deg = 51.6\nraan_deg = 30.0\n";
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
  EXPECT_STARTS_WITH(msg,
                     at("semi_major_axis_km = 7000.0") + "orbit: \"semi_major_axis_km\" = 7000: perigee must be above");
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

// The supported UTC range's first instant loads (it once came back from its own TT a rounding
// error before 1960 and escaped the parser as std::out_of_range, found by fuzz_scenario); a
// second outside either end is a configuration error at the key.
TEST_F(ScenarioErrors, EpochAtTheEndsOfTheUtcRange) {
  for (const std::string v : {"1960-01-01", "1960-01-01T00:00:00", "1960-01-01T00:00:00.000001"}) {
    Toml t;
    t.epoch = "[epoch]\nutc = \"" + v + "\"\n";
    EXPECT_NO_THROW((void)load_scenario(write(t.text()))) << v;
  }
  for (const std::string v : {"1959-12-31T23:59:59", "2101-01-01T00:00:00"}) {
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
  EXPECT_STARTS_WITH(
      msg, at("model = \"gravty\"") + "forces[0] (gravty): \"model\" = \"gravty\": unknown model; available: ");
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

// ---- Issue 7: the remaining kinds of bad input, table-driven. Each case changes the valid base
// text in one place; the message must start with "FILE:LINE: " of the line that case wrote (or
// "FILE:" where no line applies) and contain the key, the value and the rule. docs/hardening.md
// counts these cases.
struct BadInput {
  const char* what;
  std::function<void(Toml&)> edit;
  std::string line;                 // the line the message points at; empty: "FILE:" only
  std::vector<std::string> wanted;  // substrings of the message
  bool compose = false;             // error from compose() (models, law) instead of load_scenario()
};

// Radiation models need the sail's characteristic acceleration.
void with_ac(Toml& t) { t.spacecraft += "characteristic_acceleration_mm_s2 = 0.045\n"; }

std::vector<BadInput> bad_inputs(const fs::path& dir) {
  const std::string orbit_tail = "inclination_deg = 51.6\nraan_deg = 30.0\n";
  const auto prop = [](const std::string& lines) {
    return [lines](Toml& t) { t.propagation = "[propagation]\n" + lines; };
  };
  const auto orbit = [orbit_tail](const std::string& lines) {
    return [lines, orbit_tail](Toml& t) { t.orbit = "[orbit]\n" + lines + orbit_tail; };
  };
  const auto env = [](const std::string& lines) {
    return [lines](Toml& t) { t.propagation += "\n[environment]\n" + lines; };
  };
  const auto sail = [](const std::string& lines) {
    return [lines](Toml& t) {
      t.spacecraft = "[spacecraft]\nname = \"sail\"\n" + lines;
      t.forces += "\n[[forces]]\nmodel = \"srp.optical\"\n";
    };
  };
  const auto prp_map = [](const std::string& file) {
    return [file](Toml& t) {
      with_ac(t);
      t.forces += "\n[[forces]]\nmodel = \"prp.spherical.optical\"\nflux = \"map-zonal\"\nolr_map = \"" + file + "\"\n";
    };
  };
  (void)dir;
  return {
      // --- malformed TOML: line and column
      {"unterminated string", [](Toml& t) { t.top = "name = \"errors\n"; }, "", {":1:", "malformed TOML"}},
      {"unclosed table header",
       [](Toml& t) { t.propagation = "[propagation\nduration_days = 1.0\n"; },
       "[propagation",
       {"malformed TOML"}},
      {"duplicated table",
       [](Toml& t) { t.propagation += "\n[propagation]\nrel_tol = 1e-11\n"; },
       "",
       {"malformed TOML", "propagation"}},
      {"key without value", prop("duration_days =\n"), "duration_days =", {"malformed TOML"}},
      {"bare word value", prop("duration_days = ten\n"), "duration_days = ten", {"malformed TOML"}},
      // --- wrong types
      {"bool for a number",
       prop("duration_days = 1.0\nrel_tol = true\n"),
       "rel_tol = true",
       {"propagation: \"rel_tol\" = true: must be a number, found a boolean"}},
      {"array for a number",
       prop("duration_days = [1, 2]\n"),
       "duration_days = [1, 2]",
       {"\"duration_days\" = [1, 2]: must be a number, found an array"}},
      {"number for a string",
       prop("duration_days = 1.0\nintegrator = 5\n"),
       "integrator = 5",
       {"\"integrator\" = 5: must be a string, found an integer"}},
      {"float for an integer",
       prop("duration_days = 1.0\nmax_steps = 5.5\n"),
       "max_steps = 5.5",
       {"\"max_steps\" = 5.5: must be an integer, found a number"}},
      {"integer for a boolean",
       prop("duration_days = 1.0\nshadow_events = 1\n"),
       "shadow_events = 1",
       {"\"shadow_events\" = 1: must be true or false, found an integer"}},
      {"number for a table",
       [](Toml& t) { t.top += "environment = 3\n"; },
       "environment = 3",
       {"\"environment\" = 3: must be a table, found an integer"}},
      {"string for [[forces]]",
       [](Toml& t) {
         t.top += "forces = \"gravity\"\n";
         t.forces = "";
       },
       "forces = \"gravity\"",
       {"\"forces\" = \"gravity\": must be an array of tables"}},
      {"empty forces array",
       [](Toml& t) {
         t.top += "forces = []\n";
         t.forces = "";
       },
       "forces = []",
       {"\"forces\" = []: must contain at least one [[forces]] table"}},
      {"2-vector position",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [7000.0, 0.0]\nvelocity_km_s = [0.0, 7.5, 0.0]\n"; },
       "position_km = [7000.0, 0.0]",
       {"orbit: \"position_km\" = [7000, 0]: must be an array of 3 numbers"}},
      {"nan tolerance",
       prop("duration_days = 1.0\nabs_tol = nan\n"),
       "abs_tol = nan",
       {"\"abs_tol\" = nan: must be a finite number"}},
      {"infinite duration",
       prop("duration_days = inf\n"),
       "duration_days = inf",
       {"\"duration_days\" = inf: must be a finite number"}},
      // --- out of range
      {"negative abs_tol",
       prop("duration_days = 1.0\nabs_tol = -1e-9\n"),
       "abs_tol = -1e-9",
       {"\"abs_tol\" = -1e-09: must be > 0"}},
      {"zero abs_tol", prop("duration_days = 1.0\nabs_tol = 0.0\n"), "abs_tol = 0.0", {"\"abs_tol\" = 0: must be > 0"}},
      {"rel_tol of one",
       prop("duration_days = 1.0\nrel_tol = 1.0\n"),
       "rel_tol = 1.0",
       {"\"rel_tol\" = 1: must be in (0, 1)"}},
      {"duration above ten years",
       prop("duration_days = 4000.0\n"),
       "duration_days = 4000.0",
       {"\"duration_days\" = 4000: must be in (0, 3650]"}},
      {"negative output step",
       prop("duration_days = 1.0\noutput_step_s = -60.0\n"),
       "output_step_s = -60.0",
       {"\"output_step_s\" = -60: must be >= 0"}},
      {"zero initial step",
       prop("duration_days = 1.0\ninitial_step_s = 0.0\n"),
       "initial_step_s = 0.0",
       {"\"initial_step_s\" = 0: must be > 0"}},
      {"zero max_steps",
       prop("duration_days = 1.0\nmax_steps = 0\n"),
       "max_steps = 0",
       {"\"max_steps\" = 0: must be > 0"}},
      {"negative min_step_s",
       prop("duration_days = 1.0\nmin_step_s = -1.0\n"),
       "min_step_s = -1.0",
       {"\"min_step_s\" = -1: must be > 0"}},
      {"negative min altitude",
       prop("duration_days = 1.0\nmin_altitude_km = -5.0\n"),
       "min_altitude_km = -5.0",
       {"\"min_altitude_km\" = -5: must be >= 0"}},
      {"altitude below the surface",
       orbit("altitude_km = -100.0\n"),
       "altitude_km = -100.0",
       {"orbit: \"altitude_km\" = -100: perigee must be above the Earth's surface"}},
      {"zero altitude",
       orbit("altitude_km = 0.0\n"),
       "altitude_km = 0.0",
       {"\"altitude_km\" = 0: perigee must be above"}},
      {"both a and altitude",
       orbit("semi_major_axis_km = 7000.0\naltitude_km = 600.0\n"),
       "semi_major_axis_km = 7000.0",
       {"give exactly one of semi_major_axis_km or altitude_km"}},
      // found by fuzzing (tests/fuzz): values finite in km but not in m, or absurd
      {"semi-major axis 1e306 km",
       orbit("semi_major_axis_km = 1e306\n"),
       "semi_major_axis_km = 1e306",
       {"orbit: \"semi_major_axis_km\" = 1e+306: must give an orbit within 1e8 km of the Earth"}},
      {"position 1e306 km",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [1e306, 0.0, 0.0]\nvelocity_km_s = [0.0, 7.5, 0.0]\n"; },
       "position_km = [1e306, 0.0, 0.0]",
       {"\"position_km\" = [1e+306, 0, 0]: must be within 1e8 km of the Earth"}},
      {"velocity above c",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [7000.0, 0.0, 0.0]\nvelocity_km_s = [0.0, 4e5, 0.0]\n"; },
       "velocity_km_s = [0.0, 4e5, 0.0]",
       {"\"velocity_km_s\" = [0, 4e+05, 0]: must be below the speed of light"}},
      {"negative eccentricity",
       orbit("semi_major_axis_km = 7000.0\neccentricity = -0.1\n"),
       "eccentricity = -0.1",
       {"\"eccentricity\" = -0.1: must be in [0, 1)"}},
      {"position inside the Earth",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [6000.0, 0.0, 0.0]\nvelocity_km_s = [0.0, 7.5, 0.0]\n"; },
       "position_km = [6000.0, 0.0, 0.0]",
       {"\"position_km\" = [6000, 0, 0]: must be above the Earth's surface"}},
      {"negative inclination",
       [](Toml& t) { t.orbit = "[orbit]\naltitude_km = 700.0\ninclination_deg = -1.0\nltan_h = 6.0\n"; },
       "inclination_deg = -1.0",
       {"\"inclination_deg\" = -1: must be in [0, 180]"}},
      {"ltan of 24 h",
       [](Toml& t) { t.orbit = "[orbit]\naltitude_km = 700.0\ninclination_deg = 98.0\nltan_h = 24.0\n"; },
       "ltan_h = 24.0",
       {"\"ltan_h\" = 24: must be in [0, 24)"}},
      {"neither raan nor ltan",
       [](Toml& t) { t.orbit = "[orbit]\naltitude_km = 700.0\ninclination_deg = 98.0\n"; },
       "",
       {"\"raan_deg\"", "give exactly one of raan_deg or ltan_h"}},
      // --- epochs outside the time scales' validity (UTC 1960-2100)
      {"epoch before 1960",
       [](Toml& t) { t.epoch = "[epoch]\nutc = \"1950-06-01T00:00:00\"\n"; },
       "utc = \"1950-06-01T00:00:00\"",
       {"epoch: \"utc\" = \"1950-06-01T00:00:00\": ", "1960", "2100"}},
      {"epoch after 2100",
       [](Toml& t) { t.epoch = "[epoch]\nutc = \"2150-01-01T00:00:00\"\n"; },
       "utc = \"2150-01-01T00:00:00\"",
       {"\"utc\" = \"2150-01-01T00:00:00\"", "1960", "2100"}},
      {"run ending after 2100",
       [](Toml& t) {
         t.epoch = "[epoch]\nutc = \"2100-06-01T00:00:00\"\n";
         t.propagation = "[propagation]\nduration_days = 365.0\n";
       },
       "duration_days = 365.0",
       {"propagation: \"duration_days\" = 365: the run from 2100-06-01T00:00:00 would end after 2100"}},
      {"epoch as a number",
       [](Toml& t) { t.epoch = "[epoch]\nutc = 2023\n"; },
       "utc = 2023",
       {"\"utc\" = 2023: must be a string, found an integer"}},
      // --- unknown names and keys (with the valid list)
      {"unknown integrator",
       prop("duration_days = 1.0\nintegrator = \"rk4\"\n"),
       "integrator = \"rk4\"",
       {"\"integrator\" = \"rk4\": must be one of: dp54, rk8pd, rkf78"}},
      {"misspelt integrator",
       prop("duration_days = 1.0\nintegrator = \"rk8p\"\n"),
       "integrator = \"rk8p\"",
       {"\"integrator\" = \"rk8p\": must be one of: dp54, rk8pd, rkf78 (did you mean \"rk8pd\"?)"}},
      {"unknown sun ephemeris",
       env("sun_ephemeris = \"de440\"\n"),
       "sun_ephemeris = \"de440\"",
       {"environment: \"sun_ephemeris\" = \"de440\": must be one of: erfa, almanac, montenbruck-gill"}},
      {"unknown shadow model",
       env("shadow = \"cylindrical\"\n"),
       "shadow = \"cylindrical\"",
       {"\"shadow\" = \"cylindrical\": must be one of: conical-hard, conical, none"}},
      {"misspelt shadow model",
       env("shadow = \"conical-hrad\"\n"),
       "shadow = \"conical-hrad\"",
       {"environment: \"shadow\" = \"conical-hrad\": must be one of: conical-hard, conical, none (did you mean "
        "\"conical-hard\"?)"}},
      {"unknown earth rotation",
       env("earth_rotation = \"iau1980\"\n"),
       "earth_rotation = \"iau1980\"",
       {"must be one of: gmst, iau2006"}},
      {"unknown environment key",
       env("shadows = \"none\"\n"),
       "shadows = \"none\"",
       {"environment: \"shadows\" = \"none\": unknown key (did you mean \"shadow\"?)"}},
      {"unknown epoch key",
       [](Toml& t) { t.epoch += "tai = \"x\"\n"; },
       "tai = \"x\"",
       {"epoch: \"tai\" = \"x\": unknown key"}},
      {"unknown output key",
       [](Toml& t) { t.propagation += "\n[output]\ncsv = true\njson = true\n"; },
       "json = true",
       {"output: \"json\" = true: unknown key; valid keys: csv, oem"}},
      {"unknown orbit key",
       orbit("semi_major_axis_km = 7000.0\nmean_anomaly_deg = 10.0\n"),
       "mean_anomaly_deg = 10.0",
       {"orbit: \"mean_anomaly_deg\" = 10: unknown key"}},
      {"unknown top-level key",
       [](Toml& t) { t.top += "author = \"me\"\n"; },
       "author = \"me\"",
       {"\"author\" = \"me\": unknown key"}},
      // --- compose(): models, optics, law, data files
      {"unknown gravity key",
       [](Toml& t) { t.forces = "[[forces]]\nmodel = \"gravity\"\nj7 = 1e-6\n"; },
       "j7 = 1e-6",
       {"forces[0] (gravity): \"j7\" = 1e-06: unknown key"},
       true},
      {"gravity zonal degree 9",
       [](Toml& t) { t.forces = "[[forces]]\nmodel = \"gravity\"\nzonal_degree = 9\n"; },
       "zonal_degree = 9",
       {"\"zonal_degree\" = 9: must be 0 (point mass) or 2..6"},
       true},
      {"negative mu",
       [](Toml& t) { t.forces = "[[forces]]\nmodel = \"gravity\"\nmu_km3_s2 = -1.0\n"; },
       "mu_km3_s2 = -1.0",
       {"\"mu_km3_s2\" = -1: must be > 0"},
       true},
      {"reflectivity above one",
       sail("[spacecraft.optics]\npreset = \"acs3\"\n[spacecraft.optics.front]\nreflectivity = 1.2\n"),
       "reflectivity = 1.2",
       {"\"reflectivity\" = 1.2: must be in [0, 1]"},
       true},
      {"negative emissivity",
       sail("[spacecraft.optics]\n[spacecraft.optics.back]\nemissivity = -0.1\n"),
       "emissivity = -0.1",
       {"\"emissivity\" = -0.1: must be in [0, 1]"},
       true},
      {"unknown optics preset",
       sail("optics = \"mylar\"\n"),
       "optics = \"mylar\"",
       {"spacecraft: \"optics\" = \"mylar\": unknown optics preset; valid: ", "acs3", "ideal"},
       true},
      {"unknown optical side key",
       sail("[spacecraft.optics]\n[spacecraft.optics.front]\nreflectance = 0.9\n"),
       "reflectance = 0.9",
       {"\"reflectance\" = 0.9: unknown key; valid keys: reflectivity, specular_fraction"},
       true},
      {"zero characteristic acceleration",
       sail("characteristic_acceleration_mm_s2 = 0.0\n"),
       "characteristic_acceleration_mm_s2 = 0.0",
       {"\"characteristic_acceleration_mm_s2\" = 0: must be > 0"},
       true},
      {"unknown spacecraft key",
       [](Toml& t) { t.spacecraft += "colour = \"silver\"\n"; },
       "colour = \"silver\"",
       {"spacecraft: \"colour\" = \"silver\": unknown key"},
       true},
      {"srp shadow key, moved to [environment]",
       [](Toml& t) {
         with_ac(t);
         t.forces += "\n[[forces]]\nmodel = \"srp.optical\"\nshadow = \"conical-hard\"\n";
       },
       "shadow = \"conical-hard\"",
       {"forces[1] (srp.optical): \"shadow\" = \"conical-hard\": has moved to [environment] shadow, the one "
        "shadow setting for every model (\"conical-hard\", the default, \"conical\" or \"none\"): set it there "
        "and remove it here"},
       true},
      {"unknown srp key",
       [](Toml& t) {
         with_ac(t);
         t.forces += "\n[[forces]]\nmodel = \"srp.optical\"\nscale_sun_distnce = true\n";
       },
       "scale_sun_distnce = true",
       {"forces[1] (srp.optical): \"scale_sun_distnce\" = true: unknown key (did you mean \"scale_sun_distance\"?)"},
       true},
      {"unknown flux model",
       [](Toml& t) {
         with_ac(t);
         t.forces += "\n[[forces]]\nmodel = \"prp.spherical.ideal\"\nflux = \"ceres\"\n";
       },
       "flux = \"ceres\"",
       {"forces[1] (prp.spherical.ideal): \"flux\" = \"ceres\": must be one of: knocke, constant, map-zonal"},
       true},
      {"constant flux out of range",
       [](Toml& t) {
         with_ac(t);
         t.forces +=
             "\n[[forces]]\nmodel = \"prp.spherical.ideal\"\nflux = \"constant\"\nalbedo_W_m2 = -1.0\ninfrared_W_m2 = "
             "230.0\n";
       },
       "albedo_W_m2 = -1.0",
       {"\"albedo_W_m2\" = -1: must be in [0, 2000)"},
       true},
      {"map file missing",
       prp_map("no-such-map.sfmap.gz"),
       "olr_map = \"no-such-map.sfmap.gz\"",
       {"forces[1] (prp.spherical.optical): \"olr_map\" = \"no-such-map.sfmap.gz\": file not found; searched: "},
       true},
      {"map file is a directory", prp_map("."), "olr_map = \".\"", {"\"olr_map\" = \".\": file not found"}, true},
      {"map file truncated gzip",
       prp_map("truncated.sfmap.gz"),
       "olr_map = \"truncated.sfmap.gz\"",
       {"\"olr_map\" = \"truncated.sfmap.gz\": ", "truncated.sfmap.gz: corrupt or truncated gzip stream"},
       true},
      {"map file too short",
       prp_map("short.sfmap"),
       "olr_map = \"short.sfmap\"",
       {"short.sfmap: file too short for the 256-byte header"},
       true},
      {"map file not a map",
       prp_map("text.sfmap"),
       "olr_map = \"text.sfmap\"",
       {"text.sfmap: not a sailforce map (magic \"SAILFMAP\" missing)"},
       true},
      {"map payload truncated",
       prp_map("cut.sfmap"),
       "olr_map = \"cut.sfmap\"",
       {"cut.sfmap: wrong dimensions: payload has "},
       true},
      {"unknown attitude key",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"sun-pointing\"\ncone_deg = 10.0\n"; },
       "cone_deg = 10.0",
       {"attitude: \"cone_deg\" = 10: unknown key"},
       true},
      // --- issue 12: names used as the output folder (results/<name>) must be one path component
      {"name ..",
       [](Toml& t) { t.top = "name = \"..\"\n"; },
       "name = \"..\"",
       {"\"name\" = \"..\": cannot be the output folder name results/<name>: \"..\" names a folder"}},
      {"name .",
       [](Toml& t) { t.top = "name = \".\"\n"; },
       "name = \".\"",
       {"\"name\" = \".\": cannot be the output folder"}},
      {"name ../x",
       [](Toml& t) { t.top = "name = \"../x\"\n"; },
       "name = \"../x\"",
       {"\"name\" = \"../x\": cannot be the output folder name", "path separator ('/')"}},
      {"name a/b", [](Toml& t) { t.top = "name = \"a/b\"\n"; }, "name = \"a/b\"", {"path separator ('/')"}},
      {"name /abs", [](Toml& t) { t.top = "name = \"/tmp/x\"\n"; }, "name = \"/tmp/x\"", {"path separator ('/')"}},
      {"name with a backslash", [](Toml& t) { t.top = "name = 'a\\b'\n"; }, "name = 'a\\b'", {"path separator ('\\')"}},
      {"empty name",
       [](Toml& t) { t.top = "name = \"\"\n"; },
       "name = \"\"",
       {"\"name\" = \"\": cannot be the output folder name", "it is empty"}},
      {"name with a newline",
       [](Toml& t) { t.top = "name = \"a\\nb\"\n"; },
       "name = \"a\\nb\"",
       {"\"name\" = \"a\\nb\": cannot be the output folder name", "control character (0x0a)"}},
      {"name with a bell",
       [](Toml& t) { t.top = "name = \"a\\u0007\"\n"; },
       "name = \"a\\u0007\"",
       {"control character (0x07)"}},
      {"name with DEL",
       [](Toml& t) { t.top = "name = \"a\\u007f\"\n"; },
       "name = \"a\\u007f\"",
       {"control character (0x7f)"}},
      {"name of 201 bytes",
       [](Toml& t) { t.top = "name = \"" + std::string(201, 'n') + "\"\n"; },
       "name = \"" + std::string(201, 'n') + "\"",
       {"longer than 200 bytes (201)"}},
      {"name not a string", [](Toml& t) { t.top = "name = 5\n"; }, "name = 5", {"\"name\" = 5: must be a string"}},
      // --- issue 12: strings written into the OEM header: one line, not empty
      {"spacecraft name injecting an OEM line",
       [](Toml& t) { t.spacecraft = "[spacecraft]\nname = \"sail\\nREF_FRAME = ITRF\"\n"; },
       "name = \"sail\\nREF_FRAME = ITRF\"",
       {"spacecraft: \"name\" = \"sail\\nREF_FRAME = ITRF\": cannot be the OEM OBJECT_NAME",
        "control character (0x0a)"}},
      {"spacecraft name with CR",
       [](Toml& t) { t.spacecraft = "[spacecraft]\nname = \"sail\\r\"\n"; },
       "name = \"sail\\r\"",
       {"spacecraft: \"name\" = \"sail\\r\": cannot be the OEM OBJECT_NAME", "(0x0d)"}},
      {"spacecraft name with a tab",
       [](Toml& t) { t.spacecraft = "[spacecraft]\nname = \"a\\tb\"\n"; },
       "name = \"a\\tb\"",
       {"(0x09)"}},
      {"empty spacecraft name",
       [](Toml& t) { t.spacecraft = "[spacecraft]\nname = \"\"\n"; },
       "name = \"\"",
       {"spacecraft: \"name\" = \"\": must not be empty (it is the OEM OBJECT_NAME)"}},
      {"spacecraft name of 201 bytes",
       [](Toml& t) { t.spacecraft = "[spacecraft]\nname = \"" + std::string(201, 's') + "\"\n"; },
       "name = \"" + std::string(201, 's') + "\"",
       {"spacecraft: \"name\" = ", "longer than 200 bytes (201)"}},
      {"spacecraft name not a string",
       [](Toml& t) { t.spacecraft = "[spacecraft]\nname = [1]\n"; },
       "name = [1]",
       {"\"name\" = [1]: must be a string"}},
      {"model name with a newline",
       [](Toml& t) { t.forces = "[[forces]]\nmodel = \"gravity\\nx\"\n"; },
       "model = \"gravity\\nx\"",
       {"forces[0]: \"model\" = \"gravity\\nx\": is not a model name", "(0x0a)"}},
      {"description not a string",
       [](Toml& t) { t.top += "description = 3\n"; },
       "description = 3",
       {"\"description\" = 3: must be a string"}},
      // --- issue 12: Cartesian states without elements; vector keys of any scale
      {"zero velocity",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [7000.0, 0.0, 0.0]\nvelocity_km_s = [0.0, 0.0, 0.0]\n"; },
       "velocity_km_s = [0.0, 0.0, 0.0]",
       {"orbit: \"velocity_km_s\" = [0, 0, 0]: the state gives no orbit: ", "rectilinear motion"}},
      {"rectilinear velocity",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [7000.0, 0.0, 0.0]\nvelocity_km_s = [7.5, 0.0, 0.0]\n"; },
       "velocity_km_s = [7.5, 0.0, 0.0]",
       {"orbit: \"velocity_km_s\" = [7.5, 0, 0]: the state gives no orbit: ", "rectilinear"}},
      {"radial inward velocity",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [0.0, 0.0, 7000.0]\nvelocity_km_s = [0.0, 0.0, -3.0]\n"; },
       "velocity_km_s = [0.0, 0.0, -3.0]",
       {"\"velocity_km_s\" = [0, 0, -3]: the state gives no orbit"}},
      {"position 1e200 km (|r|^2 overflows)",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [1e200, 0.0, 0.0]\nvelocity_km_s = [0.0, 7.5, 0.0]\n"; },
       "position_km = [1e200, 0.0, 0.0]",
       {"\"position_km\" = [1e+200, 0, 0]: must be within 1e8 km"}},
      {"position 1e-200 km (|r|^2 underflows)",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [1e-200, 0.0, 0.0]\nvelocity_km_s = [0.0, 7.5, 0.0]\n"; },
       "position_km = [1e-200, 0.0, 0.0]",
       {"\"position_km\" = [1e-200, 0, 0]: must be above the Earth's surface"}},
      {"velocity 1e200 km/s",
       [](Toml& t) { t.orbit = "[orbit]\nposition_km = [7000.0, 0.0, 0.0]\nvelocity_km_s = [0.0, 1e200, 1e200]\n"; },
       "velocity_km_s = [0.0, 1e200, 1e200]",
       {"\"velocity_km_s\" = [0, 1e+200, 1e+200]: must be below the speed of light"}},
      {"zero normal",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = [0.0, 0.0, 0.0]\n"; },
       "normal = [0.0, 0.0, 0.0]",
       {"attitude: \"normal\" = [0, 0, 0]: must be a non-zero vector"},
       true},
      {"negative zero normal",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = [-0.0, 0.0, -0.0]\n"; },
       "normal = [-0.0, 0.0, -0.0]",
       {"\"normal\" = [-0, 0, -0]: must be a non-zero vector"},
       true},
      {"subnormal-only normal",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = [4.9e-324, 0.0, 1e-310]\n"; },
       "normal = [4.9e-324, 0.0, 1e-310]",
       {"attitude: \"normal\" = [5e-324, 0, 1e-310]: ", "subnormal"},
       true},
      {"infinite normal",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = [inf, 0.0, 0.0]\n"; },
       "normal = [inf, 0.0, 0.0]",
       {"\"normal\" = [inf, 0, 0]: must contain finite numbers"},
       true},
      {"nan normal",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = [nan, 1.0, 0.0]\n"; },
       "normal = [nan, 1.0, 0.0]",
       {"\"normal\" = [nan, 1, 0]: must contain finite numbers"},
       true},
      {"2-vector normal",
       [](Toml& t) { t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = [1.0, 0.0]\n"; },
       "normal = [1.0, 0.0]",
       {"\"normal\" = [1, 0]: must be an array of 3 numbers"},
       true},
      // No plugin provides this model (`drag` does exist: plugins/drag).
      {"unknown model with valid list",
       [](Toml& t) { t.forces = "[[forces]]\nmodel = \"drag.jacchia\"\n"; },
       "model = \"drag.jacchia\"",
       {"\"model\" = \"drag.jacchia\": unknown model; available: ", "gravity", "prp.spherical.ideal",
        "prp.spherical.optical", "srp.optical"},
       true},
  };
}

// Data files of the map cases, made from the shipped OLR map: truncated gzip, a short file, a
// text file, and a decompressed map with its payload cut.
void write_bad_maps(const fs::path& dir) {
  const fs::path shipped =
      fs::path(SAILFORCE_SOURCE_DIR) / "share" / "maps" / "ceres_syn1deg_ed4a_olr_monthly_1deg.sfmap.gz";
  std::ifstream in(shipped, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string gz = buf.str();
  ASSERT_GT(gz.size(), 4096u) << shipped;
  std::ofstream(dir / "truncated.sfmap.gz", std::ios::binary) << gz.substr(0, gz.size() / 2);
  std::ofstream(dir / "short.sfmap", std::ios::binary) << "SAILFMAP";
  std::ofstream(dir / "text.sfmap", std::ios::binary) << std::string(300, 'x');
  // A valid 1 x 1 annual float32 header (share/maps/README.md) with 2 of its 4 payload bytes.
  std::string h(256, '\0');
  auto u32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) h[at + i] = static_cast<char>(v >> (8 * i));
  };
  auto f64 = [&](std::size_t at, double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    for (int i = 0; i < 8; ++i) h[at + i] = static_cast<char>(u >> (8 * i));
  };
  h.replace(0, 8, "SAILFMAP");
  u32(8, 1), u32(12, 256), u32(16, 1), u32(20, 1), u32(24, 1), u32(28, 1);
  f64(32, 0.0), f64(40, 180.0), f64(48, 0.0), f64(56, 360.0);
  h.replace(80, 3, "olr");
  h.replace(112, 5, "W/m^2");
  std::ofstream(dir / "cut.sfmap", std::ios::binary) << h << std::string(2, '\0');
}

TEST_F(ScenarioErrors, EveryBadInputNamesFileLineKeyValueAndRule) {
  write_bad_maps(dir_);
  const auto cases = bad_inputs(dir_);
  int checked = 0;
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.what);
    Toml t;
    c.edit(t);
    const std::string msg = c.compose ? compose_error(t.text()) : load_error(t.text());
    if (c.line.empty())
      EXPECT_STARTS_WITH(msg, file_.string() + ":");
    else
      EXPECT_STARTS_WITH(msg, file_.string() + ":" + std::to_string(line_of(last_text_, c.line)) + ":");
    for (const auto& w : c.wanted) EXPECT_CONTAINS(msg, w);
    ++checked;
  }
  RecordProperty("bad_inputs", checked);
  EXPECT_GE(checked, 100);
}

TEST_F(ScenarioErrors, EmptyFileSaysWhatIsMissing) {
  const std::string msg = load_error("");
  EXPECT_STARTS_WITH(msg, file_.string() + ":");
  EXPECT_CONTAINS(msg, "\"epoch\": missing table [epoch]");
}

TEST_F(ScenarioErrors, BinaryJunkIsMalformedTomlNotACrash) {
  const std::string msg = load_error(std::string("\x00\xff\xfe[[\x01", 6));
  EXPECT_STARTS_WITH(msg, file_.string() + ":1:");
  EXPECT_CONTAINS(msg, "malformed TOML");
}

// The safety net of propagate(): an exception that is not a model's (here the Earth rotation past
// 2100, reached only by bypassing the load-time check) ends the run with a status, not an escape.
TEST_F(ScenarioErrors, ExceptionDuringTheRunIsAStatusNotAnEscape) {
  Toml t;
  t.epoch = "[epoch]\nutc = \"2100-12-20T00:00:00\"\n";
  t.propagation = "[propagation]\nduration_days = 1.0\n";
  auto sc = load_scenario(write(t.text()));
  sc.propagation.duration_s = 30 * 86400.0;  // past 2100-12-31: refused at load (see above)
  auto models = sailforce::host::compose(sc, *registry_, nullptr, {});
  sailforce::host::RunOptions opt;
  opt.write_files = false;
  const auto out = sailforce::host::run_scenario(sc, models, dir_ / "out", opt);
  EXPECT_EQ(out.status, sailforce::host::RunStatus::kError) << out.message;
  EXPECT_CONTAINS(out.message, "1960");
  EXPECT_GT(out.t_end_s, 86400.0);
  EXPECT_LT(out.t_end_s, 13 * 86400.0);
  EXPECT_EQ(sailforce::host::summary_json(out).at("status"), "error");
}

// ---- Issue 12: models listed twice, huge normals, values echoed whole in messages.

// 1-based line of the n-th (0-based) occurrence of `line` in `text`.
int nth_line_of(const std::string& text, const std::string& line, int n) {
  std::istringstream in(text);
  std::string l;
  for (int k = 1; std::getline(in, l); ++k)
    if (l == line && n-- == 0) return k;
  ADD_FAILURE() << "line not in the text: " << line;
  return -1;
}

TEST_F(ScenarioErrors, ModelListedTwiceNamesBothTablesLines) {
  // The same model twice (adjacent or apart, with or without other keys): refused at the later table.
  const std::vector<std::string> forces = {
      "[[forces]]\nmodel = \"gravity\"\n\n[[forces]]\nmodel = \"gravity\"\n",
      "[[forces]]\nmodel = \"gravity\"\n\n[[forces]]\nmodel = \"srp.optical\"\n\n[[forces]]\nmodel = "
      "\"gravity\"\nzonal_degree = 2\n",
      "[[forces]]\nmodel = \"gravity\"\n\n[[forces]]\nmodel = \"srp.optical\"\n\n[[forces]]\nmodel = \"srp.optical\"\n",
  };
  const std::vector<std::string> twice = {"gravity", "gravity", "srp.optical"};
  const std::vector<int> index = {1, 2, 2};
  for (std::size_t i = 0; i < forces.size(); ++i) {
    SCOPED_TRACE(forces[i]);
    Toml t;
    with_ac(t);
    t.forces = forces[i];
    const std::string msg = load_error(t.text());
    const std::string line = "model = \"" + twice[i] + "\"";
    const int first = nth_line_of(last_text_, line, 0), second = nth_line_of(last_text_, line, 1);
    EXPECT_STARTS_WITH(msg, file_.string() + ":" + std::to_string(second) + ": forces[" + std::to_string(index[i]) +
                                "]: \"model\" = \"" + twice[i] + "\": listed twice");
    EXPECT_CONTAINS(msg, "earlier [[forces]] table at " + file_.string() + ":" + std::to_string(first));
    EXPECT_CONTAINS(msg, "count twice");
  }
}

TEST_F(ScenarioErrors, HugeAndTinyNormalsAreNormalisedNotZeroed) {
  // |n|² overflows (1e200) or underflows (1e-200) in double: the law must still get x̂ (or the
  // direction given), never a zero normal that silently switches SRP off.
  const std::vector<std::pair<std::string, Eigen::Vector3d>> normals = {
      {"[1e200, 0.0, 0.0]", {1, 0, 0}},
      {"[1e308, 1e308, 0.0]", {M_SQRT1_2, M_SQRT1_2, 0}},
      {"[-1.7e308, 0.0, 1.7e308]", {-M_SQRT1_2, 0, M_SQRT1_2}},
      {"[1e-200, 0.0, 0.0]", {1, 0, 0}},
      {"[0.0, 3e-300, 4e-300]", {0, 0.6, 0.8}},
      {"[2.3e-308, 0.0, 0.0]", {1, 0, 0}},  // just above the smallest normal double
  };
  for (const auto& [text, want] : normals) {
    SCOPED_TRACE(text);
    Toml t;
    t.attitude = "[attitude]\nlaw = \"fixed-inertial\"\nnormal = " + text + "\n";
    const auto sc = load_scenario(write(t.text()));
    const auto models = sailforce::host::compose(sc, *registry_, nullptr, {});
    sailforce::host::AttitudeInput in;
    in.r_gcrf_m = {7e6, 1e5, 2e5};
    in.v_gcrf_mps = {0, 7.5e3, 0};
    in.s_hat_gcrf = {0, 0, 1};
    const Eigen::Vector3d n = models.law->rot_gcrf_from_body(in).col(2);
    EXPECT_TRUE(n.allFinite());
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    EXPECT_LT((n - want).norm(), 1e-14) << n.transpose();
  }
}

TEST_F(ScenarioErrors, ValuesAndKeysEchoedInMessagesAreClipped) {
  // A 1 MB value (or key) is cut to 200 bytes in the message, with its size noted.
  const std::string big(1 << 20, 'v');
  const std::vector<std::pair<std::string, std::function<void(Toml&)>>> cases = {
      {"name", [&](Toml& t) { t.top = "name = \"" + big + "/\"\n"; }},
      {"integrator", [&](Toml& t) { t.propagation += "integrator = \"" + big + "\"\n"; }},
      {"unknown key", [&](Toml& t) { t.propagation += big + " = 1\n"; }},
      {"epoch", [&](Toml& t) { t.epoch = "[epoch]\nutc = \"" + big + "\"\n"; }},
      {"spacecraft name", [&](Toml& t) { t.spacecraft = "[spacecraft]\nname = \"" + big + "\"\n"; }},
      {"array of strings", [&](Toml& t) { t.propagation += "abs_tol = [\"" + big + "\", \"" + big + "\"]\n"; }},
  };
  for (const auto& [what, edit] : cases) {
    SCOPED_TRACE(what);
    Toml t;
    edit(t);
    const std::string msg = load_error(t.text());
    EXPECT_STARTS_WITH(msg, file_.string() + ":");
    EXPECT_LT(msg.size(), 3000u) << msg.substr(0, 400);
    EXPECT_CONTAINS(msg, " bytes)");
  }
}

}  // namespace
