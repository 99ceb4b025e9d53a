# tests of the `drag` plugin (plugins/drag) and of the host's [spacecraft] key mechanism.
# The math directly (drag_math); the plugin itself through the registry, from the build tree.
sailforce_add_gtest(test_drag_atmosphere SOURCES test_atmosphere.cpp LIBS drag_math PkgConfig::ERFA)
sailforce_add_gtest(test_drag_acceleration SOURCES test_drag_acceleration.cpp LIBS sailforce::sailforce)
sailforce_add_gtest(test_drag_decay SOURCES test_drag_decay.cpp LIBS sailforce::sailforce)
sailforce_add_gtest(test_drag_config SOURCES test_drag_config.cpp LIBS sailforce::sailforce)
foreach(t test_drag_acceleration test_drag_decay test_drag_config)
  target_compile_definitions(${t} PRIVATE SAILFORCE_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:drag>")
  add_dependencies(${t} drag gravity attitude_laws)
endforeach()
