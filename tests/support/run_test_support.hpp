#pragma once
// Shared by the tests that run scenarios through run_scenario with the test.along_track plugin
// (tests/host/test_dependent.cpp, test_streamed_outputs.cpp): the built plugins' paths, which
// the build passes in; test_files.hpp's scratch folders and file reading.
#include <test_files.hpp>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built plugins"
#endif
#ifndef SAILFORCE_ALONG_TRACK_PLUGIN
#error "SAILFORCE_ALONG_TRACK_PLUGIN must name the built test_along_track plugin"
#endif
