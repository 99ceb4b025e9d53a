// `sailprop run` with [output] formats, end to end through the built binary: only the chosen
// files appear beside summary.json, a bad value stops the run before anything is written, and the
// printed report (made from the typed RunResult) says what summary.json says, in today's format.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <sailprop_test_support.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

using Result = sailforce::test::ProgramResult;

class SailpropFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fresh_test_folder("sailprop-formats");
    out_ = tmp_ / "out";
  }
  void TearDown() override { fs::remove_all(tmp_); }

  // 0.2 d of a sun-pointing sail in LEO under gravity and SRP: eclipses and mean elements.
  Result run(const std::string& output) {
    const fs::path s = tmp_ / "f.toml";
    std::ofstream(s) << "name = \"formats\"\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
                     << "[orbit]\naltitude_km = 700.0\ninclination_deg = 51.6\nraan_deg = 30.0\n"
                     << "[spacecraft]\ncharacteristic_acceleration_mm_s2 = 0.045\n"
                     << "[attitude]\nlaw = \"sun-pointing\"\n"
                     << "[[forces]]\nmodel = \"gravity\"\n[[forces]]\nmodel = \"srp.optical\"\n"
                     << "[propagation]\nduration_days = 0.2\noutput_step_s = 60.0\n"
                     << "[output]\n"
                     << output;
    return run_sailprop({"run", s, "--output", out_});
  }
  std::set<std::string> files() const {
    std::set<std::string> out;
    if (fs::exists(out_))
      for (const auto& e : fs::directory_iterator(out_)) out.insert(e.path().filename().string());
    return out;
  }
  fs::path tmp_, out_;
};

using Files = std::set<std::string>;

TEST_F(SailpropFormats, OnlyTheChosenFilesAppear) {
  ASSERT_EQ(run("").exit_code, 0);
  EXPECT_EQ(files(), (Files{"events.csv", "summary.json", "trajectory.csv", "trajectory.oem"}));
  ASSERT_EQ(run("formats = [\"oem\"]\n").exit_code, 0);
  EXPECT_EQ(files(), (Files{"summary.json", "trajectory.oem"}));
  ASSERT_EQ(run("formats = []\n").exit_code, 0);
  EXPECT_EQ(files(), (Files{"summary.json"}));
  ASSERT_EQ(run("formats = [\"events\", \"dependent\"]\n").exit_code, 0);
  EXPECT_EQ(files(), (Files{"dependent.csv", "events.csv", "summary.json"}));
  EXPECT_EQ(json::parse(read_file(out_ / "summary.json")).at("status"), "completed");
}

TEST_F(SailpropFormats, ABadValueIsRefusedBeforeAnythingIsWritten) {
  const Result r = run("formats = [\"csv\", \"oem\", \"event\"]\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "f.toml:20: ");
  EXPECT_CONTAINS(r.err, "\"formats\"[2] = \"event\": must be one of: csv, oem, events, dependent");
  EXPECT_CONTAINS(r.err, "(did you mean \"events\"?)");
  EXPECT_EQ(files(), Files{});
}

// The report as `sailprop run` printed it when it read summary.json back: the same format
// strings over the file's numbers must give the same text.
std::string report_from_summary(const json& j, const fs::path& out) {
  std::string s;
  char buf[512];
  const auto add = [&](int n) { s.append(buf, static_cast<std::size_t>(n)); };
  add(std::snprintf(buf, sizeof buf, "%s: %s\n", j["scenario"].get<std::string>().c_str(),
                    j["status"].get<std::string>().c_str()));
  if (j.contains("message")) add(std::snprintf(buf, sizeof buf, "  %s\n", j["message"].get<std::string>().c_str()));
  add(std::snprintf(buf, sizeof buf, "  altitude change (a - R): %+.3f km, inclination change: %+.5f deg\n",
                    j["altitude_change_km"].get<double>(), j["inclination_change_deg"].get<double>()));
  const auto& mean = j["mean_elements"];
  if (!mean["initial"].is_null() && !mean["final"].is_null()) {
    add(std::snprintf(buf, sizeof buf, "  mean elements (one-period averages, GCRF):\n"));
    add(std::snprintf(buf, sizeof buf, "    %-8s %12s %10s %11s %11s %11s\n", "", "a [km]", "e", "i [deg]",
                      "RAAN [deg]", "argp [deg]"));
    for (const char* which : {"initial", "final"}) {
      const auto& m = mean[which];
      add(std::snprintf(buf, sizeof buf, "    %-8s %12.3f %10.7f %11.5f %11.5f %11.5f\n", which,
                        m["a_km"].get<double>(), m["e"].get<double>(), m["i_deg"].get<double>(),
                        m["raan_deg"].get<double>(), m["argp_deg"].get<double>()));
    }
    add(std::snprintf(buf, sizeof buf, "  mean altitude change: %+.3f km\n",
                      j["mean_altitude_change_km"].get<double>()));
  } else {
    add(std::snprintf(buf, sizeof buf, "  mean elements: none (%s)\n", mean["reason"].get<std::string>().c_str()));
  }
  const auto& ecl = j["eclipses"];
  add(std::snprintf(buf, sizeof buf, "  eclipses: %d penumbra, %d umbra entries; %.1f s in shadow, %.1f s in umbra\n",
                    ecl["penumbra_entries"].get<int>(), ecl["umbra_entries"].get<int>(),
                    ecl["time_in_shadow_s"].get<double>(), ecl["time_in_umbra_s"].get<double>()));
  add(std::snprintf(buf, sizeof buf, "  steps %lld, evaluations %lld, run time %.2f s\n", j["steps"].get<long long>(),
                    j["function_evaluations"].get<long long>(), j["run_time_s"].get<double>()));
  add(std::snprintf(buf, sizeof buf, "  wrote %s\n", (out / "summary.json").string().c_str()));
  return s;
}

TEST_F(SailpropFormats, ThePrintedReportIsTheOneOfTheSummary) {
  for (const std::string output : {"", "formats = []\n"}) {
    const Result r = run(output);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(read_file(out_ / "summary.json"));
    ASSERT_FALSE(j["mean_elements"]["initial"].is_null());
    ASSERT_GT(j["eclipses"]["penumbra_entries"].get<int>(), 0);
    EXPECT_EQ(r.out, report_from_summary(j, out_));
  }
}

}  // namespace
