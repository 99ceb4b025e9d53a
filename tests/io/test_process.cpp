// core/io process: programs run from an argument vector, never through a shell.
#include <sailforce/io/process.hpp>

#include <fcntl.h>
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

TEST(IoProcess, SpawnGivesTheStreamsAndEnvironmentAsked) {
  const fs::path d = fs::temp_directory_path() / ("sailforce_proc3_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const fs::path out = d / "out.txt", err = d / "err.txt";
  std::ofstream(d / "in.txt") << "from stdin\n";
  const int in_fd = ::open((d / "in.txt").c_str(), O_RDONLY | O_CLOEXEC);
  const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ASSERT_TRUE(in_fd >= 0 && out_fd >= 0 && err_fd >= 0);
  // sh only as the program under test: its script is one fixed argument, the values come in
  // through the environment and standard input.
  const auto pid =
      spawn_program({"sh", "-c", "read line; echo \"$line $SAILFORCE_TEST_VALUE\"; echo oops >&2; exit 3"},
                    {.cwd = d,
                     .stdin_fd = in_fd,
                     .stdout_fd = out_fd,
                     .stderr_fd = err_fd,
                     .env = std::vector<std::string>{"SAILFORCE_TEST_VALUE=from env", "PATH=/usr/bin:/bin"}});
  for (const int fd : {in_fd, out_fd, err_fd}) ::close(fd);
  ASSERT_TRUE(pid);
  EXPECT_EQ(wait_program(*pid), 3);
  std::string line;
  std::getline(std::ifstream(out), line);
  EXPECT_EQ(line, "from stdin from env");
  std::getline(std::ifstream(err), line);
  EXPECT_EQ(line, "oops");
  EXPECT_FALSE(spawn_program({"no-such-program-sailforce"}, {}));
  EXPECT_FALSE(spawn_program({}, {}));
  fs::remove_all(d);
}
