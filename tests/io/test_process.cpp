// core/io process: programs run from an argument vector, never through a shell.
#include <sailforce/io/process.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace sailforce::io;

TEST(IoProcess, FindsProgramsOnPath) {
  EXPECT_TRUE(find_program("sh"));
  EXPECT_FALSE(find_program("no-such-program-sailforce"));
  EXPECT_FALSE(find_program(""));
}

TEST(IoProcess, ArgumentsAreNeverInterpretedByAShell) {
  const fs::path d = fs::temp_directory_path() / ("sailforce_proc_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  // Each hostile string is one argument of `echo`: nothing is executed, nothing
  // is created.
  const std::string hostile = "x'; touch PWNED; echo '";
  EXPECT_EQ(run_program({"echo", hostile, "$(touch PWNED2)", "`touch PWNED3`"}, d, d / "log.txt"), 0);
  EXPECT_FALSE(fs::exists(d / "PWNED"));
  EXPECT_FALSE(fs::exists(d / "PWNED2"));
  EXPECT_FALSE(fs::exists(d / "PWNED3"));
  std::ifstream in(d / "log.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, hostile + " $(touch PWNED2) `touch PWNED3`");
}

TEST(IoProcess, RunsInTheGivenFolderAndReportsStatus) {
  const fs::path d = fs::temp_directory_path() / ("sailforce_proc2_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  EXPECT_EQ(run_program({"pwd"}, d, d / "log.txt"), 0);
  std::ifstream in(d / "log.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(fs::canonical(line), fs::canonical(d));
  EXPECT_EQ(run_program({"false"}, d, d / "log.txt"), 1);
  EXPECT_EQ(run_program({"no-such-program-sailforce"}, d, d / "log.txt"), 127);
}
