add_library(sailforce_astro STATIC
  src/earth_rotation.cpp
  src/elements.cpp
  src/mean_elements.cpp
  src/moon.cpp
  src/sun.cpp
  src/third_body.cpp
  src/time.cpp
  src/utc_offsets.cpp
  src/utc_text.cpp)
add_library(sailforce::astro ALIAS sailforce_astro)
target_include_directories(sailforce_astro PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_astro PUBLIC sailforce::force_api Eigen3::Eigen PRIVATE PkgConfig::ERFA)
