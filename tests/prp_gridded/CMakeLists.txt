# tests for the gridded-map PRP: core math (core/earth gridded_prp) and the prp.gridded plugin
sailforce_add_gtest(test_prp_gridded_math SOURCES test_gridded_prp.cpp LIBS sailforce::earth sailforce::radiation)
sailforce_add_gtest(test_prp_gridded_cells SOURCES test_gridded_cells.cpp LIBS sailforce::earth sailforce::radiation)
sailforce_add_gtest(test_prp_gridded_plugin SOURCES test_prp_gridded_plugin.cpp LIBS sailforce::sailforce)
target_compile_definitions(test_prp_gridded_plugin PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:prp_gridded>")
add_dependencies(test_prp_gridded_plugin prp_gridded)
# The quadratures' polynomial atan2/acos/sincos (a private header) against libm.
sailforce_add_gtest(test_prp_gridded_fastmath SOURCES test_gridded_fastmath.cpp LIBS sailforce::earth)
if(TARGET test_prp_gridded_fastmath)
  target_include_directories(test_prp_gridded_fastmath PRIVATE "${PROJECT_SOURCE_DIR}/core/earth/src")
endif()
# The rings' interleaved-map look-up (a private header), portable and AVX2, against MapLookup.
sailforce_add_gtest(test_prp_gridded_interleaved SOURCES test_gridded_interleaved.cpp LIBS sailforce::earth)
if(TARGET test_prp_gridded_interleaved)
  target_include_directories(test_prp_gridded_interleaved PRIVATE "${PROJECT_SOURCE_DIR}/core/earth/src")
endif()
