# sailforce::force_api: the only library a plugin links (through sailforce::plugin_api, below).
# SHARED, so that ForceModel's and ConfigError's vtables and type_info exist once (exceptions
# caught across plugin borders).
add_library(sailforce_force_api SHARED
  src/force_model.cpp
  src/config.cpp
  src/plugin_context.cpp)
add_library(sailforce::force_api ALIAS sailforce_force_api)
target_include_directories(sailforce_force_api PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(sailforce_force_api PUBLIC Eigen3::Eigen spdlog::spdlog Boost::headers)
# io (static, position-independent) for clipping echoed values in ConfigError messages; PRIVATE:
# nothing of it is part of the plugin API.
target_link_libraries(sailforce_force_api PRIVATE $<BUILD_INTERFACE:sailforce::io>)
target_compile_definitions(sailforce_force_api PUBLIC
  SAILFORCE_FORCE_PLUGIN_ABI=${SAILFORCE_FORCE_PLUGIN_ABI}
  BOOST_DLL_USE_STD_FS)
set_target_properties(sailforce_force_api PROPERTIES
  OUTPUT_NAME sailforce_force_api
  VERSION ${PROJECT_VERSION}
  SOVERSION ${SAILFORCE_FORCE_PLUGIN_ABI})
include(GenerateExportHeader)
generate_export_header(sailforce_force_api
  BASE_NAME SAILFORCE_FORCE_API
  EXPORT_MACRO_NAME SAILFORCE_FORCE_API
  EXPORT_FILE_NAME "${CMAKE_CURRENT_BINARY_DIR}/include/sailforce/force_api_export.h")

# sailforce::plugin_api: what plugin authors link (in-tree and from the installed package). An
# INTERFACE over force_api so that the plugin-facing name can stay while force_api's internals
# move; it adds the language level the headers are written for.
add_library(sailforce_plugin_api INTERFACE)
add_library(sailforce::plugin_api ALIAS sailforce_plugin_api)
target_link_libraries(sailforce_plugin_api INTERFACE sailforce_force_api)
target_compile_features(sailforce_plugin_api INTERFACE cxx_std_20)

# The ABI major travels with the exported target, so sailforce_add_force_plugin() can check that
# the package and the function it was given agree.
set_target_properties(sailforce_force_api PROPERTIES
  EXPORT_NAME force_api
  SAILFORCE_FORCE_PLUGIN_ABI "${SAILFORCE_FORCE_PLUGIN_ABI}"
  EXPORT_PROPERTIES SAILFORCE_FORCE_PLUGIN_ABI)
set_target_properties(sailforce_plugin_api PROPERTIES EXPORT_NAME plugin_api)

install(TARGETS sailforce_force_api sailforce_plugin_api EXPORT sailforceTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
# Only the plugin API's headers: host, astro, radiation, ... headers are internal to sailforce.
install(DIRECTORY include/sailforce DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/sailforce/force_api_export.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/sailforce")
