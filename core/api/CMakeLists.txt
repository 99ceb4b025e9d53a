# sailforce::force_api: the only library a plugin links. SHARED, so that ForceModel's and
# ConfigError's vtables and type_info exist once (exceptions caught across plugin borders).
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
