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
# sailforce::plugin_api and sailforce_add_plugin(): libsailforce_force_solar_electric.so in
# <build>/lib/sailforce/plugins-<abi>/, installed into <prefix>/lib/sailforce/plugins-<abi>/, and
# its GoogleTest suite (off with -DBUILD_TESTING=OFF).
find_package(sailforce 0.1 REQUIRED)
sailforce_add_plugin(solar_electric SOURCES src/solar_electric.cpp src/solar_electric_plugin.cpp
                     TESTS test/test_solar_electric.cpp)
