#pragma once
// Files in tests: a fresh scratch folder per test and a file read back whole (shared by the
// end-to-end, run and output tests through sailprop_test_support.hpp and run_test_support.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sailforce::test {

/// The whole text of a file ("" when it cannot be read: the caller's expectations then fail).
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

}  // namespace sailforce::test
