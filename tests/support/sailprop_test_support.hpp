#pragma once
// What the end-to-end tests of the built `sailprop` (tests/app) share: running it without a shell
// (run_program.hpp), a fresh scratch folder per test, reading a file whole, EXPECT_CONTAINS.
#include <run_program.hpp>
#include <test_files.hpp>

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

/// `sailprop ARGS`, the built binary, as run_program() runs it.
inline ProgramResult run_sailprop(std::vector<std::string> args, const RunOptions& options = {}) {
  args.insert(args.begin(), SAILPROP_EXECUTABLE);
  return run_program(args, options);
}

}  // namespace sailforce::test
