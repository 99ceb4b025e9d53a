sailforce_add_gtest(test_loader SOURCES test_loader.cpp LIBS sailforce::sailforce ${CMAKE_DL_LIBS})
add_dependencies(test_loader bad_plugins gravity attitude_laws)
target_compile_definitions(test_loader PRIVATE
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}"
  SAILFORCE_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:gravity>")
# Damaged copies of a good plugin and non-files in a plugin folder (core/host/src/elf_check.cpp).
sailforce_add_gtest(test_damaged_plugins SOURCES test_damaged_plugins.cpp LIBS sailforce::sailforce)
add_dependencies(test_damaged_plugins bad_plugins gravity attitude_laws srp_optical prp_spherical_optical prp_spherical_ideal)
if(TARGET prp_gridded)
  add_dependencies(test_damaged_plugins prp_gridded)
endif()
target_compile_definitions(test_damaged_plugins PRIVATE
  SAILFORCE_BAD_PLUGIN_DIR="${SAILFORCE_BAD_PLUGIN_DIR}"
  SAILFORCE_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:gravity>")
