// The run's files as they reach the disk: written in pieces while the run goes on (the writers'
// pending text, io::AtomicFile), with the OEM header's end-only fields fixed in place at the end.
// Each file must be, byte for byte, what its writer makes of the finished result in memory
// (replay()), for runs whose files span many pieces, a run that ends early, and a folder holding
// the temporaries of a killed run.
#include <sailforce/host/outputs.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>

#include <sailforce/io/files.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>
#include <run_test_support.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <vector>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using namespace sailforce;

using test::read_file;

class StreamedOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = test::fresh_test_folder("sailforce-streamed");
    reg_.load(host::SearchPath{{fs::path(SAILFORCE_ALONG_TRACK_PLUGIN)}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  void TearDown() override { fs::remove_all(tmp_); }

  // Point-mass gravity and a constant along-track push; `orbit` and `extra` vary.
  host::Scenario scenario(const std::string& orbit, const std::string& extra) {
    std::ostringstream s;
    s << "name = \"streamed\"\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
      << "[orbit]\n"
      << orbit << "inclination_deg = 51.6\nraan_deg = 30.0\narg_perigee_deg = 10.0\ntrue_anomaly_deg = 20.0\n"
      << "[spacecraft]\nname = \"t\"\ncharacteristic_acceleration_mm_s2 = 0.045\n"
      << "[attitude]\nlaw = \"sun-pointing\"\n"
      << "[[forces]]\nmodel = \"gravity\"\nmu_km3_s2 = 398600.4415\n"
      << "[[forces]]\nmodel = \"test.along_track\"\na_mps2 = 2e-4\n"
      << extra;
    const fs::path p = tmp_ / "streamed.toml";
    std::ofstream(p) << s.str();
    return host::load_scenario(p);
  }

  host::RunResult run(const host::Scenario& sc, const fs::path& out, host::RunOptions opt = {}) {
    models_ = host::compose(sc, reg_, nullptr, {});
    return host::run_scenario(sc, models_, out, opt);  // by default keeps the trajectory
  }

  // Every file of the run against its writer fed the result in memory.
  void expect_files_are_their_replay(const host::Scenario& sc, const host::RunResult& r, const fs::path& out) {
    std::size_t files = 0;
    for (const auto& w : host::make_writers(sc.output)) {
      const std::string name(w->file_name());
      const std::string on_disk = read_file(out / name);
      const std::string replayed = host::replay(r, *w);
      EXPECT_EQ(on_disk.size(), replayed.size()) << name;
      EXPECT_TRUE(on_disk == replayed) << name << " differs from its replay";
      ++files;
    }
    // The files and nothing else: no temporary left beside them.
    EXPECT_EQ(static_cast<std::size_t>(std::distance(fs::directory_iterator(out), fs::directory_iterator())), files);
  }

  fs::path tmp_;
  host::PluginRegistry reg_;
  host::ComposedModels models_;
};

constexpr const char* kCircular = "semi_major_axis_km = 7000.0\neccentricity = 0.001\n";

// Two days at 10 s: ≈ 4 MB of trajectory.csv, dozens of pieces; the dependent rows too.
TEST_F(StreamedOutputs, FilesOfManyPiecesAreTheirReplayByteForByte) {
  const host::Scenario sc = scenario(kCircular,
                                     "[propagation]\nduration_days = 2.0\noutput_step_s = 10.0\n"
                                     "[output]\nformats = [\"csv\", \"oem\", \"events\", \"dependent\"]\n");
  const fs::path out = tmp_ / "out";
  const host::RunResult r = run(sc, out);
  ASSERT_TRUE(r.completed()) << r.message;
  EXPECT_GT(fs::file_size(out / "trajectory.csv"), 20u * 64u * 1024u);
  expect_files_are_their_replay(sc, r, out);
  // The OEM header's end-only fields as the end knows them.
  const std::string oem = read_file(out / "trajectory.oem");
  EXPECT_NE(oem.find("CREATION_DATE = " + r.info.created_utc + "\n"), std::string::npos);
  EXPECT_NE(oem.find("STOP_TIME = 2023-01-17T00:00:00.000Z\n"), std::string::npos) << oem.substr(0, 600);
  EXPECT_NE(oem.find("INTERPOLATION_DEGREE = 5\n"), std::string::npos);
}

// A run that ends early (impact at the first perigee below 500 km): STOP_TIME is the end's epoch,
// not the planned one, although the header went to disk before the run began.
TEST_F(StreamedOutputs, AnEarlyEndFixesTheOemStopTimeInPlace) {
  const host::Scenario sc =
      scenario("semi_major_axis_km = 7200.0\neccentricity = 0.08\n",
               "[propagation]\nduration_days = 3.0\noutput_step_s = 5.0\nmin_altitude_km = 500.0\n");
  const fs::path out = tmp_ / "out";
  const host::RunResult r = run(sc, out);
  ASSERT_EQ(r.status, host::RunStatus::kImpact) << r.message;
  ASSERT_LT(r.t_end_s, 86400.0);
  expect_files_are_their_replay(sc, r, out);
  const std::string oem = read_file(out / "trajectory.oem");
  EXPECT_EQ(oem.find("STOP_TIME = 2023-01-18"), std::string::npos);
  EXPECT_NE(oem.find("STOP_TIME = 2023-01-15T"), std::string::npos);
}

// A run stopped between two output instants (here: interrupted after 700 samples): the OEM's
// STOP_TIME is its last data line's epoch, not the integrator's time past it.
TEST_F(StreamedOutputs, AnInterruptedRunsOemStopsAtItsLastDataLine) {
  const host::Scenario sc = scenario(kCircular, "[propagation]\nduration_days = 1.0\noutput_step_s = 60.0\n");
  const fs::path out = tmp_ / "out";
  std::atomic<bool> stop{false};
  long samples = 0;
  host::RunOptions opt;
  opt.stop = &stop;
  opt.on_output = [&](double, const host::State&) {
    if (++samples == 700) stop = true;
  };
  const host::RunResult r = run(sc, out, opt);
  ASSERT_EQ(r.status, host::RunStatus::kInterrupted) << r.message;
  expect_files_are_their_replay(sc, r, out);
  const std::string oem = read_file(out / "trajectory.oem");
  const std::size_t last_line = oem.rfind('\n', oem.size() - 2) + 1;
  const std::string last_epoch = oem.substr(last_line, oem.find(' ', last_line) - last_line);
  EXPECT_NE(oem.find("STOP_TIME = " + last_epoch + "\n"), std::string::npos) << last_epoch;
  EXPECT_EQ(last_epoch.size(), 24u) << last_epoch;  // "2023-01-15T11:39:00.000Z"
}

// A run killed before its end leaves its temporaries (`.trajectory.csv.sailforce-XXXXXX`); the
// next run in the folder removes them with the earlier files, and leaves what is not its own (a
// user's `.trajectory.csv.backup` included).
TEST_F(StreamedOutputs, ARunRemovesTheTemporariesOfAKilledOne) {
  const fs::path out = tmp_ / "out";
  fs::create_directories(out);
  const std::vector<std::string> left = {".trajectory.csv.sailforce-Ab12Cd", ".trajectory.oem.sailforce-x0x0x0",
                                         ".summary.json.sailforce-ZZZZZZ", ".dependent.csv.sailforce-q1w2e3",
                                         ".plot.gp.sailforce-000000"};
  for (const std::string& f : left) std::ofstream(out / f) << "left by a killed run";
  const std::vector<std::string> mine = {"notes.txt", ".trajectory.csv.backup", ".summary.json.sailforce-1"};
  for (const std::string& f : mine) std::ofstream(out / f) << "mine";
  const host::Scenario sc = scenario(kCircular, "[propagation]\nduration_days = 0.05\noutput_step_s = 60.0\n");
  const host::RunResult r = run(sc, out);
  ASSERT_TRUE(r.completed()) << r.message;
  for (const std::string& f : left) EXPECT_FALSE(fs::exists(fs::symlink_status(out / f))) << f;
  for (const std::string& f : mine) {
    EXPECT_EQ(read_file(out / f), "mine") << f;
    fs::remove(out / f);
  }
  expect_files_are_their_replay(sc, r, out);
}

// The text reaches the disk while the run goes on, not at its end: from the output callback the
// trajectory's temporary is seen to grow, and a run that keeps nothing in memory (sailprop run's
// options) still writes every row.
TEST_F(StreamedOutputs, TheTextGoesToTheTemporaryDuringTheRun) {
  const host::Scenario sc = scenario(kCircular,
                                     "[propagation]\nduration_days = 1.0\noutput_step_s = 10.0\n"
                                     "[output]\nformats = [\"csv\", \"dependent\"]\n");
  const fs::path out = tmp_ / "out";
  std::uintmax_t largest_seen = 0;
  long samples = 0;
  host::RunOptions opt;
  opt.keep_trajectory = false;
  opt.on_output = [&](double, const host::State&) {
    if (++samples % 500 != 0) return;
    for (const auto& e : fs::directory_iterator(out))
      if (e.path().filename().string().rfind(".trajectory.csv.sailforce-", 0) == 0)
        largest_seen = std::max(largest_seen, e.file_size());
  };
  const host::RunResult r = run(sc, out, opt);
  ASSERT_TRUE(r.completed()) << r.message;
  const std::uintmax_t final_size = fs::file_size(out / "trajectory.csv");
  EXPECT_GT(largest_seen, final_size / 2) << "the temporary stayed small until the end";
  EXPECT_TRUE(r.trajectory.empty());
  EXPECT_TRUE(r.dependent.rows.empty());
  // Every sample and every dependent row in the files, the lock file gone with the lock.
  for (const char* f : {"trajectory.csv", "dependent.csv"}) {
    const std::string text = read_file(out / f);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 8641) << f;  // the header, t = 0 … 1 day
  }
  EXPECT_FALSE(fs::exists(out / ".lock"));
}

