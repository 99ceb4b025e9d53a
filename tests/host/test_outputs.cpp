// The run's writers over a hand-built RunResult (host/outputs.hpp): trajectory.csv, the OEM
// header, events.csv, dependent.csv and summary.json; the writers [output] formats selects; the
// key's checks (file:line, key, value, allowed list, "did you mean").
#include <sailforce/config.hpp>
#include <sailforce/host/outputs.hpp>
#include <sailforce/host/scenario.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using namespace sailforce;
using namespace sailforce::host;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack) << "\nwanted: " << (needle)

// Two samples of a 7000 km circular equatorial orbit, one eclipse pair, two dependent rows.
RunResult hand_built() {
  RunResult r;
  r.info.scenario = "hand";
  r.info.scenario_file = "hand.toml";
  r.info.object_name = "SAIL-1";
  r.info.object_id = "2024-001A";
  r.info.epoch_utc = "2000-01-01T12:00:00";
  r.info.t0_tt_s = 64.184;  // TT − UTC at 2000-01-01: t = 0 is 12:00:00 UTC
  r.info.duration_requested_s = 60.0;
  r.info.integrator = {"dp54", 1e-12, 1e-9, false, false};
  r.info.attitude_law = "sun-pointing";
  r.info.optics_preset = "acs3";
  r.info.plugins.push_back({"gravity", "sailforce.gravity", "1.0", "libgravity.so", "abc"});
  const double v = 7546.05;
  r.trajectory = {{0.0, {7.0e6, 0.0, 0.0, 0.0, v, 0.0}}, {60.0, {7.0e6, 452.0e3, -1e-13, -486.0, v, 0.0}}};
  r.initial.x = r.trajectory.front().x;
  r.initial.osculating = report_state(r.initial.x);
  r.final.t_s = 60.0;
  r.final.x = r.trajectory.back().x;
  r.final.osculating = report_state(r.final.x);
  r.t_end_s = 60.0;
  r.mean_elements_reason = "the run (60.0 s) is shorter than one orbital period (5828.5 s)";
  r.eclipse_events = {{10.0, radiation::EclipseEventKind::kPenumbraEntry},
                      {18.5, radiation::EclipseEventKind::kUmbraEntry}};
  r.eclipses.penumbra_entries = 1;
  r.eclipses.umbra_entries = 1;
  r.dependent.columns = {"gravity.a_r_mps2", "sun_fraction"};
  r.dependent.t_s = {0.0, 60.0};
  r.dependent.rows = {{-8.13, 1.0}, {-8.12, 0.25}};
  r.steps = 3;
  r.function_evaluations = 19;
  r.info.created_utc = "2026-01-02T03:04:05";
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t e = text.find('\n', i);
    out.push_back(text.substr(i, e - i));
    i = e == std::string::npos ? text.size() : e + 1;
  }
  return out;
}

TEST(Writers, TrajectoryCsvHeaderAndRows) {
  const auto w = make_trajectory_csv_writer();
  EXPECT_EQ(w->file_name(), "trajectory.csv");
  const auto l = lines(replay(hand_built(), *w));
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0],
            "epoch_utc,t_s,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s,a_km,e,i_deg,raan_deg,argp_deg,ta_deg,radial_"
            "altitude_km");
  EXPECT_EQ(l[1].rfind("2000-01-01T12:00:00.000Z,0.000,7000.000000000,0.000000000,0.000000000,0.000000000000,7.5460"
                       "50000000,0.000000000000,",
                       0),
            0u)
      << l[1];
  // z = −1e-13 m prints as zero: without its sign.
  EXPECT_EQ(l[2].rfind("2000-01-01T12:01:00.000Z,60.000,7000.000000000,452.000000000,0.000000000,", 0), 0u) << l[2];
}

