add_library(sailforce_earth STATIC
  src/placeholder.cpp)
add_library(sailforce::earth ALIAS sailforce_earth)
target_include_directories(sailforce_earth PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_earth PUBLIC sailforce::radiation sailforce::force_api Eigen3::Eigen PRIVATE ZLIB::ZLIB)
