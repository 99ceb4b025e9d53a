add_library(sailforce_steering STATIC
  src/attitude.cpp
  src/cone_angle.cpp)
add_library(sailforce::steering ALIAS sailforce_steering)
target_include_directories(sailforce_steering PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(sailforce_steering PUBLIC sailforce::radiation Eigen3::Eigen)
set_target_properties(sailforce_steering PROPERTIES POSITION_INDEPENDENT_CODE ON)
