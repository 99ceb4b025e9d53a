#pragma once
// Shared by the host's propagation tests (test_two_body.cpp, test_j2.cpp): the names they use and
// the few constants they need, written here rather than taken from sailforce/constants.hpp, so
// that the tests do not check the code against its own numbers.
#include <sailforce/config.hpp>
#include <sailforce/host/propagator.hpp>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built gravity plugin"
#endif

namespace sailforce::test {

using sailforce::ConfigNode;
using sailforce::ConfigView;
using sailforce::host::State;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;
// GGM03S μ (model.md §1); the tests write it into the model's settings (mu_km3_s2), so they do
// not rely on the plugin's default.
inline constexpr double kMu_m3ps2 = 398600.4415e9;
inline constexpr double kDay_s = 86400.0;

}  // namespace sailforce::test
