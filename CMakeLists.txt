cmake_minimum_required(VERSION 3.25)
project(sailforce VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Plugin-based force-model framework for solar sails in Earth orbit")

# The plugin ABI major: the one place it is set. Bump it when the descriptor in plugin_abi.h or a
# factory signature changes (2: the descriptor lists attitude laws beside force models); changes of
# EvalContext, PluginContext, LawContext, ConfigView, DiagnosticSink or the virtuals of ForceModel
# or AttitudeLaw bump SAILFORCE_FORCE_API_REVISION in plugin_abi.h instead (it enters the build id,
# which refuses mismatched plugins; docs/writing-a-plugin.md §8).
set(SAILFORCE_FORCE_PLUGIN_ABI 2)

option(SAILFORCE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAILFORCE_BUILD_BENCHMARKS "Build the Google Benchmark targets (bench/)" OFF)
option(SAILFORCE_WITH_MPI "Build the MPI sweep runner" OFF)
option(SAILFORCE_BUILD_PYTHON "Build the Python module (skipped with a message when pybind11, the Python 3 headers or numpy are missing)" ON)
option(SAILFORCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
# Build tree mirrors the install tree: bin/, lib/, lib/sailforce/plugins-<abi>/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

if(SAILFORCE_SANITIZE)
  # -O1 -g1 after the build type's flags: the optimisation level the sanitizers recommend, and line
  # tables (enough for file:line in every report) at two thirds of the compile time of -O2 -g.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(spdlog 1.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(GSL 2.5 REQUIRED)  # rk8pd (gsl_odeiv2); FindGSL ships with CMake

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/core/cmake")
set(SAILFORCE_PLUGIN_SUBDIR "sailforce/plugins-${SAILFORCE_FORCE_PLUGIN_ABI}")
set(SAILFORCE_IN_TREE ON)
include(SailforceForcePlugin)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(apps)

if(SAILFORCE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SAILFORCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SAILFORCE_BUILD_PYTHON)
  add_subdirectory(python)  # after tests/: registers its pytest suite when tests are on
endif()

install(DIRECTORY share/ DESTINATION "${CMAKE_INSTALL_DATADIR}/sailforce")
# Documentation and the licence, as a distribution would place them (share/doc/sailforce).
install(FILES README.md LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(DIRECTORY docs/ DESTINATION "${CMAKE_INSTALL_DOCDIR}")

# --- The layering rule: plugins and the math libraries never link the host -----------------------
include(SailforceLayers)
get_property(_plugin_targets GLOBAL PROPERTY SAILFORCE_FORCE_PLUGIN_TARGETS)
set(_math_targets sailforce_io sailforce_force_api sailforce_plugin_api sailforce_astro sailforce_radiation
                  sailforce_earth sailforce_steering sailforce_geopotential)
# Every host layer links sailforce_plugin_host: a plugin or math library reaching any of them
# reaches that one.
sailforce_check_layers(HOST sailforce_plugin_host TARGETS ${_math_targets} ${_plugin_targets})
# The host's layers, in order: none reaches a later one.
set(_host_layers plugin_host simulation scenario outputs run study)
list(LENGTH _host_layers _n_layers)
math(EXPR _last "${_n_layers} - 1")
foreach(i RANGE 1 ${_last})
  list(GET _host_layers ${i} _later)
  list(SUBLIST _host_layers 0 ${i} _earlier)
  list(TRANSFORM _earlier PREPEND sailforce_)
  sailforce_check_layers(HOST sailforce_${_later} TARGETS ${_earlier})
endforeach()

# --- Installation and the CMake package for plugin authors (docs/writing-a-plugin.md) -----------
# Installed layout: bin/sailprop, lib/libsailforce_force_api.so*, lib/sailforce/plugins-<abi>/,
# include/sailforce/ (plugin API only), share/sailforce/, lib/cmake/sailforce/.
# The host looks for plugins in <bin>/../<libdir>/sailforce/plugins-<abi> (core/host/src/registry.cpp),
# with <libdir> = CMAKE_INSTALL_LIBDIR compiled in, so any libdir works.
include(CMakePackageConfigHelpers)
set(SAILFORCE_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/sailforce")
# Versions that enter SAILFORCE_BUILD_ID: the package refuses a consumer that would find others
# (its plugins would be refused at load time with "build id mismatch").
set(SAILFORCE_BUILT_WITH_EIGEN3 "${Eigen3_VERSION}")
set(SAILFORCE_BUILT_WITH_SPDLOG "${spdlog_VERSION}")
set(SAILFORCE_BUILT_WITH_FMT "${fmt_VERSION}")
install(EXPORT sailforceTargets NAMESPACE sailforce:: DESTINATION "${SAILFORCE_CMAKE_INSTALL_DIR}")
configure_package_config_file(core/cmake/sailforceConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/sailforceConfig.cmake"
  INSTALL_DESTINATION "${SAILFORCE_CMAKE_INSTALL_DIR}"
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
# SameMajorVersion as asked by find_package(sailforce 0.1); the plugin ABI is checked separately,
# at load time, by the descriptor (plugin_abi.h).
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/sailforceConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/sailforceConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/sailforceConfigVersion.cmake"
  core/cmake/SailforceForcePlugin.cmake
  DESTINATION "${SAILFORCE_CMAKE_INSTALL_DIR}")
# The same plugin API for builds without CMake: pkg-config sailforce-plugin-api.
file(RELATIVE_PATH SAILFORCE_PC_PREFIX_REL "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" SAILFORCE_PC_PREFIX_REL "${SAILFORCE_PC_PREFIX_REL}")
configure_file(core/cmake/sailforce-plugin-api.pc.in "${CMAKE_CURRENT_BINARY_DIR}/sailforce-plugin-api.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/sailforce-plugin-api.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
