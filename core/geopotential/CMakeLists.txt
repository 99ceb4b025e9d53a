add_library(sailforce_geopotential STATIC
  src/legendre.cpp
  src/field.cpp
  src/field_file.cpp)
add_library(sailforce::geopotential ALIAS sailforce_geopotential)
set_target_properties(sailforce_geopotential PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sailforce_geopotential PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_geopotential PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB sailforce::io)
