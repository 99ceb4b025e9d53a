# A third-party force plugin built against an installed sailforce, outside the sailforce tree:
#
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<sailforce prefix>
#   cmake --build build && ctest --test-dir build
#   SAILFORCE_PLUGIN_PATH=$PWD/build/lib/sailforce/plugins-2 <prefix>/bin/sailprop run scenario/leo-thrust.toml
#
# See docs/writing-a-plugin.md in the sailforce sources.
cmake_minimum_required(VERSION 3.25)
project(sailforce_solar_electric VERSION 1.0.0 LANGUAGES CXX
  DESCRIPTION "thrust.solar-electric: a solar-electric thruster off in the Earth's shadow (sailforce plugin)")

# Provides sailforce::plugin_api, SAILFORCE_FORCE_PLUGIN_ABI and sailforce_add_force_plugin().
find_package(sailforce 0.1 REQUIRED)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(SOLAR_ELECTRIC_BUILD_TESTS "Build the GoogleTest suite" ON)

# The model in a static library of its own, so the tests can construct and evaluate it directly.
# PIC and hidden visibility: it is linked into the plugin module, which must export only its
# descriptor.
add_library(solar_electric_model STATIC src/solar_electric.cpp)
target_include_directories(solar_electric_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(solar_electric_model PUBLIC sailforce::plugin_api)
target_compile_options(solar_electric_model PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(solar_electric_model PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# libsailforce_force_solar_electric.so in <build>/lib/sailforce/plugins-<abi>/, installed into
# <prefix>/lib/sailforce/plugins-<abi>/.
sailforce_add_force_plugin(solar_electric SOURCES src/solar_electric_plugin.cpp)
target_link_libraries(solar_electric PRIVATE solar_electric_model)
target_compile_definitions(solar_electric PRIVATE SAILFORCE_PLUGIN_VERSION="${PROJECT_VERSION}")
target_compile_options(solar_electric PRIVATE -Wall -Wextra -Wpedantic)

if(SOLAR_ELECTRIC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_solar_electric test/test_solar_electric.cpp)
  target_link_libraries(test_solar_electric PRIVATE solar_electric_model GTest::gtest GTest::gtest_main)
  target_compile_options(test_solar_electric PRIVATE -Wall -Wextra -Wpedantic)
  gtest_discover_tests(test_solar_electric DISCOVERY_TIMEOUT 60)
endif()
