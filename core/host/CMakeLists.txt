# sailforce::sailforce: the host side (registry, loader, scenario, propagator; laws come from plugins).
# The integrators: src/steppers/, one file per method (GSL for rk8pd, Boost.Odeint for the others).
# Linked by apps and tests, never by plugins. Boost.DLL and toml++ are PRIVATE here.
add_library(sailforce STATIC
  src/registry.cpp
  src/search_path.cpp
  src/elf_check.cpp
  src/toml_reader.cpp
  src/scenario.cpp
  src/attitude.cpp
  src/environment.cpp
  src/propagator.cpp
  src/steppers/stepper_registry.cpp
  src/steppers/dp54.cpp
  src/steppers/rkf78.cpp
  src/steppers/rk8pd.cpp
  src/run.cpp
  src/spacecraft_keys.cpp
  src/sweep_spec.cpp
  src/sweep_log.cpp
  src/sweep_run.cpp
  src/sweep_report.cpp
  src/dependent.cpp
  src/run_plots.cpp
  src/outputs/writers.cpp
  src/outputs/trajectory_csv.cpp
  src/outputs/oem.cpp
  src/outputs/events_csv.cpp
  src/outputs/dependent_csv.cpp
  src/outputs/summary_json.cpp)
add_library(sailforce::sailforce ALIAS sailforce)
target_include_directories(sailforce PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce
  PUBLIC sailforce::io sailforce::force_api sailforce::astro sailforce::radiation sailforce::steering sailforce::earth
         Eigen3::Eigen spdlog::spdlog nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE tomlplusplus::tomlplusplus Boost::filesystem GSL::gsl Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(sailforce PRIVATE SAILFORCE_SOURCE_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  SAILFORCE_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# summary.json "sailforce_version": the version of project().
set_source_files_properties(src/outputs/summary_json.cpp PROPERTIES COMPILE_DEFINITIONS SAILFORCE_VERSION="${PROJECT_VERSION}")
# The TOML reader's nesting pre-scan (before toml++ sees the text).
target_sources(sailforce PRIVATE src/toml_nesting.cpp)
