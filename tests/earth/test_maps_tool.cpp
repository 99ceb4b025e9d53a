// The built `sailforce-maps` tool with hostile inputs and failing outputs
// (docs/hardening.md): FIFOs and devices as inputs must be refused without
// blocking, and a write that fails (the file size limit makes write() fail with
// EFBIG, as a full disk does) must leave an existing good map byte-identical,
// with no temporary left behind.
#include <sailforce/earth/maps.hpp>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#ifndef SAILFORCE_MAPS_EXECUTABLE
#error "SAILFORCE_MAPS_EXECUTABLE must name the built sailforce-maps"
#endif

namespace {
namespace fs = std::filesystem;
using sailforce::earth::EarthMap;

#define EXPECT_CONTAINS(haystack, needle)                          \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
      << "output: " << (haystack) << "\nwanted: " << (needle)

// Pseudo-random digits (an LCG): map data that does not compress to a few
// bytes.
unsigned next_random(unsigned& state) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct ToolRun {
  int exit_code = -1;  // -1: killed by a signal
  int signal = 0;      // SIGALRM: it hung
  std::string output;  // stdout and stderr
};

// Runs sailforce-maps with `args`; stdout and stderr go to `log`. The child
// gets an alarm (so a hang fails the test) and, if file_size_limit > 0,
// RLIMIT_FSIZE with SIGXFSZ ignored.
ToolRun run_tool(const std::vector<std::string>& args, const fs::path& log, rlim_t file_size_limit = 0) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::alarm(30);  // survives exec
    if (file_size_limit) {
      ::signal(SIGXFSZ,
               SIG_IGN);  // inherited by exec: write() then fails with EFBIG
      const rlimit r{file_size_limit, file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &r);
    }
    std::vector<char*> argv{const_cast<char*>(SAILFORCE_MAPS_EXECUTABLE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ToolRun r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.output = slurp(log);
  return r;
}

class MapsTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sailforce-maps-tool-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    log_ = dir_ / "log.txt";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A Basilisk-style albedo CSV, nlat x 2 nlat, with varied values (so its map
  // compresses to tens of KB).
  fs::path basilisk_csv(const std::string& name, int nlat) const {
    const fs::path p = dir_ / name;
    std::ofstream out(p);
    unsigned state = 1;
    for (int i = 0; i < nlat; ++i)
      for (int j = 0; j < 2 * nlat; ++j) out << (next_random(state) % 10000) / 1e4 << (j + 1 < 2 * nlat ? "," : "\n");
    return p;
  }
  // Files in `dir` besides `keep`: a leftover temporary would show here.
  static std::vector<std::string> others(const fs::path& dir, const std::vector<std::string>& keep) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
      if (std::find(keep.begin(), keep.end(), e.path().filename().string()) == keep.end())
        out.push_back(e.path().filename().string());
    return out;
  }

  fs::path dir_, log_;
};

TEST_F(MapsTool, InputsThatAreNotRegularFilesAreRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo.sfmap.gz";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"info", fifo.string()}, "FIFO"},
      {{"info", "/dev/zero"}, "character device"},
      {{"info", dir_.string()}, "directory"},
      {{"convert-basilisk", "--input", fifo.string(), "--output", (dir_ / "o.sfmap.gz").string()}, "FIFO"},
      {{"convert-basilisk", "--input", "/dev/zero", "--output", (dir_ / "o.sfmap.gz").string()}, "character device"},
  };
  for (const auto& [args, reason] : cases) {
    SCOPED_TRACE(args[0] + " " + args[args.size() > 2 ? 2 : 1]);
    const ToolRun r = run_tool(args, log_);
    ASSERT_EQ(r.signal, 0) << "killed by signal " << r.signal << (r.signal == SIGALRM ? " (hung)" : "");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_CONTAINS(r.output, "sailforce-maps: error: ");
    EXPECT_CONTAINS(r.output, reason);
  }
  EXPECT_FALSE(fs::exists(dir_ / "o.sfmap.gz"));
}

TEST_F(MapsTool, ConvertBasiliskThatCannotWriteKeepsTheExistingMap) {
  const fs::path out = dir_ / "albedo.sfmap.gz";
  ToolRun r =
      run_tool({"convert-basilisk", "--input", basilisk_csv("small.csv", 18).string(), "--output", out.string()}, log_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string good = slurp(out);
  // A bigger conversion whose output exceeds the file size limit.
  const fs::path big = basilisk_csv("big.csv", 90);
  r = run_tool({"convert-basilisk", "--input", big.string(), "--output", out.string()}, log_, 4096);
  ASSERT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, out.string());
  EXPECT_CONTAINS(r.output, "File too large");
  EXPECT_TRUE(slurp(out) == good) << "the existing map was changed";
  EXPECT_EQ(others(dir_, {"albedo.sfmap.gz", "small.csv", "big.csv", "log.txt"}), std::vector<std::string>{});
  EXPECT_EQ(EarthMap::load(out.string()).nlat(), 18);
  // Output under a regular file: refused, nothing created.
  r = run_tool({"convert-basilisk", "--input", big.string(), "--output", (big / "x.sfmap.gz").string()}, log_);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "cannot create a temporary");
  // Without the limit the same conversion replaces the map.
  r = run_tool({"convert-basilisk", "--input", big.string(), "--output", out.string()}, log_);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(EarthMap::load(out.string()).nlat(), 90);
}

TEST_F(MapsTool, ConvertCeresThatCannotWriteKeepsBothExistingMaps) {
  // 24 CERES-layout grids: 360 lines (longitudes) of 180 values (latitudes).
  const fs::path in = dir_ / "ceres";
  fs::create_directories(in);
  for (int m = 1; m <= 12; ++m)
    for (const char* stem : {"toa_lw_all_olr_month", "toa_sw_all_reflected_month"}) {
      char name[64];
      std::snprintf(name, sizeof name, "%s%02d.grid", stem, m);
      std::ofstream f(in / name);
      const bool lw = stem[4] == 'l';
      unsigned state = static_cast<unsigned>(m);
      for (int r = 0; r < 360; ++r)
        for (int k = 0; k < 180; ++k)
          f << (lw ? 150 : 20) + (next_random(state) % 8000) / 100.0 << (k + 1 < 180 ? " " : "\n");
    }
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  const std::string olr = fs::path(sailforce::earth::kShippedOlrMap).filename().string();
  const std::string alb = fs::path(sailforce::earth::kShippedAlbedoMap).filename().string();
  std::ofstream(out / olr) << "previous olr map";
  std::ofstream(out / alb) << "previous albedo map";
  const ToolRun r = run_tool({"convert-ceres", "--input", in.string(), "--output", out.string()}, log_, 64 << 10);
  ASSERT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_CONTAINS(r.output, "File too large");
  EXPECT_EQ(slurp(out / olr), "previous olr map");
  EXPECT_EQ(slurp(out / alb), "previous albedo map");
  EXPECT_EQ(others(out, {olr, alb}), std::vector<std::string>{});
}

}  // namespace
