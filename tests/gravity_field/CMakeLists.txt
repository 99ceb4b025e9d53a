# The gravity field (core/geopotential and the `gravity` plugin's field keys).
sailforce_add_gtest(test_gravity_field SOURCES test_gravity_field.cpp LIBS sailforce::geopotential gravity_math)
sailforce_add_gtest(test_gravity_field_errors SOURCES test_gravity_field_errors.cpp
  LIBS sailforce::geopotential sailforce::sailforce ZLIB::ZLIB)
target_compile_definitions(test_gravity_field_errors PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>")
add_dependencies(test_gravity_field_errors gravity attitude_laws)
