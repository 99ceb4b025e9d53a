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

# sailforce_add_plugin(<name> SOURCES <source>... [TESTS <test source>...])
#
# The whole of an out-of-tree plugin project after find_package(sailforce):
#  - the SOURCES (models, laws and the one file with SAILFORCE_FORCE_PLUGIN(...)) compiled once,
#    position-independent and with hidden visibility, into the object library <name>_objects,
#    whose include path is the folders of the sources;
#  - the plugin module <name> from those objects, made by sailforce_add_force_plugin() (file
#    name, visibility, --no-undefined, ABI stamp, output and install folders, RPATH);
#  - SAILFORCE_PLUGIN_VERSION defined as "${PROJECT_VERSION}" (the version the descriptor
#    reports) and the compiler's warnings on;
#  - with TESTS, and unless BUILD_TESTING is OFF: the GoogleTest program test_<name> from the
#    TESTS linked with the same objects (so tests construct and evaluate the models directly),
#    its tests registered with CTest;
#  - Release when no build type is chosen: a plugin runs inside every right-hand-side call.
# Add further libraries with target_link_libraries(<name>_objects PUBLIC ...).
function(sailforce_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 P "" "" "SOURCES;TESTS")
  if(NOT P_SOURCES)
    message(FATAL_ERROR "sailforce_add_plugin(${name}): no SOURCES given")
  endif()
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "sailforce_add_plugin(${name}): unknown arguments ${P_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()

  set(include_dirs "")
  foreach(src IN LISTS P_SOURCES)
    get_filename_component(dir "${src}" DIRECTORY)
    get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND include_dirs "${dir}")
  endforeach()
  list(REMOVE_DUPLICATES include_dirs)

  set(objects ${name}_objects)
  add_library(${objects} OBJECT ${P_SOURCES})
  target_include_directories(${objects} PUBLIC ${include_dirs})
  target_link_libraries(${objects} PUBLIC sailforce::plugin_api)
  target_compile_definitions(${objects} PRIVATE SAILFORCE_PLUGIN_VERSION="${PROJECT_VERSION}")
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${objects} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
  set_target_properties(${objects} PROPERTIES
    POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  sailforce_add_force_plugin(${name} SOURCES $<TARGET_OBJECTS:${objects}>)
  # Objects only: CMake cannot tell the link language from the sources.
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)

  if(P_TESTS AND (NOT DEFINED BUILD_TESTING OR BUILD_TESTING))
    # enable_testing() records itself in CMAKE_TESTING_ENABLED of the scope it runs in, and a
    # function's scope ends here: set it in the caller's (the project's) directory scope too.
    enable_testing()
    set(CMAKE_TESTING_ENABLED ON PARENT_SCOPE)
    find_package(GTest REQUIRED)
    include(GoogleTest)
    add_executable(test_${name} ${P_TESTS})
    target_link_libraries(test_${name} PRIVATE ${objects} GTest::gtest GTest::gtest_main)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(test_${name} PRIVATE -Wall -Wextra -Wpedantic)
    endif()
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
