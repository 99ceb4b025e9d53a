# sailforce_add_force_plugin(<name> <sources>...)
#
# Makes a correctly built force-plugin module: a CMake MODULE named libsailforce_force_<name>.so,
# hidden visibility, no undefined symbols, linked to sailforce::force_api only (add your own
# private libraries after the call), written to <build>/lib/sailforce/plugins-<abi>/ and installed
# into <libdir>/sailforce/plugins-<abi>/, which is where sailprop looks by default.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(sailforce_add_force_plugin name)
  if(NOT ARGN)
    message(FATAL_ERROR "sailforce_add_force_plugin(${name}): no sources given")
  endif()
  set(dir "sailforce/plugins-${SAILFORCE_FORCE_PLUGIN_ABI}")
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE sailforce::force_api)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME "sailforce_force_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${dir}")
  target_link_options(${name} PRIVATE "LINKER:--no-undefined")
  if(SAILFORCE_IN_TREE)
    # In-tree plugins find libsailforce_force_api.so two levels up (lib/sailforce/plugins-N/ -> lib/).
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../.." BUILD_RPATH "$ORIGIN/../..")
  endif()
  install(TARGETS ${name} LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/${dir}")
endfunction()
