add_executable(sailprop
  main.cpp
  commands.cpp
  plot.cpp)
# `sailprop --version`: the version of project() in the top-level CMakeLists.txt.
target_compile_definitions(sailprop PRIVATE SAILFORCE_VERSION="${PROJECT_VERSION}")
target_link_libraries(sailprop PRIVATE sailforce::sailforce CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
# The built app finds the built plugins at ../lib/sailforce/plugins-<abi> (build tree = install tree).
add_dependencies(sailprop gravity srp_optical prp_spherical_optical prp_spherical_ideal prp_gridded attitude_laws)
install(TARGETS sailprop RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
