// The sweep: Eq. 32 against hand values, the shipped quick sweep end to end, and a sweep killed
// mid-run then resumed giving the same result set as an uninterrupted one.
#include <sailforce/host/sweep.hpp>

#include "sweep_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

using sailforce::host::relative_error;
using namespace sailforce::test;

namespace {

// A small sweep on the paper's base scenario: analytic models only, one day, so it runs in seconds.
fs::path write_small_sweep(const fs::path& dir) {
  const fs::path f = dir / "small.toml";
  std::ofstream out(f);
  out << "name = \"small\"\n"
      << "base_scenario = \"" << SAILFORCE_SOURCE_DIR << "/share/scenarios/acs3-paper-base.toml\"\n"
      << "reference = \"optical\"\n"
      << "[grid]\nltan_h = [0.0, 6.0, 12.0]\nstart_utc = [\"2023-01-15T00:00:00\", \"2023-07-15T00:00:00\"]\n"
      << "laws = [\"orbit-raising\", \"inclination-change\"]\n"
      << "[models.optical]\nmodel = \"prp.spherical.optical\"\n"
      << "[models.ideal]\nmodel = \"prp.spherical.ideal\"\n"
      << "[models.none]\n"
      << "[propagation]\nduration_days = 0.5\nrel_tol = 1e-10\n";
  return f;
}

}  // namespace

TEST(RelativeError, MatchesHandComputedValues) {
  // Eq. 32: reference 720 km, model 719 km, start 715 km → |720 − 719| / (720 − 715) = 0.2.
  EXPECT_DOUBLE_EQ(relative_error(720.0, 719.0, 715.0), 0.2);
  // Overestimating by the same amount gives the same error.
  EXPECT_DOUBLE_EQ(relative_error(720.0, 721.0, 715.0), 0.2);
  // Inclination law: 98.249 → 98.349 deg reference, model 98.339: 0.010 / 0.100 = 0.1.
  EXPECT_NEAR(relative_error(98.349, 98.339, 98.249), 0.1, 1e-12);
  // The reference against itself.
  EXPECT_EQ(relative_error(98.349, 98.349, 98.249), 0.0);
  // A reference that did not move has no defined relative error.
  EXPECT_TRUE(std::isnan(relative_error(715.0, 716.0, 715.0)));
}

TEST(Sweep, MetricFollowsTheLaw) {
  EXPECT_EQ(sailforce::host::metric_for_law("orbit-raising"), "altitude");
  EXPECT_EQ(sailforce::host::metric_for_law("inclination-change"), "inclination");
}

TEST(Sweep, KilledSweepResumesToTheUninterruptedResultWithoutDuplicates) {
  const fs::path dir = fresh_dir("resume");
  const fs::path spec = write_small_sweep(dir);
  const std::string exe = SAILPROP_EXE;
  // Uninterrupted reference run.
  const fs::path log = dir / "log.txt";
  ASSERT_EQ(run({exe, "--log-level", "warn", "sweep", spec.string(), "-j", "2", "-o", (dir / "full").string()}, log), 0)
      << read_text(log);
  const auto full = read_csv(dir / "full" / "cases.csv");
  ASSERT_EQ(full.size(), 3u * 2u * 2u * 3u);

  // Run again and kill it hard once a few cases are on disk.
  const fs::path out = dir / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (dir / "killed.log").string();
    ::freopen(log.c_str(), "w", stdout);
    ::freopen(log.c_str(), "a", stderr);
    ::execl(exe.c_str(), exe.c_str(), "--log-level", "warn", "sweep", spec.c_str(), "-j", "2", "-o", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_lines(out / "cases.jsonl") < 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t before = count_lines(out / "cases.jsonl");
  ASSERT_GE(before, 5u);
  ASSERT_LT(before, full.size()) << "the sweep finished before it could be killed";
  EXPECT_FALSE(fs::exists(out / "cases.csv"));  // no report claims a complete sweep

  // Without --resume the directory is refused; with it the sweep completes.
  EXPECT_NE(run({exe, "--log-level", "warn", "sweep", spec.string(), "-o", out.string()}, log), 0);
  ASSERT_EQ(run({exe, "--log-level", "warn", "sweep", spec.string(), "-j", "2", "--resume", "-o", out.string()}, log),
            0)
      << read_text(log);
  // No duplicates in the durable log, and the same result set as the uninterrupted run.
  std::set<std::string> ids;
  std::ifstream in(out / "cases.jsonl");
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) {
      EXPECT_TRUE(ids.insert(nlohmann::json::parse(line)["id"].get<std::string>()).second) << line;
    }
  EXPECT_EQ(ids.size(), full.size());
  auto resumed = read_csv(out / "cases.csv");
  ASSERT_EQ(resumed.size(), full.size());
  for (std::size_t i = 0; i < full.size(); ++i) {
    EXPECT_EQ(resumed[i].at("case_id"), full[i].at("case_id"));
    EXPECT_EQ(resumed[i].at("final_altitude_km"), full[i].at("final_altitude_km")) << full[i].at("case_id");
    EXPECT_EQ(resumed[i].at("final_inclination_deg"), full[i].at("final_inclination_deg")) << full[i].at("case_id");
  }
  fs::remove_all(dir);
}

TEST(Sweep, QuickSweepEndToEnd) {
  const fs::path dir = fresh_dir("quick");
  ASSERT_EQ(run({SAILPROP_EXE, "--log-level", "warn", "sweep",
                 std::string(SAILFORCE_SOURCE_DIR) + "/share/sweeps/quick.toml", "-o", dir.string()},
                dir / "log.txt"),
            0)
      << read_text(dir / "log.txt");
  for (const char* f : {"cases.csv", "errors.csv", "summary.json", "fig3.gp"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto cases = read_csv(dir / "cases.csv");
  EXPECT_EQ(cases.size(), 4u * 1u * 2u * 4u);
  for (const auto& c : cases) EXPECT_EQ(c.at("status"), "completed") << c.at("case_id");
  const auto errors = read_csv(dir / "errors.csv");
  EXPECT_EQ(errors.size(), cases.size());  // every case has a reference with the same LTAN, date, law
  std::map<std::string, double> eps;       // "law|model|ltan" → ε_rel
  for (const auto& e : errors) {
    const double v = std::stod(e.at("eps_rel"));
    EXPECT_TRUE(std::isfinite(v)) << e.at("law") << " " << e.at("model");
    EXPECT_GE(v, 0.0);
    if (e.at("model") == "gridded") {
      EXPECT_EQ(v, 0.0);  // the reference against itself
    }
    eps[e.at("law") + "|" + e.at("model") + "|" + e.at("ltan_h")] = v;
  }
  // The paper's headline: neglecting PRP is worse than the optical model (orbit raising, noon).
  EXPECT_GT(eps.at("orbit-raising|none|12"), eps.at("orbit-raising|optical|12"));
  nlohmann::json summary;
  std::ifstream(dir / "summary.json") >> summary;
  EXPECT_EQ(summary["cases_done"].get<int>(), 32);
  EXPECT_EQ(summary["cases_completed"].get<int>(), 32);
  EXPECT_EQ(summary["cases_failed"].get<int>(), 0);
  EXPECT_EQ(summary["cases_missing"].get<int>(), 0);
  EXPECT_EQ(summary["reference_model"], "gridded");
  fs::remove_all(dir);
}
