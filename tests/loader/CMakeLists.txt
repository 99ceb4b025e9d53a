sailforce_add_gtest(test_loader SOURCES test_loader.cpp LIBS sailforce::sailforce ${CMAKE_DL_LIBS})
add_dependencies(test_loader bad_plugins gravity)
target_compile_definitions(test_loader PRIVATE
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}"
  SAILFORCE_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:gravity>")
