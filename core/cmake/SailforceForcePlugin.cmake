# sailforce_add_force_plugin(<name> [SOURCES] <source>...
#                            [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>] [NO_INSTALL])
#
# Makes a correctly built force-plugin module: a CMake MODULE named libsailforce_force_<name>.so,
# hidden visibility, no undefined symbols, linked to sailforce::plugin_api only (add your own
# private libraries after the call), written to <build>/lib/sailforce/plugins-<abi>/ and installed
# into <libdir>/sailforce/plugins-<abi>/ under CMAKE_INSTALL_PREFIX, which is where sailprop looks
# by default when installed into the same prefix as sailforce.
#
# The same file serves two callers:
#  - the sailforce tree itself (SAILFORCE_IN_TREE set by the top-level CMakeLists.txt), where
#    sailforce::plugin_api is an ALIAS of the in-tree target;
#  - third-party projects after find_package(sailforce), where sailforceConfig.cmake sets
#    SAILFORCE_FORCE_PLUGIN_ABI, SAILFORCE_PLUGIN_INSTALL_DIR and SAILFORCE_LIBRARY_DIR and
#    sailforce::plugin_api is an imported target.
#
# SOURCES is optional so that the older form sailforce_add_force_plugin(gravity gravity.cpp) keeps
# working; unparsed arguments are sources.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(sailforce_add_force_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 P "NO_INSTALL" "OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES")
  set(sources ${P_SOURCES} ${P_UNPARSED_ARGUMENTS})
  if(NOT sources)
    message(FATAL_ERROR "sailforce_add_force_plugin(${name}): no sources given")
  endif()
  if(NOT DEFINED SAILFORCE_FORCE_PLUGIN_ABI OR SAILFORCE_FORCE_PLUGIN_ABI STREQUAL "")
    message(FATAL_ERROR "sailforce_add_force_plugin(${name}): SAILFORCE_FORCE_PLUGIN_ABI is not set; "
                        "call find_package(sailforce) first")
  endif()
  if(NOT TARGET sailforce::plugin_api)
    message(FATAL_ERROR "sailforce_add_force_plugin(${name}): target sailforce::plugin_api not found; "
                        "call find_package(sailforce) first")
  endif()

  # The relative plugin directory. sailprop searches <prefix>/lib/sailforce/plugins-<abi>, so the
  # installed package tells us sailforce's own libdir rather than using this project's.
  if(DEFINED SAILFORCE_PLUGIN_INSTALL_DIR)
    set(install_dir "${SAILFORCE_PLUGIN_INSTALL_DIR}")
  else()
    set(install_dir "${CMAKE_INSTALL_LIBDIR}/sailforce/plugins-${SAILFORCE_FORCE_PLUGIN_ABI}")
  endif()
  if(P_INSTALL_DESTINATION)
    set(install_dir "${P_INSTALL_DESTINATION}")
  endif()
  set(output_dir "${CMAKE_BINARY_DIR}/${install_dir}")
  if(P_OUTPUT_DIRECTORY)
    set(output_dir "${P_OUTPUT_DIRECTORY}")
  endif()

  add_library(${name} MODULE ${sources})
  # Recorded for the configure-time layering check (SailforceLayers.cmake).
  set_property(GLOBAL APPEND PROPERTY SAILFORCE_FORCE_PLUGIN_TARGETS ${name})
  target_link_libraries(${name} PRIVATE sailforce::plugin_api)
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    SUFFIX ".so"
    OUTPUT_NAME "sailforce_force_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    LIBRARY_OUTPUT_DIRECTORY "${output_dir}"
    # ABI stamp: the descriptor gets SAILFORCE_FORCE_PLUGIN_ABI from plugin_api's compile
    # definitions; the property records it for the build system (and the check below).
    SAILFORCE_FORCE_PLUGIN_ABI "${SAILFORCE_FORCE_PLUGIN_ABI}")
  # The host opens plugins with RTLD_NOW: an unresolved symbol must fail the link, not the run.
  target_link_options(${name} PRIVATE "LINKER:--no-undefined")

  if(SAILFORCE_IN_TREE)
    # In-tree plugins find libsailforce_force_api.so two levels up (lib/sailforce/plugins-N/ -> lib/).
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../.." BUILD_RPATH "$ORIGIN/../..")
  else()
    # Installed next to sailforce, $ORIGIN/../.. is sailforce's lib/ (relocatable); installed
    # elsewhere, the absolute directory of the libsailforce_force_api.so we built against.
    # The build tree gets CMake's default (the imported library's directory).
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..;${SAILFORCE_LIBRARY_DIR}")
    # A descriptor stamped with one ABI in a directory named for another would be refused at run
    # time; catch a mismatched package/function pair at configure time instead.
    get_target_property(api_abi sailforce::force_api SAILFORCE_FORCE_PLUGIN_ABI)
    if(api_abi AND NOT api_abi STREQUAL "${SAILFORCE_FORCE_PLUGIN_ABI}")
      message(FATAL_ERROR "sailforce_add_force_plugin(${name}): sailforce::force_api has plugin ABI ${api_abi}, "
                          "but SAILFORCE_FORCE_PLUGIN_ABI is ${SAILFORCE_FORCE_PLUGIN_ABI}")
    endif()
  endif()

  if(NOT P_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION "${install_dir}")
  endif()
endfunction()
