# tests for core/host: add with sailforce_add_gtest()
# The tests load the real `gravity` plugin from the build tree: SAILFORCE_TEST_PLUGIN_DIR.
sailforce_add_gtest(test_host_two_body SOURCES test_two_body.cpp LIBS sailforce::sailforce)
sailforce_add_gtest(test_host_j2 SOURCES test_j2.cpp LIBS sailforce::sailforce gravity_math)
sailforce_add_gtest(test_host_mean_elements SOURCES test_mean_elements.cpp LIBS sailforce::sailforce)
sailforce_add_gtest(test_host_scenario_errors SOURCES test_scenario_errors.cpp LIBS sailforce::sailforce)
sailforce_add_gtest(test_host_ltan_frame SOURCES test_ltan_frame.cpp LIBS sailforce::sailforce)
foreach(t test_host_two_body test_host_j2 test_host_mean_elements test_host_scenario_errors)
  target_compile_definitions(${t} PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>")
  add_dependencies(${t} gravity attitude_laws)
endforeach()
# The bad-input cases also create srp.optical and the spherical PRP models by name.
add_dependencies(test_host_scenario_errors srp_optical prp_spherical_optical prp_spherical_ideal)
# Every shipped force model over a grid of (degenerate) geometries; prp.gridded when built.
sailforce_add_gtest(test_host_model_robustness SOURCES test_model_robustness.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_host_model_robustness PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>")
add_dependencies(test_host_model_robustness gravity attitude_laws srp_optical prp_spherical_optical prp_spherical_ideal)
if(TARGET prp_gridded)
  add_dependencies(test_host_model_robustness prp_gridded)
endif()
# Hostile TOML inputs: deep nesting, FIFOs, devices, oversized files (docs/hardening.md).
sailforce_add_gtest(test_host_toml_input SOURCES test_toml_input.cpp LIBS sailforce::sailforce prp_spherical_common)
# The context filled from the models' declared needs, on the shipped scenarios.
sailforce_add_gtest(test_host_eval_needs SOURCES test_eval_needs.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_host_eval_needs PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>")
add_dependencies(test_host_eval_needs gravity attitude_laws srp_optical prp_spherical_optical prp_spherical_ideal drag third_body)
if(TARGET prp_gridded)
  add_dependencies(test_host_eval_needs prp_gridded)
endif()
# Dependent variables (dependent.csv): RTN of known forces, columns of the default job, the step.
sailforce_add_gtest(test_host_dependent SOURCES test_dependent.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_host_dependent PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>"
  SAILFORCE_ALONG_TRACK_PLUGIN="$<TARGET_FILE:test_along_track>")
add_dependencies(test_host_dependent gravity attitude_laws srp_optical prp_spherical_optical test_along_track)
# The run's files as streamed to disk against their writers' replay of the result in memory.
sailforce_add_gtest(test_host_streamed_outputs SOURCES test_streamed_outputs.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_host_streamed_outputs PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>"
  SAILFORCE_ALONG_TRACK_PLUGIN="$<TARGET_FILE:test_along_track>")
add_dependencies(test_host_streamed_outputs gravity attitude_laws test_along_track)
# The run's writers over a hand-built RunResult and the [output] formats key (no plugin loaded).
sailforce_add_gtest(test_host_outputs SOURCES test_outputs.cpp LIBS sailforce::sailforce)
# The output rows' number text (an internal header of the host's writers) against printf.
sailforce_add_gtest(test_host_number_text SOURCES test_number_text.cpp)
target_include_directories(test_host_number_text PRIVATE "${PROJECT_SOURCE_DIR}/core/host/src")
# [environment] shadow on the real srp.optical through the right-hand side, against disk geometry.
sailforce_add_gtest(test_host_shadow_setting SOURCES test_shadow_setting.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_host_shadow_setting PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>")
add_dependencies(test_host_shadow_setting srp_optical)
# The typed [spacecraft] reaching an out-of-tree-style plugin (tests/bad_plugins' probe) and its own key.
sailforce_add_gtest(test_host_typed_spacecraft SOURCES test_typed_spacecraft.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_host_typed_spacecraft PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>"
  SAILFORCE_PROBE_PLUGIN="$<TARGET_FILE:test_spacecraft_probe>")
add_dependencies(test_host_typed_spacecraft gravity attitude_laws srp_optical test_spacecraft_probe)
# The run's Sun table against the ephemerides it tabulates (ERFA and the two series).
sailforce_add_gtest(test_host_sun_table SOURCES test_sun_table.cpp LIBS sailforce::sailforce)
