# Deliberately broken plugins for the loader tests, all in one directory of their own.
set(BAD_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/plugins")
set(SAILFORCE_BAD_PLUGIN_DIR "${BAD_PLUGIN_DIR}" PARENT_SCOPE)

function(bad_plugin name source)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE sailforce::force_api)
  set_target_properties(${name} PROPERTIES PREFIX "lib" OUTPUT_NAME "sailforce_force_${name}"
    LIBRARY_OUTPUT_DIRECTORY "${BAD_PLUGIN_DIR}" BUILD_RPATH "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  if(ARGN)
    target_compile_definitions(${name} PRIVATE ${ARGN})
  endif()
endfunction()

bad_plugin(test_counter good_counter.cpp)
bad_plugin(test_bad_abi bad_descriptor.cpp BAD_ABI)
bad_plugin(test_bad_size bad_descriptor.cpp BAD_SIZE)
bad_plugin(test_bad_build_id bad_descriptor.cpp BAD_BUILD_ID)
bad_plugin(test_bad_name bad_descriptor.cpp BAD_NAME)
bad_plugin(test_old_alias bad_descriptor.cpp OLD_ALIAS)
bad_plugin(test_throwing bad_descriptor.cpp THROWING)
bad_plugin(test_zz_duplicate bad_descriptor.cpp DUP_NAME)
bad_plugin(test_no_entry no_entry.cpp)
bad_plugin(test_unresolved unresolved.cpp)
# Loads fine; its models throw, return NaN/Inf or throw from the factory (run-time faults).
bad_plugin(test_fault fault_models.cpp)
# Loads fine; test.along_track returns a constant acceleration along v (dependent variables).
bad_plugin(test_along_track along_track.cpp)
# Loads fine; test.spacecraft_probe reports the typed spacecraft and a [spacecraft] key of its own.
bad_plugin(test_spacecraft_probe spacecraft_probe.cpp)
# Built for plugin ABI 1 (its descriptor and alias): refused by name, with what to do.
bad_plugin(test_abi1 abi1_plugin.cpp)
# Attitude laws only (test.cone, test.sun); the second claims test.cone again from the same folder.
bad_plugin(test_laws laws_only.cpp)
bad_plugin(test_zz_law_clash laws_only.cpp LAW_CLASH)
# A text file with a plugin's name.
file(WRITE "${BAD_PLUGIN_DIR}/libsailforce_force_junk.so" "this is not an ELF file\n")

add_custom_target(bad_plugins DEPENDS test_counter test_bad_abi test_bad_size test_bad_build_id test_bad_name
  test_old_alias test_throwing test_zz_duplicate test_no_entry test_unresolved test_fault test_along_track
  test_spacecraft_probe test_abi1 test_laws test_zz_law_clash)
