# A third-party attitude (steering) law built against an installed sailforce, outside the
# sailforce tree:
#
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<sailforce prefix>
#   cmake --build build && ctest --test-dir build
#   SAILFORCE_PLUGIN_PATH=$PWD/build/lib/sailforce/plugins-2 <prefix>/bin/sailprop run scenario/leo-cone-clock.toml
#
# See docs/writing-a-plugin.md in the sailforce sources.
cmake_minimum_required(VERSION 3.25)
project(sailforce_cone_clock VERSION 1.0.0 LANGUAGES CXX
  DESCRIPTION "user.cone-clock: a fixed cone/clock steering law for a solar sail (sailforce plugin)")
# The one function serves force models and attitude laws alike: libsailforce_force_cone_clock.so
# and its tests, as in ../third-party-plugin.
find_package(sailforce 0.1 REQUIRED)
sailforce_add_plugin(cone_clock SOURCES src/cone_clock.cpp src/cone_clock_plugin.cpp TESTS test/test_cone_clock.cpp)
