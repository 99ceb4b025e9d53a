add_library(sailforce_radiation STATIC
  src/optics.cpp
  src/view_factors.cpp
  src/spherical_prp.cpp
  src/shadow.cpp
  src/eclipse_events.cpp)
add_library(sailforce::radiation ALIAS sailforce_radiation)
target_include_directories(sailforce_radiation PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_radiation PUBLIC sailforce::force_api Eigen3::Eigen)
