# The `third-body` model: Moon ephemeris, Battin's form, settings, and the 30-day secular drift.
sailforce_add_gtest(test_third_body SOURCES test_third_body.cpp LIBS sailforce::astro sailforce::sailforce third_body_math)
sailforce_add_gtest(test_third_body_secular SOURCES test_third_body_secular.cpp LIBS sailforce::astro sailforce::sailforce)
foreach(t test_third_body test_third_body_secular)
  target_compile_definitions(${t} PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:gravity>")
  add_dependencies(${t} gravity attitude_laws third_body)
endforeach()