TEST(Writers, OemHeaderFields) {
  const auto w = make_oem_writer();
  const std::string oem = replay(hand_built(), *w);
  const auto l = lines(oem);
  ASSERT_GE(l.size(), 19u);
  EXPECT_EQ(l[0], "CCSDS_OEM_VERS = 2.0");
  EXPECT_EQ(l[1], "CREATION_DATE = 2026-01-02T03:04:05");
  EXPECT_EQ(l[2], "ORIGINATOR = sailforce");
  for (const char* want :
       {"OBJECT_NAME = SAIL-1\n", "OBJECT_ID = 2024-001A\n", "CENTER_NAME = EARTH\n", "REF_FRAME = GCRF\n",
        "TIME_SYSTEM = UTC\n", "START_TIME = 2000-01-01T12:00:00.000Z\n", "STOP_TIME = 2000-01-01T12:01:00.000Z\n",
        "INTERPOLATION = HERMITE\n", "INTERPOLATION_DEGREE = 3\n",  // 2 samples: 2n − 1
        "COMMENT position km, velocity km/s; propagated by sailprop (scenario hand)\n"})
    EXPECT_CONTAINS(oem, want);
  EXPECT_EQ(l[l.size() - 2],
            "2000-01-01T12:00:00.000Z 7000.000000000 0.000000000 0.000000000 0.000000000000 7.546050000000 "
            "0.000000000000");
}

TEST(Writers, OemRefusesAHeaderOverSeveralLinesBeforeTheRun) {
  RunInfo info = hand_built().info;
  info.object_name = "sail\nREF_FRAME = ITRF";
  EXPECT_THROW(make_oem_writer()->begin(info), std::invalid_argument);
  info.object_name.clear();
  EXPECT_THROW(make_oem_writer()->begin(info), std::invalid_argument);
}

TEST(Writers, EventsAndDependentCsv) {
  const RunResult r = hand_built();
  const auto ev = make_events_writer();
  EXPECT_EQ(replay(r, *ev),
            "epoch_utc,t_s,event\n2000-01-01T12:00:10.000Z,10.000,penumbra_entry\n"
            "2000-01-01T12:00:18.500Z,18.500,umbra_entry\n");
  const auto dep = make_dependent_writer();
  EXPECT_EQ(replay(r, *dep),
            "epoch_utc,t_s,gravity.a_r_mps2,sun_fraction\n"
            "2000-01-01T12:00:00.000Z,0.000,-8.130000000000e+00,1.000000000000e+00\n"
            "2000-01-01T12:01:00.000Z,60.000,-8.120000000000e+00,2.500000000000e-01\n");
}

TEST(Writers, SummaryFromTheTypedResult) {
  RunResult r = hand_built();
  r.status = RunStatus::kImpact;
  r.message = "below 0 km";
  r.altitude_change_km = 1.5;
  const nlohmann::json j = nlohmann::json::parse(replay(r, *make_summary_writer()));
  EXPECT_EQ(j.at("status"), "impact");
  EXPECT_EQ(j.at("message"), "below 0 km");
  EXPECT_EQ(j.at("altitude_change_km"), 1.5);
  EXPECT_EQ(j.at("final_epoch_utc"), "2000-01-01T12:01:00.000Z");
  EXPECT_TRUE(j.at("mean_elements").at("initial").is_null());
  EXPECT_EQ(j.at("mean_elements").at("reason"), r.mean_elements_reason);
  EXPECT_TRUE(j.at("mean_altitude_change_km").is_null());
  EXPECT_EQ(j.at("eclipses").at("umbra_entries"), 1);
  EXPECT_EQ(j.at("function_evaluations"), 19);
  EXPECT_EQ(j.at("plugins").at(0).at("file"), "libgravity.so");
  EXPECT_EQ(j.at("created_utc"), "2026-01-02T03:04:05");
  // The names summary.json and the sweep log use (share/scenarios/README.md).
  const std::vector<std::pair<RunStatus, std::string>> names = {{RunStatus::kCompleted, "completed"},
                                                                {RunStatus::kImpact, "impact"},
                                                                {RunStatus::kMaxSteps, "max_steps"},
                                                                {RunStatus::kStepUnderflow, "step_underflow"},
                                                                {RunStatus::kInterrupted, "interrupted"},
                                                                {RunStatus::kModelError, "model_error"},
                                                                {RunStatus::kError, "error"}};
  for (const auto& [status, name] : names) EXPECT_EQ(to_string(status), name);
}

// ---- [output] formats

class OutputFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("sailforce-formats-" + std::to_string(::getpid()) + "-" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A minimal scenario; `output` is the body of its [output] table (the table starts on line 15).
  Scenario load(const std::string& output) {
    const fs::path p = dir_ / "f.toml";
    std::ofstream(p) << "[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
                     << "[orbit]\naltitude_km = 700.0\ninclination_deg = 98.0\nraan_deg = 0.0\n"
                     << "[spacecraft]\ncharacteristic_acceleration_mm_s2 = 0.045\n"
                     << "[attitude]\nlaw = \"sun-pointing\"\n"
                     << "[[forces]]\nmodel = \"gravity\"\n"
                     << "[propagation]\nduration_days = 0.1\n"
                     << "[output]\n"
                     << output;
    return load_scenario(p);
  }
  std::string error(const std::string& output) {
    try {
      load(output);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted: " << output;
    return {};
  }
  std::vector<std::string> files(const std::string& output) {
    std::vector<std::string> out;
    for (const auto& w : make_writers(load(output).output)) out.emplace_back(w->file_name());
    return out;
  }
  fs::path dir_;
};

TEST_F(OutputFormats, DefaultIsWhatEveryRunWrote) {
  using V = std::vector<std::string>;
  EXPECT_EQ(files(""), (V{"events.csv", "trajectory.csv", "trajectory.oem", "summary.json"}));
  EXPECT_EQ(files("dependent = true\n"),
            (V{"events.csv", "trajectory.csv", "trajectory.oem", "dependent.csv", "summary.json"}));
  EXPECT_EQ(files("csv = false\n"), (V{"events.csv", "trajectory.oem", "summary.json"}));
}

TEST_F(OutputFormats, OnlyTheChosenFilesBesideTheSummary) {
  using V = std::vector<std::string>;
  EXPECT_EQ(files("formats = [\"oem\"]\n"), (V{"trajectory.oem", "summary.json"}));
  EXPECT_EQ(files("formats = []\n"), (V{"summary.json"}));
  EXPECT_EQ(files("formats = [\"dependent\", \"csv\", \"events\"]\n"),
            (V{"events.csv", "trajectory.csv", "dependent.csv", "summary.json"}));
  // Listing dependent turns the variables on; dependent = true without it keeps them in the result only.
  EXPECT_TRUE(load("formats = [\"dependent\"]\n").output.dependent);
  const Scenario in_memory = load("formats = [\"csv\"]\ndependent = true\n");
  EXPECT_TRUE(in_memory.output.dependent);
  EXPECT_EQ(make_writers(in_memory.output).size(), 2u);
}

TEST_F(OutputFormats, BadValuesAreRefusedWithFileLineKeyValueAndTheAllowedList) {
  const std::string file = (dir_ / "f.toml").string();
  std::string m = error("formats = [\"csv\",\n  \"ome\"]\n");
  EXPECT_EQ(m.rfind(file + ":17: ", 0), 0u) << m;
  EXPECT_CONTAINS(m, "\"formats\"[1] = \"ome\"");
  EXPECT_CONTAINS(m, "must be one of: csv, oem, events, dependent");
  EXPECT_CONTAINS(m, "(did you mean \"oem\"?)");
  m = error("formats = [\"summary\"]\n");
  EXPECT_EQ(m.rfind(file + ":16: ", 0), 0u) << m;
  EXPECT_CONTAINS(m, "summary.json is always written");
  EXPECT_CONTAINS(error("formats = [\"csv\", \"csv\"]\n"), "listed twice (also formats[0])");
  EXPECT_CONTAINS(error("formats = [1]\n"), "\"formats\"[0] = 1: must be a string");
  EXPECT_CONTAINS(error("formats = \"csv\"\n"), "\"formats\" = \"csv\": must be an array of strings");
  EXPECT_CONTAINS(error("formats = [\"xml\"]\n"), "must be one of: csv, oem, events, dependent");
  EXPECT_CONTAINS(error("formats = [\"oem\"]\ncsv = true\n"), "\"csv\" = true: cannot be given with formats");
  EXPECT_CONTAINS(error("formats = [\"dependent\"]\ndependent = false\n"), "formats lists \"dependent\"");
  EXPECT_CONTAINS(error("formats = [\"oem\"]\nplots = true\n"), "needs \"csv\" in formats");
  EXPECT_CONTAINS(error("format = [\"oem\"]\n"), "did you mean \"formats\"?");
}

}  // namespace
