// `sailprop plot RESULTS_DIR` and `[output] plots = true`, end to end through the built binary:
// SVG and PNG written and well-formed, shadow intervals from events.csv, a folder without
// trajectory.csv, malformed CSVs named by file and line, a hostile folder name that must not be
// run as a command, and gnuplot missing from PATH.
#include <gtest/gtest.h>

#include <sailprop_test_support.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

using Result = sailforce::test::ProgramResult;

bool have_gnuplot() { return sailforce::test::run_program({"gnuplot", "--version"}).exit_code == 0; }

class SailpropPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fresh_test_folder("sailprop-plot");
    fs::create_directories(tmp_ / "work");
  }
  void TearDown() override { fs::remove_all(tmp_); }

  // sailprop ARGS in tmp/work, without a shell (the folder names here are hostile on purpose).
  // path_override: the child's PATH (to hide gnuplot).
  Result sailprop(const std::vector<std::string>& args, const char* path_override = nullptr) {
    sailforce::test::RunOptions options{.cwd = tmp_ / "work"};
    if (path_override) options.env = {{"PATH", path_override}};
    return run_sailprop(args, options);
  }

  fs::path write_scenario(const std::string& output) {
    const fs::path p = tmp_ / "s.toml";
    std::ofstream(p) << "name = \"plotted\"\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
                     << "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.001\ninclination_deg = 51.6\n"
                     << "raan_deg = 30.0\n[spacecraft]\nname = \"sail\"\ncharacteristic_acceleration_mm_s2 = 0.045\n"
                     << "[attitude]\nlaw = \"sun-pointing\"\n[[forces]]\nmodel = \"gravity\"\n"
                     << "[[forces]]\nmodel = \"srp.optical\"\n"
                     << "[propagation]\nduration_days = 0.1\noutput_step_s = 60.0\n"
                     << output;
    return p;
  }

  // A run with dependent.csv and an events.csv as the events writer lays it out.
  fs::path results(const std::string& name = "out") {
    const fs::path out = tmp_ / name;
    const Result r =
        sailprop({"run", write_scenario("[output]\ndependent = true\n").string(), "--output", out.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ofstream(out / "events.csv") << "epoch_utc,t_s,event\n"
                                      << "2023-01-15T00:20:00.000,1200.000,penumbra_entry\n"
                                      << "2023-01-15T00:20:08.000,1208.000,umbra_entry\n"
                                      << "2023-01-15T00:55:00.000,3300.000,umbra_exit\n"
                                      << "2023-01-15T00:55:08.000,3308.000,penumbra_exit\n";
    return out;
  }

  static void expect_plots(const fs::path& dir, bool accelerations = true) {
    for (const std::string stem : {"run_elements", "run_accelerations"}) {
      if (stem == "run_accelerations" && !accelerations) continue;
      const std::string svg = read_file(dir / (stem + ".svg")), png = read_file(dir / (stem + ".png"));
      ASSERT_GT(svg.size(), 1000u) << stem;
      ASSERT_GT(png.size(), 1000u) << stem;
      EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0) << svg.substr(0, 80);
      EXPECT_CONTAINS(svg, "</svg>");
      EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    }
  }

  static std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().filename().string());
    return out;
  }

  fs::path tmp_;
};

TEST_F(SailpropPlot, PlotsARunFolder) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path out = results();
  const Result r = sailprop({"plot", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "run_elements.svg");
  expect_plots(out);
  // The legend names each model; the elements panels are labelled; the shadow is drawn (the
  // rectangles are the only filled areas of the elements plot).
  const std::string acc = read_file(out / "run_accelerations.svg");
  EXPECT_CONTAINS(acc, "srp.optical");
  EXPECT_CONTAINS(acc, "gravity");
  EXPECT_CONTAINS(read_file(out / "run_elements.svg"), "a - R (km)");
  EXPECT_CONTAINS(read_file(out / "plot.gp"), "set object 2 rect");
}