// A folder a run is writing into is its own: a second run there (here: its lock held) fails at
// once, naming the folder, and touches nothing of it.
TEST_F(StreamedOutputs, ASecondRunIntoABusyFolderFailsAtOnce) {
  const fs::path out = tmp_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "trajectory.csv") << "the first run's";
  const host::Scenario sc = scenario(kCircular, "[propagation]\nduration_days = 0.05\noutput_step_s = 60.0\n");
  std::string message;
  {
    const io::DirLock busy(out);
    try {
      (void)run(sc, out);
    } catch (const io::FileError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("in use by another run or sweep"), std::string::npos) << message;
  EXPECT_NE(message.find(out.string()), std::string::npos) << message;
  EXPECT_EQ(read_file(out / "trajectory.csv"), "the first run's");
  fs::remove(out / ".lock");               // left by the test's own lock, which does not remove it
  const host::RunResult r = run(sc, out);  // free again
  EXPECT_TRUE(r.completed()) << r.message;
  EXPECT_FALSE(fs::exists(out / ".lock"));
}

// A file that cannot be written mid-run (here: a file-size limit, as a full disk would): the run
// stops there, run_scenario reports the file and the reason, and the folder holds none of the
// run's files and no temporary.
TEST_F(StreamedOutputs, AWriteFailureMidRunNamesTheFileAndLeavesNoTemporary) {
  const host::Scenario sc = scenario(kCircular, "[propagation]\nduration_days = 2.0\noutput_step_s = 10.0\n");
  const fs::path out = tmp_ / "out";
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG
  rlimit small = old;
  small.rlim_cur = 512 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  long samples = 0;
  host::RunOptions opt;
  opt.on_output = [&](double, const host::State&) { ++samples; };
  try {
    (void)run(sc, out, opt);
  } catch (const io::FileError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(message.find("trajectory."), std::string::npos) << message;
  EXPECT_NE(message.find("write failed"), std::string::npos) << message;
  // None of the run's files (events.csv, first in order, fits the limit but is not put in place).
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 0);
  EXPECT_LT(samples, 17281 / 4) << "the run went on past the failed write";  // ≈ 2 200 rows fill 512 KiB
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary left: " << e.path();
}

}  // namespace
