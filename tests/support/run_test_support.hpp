#pragma once
// Shared by the tests that run scenarios through run_scenario with the test.along_track plugin
// (tests/host/test_dependent.cpp, test_streamed_outputs.cpp): the built plugins' paths, which
// the build passes in, and a run's file read back whole.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built plugins"
#endif
#ifndef SAILFORCE_ALONG_TRACK_PLUGIN
#error "SAILFORCE_ALONG_TRACK_PLUGIN must name the built test_along_track plugin"
#endif

namespace sailforce::test {

/// The whole text of a file ("" when it cannot be read: the caller's expectations then fail).
inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sailforce::test
