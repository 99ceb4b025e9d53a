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

# Provides sailforce::plugin_api, SAILFORCE_FORCE_PLUGIN_ABI and sailforce_add_force_plugin().
find_package(sailforce 0.1 REQUIRED)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(CONE_CLOCK_BUILD_TESTS "Build the GoogleTest suite" ON)

# The law in a static library of its own, so the tests can construct and evaluate it directly.
# PIC and hidden visibility: it is linked into the plugin module, which must export only its
# descriptor.
add_library(cone_clock_law STATIC src/cone_clock.cpp)
target_include_directories(cone_clock_law PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(cone_clock_law PUBLIC sailforce::plugin_api)
target_compile_options(cone_clock_law PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(cone_clock_law PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# libsailforce_force_cone_clock.so in <build>/lib/sailforce/plugins-<abi>/ (the one function
# serves force models and attitude laws alike), installed into <prefix>/lib/sailforce/plugins-<abi>/.
sailforce_add_force_plugin(cone_clock SOURCES src/cone_clock_plugin.cpp)
target_link_libraries(cone_clock PRIVATE cone_clock_law)
target_compile_definitions(cone_clock PRIVATE CONE_CLOCK_VERSION="${PROJECT_VERSION}")
target_compile_options(cone_clock PRIVATE -Wall -Wextra -Wpedantic)

if(CONE_CLOCK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_cone_clock test/test_cone_clock.cpp)
  target_link_libraries(test_cone_clock PRIVATE cone_clock_law GTest::gtest GTest::gtest_main)
  target_compile_options(test_cone_clock PRIVATE -Wall -Wextra -Wpedantic)
  gtest_discover_tests(test_cone_clock DISCOVERY_TIMEOUT 60)
endif()
