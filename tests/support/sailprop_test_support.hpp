#pragma once
// What the end-to-end tests of the built `sailprop` (tests/app) share: running it without a shell
// (run_program.hpp), a fresh scratch folder per test, reading a file whole, EXPECT_CONTAINS.
#include <run_program.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef SAILPROP_EXECUTABLE
#error "SAILPROP_EXECUTABLE must name the built sailprop binary"
#endif

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack) << "\nwanted: " << (needle)

namespace sailforce::test {

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty folder <temp>/<prefix>-<pid>-<test name> for the running test.
inline std::filesystem::path fresh_test_folder(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()) + "-" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// `sailprop ARGS`, the built binary, as run_program() runs it.
inline ProgramResult run_sailprop(std::vector<std::string> args, const RunOptions& options = {}) {
  args.insert(args.begin(), SAILPROP_EXECUTABLE);
  return run_program(args, options);
}

}  // namespace sailforce::test