TEST_F(SailpropPlot, WithoutDependentOrEventsOnlyTheElements) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path out = tmp_ / "out";
  ASSERT_EQ(sailprop({"run", write_scenario("").string(), "--output", out.string()}).exit_code, 0);
  // Every run writes events.csv; a results folder without it (an older run) plots unshaded.
  ASSERT_TRUE(fs::remove(out / "events.csv"));
  const Result r = sailprop({"plot", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_plots(out, false);
  EXPECT_FALSE(fs::exists(out / "run_accelerations.svg"));
  EXPECT_EQ(read_file(out / "plot.gp").find("set object"), std::string::npos);
}

TEST_F(SailpropPlot, PlotsAtTheEndOfARunWhenAsked) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path out = tmp_ / "out";
  const Result r = sailprop(
      {"run", write_scenario("[output]\ndependent = true\nplots = true\n").string(), "--output", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_plots(out);
  // A later run without plots removes them (no stale plot beside a new trajectory).
  ASSERT_EQ(sailprop({"run", write_scenario("").string(), "--output", out.string()}).exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "run_elements.svg"));
  EXPECT_FALSE(fs::exists(out / "dependent.csv"));
}

TEST_F(SailpropPlot, FolderWithoutTrajectoryIsAClearError) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  fs::create_directories(tmp_ / "empty");
  const Result r = sailprop({"plot", (tmp_ / "empty").string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_CONTAINS(r.err, "no trajectory.csv");
  const Result missing = sailprop({"plot", (tmp_ / "nowhere").string()});
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_CONTAINS(missing.err, "not a folder");
}

TEST_F(SailpropPlot, MalformedCsvNamesFileAndLine) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path out = results();
  const std::string good = read_file(out / "trajectory.csv");
  const std::size_t second = good.find('\n', good.find('\n') + 1) + 1;  // start of line 3
  std::ofstream(out / "trajectory.csv") << good.substr(0, second) << "1,2,3\n";
  Result r = sailprop({"plot", out.string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_CONTAINS(r.err, "trajectory.csv:3: 3 fields");
  // A field that is no number (here gnuplot code) is refused, not passed on.
  std::string line = good.substr(good.find('\n') + 1);
  line = line.substr(0, line.find('\n'));
  // epoch_utc kept, t_s replaced by gnuplot code, the other fields kept.
  const std::string row =
      line.substr(0, line.find(',')) + ",\"; system('touch PWNED') #" + line.substr(line.find(',', line.find(',') + 1));
  std::ofstream(out / "trajectory.csv") << good.substr(0, good.find('\n') + 1) << row << "\n";
  r = sailprop({"plot", out.string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_CONTAINS(r.err, "trajectory.csv:2: t_s:");
  EXPECT_CONTAINS(r.err, "is not a finite number");
  // An unknown event.
  std::ofstream(out / "trajectory.csv") << good;
  std::ofstream(out / "events.csv") << "epoch_utc,t_s,event\nx,10.0,eclipse_maybe\n";
  r = sailprop({"plot", out.string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_CONTAINS(r.err, "events.csv:2: event: unknown \"eclipse_maybe\"");
  for (const auto& f : listing(tmp_)) EXPECT_NE(f, "PWNED");
}

TEST_F(SailpropPlot, HostileFolderNameRunsNothing) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed";
  const fs::path plain = results();
  const std::string name = "it's \"$(touch PWNED1)\" `touch PWNED2`; touch PWNED3 ' system(\"touch PWNED4\")";
  const fs::path hostile = tmp_ / name;
  fs::rename(plain, hostile);
  const Result r = sailprop({"plot", hostile.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_plots(hostile);
  for (const auto& f : listing(tmp_))
    for (const std::string p : {"PWNED1", "PWNED2", "PWNED3", "PWNED4"}) EXPECT_NE(f, p);
  EXPECT_FALSE(fs::exists(fs::current_path() / "PWNED1"));
}

TEST_F(SailpropPlot, MissingGnuplotIsNamed) {
  const fs::path out = results();
  fs::create_directories(tmp_ / "emptybin");
  const Result r = sailprop({"plot", out.string()}, (tmp_ / "emptybin").c_str());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_CONTAINS(r.err, "gnuplot not found on PATH");
  // With plots = true the run refuses before propagating, and writes nothing.
  const fs::path out2 = tmp_ / "out2";
  const Result run = sailprop({"run", write_scenario("[output]\nplots = true\n").string(), "--output", out2.string()},
                              (tmp_ / "emptybin").c_str());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_CONTAINS(run.err, "gnuplot not found on PATH");
  EXPECT_FALSE(fs::exists(out2 / "summary.json"));
}

}  // namespace
