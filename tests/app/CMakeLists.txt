# tests for core/app: add with sailforce_add_gtest()
# End to end through the built `sailprop` binary (which finds the built plugins next to it).
sailforce_add_gtest(test_app_sailprop_e2e SOURCES test_sailprop_e2e.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_e2e PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>")
add_dependencies(test_app_sailprop_e2e sailprop gravity attitude_laws)
# Plugin faults (tests/bad_plugins, --plugin-dir) and numerical ends of `sailprop run`.
sailforce_add_gtest(test_app_sailprop_faults SOURCES test_sailprop_faults.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_faults PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>"
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}")
add_dependencies(test_app_sailprop_faults sailprop gravity attitude_laws bad_plugins)
# Command-line messages, damaged plugin folders (under an address-space limit), output to /dev/full.
sailforce_add_gtest(test_app_sailprop_cli SOURCES test_sailprop_cli.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_cli PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>"
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}")
add_dependencies(test_app_sailprop_cli sailprop gravity attitude_laws bad_plugins)
# The output folder of `sailprop run`: names, OEM header, symlinks, stale files, early checks, impacts.
sailforce_add_gtest(test_app_sailprop_outputs SOURCES test_sailprop_outputs.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_outputs PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>"
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}")
add_dependencies(test_app_sailprop_outputs sailprop gravity attitude_laws bad_plugins srp_optical prp_spherical_optical)
# `sailprop plot` and [output] plots: SVG/PNG written, hostile CSVs and folder names, no gnuplot.
sailforce_add_gtest(test_app_sailprop_plot SOURCES test_sailprop_plot.cpp LIBS sailforce::io)
target_compile_definitions(test_app_sailprop_plot PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>")
add_dependencies(test_app_sailprop_plot sailprop gravity attitude_laws srp_optical)
# The analyst's outputs (issue 14): events.csv against eclipse geometry, mean elements (two-body,
# J2 secular theory), the headline, OEM INTERPOLATION/OBJECT_ID, --version, options after the subcommand.
sailforce_add_gtest(test_app_sailprop_analysis SOURCES test_sailprop_analysis.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_analysis PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>"
  SAILFORCE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(test_app_sailprop_analysis sailprop gravity attitude_laws)
# [output] formats through the binary: only the chosen files, bad values refused, the report unchanged.
sailforce_add_gtest(test_app_sailprop_formats SOURCES test_sailprop_formats.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_formats PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>")
add_dependencies(test_app_sailprop_formats sailprop gravity srp_optical)
# Integrator events: steering-law switches (inclination-change's target flip, the optical laws'
# feathering threshold) and shadow boundaries, grazing ones included; the gain converges with the
# tolerance.
sailforce_add_gtest(test_app_sailprop_events SOURCES test_sailprop_events.cpp LIBS nlohmann_json::nlohmann_json sailforce::io)
target_compile_definitions(test_app_sailprop_events PRIVATE SAILPROP_EXECUTABLE="$<TARGET_FILE:sailprop>")
add_dependencies(test_app_sailprop_events sailprop gravity attitude_laws srp_optical prp_spherical_optical)
