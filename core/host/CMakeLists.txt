# The host, in layers (docs/architecture.md), each its own static library, each linking only the
# layers before it (checked at configure time, top-level CMakeLists.txt):
#   plugin_host  the plugin loader and registry (Boost.DLL, the ELF pre-check, search paths)
#   simulation   Dynamics, the Stepper interface and the integrators (src/steppers/, one file per
#                method: Boost.Odeint, GSL), the Sun and Earth-rotation tables
#   scenario     the TOML reader and the typed Scenario (toml++ private)
#   outputs      the typed RunResult, its writers (src/outputs/), dependent variables, run plots
#   run          composing a scenario's models and law, running it (what `sailprop run` does)
#   study        sweeps: spec, durable log, runner, report (the paper's table and Fig. 3)
# sailforce::sailforce is all of them, for the apps and tests. Never linked by plugins.

add_library(sailforce_plugin_host STATIC src/registry.cpp src/search_path.cpp src/elf_check.cpp)
target_include_directories(sailforce_plugin_host PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_plugin_host
  PUBLIC sailforce::io sailforce::force_api Eigen3::Eigen spdlog::spdlog fmt::fmt
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(sailforce_plugin_host PRIVATE SAILFORCE_SOURCE_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  SAILFORCE_LIBDIR="${CMAKE_INSTALL_LIBDIR}")

add_library(sailforce_simulation STATIC
  src/environment.cpp
  src/propagator.cpp
  src/steppers/stepper_registry.cpp
  src/steppers/dp54.cpp
  src/steppers/rkf78.cpp
  src/steppers/rk8pd.cpp)
target_link_libraries(sailforce_simulation
  PUBLIC sailforce_plugin_host sailforce::astro sailforce::radiation
  PRIVATE GSL::gsl)

# The TOML reader's nesting pre-scan (toml_nesting.cpp) runs before toml++ sees the text.
add_library(sailforce_scenario STATIC src/toml_reader.cpp src/toml_nesting.cpp src/scenario.cpp
  src/spacecraft_keys.cpp)
target_link_libraries(sailforce_scenario PUBLIC sailforce_simulation PRIVATE tomlplusplus::tomlplusplus)

add_library(sailforce_outputs STATIC
  src/outputs/writers.cpp
  src/outputs/trajectory_csv.cpp
  src/outputs/oem.cpp
  src/outputs/events_csv.cpp
  src/outputs/dependent_csv.cpp
  src/outputs/summary_json.cpp
  src/dependent.cpp
  src/run_plots.cpp)
target_link_libraries(sailforce_outputs PUBLIC sailforce_scenario sailforce::steering nlohmann_json::nlohmann_json)
# summary.json "sailforce_version": the version of project().
set_source_files_properties(src/outputs/summary_json.cpp PROPERTIES COMPILE_DEFINITIONS SAILFORCE_VERSION="${PROJECT_VERSION}")

add_library(sailforce_run STATIC src/run.cpp src/attitude.cpp)
target_link_libraries(sailforce_run PUBLIC sailforce_outputs)

add_library(sailforce_study STATIC src/sweep_spec.cpp src/sweep_cases.cpp src/sweep_log.cpp src/sweep_run.cpp src/sweep_report.cpp
  src/sweep_differences.cpp src/sweep_plots.cpp)
target_link_libraries(sailforce_study PUBLIC sailforce_run PRIVATE Threads::Threads)

foreach(layer plugin_host simulation scenario outputs run study)
  add_library(sailforce::${layer} ALIAS sailforce_${layer})
endforeach()
add_library(sailforce INTERFACE)
# (and the math libraries the host used to export: apps and tests include their headers)
target_link_libraries(sailforce INTERFACE sailforce_study sailforce::earth sailforce::steering)
add_library(sailforce::sailforce ALIAS sailforce)
